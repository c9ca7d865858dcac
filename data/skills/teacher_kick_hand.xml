<?xml version="1.0" encoding="utf-8"?>
<!-- teacher_kick.xml: designed by hand (not optimized), FC Portugal slot XML for ksobi's slot executor, NAO type 0.
     How it was designed, phase by phase (angles were computed from foot/torso positions with a hand-written
     leg IK checked against the embedded model's forward kinematics; positions are relative to the ball in the
     kick frame, x forward, y left):
     1. stance (slot 0): crouched, torso 0.36 m high, feet side by side 10 cm apart, arms down.
     2. two slow steps toward the ball (slots 1-92, 1.8 s each): shift the torso over the support foot (0.9 s),
        lift the swing foot 3 cm (0.3 s), move it forward (0.3 s), put it down (0.3 s).
        Step 1: right foot +6 cm. Step 2: left (kicking) foot +11.5 cm to just behind the ball.
        Every transition is split into 0.04 s sub-slots on a cosine profile: coarser slots give velocity steps
        that made the stiff servos hop the robot off the ground in double support.
     3. plant (slots 93-138): weight onto the left foot, step the right (support) foot +12.5 cm and set it
        beside the ball (measured: foot centre 7 cm behind and 11.5 cm right of the ball centre, its front level
        with the ball centre; left toe 2 cm behind the ball); slot 138 sets it.
     4. kick (slots 139-163): weight onto the support foot and rise to 0.37 m, lift the left foot, backswing in
        two legs through a waypoint (lj1 0, lj2 20, lj3 10, lj4 -100, lj5 40, lj6 -20) that keeps the foot about
        2 cm above the ground, to lj1 0.5, lj2 14.5, lj3 36, lj4 -127, lj5 -29 (ksobi convention); swing slot
        160 (0.12 s): hip pitch, knee and ankle pitch (toes up) at the 7 deg/cycle cap, hip yaw-pitch down
        3.5 deg/cycle, hip roll inward 1.75 deg/cycle (foot at least 1 cm above the ground). The ball is struck by the front top edge of the foot (lofted, about 25 deg up),
        then three follow-through slots slow the leg to 60, 30 and 10 % speed (a dead stop made the support
        foot hop and slip).
     5. recover (slots 164-172): swing the leg back in 0.6 s, put the foot down beside the support foot, move
        the torso between the feet.
     The start pose is the planned one moved 1 cm forward (the steps come up about 1 cm short) and turned by
     -15 deg about the ball: the kick leaves about 15 deg to the robot's left, so it now heads at the target.
     Measured with: build/ksobi evaluate data/skills/teacher_kick.xml, options trials 100, threads 2, seed S, json
     (each option takes two leading dashes on the command line; no dashes here to keep the comment valid XML;
     default noise: start +-0.01 m / +-1 deg, ball +-0.005 m; settle 1 s):
       seed 1: mean 6.00 m, sd 0.39 m, min 5.00, max 6.82, 0 falls / 100 (0 failures of any kind)
       seeds 2-5: mean 5.87 / 6.01 / 6.00 / 5.95 m, sd 0.45 / 0.43 / 0.46 / 0.50 m, 0 failures in 400 trials
       angle to the target about 1.6 deg (seed 1: final y -0.12 m, sd 0.17); ball peak height median 0.25 m
       (0.04-0.65); with the settle option at 3 s (seed 1, 100 trials): mean 5.90 m, 0 failures.
     Plant keyframe 138, kick keyframe 160. -->
<behavior description="teacher long kick with the left leg: two slow steps toward the ball, plant the right foot beside the ball, backswing, swing, follow through, recover" auto_head="0" ksobi_start_pose="-0.2799,0.0180,-15" ksobi_plant_keyframe="138" ksobi_kick_keyframe="160">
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
        <move id="4" angle="17.20"/> <move id="6" angle="-1.49"/> <move id="8" angle="-32.58"/> <move id="10" angle="34.06"/> <move id="12" angle="-17.20"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 70: step 2: lift the left foot (2/8) -->
        <move id="4" angle="17.47"/> <move id="6" angle="1.60"/> <move id="8" angle="-38.46"/> <move id="10" angle="36.86"/> <move id="12" angle="-17.47"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 71: step 2: lift the left foot (3/8) -->
        <move id="4" angle="17.90"/> <move id="6" angle="5.65"/> <move id="8" angle="-45.95"/> <move id="10" angle="40.30"/> <move id="12" angle="-17.90"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 72: step 2: lift the left foot (4/8) -->
        <move id="4" angle="18.43"/> <move id="6" angle="9.88"/> <move id="8" angle="-53.51"/> <move id="10" angle="43.64"/> <move id="12" angle="-18.43"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 73: step 2: lift the left foot (5/8) -->
        <move id="4" angle="19.00"/> <move id="6" angle="13.74"/> <move id="8" angle="-60.17"/> <move id="10" angle="46.43"/> <move id="12" angle="-19.00"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 74: step 2: lift the left foot (6/8) -->
        <move id="4" angle="19.50"/> <move id="6" angle="16.82"/> <move id="8" angle="-65.30"/> <move id="10" angle="48.48"/> <move id="12" angle="-19.50"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 75: step 2: lift the left foot (7/8) -->
        <move id="4" angle="19.86"/> <move id="6" angle="18.80"/> <move id="8" angle="-68.52"/> <move id="10" angle="49.72"/> <move id="12" angle="-19.86"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 76: step 2: lift the left foot (8/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="19.49"/> <move id="8" angle="-69.61"/> <move id="10" angle="50.12"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 77: step 2: move it forward (1/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="20.82"/> <move id="8" angle="-70.14"/> <move id="10" angle="49.32"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 78: step 2: move it forward (2/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="24.52"/> <move id="8" angle="-71.31"/> <move id="10" angle="46.79"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 79: step 2: move it forward (3/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="29.72"/> <move id="8" angle="-72.13"/> <move id="10" angle="42.41"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 80: step 2: move it forward (4/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="35.26"/> <move id="8" angle="-71.68"/> <move id="10" angle="36.41"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 81: step 2: move it forward (5/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="40.05"/> <move id="8" angle="-69.67"/> <move id="10" angle="29.63"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 82: step 2: move it forward (6/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="43.41"/> <move id="8" angle="-66.73"/> <move id="10" angle="23.31"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 83: step 2: move it forward (7/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="45.26"/> <move id="8" angle="-64.08"/> <move id="10" angle="18.82"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 84: step 2: move it forward (8/8) -->
        <move id="4" angle="19.98"/> <move id="6" angle="45.82"/> <move id="8" angle="-63.01"/> <move id="10" angle="17.19"/> <move id="12" angle="-19.98"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 85: step 2: put it down (1/8) -->
        <move id="4" angle="19.86"/> <move id="6" angle="45.28"/> <move id="8" angle="-62.02"/> <move id="10" angle="16.73"/> <move id="12" angle="-19.86"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 86: step 2: put it down (2/8) -->
        <move id="4" angle="19.50"/> <move id="6" angle="43.71"/> <move id="8" angle="-59.09"/> <move id="10" angle="15.39"/> <move id="12" angle="-19.50"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 87: step 2: put it down (3/8) -->
        <move id="4" angle="19.00"/> <move id="6" angle="41.23"/> <move id="8" angle="-54.45"/> <move id="10" angle="13.21"/> <move id="12" angle="-19.00"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 88: step 2: put it down (4/8) -->
        <move id="4" angle="18.43"/> <move id="6" angle="38.09"/> <move id="8" angle="-48.44"/> <move id="10" angle="10.35"/> <move id="12" angle="-18.43"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 89: step 2: put it down (5/8) -->
        <move id="4" angle="17.90"/> <move id="6" angle="34.59"/> <move id="8" angle="-41.63"/> <move id="10" angle="7.04"/> <move id="12" angle="-17.90"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 90: step 2: put it down (6/8) -->
        <move id="4" angle="17.47"/> <move id="6" angle="31.21"/> <move id="8" angle="-34.92"/> <move id="10" angle="3.71"/> <move id="12" angle="-17.47"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 91: step 2: put it down (7/8) -->
        <move id="4" angle="17.20"/> <move id="6" angle="28.61"/> <move id="8" angle="-29.68"/> <move id="10" angle="1.07"/> <move id="12" angle="-17.20"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 92: step 2: put it down (8/8) -->
        <move id="4" angle="17.10"/> <move id="6" angle="27.61"/> <move id="8" angle="-27.63"/> <move id="10" angle="0.02"/> <move id="12" angle="-17.10"/>
        <move id="5" angle="-17.10"/> <move id="7" angle="18.99"/> <move id="9" angle="-41.80"/> <move id="11" angle="22.81"/> <move id="13" angle="17.10"/>
    </slot>
    <slot delta="0.040">   <!-- 93: plant: weight onto the left foot (1/22) -->
        <move id="4" angle="16.95"/> <move id="6" angle="27.76"/> <move id="8" angle="-28.10"/> <move id="10" angle="0.34"/> <move id="12" angle="-16.95"/>
        <move id="5" angle="-16.95"/> <move id="7" angle="19.02"/> <move id="9" angle="-42.04"/> <move id="11" angle="23.02"/> <move id="13" angle="16.95"/>
    </slot>
    <slot delta="0.040">   <!-- 94: plant: weight onto the left foot (2/22) -->
        <move id="4" angle="16.50"/> <move id="6" angle="28.19"/> <move id="8" angle="-29.46"/> <move id="10" angle="1.27"/> <move id="12" angle="-16.50"/>
        <move id="5" angle="-16.50"/> <move id="7" angle="19.09"/> <move id="9" angle="-42.72"/> <move id="11" angle="23.63"/> <move id="13" angle="16.50"/>
    </slot>
    <slot delta="0.040">   <!-- 95: plant: weight onto the left foot (3/22) -->
        <move id="4" angle="15.76"/> <move id="6" angle="28.82"/> <move id="8" angle="-31.52"/> <move id="10" angle="2.70"/> <move id="12" angle="-15.76"/>
        <move id="5" angle="-15.76"/> <move id="7" angle="19.18"/> <move id="9" angle="-43.79"/> <move id="11" angle="24.60"/> <move id="13" angle="15.76"/>
    </slot>
    <slot delta="0.040">   <!-- 96: plant: weight onto the left foot (4/22) -->
        <move id="4" angle="14.73"/> <move id="6" angle="29.54"/> <move id="8" angle="-34.06"/> <move id="10" angle="4.52"/> <move id="12" angle="-14.73"/>
        <move id="5" angle="-14.73"/> <move id="7" angle="19.24"/> <move id="9" angle="-45.11"/> <move id="11" angle="25.87"/> <move id="13" angle="14.73"/>
    </slot>
    <slot delta="0.040">   <!-- 97: plant: weight onto the left foot (5/22) -->
        <move id="4" angle="13.43"/> <move id="6" angle="30.25"/> <move id="8" angle="-36.84"/> <move id="10" angle="6.59"/> <move id="12" angle="-13.43"/>
        <move id="5" angle="-13.43"/> <move id="7" angle="19.22"/> <move id="9" angle="-46.58"/> <move id="11" angle="27.35"/> <move id="13" angle="13.43"/>
    </slot>
    <slot delta="0.040">   <!-- 98: plant: weight onto the left foot (6/22) -->
        <move id="4" angle="11.88"/> <move id="6" angle="30.86"/> <move id="8" angle="-39.68"/> <move id="10" angle="8.82"/> <move id="12" angle="-11.88"/>
        <move id="5" angle="-11.88"/> <move id="7" angle="19.07"/> <move id="9" angle="-48.04"/> <move id="11" angle="28.97"/> <move id="13" angle="11.88"/>
    </slot>
    <slot delta="0.040">   <!-- 99: plant: weight onto the left foot (7/22) -->
        <move id="4" angle="10.10"/> <move id="6" angle="31.30"/> <move id="8" angle="-42.39"/> <move id="10" angle="11.10"/> <move id="12" angle="-10.10"/>
        <move id="5" angle="-10.10"/> <move id="7" angle="18.75"/> <move id="9" angle="-49.38"/> <move id="11" angle="30.63"/> <move id="13" angle="10.10"/>
    </slot>
    <slot delta="0.040">   <!-- 100: plant: weight onto the left foot (8/22) -->
        <move id="4" angle="8.13"/> <move id="6" angle="31.52"/> <move id="8" angle="-44.87"/> <move id="10" angle="13.34"/> <move id="12" angle="-8.13"/>
        <move id="5" angle="-8.13"/> <move id="7" angle="18.23"/> <move id="9" angle="-50.49"/> <move id="11" angle="32.26"/> <move id="13" angle="8.13"/>
    </slot>
    <slot delta="0.040">   <!-- 101: plant: weight onto the left foot (9/22) -->
        <move id="4" angle="6.00"/> <move id="6" angle="31.50"/> <move id="8" angle="-46.99"/> <move id="10" angle="15.49"/> <move id="12" angle="-6.00"/>
        <move id="5" angle="-6.00"/> <move id="7" angle="17.49"/> <move id="9" angle="-51.26"/> <move id="11" angle="33.77"/> <move id="13" angle="6.00"/>
    </slot>
    <slot delta="0.040">   <!-- 102: plant: weight onto the left foot (10/22) -->
        <move id="4" angle="3.76"/> <move id="6" angle="31.21"/> <move id="8" angle="-48.69"/> <move id="10" angle="17.48"/> <move id="12" angle="-3.76"/>
        <move id="5" angle="-3.76"/> <move id="7" angle="16.53"/> <move id="9" angle="-51.64"/> <move id="11" angle="35.11"/> <move id="13" angle="3.76"/>
    </slot>
    <slot delta="0.040">   <!-- 103: plant: weight onto the left foot (11/22) -->
        <move id="4" angle="1.47"/> <move id="6" angle="30.67"/> <move id="8" angle="-49.94"/> <move id="10" angle="19.27"/> <move id="12" angle="-1.47"/>
        <move id="5" angle="-1.47"/> <move id="7" angle="15.35"/> <move id="9" angle="-51.58"/> <move id="11" angle="36.22"/> <move id="13" angle="1.47"/>
    </slot>
    <slot delta="0.040">   <!-- 104: plant: weight onto the left foot (12/22) -->
        <move id="4" angle="-0.83"/> <move id="6" angle="29.89"/> <move id="8" angle="-50.71"/> <move id="10" angle="20.82"/> <move id="12" angle="0.83"/>
        <move id="5" angle="0.83"/> <move id="7" angle="13.99"/> <move id="9" angle="-51.06"/> <move id="11" angle="37.07"/> <move id="13" angle="-0.83"/>
    </slot>
    <slot delta="0.040">   <!-- 105: plant: weight onto the left foot (13/22) -->
        <move id="4" angle="-3.08"/> <move id="6" angle="28.91"/> <move id="8" angle="-51.01"/> <move id="10" angle="22.10"/> <move id="12" angle="3.08"/>
        <move id="5" angle="3.08"/> <move id="7" angle="12.48"/> <move id="9" angle="-50.11"/> <move id="11" angle="37.63"/> <move id="13" angle="-3.08"/>
    </slot>
    <slot delta="0.040">   <!-- 106: plant: weight onto the left foot (14/22) -->
        <move id="4" angle="-5.23"/> <move id="6" angle="27.77"/> <move id="8" angle="-50.89"/> <move id="10" angle="23.12"/> <move id="12" angle="5.23"/>
        <move id="5" angle="5.23"/> <move id="7" angle="10.86"/> <move id="9" angle="-48.76"/> <move id="11" angle="37.90"/> <move id="13" angle="-5.23"/>
    </slot>
    <slot delta="0.040">   <!-- 107: plant: weight onto the left foot (15/22) -->
        <move id="4" angle="-7.23"/> <move id="6" angle="26.54"/> <move id="8" angle="-50.41"/> <move id="10" angle="23.87"/> <move id="12" angle="7.23"/>
        <move id="5" angle="7.23"/> <move id="7" angle="9.18"/> <move id="9" angle="-47.09"/> <move id="11" angle="37.91"/> <move id="13" angle="-7.23"/>
    </slot>
    <slot delta="0.040">   <!-- 108: plant: weight onto the left foot (16/22) -->
        <move id="4" angle="-9.04"/> <move id="6" angle="25.28"/> <move id="8" angle="-49.66"/> <move id="10" angle="24.38"/> <move id="12" angle="9.04"/>
        <move id="5" angle="9.04"/> <move id="7" angle="7.51"/> <move id="9" angle="-45.20"/> <move id="11" angle="37.69"/> <move id="13" angle="-9.04"/>
    </slot>
    <slot delta="0.040">   <!-- 109: plant: weight onto the left foot (17/22) -->
        <move id="4" angle="-10.62"/> <move id="6" angle="24.06"/> <move id="8" angle="-48.74"/> <move id="10" angle="24.69"/> <move id="12" angle="10.62"/>
        <move id="5" angle="10.62"/> <move id="7" angle="5.90"/> <move id="9" angle="-43.20"/> <move id="11" angle="37.30"/> <move id="13" angle="-10.62"/>
    </slot>
    <slot delta="0.040">   <!-- 110: plant: weight onto the left foot (18/22) -->
        <move id="4" angle="-11.95"/> <move id="6" angle="22.93"/> <move id="8" angle="-47.77"/> <move id="10" angle="24.83"/> <move id="12" angle="11.95"/>
        <move id="5" angle="11.95"/> <move id="7" angle="4.44"/> <move id="9" angle="-41.25"/> <move id="11" angle="36.81"/> <move id="13" angle="-11.95"/>
    </slot>
    <slot delta="0.040">   <!-- 111: plant: weight onto the left foot (19/22) -->
        <move id="4" angle="-13.00"/> <move id="6" angle="21.98"/> <move id="8" angle="-46.85"/> <move id="10" angle="24.87"/> <move id="12" angle="13.00"/>
        <move id="5" angle="13.00"/> <move id="7" angle="3.20"/> <move id="9" angle="-39.49"/> <move id="11" angle="36.30"/> <move id="13" angle="-13.00"/>
    </slot>
    <slot delta="0.040">   <!-- 112: plant: weight onto the left foot (20/22) -->
        <move id="4" angle="-13.77"/> <move id="6" angle="21.25"/> <move id="8" angle="-46.10"/> <move id="10" angle="24.86"/> <move id="12" angle="13.77"/>
        <move id="5" angle="13.77"/> <move id="7" angle="2.24"/> <move id="9" angle="-38.09"/> <move id="11" angle="35.85"/> <move id="13" angle="-13.77"/>
    </slot>
    <slot delta="0.040">   <!-- 113: plant: weight onto the left foot (21/22) -->
        <move id="4" angle="-14.23"/> <move id="6" angle="20.79"/> <move id="8" angle="-45.62"/> <move id="10" angle="24.83"/> <move id="12" angle="14.23"/>
        <move id="5" angle="14.23"/> <move id="7" angle="1.63"/> <move id="9" angle="-37.18"/> <move id="11" angle="35.55"/> <move id="13" angle="-14.23"/>
    </slot>
    <slot delta="0.040">   <!-- 114: plant: weight onto the left foot (22/22) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.38"/> <move id="7" angle="1.43"/> <move id="9" angle="-36.87"/> <move id="11" angle="35.44"/> <move id="13" angle="-14.38"/>
    </slot>
    <slot delta="0.040">   <!-- 115: plant: lift the right foot (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.46"/> <move id="7" angle="2.50"/> <move id="9" angle="-38.86"/> <move id="11" angle="36.36"/> <move id="13" angle="-14.46"/>
    </slot>
    <slot delta="0.040">   <!-- 116: plant: lift the right foot (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.70"/> <move id="7" angle="5.36"/> <move id="9" angle="-44.05"/> <move id="11" angle="38.70"/> <move id="13" angle="-14.70"/>
    </slot>
    <slot delta="0.040">   <!-- 117: plant: lift the right foot (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.07"/> <move id="7" angle="9.23"/> <move id="9" angle="-50.89"/> <move id="11" angle="41.66"/> <move id="13" angle="-15.07"/>
    </slot>
    <slot delta="0.040">   <!-- 118: plant: lift the right foot (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.52"/> <move id="7" angle="13.40"/> <move id="9" angle="-57.97"/> <move id="11" angle="44.57"/> <move id="13" angle="-15.52"/>
    </slot>
    <slot delta="0.040">   <!-- 119: plant: lift the right foot (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.01"/> <move id="7" angle="17.28"/> <move id="9" angle="-64.29"/> <move id="11" angle="47.00"/> <move id="13" angle="-16.01"/>
    </slot>
    <slot delta="0.040">   <!-- 120: plant: lift the right foot (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.45"/> <move id="7" angle="20.42"/> <move id="9" angle="-69.19"/> <move id="11" angle="48.77"/> <move id="13" angle="-16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 121: plant: lift the right foot (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.75"/> <move id="7" angle="22.46"/> <move id="9" angle="-72.28"/> <move id="11" angle="49.83"/> <move id="13" angle="-16.75"/>
    </slot>
    <slot delta="0.040">   <!-- 122: plant: lift the right foot (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="23.16"/> <move id="9" angle="-73.33"/> <move id="11" angle="50.17"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 123: plant: move it beside the ball (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="24.59"/> <move id="9" angle="-73.77"/> <move id="11" angle="49.18"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 124: plant: move it beside the ball (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="28.52"/> <move id="9" angle="-74.60"/> <move id="11" angle="46.09"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 125: plant: move it beside the ball (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="33.98"/> <move id="9" angle="-74.78"/> <move id="11" angle="40.80"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 126: plant: move it beside the ball (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="39.66"/> <move id="9" angle="-73.33"/> <move id="11" angle="33.67"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 127: plant: move it beside the ball (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="44.36"/> <move id="9" angle="-70.05"/> <move id="11" angle="25.69"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 128: plant: move it beside the ball (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="47.44"/> <move id="9" angle="-65.76"/> <move id="11" angle="18.31"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 129: plant: move it beside the ball (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="48.97"/> <move id="9" angle="-62.04"/> <move id="11" angle="13.07"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 130: plant: move it beside the ball (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.86"/> <move id="7" angle="49.40"/> <move id="9" angle="-60.56"/> <move id="11" angle="11.16"/> <move id="13" angle="-16.86"/>
    </slot>
    <slot delta="0.040">   <!-- 131: plant: set the support foot (1/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.75"/> <move id="7" angle="48.82"/> <move id="9" angle="-59.54"/> <move id="11" angle="10.72"/> <move id="13" angle="-16.75"/>
    </slot>
    <slot delta="0.040">   <!-- 132: plant: set the support foot (2/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.45"/> <move id="7" angle="47.14"/> <move id="9" angle="-56.55"/> <move id="11" angle="9.41"/> <move id="13" angle="-16.45"/>
    </slot>
    <slot delta="0.040">   <!-- 133: plant: set the support foot (3/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="16.01"/> <move id="7" angle="44.49"/> <move id="9" angle="-51.77"/> <move id="11" angle="7.28"/> <move id="13" angle="-16.01"/>
    </slot>
    <slot delta="0.040">   <!-- 134: plant: set the support foot (4/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.52"/> <move id="7" angle="41.12"/> <move id="9" angle="-45.53"/> <move id="11" angle="4.41"/> <move id="13" angle="-15.52"/>
    </slot>
    <slot delta="0.040">   <!-- 135: plant: set the support foot (5/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="15.07"/> <move id="7" angle="37.34"/> <move id="9" angle="-38.36"/> <move id="11" angle="1.01"/> <move id="13" angle="-15.07"/>
    </slot>
    <slot delta="0.040">   <!-- 136: plant: set the support foot (6/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.70"/> <move id="7" angle="33.63"/> <move id="9" angle="-31.11"/> <move id="11" angle="-2.51"/> <move id="13" angle="-14.70"/>
    </slot>
    <slot delta="0.040">   <!-- 137: plant: set the support foot (7/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.46"/> <move id="7" angle="30.68"/> <move id="9" angle="-25.25"/> <move id="11" angle="-5.43"/> <move id="13" angle="-14.46"/>
    </slot>
    <slot delta="0.040">   <!-- 138: plant: set the support foot (8/8) -->
        <move id="4" angle="-14.38"/> <move id="6" angle="20.63"/> <move id="8" angle="-45.45"/> <move id="10" angle="24.81"/> <move id="12" angle="14.38"/>
        <move id="5" angle="14.38"/> <move id="7" angle="29.50"/> <move id="9" angle="-22.87"/> <move id="11" angle="-6.63"/> <move id="13" angle="-14.38"/>
    </slot>
    <slot delta="0.100">   <!-- 139: kick: weight onto the support foot (1/10) -->
        <move id="4" angle="-13.72"/> <move id="6" angle="20.36"/> <move id="8" angle="-45.91"/> <move id="10" angle="25.56"/> <move id="12" angle="13.72"/>
        <move id="5" angle="13.72"/> <move id="7" angle="30.04"/> <move id="9" angle="-24.94"/> <move id="11" angle="-5.10"/> <move id="13" angle="-13.72"/>
    </slot>
    <slot delta="0.100">   <!-- 140: kick: weight onto the support foot (2/10) -->
        <move id="4" angle="-11.80"/> <move id="6" angle="19.40"/> <move id="8" angle="-46.95"/> <move id="10" angle="27.55"/> <move id="12" angle="11.80"/>
        <move id="5" angle="11.80"/> <move id="7" angle="31.07"/> <move id="9" angle="-29.86"/> <move id="11" angle="-1.21"/> <move id="13" angle="-11.80"/>
    </slot>
    <slot delta="0.100">   <!-- 141: kick: weight onto the support foot (3/10) -->
        <move id="4" angle="-8.78"/> <move id="6" angle="17.49"/> <move id="8" angle="-47.67"/> <move id="10" angle="30.18"/> <move id="12" angle="8.78"/>
        <move id="5" angle="8.78"/> <move id="7" angle="31.58"/> <move id="9" angle="-35.33"/> <move id="11" angle="3.75"/> <move id="13" angle="-8.78"/>
    </slot>
    <slot delta="0.100">   <!-- 142: kick: weight onto the support foot (4/10) -->
        <move id="4" angle="-4.95"/> <move id="6" angle="14.42"/> <move id="8" angle="-47.04"/> <move id="10" angle="32.62"/> <move id="12" angle="4.95"/>
        <move id="5" angle="4.95"/> <move id="7" angle="30.94"/> <move id="9" angle="-39.66"/> <move id="11" angle="8.73"/> <move id="13" angle="-4.95"/>
    </slot>
    <slot delta="0.100">   <!-- 143: kick: weight onto the support foot (5/10) -->
        <move id="4" angle="-0.72"/> <move id="6" angle="10.17"/> <move id="8" angle="-44.29"/> <move id="10" angle="34.12"/> <move id="12" angle="0.72"/>
        <move id="5" angle="0.72"/> <move id="7" angle="28.96"/> <move id="9" angle="-41.95"/> <move id="11" angle="12.99"/> <move id="13" angle="-0.72"/>
    </slot>
    <slot delta="0.100">   <!-- 144: kick: weight onto the support foot (6/10) -->
        <move id="4" angle="3.46"/> <move id="6" angle="4.92"/> <move id="8" angle="-39.05"/> <move id="10" angle="34.12"/> <move id="12" angle="-3.46"/>
        <move id="5" angle="-3.46"/> <move id="7" angle="25.85"/> <move id="9" angle="-41.90"/> <move id="11" angle="16.05"/> <move id="13" angle="3.46"/>
    </slot>
    <slot delta="0.100">   <!-- 145: kick: weight onto the support foot (7/10) -->
        <move id="4" angle="7.14"/> <move id="6" angle="-0.97"/> <move id="8" angle="-31.41"/> <move id="10" angle="32.37"/> <move id="12" angle="-7.14"/>
        <move id="5" angle="-7.14"/> <move id="7" angle="22.14"/> <move id="9" angle="-39.86"/> <move id="11" angle="17.72"/> <move id="13" angle="7.14"/>
    </slot>
    <slot delta="0.100">   <!-- 146: kick: weight onto the support foot (8/10) -->
        <move id="4" angle="9.99"/> <move id="6" angle="-7.10"/> <move id="8" angle="-21.87"/> <move id="10" angle="28.97"/> <move id="12" angle="-9.99"/>
        <move id="5" angle="-9.99"/> <move id="7" angle="18.54"/> <move id="9" angle="-36.73"/> <move id="11" angle="18.19"/> <move id="13" angle="9.99"/>
    </slot>
    <slot delta="0.100">   <!-- 147: kick: weight onto the support foot (9/10) -->
        <move id="4" angle="11.77"/> <move id="6" angle="-12.95"/> <move id="8" angle="-11.43"/> <move id="10" angle="24.38"/> <move id="12" angle="-11.77"/>
        <move id="5" angle="-11.77"/> <move id="7" angle="15.87"/> <move id="9" angle="-33.89"/> <move id="11" angle="18.01"/> <move id="13" angle="11.77"/>
    </slot>
    <slot delta="0.100">   <!-- 148: kick: weight onto the support foot (10/10) -->
        <move id="4" angle="12.38"/> <move id="6" angle="-16.49"/> <move id="8" angle="-4.45"/> <move id="10" angle="20.94"/> <move id="12" angle="-12.38"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 149: kick: lift the kicking foot (1/3) -->
        <move id="4" angle="12.84"/> <move id="6" angle="-9.45"/> <move id="8" angle="-24.06"/> <move id="10" angle="33.52"/> <move id="12" angle="-12.84"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 150: kick: lift the kicking foot (2/3) -->
        <move id="4" angle="13.85"/> <move id="6" angle="-5.60"/> <move id="8" angle="-41.52"/> <move id="10" angle="47.12"/> <move id="12" angle="-13.85"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 151: kick: lift the kicking foot (3/3) -->
        <move id="4" angle="14.42"/> <move id="6" angle="-5.03"/> <move id="8" angle="-47.58"/> <move id="10" angle="52.61"/> <move id="12" angle="-14.42"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 152: kick: backswing 1/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="15.24"/> <move id="6" angle="-2.83"/> <move id="8" angle="-55.26"/> <move id="10" angle="50.76"/>
        <move id="12" angle="-15.24"/>
    </slot>
    <slot delta="0.100">   <!-- 153: kick: backswing 2/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="17.21"/> <move id="6" angle="2.48"/> <move id="8" angle="-73.79"/> <move id="10" angle="46.30"/>
        <move id="12" angle="-17.21"/>
    </slot>
    <slot delta="0.100">   <!-- 154: kick: backswing 3/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="19.18"/> <move id="6" angle="7.80"/> <move id="8" angle="-92.32"/> <move id="10" angle="41.85"/>
        <move id="12" angle="-19.18"/>
    </slot>
    <slot delta="0.100">   <!-- 155: kick: backswing 4/8 -->
        <move id="2" angle="0.00"/> <move id="4" angle="20.00"/> <move id="6" angle="10.00"/> <move id="8" angle="-100.00"/> <move id="10" angle="40.00"/>
        <move id="12" angle="-20.00"/>
    </slot>
    <slot delta="0.100">   <!-- 156: kick: backswing 5/8 -->
        <move id="2" angle="0.07"/> <move id="4" angle="19.19"/> <move id="6" angle="13.81"/> <move id="8" angle="-103.95"/> <move id="10" angle="29.88"/>
        <move id="12" angle="-17.07"/>
    </slot>
    <slot delta="0.100">   <!-- 157: kick: backswing 6/8 -->
        <move id="2" angle="0.25"/> <move id="4" angle="17.23"/> <move id="6" angle="23.01"/> <move id="8" angle="-113.50"/> <move id="10" angle="5.46"/>
        <move id="12" angle="-10.00"/>
    </slot>
    <slot delta="0.100">   <!-- 158: kick: backswing 7/8 -->
        <move id="2" angle="0.43"/> <move id="4" angle="15.26"/> <move id="6" angle="32.20"/> <move id="8" angle="-123.04"/> <move id="10" angle="-18.97"/>
        <move id="12" angle="-2.93"/>
    </slot>
    <slot delta="0.100">   <!-- 159: kick: backswing 8/8 -->
        <move id="2" angle="0.50"/> <move id="4" angle="14.45"/> <move id="6" angle="36.01"/> <move id="8" angle="-126.99"/> <move id="10" angle="-29.09"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.120">   <!-- 160: kick: swing -->
        <move id="2" angle="-20.50"/> <move id="4" angle="3.95"/> <move id="6" angle="78.19"/> <move id="8" angle="-84.81"/> <move id="10" angle="13.09"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 161: kick: follow through (60 % speed) -->
        <move id="2" angle="-24.70"/> <move id="4" angle="1.85"/> <move id="6" angle="86.63"/> <move id="8" angle="-76.37"/> <move id="10" angle="21.53"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 162: kick: follow through (30 % speed) -->
        <move id="2" angle="-26.80"/> <move id="4" angle="0.80"/> <move id="6" angle="90.84"/> <move id="8" angle="-72.16"/> <move id="10" angle="25.74"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.040">   <!-- 163: kick: follow through (10 % speed) -->
        <move id="2" angle="-27.50"/> <move id="4" angle="0.45"/> <move id="6" angle="92.25"/> <move id="8" angle="-70.75"/> <move id="10" angle="27.15"/>
        <move id="12" angle="0.00"/>
    </slot>
    <slot delta="0.600">   <!-- 164: recover: swing the leg back -->
        <move id="4" angle="8.13"/> <move id="6" angle="47.32"/> <move id="8" angle="-39.62"/> <move id="10" angle="-7.70"/> <move id="12" angle="-8.13"/>
        <move id="2" angle="0.00"/>
    </slot>
    <slot delta="0.100">   <!-- 165: recover: put the kicking foot down (1/3) -->
        <move id="4" angle="7.80"/> <move id="6" angle="41.47"/> <move id="8" angle="-28.88"/> <move id="10" angle="-12.58"/> <move id="12" angle="-7.80"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 166: recover: put the kicking foot down (2/3) -->
        <move id="4" angle="7.21"/> <move id="6" angle="25.58"/> <move id="8" angle="1.00"/> <move id="10" angle="-27.62"/> <move id="12" angle="-7.21"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.100">   <!-- 167: recover: put the kicking foot down (3/3) -->
        <move id="4" angle="6.95"/> <move id="6" angle="24.72"/> <move id="8" angle="1.00"/> <move id="10" angle="-26.76"/> <move id="12" angle="-6.95"/>
        <move id="5" angle="-12.38"/> <move id="7" angle="14.88"/> <move id="9" angle="-32.72"/> <move id="11" angle="17.85"/> <move id="13" angle="12.38"/>
    </slot>
    <slot delta="0.200">   <!-- 168: recover: stand on both feet (1/5) -->
        <move id="4" angle="6.03"/> <move id="6" angle="23.70"/> <move id="8" angle="1.00"/> <move id="10" angle="-25.74"/> <move id="12" angle="-6.03"/>
        <move id="5" angle="-11.49"/> <move id="7" angle="14.15"/> <move id="9" angle="-34.01"/> <move id="11" angle="19.86"/> <move id="13" angle="11.49"/>
    </slot>
    <slot delta="0.200">   <!-- 169: recover: stand on both feet (2/5) -->
        <move id="4" angle="3.60"/> <move id="6" angle="20.90"/> <move id="8" angle="1.00"/> <move id="10" angle="-22.94"/> <move id="12" angle="-3.60"/>
        <move id="5" angle="-9.12"/> <move id="7" angle="11.59"/> <move id="9" angle="-35.98"/> <move id="11" angle="24.39"/> <move id="13" angle="9.12"/>
    </slot>
    <slot delta="0.200">   <!-- 170: recover: stand on both feet (3/5) -->
        <move id="4" angle="0.58"/> <move id="6" angle="25.26"/> <move id="8" angle="-15.75"/> <move id="10" angle="-9.52"/> <move id="12" angle="-0.58"/>
        <move id="5" angle="-6.15"/> <move id="7" angle="7.28"/> <move id="9" angle="-35.89"/> <move id="11" angle="28.61"/> <move id="13" angle="6.15"/>
    </slot>
    <slot delta="0.200">   <!-- 171: recover: stand on both feet (4/5) -->
        <move id="4" angle="-1.86"/> <move id="6" angle="26.54"/> <move id="8" angle="-25.57"/> <move id="10" angle="-0.97"/> <move id="12" angle="1.86"/>
        <move id="5" angle="-3.72"/> <move id="7" angle="2.90"/> <move id="9" angle="-33.76"/> <move id="11" angle="30.86"/> <move id="13" angle="3.72"/>
    </slot>
    <slot delta="0.200">   <!-- 172: recover: stand on both feet (5/5) -->
        <move id="4" angle="-2.79"/> <move id="6" angle="26.38"/> <move id="8" angle="-27.98"/> <move id="10" angle="1.60"/> <move id="12" angle="2.79"/>
        <move id="5" angle="-2.79"/> <move id="7" angle="1.01"/> <move id="9" angle="-32.41"/> <move id="11" angle="31.41"/> <move id="13" angle="2.79"/>
    </slot>
</behavior>
