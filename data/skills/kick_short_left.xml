<?xml version="1.0" encoding="utf-8"?>
<!-- ksobi example: short forward kick with the left leg (twin of kick_short_left.json),
     FC Portugal indices and signs. Slots interpolate, so this version swings more softly;
     slot XML has no scales. -->
<behavior description="short forward kick with the left leg: crouch, shift onto the right leg, lift, swing, put down"
          auto_head="0" ksobi_start_pose="-0.17,-0.055,0" ksobi_plant_keyframe="1" ksobi_kick_keyframe="3">
    <slot delta="0.4">   <!-- crouch, arms down -->
        <move id="14" angle="-90"/> <move id="15" angle="-90"/> <move id="16" angle="10"/> <move id="17" angle="10"/>
        <move id="4" angle="0"/> <move id="6" angle="15"/> <move id="8" angle="-30"/> <move id="10" angle="15"/> <move id="12" angle="0"/>
        <move id="5" angle="0"/> <move id="7" angle="15"/> <move id="9" angle="-30"/> <move id="11" angle="15"/> <move id="13" angle="0"/>
    </slot>
    <slot delta="0.6">   <!-- weight onto the right leg -->
        <move id="4" angle="10"/> <move id="12" angle="-10"/> <move id="5" angle="-10"/> <move id="13" angle="10"/>
    </slot>
    <slot delta="0.3">   <!-- lift -->
        <move id="6" angle="40"/> <move id="8" angle="-80"/> <move id="10" angle="20"/>
    </slot>
    <slot delta="0.12">  <!-- swing -->
        <move id="6" angle="60"/> <move id="8" angle="-20"/> <move id="10" angle="0"/>
    </slot>
    <slot delta="0.6">   <!-- put down -->
        <move id="6" angle="15"/> <move id="8" angle="-30"/> <move id="10" angle="15"/>
    </slot>
    <slot delta="1.0">   <!-- both feet -->
        <move id="4" angle="0"/> <move id="12" angle="0"/> <move id="5" angle="0"/> <move id="13" angle="0"/>
    </slot>
</behavior>
