#pragma once
/// What one robot perceives at the end of an agent cycle, plus ground truth for tasks and
/// trainers. Angles in degrees, gyro in deg/s, lengths in m; robot frame x right, y forward, z up.

#include "ksobi/common/geometry.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/play_mode.h"
#include "ksobi/sim/vision.h"

namespace ksobi::sim {

/// Foot force-resistance perceptor (FRP lf / rf / lf1 / rf1).
struct ForceResistance {
  bool contact = false;  ///< the perceptor reports only cycles with contact
  Vec3 point =
      Vec3::Zero();  ///< force-weighted contact point in the foot's frame, rel. foot centre
  Vec3 force = Vec3::Zero();  ///< total contact force on the foot in the foot's frame, N
};

enum FootSensor : int { kLeftFoot = 0, kRightFoot = 1, kLeftToe = 2, kRightToe = 3 };

struct Perception {
  double time = 0;       ///< simulated time since the world started, s
  double game_time = 0;  ///< s
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  int score_left = 0, score_right = 0;
  int num_joints = 22;                    ///< 22, or 24 for type 4
  robot::JointArray<double> joint_deg{};  ///< measured angles (HJ), degrees
  Vec3 gyro = Vec3::Zero();  ///< torso angular velocity in the torso frame, deg/s (GYR)
  Vec3 acc = Vec3::Zero();   ///< (v - v_prev)/dt - g in the torso frame, m/s^2 (ACC)
  ForceResistance frp[4];    ///< indexed by FootSensor
  /// The camera's See perceptor (restricted vision with the server's noise): true every
  /// kVisionEveryCycles-th cycle in a world that gives vision (SceneConfig::vision, a
  /// network world); `vision` is this cycle's only then (it may keep an older one otherwise).
  bool has_vision = false;
  Vision vision;
  // ground truth (not sent to agents by the real server; for tasks and trainers)
  Vec3 torso_pos = Vec3::Zero();      ///< torso centre, world frame
  Quat torso_rot = Quat::Identity();  ///< torso (model) frame in the world frame
  Vec3 ball_pos = Vec3::Zero();
  Vec3 ball_vel = Vec3::Zero();
  bool touching_ball = false;  ///< a part of this robot touched the ball this cycle
};

/// Heading of the robot (degrees, 0 = facing world +x, counter-clockwise), as in `beam`.
double Heading(const Quat& torso_rot);
/// Angle between the torso's up axis and world up, degrees.
double TiltDeg(const Quat& torso_rot);

/// deg: a torso tilted further than this counts as fallen (the default of every episode).
inline constexpr double kFallTiltDeg = 50.0;
/// m: a torso centre lower than this counts as fallen.
inline constexpr double kFallTorsoHeight = 0.25;
/// m: a fallen robot whose torso centre is below this lies on the ground (the automatic
/// referee's GroundMaxTime; a lying NAO's torso centre is at about 0.1 m)
inline constexpr double kLyingTorsoHeight = 0.2;
/// True if the robot's torso is tilted beyond `tilt_deg` or its centre is below `height` m.
bool Fallen(const Perception& p, double tilt_deg = kFallTiltDeg, double height = kFallTorsoHeight);

/// deg: a fallen robot counts as up again once its torso's tilt is below this.
inline constexpr double kUprightTiltDeg = 30.0;

/// Counts a robot's falls: a change to fallen, counted once until the robot is upright again
/// (tilt under kUprightTiltDeg). A robot on its side that tries to get up rocks about the
/// fall line; a count of every change would take each rock for a fall.
class FallLatch {
 public:
  /// This cycle's state (fallen by its rule, the torso's tilt); true when a new fall begins.
  bool Update(bool fallen, double tilt_deg) {
    const bool fell = fallen && !down_;
    if (fallen)
      down_ = true;
    else if (tilt_deg < kUprightTiltDeg)
      down_ = false;
    return fell;
  }
  /// Up again (a beam).
  void Reset() { down_ = false; }
  bool down() const { return down_; }

 private:
  bool down_ = false;
};

}  // namespace ksobi::sim
