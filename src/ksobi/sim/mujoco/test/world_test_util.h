#pragma once
// test helpers: a UT-style per-joint P controller holding a pose

#include "ksobi/robot/joints.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"

namespace ksobi::sim::testing {

/// Commands every joint of `robot` towards `pose` (deg): v = gain * error_deg rad/s.
inline void HoldPose(MujocoWorld& w, int robot, const robot::JointArray<double>& pose,
                     double gain = 0.15) {
  const Perception& p = w.perception(robot);
  for (int j = 0; j < w.num_joints(robot); ++j) {
    w.SetJointVelocity(robot, j, gain * (pose[j] - p.joint_deg[j]));
  }
}

/// Puts robot 0 standing at (x, y) in `pose` and lets it settle for `seconds`.
inline void StandAndSettle(MujocoWorld& w, int robot, double x, double y, double heading,
                           const robot::JointArray<double>& pose, double seconds) {
  w.SetJointAngles(robot, pose);
  w.PlaceRobot(robot, x, y, heading);
  const int cycles = static_cast<int>(seconds / kCycle + 0.5);
  for (int i = 0; i < cycles; ++i) {
    HoldPose(w, robot, pose);
    w.Step();
  }
}

}  // namespace ksobi::sim::testing
