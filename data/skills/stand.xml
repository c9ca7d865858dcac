<?xml version="1.0" encoding="utf-8"?>
<!-- ksobi example: stand with straight legs, arms hanging down (twin of stand.json).
     FC Portugal joint indices and sign convention (rlj2, rlj6, raj2, laj3, laj4 negated). -->
<behavior description="stand with straight legs, arms hanging down" auto_head="0">
    <slot delta="0.5">
        <move id="0" angle="0"/> <move id="1" angle="0"/>
        <move id="2" angle="0"/> <move id="3" angle="0"/> <move id="4" angle="0"/> <move id="5" angle="0"/>
        <move id="6" angle="0"/> <move id="7" angle="0"/> <move id="8" angle="0"/> <move id="9" angle="0"/>
        <move id="10" angle="0"/> <move id="11" angle="0"/> <move id="12" angle="0"/> <move id="13" angle="0"/>
        <move id="14" angle="-90"/> <move id="15" angle="-90"/> <move id="16" angle="0"/> <move id="17" angle="0"/>
        <move id="18" angle="0"/> <move id="19" angle="0"/> <move id="20" angle="0"/> <move id="21" angle="0"/>
    </slot>
</behavior>
