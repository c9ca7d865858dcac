#pragma once
/// Forward kinematics and the whole-body centre of mass of a KinematicModel. No allocation:
/// the caller owns the BodyPoses buffer.

#include <array>

#include "ksobi/common/geometry.h"
#include "ksobi/kinematics/kinematic_model.h"
#include "ksobi/kinematics/pose.h"
#include "ksobi/robot/joints.h"

namespace ksobi::kinematics {

/// Every body's frame in the torso frame, by body index (the description's order).
struct BodyPoses {
  std::array<Pose, kMaxBodies> body{};  ///< [0] is the torso (identity); m
};

/// Poses of all bodies for joint angles `q_deg` (degrees, JointId order; the entries past the
/// model's joints are ignored), chained from the torso through each joint's anchor and axis.
void ForwardKinematics(const KinematicModel& model, const robot::JointArray<double>& q_deg,
                       BodyPoses* poses);

/// Whole-body centre of mass in the torso frame (m), from the poses of ForwardKinematics.
Vec3 CenterOfMass(const KinematicModel& model, const BodyPoses& poses);
/// Whole-body centre of mass in the torso frame (m) for joint angles `q_deg` (degrees).
Vec3 CenterOfMass(const KinematicModel& model, const robot::JointArray<double>& q_deg);

/// A foot's pose in the torso frame: the foot body's rotation, and the position of `point`.
/// The model must have the leg (model.foot(side) >= 0; checked).
Pose FootPose(const KinematicModel& model, const BodyPoses& poses, Side side,
              FootPoint point = FootPoint::kSole);

}  // namespace ksobi::kinematics
