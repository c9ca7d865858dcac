#include "ksobi/behavior/walk/walk_engine.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

namespace {

using kinematics::Mat3;
using kinematics::Pose;
using kinematics::Side;
constexpr double kGravity = 9.81;
constexpr double kDt = sim::kCycle;

Mat3 RotX(double a) { return kinematics::AxisRotation(Vec3::UnitX(), a); }
Mat3 RotY(double a) { return kinematics::AxisRotation(Vec3::UnitY(), a); }
Mat3 RotZ(double a) { return kinematics::AxisRotation(Vec3::UnitZ(), a); }

// 0 before `lo`, a half cosine from 0 to 1 between `lo` and `hi`, 1 after
double Ease(double x, double lo, double hi) {
  if (x <= lo) return 0;
  if (x >= hi) return 1;
  return 0.5 * (1 - std::cos(kPi * (x - lo) / (hi - lo)));
}

// 0 outside (lo, hi), a full cosine bump up to 1 in between
double Bump(double x, double lo, double hi) {
  if (x <= lo || x >= hi) return 0;
  return 0.5 * (1 - std::cos(2 * kPi * (x - lo) / (hi - lo)));
}

double Clamp(double v, double lim) { return std::clamp(v, -lim, lim); }

FootPlace Lerp(const FootPlace& a, const FootPlace& b, double s_pos, double s_yaw) {
  return {a.forward_m + (b.forward_m - a.forward_m) * s_pos,
          a.left_m + (b.left_m - a.left_m) * s_pos, a.yaw_rad + (b.yaw_rad - a.yaw_rad) * s_yaw};
}

}  // namespace

WalkSensors SensorsOf(const sim::Perception& p) {
  WalkSensors s;
  s.gyro_dps = p.gyro;
  s.acc_mps2 = p.acc;
  s.joint_deg = p.joint_deg;
  return s;
}

WalkEngine::WalkEngine(const robot::NaoDescription& robot, WalkParams params)
    : robot_(&robot), params_(std::move(params)), ik_(robot) {
  if (const std::string e = params_.Validate(); !e.empty())
    throw InputError("walk parameters '" + params_.name + "': " + e);
  sole_depth_ = robot.SoleDepth() - params_.torso_drop_m;
  k_ = std::sqrt(kGravity / params_.com_height_m);
  Reset();
  // the standing pose: both feet at their places, no feedback
  WalkStatus keep = status_;
  Pose(end_[0], end_[1], 0, 0, 0, 0, &standing_);
  status_ = keep;
}

void WalkEngine::Reset() {
  status_ = WalkStatus{};
  stopping_ = false;
  have_tilt_ = false;
  status_.pitch_deg = params_.torso_lean_deg;
  const double half = 0.5 * params_.foot_separation_m;
  start_[0] = end_[0] = {0, half, 0};
  start_[1] = end_[1] = {0, -half, 0};
}

void WalkEngine::UpdateTilt(const WalkSensors& s) {
  // forward tilt and tilt to the right from the gravity the accelerometer feels, smoothed by
  // the gyro's rates: forward pitch turns about -x, a roll to the right about +y
  const double acc_pitch = RadToDeg(std::atan2(-s.acc_mps2.y(), s.acc_mps2.z()));
  const double acc_roll = RadToDeg(std::atan2(-s.acc_mps2.x(), s.acc_mps2.z()));
  // a reading far from g is a foot strike's or a push's spike, not gravity: left out
  const bool acc_ok =
      std::abs(s.acc_mps2.norm() - kGravity) < params_.imu_acc_tolerance_mps2 && s.acc_mps2.z() > 0;
  if (!have_tilt_) {
    if (acc_ok) {
      status_.pitch_deg = acc_pitch;
      status_.roll_deg = acc_roll;
      have_tilt_ = true;
    }
    return;
  }
  const double w = acc_ok ? params_.imu_acc_weight : 0.0;
  status_.pitch_deg = (1 - w) * (status_.pitch_deg - s.gyro_dps.x() * kDt) + w * acc_pitch;
  status_.roll_deg = (1 - w) * (status_.roll_deg + s.gyro_dps.y() * kDt) + w * acc_roll;
}

void WalkEngine::BeginPhase(WalkRequest r) {
  const WalkParams& p = params_;
  // the heading the gyro measured against the one asked for
  if (r.forward_mps != 0 || r.sideways_mps != 0 || r.turn_radps != 0)
    r.turn_radps += Clamp(p.gyro_yaw_gain * status_.yaw_error_rad, p.max_yaw_correction_radps);
  const double T = p.phase_s;
  const double turn_max = DegToRad(p.max_step_turn_deg);
  // the requested step, within the limits per axis and together (an ellipsoid)
  double sf = std::clamp(r.forward_mps * T, -p.max_step_backward_m, p.max_step_forward_m);
  double sl = Clamp(r.sideways_mps * T, p.max_step_sideways_m);
  double st = Clamp(r.turn_radps * T, turn_max);
  auto ratio = [](double v, double lim) { return lim > 0 ? v / lim : 0.0; };
  const double e = std::hypot(ratio(sf, sf >= 0 ? p.max_step_forward_m : p.max_step_backward_m),
                              ratio(sl, p.max_step_sideways_m), ratio(st, turn_max));
  if (e > 1) sf /= e, sl /= e, st /= e;
  // smaller steps while the torso is tilted away from its posture
  const double err =
      std::max(std::abs(status_.pitch_deg - p.torso_lean_deg), std::abs(status_.roll_deg));
  const double scale =
      std::clamp((p.tilt_stop_deg - err) / (p.tilt_stop_deg - p.tilt_slow_deg), 0.0, 1.0);
  sf *= scale, sl *= scale, st *= scale;
  // in place while the sway grows, and for the stop
  if (status_.amplitude < 1 || stopping_) sf = sl = st = 0;
  // toward it, smoothly
  FootPlace& s = status_.step;
  s.forward_m += Clamp(p.step_smoothing * (sf - s.forward_m), p.max_step_change_forward_m);
  s.left_m += Clamp(p.step_smoothing * (sl - s.left_m), p.max_step_change_sideways_m);
  s.yaw_rad += Clamp(p.step_smoothing * (st - s.yaw_rad), DegToRad(p.max_step_change_turn_deg));
  // a zero request with small steps: a last step to the standing places, then the stop
  const double f = p.stop_speed_fraction;
  const bool zero = r.forward_mps == 0 && r.sideways_mps == 0 && r.turn_radps == 0;
  if (zero && std::abs(s.forward_m) <= f * p.max_step_forward_m &&
      std::abs(s.left_m) <= f * p.max_step_sideways_m && std::abs(s.yaw_rad) <= f * turn_max) {
    s = {};
    stopping_ = true;
  }

  // where the feet go: the stance foot stays on the ground while the torso travels by the
  // step; the swing foot lands at its standing place, moved by the step's half forward, and by
  // the whole sideways step and turn if it is the foot on that side (the feet never come
  // nearer than standing, and the hip yaw-pitches only turn the toes out)
  const int stance = status_.left_support ? 0 : 1, swing = 1 - stance;
  const FootPlace& a = start_[stance];
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  const double df = a.forward_m - s.forward_m, dl = a.left_m - s.left_m;
  end_[stance] = {c * df + sn * dl, -sn * df + c * dl, a.yaw_rad - s.yaw_rad};
  const double side = swing == 0 ? 1.0 : -1.0;
  end_[swing] = {0.5 * s.forward_m,
                 side * 0.5 * p.foot_separation_m + (s.left_m * side > 0 ? s.left_m : 0.0),
                 s.yaw_rad * side > 0 ? s.yaw_rad : 0.0};
}

void WalkEngine::Cycle(const WalkRequest& request, const WalkSensors& sensors,
                       robot::JointArray<double>* targets_deg) {
  KSOBI_CHECK(targets_deg != nullptr);
  const WalkParams& p = params_;
  const double T = p.phase_s;
  UpdateTilt(sensors);
  const bool zero =
      request.forward_mps == 0 && request.sideways_mps == 0 && request.turn_radps == 0;

  if (!status_.walking && !zero) {
    // a start: the first swing foot is the one on the side the robot goes to
    status_.walking = true;
    status_.phase = 0;
    status_.phase_time_s = 0;
    status_.amplitude = 0;
    status_.step = {};
    status_.yaw_error_rad = 0;
    stopping_ = false;
    const double lead = request.sideways_mps != 0 ? request.sideways_mps : request.turn_radps;
    status_.left_support = lead < 0;  // the left foot swings first unless going right
    start_ = end_;
    BeginPhase(request);
  } else if (status_.walking) {
    status_.phase_time_s += kDt;
    status_.yaw_error_rad += (request.turn_radps - DegToRad(sensors.gyro_dps.z())) * kDt;
    // the sway grows at a start and dies at a stop
    const double rate = kDt / (std::max(p.start_phases, 0.5) * T);
    const bool last = stopping_ && status_.step.forward_m == 0 && status_.step.left_m == 0 &&
                      status_.step.yaw_rad == 0 && status_.phase > 0 && zero;
    status_.amplitude = std::clamp(status_.amplitude + (last ? -rate : rate), 0.0, 1.0);
    if (status_.phase_time_s >= T - 1e-9) {
      status_.phase_time_s -= T;
      ++status_.phase;
      start_ = end_;
      status_.left_support = !status_.left_support;
      if (stopping_ && status_.amplitude <= 0) {
        status_.walking = false;
        stopping_ = false;
      } else {
        if (stopping_ && !zero && status_.amplitude > 0) stopping_ = false;  // walk on
        BeginPhase(request);
      }
    }
  }

  if (!status_.walking) {
    Pose(end_[0], end_[1], 0, 0, 0, 0, targets_deg);
    return;
  }

  // the feet at this time of the phase
  const double tau = std::clamp(status_.phase_time_s / T, 0.0, 1.0);
  const int stance = status_.left_support ? 0 : 1, swing = 1 - stance;
  const double move = Ease(tau, p.swing_start_fraction, p.swing_end_fraction);
  std::array<FootPlace, 2> at;
  at[swing] = Lerp(start_[swing], end_[swing], move, move);
  at[stance] = Lerp(start_[stance], end_[stance], tau, move);
  std::array<double, 2> lift{0, 0}, toe{0, 0};
  const double bump = Bump(tau, p.swing_start_fraction, p.swing_end_fraction);
  lift[swing] = status_.amplitude * p.step_height_m * bump;
  toe[swing] = p.swing_toe_up_deg * bump;

  // the torso toward the stance foot (the linear inverted pendulum's sway: the centre of mass
  // at cosh(k (t - T/2)) from the stance foot, level with the feet's middle at the switch)
  const double half = 0.5 * k_ * T;
  const double shape =
      (1 - std::cosh(k_ * (tau * T - 0.5 * T)) / std::cosh(half)) / (1 - 1 / std::cosh(half));
  const double sway = (stance == 0 ? 1.0 : -1.0) * status_.amplitude * p.sway_m * shape;
  const double ahead = p.torso_forward_m + p.torso_forward_per_step * status_.step.forward_m;
  for (FootPlace& f : at) {
    f.left_m -= sway;
    f.forward_m -= ahead;
  }
  Pose(at[0], at[1], lift[0], lift[1], toe[0], toe[1], targets_deg);

  // ankle damping from the gyro on the stance leg
  const int stance_joint = kinematics::FirstLegJoint(stance == 0 ? Side::kLeft : Side::kRight);
  auto& q = *targets_deg;
  q[stance_joint + 4] -= p.gyro_pitch_gain * -sensors.gyro_dps.x();
  q[stance_joint + 5] += p.gyro_roll_gain * sensors.gyro_dps.y();
}

void WalkEngine::Pose(const FootPlace& left, const FootPlace& right, double left_lift,
                      double right_lift, double left_toe_deg, double right_toe_deg,
                      robot::JointArray<double>* targets_deg) {
  const WalkParams& p = params_;
  // the torso's orientation over the level walking frame: the posture's lean plus part of the
  // measured tilt error (the feet then stay nearer to level while the torso tips)
  const double pitch =
      p.torso_lean_deg + p.tilt_pitch_gain * (status_.pitch_deg - p.torso_lean_deg);
  const double roll = p.tilt_roll_gain * status_.roll_deg;
  const Mat3 level_to_torso = (RotX(-DegToRad(pitch)) * RotY(DegToRad(roll))).transpose();
  auto foot = [&](const FootPlace& f, double lift, double toe_deg) {
    // walking frame (forward, left, up) to torso axes (right, forward, up)
    const Vec3 pos(-f.left_m, f.forward_m, -sole_depth_ + lift);
    const Mat3 rot = RotZ(f.yaw_rad) * RotX(DegToRad(toe_deg));
    return kinematics::Pose{level_to_torso * pos, level_to_torso * rot};
  };
  const kinematics::LegPairResult legs =
      ik_.SolveCoupled(foot(left, left_lift, left_toe_deg), foot(right, right_lift, right_toe_deg));
  if (legs.left.status != kinematics::IkStatus::kOk ||
      legs.right.status != kinematics::IkStatus::kOk)
    ++status_.ik_not_ok;
  if (legs.left.status == kinematics::IkStatus::kUnreachable ||
      legs.right.status == kinematics::IkStatus::kUnreachable)
    ++status_.ik_unreachable;
  auto& q = *targets_deg;
  q.fill(0);
  kinematics::SetLegAngles(Side::kLeft, legs.left.angles_deg, &q);
  kinematics::SetLegAngles(Side::kRight, legs.right.angles_deg, &q);
  // arms held, swinging against the opposite foot
  const double swing_l = p.arm_swing_deg_per_m * right.forward_m;
  const double swing_r = p.arm_swing_deg_per_m * left.forward_m;
  q[robot::kLae1] = p.arm_shoulder_pitch_deg + swing_l;
  q[robot::kRae1] = p.arm_shoulder_pitch_deg + swing_r;
  q[robot::kLae2] = p.arm_shoulder_roll_deg;
  q[robot::kRae2] = -p.arm_shoulder_roll_deg;
  q[robot::kLae3] = p.arm_elbow_yaw_deg;
  q[robot::kRae3] = -p.arm_elbow_yaw_deg;
  q[robot::kLae4] = -p.arm_elbow_roll_deg;
  q[robot::kRae4] = p.arm_elbow_roll_deg;
  for (int j = robot_->num_joints(); j < robot::kMaxJoints; ++j) q[j] = 0;
}

}  // namespace ksobi::behavior
