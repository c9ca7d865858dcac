#include "ksobi/behavior/approach/plant_step.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

using kinematics::Mat3;
using kinematics::Pose;
using kinematics::Side;

kinematics::Pose YawPose(double x, double y, double yaw_rad) {
  Pose p;
  p.position = Vec3(x, y, 0);
  p.rotation = kinematics::AxisRotation(Vec3::UnitZ(), yaw_rad);
  return p;
}

double YawOf(const Mat3& r) { return std::atan2(r(1, 0), r(0, 0)); }

kinematics::Pose Flat(const kinematics::Pose& p) {
  return YawPose(p.position.x(), p.position.y(), YawOf(p.rotation));
}

namespace {

// 0 -> 1 with zero slope at both ends
double Smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(kPi * s);
}

Pose Blend(const Pose& a, const Pose& b, double s) {
  Pose p;
  p.position = a.position + s * (b.position - a.position);
  const Eigen::Quaterniond qa(a.rotation), qb(b.rotation);
  p.rotation = qa.slerp(s, qb).toRotationMatrix();
  return p;
}

Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
const char* Name(Side s) { return s == Side::kLeft ? "left" : "right"; }

bool IsLegJoint(int j) { return j >= robot::kLle1 && j <= robot::kRle6; }

}  // namespace

std::string PlantStepConfig::Validate() const {
  if (!(shift_s >= 0.04 && shift_s <= 2)) return "plant.shift_s must be 0.04..2 s";
  if (!(swing_s >= 0.06 && swing_s <= 2)) return "plant.swing_s must be 0.06..2 s";
  if (!(transfer_s >= 0.04 && transfer_s <= 2)) return "plant.transfer_s must be 0.04..2 s";
  if (!(lift_m >= 0 && lift_m <= 0.1)) return "plant.lift_m must be 0..0.1 m";
  if (!(swing_out_m >= -0.05 && swing_out_m <= 0.08))
    return "plant.swing_out_m must be -0.05..0.08 m";
  if (!(transfer_fraction >= 0 && transfer_fraction <= 1))
    return "plant.transfer_fraction must be 0..1";
  if (!(shift_fraction >= 0 && shift_fraction <= 1.2)) return "plant.shift_fraction must be 0..1.2";
  if (!(std::abs(shift_x_m) <= 0.05 && std::abs(shift_y_m) <= 0.08))
    return "plant.shift_x_m must be within 0.05 m and plant.shift_y_m within 0.08 m";
  if (!(ik_tolerance_m > 0) || !(ik_tolerance_deg > 0)) return "plant.ik_tolerance_* must be > 0";
  return "";
}

PlantStep::PlantStep(const robot::NaoDescription& robot, Side plant, PlantStepConfig config)
    : robot_(&robot), km_(robot), ik_(robot), plant_(plant), config_(config) {
  if (const std::string e = config_.Validate(); !e.empty()) throw InputError(e);
}

PlantCheck PlantStep::Begin(const robot::JointArray<double>& q, const Pose& plant_target,
                            const Pose& torso_end, const robot::JointArray<double>& arms_end) {
  PlantCheck check;
  plan_.clear();
  torso_.clear();
  next_ = 0;
  const Side stand = Other(plant_);
  kinematics::BodyPoses poses;
  kinematics::ForwardKinematics(km_, q, &poses);
  // G = the standing sole; the torso and the plant foot seen from it
  const Pose stand_sole = kinematics::FootPose(km_, poses, stand);
  torso_start_ = stand_sole.Inverse();
  plant_start_ = torso_start_ * kinematics::FootPose(km_, poses, plant_);
  const Vec3 com = torso_start_ * kinematics::CenterOfMass(km_, poses);
  // the shift: the torso moved so that the CoM goes (most of the way) over the standing sole
  Pose torso_shift = torso_start_;
  const Vec3 over(config_.shift_x_m * (stand == Side::kLeft ? -1 : 1), config_.shift_y_m, 0);
  torso_shift.position.head<2>() += config_.shift_fraction * (over - com).head<2>();

  const int n_shift = sim::CyclesIn(config_.shift_s), n_swing = sim::CyclesIn(config_.swing_s),
            n_transfer = sim::CyclesIn(config_.transfer_s);
  const int n = n_shift + n_swing + n_transfer;
  plan_.reserve(n);
  torso_.reserve(n);
  robot::JointArray<double> t = q;
  for (int i = 1; i <= n; ++i) {
    Pose torso = torso_shift, foot = plant_start_;
    if (i <= n_shift) {
      torso = Blend(torso_start_, torso_shift, Smooth(static_cast<double>(i) / n_shift));
    } else if (i <= n_shift + n_swing) {
      const double s = static_cast<double>(i - n_shift) / n_swing;
      foot = Blend(plant_start_, plant_target, Smooth(s));
      foot.position.z() += config_.lift_m * std::sin(kPi * s);
      // outward: away from the standing foot, G's x toward the plant side
      foot.position.x() +=
          (plant_ == Side::kRight ? 1 : -1) * config_.swing_out_m * std::sin(kPi * s);
      // the torso starts toward its end pose as the foot lands
      torso = Blend(torso_shift, torso_end, 0.25 * config_.transfer_fraction * Smooth(s));
    } else {
      const double s = static_cast<double>(i - n_shift - n_swing) / n_transfer;
      foot = plant_target;
      torso = Blend(torso_shift, torso_end, config_.transfer_fraction * (0.25 + 0.75 * Smooth(s)));
    }
    const Pose inv = torso.Inverse();
    const kinematics::LegIkResult a = ik_.Solve(stand, inv * Pose{}, kinematics::FootPoint::kSole);
    const kinematics::LegIkResult b = ik_.Solve(plant_, inv * foot, kinematics::FootPoint::kSole);
    for (const auto& [res, side] : {std::pair{&a, stand}, std::pair{&b, plant_}}) {
      check.worst_position_error_m = std::max(check.worst_position_error_m, res->position_error);
      check.worst_orientation_error_deg =
          std::max(check.worst_orientation_error_deg, RadToDeg(res->orientation_error));
      if (check.ok && (res->status == kinematics::IkStatus::kUnreachable ||
                       res->position_error > config_.ik_tolerance_m ||
                       RadToDeg(res->orientation_error) > config_.ik_tolerance_deg)) {
        check.ok = false;
        check.why = std::string(Name(side)) + " leg out of reach " +
                    std::to_string(i * sim::kCycle) + " s into the plant (" +
                    kinematics::IkStatusName(res->status) + ", position off by " +
                    std::to_string(res->position_error) + " m, orientation by " +
                    std::to_string(RadToDeg(res->orientation_error)) + " deg)";
      }
    }
    kinematics::SetLegAngles(stand, a.angles_deg, &t);
    kinematics::SetLegAngles(plant_, b.angles_deg, &t);
    const double arm_s = Smooth(static_cast<double>(i) / n);
    for (int j = 0; j < robot_->num_joints(); ++j) {
      if (!IsLegJoint(j) && j < robot::kLle7) t[j] = q[j] + arm_s * (arms_end[j] - q[j]);
    }
    plan_.push_back(t);
    torso_.push_back(torso);
  }
  if (!check.ok) {
    plan_.assign(1, q);
    torso_.assign(1, torso_start_);
  }
  return check;
}

bool PlantStep::Cycle(robot::JointArray<double>* targets) {
  if (plan_.empty()) return false;
  const int i = std::min(next_, static_cast<int>(plan_.size()) - 1);
  *targets = plan_[i];
  if (next_ < static_cast<int>(plan_.size())) ++next_;
  return next_ < static_cast<int>(plan_.size());
}

}  // namespace ksobi::behavior
