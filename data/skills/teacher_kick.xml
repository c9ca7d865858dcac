<?xml version="1.0" encoding="utf-8"?>
<behavior description="teacher kick" auto_head="0" ksobi_start_pose="-0.2750,-0.0550,0" ksobi_plant_keyframe="138" ksobi_kick_keyframe="180">
    <slot delta="0.300">   <!-- 0: stance -->
        <move id="4" angle="0.00"/> <move id="6" angle="24.06"/> <move id="8" angle="-53.06"/> <move id="10" angle="29.00"/> <move id="12" angle="0.00"/>
        <move id="5" angle="-0.00"/> <move id="7" angle="24.06"/> <move id="9" angle="-53.06"/> <move id="11" angle="29.00"/> <move id="13" angle="-0.00"/>
        <move id="14" angle="-90.00"/> <move id="15" angle="-90.00"/> <move id="16" angle="10.00"/> <move id="17" angle="10.00"/>
    </slot>
    <slot delta="0.040">   <!-- 1: step 1: weight onto the left foot (1/22) -->
        <move id="4" angle="-0.09"/> <move id="6" angle="24.06"/> <move id="8" angle="-53.06"/> <move id="10" angle="29.00"/> <move id="12" angle="0.09"/>
        <move id="5" angle="0.09"/> <move id="7" angle="24.06"/> <move id="9" angle="-53.06"/> <move id="11" angle="29.00"/> <move id="13" angle="-0.09"/>
    </slot>
    <slot delta="0.040">   <!-- 2: step 1: weight onto the left foot (2/22) -->
        <move id="4" angle="-0.36"/> <move id="6" angle="24.05"/> <move id="8" angle="-53.05"/> <move id="10" angle="29.00"/> <move id="12" angle="0.36"/>
        <move id="5" angle="0.36"/> <move id="7" angle="24.05"/> <move id="9" angle="-53.05"/> <move id="11" angle="29.00"/> <move id="13" angle="-0.36"/>
    </slot>
    <slot delta="0.040">   <!-- 3: step 1: weight onto the left foot (3/22) -->
        <move id="4" angle="-0.80"/> <move id="6" angle="24.05"/> <move id="8" angle="-53.04"/> <move id="10" angle="28.99"/> <move id="12" angle="0.80"/>
        <move id="5" angle="0.80"/> <move id="7" angle="24.05"/> <move id="9" angle="-53.04"/> <move id="11" angle="28.99"/> <move id="13" angle="-0.80"/>
    </slot>
    <slot delta="0.040">   <!-- 4: step 1: weight onto the left foot (4/22) -->
        <move id="4" angle="-1.40"/> <move id="6" angle="24.03"/> <move id="8" angle="-52.99"/> <move id="10" angle="28.96"/> <move id="12" angle="1.40"/>
        <move id="5" angle="1.40"/> <move id="7" angle="24.03"/> <move id="9" angle="-52.99"/> <move id="11" angle="28.96"/> <move id="13" angle="-1.40"/>
    </slot>
    <slot delta="0.040">   <!-- 5: step 1: weight onto the left foot (5/22) -->
        <move id="4" angle="-2.15"/> <move id="6" angle="23.99"/> <move id="8" angle="-52.90"/> <move id="10" angle="28.92"/> <move id="12" angle="2.15"/>
        <move id="5" angle="2.15"/> <move id="7" angle="23.99"/> <move id="9" angle="-52.90"/> <move id="11" angle="28.92"/> <move id="13" angle="-2.15"/>
    </slot>
    <slot delta="0.040">   <!-- 6: step 1: weight onto the left foot (6/22) -->
        <move id="4" angle="-3.04"/> <move id="6" angle="23.92"/> <move id="8" angle="-52.75"/> <move id="10" angle="28.83"/> <move id="12" angle="3.04"/>
        <move id="5" angle="3.04"/> <move id="7" angle="23.92"/> <move id="9" angle="-52.75"/> <move id="11" angle="28.83"/> <move id="13" angle="-3.04"/>
    </slot>
    <slot delta="0.040">   <!-- 7: step 1: weight onto the left foot (7/22) -->
        <move id="4" angle="-4.04"/> <move id="6" angle="23.81"/> <move id="8" angle="-52.51"/> <move id="10" angle="28.70"/> <move id="12" angle="4.04"/>
        <move id="5" angle="4.04"/> <move id="7" angle="23.81"/> <move id="9" angle="-52.51"/> <move id="11" angle="28.70"/> <move id="13" angle="-4.04"/>
    </slot>
    <slot delta="0.040">   <!-- 8: step 1: weight onto the left foot (8/22) -->
        <move id="4" angle="-5.14"/> <move id="6" angle="23.65"/> <move id="8" angle="-52.16"/> <move id="10" angle="28.51"/> <move id="12" angle="5.14"/>
        <move id="5" angle="5.14"/> <move id="7" angle="23.65"/> <move id="9" angle="-52.16"/> <move id="11" angle="28.51"/> <move id="13" angle="-5.14"/>
    </slot>
    <slot delta="0.040">   <!-- 9: step 1: weight onto the left foot (9/22) -->
        <move id="4" angle="-6.31"/> <move id="6" angle="23.45"/> <move id="8" angle="-51.70"/> <move id="10" angle="28.25"/> <move id="12" angle="6.31"/>
        <move id="5" angle="6.31"/> <move id="7" angle="23.45"/> <move id="9" angle="-51.70"/> <move id="11" angle="28.25"/> <move id="13" angle="-6.31"/>
    </slot>
    <slot delta="0.040">   <!-- 10: step 1: weight onto the left foot (10/22) -->
        <move id="4" angle="-7.52"/> <move id="6" angle="23.19"/> <move id="8" angle="-51.12"/> <move id="10" angle="27.93"/> <move id="12" angle="7.52"/>
        <move id="5" angle="7.52"/> <move id="7" angle="23.19"/> <move id="9" angle="-51.12"/> <move id="11" angle="27.93"/> <move id="13" angle="-7.52"/>
    </slot>
    <slot delta="0.040">   <!-- 11: step 1: weight onto the left foot (11/22) -->
        <move id="4" angle="-8.75"/> <move id="6" angle="22.87"/> <move id="8" angle="-50.41"/> <move id="10" angle="27.54"/> <move id="12" angle="8.75"/>
        <move id="5" angle="8.75"/> <move id="7" angle="22.87"/> <move id="9" angle="-50.41"/> <move id="11" angle="27.54"/> <move id="13" angle="-8.75"/>
    </slot>
    <slot delta="0.040">   <!-- 12: step 1: weight onto the left foot (12/22) -->
        <move id="4" angle="-9.97"/> <move id="6" angle="22.50"/> <move id="8" angle="-49.58"/> <move id="10" angle="27.09"/> <move id="12" angle="9.97"/>
        <move id="5" angle="9.97"/> <move id="7" angle="22.50"/> <move id="9" angle="-49.58"/> <move id="11" angle="27.09"/> <move id="13" angle="-9.97"/>
    </slot>
    <slot delta="0.040">   <!-- 13: step 1: weight onto the left foot (13/22) -->
        <move id="4" angle="-11.16"/> <move id="6" angle="22.08"/> <move id="8" angle="-48.65"/> <move id="10" angle="26.58"/> <move id="12" angle="11.16"/>
        <move id="5" angle="11.16"/> <move id="7" angle="22.08"/> <move id="9" angle="-48.65"/> <move id="11" angle="26.58"/> <move id="13" angle="-11.16"/>
    </slot>
    <slot delta="0.040">   <!-- 14: step 1: weight onto the left foot (14/22) -->
        <move id="4" angle="-12.28"/> <move id="6" angle="21.63"/> <move id="8" angle="-47.65"/> <move id="10" angle="26.02"/> <move id="12" angle="12.28"/>
        <move id="5" angle="12.28"/> <move id="7" angle="21.63"/> <move id="9" angle="-47.65"/> <move id="11" angle="26.02"/> <move id="13" angle="-12.28"/>
    </slot>
    <slot delta="0.040">   <!-- 15: step 1: weight onto the left foot (15/22) -->
        <move id="4" angle="-13.33"/> <move id="6" angle="21.16"/> <move id="8" angle="-46.61"/> <move id="10" angle="25.45"/> <move id="12" angle="13.33"/>
        <move id="5" angle="13.33"/> <move id="7" angle="21.16"/> <move id="9" angle="-46.61"/> <move id="11" angle="25.45"/> <move id="13" angle="-13.33"/>
    </slot>
    <slot delta="0.040">   <!-- 16: step 1: weight onto the left foot (16/22) -->
        <move id="4" angle="-14.28"/> <move id="6" angle="20.68"/> <move id="8" angle="-45.56"/> <move id="10" angle="24.88"/> <move id="12" angle="14.28"/>
        <move id="5" angle="14.28"/> <move id="7" angle="20.68"/> <move id="9" angle="-45.56"/> <move id="11" angle="24.88"/> <move id="13" angle="-14.28"/>
    </slot>
    <slot delta="0.040">   <!-- 17: step 1: weight onto the left foot (17/22) -->
        <move id="4" angle="-15.12"/> <move id="6" angle="20.23"/> <move id="8" angle="-44.56"/> <move id="10" angle="24.33"/> <move id="12" angle="15.12"/>
        <move id="5" angle="15.12"/> <move id="7" angle="20.23"/> <move id="9" angle="-44.56"/> <move id="11" angle="24.33"/> <move id="13" angle="-15.12"/>
    </slot>
    <slot delta="0.040">   <!-- 18: step 1: weight onto the left foot (18/22) -->
        <move id="4" angle="-15.82"/> <move id="6" angle="19.82"/> <move id="8" angle="-43.65"/> <move id="10" angle="23.83"/> <move id="12" angle="15.82"/>
        <move id="5" angle="15.82"/> <move id="7" angle="19.82"/> <move id="9" angle="-43.65"/> <move id="11" angle="23.83"/> <move id="13" angle="-15.82"/>
    </slot>
    <slot delta="0.040">   <!-- 19: step 1: weight onto the left foot (19/22) -->
        <move id="4" angle="-16.37"/> <move id="6" angle="19.47"/> <move id="8" angle="-42.88"/> <move id="10" angle="23.40"/> <move id="12" angle="16.37"/>
        <move id="5" angle="16.37"/> <move id="7" angle="19.47"/> <move id="9" angle="-42.88"/> <move id="11" angle="23.40"/> <move id="13" angle="-16.37"/>
    </slot>
    <slot delta="0.040">   <!-- 20: step 1: weight onto the left foot (20/22) -->
        <move id="4" angle="-16.78"/> <move id="6" angle="19.21"/> <move id="8" angle="-42.29"/> <move id="10" angle="23.08"/> <move id="12" angle="16.78"/>
        <move id="5" angle="16.78"/> <move id="7" angle="19.21"/> <move id="9" angle="-42.29"/> <move id="11" angle="23.08"/> <move id="13" angle="-16.78"/>
    </slot>
    <slot delta="0.040">   <!-- 21: step 1: weight onto the left foot (21/22) -->
        <move id="4" angle="-17.02"/> <move id="6" angle="19.04"/> <move id="8" angle="-41.92"/> <move id="10" angle="22.88"/> <move id="12" angle="17.02"/>
        <move id="5" angle="17.02"/> <move id="7" angle="19.04"/> <move id="9" angle="-41.92"/> <move id="11" angle="22.88"/> <move id="13" angle="-17.02"/>
    </slot>
    <slot delta="0.040">   <!-- 22: step 1: weight onto the left foot (22/22) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="-17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 23: step 1: lift the right foot (1/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.20"/> <move id="7" angle="19.79"/> <move id="9" angle="-43.28"/> <move id="11" angle="23.50"/> <move id="13" angle="-17.20"/>
    </slot>
    <slot delta="0.040">   <!-- 24: step 1: lift the right foot (2/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.47"/> <move id="7" angle="21.96"/> <move id="9" angle="-47.27"/> <move id="11" angle="25.31"/> <move id="13" angle="-17.47"/>
    </slot>
    <slot delta="0.040">   <!-- 25: step 1: lift the right foot (3/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.90"/> <move id="7" angle="24.98"/> <move id="9" angle="-52.69"/> <move id="11" angle="27.71"/> <move id="13" angle="-17.90"/>
    </slot>
    <slot delta="0.040">   <!-- 26: step 1: lift the right foot (4/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="18.43"/> <move id="7" angle="28.29"/> <move id="9" angle="-58.48"/> <move id="11" angle="30.18"/> <move id="13" angle="-18.43"/>
    </slot>
    <slot delta="0.040">   <!-- 27: step 1: lift the right foot (5/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.00"/> <move id="7" angle="31.40"/> <move id="9" angle="-63.75"/> <move id="11" angle="32.34"/> <move id="13" angle="-19.00"/>
    </slot>
    <slot delta="0.040">   <!-- 28: step 1: lift the right foot (6/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.50"/> <move id="7" angle="33.93"/> <move id="9" angle="-67.90"/> <move id="11" angle="33.98"/> <move id="13" angle="-19.50"/>
    </slot>
    <slot delta="0.040">   <!-- 29: step 1: lift the right foot (7/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.86"/> <move id="7" angle="35.57"/> <move id="9" angle="-70.54"/> <move id="11" angle="34.98"/> <move id="13" angle="-19.86"/>
    </slot>
    <slot delta="0.040">   <!-- 30: step 1: lift the right foot (8/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="36.13"/> <move id="9" angle="-71.45"/> <move id="11" angle="35.31"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 31: step 1: move it forward (1/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="36.66"/> <move id="9" angle="-71.28"/> <move id="11" angle="34.63"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 32: step 1: move it forward (2/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="38.09"/> <move id="9" angle="-70.73"/> <move id="11" angle="32.64"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 33: step 1: move it forward (3/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="40.10"/> <move id="9" angle="-69.64"/> <move id="11" angle="29.54"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 34: step 1: move it forward (4/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="42.25"/> <move id="9" angle="-67.96"/> <move id="11" angle="25.71"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 35: step 1: move it forward (5/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="44.13"/> <move id="9" angle="-65.82"/> <move id="11" angle="21.69"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 36: step 1: move it forward (6/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="45.50"/> <move id="9" angle="-63.64"/> <move id="11" angle="18.14"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 37: step 1: move it forward (7/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="46.30"/> <move id="9" angle="-61.98"/> <move id="11" angle="15.68"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 38: step 1: move it forward (8/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.98"/> <move id="7" angle="46.55"/> <move id="9" angle="-61.36"/> <move id="11" angle="14.81"/> <move id="13" angle="-19.98"/>
    </slot>
    <slot delta="0.040">   <!-- 39: step 1: put it down (1/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.86"/> <move id="7" angle="46.00"/> <move id="9" angle="-60.35"/> <move id="11" angle="14.35"/> <move id="13" angle="-19.86"/>
    </slot>
    <slot delta="0.040">   <!-- 40: step 1: put it down (2/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.50"/> <move id="7" angle="44.38"/> <move id="9" angle="-57.38"/> <move id="11" angle="13.00"/> <move id="13" angle="-19.50"/>
    </slot>
    <slot delta="0.040">   <!-- 41: step 1: put it down (3/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="19.00"/> <move id="7" angle="41.83"/> <move id="9" angle="-52.65"/> <move id="11" angle="10.81"/> <move id="13" angle="-19.00"/>
    </slot>
    <slot delta="0.040">   <!-- 42: step 1: put it down (4/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="18.43"/> <move id="7" angle="38.58"/> <move id="9" angle="-46.48"/> <move id="11" angle="7.90"/> <move id="13" angle="-18.43"/>
    </slot>
    <slot delta="0.040">   <!-- 43: step 1: put it down (5/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.90"/> <move id="7" angle="34.95"/> <move id="9" angle="-39.44"/> <move id="11" angle="4.49"/> <move id="13" angle="-17.90"/>
    </slot>
    <slot delta="0.040">   <!-- 44: step 1: put it down (6/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.47"/> <move id="7" angle="31.38"/> <move id="9" angle="-32.39"/> <move id="11" angle="1.01"/> <move id="13" angle="-17.47"/>
    </slot>
    <slot delta="0.040">   <!-- 45: step 1: put it down (7/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.20"/> <move id="7" angle="28.58"/> <move id="9" angle="-26.75"/> <move id="11" angle="-1.83"/> <move id="13" angle="-17.20"/>
    </slot>
    <slot delta="0.040">   <!-- 46: step 1: put it down (8/8) -->
        <move id="4" angle="-17.10"/> <move id="6" angle="18.99"/> <move id="8" angle="-41.80"/> <move id="10" angle="22.81"/> <move id="12" angle="17.10"/>
        <move id="5" angle="17.10"/> <move id="7" angle="27.48"/> <move id="9" angle="-24.50"/> <move id="11" angle="-2.98"/> <move id="13" angle="-17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 47: step 2: weight onto the right foot (1/22) -->
        <move id="4" angle="-16.94"/> <move id="6" angle="19.02"/> <move id="8" angle="-42.06"/> <move id="10" angle="23.04"/> <move id="12" angle="16.94"/>
        <move id="5" angle="16.94"/> <move id="7" angle="27.68"/> <move id="9" angle="-25.08"/> <move id="11" angle="-2.59"/> <move id="13" angle="-16.94"/>
    </slot>
    <slot delta="0.040">   <!-- 48: step 2: weight onto the right foot (2/22) -->
        <move id="4" angle="-16.45"/> <move id="6" angle="19.10"/> <move id="8" angle="-42.81"/> <move id="10" angle="23.71"/> <move id="12" angle="16.45"/>
        <move id="5" angle="16.45"/> <move id="7" angle="28.24"/> <move id="9" angle="-26.74"/> <move id="11" angle="-1.49"/> <move id="13" angle="-16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 49: step 2: weight onto the right foot (3/22) -->
        <move id="4" angle="-15.64"/> <move id="6" angle="19.19"/> <move id="8" angle="-43.95"/> <move id="10" angle="24.76"/> <move id="12" angle="15.64"/>
        <move id="5" angle="15.64"/> <move id="7" angle="29.03"/> <move id="9" angle="-29.22"/> <move id="11" angle="0.18"/> <move id="13" angle="-15.64"/>
    </slot>
    <slot delta="0.040">   <!-- 50: step 2: weight onto the right foot (4/22) -->
        <move id="4" angle="-14.51"/> <move id="6" angle="19.25"/> <move id="8" angle="-45.37"/> <move id="10" angle="26.13"/> <move id="12" angle="14.51"/>
        <move id="5" angle="14.51"/> <move id="7" angle="29.93"/> <move id="9" angle="-32.20"/> <move id="11" angle="2.27"/> <move id="13" angle="-14.51"/>
    </slot>
    <slot delta="0.040">   <!-- 51: step 2: weight onto the right foot (5/22) -->
        <move id="4" angle="-13.09"/> <move id="6" angle="19.20"/> <move id="8" angle="-46.92"/> <move id="10" angle="27.72"/> <move id="12" angle="13.09"/>
        <move id="5" angle="13.09"/> <move id="7" angle="30.79"/> <move id="9" angle="-35.41"/> <move id="11" angle="4.62"/> <move id="13" angle="-13.09"/>
    </slot>
    <slot delta="0.040">   <!-- 52: step 2: weight onto the right foot (6/22) -->
        <move id="4" angle="-11.39"/> <move id="6" angle="19.00"/> <move id="8" angle="-48.44"/> <move id="10" angle="29.44"/> <move id="12" angle="11.39"/>
        <move id="5" angle="11.39"/> <move id="7" angle="31.52"/> <move id="9" angle="-38.61"/> <move id="11" angle="7.09"/> <move id="13" angle="-11.39"/>
    </slot>
    <slot delta="0.040">   <!-- 53: step 2: weight onto the right foot (7/22) -->
        <move id="4" angle="-9.44"/> <move id="6" angle="18.60"/> <move id="8" angle="-49.79"/> <move id="10" angle="31.19"/> <move id="12" angle="9.44"/>
        <move id="5" angle="9.44"/> <move id="7" angle="32.03"/> <move id="9" angle="-41.63"/> <move id="11" angle="9.59"/> <move id="13" angle="-9.44"/>
    </slot>
    <slot delta="0.040">   <!-- 54: step 2: weight onto the right foot (8/22) -->
        <move id="4" angle="-7.28"/> <move id="6" angle="17.96"/> <move id="8" angle="-50.85"/> <move id="10" angle="32.89"/> <move id="12" angle="7.28"/>
        <move id="5" angle="7.28"/> <move id="7" angle="32.28"/> <move id="9" angle="-44.31"/> <move id="11" angle="12.03"/> <move id="13" angle="-7.28"/>
    </slot>
    <slot delta="0.040">   <!-- 55: step 2: weight onto the right foot (9/22) -->
        <move id="4" angle="-4.95"/> <move id="6" angle="17.06"/> <move id="8" angle="-51.49"/> <move id="10" angle="34.43"/> <move id="12" angle="4.95"/>
        <move id="5" angle="4.95"/> <move id="7" angle="32.23"/> <move id="9" angle="-46.57"/> <move id="11" angle="14.34"/> <move id="13" angle="-4.95"/>
    </slot>
    <slot delta="0.040">   <!-- 56: step 2: weight onto the right foot (10/22) -->
        <move id="4" angle="-2.51"/> <move id="6" angle="15.91"/> <move id="8" angle="-51.66"/> <move id="10" angle="35.75"/> <move id="12" angle="2.51"/>
        <move id="5" angle="2.51"/> <move id="7" angle="31.86"/> <move id="9" angle="-48.31"/> <move id="11" angle="16.45"/> <move id="13" angle="-2.51"/>
    </slot>
    <slot delta="0.040">   <!-- 57: step 2: weight onto the right foot (11/22) -->
        <move id="4" angle="0.00"/> <move id="6" angle="14.51"/> <move id="8" angle="-51.30"/> <move id="10" angle="36.80"/> <move id="12" angle="0.00"/>
        <move id="5" angle="-0.00"/> <move id="7" angle="31.19"/> <move id="9" angle="-49.50"/> <move id="11" angle="18.31"/> <move id="13" angle="-0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 58: step 2: weight onto the right foot (12/22) -->
        <move id="4" angle="2.51"/> <move id="6" angle="12.88"/> <move id="8" angle="-50.39"/> <move id="10" angle="37.51"/> <move id="12" angle="-2.51"/>
        <move id="5" angle="-2.51"/> <move id="7" angle="30.24"/> <move id="9" angle="-50.13"/> <move id="11" angle="19.89"/> <move id="13" angle="2.51"/>
    </slot>
    <slot delta="0.040">   <!-- 59: step 2: weight onto the right foot (13/22) -->
        <move id="4" angle="4.95"/> <move id="6" angle="11.07"/> <move id="8" angle="-48.96"/> <move id="10" angle="37.88"/> <move id="12" angle="-4.95"/>
        <move id="5" angle="-4.95"/> <move id="7" angle="29.05"/> <move id="9" angle="-50.21"/> <move id="11" angle="21.16"/> <move id="13" angle="4.95"/>
    </slot>
    <slot delta="0.040">   <!-- 60: step 2: weight onto the right foot (14/22) -->
        <move id="4" angle="7.28"/> <move id="6" angle="9.13"/> <move id="8" angle="-47.04"/> <move id="10" angle="37.91"/> <move id="12" angle="-7.28"/>
        <move id="5" angle="-7.28"/> <move id="7" angle="27.68"/> <move id="9" angle="-49.79"/> <move id="11" angle="22.11"/> <move id="13" angle="7.28"/>
    </slot>
    <slot delta="0.040">   <!-- 61: step 2: weight onto the right foot (15/22) -->
        <move id="4" angle="9.44"/> <move id="6" angle="7.11"/> <move id="8" angle="-44.71"/> <move id="10" angle="37.61"/> <move id="12" angle="-9.44"/>
        <move id="5" angle="-9.44"/> <move id="7" angle="26.20"/> <move id="9" angle="-48.96"/> <move id="11" angle="22.76"/> <move id="13" angle="9.44"/>
    </slot>
    <slot delta="0.040">   <!-- 62: step 2: weight onto the right foot (16/22) -->
        <move id="4" angle="11.39"/> <move id="6" angle="5.07"/> <move id="8" angle="-42.10"/> <move id="10" angle="37.03"/> <move id="12" angle="-11.39"/>
        <move id="5" angle="-11.39"/> <move id="7" angle="24.67"/> <move id="9" angle="-47.80"/> <move id="11" angle="23.13"/> <move id="13" angle="11.39"/>
    </slot>
    <slot delta="0.040">   <!-- 63: step 2: weight onto the right foot (17/22) -->
        <move id="4" angle="13.09"/> <move id="6" angle="3.09"/> <move id="8" angle="-39.34"/> <move id="10" angle="36.25"/> <move id="12" angle="-13.09"/>
        <move id="5" angle="-13.09"/> <move id="7" angle="23.18"/> <move id="9" angle="-46.46"/> <move id="11" angle="23.27"/> <move id="13" angle="13.09"/>
    </slot>
    <slot delta="0.040">   <!-- 64: step 2: weight onto the right foot (18/22) -->
        <move id="4" angle="14.51"/> <move id="6" angle="1.25"/> <move id="8" angle="-36.60"/> <move id="10" angle="35.35"/> <move id="12" angle="-14.51"/>
        <move id="5" angle="-14.51"/> <move id="7" angle="21.82"/> <move id="9" angle="-45.07"/> <move id="11" angle="23.25"/> <move id="13" angle="14.51"/>
    </slot>
    <slot delta="0.040">   <!-- 65: step 2: weight onto the right foot (19/22) -->
        <move id="4" angle="15.64"/> <move id="6" angle="-0.35"/> <move id="8" angle="-34.10"/> <move id="10" angle="34.45"/> <move id="12" angle="-15.64"/>
        <move id="5" angle="-15.64"/> <move id="7" angle="20.65"/> <move id="9" angle="-43.77"/> <move id="11" angle="23.13"/> <move id="13" angle="15.64"/>
    </slot>
    <slot delta="0.040">   <!-- 66: step 2: weight onto the right foot (20/22) -->
        <move id="4" angle="16.45"/> <move id="6" angle="-1.60"/> <move id="8" angle="-32.07"/> <move id="10" angle="33.67"/> <move id="12" angle="-16.45"/>
        <move id="5" angle="-16.45"/> <move id="7" angle="19.75"/> <move id="9" angle="-42.72"/> <move id="11" angle="22.98"/> <move id="13" angle="16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 67: step 2: weight onto the right foot (21/22) -->
        <move id="4" angle="16.94"/> <move id="6" angle="-2.40"/> <move id="8" angle="-30.73"/> <move id="10" angle="33.13"/> <move id="12" angle="-16.94"/>
        <move id="5" angle="-16.94"/> <move id="7" angle="19.18"/> <move id="9" angle="-42.04"/> <move id="11" angle="22.86"/> <move id="13" angle="16.94"/>
    </slot>
    <slot delta="0.040">   <!-- 68: step 2: weight onto the right foot (22/22) -->
        <move id="4" angle="17.10"/> <move id="6" angle="-2.68"/> <move id="8" angle="-30.26"/> <move id="10" angle="32.94"/> <move id="12" angle="-17.10"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 69: step 2: lift the left foot (1/8) -->
        <move id="4" angle="17.20"/> <move id="6" angle="-1.47"/> <move id="8" angle="-32.59"/> <move id="10" angle="34.06"/> <move id="12" angle="-17.20"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 70: step 2: lift the left foot (2/8) -->
        <move id="4" angle="17.47"/> <move id="6" angle="1.66"/> <move id="8" angle="-38.51"/> <move id="10" angle="36.85"/> <move id="12" angle="-17.47"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 71: step 2: lift the left foot (3/8) -->
        <move id="4" angle="17.90"/> <move id="6" angle="5.77"/> <move id="8" angle="-46.04"/> <move id="10" angle="40.27"/> <move id="12" angle="-17.90"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 72: step 2: lift the left foot (4/8) -->
        <move id="4" angle="18.43"/> <move id="6" angle="10.07"/> <move id="8" angle="-53.64"/> <move id="10" angle="43.56"/> <move id="12" angle="-18.43"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 73: step 2: lift the left foot (5/8) -->
        <move id="4" angle="19.00"/> <move id="6" angle="14.01"/> <move id="8" angle="-60.32"/> <move id="10" angle="46.31"/> <move id="12" angle="-19.00"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 74: step 2: lift the left foot (6/8) -->
        <move id="4" angle="19.50"/> <move id="6" angle="17.15"/> <move id="8" angle="-65.45"/> <move id="10" angle="48.31"/> <move id="12" angle="-19.50"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 75: step 2: lift the left foot (7/8) -->
        <move id="4" angle="19.86"/> <move id="6" angle="19.17"/> <move id="8" angle="-68.67"/> <move id="10" angle="49.50"/> <move id="12" angle="-19.86"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 76: step 2: lift the left foot (8/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="19.87"/> <move id="8" angle="-69.77"/> <move id="10" angle="49.90"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 77: step 2: move it forward (1/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="21.26"/> <move id="8" angle="-70.30"/> <move id="10" angle="49.04"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 78: step 2: move it forward (2/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="25.09"/> <move id="8" angle="-71.45"/> <move id="10" angle="46.36"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 79: step 2: move it forward (3/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="30.46"/> <move id="8" angle="-72.16"/> <move id="10" angle="41.69"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 80: step 2: move it forward (4/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="36.13"/> <move id="8" angle="-71.45"/> <move id="10" angle="35.31"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 81: step 2: move it forward (5/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="40.96"/> <move id="8" angle="-69.04"/> <move id="10" angle="28.08"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 82: step 2: move it forward (6/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="44.27"/> <move id="8" angle="-65.62"/> <move id="10" angle="21.35"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 83: step 2: move it forward (7/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="46.03"/> <move id="8" angle="-62.58"/> <move id="10" angle="16.55"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 84: step 2: move it forward (8/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="46.55"/> <move id="8" angle="-61.36"/> <move id="10" angle="14.81"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 85: step 2: put it down (1/8) -->
        <move id="4" angle="19.86"/> <move id="6" angle="46.00"/> <move id="8" angle="-60.35"/> <move id="10" angle="14.35"/> <move id="12" angle="-19.86"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 86: step 2: put it down (2/8) -->
        <move id="4" angle="19.50"/> <move id="6" angle="44.38"/> <move id="8" angle="-57.38"/> <move id="10" angle="13.00"/> <move id="12" angle="-19.50"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 87: step 2: put it down (3/8) -->
        <move id="4" angle="19.00"/> <move id="6" angle="41.83"/> <move id="8" angle="-52.65"/> <move id="10" angle="10.81"/> <move id="12" angle="-19.00"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 88: step 2: put it down (4/8) -->
        <move id="4" angle="18.43"/> <move id="6" angle="38.58"/> <move id="8" angle="-46.48"/> <move id="10" angle="7.90"/> <move id="12" angle="-18.43"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 89: step 2: put it down (5/8) -->
        <move id="4" angle="17.90"/> <move id="6" angle="34.95"/> <move id="8" angle="-39.44"/> <move id="10" angle="4.49"/> <move id="12" angle="-17.90"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 90: step 2: put it down (6/8) -->
        <move id="4" angle="17.47"/> <move id="6" angle="31.38"/> <move id="8" angle="-32.39"/> <move id="10" angle="1.01"/> <move id="12" angle="-17.47"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 91: step 2: put it down (7/8) -->
        <move id="4" angle="17.20"/> <move id="6" angle="28.58"/> <move id="8" angle="-26.75"/> <move id="10" angle="-1.83"/> <move id="12" angle="-17.20"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 92: step 2: put it down (8/8) -->
        <move id="4" angle="17.10"/> <move id="6" angle="27.48"/> <move id="8" angle="-24.50"/> <move id="10" angle="-2.98"/> <move id="12" angle="-17.10"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 93: plant: weight onto the left foot (1/22) -->
        <move id="4" angle="16.95"/> <move id="6" angle="27.66"/> <move id="8" angle="-25.05"/> <move id="10" angle="-2.61"/> <move id="12" angle="-16.95"/>
        <move id="5" angle="-16.95"/> <move id="7" angle="19.01"/> <move id="9" angle="-42.04"/> <move id="11" angle="23.03"/> <move id="13" angle="16.95"/>
    </slot>
    <slot delta="0.040">   <!-- 94: plant: weight onto the left foot (2/22) -->
        <move id="4" angle="16.50"/> <move id="6" angle="28.18"/> <move id="8" angle="-26.63"/> <move id="10" angle="-1.55"/> <move id="12" angle="-16.50"/>
        <move id="5" angle="-16.50"/> <move id="7" angle="19.06"/> <move id="9" angle="-42.73"/> <move id="11" angle="23.66"/> <move id="13" angle="16.50"/>
    </slot>
    <slot delta="0.040">   <!-- 95: plant: weight onto the left foot (3/22) -->
        <move id="4" angle="15.76"/> <move id="6" angle="28.92"/> <move id="8" angle="-28.99"/> <move id="10" angle="0.07"/> <move id="12" angle="-15.76"/>
        <move id="5" angle="-15.76"/> <move id="7" angle="19.12"/> <move id="9" angle="-43.79"/> <move id="11" angle="24.67"/> <move id="13" angle="15.76"/>
    </slot>
    <slot delta="0.040">   <!-- 96: plant: weight onto the left foot (4/22) -->
        <move id="4" angle="14.73"/> <move id="6" angle="29.76"/> <move id="8" angle="-31.86"/> <move id="10" angle="2.10"/> <move id="12" angle="-14.73"/>
        <move id="5" angle="-14.73"/> <move id="7" angle="19.13"/> <move id="9" angle="-45.11"/> <move id="11" angle="25.98"/> <move id="13" angle="14.73"/>
    </slot>
    <slot delta="0.040">   <!-- 97: plant: weight onto the left foot (5/22) -->
        <move id="4" angle="13.43"/> <move id="6" angle="30.57"/> <move id="8" angle="-34.97"/> <move id="10" angle="4.40"/> <move id="12" angle="-13.43"/>
        <move id="5" angle="-13.43"/> <move id="7" angle="19.04"/> <move id="9" angle="-46.57"/> <move id="11" angle="27.52"/> <move id="13" angle="13.43"/>
    </slot>
    <slot delta="0.040">   <!-- 98: plant: weight onto the left foot (6/22) -->
        <move id="4" angle="11.88"/> <move id="6" angle="31.26"/> <move id="8" angle="-38.10"/> <move id="10" angle="6.84"/> <move id="12" angle="-11.88"/>
        <move id="5" angle="-11.88"/> <move id="7" angle="18.81"/> <move id="9" angle="-48.02"/> <move id="11" angle="29.20"/> <move id="13" angle="11.88"/>
    </slot>
    <slot delta="0.040">   <!-- 99: plant: weight onto the left foot (7/22) -->
        <move id="4" angle="10.10"/> <move id="6" angle="31.77"/> <move id="8" angle="-41.09"/> <move id="10" angle="9.33"/> <move id="12" angle="-10.10"/>
        <move id="5" angle="-10.10"/> <move id="7" angle="18.40"/> <move id="9" angle="-49.33"/> <move id="11" angle="30.93"/> <move id="13" angle="10.10"/>
    </slot>
    <slot delta="0.040">   <!-- 100: plant: weight onto the left foot (8/22) -->
        <move id="4" angle="8.13"/> <move id="6" angle="32.03"/> <move id="8" angle="-43.81"/> <move id="10" angle="11.78"/> <move id="12" angle="-8.13"/>
        <move id="5" angle="-8.13"/> <move id="7" angle="17.76"/> <move id="9" angle="-50.38"/> <move id="11" angle="32.62"/> <move id="13" angle="8.13"/>
    </slot>
    <slot delta="0.040">   <!-- 101: plant: weight onto the left foot (9/22) -->
        <move id="4" angle="6.00"/> <move id="6" angle="32.02"/> <move id="8" angle="-46.14"/> <move id="10" angle="14.13"/> <move id="12" angle="-6.00"/>
        <move id="5" angle="-6.00"/> <move id="7" angle="16.90"/> <move id="9" angle="-51.10"/> <move id="11" angle="34.20"/> <move id="13" angle="6.00"/>
    </slot>
    <slot delta="0.040">   <!-- 102: plant: weight onto the left foot (10/22) -->
        <move id="4" angle="3.76"/> <move id="6" angle="31.72"/> <move id="8" angle="-48.03"/> <move id="10" angle="16.31"/> <move id="12" angle="-3.76"/>
        <move id="5" angle="-3.76"/> <move id="7" angle="15.80"/> <move id="9" angle="-51.39"/> <move id="11" angle="35.60"/> <move id="13" angle="3.76"/>
    </slot>
    <slot delta="0.040">   <!-- 103: plant: weight onto the left foot (11/22) -->
        <move id="4" angle="1.47"/> <move id="6" angle="31.15"/> <move id="8" angle="-49.43"/> <move id="10" angle="18.28"/> <move id="12" angle="-1.47"/>
        <move id="5" angle="-1.47"/> <move id="7" angle="14.47"/> <move id="9" angle="-51.23"/> <move id="11" angle="36.75"/> <move id="13" angle="1.47"/>
    </slot>
    <slot delta="0.040">   <!-- 104: plant: weight onto the left foot (12/22) -->
        <move id="4" angle="-0.83"/> <move id="6" angle="30.33"/> <move id="8" angle="-50.33"/> <move id="10" angle="19.99"/> <move id="12" angle="0.83"/>
        <move id="5" angle="0.83"/> <move id="7" angle="12.96"/> <move id="9" angle="-50.59"/> <move id="11" angle="37.63"/> <move id="13" angle="-0.83"/>
    </slot>
    <slot delta="0.040">   <!-- 105: plant: weight onto the left foot (13/22) -->
        <move id="4" angle="-3.08"/> <move id="6" angle="29.30"/> <move id="8" angle="-50.74"/> <move id="10" angle="21.43"/> <move id="12" angle="3.08"/>
        <move id="5" angle="3.08"/> <move id="7" angle="11.29"/> <move id="9" angle="-49.49"/> <move id="11" angle="38.20"/> <move id="13" angle="-3.08"/>
    </slot>
    <slot delta="0.040">   <!-- 106: plant: weight onto the left foot (14/22) -->
        <move id="4" angle="-5.23"/> <move id="6" angle="28.11"/> <move id="8" angle="-50.70"/> <move id="10" angle="22.59"/> <move id="12" angle="5.23"/>
        <move id="5" angle="5.23"/> <move id="7" angle="9.51"/> <move id="9" angle="-47.98"/> <move id="11" angle="38.47"/> <move id="13" angle="-5.23"/>
    </slot>
    <slot delta="0.040">   <!-- 107: plant: weight onto the left foot (15/22) -->
        <move id="4" angle="-7.23"/> <move id="6" angle="26.82"/> <move id="8" angle="-50.29"/> <move id="10" angle="23.47"/> <move id="12" angle="7.23"/>
        <move id="5" angle="7.23"/> <move id="7" angle="7.67"/> <move id="9" angle="-46.13"/> <move id="11" angle="38.46"/> <move id="13" angle="-7.23"/>
    </slot>
    <slot delta="0.040">   <!-- 108: plant: weight onto the left foot (16/22) -->
        <move id="4" angle="-9.04"/> <move id="6" angle="25.50"/> <move id="8" angle="-49.59"/> <move id="10" angle="24.09"/> <move id="12" angle="9.04"/>
        <move id="5" angle="9.04"/> <move id="7" angle="5.85"/> <move id="9" angle="-44.05"/> <move id="11" angle="38.20"/> <move id="13" angle="-9.04"/>
    </slot>
    <slot delta="0.040">   <!-- 109: plant: weight onto the left foot (17/22) -->
        <move id="4" angle="-10.62"/> <move id="6" angle="24.21"/> <move id="8" angle="-48.70"/> <move id="10" angle="24.49"/> <move id="12" angle="10.62"/>
        <move id="5" angle="10.62"/> <move id="7" angle="4.10"/> <move id="9" angle="-41.85"/> <move id="11" angle="37.76"/> <move id="13" angle="-10.62"/>
    </slot>
    <slot delta="0.040">   <!-- 110: plant: weight onto the left foot (18/22) -->
        <move id="4" angle="-11.95"/> <move id="6" angle="23.04"/> <move id="8" angle="-47.74"/> <move id="10" angle="24.71"/> <move id="12" angle="11.95"/>
        <move id="5" angle="11.95"/> <move id="7" angle="2.50"/> <move id="9" angle="-39.70"/> <move id="11" angle="37.20"/> <move id="13" angle="-11.95"/>
    </slot>
    <slot delta="0.040">   <!-- 111: plant: weight onto the left foot (19/22) -->
        <move id="4" angle="-13.00"/> <move id="6" angle="22.04"/> <move id="8" angle="-46.84"/> <move id="10" angle="24.80"/> <move id="12" angle="13.00"/>
        <move id="5" angle="13.00"/> <move id="7" angle="1.13"/> <move id="9" angle="-37.76"/> <move id="11" angle="36.63"/> <move id="13" angle="-13.00"/>
    </slot>
    <slot delta="0.040">   <!-- 112: plant: weight onto the left foot (20/22) -->
        <move id="4" angle="-13.77"/> <move id="6" angle="21.28"/> <move id="8" angle="-46.10"/> <move id="10" angle="24.83"/> <move id="12" angle="13.77"/>
        <move id="5" angle="13.77"/> <move id="7" angle="0.08"/> <move id="9" angle="-36.21"/> <move id="11" angle="36.12"/> <move id="13" angle="-13.77"/>
    </slot>
    <slot delta="0.040">   <!-- 113: plant: weight onto the left foot (21/22) -->
        <move id="4" angle="-14.23"/> <move id="6" angle="20.80"/> <move id="8" angle="-45.62"/> <move id="10" angle="24.82"/> <move id="12" angle="14.23"/>
        <move id="5" angle="14.23"/> <move id="7" angle="-0.58"/> <move id="9" angle="-35.20"/> <move id="11" angle="35.78"/> <move id="13" angle="-14.23"/>
    </slot>
    <slot delta="0.040">   <!-- 114: plant: weight onto the left foot (22/22) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.38"/> <move id="7" angle="-0.81"/> <move id="9" angle="-34.85"/> <move id="11" angle="35.66"/> <move id="13" angle="-14.38"/>
    </slot>
    <slot delta="0.040">   <!-- 115: plant: lift the right foot (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.46"/> <move id="7" angle="0.31"/> <move id="9" angle="-36.96"/> <move id="11" angle="36.65"/> <move id="13" angle="-14.46"/>
    </slot>
    <slot delta="0.040">   <!-- 116: plant: lift the right foot (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.70"/> <move id="7" angle="3.26"/> <move id="9" angle="-42.42"/> <move id="11" angle="39.16"/> <move id="13" angle="-14.70"/>
    </slot>
    <slot delta="0.040">   <!-- 117: plant: lift the right foot (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.07"/> <move id="7" angle="7.22"/> <move id="9" angle="-49.55"/> <move id="11" angle="42.33"/> <move id="13" angle="-15.07"/>
    </slot>
    <slot delta="0.040">   <!-- 118: plant: lift the right foot (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.52"/> <move id="7" angle="11.45"/> <move id="9" angle="-56.87"/> <move id="11" angle="45.42"/> <move id="13" angle="-15.52"/>
    </slot>
    <slot delta="0.040">   <!-- 119: plant: lift the right foot (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.01"/> <move id="7" angle="15.36"/> <move id="9" angle="-63.37"/> <move id="11" angle="48.01"/> <move id="13" angle="-16.01"/>
    </slot>
    <slot delta="0.040">   <!-- 120: plant: lift the right foot (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.45"/> <move id="7" angle="18.51"/> <move id="9" angle="-68.41"/> <move id="11" angle="49.90"/> <move id="13" angle="-16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 121: plant: lift the right foot (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.75"/> <move id="7" angle="20.55"/> <move id="9" angle="-71.58"/> <move id="11" angle="51.03"/> <move id="13" angle="-16.75"/>
    </slot>
    <slot delta="0.040">   <!-- 122: plant: lift the right foot (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="21.25"/> <move id="9" angle="-72.66"/> <move id="11" angle="51.40"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 123: plant: move it beside the ball (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="22.71"/> <move id="9" angle="-73.18"/> <move id="11" angle="50.47"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 124: plant: move it beside the ball (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="26.73"/> <move id="9" angle="-74.29"/> <move id="11" angle="47.56"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 125: plant: move it beside the ball (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="32.35"/> <move id="9" angle="-74.87"/> <move id="11" angle="42.51"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 126: plant: move it beside the ball (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="38.27"/> <move id="9" angle="-73.89"/> <move id="11" angle="35.62"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 127: plant: move it beside the ball (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="43.24"/> <move id="9" angle="-71.09"/> <move id="11" angle="27.85"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 128: plant: move it beside the ball (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="46.59"/> <move id="9" angle="-67.24"/> <move id="11" angle="20.64"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 129: plant: move it beside the ball (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="48.32"/> <move id="9" angle="-63.84"/> <move id="11" angle="15.52"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 130: plant: move it beside the ball (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="48.83"/> <move id="9" angle="-62.49"/> <move id="11" angle="13.66"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 131: plant: set the support foot (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.75"/> <move id="7" angle="48.26"/> <move id="9" angle="-61.49"/> <move id="11" angle="13.22"/> <move id="13" angle="-16.75"/>
    </slot>
    <slot delta="0.040">   <!-- 132: plant: set the support foot (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.45"/> <move id="7" angle="46.63"/> <move id="9" angle="-58.55"/> <move id="11" angle="11.92"/> <move id="13" angle="-16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 133: plant: set the support foot (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.01"/> <move id="7" angle="44.06"/> <move id="9" angle="-53.87"/> <move id="11" angle="9.81"/> <move id="13" angle="-16.01"/>
    </slot>
    <slot delta="0.040">   <!-- 134: plant: set the support foot (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.52"/> <move id="7" angle="40.81"/> <move id="9" angle="-47.82"/> <move id="11" angle="7.01"/> <move id="13" angle="-15.52"/>
    </slot>
    <slot delta="0.040">   <!-- 135: plant: set the support foot (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.07"/> <move id="7" angle="37.20"/> <move id="9" angle="-40.94"/> <move id="11" angle="3.74"/> <move id="13" angle="-15.07"/>
    </slot>
    <slot delta="0.040">   <!-- 136: plant: set the support foot (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.70"/> <move id="7" angle="33.70"/> <move id="9" angle="-34.13"/> <move id="11" angle="0.43"/> <move id="13" angle="-14.70"/>
    </slot>
    <slot delta="0.040">   <!-- 137: plant: set the support foot (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.46"/> <move id="7" angle="31.01"/> <move id="9" angle="-28.77"/> <move id="11" angle="-2.24"/> <move id="13" angle="-14.46"/>
    </slot>
    <slot delta="0.040">   <!-- 138: plant: set the support foot (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.38"/> <move id="7" angle="29.95"/> <move id="9" angle="-26.66"/> <move id="11" angle="-3.30"/> <move id="13" angle="-14.38"/>
    </slot>
    <slot delta="0.040">   <!-- 139: kick: weight onto the support foot (1/25) -->
        <move id="4" angle="-14.28"/> <move id="6" angle="20.60"/> <move id="8" angle="-45.53"/> <move id="10" angle="24.93"/> <move id="12" angle="14.28"/>
        <move id="5" angle="14.28"/> <move id="7" angle="30.02"/> <move id="9" angle="-26.94"/> <move id="11" angle="-3.08"/> <move id="13" angle="-14.28"/>
    </slot>
    <slot delta="0.040">   <!-- 140: kick: weight onto the support foot (2/25) -->
        <move id="4" angle="-13.96"/> <move id="6" angle="20.48"/> <move id="8" angle="-45.75"/> <move id="10" angle="25.27"/> <move id="12" angle="13.96"/>
        <move id="5" angle="13.96"/> <move id="7" angle="30.21"/> <move id="9" angle="-27.76"/> <move id="11" angle="-2.45"/> <move id="13" angle="-13.96"/>
    </slot>
    <slot delta="0.040">   <!-- 141: kick: weight onto the support foot (3/25) -->
        <move id="4" angle="-13.43"/> <move id="6" angle="20.28"/> <move id="8" angle="-46.10"/> <move id="10" angle="25.82"/> <move id="12" angle="13.43"/>
        <move id="5" angle="13.43"/> <move id="7" angle="30.48"/> <move id="9" angle="-29.03"/> <move id="11" angle="-1.45"/> <move id="13" angle="-13.43"/>
    </slot>
    <slot delta="0.040">   <!-- 142: kick: weight onto the support foot (4/25) -->
        <move id="4" angle="-12.71"/> <move id="6" angle="19.97"/> <move id="8" angle="-46.52"/> <move id="10" angle="26.55"/> <move id="12" angle="12.71"/>
        <move id="5" angle="12.71"/> <move id="7" angle="30.78"/> <move id="9" angle="-30.63"/> <move id="11" angle="-0.15"/> <move id="13" angle="-12.71"/>
    </slot>
    <slot delta="0.040">   <!-- 143: kick: weight onto the support foot (5/25) -->
        <move id="4" angle="-11.80"/> <move id="6" angle="19.54"/> <move id="8" angle="-46.96"/> <move id="10" angle="27.42"/> <move id="12" angle="11.80"/>
        <move id="5" angle="11.80"/> <move id="7" angle="31.06"/> <move id="9" angle="-32.44"/> <move id="11" angle="1.38"/> <move id="13" angle="-11.80"/>
    </slot>
    <slot delta="0.040">   <!-- 144: kick: weight onto the support foot (6/25) -->
        <move id="4" angle="-10.71"/> <move id="6" angle="18.97"/> <move id="8" angle="-47.36"/> <move id="10" angle="28.39"/> <move id="12" angle="10.71"/>
        <move id="5" angle="10.71"/> <move id="7" angle="31.27"/> <move id="9" angle="-34.34"/> <move id="11" angle="3.07"/> <move id="13" angle="-10.71"/>
    </slot>
    <slot delta="0.040">   <!-- 145: kick: weight onto the support foot (7/25) -->
        <move id="4" angle="-9.46"/> <move id="6" angle="18.24"/> <move id="8" angle="-47.64"/> <move id="10" angle="29.40"/> <move id="12" angle="9.46"/>
        <move id="5" angle="9.46"/> <move id="7" angle="31.35"/> <move id="9" angle="-36.21"/> <move id="11" angle="4.86"/> <move id="13" angle="-9.46"/>
    </slot>
    <slot delta="0.040">   <!-- 146: kick: weight onto the support foot (8/25) -->
        <move id="4" angle="-8.06"/> <move id="6" angle="17.34"/> <move id="8" angle="-47.76"/> <move id="10" angle="30.42"/> <move id="12" angle="8.06"/>
        <move id="5" angle="8.06"/> <move id="7" angle="31.27"/> <move id="9" angle="-37.96"/> <move id="11" angle="6.69"/> <move id="13" angle="-8.06"/>
    </slot>
    <slot delta="0.040">   <!-- 147: kick: weight onto the support foot (9/25) -->
        <move id="4" angle="-6.55"/> <move id="6" angle="16.26"/> <move id="8" angle="-47.64"/> <move id="10" angle="31.38"/> <move id="12" angle="6.55"/>
        <move id="5" angle="6.55"/> <move id="7" angle="31.01"/> <move id="9" angle="-39.51"/> <move id="11" angle="8.50"/> <move id="13" angle="-6.55"/>
    </slot>
    <slot delta="0.040">   <!-- 148: kick: weight onto the support foot (10/25) -->
        <move id="4" angle="-4.95"/> <move id="6" angle="15.00"/> <move id="8" angle="-47.24"/> <move id="10" angle="32.24"/> <move id="12" angle="4.95"/>
        <move id="5" angle="4.95"/> <move id="7" angle="30.56"/> <move id="9" angle="-40.80"/> <move id="11" angle="10.24"/> <move id="13" angle="-4.95"/>
    </slot>
    <slot delta="0.040">   <!-- 149: kick: weight onto the support foot (11/25) -->
        <move id="4" angle="-3.28"/> <move id="6" angle="13.56"/> <move id="8" angle="-46.52"/> <move id="10" angle="32.96"/> <move id="12" angle="3.28"/>
        <move id="5" angle="3.28"/> <move id="7" angle="29.91"/> <move id="9" angle="-41.78"/> <move id="11" angle="11.87"/> <move id="13" angle="-3.28"/>
    </slot>
    <slot delta="0.040">   <!-- 150: kick: weight onto the support foot (12/25) -->
        <move id="4" angle="-1.57"/> <move id="6" angle="11.94"/> <move id="8" angle="-45.44"/> <move id="10" angle="33.49"/> <move id="12" angle="1.57"/>
        <move id="5" angle="1.57"/> <move id="7" angle="29.06"/> <move id="9" angle="-42.42"/> <move id="11" angle="13.36"/> <move id="13" angle="-1.57"/>
    </slot>
    <slot delta="0.040">   <!-- 151: kick: weight onto the support foot (13/25) -->
        <move id="4" angle="0.14"/> <move id="6" angle="10.17"/> <move id="8" angle="-43.99"/> <move id="10" angle="33.82"/> <move id="12" angle="-0.14"/>
        <move id="5" angle="-0.14"/> <move id="7" angle="28.03"/> <move id="9" angle="-42.71"/> <move id="11" angle="14.68"/> <move id="13" angle="0.14"/>
    </slot>
    <slot delta="0.040">   <!-- 152: kick: weight onto the support foot (14/25) -->
        <move id="4" angle="1.82"/> <move id="6" angle="8.26"/> <move id="8" angle="-42.16"/> <move id="10" angle="33.90"/> <move id="12" angle="-1.82"/>
        <move id="5" angle="-1.82"/> <move id="7" angle="26.84"/> <move id="9" angle="-42.64"/> <move id="11" angle="15.80"/> <move id="13" angle="1.82"/>
    </slot>
    <slot delta="0.040">   <!-- 153: kick: weight onto the support foot (15/25) -->
        <move id="4" angle="3.46"/> <move id="6" angle="6.23"/> <move id="8" angle="-39.96"/> <move id="10" angle="33.73"/> <move id="12" angle="-3.46"/>
        <move id="5" angle="-3.46"/> <move id="7" angle="25.52"/> <move id="9" angle="-42.23"/> <move id="11" angle="16.71"/> <move id="13" angle="3.46"/>
    </slot>
    <slot delta="0.040">   <!-- 154: kick: weight onto the support foot (16/25) -->
        <move id="4" angle="5.01"/> <move id="6" angle="4.11"/> <move id="8" angle="-37.42"/> <move id="10" angle="33.31"/> <move id="12" angle="-5.01"/>
        <move id="5" angle="-5.01"/> <move id="7" angle="24.11"/> <move id="9" angle="-41.52"/> <move id="11" angle="17.41"/> <move id="13" angle="5.01"/>
    </slot>
    <slot delta="0.040">   <!-- 155: kick: weight onto the support foot (17/25) -->
        <move id="4" angle="6.46"/> <move id="6" angle="1.92"/> <move id="8" angle="-34.56"/> <move id="10" angle="32.64"/> <move id="12" angle="-6.46"/>
        <move id="5" angle="-6.46"/> <move id="7" angle="22.65"/> <move id="9" angle="-40.56"/> <move id="11" angle="17.91"/> <move id="13" angle="6.46"/>
    </slot>
    <slot delta="0.040">   <!-- 156: kick: weight onto the support foot (18/25) -->
        <move id="4" angle="7.78"/> <move id="6" angle="-0.30"/> <move id="8" angle="-31.43"/> <move id="10" angle="31.73"/> <move id="12" angle="-7.78"/>
        <move id="5" angle="-7.78"/> <move id="7" angle="21.18"/> <move id="9" angle="-39.39"/> <move id="11" angle="18.21"/> <move id="13" angle="7.78"/>
    </slot>
    <slot delta="0.040">   <!-- 157: kick: weight onto the support foot (19/25) -->
        <move id="4" angle="8.96"/> <move id="6" angle="-2.51"/> <move id="8" angle="-28.11"/> <move id="10" angle="30.62"/> <move id="12" angle="-8.96"/>
        <move id="5" angle="-8.96"/> <move id="7" angle="19.76"/> <move id="9" angle="-38.10"/> <move id="11" angle="18.34"/> <move id="13" angle="8.96"/>
    </slot>
    <slot delta="0.040">   <!-- 158: kick: weight onto the support foot (20/25) -->
        <move id="4" angle="9.99"/> <move id="6" angle="-4.68"/> <move id="8" angle="-24.66"/> <move id="10" angle="29.34"/> <move id="12" angle="-9.99"/>
        <move id="5" angle="-9.99"/> <move id="7" angle="18.43"/> <move id="9" angle="-36.77"/> <move id="11" angle="18.34"/> <move id="13" angle="9.99"/>
    </slot>
    <slot delta="0.040">   <!-- 159: kick: weight onto the support foot (21/25) -->
        <move id="4" angle="10.84"/> <move id="6" angle="-6.73"/> <move id="8" angle="-21.22"/> <move id="10" angle="27.95"/> <move id="12" angle="-10.84"/>
        <move id="5" angle="-10.84"/> <move id="7" angle="17.24"/> <move id="9" angle="-35.50"/> <move id="11" angle="18.25"/> <move id="13" angle="10.84"/>
    </slot>
    <slot delta="0.040">   <!-- 160: kick: weight onto the support foot (22/25) -->
        <move id="4" angle="11.51"/> <move id="6" angle="-8.60"/> <move id="8" angle="-17.95"/> <move id="10" angle="26.56"/> <move id="12" angle="-11.51"/>
        <move id="5" angle="-11.51"/> <move id="7" angle="16.25"/> <move id="9" angle="-34.37"/> <move id="11" angle="18.12"/> <move id="13" angle="11.51"/>
    </slot>
    <slot delta="0.040">   <!-- 161: kick: weight onto the support foot (23/25) -->
        <move id="4" angle="11.99"/> <move id="6" angle="-10.16"/> <move id="8" angle="-15.13"/> <move id="10" angle="25.29"/> <move id="12" angle="-11.99"/>
        <move id="5" angle="-11.99"/> <move id="7" angle="15.50"/> <move id="9" angle="-33.49"/> <move id="11" angle="17.98"/> <move id="13" angle="11.99"/>
    </slot>
    <slot delta="0.040">   <!-- 162: kick: weight onto the support foot (24/25) -->
        <move id="4" angle="12.28"/> <move id="6" angle="-11.24"/> <move id="8" angle="-13.14"/> <move id="10" angle="24.37"/> <move id="12" angle="-12.28"/>
        <move id="5" angle="-12.28"/> <move id="7" angle="15.04"/> <move id="9" angle="-32.92"/> <move id="11" angle="17.88"/> <move id="13" angle="12.28"/>
    </slot>
    <slot delta="0.040">   <!-- 163: kick: weight onto the support foot (25/25) -->
        <move id="4" angle="12.38"/> <move id="6" angle="-11.62"/> <move id="8" angle="-12.40"/> <move id="10" angle="24.03"/> <move id="12" angle="-12.38"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 164: kick: lift the kicking foot (1/8) -->
        <move id="4" angle="12.45"/> <move id="6" angle="-10.46"/> <move id="8" angle="-15.58"/> <move id="10" angle="26.04"/> <move id="12" angle="-12.45"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 165: kick: lift the kicking foot (2/8) -->
        <move id="4" angle="12.64"/> <move id="6" angle="-8.15"/> <move id="8" angle="-22.43"/> <move id="10" angle="30.58"/> <move id="12" angle="-12.64"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 166: kick: lift the kicking foot (3/8) -->
        <move id="4" angle="12.95"/> <move id="6" angle="-5.97"/> <move id="8" angle="-29.96"/> <move id="10" angle="35.93"/> <move id="12" angle="-12.95"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 167: kick: lift the kicking foot (4/8) -->
        <move id="4" angle="13.32"/> <move id="6" angle="-4.35"/> <move id="8" angle="-36.87"/> <move id="10" angle="41.22"/> <move id="12" angle="-13.32"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 168: kick: lift the kicking foot (5/8) -->
        <move id="4" angle="13.72"/> <move id="6" angle="-3.35"/> <move id="8" angle="-42.56"/> <move id="10" angle="45.90"/> <move id="12" angle="-13.72"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 169: kick: lift the kicking foot (6/8) -->
        <move id="4" angle="14.08"/> <move id="6" angle="-2.84"/> <move id="8" angle="-46.73"/> <move id="10" angle="49.57"/> <move id="12" angle="-14.08"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 170: kick: lift the kicking foot (7/8) -->
        <move id="4" angle="14.33"/> <move id="6" angle="-2.64"/> <move id="8" angle="-49.26"/> <move id="10" angle="51.91"/> <move id="12" angle="-14.33"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 171: kick: lift the kicking foot (8/8) -->
        <move id="4" angle="14.42"/> <move id="6" angle="-2.60"/> <move id="8" angle="-50.11"/> <move id="10" angle="52.71"/> <move id="12" angle="-14.42"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 172: kick: backswing 1/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="15.24"/> <move id="6" angle="-0.75"/> <move id="8" angle="-57.42"/> <move id="10" angle="50.85"/>
        <move id="12" angle="-15.24"/>
    </slot>
    <slot delta="0.100">   <!-- 173: kick: backswing 2/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="17.21"/> <move id="6" angle="3.70"/> <move id="8" angle="-75.05"/> <move id="10" angle="46.36"/>
        <move id="12" angle="-17.21"/>
    </slot>
    <slot delta="0.100">   <!-- 174: kick: backswing 3/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="19.18"/> <move id="6" angle="8.15"/> <move id="8" angle="-92.69"/> <move id="10" angle="41.86"/>
        <move id="12" angle="-19.18"/>
    </slot>
    <slot delta="0.100">   <!-- 175: kick: backswing 4/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="20.00"/> <move id="6" angle="10.00"/> <move id="8" angle="-100.00"/> <move id="10" angle="40.00"/>
        <move id="12" angle="-20.00"/>
    </slot>
    <slot delta="0.100">   <!-- 176: kick: backswing 5/8 -->
        <move id="2" angle="0.07"/> <move id="4" angle="19.19"/> <move id="6" angle="13.81"/> <move id="8" angle="-103.95"/> <move id="10" angle="31.05"/>
        <move id="12" angle="-17.07"/>
    </slot>
    <slot delta="0.100">   <!-- 177: kick: backswing 6/8 -->
        <move id="2" angle="0.25"/> <move id="4" angle="17.23"/> <move id="6" angle="23.01"/> <move id="8" angle="-113.50"/> <move id="10" angle="9.46"/>
        <move id="12" angle="-10.00"/>
    </slot>
    <slot delta="0.100">   <!-- 178: kick: backswing 7/8 -->
        <move id="2" angle="0.43"/> <move id="4" angle="15.26"/> <move id="6" angle="32.20"/> <move id="8" angle="-123.04"/> <move id="10" angle="-12.14"/>
        <move id="12" angle="-2.93"/>
    </slot>
    <slot delta="0.100">   <!-- 179: kick: backswing 8/8 -->
        <move id="2" angle="0.50"/> <move id="4" angle="14.45"/> <move id="6" angle="36.01"/> <move id="8" angle="-126.99"/> <move id="10" angle="-21.09"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.120">   <!-- 180: kick: swing -->
        <move id="2" angle="-20.50"/> <move id="4" angle="3.95"/> <move id="6" angle="78.19"/> <move id="8" angle="-84.81"/> <move id="10" angle="21.09"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 181: kick: follow through (60 % speed) -->
        <move id="2" angle="-24.70"/> <move id="4" angle="1.85"/> <move id="6" angle="86.63"/> <move id="8" angle="-76.37"/> <move id="10" angle="29.53"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 182: kick: follow through (30 % speed) -->
        <move id="2" angle="-26.80"/> <move id="4" angle="0.80"/> <move id="6" angle="90.84"/> <move id="8" angle="-72.16"/> <move id="10" angle="33.74"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 183: kick: follow through (10 % speed) -->
        <move id="2" angle="-27.50"/> <move id="4" angle="0.45"/> <move id="6" angle="92.25"/> <move id="8" angle="-70.75"/> <move id="10" angle="35.15"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.600">   <!-- 184: recover: swing the leg back -->
        <move id="4" angle="8.13"/> <move id="6" angle="47.32"/> <move id="8" angle="-39.62"/> <move id="10" angle="-7.70"/> <move id="12" angle="-8.13"/>
        <move id="2" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 185: recover: put the kicking foot down (1/8) -->
        <move id="4" angle="8.08"/> <move id="6" angle="46.51"/> <move id="8" angle="-38.17"/> <move id="10" angle="-8.34"/> <move id="12" angle="-8.08"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 186: recover: put the kicking foot down (2/8) -->
        <move id="4" angle="7.93"/> <move id="6" angle="44.06"/> <move id="8" angle="-33.72"/> <move id="10" angle="-10.34"/> <move id="12" angle="-7.93"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 187: recover: put the kicking foot down (3/8) -->
        <move id="4" angle="7.73"/> <move id="6" angle="39.84"/> <move id="8" angle="-25.78"/> <move id="10" angle="-14.06"/> <move id="12" angle="-7.73"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 188: recover: put the kicking foot down (4/8) -->
        <move id="4" angle="7.50"/> <move id="6" angle="32.61"/> <move id="8" angle="-11.44"/> <move id="10" angle="-21.17"/> <move id="12" angle="-7.50"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 189: recover: put the kicking foot down (5/8) -->
        <move id="4" angle="7.28"/> <move id="6" angle="25.79"/> <move id="8" angle="1.00"/> <move id="10" angle="-27.83"/> <move id="12" angle="-7.28"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 190: recover: put the kicking foot down (6/8) -->
        <move id="4" angle="7.10"/> <move id="6" angle="25.22"/> <move id="8" angle="1.00"/> <move id="10" angle="-27.26"/> <move id="12" angle="-7.10"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 191: recover: put the kicking foot down (7/8) -->
        <move id="4" angle="6.99"/> <move id="6" angle="24.85"/> <move id="8" angle="1.00"/> <move id="10" angle="-26.89"/> <move id="12" angle="-6.99"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.040">   <!-- 192: recover: put the kicking foot down (8/8) -->
        <move id="4" angle="6.95"/> <move id="6" angle="24.72"/> <move id="8" angle="1.00"/> <move id="10" angle="-26.76"/> <move id="12" angle="-6.95"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.080">   <!-- 193: recover: stand on both feet (1/12) -->
        <move id="4" angle="6.79"/> <move id="6" angle="24.54"/> <move id="8" angle="1.00"/> <move id="10" angle="-26.58"/> <move id="12" angle="-6.79"/>
        <move id="5" angle="-12.22"/> <move id="7" angle="14.76"/> <move id="9" angle="-32.98"/> <move id="11" angle="18.22"/> <move id="13" angle="12.22"/>
    </slot>
    <slot delta="0.080">   <!-- 194: recover: stand on both feet (2/12) -->
        <move id="4" angle="6.31"/> <move id="6" angle="24.01"/> <move id="8" angle="1.00"/> <move id="10" angle="-26.05"/> <move id="12" angle="-6.31"/>
        <move id="5" angle="-11.75"/> <move id="7" angle="14.39"/> <move id="9" angle="-33.66"/> <move id="11" angle="19.27"/> <move id="13" angle="11.75"/>
    </slot>
    <slot delta="0.080">   <!-- 195: recover: stand on both feet (3/12) -->
        <move id="4" angle="5.54"/> <move id="6" angle="23.14"/> <move id="8" angle="1.00"/> <move id="10" angle="-25.18"/> <move id="12" angle="-5.54"/>
        <move id="5" angle="-11.01"/> <move id="7" angle="13.71"/> <move id="9" angle="-34.57"/> <move id="11" angle="20.86"/> <move id="13" angle="11.01"/>
    </slot>
    <slot delta="0.080">   <!-- 196: recover: stand on both feet (4/12) -->
        <move id="4" angle="4.53"/> <move id="6" angle="21.99"/> <move id="8" angle="1.00"/> <move id="10" angle="-24.03"/> <move id="12" angle="-4.53"/>
        <move id="5" angle="-10.03"/> <move id="7" angle="12.68"/> <move id="9" angle="-35.45"/> <move id="11" angle="22.78"/> <move id="13" angle="10.03"/>
    </slot>
    <slot delta="0.080">   <!-- 197: recover: stand on both feet (5/12) -->
        <move id="4" angle="3.36"/> <move id="6" angle="20.61"/> <move id="8" angle="1.00"/> <move id="10" angle="-22.65"/> <move id="12" angle="-3.36"/>
        <move id="5" angle="-8.88"/> <move id="7" angle="11.29"/> <move id="9" angle="-36.08"/> <move id="11" angle="24.79"/> <move id="13" angle="8.88"/>
    </slot>
    <slot delta="0.080">   <!-- 198: recover: stand on both feet (6/12) -->
        <move id="4" angle="2.10"/> <move id="6" angle="19.08"/> <move id="8" angle="1.00"/> <move id="10" angle="-21.12"/> <move id="12" angle="-2.10"/>
        <move id="5" angle="-7.64"/> <move id="7" angle="9.59"/> <move id="9" angle="-36.28"/> <move id="11" angle="26.69"/> <move id="13" angle="7.64"/>
    </slot>
    <slot delta="0.080">   <!-- 199: recover: stand on both feet (7/12) -->
        <move id="4" angle="0.83"/> <move id="6" angle="24.90"/> <move id="8" angle="-14.25"/> <move id="10" angle="-10.65"/> <move id="12" angle="-0.83"/>
        <move id="5" angle="-6.39"/> <move id="7" angle="7.67"/> <move id="9" angle="-36.00"/> <move id="11" angle="28.33"/> <move id="13" angle="6.39"/>
    </slot>
    <slot delta="0.080">   <!-- 200: recover: stand on both feet (8/12) -->
        <move id="4" angle="-0.35"/> <move id="6" angle="26.14"/> <move id="8" angle="-20.33"/> <move id="10" angle="-5.82"/> <move id="12" angle="0.35"/>
        <move id="5" angle="-5.23"/> <move id="7" angle="5.70"/> <move id="9" angle="-35.31"/> <move id="11" angle="29.60"/> <move id="13" angle="5.23"/>
    </slot>
    <slot delta="0.080">   <!-- 201: recover: stand on both feet (9/12) -->
        <move id="4" angle="-1.36"/> <move id="6" angle="26.51"/> <move id="8" angle="-24.06"/> <move id="10" angle="-2.45"/> <move id="12" angle="1.36"/>
        <move id="5" angle="-4.22"/> <move id="7" angle="3.86"/> <move id="9" angle="-34.36"/> <move id="11" angle="30.50"/> <move id="13" angle="4.22"/>
    </slot>
    <slot delta="0.080">   <!-- 202: recover: stand on both feet (10/12) -->
        <move id="4" angle="-2.14"/> <move id="6" angle="26.52"/> <move id="8" angle="-26.35"/> <move id="10" angle="-0.17"/> <move id="12" angle="2.14"/>
        <move id="5" angle="-3.45"/> <move id="7" angle="2.35"/> <move id="9" angle="-33.39"/> <move id="11" angle="31.04"/> <move id="13" angle="3.45"/>
    </slot>
    <slot delta="0.080">   <!-- 203: recover: stand on both feet (11/12) -->
        <move id="4" angle="-2.63"/> <move id="6" angle="26.43"/> <move id="8" angle="-27.59"/> <move id="10" angle="1.16"/> <move id="12" angle="2.63"/>
        <move id="5" angle="-2.96"/> <move id="7" angle="1.36"/> <move id="9" angle="-32.68"/> <move id="11" angle="31.32"/> <move id="13" angle="2.96"/>
    </slot>
    <slot delta="0.080">   <!-- 204: recover: stand on both feet (12/12) -->
        <move id="4" angle="-2.79"/> <move id="6" angle="26.38"/> <move id="8" angle="-27.98"/> <move id="10" angle="1.60"/> <move id="12" angle="2.79"/>
        <move id="5" angle="-2.79"/> <move id="7" angle="1.01"/> <move id="9" angle="-32.41"/> <move id="11" angle="31.41"/> <move id="13" angle="2.79"/>
    </slot>
</behavior>
