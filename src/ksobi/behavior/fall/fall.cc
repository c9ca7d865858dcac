#include "ksobi/behavior/fall/fall.h"

#include <cmath>
#include <string>

#include "ksobi/common/error.h"

namespace ksobi::behavior {

std::string_view FallStateName(FallState s) {
  switch (s) {
    case FallState::kStanding:
      return "standing";
    case FallState::kFront:
      return "front";
    case FallState::kBack:
      return "back";
    case FallState::kLeft:
      return "left";
    case FallState::kRight:
      return "right";
  }
  return "?";
}

FallState FallStateFromName(std::string_view name) {
  for (FallState s : {FallState::kStanding, FallState::kFront, FallState::kBack, FallState::kLeft,
                      FallState::kRight})
    if (FallStateName(s) == name) return s;
  throw InputError("unknown fall state '" + std::string(name) +
                   "' (standing, front, back, left, right)");
}

FallState FallDetector::Classify(const Vec3& a, const FallConfig& c) {
  if (a.z() > c.standing_mps2) return FallState::kStanding;
  if (std::abs(a.y()) >= std::abs(a.x())) {
    if (a.y() > c.lying_mps2) return FallState::kBack;
    if (a.y() < -c.lying_mps2) return FallState::kFront;
  } else {
    if (a.x() > c.lying_mps2) return FallState::kLeft;
    if (a.x() < -c.lying_mps2) return FallState::kRight;
  }
  return FallState::kStanding;  // in between: no side yet
}

void FallDetector::Reset() {
  primed_ = false;
  acc_ = gyro_ = Vec3::Zero();
  state_ = candidate_ = FallState::kStanding;
  candidate_cycles_ = 0;
}

void FallDetector::Update(const Vec3& acc, const Vec3& gyro) {
  if (!primed_) {
    acc_ = acc;
    gyro_ = gyro;
    primed_ = true;
  } else {
    acc_ = (1 - config_.acc_alpha) * acc_ + config_.acc_alpha * acc;
    gyro_ = (1 - config_.gyro_alpha) * gyro_ + config_.gyro_alpha * gyro;
  }
  // what the reading says, with the hysteresis: a fallen robot stays fallen (on its last
  // side) until its up axis reads upright_mps2
  FallState seen = Classify(acc_, config_);
  if (state_ != FallState::kStanding && seen == FallState::kStanding &&
      acc_.z() <= config_.upright_mps2)
    seen = state_;
  if (seen == state_) {
    candidate_cycles_ = 0;
    return;
  }
  if (seen != candidate_) {
    candidate_ = seen;
    candidate_cycles_ = 0;
  }
  if (++candidate_cycles_ >= config_.confirm_cycles) {
    state_ = seen;
    candidate_cycles_ = 0;
  }
}

}  // namespace ksobi::behavior
