#pragma once
/// An omnidirectional walk for SimSpark's NAO (types 0-4), one 0.02 s agent cycle at a time:
/// a requested velocity and the robot's own sensors (gyro, accelerometer, joint angles) in,
/// the 22 (24) joint target angles out, for a skill::Executor's SetTargets / Cycle to turn
/// into joint velocity commands, the same path as skills. Pure: no world access; ground
/// truth is never an input. See docs/walk.md for the model.
///
/// Frames: the request is in the robot's walking frame (forward, left, counter-clockwise);
/// the targets go through the torso frame (x right, y forward, z up) of kinematics::LegIk.

#include <array>

#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/common/geometry.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/leg_ik.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/perception.h"

namespace ksobi::behavior {

/// The velocity the walk should reach, in the robot's frame.
struct WalkRequest {
  double forward_mps = 0;   ///< m/s, along the torso's forward axis (negative: backward)
  double sideways_mps = 0;  ///< m/s, positive to the robot's left
  double turn_radps = 0;    ///< rad/s, positive counter-clockwise (to the left), seen from above
};

/// What the engine reads each cycle: the perceptors, nothing else.
struct WalkSensors {
  Vec3 gyro_dps = Vec3::Zero();  ///< torso angular velocity, torso frame, deg/s (GYR)
  Vec3 acc_mps2 = Vec3::Zero();  ///< accelerometer, torso frame, m/s^2 (ACC; +9.81 z upright)
  robot::JointArray<double> joint_deg{};  ///< measured angles (HJ), deg
};
/// The sensor part of a perception (gyro, accelerometer, joint angles; no ground truth).
WalkSensors SensorsOf(const sim::Perception& p);

/// A foot in the walking frame: a horizontal frame at the torso centre's height, its axes
/// forward, left, up; yaw counter-clockwise.
struct FootPlace {
  double forward_m = 0, left_m = 0, yaw_rad = 0;
};

/// The engine's state after a cycle, for logs and tests.
struct WalkStatus {
  bool walking = false;      ///< false: standing on both feet
  int phase = 0;             ///< phases since the walk started
  double phase_time_s = 0;   ///< s into the phase
  bool left_support = true;  ///< the left foot is the stance foot of this phase
  FootPlace step;            ///< this phase's step: the torso's travel relative to the ground
  double amplitude = 0;      ///< 0..1, the sway and lift (grows at a start, falls at a stop)
  double pitch_deg = 0;      ///< filtered forward tilt of the torso (IMU), deg
  double roll_deg = 0;       ///< filtered tilt to the right (IMU), deg
  double yaw_error_rad = 0;  ///< requested minus gyro-integrated heading change of this walk
  int ik_not_ok = 0;         ///< cycles so far whose leg IK was not kOk (clamped, unreachable)
  int ik_unreachable = 0;    ///< of them, cycles where a foot was out of the leg's reach
};

class WalkEngine {
 public:
  /// A walk for `robot` (kept by reference) with `params` (checked: InputError if
  /// params.Validate() refuses it). Starts standing.
  WalkEngine(const robot::NaoDescription& robot, WalkParams params);

  /// Back to standing, the filters cleared.
  void Reset();
  /// One agent cycle: advances the walk by 0.02 s toward `request` and writes every joint's
  /// target (deg, JointId order; 0 past the robot's joints).
  void Cycle(const WalkRequest& request, const WalkSensors& sensors,
             robot::JointArray<double>* targets_deg);
  /// The pose the walk stands in (deg): what to place and settle the robot in.
  const robot::JointArray<double>& standing_pose() const { return standing_; }

  const WalkParams& params() const { return params_; }
  const WalkStatus& status() const { return status_; }
  const robot::NaoDescription& robot() const { return *robot_; }

 private:
  void BeginPhase(WalkRequest request);
  void UpdateTilt(const WalkSensors& sensors);
  // the joint targets for both feet at the given places and swing lift
  void Pose(const FootPlace& left, const FootPlace& right, double left_lift, double right_lift,
            double left_toe_deg, double right_toe_deg, robot::JointArray<double>* targets_deg);

  const robot::NaoDescription* robot_;
  WalkParams params_;
  kinematics::LegIk ik_;
  double sole_depth_ = 0;  // m below the torso centre while walking
  double k_ = 0;           // 1/s, sqrt(g / com_height)
  robot::JointArray<double> standing_{};

  // per walk
  WalkStatus status_;
  bool stopping_ = false;
  std::array<FootPlace, 2> start_{}, end_{};  // this phase's feet (0 left, 1 right), no offsets
  bool have_tilt_ = false;
};

}  // namespace ksobi::behavior
