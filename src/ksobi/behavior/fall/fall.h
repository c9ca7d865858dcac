#pragma once
/// Fall detection from the perceptors only (the accelerometer, low-pass filtered, and the
/// gyro for "lying still"), as the league's agents do (UT: a 0.9/0.1 low-pass on ACC and a
/// 6.5 m/s^2 threshold per axis; FCP: upright when the up axis reads more than 8 m/s^2).
/// No ground truth: it runs on a real server as on the embedded world.
///
/// SimSpark's accelerometer reads -g in the torso frame (x right, y forward, z up): +9.81 on z
/// standing; lying on the back the forward axis points up, y ~ +9.81; face down y ~ -9.81; on
/// the left side the right axis points up, x ~ +9.81; on the right side x ~ -9.81.

#include <string_view>

#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/common/geometry.h"

namespace ksobi::behavior {

/// Where the robot is.
enum class FallState { kStanding, kFront, kBack, kLeft, kRight };
/// "standing", "front", "back", "left", "right".
std::string_view FallStateName(FallState s);
/// The state of a name of FallStateName; throws InputError for others.
FallState FallStateFromName(std::string_view name);

/// The detector's thresholds (m/s^2 on the filtered accelerometer, deg/s on the gyro).
struct FallConfig {
  double acc_alpha = 0.1;  ///< share of a new reading in the low-pass (UT: 0.1)
  /// a horizontal axis reading more than this (in magnitude) means lying on that side (UT)
  double lying_mps2 = 6.5;
  /// fallen until the up axis reads more than this again (hysteresis; FCP's "upright": 8)
  double upright_mps2 = 8.0;
  /// standing while the up axis reads more than this, whatever the horizontal axes say
  /// (cos 50 deg * 9.81: the tilt sim::Fallen counts as fallen)
  double standing_mps2 = 6.3;
  double gyro_alpha = 0.3;     ///< share of a new reading in the gyro's low-pass
  double still_gyro_dps = 20;  ///< lying still: the filtered gyro's norm below this
  /// cycles a lying reading must last before the state changes (a stumble is not a fall)
  int confirm_cycles = 3;
};

/// One robot's fall detector: Update once per agent cycle with the cycle's sensors.
class FallDetector {
 public:
  explicit FallDetector(FallConfig config = {}) : config_(config) {}

  void Update(const Vec3& acc_mps2, const Vec3& gyro_dps);
  void Update(const WalkSensors& s) { Update(s.acc_mps2, s.gyro_dps); }
  /// Forgets the history (the filters restart from the next reading).
  void Reset();

  FallState state() const { return state_; }
  bool fallen() const { return state_ != FallState::kStanding; }
  /// Fallen and the torso (filtered gyro) is not turning: ready to get up.
  bool still() const { return gyro_.norm() < config_.still_gyro_dps; }
  const Vec3& filtered_acc() const { return acc_; }
  const Vec3& filtered_gyro() const { return gyro_; }
  const FallConfig& config() const { return config_; }

  /// The lying side a filtered accelerometer reading says, kStanding if none (no hysteresis).
  static FallState Classify(const Vec3& acc, const FallConfig& config);

 private:
  FallConfig config_;
  bool primed_ = false;
  Vec3 acc_ = Vec3::Zero(), gyro_ = Vec3::Zero();
  FallState state_ = FallState::kStanding;
  FallState candidate_ = FallState::kStanding;
  int candidate_cycles_ = 0;
};

}  // namespace ksobi::behavior
