#include "ksobi/behavior/approach/stabilizer.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

namespace {

constexpr double kG = 9.81;

StabilizeAngles Refuse(std::string why) {
  StabilizeAngles r;
  r.why = std::move(why);
  return r;
}

// asin refusing an argument outside [-1, 1] (and one that is not a number)
bool SafeAsin(double x, double* deg) {
  if (!(x >= -1 && x <= 1)) return false;
  *deg = RadToDeg(std::asin(x));
  return true;
}

using kinematics::Side;
using robot::JointId;

JointId AnklePitch(Side s) { return s == Side::kLeft ? robot::kLle5 : robot::kRle5; }
JointId AnkleRoll(Side s) { return s == Side::kLeft ? robot::kLle6 : robot::kRle6; }
JointId HipRoll(Side s) { return s == Side::kLeft ? robot::kLle2 : robot::kRle2; }

// a bent-knee standing pose: where the joints' effects on the CoM are measured
robot::JointArray<double> ReferencePose() {
  robot::JointArray<double> q{};
  for (const auto& [h, k, a] : {std::tuple{robot::kLle3, robot::kLle4, robot::kLle5},
                                std::tuple{robot::kRle3, robot::kRle4, robot::kRle5}}) {
    q[h] = 25;
    q[k] = -50;
    q[a] = 25;
  }
  q[robot::kLae1] = q[robot::kRae1] = -90;
  return q;
}

// sign of the change of the CoM's thesis-frame component `axis` (0 forward, 1 left) seen from
// `sole` when joint j grows
double EffectSign(const kinematics::KinematicModel& km, int j, int axis, Side sole) {
  robot::JointArray<double> q = ReferencePose();
  const Eigen::Vector3d a = ComInSole(km, q, sole);
  q[j] += 1;
  const Eigen::Vector3d b = ComInSole(km, q, sole);
  return b[axis] - a[axis] >= 0 ? 1.0 : -1.0;
}

// the unit axis of joint j's hinge (the torso's construction frame)
Vec3 AxisOf(const kinematics::KinematicModel& km, int j) {
  for (int b = 0; b < km.num_bodies(); ++b)
    if (km.link(b).joint == j) return km.link(b).axis;
  return Vec3::Zero();
}

double MassOf(const kinematics::KinematicModel& km, std::initializer_list<const char*> names) {
  double m = 0;
  for (const char* n : names) {
    const int b = km.FindBody(n);
    if (b >= 0) m += km.link(b).mass;
  }
  return m;
}

bool InRange(const robot::NaoDescription& nao, int j, double deg) {
  return !skill::OutsideRange(nao.joints[j], deg);
}

}  // namespace

StabilizeAngles ArmAngles(const Vec2& dir, double arm_com_m) {
  if (!std::isfinite(dir.x()) || !std::isfinite(dir.y()) || !std::isfinite(arm_com_m))
    return Refuse("arms: an input is not finite");
  if (dir.x() == 0 && dir.y() == 0) return Refuse("arms: no direction to move");
  if (!(arm_com_m > 0)) return Refuse("arms: the arm's centre of mass is at the shoulder");
  StabilizeAngles r;
  // atan of +-inf is +-90 degrees: dir.y = 0 keeps its meaning (the arm along its axis). The
  // thesis's tan^-1(x / y) is its left move's (y > 0); for a move to the right it would swing
  // the arms back when the CoM must go forward, so |y|: the mirror image of the left move (A2
  // carries the side)
  r.a = RadToDeg(std::atan(dir.x() / std::abs(dir.y()))) - 90;
  const double c = std::cos(DegToRad(r.a));
  if (std::abs(c) < 1e-9) return Refuse("arms: cos(A1) = 0 (A2 undefined)");
  if (!SafeAsin(dir.y() / (arm_com_m * c), &r.b))
    return Refuse("arms: asin argument " + std::to_string(dir.y() / (arm_com_m * c)) +
                  " outside [-1, 1] (the arms cannot move the CoM that far)");
  r.ok = true;
  return r;
}

StabilizeAngles SingleSupportAnkle(const Vec2& dir, double body_mass, double foot_mass,
                                   double com_mag_x, double com_mag_y, double pitch_old_deg,
                                   double roll_old_deg) {
  if (!dir.allFinite() || !std::isfinite(pitch_old_deg) || !std::isfinite(roll_old_deg))
    return Refuse("ankle: an input is not finite");
  if (!(body_mass > foot_mass && foot_mass >= 0))
    return Refuse("ankle: needs body mass > foot mass");
  if (!(com_mag_x > 0) || !(com_mag_y > 0)) return Refuse("ankle: the CoM is at the foot");
  const double k = body_mass / (body_mass - foot_mass);
  StabilizeAngles r;
  const double ap = k * dir.x() / com_mag_x + std::sin(DegToRad(pitch_old_deg));
  const double ar = k * dir.y() / com_mag_y + std::sin(DegToRad(roll_old_deg));
  if (!SafeAsin(ap, &r.a))
    return Refuse("ankle: pitch asin argument " + std::to_string(ap) + " outside [-1, 1]");
  if (!SafeAsin(ar, &r.b))
    return Refuse("ankle: roll asin argument " + std::to_string(ar) + " outside [-1, 1]");
  r.ok = true;
  return r;
}

StabilizeAngles DoubleSupportRoll(double dir_y, double body_mass, double leg_m, double llm,
                                  double rlm, double ll_com_m, double rl_com_m, double theta0_deg) {
  for (double v : {dir_y, body_mass, leg_m, llm, rlm, ll_com_m, rl_com_m, theta0_deg})
    if (!std::isfinite(v)) return Refuse("double support: an input is not finite");
  const double denom = leg_m * (body_mass - llm - rlm) + ll_com_m * llm + rl_com_m * rlm;
  if (!(denom > 0)) return Refuse("double support: the legs carry no moment (denominator <= 0)");
  StabilizeAngles r;
  const double arg = dir_y * body_mass / denom;
  double d = 0;
  if (!SafeAsin(arg, &d))
    return Refuse("double support: asin argument " + std::to_string(arg) + " outside [-1, 1]");
  r.a = theta0_deg + d;
  r.ok = true;
  return r;
}

std::string_view StabilizeModeName(StabilizeMode m) {
  switch (m) {
    case StabilizeMode::kKeyframe:
      return "keyframe";
    case StabilizeMode::kDynamic:
      return "dynamic";
    case StabilizeMode::kMomentum:
      return "momentum";
  }
  return "?";
}

StabilizeMode StabilizeModeFromName(const std::string& name) {
  for (StabilizeMode m :
       {StabilizeMode::kKeyframe, StabilizeMode::kDynamic, StabilizeMode::kMomentum})
    if (name == StabilizeModeName(m)) return m;
  throw InputError("--stabilize: '" + name + "' is not keyframe, dynamic or momentum");
}

std::string StabilizeConfig::Validate() const {
  if (!(arm_weight >= 0 && arm_weight <= 1)) return "stabilize.arm_weight must be 0..1";
  if (!(ankle_threshold_m >= 0)) return "stabilize.ankle_threshold_m must be >= 0";
  if (!(max_offset_deg >= 0 && max_offset_deg <= 45))
    return "stabilize.max_offset_deg must be 0..45";
  if (!(capture_gain >= 0 && capture_gain <= 5) ||
      !(capture_gain_lateral >= 0 && capture_gain_lateral <= 5))
    return "stabilize.capture_gain and capture_gain_lateral must be 0..5";
  if (!(measured_gain >= 0 && measured_gain <= 2)) return "stabilize.measured_gain must be 0..2";
  if (!(com_height_m > 0.05 && com_height_m < 1)) return "stabilize.com_height_m must be 0.05..1 m";
  if (!(velocity_deadband >= 0)) return "stabilize.velocity_deadband must be >= 0";
  if (!(max_rate_deg >= 0)) return "stabilize.max_rate_deg must be >= 0 (0: no limit)";
  if (!(velocity_filter > 0 && velocity_filter <= 1))
    return "stabilize.velocity_filter must be above 0 and at most 1";
  return "";
}

Eigen::Vector3d ComInSole(const kinematics::KinematicModel& km, const robot::JointArray<double>& q,
                          Side sole) {
  kinematics::BodyPoses poses;
  kinematics::ForwardKinematics(km, q, &poses);
  const Vec3 c = kinematics::CenterOfMass(km, poses);
  const kinematics::Pose f = kinematics::FootPose(km, poses, sole);
  const Vec3 l = f.rotation.transpose() * (c - f.position);  // x right, y forward, z up
  return {l.y(), -l.x(), l.z()};
}

Stabilizer::Stabilizer(const robot::NaoDescription& robot, Side plant, StabilizeMode mode,
                       StabilizeConfig config)
    : robot_(&robot), km_(robot), plant_(plant), mode_(mode), config_(config) {
  if (const std::string e = config_.Validate(); !e.empty()) throw InputError(e);
  body_mass_ = km_.total_mass();
  arm_mass_ = MassOf(km_, {"lshoulder", "lupperarm", "lelbow", "llowerarm", "rshoulder",
                           "rupperarm", "relbow", "rlowerarm"});
  foot_mass_ = km_.link(km_.foot(plant)).mass;
  for (Side s : {Side::kLeft, Side::kRight}) {
    const char* p = s == Side::kLeft ? "l" : "r";
    double m = 0;
    for (const char* b : {"hip1", "hip2", "thigh", "shank", "ankle", "foot"})
      m += MassOf(km_, {(std::string(p) + b).c_str()});
    leg_mass_[static_cast<int>(s)] = m;
  }
  if (!(arm_mass_ > 0)) throw InputError("stabilizer: the robot has no arms to move");
  for (Side s : {Side::kLeft, Side::kRight}) {
    const int i = static_cast<int>(s);
    pitch_sign_[i] = EffectSign(km_, AnklePitch(s), 0, s);
    roll_sign_[i] = EffectSign(km_, AnkleRoll(s), 1, s);
    // the hip roll that keeps the foot's orientation: minus the ankle's turn about the
    // (parallel) roll axes
    hip_per_ankle_[i] = -AxisOf(km_, AnkleRoll(s)).dot(AxisOf(km_, HipRoll(s)));
  }
}

Stabilizer::LegGeometry Stabilizer::Legs(const robot::JointArray<double>& q) const {
  kinematics::BodyPoses poses;
  kinematics::ForwardKinematics(km_, q, &poses);
  LegGeometry g;
  for (Side s : {Side::kLeft, Side::kRight}) {
    const int i = static_cast<int>(s);
    const kinematics::Pose f = kinematics::FootPose(km_, poses, s);
    const char* p = s == Side::kLeft ? "l" : "r";
    double m = 0;
    Vec3 c = Vec3::Zero();
    for (const char* b : {"hip1", "hip2", "thigh", "shank", "ankle", "foot"}) {
      const int k = km_.FindBody(std::string(p) + b);
      m += km_.link(k).mass;
      c += km_.link(k).mass * poses.body[k].position;
    }
    const Vec3 lc = f.rotation.transpose() * (c / m - f.position);
    g.com_m[i] = std::hypot(lc.x(), lc.z());
    if (s == plant_) {
      const Vec3 hip = f.rotation.transpose() *
                       (poses.body[km_.FindBody(std::string(p) + "hip2")].position - f.position);
      g.leg_m = std::hypot(hip.x(), hip.z());
    }
  }
  return g;
}

void Stabilizer::Reset() {
  have_last_ = false;
  velocity_.setZero();
  last_offsets_.fill(0);
}

Vec2 Stabilizer::TipVelocity(const Vec3& gyro_dps) const {
  // tipping forward turns the torso about its right axis negatively; to the left, about its
  // forward axis negatively
  const double h = config_.com_height_m;
  return {-h * DegToRad(gyro_dps.x()), -h * DegToRad(gyro_dps.y())};
}

Vec2 Stabilizer::Com(const robot::JointArray<double>& q) const {
  return ComInSole(km_, q, plant_).head<2>();
}

StabilizeStep Stabilizer::Solve(const robot::JointArray<double>& targets, bool double_support,
                                const Vec2& desired, const Vec2& tipping, const Vec2& tip_velocity,
                                robot::JointArray<double>* offsets) {
  StabilizeStep st;
  offsets->fill(0);
  robot::JointArray<double> q = targets;
  Vec2 goal = desired;
  if (mode_ == StabilizeMode::kMomentum) {
    velocity_ = have_last_ ? (1 - config_.velocity_filter) * velocity_ +
                                 config_.velocity_filter * tip_velocity
                           : tip_velocity;
    have_last_ = true;
    const double omega = std::sqrt(kG / config_.com_height_m);
    // the dead band: each component's speed beyond it (no step at its edge)
    auto beyond = [&](double v) {
      return std::copysign(std::max(0.0, std::abs(v) - config_.velocity_deadband), v);
    };
    goal = desired -
           Vec2(config_.capture_gain * beyond(velocity_.x()),
                config_.capture_gain_lateral * beyond(velocity_.y())) /
               omega -
           config_.measured_gain * tipping;
  }
  if (mode_ == StabilizeMode::kKeyframe) return st;  // keyframes carry it
  st.error = goal - Com(q);
  auto refuse = [&](const std::string& why) {
    ++st.refusals;
    st.last_refusal = why;
  };
  // 6.2.1: the arms
  if (config_.arms && config_.arm_weight > 0 && st.error.norm() > 1e-4) {
    kinematics::BodyPoses poses;
    kinematics::ForwardKinematics(km_, q, &poses);
    const int sh = km_.FindBody("lshoulder");
    double m = 0;
    Vec3 c = Vec3::Zero();
    for (const char* n : {"lshoulder", "lupperarm", "lelbow", "llowerarm"}) {
      const int b = km_.FindBody(n);
      m += km_.link(b).mass;
      c += km_.link(b).mass * poses.body[b].position;
    }
    const double r = (c / m - poses.body[sh].position).norm();
    const StabilizeAngles a = ArmAngles(st.error * body_mass_ / arm_mass_, r);
    if (!a.ok) {
      refuse(a.why);
    } else if (!InRange(*robot_, robot::kLae1, a.a) || !InRange(*robot_, robot::kRae1, a.a)) {
      refuse("arms: A1 " + std::to_string(a.a) + " deg outside the shoulder pitch range");
    } else {
      const double w = config_.arm_weight;
      for (int j : {robot::kLae1, robot::kRae1}) q[j] += w * (a.a - q[j]);
      for (int j : {robot::kLae2, robot::kRae2})
        q[j] = skill::ClampToRange(robot_->joints[j], q[j] + w * (a.b - q[j]));
      st.arms_used = true;
    }
  }
  // 6.2.2: the ankles (with the hips in double support), while still off by the threshold
  const int pl = static_cast<int>(plant_);
  Vec2 err = goal - Com(q);
  for (int it = 0; it < 3 && config_.ankles && err.norm() > config_.ankle_threshold_m; ++it) {
    const Eigen::Vector3d c3 = ComInSole(km_, q, plant_);
    const double mag_x = std::hypot(c3.x(), c3.z()), mag_y = std::hypot(c3.y(), c3.z());
    const double pitch_old = pitch_sign_[pl] * q[AnklePitch(plant_)];
    const double roll_old = roll_sign_[pl] * q[AnkleRoll(plant_)];
    if (!double_support) {
      const StabilizeAngles a =
          SingleSupportAnkle(err, body_mass_, foot_mass_, mag_x, mag_y, pitch_old, roll_old);
      if (!a.ok) {
        refuse(a.why);
        break;
      }
      q[AnklePitch(plant_)] = pitch_sign_[pl] * a.a;
      q[AnkleRoll(plant_)] = roll_sign_[pl] * a.b;
    } else {
      // pitch: both ankles by the single-support change; roll: both ankles from theta0 to
      // theta and the hips back by the same (each joint in its own sign), the feet flat
      const StabilizeAngles a =
          SingleSupportAnkle({err.x(), 0}, body_mass_, foot_mass_, mag_x, mag_y, pitch_old, 0);
      if (!a.ok) {
        refuse(a.why);
        break;
      }
      const double dp = a.a - pitch_old;
      for (Side s : {Side::kLeft, Side::kRight})
        q[AnklePitch(s)] += pitch_sign_[static_cast<int>(s)] * dp;
      if (config_.hips) {
        const LegGeometry g = Legs(q);
        const StabilizeAngles r = DoubleSupportRoll(err.y(), body_mass_, g.leg_m, leg_mass_[0],
                                                    leg_mass_[1], g.com_m[0], g.com_m[1], roll_old);
        if (!r.ok) {
          refuse(r.why);
          break;
        }
        const double d = r.a - roll_old;
        for (Side s : {Side::kLeft, Side::kRight}) {
          const int i = static_cast<int>(s);
          q[AnkleRoll(s)] += roll_sign_[i] * d;
          q[HipRoll(s)] += hip_per_ankle_[i] * roll_sign_[i] * d;
        }
        st.hips_used = true;
      }
    }
    st.ankles_used = true;
    err = goal - Com(q);
  }
  for (int j = 0; j < robot_->num_joints(); ++j) {
    double o = std::clamp(q[j] - targets[j], -config_.max_offset_deg, config_.max_offset_deg);
    if (config_.max_rate_deg > 0)
      o = std::clamp(o, last_offsets_[j] - config_.max_rate_deg,
                     last_offsets_[j] + config_.max_rate_deg);
    (*offsets)[j] = skill::ClampToRange(robot_->joints[j], targets[j] + o) - targets[j];
    q[j] = targets[j] + (*offsets)[j];
  }
  last_offsets_ = *offsets;
  st.residual = goal - Com(q);
  return st;
}

}  // namespace ksobi::behavior
