<?xml version="1.0" encoding="utf-8"?>
<!-- teacher_kick.xml: the hand-made teacher_kick_hand.xml (its comment explains the design), improved with
     ksobi's CMA-ES in its slot parameters: the swing and follow-through slots 160-163 and their durations
     (24 parameters), fitness initial, 16 x 40 generations x 4 trials, seed 17, then the final mean chosen on
     100 validation trials. How it was made and measured: teacher_kick.md beside this file. -->
<behavior description="teacher long kick with the left leg: two slow steps toward the ball, plant the right foot beside the ball, backswing, swing, follow through, recover" auto_head="0" ksobi_chosen_from="mean" ksobi_executor="slot" ksobi_kick_keyframe="160" ksobi_plant_keyframe="138" ksobi_start_pose="-0.2799,0.018,-15">
    <slot delta="0.3">
        <move id="4" angle="0" />
        <move id="5" angle="0" />
        <move id="6" angle="24.06" />
        <move id="7" angle="24.06" />
        <move id="8" angle="-53.06" />
        <move id="9" angle="-53.06" />
        <move id="10" angle="29" />
        <move id="11" angle="29" />
        <move id="12" angle="0" />
        <move id="13" angle="0" />
        <move id="14" angle="-90" />
        <move id="15" angle="-90" />
        <move id="16" angle="10" />
        <move id="17" angle="10" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-0.09" />
        <move id="5" angle="0.09" />
        <move id="6" angle="24.06" />
        <move id="7" angle="24.06" />
        <move id="8" angle="-53.06" />
        <move id="9" angle="-53.06" />
        <move id="10" angle="29" />
        <move id="11" angle="29" />
        <move id="12" angle="0.09" />
        <move id="13" angle="-0.09" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-0.36" />
        <move id="5" angle="0.36" />
        <move id="6" angle="24.05" />
        <move id="7" angle="24.05" />
        <move id="8" angle="-53.05" />
        <move id="9" angle="-53.05" />
        <move id="10" angle="29" />
        <move id="11" angle="29" />
        <move id="12" angle="0.36" />
        <move id="13" angle="-0.36" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-0.8" />
        <move id="5" angle="0.8" />
        <move id="6" angle="24.05" />
        <move id="7" angle="24.05" />
        <move id="8" angle="-53.04" />
        <move id="9" angle="-53.04" />
        <move id="10" angle="28.99" />
        <move id="11" angle="28.99" />
        <move id="12" angle="0.8" />
        <move id="13" angle="-0.8" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-1.4" />
        <move id="5" angle="1.4" />
        <move id="6" angle="24.03" />
        <move id="7" angle="24.03" />
        <move id="8" angle="-52.99" />
        <move id="9" angle="-52.99" />
        <move id="10" angle="28.96" />
        <move id="11" angle="28.96" />
        <move id="12" angle="1.4" />
        <move id="13" angle="-1.4" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-2.15" />
        <move id="5" angle="2.15" />
        <move id="6" angle="23.99" />
        <move id="7" angle="23.99" />
        <move id="8" angle="-52.9" />
        <move id="9" angle="-52.9" />
        <move id="10" angle="28.92" />
        <move id="11" angle="28.92" />
        <move id="12" angle="2.15" />
        <move id="13" angle="-2.15" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-3.04" />
        <move id="5" angle="3.04" />
        <move id="6" angle="23.92" />
        <move id="7" angle="23.92" />
        <move id="8" angle="-52.75" />
        <move id="9" angle="-52.75" />
        <move id="10" angle="28.83" />
        <move id="11" angle="28.83" />
        <move id="12" angle="3.04" />
        <move id="13" angle="-3.04" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-4.04" />
        <move id="5" angle="4.04" />
        <move id="6" angle="23.81" />
        <move id="7" angle="23.81" />
        <move id="8" angle="-52.51" />
        <move id="9" angle="-52.51" />
        <move id="10" angle="28.7" />
        <move id="11" angle="28.7" />
        <move id="12" angle="4.04" />
        <move id="13" angle="-4.04" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-5.14" />
        <move id="5" angle="5.14" />
        <move id="6" angle="23.65" />
        <move id="7" angle="23.65" />
        <move id="8" angle="-52.16" />
        <move id="9" angle="-52.16" />
        <move id="10" angle="28.51" />
        <move id="11" angle="28.51" />
        <move id="12" angle="5.14" />
        <move id="13" angle="-5.14" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-6.31" />
        <move id="5" angle="6.31" />
        <move id="6" angle="23.45" />
        <move id="7" angle="23.45" />
        <move id="8" angle="-51.7" />
        <move id="9" angle="-51.7" />
        <move id="10" angle="28.25" />
        <move id="11" angle="28.25" />
        <move id="12" angle="6.31" />
        <move id="13" angle="-6.31" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-7.52" />
        <move id="5" angle="7.52" />
        <move id="6" angle="23.19" />
        <move id="7" angle="23.19" />
        <move id="8" angle="-51.12" />
        <move id="9" angle="-51.12" />
        <move id="10" angle="27.93" />
        <move id="11" angle="27.93" />
        <move id="12" angle="7.52" />
        <move id="13" angle="-7.52" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-8.75" />
        <move id="5" angle="8.75" />
        <move id="6" angle="22.87" />
        <move id="7" angle="22.87" />
        <move id="8" angle="-50.41" />
        <move id="9" angle="-50.41" />
        <move id="10" angle="27.54" />
        <move id="11" angle="27.54" />
        <move id="12" angle="8.75" />
        <move id="13" angle="-8.75" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-9.97" />
        <move id="5" angle="9.97" />
        <move id="6" angle="22.5" />
        <move id="7" angle="22.5" />
        <move id="8" angle="-49.58" />
        <move id="9" angle="-49.58" />
        <move id="10" angle="27.09" />
        <move id="11" angle="27.09" />
        <move id="12" angle="9.97" />
        <move id="13" angle="-9.97" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-11.16" />
        <move id="5" angle="11.16" />
        <move id="6" angle="22.08" />
        <move id="7" angle="22.08" />
        <move id="8" angle="-48.65" />
        <move id="9" angle="-48.65" />
        <move id="10" angle="26.58" />
        <move id="11" angle="26.58" />
        <move id="12" angle="11.16" />
        <move id="13" angle="-11.16" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-12.28" />
        <move id="5" angle="12.28" />
        <move id="6" angle="21.63" />
        <move id="7" angle="21.63" />
        <move id="8" angle="-47.65" />
        <move id="9" angle="-47.65" />
        <move id="10" angle="26.02" />
        <move id="11" angle="26.02" />
        <move id="12" angle="12.28" />
        <move id="13" angle="-12.28" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-13.33" />
        <move id="5" angle="13.33" />
        <move id="6" angle="21.16" />
        <move id="7" angle="21.16" />
        <move id="8" angle="-46.61" />
        <move id="9" angle="-46.61" />
        <move id="10" angle="25.45" />
        <move id="11" angle="25.45" />
        <move id="12" angle="13.33" />
        <move id="13" angle="-13.33" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.28" />
        <move id="5" angle="14.28" />
        <move id="6" angle="20.68" />
        <move id="7" angle="20.68" />
        <move id="8" angle="-45.56" />
        <move id="9" angle="-45.56" />
        <move id="10" angle="24.88" />
        <move id="11" angle="24.88" />
        <move id="12" angle="14.28" />
        <move id="13" angle="-14.28" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-15.12" />
        <move id="5" angle="15.12" />
        <move id="6" angle="20.23" />
        <move id="7" angle="20.23" />
        <move id="8" angle="-44.56" />
        <move id="9" angle="-44.56" />
        <move id="10" angle="24.33" />
        <move id="11" angle="24.33" />
        <move id="12" angle="15.12" />
        <move id="13" angle="-15.12" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-15.82" />
        <move id="5" angle="15.82" />
        <move id="6" angle="19.82" />
        <move id="7" angle="19.82" />
        <move id="8" angle="-43.65" />
        <move id="9" angle="-43.65" />
        <move id="10" angle="23.83" />
        <move id="11" angle="23.83" />
        <move id="12" angle="15.82" />
        <move id="13" angle="-15.82" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-16.37" />
        <move id="5" angle="16.37" />
        <move id="6" angle="19.47" />
        <move id="7" angle="19.47" />
        <move id="8" angle="-42.88" />
        <move id="9" angle="-42.88" />
        <move id="10" angle="23.4" />
        <move id="11" angle="23.4" />
        <move id="12" angle="16.37" />
        <move id="13" angle="-16.37" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-16.78" />
        <move id="5" angle="16.78" />
        <move id="6" angle="19.21" />
        <move id="7" angle="19.21" />
        <move id="8" angle="-42.29" />
        <move id="9" angle="-42.29" />
        <move id="10" angle="23.08" />
        <move id="11" angle="23.08" />
        <move id="12" angle="16.78" />
        <move id="13" angle="-16.78" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.02" />
        <move id="5" angle="17.02" />
        <move id="6" angle="19.04" />
        <move id="7" angle="19.04" />
        <move id="8" angle="-41.92" />
        <move id="9" angle="-41.92" />
        <move id="10" angle="22.88" />
        <move id="11" angle="22.88" />
        <move id="12" angle="17.02" />
        <move id="13" angle="-17.02" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.1" />
        <move id="6" angle="18.99" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="22.81" />
        <move id="11" angle="22.81" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.2" />
        <move id="6" angle="18.99" />
        <move id="7" angle="19.79" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-43.28" />
        <move id="10" angle="22.81" />
        <move id="11" angle="23.5" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.2" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.47" />
        <move id="6" angle="18.99" />
        <move id="7" angle="21.96" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-47.27" />
        <move id="10" angle="22.81" />
        <move id="11" angle="25.31" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.47" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.9" />
        <move id="6" angle="18.99" />
        <move id="7" angle="24.98" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-52.69" />
        <move id="10" angle="22.81" />
        <move id="11" angle="27.71" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.9" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="18.43" />
        <move id="6" angle="18.99" />
        <move id="7" angle="28.29" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-58.48" />
        <move id="10" angle="22.81" />
        <move id="11" angle="30.18" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-18.43" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19" />
        <move id="6" angle="18.99" />
        <move id="7" angle="31.4" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-63.75" />
        <move id="10" angle="22.81" />
        <move id="11" angle="32.34" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.5" />
        <move id="6" angle="18.99" />
        <move id="7" angle="33.93" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-67.9" />
        <move id="10" angle="22.81" />
        <move id="11" angle="33.98" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.5" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.86" />
        <move id="6" angle="18.99" />
        <move id="7" angle="35.57" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-70.54" />
        <move id="10" angle="22.81" />
        <move id="11" angle="34.98" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="36.13" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-71.45" />
        <move id="10" angle="22.81" />
        <move id="11" angle="35.31" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="36.66" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-71.28" />
        <move id="10" angle="22.81" />
        <move id="11" angle="34.63" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="38.09" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-70.73" />
        <move id="10" angle="22.81" />
        <move id="11" angle="32.64" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="40.1" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-69.64" />
        <move id="10" angle="22.81" />
        <move id="11" angle="29.54" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="42.25" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-67.96" />
        <move id="10" angle="22.81" />
        <move id="11" angle="25.71" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="44.13" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-65.82" />
        <move id="10" angle="22.81" />
        <move id="11" angle="21.69" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="45.5" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-63.64" />
        <move id="10" angle="22.81" />
        <move id="11" angle="18.14" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="46.3" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-61.98" />
        <move id="10" angle="22.81" />
        <move id="11" angle="15.68" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.98" />
        <move id="6" angle="18.99" />
        <move id="7" angle="46.55" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-61.36" />
        <move id="10" angle="22.81" />
        <move id="11" angle="14.81" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.98" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.86" />
        <move id="6" angle="18.99" />
        <move id="7" angle="46" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-60.35" />
        <move id="10" angle="22.81" />
        <move id="11" angle="14.35" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19.5" />
        <move id="6" angle="18.99" />
        <move id="7" angle="44.38" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-57.38" />
        <move id="10" angle="22.81" />
        <move id="11" angle="13" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19.5" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="19" />
        <move id="6" angle="18.99" />
        <move id="7" angle="41.83" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-52.65" />
        <move id="10" angle="22.81" />
        <move id="11" angle="10.81" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-19" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="18.43" />
        <move id="6" angle="18.99" />
        <move id="7" angle="38.58" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-46.48" />
        <move id="10" angle="22.81" />
        <move id="11" angle="7.9" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-18.43" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.9" />
        <move id="6" angle="18.99" />
        <move id="7" angle="34.95" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-39.44" />
        <move id="10" angle="22.81" />
        <move id="11" angle="4.49" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.9" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.47" />
        <move id="6" angle="18.99" />
        <move id="7" angle="31.38" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-32.39" />
        <move id="10" angle="22.81" />
        <move id="11" angle="1.01" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.47" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.2" />
        <move id="6" angle="18.99" />
        <move id="7" angle="28.58" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-26.75" />
        <move id="10" angle="22.81" />
        <move id="11" angle="-1.83" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.2" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-17.1" />
        <move id="5" angle="17.1" />
        <move id="6" angle="18.99" />
        <move id="7" angle="27.48" />
        <move id="8" angle="-41.8" />
        <move id="9" angle="-24.5" />
        <move id="10" angle="22.81" />
        <move id="11" angle="-2.98" />
        <move id="12" angle="17.1" />
        <move id="13" angle="-17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-16.94" />
        <move id="5" angle="16.94" />
        <move id="6" angle="19.02" />
        <move id="7" angle="27.68" />
        <move id="8" angle="-42.06" />
        <move id="9" angle="-25.08" />
        <move id="10" angle="23.04" />
        <move id="11" angle="-2.59" />
        <move id="12" angle="16.94" />
        <move id="13" angle="-16.94" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-16.45" />
        <move id="5" angle="16.45" />
        <move id="6" angle="19.1" />
        <move id="7" angle="28.24" />
        <move id="8" angle="-42.81" />
        <move id="9" angle="-26.74" />
        <move id="10" angle="23.71" />
        <move id="11" angle="-1.49" />
        <move id="12" angle="16.45" />
        <move id="13" angle="-16.45" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-15.64" />
        <move id="5" angle="15.64" />
        <move id="6" angle="19.19" />
        <move id="7" angle="29.03" />
        <move id="8" angle="-43.95" />
        <move id="9" angle="-29.22" />
        <move id="10" angle="24.76" />
        <move id="11" angle="0.18" />
        <move id="12" angle="15.64" />
        <move id="13" angle="-15.64" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.51" />
        <move id="5" angle="14.51" />
        <move id="6" angle="19.25" />
        <move id="7" angle="29.93" />
        <move id="8" angle="-45.37" />
        <move id="9" angle="-32.2" />
        <move id="10" angle="26.13" />
        <move id="11" angle="2.27" />
        <move id="12" angle="14.51" />
        <move id="13" angle="-14.51" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-13.09" />
        <move id="5" angle="13.09" />
        <move id="6" angle="19.2" />
        <move id="7" angle="30.79" />
        <move id="8" angle="-46.92" />
        <move id="9" angle="-35.41" />
        <move id="10" angle="27.72" />
        <move id="11" angle="4.62" />
        <move id="12" angle="13.09" />
        <move id="13" angle="-13.09" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-11.39" />
        <move id="5" angle="11.39" />
        <move id="6" angle="19" />
        <move id="7" angle="31.52" />
        <move id="8" angle="-48.44" />
        <move id="9" angle="-38.61" />
        <move id="10" angle="29.44" />
        <move id="11" angle="7.09" />
        <move id="12" angle="11.39" />
        <move id="13" angle="-11.39" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-9.44" />
        <move id="5" angle="9.44" />
        <move id="6" angle="18.6" />
        <move id="7" angle="32.03" />
        <move id="8" angle="-49.79" />
        <move id="9" angle="-41.63" />
        <move id="10" angle="31.19" />
        <move id="11" angle="9.59" />
        <move id="12" angle="9.44" />
        <move id="13" angle="-9.44" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-7.28" />
        <move id="5" angle="7.28" />
        <move id="6" angle="17.96" />
        <move id="7" angle="32.28" />
        <move id="8" angle="-50.85" />
        <move id="9" angle="-44.31" />
        <move id="10" angle="32.89" />
        <move id="11" angle="12.03" />
        <move id="12" angle="7.28" />
        <move id="13" angle="-7.28" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-4.95" />
        <move id="5" angle="4.95" />
        <move id="6" angle="17.06" />
        <move id="7" angle="32.23" />
        <move id="8" angle="-51.49" />
        <move id="9" angle="-46.57" />
        <move id="10" angle="34.43" />
        <move id="11" angle="14.34" />
        <move id="12" angle="4.95" />
        <move id="13" angle="-4.95" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-2.51" />
        <move id="5" angle="2.51" />
        <move id="6" angle="15.91" />
        <move id="7" angle="31.86" />
        <move id="8" angle="-51.66" />
        <move id="9" angle="-48.31" />
        <move id="10" angle="35.75" />
        <move id="11" angle="16.45" />
        <move id="12" angle="2.51" />
        <move id="13" angle="-2.51" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="0" />
        <move id="5" angle="0" />
        <move id="6" angle="14.51" />
        <move id="7" angle="31.19" />
        <move id="8" angle="-51.3" />
        <move id="9" angle="-49.5" />
        <move id="10" angle="36.8" />
        <move id="11" angle="18.31" />
        <move id="12" angle="0" />
        <move id="13" angle="0" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="2.51" />
        <move id="5" angle="-2.51" />
        <move id="6" angle="12.88" />
        <move id="7" angle="30.24" />
        <move id="8" angle="-50.39" />
        <move id="9" angle="-50.13" />
        <move id="10" angle="37.51" />
        <move id="11" angle="19.89" />
        <move id="12" angle="-2.51" />
        <move id="13" angle="2.51" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="4.95" />
        <move id="5" angle="-4.95" />
        <move id="6" angle="11.07" />
        <move id="7" angle="29.05" />
        <move id="8" angle="-48.96" />
        <move id="9" angle="-50.21" />
        <move id="10" angle="37.88" />
        <move id="11" angle="21.16" />
        <move id="12" angle="-4.95" />
        <move id="13" angle="4.95" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="7.28" />
        <move id="5" angle="-7.28" />
        <move id="6" angle="9.13" />
        <move id="7" angle="27.68" />
        <move id="8" angle="-47.04" />
        <move id="9" angle="-49.79" />
        <move id="10" angle="37.91" />
        <move id="11" angle="22.11" />
        <move id="12" angle="-7.28" />
        <move id="13" angle="7.28" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="9.44" />
        <move id="5" angle="-9.44" />
        <move id="6" angle="7.11" />
        <move id="7" angle="26.2" />
        <move id="8" angle="-44.71" />
        <move id="9" angle="-48.96" />
        <move id="10" angle="37.61" />
        <move id="11" angle="22.76" />
        <move id="12" angle="-9.44" />
        <move id="13" angle="9.44" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="11.39" />
        <move id="5" angle="-11.39" />
        <move id="6" angle="5.07" />
        <move id="7" angle="24.67" />
        <move id="8" angle="-42.1" />
        <move id="9" angle="-47.8" />
        <move id="10" angle="37.03" />
        <move id="11" angle="23.13" />
        <move id="12" angle="-11.39" />
        <move id="13" angle="11.39" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="13.09" />
        <move id="5" angle="-13.09" />
        <move id="6" angle="3.09" />
        <move id="7" angle="23.18" />
        <move id="8" angle="-39.34" />
        <move id="9" angle="-46.46" />
        <move id="10" angle="36.25" />
        <move id="11" angle="23.27" />
        <move id="12" angle="-13.09" />
        <move id="13" angle="13.09" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="14.51" />
        <move id="5" angle="-14.51" />
        <move id="6" angle="1.25" />
        <move id="7" angle="21.82" />
        <move id="8" angle="-36.6" />
        <move id="9" angle="-45.07" />
        <move id="10" angle="35.35" />
        <move id="11" angle="23.25" />
        <move id="12" angle="-14.51" />
        <move id="13" angle="14.51" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="15.64" />
        <move id="5" angle="-15.64" />
        <move id="6" angle="-0.35" />
        <move id="7" angle="20.65" />
        <move id="8" angle="-34.1" />
        <move id="9" angle="-43.77" />
        <move id="10" angle="34.45" />
        <move id="11" angle="23.13" />
        <move id="12" angle="-15.64" />
        <move id="13" angle="15.64" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="16.45" />
        <move id="5" angle="-16.45" />
        <move id="6" angle="-1.6" />
        <move id="7" angle="19.75" />
        <move id="8" angle="-32.07" />
        <move id="9" angle="-42.72" />
        <move id="10" angle="33.67" />
        <move id="11" angle="22.98" />
        <move id="12" angle="-16.45" />
        <move id="13" angle="16.45" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="16.94" />
        <move id="5" angle="-16.94" />
        <move id="6" angle="-2.4" />
        <move id="7" angle="19.18" />
        <move id="8" angle="-30.73" />
        <move id="9" angle="-42.04" />
        <move id="10" angle="33.13" />
        <move id="11" angle="22.86" />
        <move id="12" angle="-16.94" />
        <move id="13" angle="16.94" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.1" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="-2.68" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-30.26" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="32.94" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.1" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.2" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="-1.49" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-32.58" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="34.06" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.2" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.47" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="1.6" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-38.46" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="36.86" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.47" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.9" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="5.65" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-45.95" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="40.3" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.9" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="18.43" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="9.88" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-53.51" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="43.64" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-18.43" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="13.74" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-60.17" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="46.43" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.5" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="16.82" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-65.3" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="48.48" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.5" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.86" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="18.8" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-68.52" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="49.72" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.86" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="19.49" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-69.61" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="50.12" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="20.82" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-70.14" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="49.32" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="24.52" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-71.31" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="46.79" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="29.72" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-72.13" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="42.41" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="35.26" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-71.68" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="36.41" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="40.05" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-69.67" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="29.63" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="43.41" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-66.73" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="23.31" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="45.26" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-64.08" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="18.82" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.98" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="45.82" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-63.01" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="17.19" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.98" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.86" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="45.28" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-62.02" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="16.73" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.86" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19.5" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="43.71" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-59.09" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="15.39" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19.5" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="19" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="41.23" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-54.45" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="13.21" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-19" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="18.43" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="38.09" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-48.44" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="10.35" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-18.43" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.9" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="34.59" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-41.63" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="7.04" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.9" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.47" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="31.21" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-34.92" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="3.71" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.47" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.2" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="28.61" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-29.68" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="1.07" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.2" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="17.1" />
        <move id="5" angle="-17.1" />
        <move id="6" angle="27.61" />
        <move id="7" angle="18.99" />
        <move id="8" angle="-27.63" />
        <move id="9" angle="-41.8" />
        <move id="10" angle="0.02" />
        <move id="11" angle="22.81" />
        <move id="12" angle="-17.1" />
        <move id="13" angle="17.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="16.95" />
        <move id="5" angle="-16.95" />
        <move id="6" angle="27.76" />
        <move id="7" angle="19.02" />
        <move id="8" angle="-28.1" />
        <move id="9" angle="-42.04" />
        <move id="10" angle="0.34" />
        <move id="11" angle="23.02" />
        <move id="12" angle="-16.95" />
        <move id="13" angle="16.95" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="16.5" />
        <move id="5" angle="-16.5" />
        <move id="6" angle="28.19" />
        <move id="7" angle="19.09" />
        <move id="8" angle="-29.46" />
        <move id="9" angle="-42.72" />
        <move id="10" angle="1.27" />
        <move id="11" angle="23.63" />
        <move id="12" angle="-16.5" />
        <move id="13" angle="16.5" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="15.76" />
        <move id="5" angle="-15.76" />
        <move id="6" angle="28.82" />
        <move id="7" angle="19.18" />
        <move id="8" angle="-31.52" />
        <move id="9" angle="-43.79" />
        <move id="10" angle="2.7" />
        <move id="11" angle="24.6" />
        <move id="12" angle="-15.76" />
        <move id="13" angle="15.76" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="14.73" />
        <move id="5" angle="-14.73" />
        <move id="6" angle="29.54" />
        <move id="7" angle="19.24" />
        <move id="8" angle="-34.06" />
        <move id="9" angle="-45.11" />
        <move id="10" angle="4.52" />
        <move id="11" angle="25.87" />
        <move id="12" angle="-14.73" />
        <move id="13" angle="14.73" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="13.43" />
        <move id="5" angle="-13.43" />
        <move id="6" angle="30.25" />
        <move id="7" angle="19.22" />
        <move id="8" angle="-36.84" />
        <move id="9" angle="-46.58" />
        <move id="10" angle="6.59" />
        <move id="11" angle="27.35" />
        <move id="12" angle="-13.43" />
        <move id="13" angle="13.43" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="11.88" />
        <move id="5" angle="-11.88" />
        <move id="6" angle="30.86" />
        <move id="7" angle="19.07" />
        <move id="8" angle="-39.68" />
        <move id="9" angle="-48.04" />
        <move id="10" angle="8.82" />
        <move id="11" angle="28.97" />
        <move id="12" angle="-11.88" />
        <move id="13" angle="11.88" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="10.1" />
        <move id="5" angle="-10.1" />
        <move id="6" angle="31.3" />
        <move id="7" angle="18.75" />
        <move id="8" angle="-42.39" />
        <move id="9" angle="-49.38" />
        <move id="10" angle="11.1" />
        <move id="11" angle="30.63" />
        <move id="12" angle="-10.1" />
        <move id="13" angle="10.1" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="8.13" />
        <move id="5" angle="-8.13" />
        <move id="6" angle="31.52" />
        <move id="7" angle="18.23" />
        <move id="8" angle="-44.87" />
        <move id="9" angle="-50.49" />
        <move id="10" angle="13.34" />
        <move id="11" angle="32.26" />
        <move id="12" angle="-8.13" />
        <move id="13" angle="8.13" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="6" />
        <move id="5" angle="-6" />
        <move id="6" angle="31.5" />
        <move id="7" angle="17.49" />
        <move id="8" angle="-46.99" />
        <move id="9" angle="-51.26" />
        <move id="10" angle="15.49" />
        <move id="11" angle="33.77" />
        <move id="12" angle="-6" />
        <move id="13" angle="6" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="3.76" />
        <move id="5" angle="-3.76" />
        <move id="6" angle="31.21" />
        <move id="7" angle="16.53" />
        <move id="8" angle="-48.69" />
        <move id="9" angle="-51.64" />
        <move id="10" angle="17.48" />
        <move id="11" angle="35.11" />
        <move id="12" angle="-3.76" />
        <move id="13" angle="3.76" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="1.47" />
        <move id="5" angle="-1.47" />
        <move id="6" angle="30.67" />
        <move id="7" angle="15.35" />
        <move id="8" angle="-49.94" />
        <move id="9" angle="-51.58" />
        <move id="10" angle="19.27" />
        <move id="11" angle="36.22" />
        <move id="12" angle="-1.47" />
        <move id="13" angle="1.47" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-0.83" />
        <move id="5" angle="0.83" />
        <move id="6" angle="29.89" />
        <move id="7" angle="13.99" />
        <move id="8" angle="-50.71" />
        <move id="9" angle="-51.06" />
        <move id="10" angle="20.82" />
        <move id="11" angle="37.07" />
        <move id="12" angle="0.83" />
        <move id="13" angle="-0.83" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-3.08" />
        <move id="5" angle="3.08" />
        <move id="6" angle="28.91" />
        <move id="7" angle="12.48" />
        <move id="8" angle="-51.01" />
        <move id="9" angle="-50.11" />
        <move id="10" angle="22.1" />
        <move id="11" angle="37.63" />
        <move id="12" angle="3.08" />
        <move id="13" angle="-3.08" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-5.23" />
        <move id="5" angle="5.23" />
        <move id="6" angle="27.77" />
        <move id="7" angle="10.86" />
        <move id="8" angle="-50.89" />
        <move id="9" angle="-48.76" />
        <move id="10" angle="23.12" />
        <move id="11" angle="37.9" />
        <move id="12" angle="5.23" />
        <move id="13" angle="-5.23" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-7.23" />
        <move id="5" angle="7.23" />
        <move id="6" angle="26.54" />
        <move id="7" angle="9.18" />
        <move id="8" angle="-50.41" />
        <move id="9" angle="-47.09" />
        <move id="10" angle="23.87" />
        <move id="11" angle="37.91" />
        <move id="12" angle="7.23" />
        <move id="13" angle="-7.23" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-9.04" />
        <move id="5" angle="9.04" />
        <move id="6" angle="25.28" />
        <move id="7" angle="7.51" />
        <move id="8" angle="-49.66" />
        <move id="9" angle="-45.2" />
        <move id="10" angle="24.38" />
        <move id="11" angle="37.69" />
        <move id="12" angle="9.04" />
        <move id="13" angle="-9.04" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-10.62" />
        <move id="5" angle="10.62" />
        <move id="6" angle="24.06" />
        <move id="7" angle="5.9" />
        <move id="8" angle="-48.74" />
        <move id="9" angle="-43.2" />
        <move id="10" angle="24.69" />
        <move id="11" angle="37.3" />
        <move id="12" angle="10.62" />
        <move id="13" angle="-10.62" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-11.95" />
        <move id="5" angle="11.95" />
        <move id="6" angle="22.93" />
        <move id="7" angle="4.44" />
        <move id="8" angle="-47.77" />
        <move id="9" angle="-41.25" />
        <move id="10" angle="24.83" />
        <move id="11" angle="36.81" />
        <move id="12" angle="11.95" />
        <move id="13" angle="-11.95" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-13" />
        <move id="5" angle="13" />
        <move id="6" angle="21.98" />
        <move id="7" angle="3.2" />
        <move id="8" angle="-46.85" />
        <move id="9" angle="-39.49" />
        <move id="10" angle="24.87" />
        <move id="11" angle="36.3" />
        <move id="12" angle="13" />
        <move id="13" angle="-13" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-13.77" />
        <move id="5" angle="13.77" />
        <move id="6" angle="21.25" />
        <move id="7" angle="2.24" />
        <move id="8" angle="-46.1" />
        <move id="9" angle="-38.09" />
        <move id="10" angle="24.86" />
        <move id="11" angle="35.85" />
        <move id="12" angle="13.77" />
        <move id="13" angle="-13.77" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.23" />
        <move id="5" angle="14.23" />
        <move id="6" angle="20.79" />
        <move id="7" angle="1.63" />
        <move id="8" angle="-45.62" />
        <move id="9" angle="-37.18" />
        <move id="10" angle="24.83" />
        <move id="11" angle="35.55" />
        <move id="12" angle="14.23" />
        <move id="13" angle="-14.23" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.38" />
        <move id="6" angle="20.63" />
        <move id="7" angle="1.43" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-36.87" />
        <move id="10" angle="24.81" />
        <move id="11" angle="35.44" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.38" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.46" />
        <move id="6" angle="20.63" />
        <move id="7" angle="2.5" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-38.86" />
        <move id="10" angle="24.81" />
        <move id="11" angle="36.36" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.46" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.7" />
        <move id="6" angle="20.63" />
        <move id="7" angle="5.36" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-44.05" />
        <move id="10" angle="24.81" />
        <move id="11" angle="38.7" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.7" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="15.07" />
        <move id="6" angle="20.63" />
        <move id="7" angle="9.23" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-50.89" />
        <move id="10" angle="24.81" />
        <move id="11" angle="41.66" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-15.07" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="15.52" />
        <move id="6" angle="20.63" />
        <move id="7" angle="13.4" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-57.97" />
        <move id="10" angle="24.81" />
        <move id="11" angle="44.57" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-15.52" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.01" />
        <move id="6" angle="20.63" />
        <move id="7" angle="17.28" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-64.29" />
        <move id="10" angle="24.81" />
        <move id="11" angle="47" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.01" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.45" />
        <move id="6" angle="20.63" />
        <move id="7" angle="20.42" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-69.19" />
        <move id="10" angle="24.81" />
        <move id="11" angle="48.77" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.45" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.75" />
        <move id="6" angle="20.63" />
        <move id="7" angle="22.46" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-72.28" />
        <move id="10" angle="24.81" />
        <move id="11" angle="49.83" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.75" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="23.16" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-73.33" />
        <move id="10" angle="24.81" />
        <move id="11" angle="50.17" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="24.59" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-73.77" />
        <move id="10" angle="24.81" />
        <move id="11" angle="49.18" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="28.52" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-74.6" />
        <move id="10" angle="24.81" />
        <move id="11" angle="46.09" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="33.98" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-74.78" />
        <move id="10" angle="24.81" />
        <move id="11" angle="40.8" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="39.66" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-73.33" />
        <move id="10" angle="24.81" />
        <move id="11" angle="33.67" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="44.36" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-70.05" />
        <move id="10" angle="24.81" />
        <move id="11" angle="25.69" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="47.44" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-65.76" />
        <move id="10" angle="24.81" />
        <move id="11" angle="18.31" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="48.97" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-62.04" />
        <move id="10" angle="24.81" />
        <move id="11" angle="13.07" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.86" />
        <move id="6" angle="20.63" />
        <move id="7" angle="49.4" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-60.56" />
        <move id="10" angle="24.81" />
        <move id="11" angle="11.16" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.86" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.75" />
        <move id="6" angle="20.63" />
        <move id="7" angle="48.82" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-59.54" />
        <move id="10" angle="24.81" />
        <move id="11" angle="10.72" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.75" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.45" />
        <move id="6" angle="20.63" />
        <move id="7" angle="47.14" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-56.55" />
        <move id="10" angle="24.81" />
        <move id="11" angle="9.41" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.45" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="16.01" />
        <move id="6" angle="20.63" />
        <move id="7" angle="44.49" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-51.77" />
        <move id="10" angle="24.81" />
        <move id="11" angle="7.28" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-16.01" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="15.52" />
        <move id="6" angle="20.63" />
        <move id="7" angle="41.12" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-45.53" />
        <move id="10" angle="24.81" />
        <move id="11" angle="4.41" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-15.52" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="15.07" />
        <move id="6" angle="20.63" />
        <move id="7" angle="37.34" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-38.36" />
        <move id="10" angle="24.81" />
        <move id="11" angle="1.01" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-15.07" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.7" />
        <move id="6" angle="20.63" />
        <move id="7" angle="33.63" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-31.11" />
        <move id="10" angle="24.81" />
        <move id="11" angle="-2.51" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.7" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.46" />
        <move id="6" angle="20.63" />
        <move id="7" angle="30.68" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-25.25" />
        <move id="10" angle="24.81" />
        <move id="11" angle="-5.43" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.46" />
    </slot>
    <slot delta="0.04">
        <move id="4" angle="-14.38" />
        <move id="5" angle="14.38" />
        <move id="6" angle="20.63" />
        <move id="7" angle="29.5" />
        <move id="8" angle="-45.45" />
        <move id="9" angle="-22.87" />
        <move id="10" angle="24.81" />
        <move id="11" angle="-6.63" />
        <move id="12" angle="14.38" />
        <move id="13" angle="-14.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="-13.72" />
        <move id="5" angle="13.72" />
        <move id="6" angle="20.36" />
        <move id="7" angle="30.04" />
        <move id="8" angle="-45.91" />
        <move id="9" angle="-24.94" />
        <move id="10" angle="25.56" />
        <move id="11" angle="-5.1" />
        <move id="12" angle="13.72" />
        <move id="13" angle="-13.72" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="-11.8" />
        <move id="5" angle="11.8" />
        <move id="6" angle="19.4" />
        <move id="7" angle="31.07" />
        <move id="8" angle="-46.95" />
        <move id="9" angle="-29.86" />
        <move id="10" angle="27.55" />
        <move id="11" angle="-1.21" />
        <move id="12" angle="11.8" />
        <move id="13" angle="-11.8" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="-8.78" />
        <move id="5" angle="8.78" />
        <move id="6" angle="17.49" />
        <move id="7" angle="31.58" />
        <move id="8" angle="-47.67" />
        <move id="9" angle="-35.33" />
        <move id="10" angle="30.18" />
        <move id="11" angle="3.75" />
        <move id="12" angle="8.78" />
        <move id="13" angle="-8.78" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="-4.95" />
        <move id="5" angle="4.95" />
        <move id="6" angle="14.42" />
        <move id="7" angle="30.94" />
        <move id="8" angle="-47.04" />
        <move id="9" angle="-39.66" />
        <move id="10" angle="32.62" />
        <move id="11" angle="8.73" />
        <move id="12" angle="4.95" />
        <move id="13" angle="-4.95" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="-0.72" />
        <move id="5" angle="0.72" />
        <move id="6" angle="10.17" />
        <move id="7" angle="28.96" />
        <move id="8" angle="-44.29" />
        <move id="9" angle="-41.95" />
        <move id="10" angle="34.12" />
        <move id="11" angle="12.99" />
        <move id="12" angle="0.72" />
        <move id="13" angle="-0.72" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="3.46" />
        <move id="5" angle="-3.46" />
        <move id="6" angle="4.92" />
        <move id="7" angle="25.85" />
        <move id="8" angle="-39.05" />
        <move id="9" angle="-41.9" />
        <move id="10" angle="34.12" />
        <move id="11" angle="16.05" />
        <move id="12" angle="-3.46" />
        <move id="13" angle="3.46" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="7.14" />
        <move id="5" angle="-7.14" />
        <move id="6" angle="-0.97" />
        <move id="7" angle="22.14" />
        <move id="8" angle="-31.41" />
        <move id="9" angle="-39.86" />
        <move id="10" angle="32.37" />
        <move id="11" angle="17.72" />
        <move id="12" angle="-7.14" />
        <move id="13" angle="7.14" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="9.99" />
        <move id="5" angle="-9.99" />
        <move id="6" angle="-7.1" />
        <move id="7" angle="18.54" />
        <move id="8" angle="-21.87" />
        <move id="9" angle="-36.73" />
        <move id="10" angle="28.97" />
        <move id="11" angle="18.19" />
        <move id="12" angle="-9.99" />
        <move id="13" angle="9.99" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="11.77" />
        <move id="5" angle="-11.77" />
        <move id="6" angle="-12.95" />
        <move id="7" angle="15.87" />
        <move id="8" angle="-11.43" />
        <move id="9" angle="-33.89" />
        <move id="10" angle="24.38" />
        <move id="11" angle="18.01" />
        <move id="12" angle="-11.77" />
        <move id="13" angle="11.77" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="12.38" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="-16.49" />
        <move id="7" angle="14.88" />
        <move id="8" angle="-4.45" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="20.94" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-12.38" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="12.84" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="-9.45" />
        <move id="7" angle="14.88" />
        <move id="8" angle="-24.06" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="33.52" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-12.84" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="13.85" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="-5.6" />
        <move id="7" angle="14.88" />
        <move id="8" angle="-41.52" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="47.12" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-13.85" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="14.42" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="-5.03" />
        <move id="7" angle="14.88" />
        <move id="8" angle="-47.58" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="52.61" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-14.42" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0" />
        <move id="4" angle="15.24" />
        <move id="6" angle="-2.83" />
        <move id="8" angle="-55.26" />
        <move id="10" angle="50.76" />
        <move id="12" angle="-15.24" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0" />
        <move id="4" angle="17.21" />
        <move id="6" angle="2.48" />
        <move id="8" angle="-73.79" />
        <move id="10" angle="46.3" />
        <move id="12" angle="-17.21" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0" />
        <move id="4" angle="19.18" />
        <move id="6" angle="7.8" />
        <move id="8" angle="-92.32" />
        <move id="10" angle="41.85" />
        <move id="12" angle="-19.18" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0" />
        <move id="4" angle="20" />
        <move id="6" angle="10" />
        <move id="8" angle="-100" />
        <move id="10" angle="40" />
        <move id="12" angle="-20" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0.07" />
        <move id="4" angle="19.19" />
        <move id="6" angle="13.81" />
        <move id="8" angle="-103.95" />
        <move id="10" angle="29.88" />
        <move id="12" angle="-17.07" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0.25" />
        <move id="4" angle="17.23" />
        <move id="6" angle="23.01" />
        <move id="8" angle="-113.5" />
        <move id="10" angle="5.46" />
        <move id="12" angle="-10" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0.43" />
        <move id="4" angle="15.26" />
        <move id="6" angle="32.2" />
        <move id="8" angle="-123.04" />
        <move id="10" angle="-18.97" />
        <move id="12" angle="-2.93" />
    </slot>
    <slot delta="0.1">
        <move id="2" angle="0.5" />
        <move id="4" angle="14.45" />
        <move id="6" angle="36.01" />
        <move id="8" angle="-126.99" />
        <move id="10" angle="-29.09" />
        <move id="12" angle="0" />
    </slot>
    <slot delta="0.1109753807903071">
        <move id="2" angle="-21.501941047331176" />
        <move id="4" angle="-2.5116136316416986" />
        <move id="6" angle="79.98714115530632" />
        <move id="8" angle="-84.56854510846227" />
        <move id="10" angle="17.184215661512095" />
        <move id="12" angle="-2.1174318288994" />
    </slot>
    <slot delta="0.10855414120058425">
        <move id="2" angle="-28.28225079943336" />
        <move id="4" angle="1.5747360072147472" />
        <move id="6" angle="90.52520727285199" />
        <move id="8" angle="-77.74492410170382" />
        <move id="10" angle="22.68390213077923" />
        <move id="12" angle="-2.1174318288994" />
    </slot>
    <slot delta="0.06333234436143384">
        <move id="2" angle="-24.399252135131267" />
        <move id="4" angle="2.2253534701558753" />
        <move id="6" angle="93.1303956319888" />
        <move id="8" angle="-72.95087955116834" />
        <move id="10" angle="26.010781408908908" />
        <move id="12" angle="-2.1174318288994" />
    </slot>
    <slot delta="0.06371980627326042">
        <move id="2" angle="-25.92614037197484" />
        <move id="4" angle="1.8753534701558752" />
        <move id="6" angle="89.93645765293708" />
        <move id="8" angle="-76.47589242546488" />
        <move id="10" angle="29.96817476916804" />
        <move id="12" angle="-2.1174318288994" />
    </slot>
    <slot delta="0.6">
        <move id="2" angle="0" />
        <move id="4" angle="8.13" />
        <move id="6" angle="47.32" />
        <move id="8" angle="-39.62" />
        <move id="10" angle="-7.7" />
        <move id="12" angle="-8.13" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="7.8" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="41.47" />
        <move id="7" angle="14.88" />
        <move id="8" angle="-28.88" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="-12.58" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-7.8" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="7.21" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="25.58" />
        <move id="7" angle="14.88" />
        <move id="8" angle="1" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="-27.62" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-7.21" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.1">
        <move id="4" angle="6.95" />
        <move id="5" angle="-12.38" />
        <move id="6" angle="24.72" />
        <move id="7" angle="14.88" />
        <move id="8" angle="1" />
        <move id="9" angle="-32.72" />
        <move id="10" angle="-26.76" />
        <move id="11" angle="17.85" />
        <move id="12" angle="-6.95" />
        <move id="13" angle="12.38" />
    </slot>
    <slot delta="0.2">
        <move id="4" angle="6.03" />
        <move id="5" angle="-11.49" />
        <move id="6" angle="23.7" />
        <move id="7" angle="14.15" />
        <move id="8" angle="1" />
        <move id="9" angle="-34.01" />
        <move id="10" angle="-25.74" />
        <move id="11" angle="19.86" />
        <move id="12" angle="-6.03" />
        <move id="13" angle="11.49" />
    </slot>
    <slot delta="0.2">
        <move id="4" angle="3.6" />
        <move id="5" angle="-9.12" />
        <move id="6" angle="20.9" />
        <move id="7" angle="11.59" />
        <move id="8" angle="1" />
        <move id="9" angle="-35.98" />
        <move id="10" angle="-22.94" />
        <move id="11" angle="24.39" />
        <move id="12" angle="-3.6" />
        <move id="13" angle="9.12" />
    </slot>
    <slot delta="0.2">
        <move id="4" angle="0.58" />
        <move id="5" angle="-6.15" />
        <move id="6" angle="25.26" />
        <move id="7" angle="7.28" />
        <move id="8" angle="-15.75" />
        <move id="9" angle="-35.89" />
        <move id="10" angle="-9.52" />
        <move id="11" angle="28.61" />
        <move id="12" angle="-0.58" />
        <move id="13" angle="6.15" />
    </slot>
    <slot delta="0.2">
        <move id="4" angle="-1.86" />
        <move id="5" angle="-3.72" />
        <move id="6" angle="26.54" />
        <move id="7" angle="2.9" />
        <move id="8" angle="-25.57" />
        <move id="9" angle="-33.76" />
        <move id="10" angle="-0.97" />
        <move id="11" angle="30.86" />
        <move id="12" angle="1.86" />
        <move id="13" angle="3.72" />
    </slot>
    <slot delta="0.2">
        <move id="4" angle="-2.79" />
        <move id="5" angle="-2.79" />
        <move id="6" angle="26.38" />
        <move id="7" angle="1.01" />
        <move id="8" angle="-27.98" />
        <move id="9" angle="-32.41" />
        <move id="10" angle="1.6" />
        <move id="11" angle="31.41" />
        <move id="12" angle="2.79" />
        <move id="13" angle="2.79" />
    </slot>
</behavior>
