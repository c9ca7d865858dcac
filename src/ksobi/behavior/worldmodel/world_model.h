#pragma once
/// A robot's world model built from its perceptors only (no ground truth): its own field
/// pose, the ball and the other robots, each with an uncertainty and an age.
///
/// Once per cycle, Update(perception):
///  * the torso's orientation is carried by the gyro (GYR, the cycle's turn) and its tilt
///    pulled slowly toward the accelerometer's gravity while the torso is near rest;
///  * on a vision cycle the head's pose in the torso comes from the joint angles (forward
///    kinematics), the seen landmarks (F1L..G2R) give the camera's heading and place by
///    weighted least squares (two or more: the heading and the place; one: the place at the
///    carried heading), blended with the prediction by their variances (a Kalman step);
///  * the ball seen is put on the field through that pose and filtered (position and
///    velocity, rolling decay); robots seen are kept by team and number with their last place.
/// Garbled observations (not finite, not positive distances, unknown names) are skipped; a
/// cycle without landmarks keeps the estimate and grows its uncertainty. Deterministic.
///
///   behavior::WorldModel wm(world.description(r), {.team = "left", .unum = 1});
///   each cycle: wm.Update(world.perception(r));
///   if (wm.self().localized) pose = wm.self().pose;          // instead of FieldPoseOf(p)
///   if (wm.BallAge() < 1.0) ball = wm.ball().pos;
///
/// The field frame is the world's (x toward the right goal, heading counter-clockwise from
/// +x), the landmarks at their world places (sim/vision.h).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_course.h"
#include "ksobi/common/geometry.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/kinematic_model.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/perception.h"

namespace ksobi::behavior {

inline constexpr double kNever = -std::numeric_limits<double>::infinity();

struct WorldModelConfig {
  std::string team = "left";  ///< this robot's team as vision names it (teammates share it)
  int unum = 1;               ///< its own number (its own parts in view are not a player)
  /// m/s: how fast the self position's uncertainty grows without a fix (1 sigma)
  double self_drift_mps = 0.15;
  /// rad/s: the same for the heading (the gyro is exact on both servers but for rounding)
  double heading_drift_radps = DegToRad(0.5);
  /// per cycle: the tilt's pull toward the accelerometer's gravity (while |acc| ~ g)
  double tilt_gain = 0.02;
  /// s: a rolling ball's speed decays by exp(-t / this) (rolls 0.677 m per m/s)
  double ball_decay_s = 0.677;
  /// m/s^2: the ball's process noise (pushes, kicks between sightings)
  double ball_accel_noise = 2.0;
  /// m + fraction of the distance: a landmark fix whose worst residual exceeds this is dropped
  double max_residual_m = 0.3, max_residual_frac = 0.05;
  /// s: a player not seen for this long is forgotten
  double player_forget_s = 10.0;
};

/// The robot's own estimate.
struct SelfEstimate {
  bool localized = false;             ///< a landmark fix has set the pose (before: pose unknown)
  Pose2 pose;                         ///< torso on the field: m, m, rad (as FieldPoseOf)
  Vec3 torso_pos = Vec3::Zero();      ///< m, field frame (z from the fixes)
  Quat torso_rot = Quat::Identity();  ///< torso frame in the field frame
  Vec2 velocity = Vec2::Zero();       ///< m/s, from the fixes (smoothed)
  double sigma_m = 1e3;               ///< 1 sigma of the position, m
  double sigma_heading_rad = kPi;     ///< 1 sigma of the heading, rad
  double last_fix_time = kNever;      ///< s (Perception::time) of the last landmark fix
  int landmarks_used = 0;             ///< in the last fix
};

/// The ball's estimate (on the ground plane).
struct BallEstimate {
  bool known = false;  ///< seen at least once
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();  ///< m/s
  double z = 0;             ///< m, the last sighting's height
  double sigma_m = 1e3;     ///< 1 sigma of the position (the larger axis), m
  double last_seen_time = kNever;
};

/// Another robot, by team and number.
struct PlayerEstimate {
  std::string team;
  int unum = 0;
  bool teammate = false;
  Vec2 pos = Vec2::Zero();  ///< m: the mean of its seen parts' places (feet and head)
  double last_seen_time = kNever;
};

class WorldModel {
 public:
  explicit WorldModel(const robot::NaoDescription& robot, const WorldModelConfig& config = {});

  /// Forgets everything (a new game, a new trial).
  void Reset();
  /// A pose known without vision (a beam): the estimate set there with `sigma_m`.
  void SetPose(const Pose2& pose, double sigma_m = 0.05);
  /// One cycle's perception (after the world's step). Uses only the perceptors: time, joint
  /// angles, gyro, accelerometer and vision; never the ground-truth fields.
  void Update(const sim::Perception& p);

  const SelfEstimate& self() const { return self_; }
  const BallEstimate& ball() const { return ball_; }
  /// Players seen in the last player_forget_s, teammates and opponents, by first sighting.
  const std::vector<PlayerEstimate>& players() const { return players_; }
  double time() const { return time_; }
  /// s since the last landmark fix (infinite before the first).
  double SelfAge() const { return time_ - self_.last_fix_time; }
  /// s since the ball was last seen (infinite if never).
  double BallAge() const { return time_ - ball_.last_seen_time; }
  /// The head's pose in the torso of the last vision cycle (forward kinematics).
  const kinematics::Pose& head_in_torso() const { return head_; }
  /// Vision cycles whose landmarks gave no fix (none, one without a heading, or rejected).
  int fixes_missed() const { return fixes_missed_; }

 private:
  void Predict(const sim::Perception& p, double dt);
  void Localize(const sim::Vision& v);
  void SeeBall(const sim::Vision& v);
  void SeePlayers(const sim::Vision& v);
  /// A camera-frame point (m) on the field, through the current pose.
  Vec3 ToField(const Vec3& cam) const;
  void RefreshPose();

  WorldModelConfig config_;
  kinematics::KinematicModel km_;
  int head_body_ = -1;
  kinematics::BodyPoses poses_;
  kinematics::Pose head_;
  bool started_ = false, oriented_ = false;
  double time_ = 0;
  SelfEstimate self_;
  Vec2 last_fix_pos_ = Vec2::Zero();
  BallEstimate ball_;
  Eigen::Matrix4d ball_cov_ = Eigen::Matrix4d::Identity();
  std::vector<PlayerEstimate> players_;
  int fixes_missed_ = 0;
};

}  // namespace ksobi::behavior
