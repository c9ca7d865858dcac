<?xml version="1.0" encoding="utf-8"?>
<!-- ksobi example: crouch (twin of crouch.json), FC Portugal indices and signs -->
<behavior description="bend hips, knees and ankles into a crouch, arms down and a little out" auto_head="0">
    <slot delta="0.6">
        <move id="14" angle="-90"/> <move id="15" angle="-90"/>
        <move id="16" angle="10"/> <move id="17" angle="10"/>
        <move id="6" angle="30"/> <move id="7" angle="30"/>
        <move id="8" angle="-60"/> <move id="9" angle="-60"/>
        <move id="10" angle="30"/> <move id="11" angle="30"/>
    </slot>
    <slot delta="0.4">
        <move id="6" angle="30"/> <move id="7" angle="30"/>
        <move id="8" angle="-60"/> <move id="9" angle="-60"/>
        <move id="10" angle="30"/> <move id="11" angle="30"/>
    </slot>
</behavior>
