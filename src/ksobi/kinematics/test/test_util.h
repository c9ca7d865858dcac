#pragma once
// test helpers: random joint angles and rotations from a seeded generator

#include <cmath>

#include "ksobi/common/geometry.h"
#include "ksobi/common/rng.h"
#include "ksobi/kinematics/pose.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"

namespace ksobi::kinematics::testing {

/// Every joint of `robot` uniform within its range (degrees); the rest 0.
inline robot::JointArray<double> RandomAngles(const robot::NaoDescription& robot, Rng& rng) {
  robot::JointArray<double> q{};
  for (const auto& j : robot.joints) q[j.id] = rng.Uniform(j.min_deg, j.max_deg);
  return q;
}

/// A uniformly random rotation (a normalized Gaussian quaternion).
inline Mat3 RandomRotation(Rng& rng) {
  Quat q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace ksobi::kinematics::testing
