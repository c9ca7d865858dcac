#include "ksobi/kinematics/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ksobi/common/error.h"

namespace ksobi::kinematics {

namespace {

constexpr double kStructureTol = 1e-9;   // m, and for unit axes
constexpr double kLimitSlackDeg = 1e-7;  // past a limit by less is rounding, not clamping
constexpr double kReachSlack = 1e-12;    // of the knee's cosine
constexpr double kYawTol = 1e-11;        // rad, of the fixed yaw-pitch's search
constexpr int kYawIterations = 12;

const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

[[noreturn]] void Fail(Side side, const std::string& what) {
  throw InputError("leg ik", 0, std::string(SideName(side)) + " leg: " + what);
}

// to (-pi, pi]; the solver's angles are sums of a few atan2 results, rarely past one turn
double Wrap(double a) {
  if (!(std::abs(a) <= 3 * kPi)) a = std::remainder(a, 2 * kPi);
  if (a > kPi) return a - 2 * kPi;
  if (a <= -kPi) return a + 2 * kPi;
  return a;
}

double Violation(double q, double lo, double hi) {
  return std::max(lo - q, 0.0) + std::max(q - hi, 0.0);
}

Mat3 RotX(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Mat3 RotY(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

bool Finite(const Pose& p) { return p.position.allFinite() && p.rotation.allFinite(); }

// the knee's bend from the hip-ankle distance squared: the angle psi with
// |b + Rx(base + psi) a| (= |a + Rx(-(base + psi)) b|) the distance, base = ang_b - ang_a;
// past the reach the leg is stretched (psi 0) or folded (psi pi)
double KneeBend(double dist2, double len_a, double len_b, bool* reachable) {
  double c = (dist2 - len_a * len_a - len_b * len_b) / (2 * len_a * len_b);
  if (!(c >= -1 - kReachSlack && c <= 1 + kReachSlack)) *reachable = false;
  if (std::isnan(c)) c = 1;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kClamped:
      return "clamped";
    case IkStatus::kUnreachable:
      return "unreachable";
  }
  return "?";
}

LegIk::LegIk(const robot::NaoDescription& robot) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    Leg& leg = legs_[static_cast<int>(side)];
    const int first = FirstLegJoint(side);
    if (first + 6 > robot.num_joints()) Fail(side, "the robot has no such leg");
    std::array<const robot::JointSpec*, 6> j{};
    int parent = 0;
    for (int i = 0; i < 6; ++i) {
      j[i] = &robot.joints[first + i];
      const int child = j[i]->child;
      if (child <= 0 || child >= static_cast<int>(robot.bodies.size()) ||
          robot.bodies[child].parent != parent)
        Fail(side, "joint " + std::to_string(i + 1) + " does not move the previous joint's body");
      parent = child;
      leg.axis[i] = j[i]->axis.normalized();
      leg.lo[i] = j[i]->min_deg;
      leg.hi[i] = j[i]->max_deg;
      leg.lo_rad[i] = DegToRad(leg.lo[i]);
      leg.hi_rad[i] = DegToRad(leg.hi[i]);
    }
    // the three hip hinges meet in one point
    leg.hip = j[0]->anchor;
    if ((j[1]->anchor - leg.hip).norm() > kStructureTol ||
        (j[2]->anchor - leg.hip).norm() > kStructureTol)
      Fail(side, "the hip hinges do not share an anchor");
    // roll axes along y, pitch axes along x, the yaw-pitch axis in the xz plane
    const std::array<Vec3, 6> along = {Vec3::Zero(),  Vec3::UnitY(), Vec3::UnitX(),
                                       Vec3::UnitX(), Vec3::UnitX(), Vec3::UnitY()};
    for (int i = 1; i < 6; ++i) {
      const double c = leg.axis[i].dot(along[i]);
      if (std::abs(std::abs(c) - 1) > kStructureTol)
        Fail(side, "joint " + std::to_string(i + 1) + "'s axis is not along the torso's " +
                       (along[i].x() != 0 ? "x" : "y") + " axis");
      leg.sign[i] = c > 0 ? 1.0 : -1.0;
    }
    const Vec3& u = leg.axis[0];
    if (std::abs(u.y()) > kStructureTol)
      Fail(side, "the hip yaw-pitch axis is not in the xz plane");
    leg.yaw_flip = u.z() >= 0 ? 1.0 : -1.0;
    leg.yaw_tilt = std::atan2(leg.yaw_flip * u.x(), leg.yaw_flip * u.z());
    leg.untilt = RotY(-leg.yaw_tilt);
    // link offsets in the leg's yz plane
    leg.b = leg.hip - j[3]->anchor;
    leg.a = j[3]->anchor - j[4]->anchor;
    leg.d = j[4]->anchor - j[5]->anchor;
    if (std::abs(leg.b.x()) > kStructureTol || std::abs(leg.a.x()) > kStructureTol ||
        std::abs(leg.d.x()) > kStructureTol)
      Fail(side, "a link offset leaves the leg's yz plane");
    leg.len_a = leg.a.norm();
    leg.len_b = leg.b.norm();
    if (leg.len_a < kStructureTol || leg.len_b < kStructureTol)
      Fail(side, "the thigh or the shank has no length");
    leg.ang_a = std::atan2(leg.a.z(), leg.a.y());
    leg.ang_b = std::atan2(leg.b.z(), leg.b.y());
    leg.knee_base = leg.ang_b - leg.ang_a;
    leg.cos_knee_base = std::cos(leg.knee_base);
    leg.sin_knee_base = std::sin(leg.knee_base);
    const robot::BodySpec& foot = robot.bodies[j[5]->child];
    leg.roll_in_foot = j[5]->anchor - foot.pos;
    for (int p = 0; p < kNumFootPoints; ++p)
      leg.point[p] = FootPointOffset(robot, side, static_cast<FootPoint>(p));
  }
}

double LegIk::min_deg(Side side, int i) const { return leg(side).lo[i]; }
double LegIk::max_deg(Side side, int i) const { return leg(side).hi[i]; }

double LegIk::Limit(const Leg& leg, int i, double rad, bool* clamped) {
  return LimitDeg(leg, i, RadToDeg(rad), clamped);
}

double LegIk::LimitDeg(const Leg& leg, int i, double deg, bool* clamped) {
  if (!std::isfinite(deg)) {
    *clamped = true;
    return std::clamp(0.0, leg.lo[i], leg.hi[i]);
  }
  if (deg < leg.lo[i] - kLimitSlackDeg || deg > leg.hi[i] + kLimitSlackDeg) *clamped = true;
  return std::clamp(deg, leg.lo[i], leg.hi[i]);
}

void LegIk::SolveLower(const Leg& leg, const Vec3& hf, Raw* raw) {
  const std::array<double, 6>& s = leg.sign;
  // ankle roll turns the leg's yz plane about y until it holds the hip: two ways (the hip
  // above or below the sole's plane, seen from the ankle), of each two knee bends; the one
  // within (or nearest to) the ranges of the three, unless raw says which
  const bool search = raw->above == 0;
  const double rho = std::sqrt(hf.x() * hf.x() + hf.z() * hf.z());
  const double wy = hf.y() - leg.d.y();
  const double t5_above = std::atan2(-hf.x(), hf.z());
  double best = std::numeric_limits<double>::infinity();
  int best_above = 1, best_bend = -1;
  for (int above = 1; above >= -1; above -= 2) {
    if (!search && above != raw->above) continue;
    const double t5 = above > 0 ? t5_above : t5_above + kPi;
    // the hip seen from the ankle pitch anchor, in the ankle's yz plane
    const double wz = above * rho - leg.d.z();
    bool reach = true;
    const double psi = KneeBend(wy * wy + wz * wz, leg.len_a, leg.len_b, &reach);
    const double cp = std::cos(psi), sp = std::sqrt(std::max(0.0, 1 - cp * cp));
    for (int bend = -1; bend <= 1; bend += 2) {
      if (!search && bend != raw->bend) continue;
      // knee: |a + Rx(-t3) b| is the hip-ankle distance
      const double t3 = leg.knee_base + bend * psi;
      // ankle pitch: turns v = a + Rx(-t3) b onto w, by the angle from w to v
      const double c3 = leg.cos_knee_base * cp - bend * leg.sin_knee_base * sp;
      const double s3 = leg.sin_knee_base * cp + bend * leg.cos_knee_base * sp;
      const double vy = leg.a.y() + c3 * leg.b.y() + s3 * leg.b.z();
      const double vz = leg.a.z() - s3 * leg.b.y() + c3 * leg.b.z();
      const double t4 = std::atan2(wy * vz - wz * vy, wy * vy + wz * vz);
      const std::array<double, 3> low = {Wrap(s[3] * t3), Wrap(s[4] * t4), Wrap(s[5] * t5)};
      double v = 0;
      if (search) {
        for (int i = 0; i < 3; ++i) v += Violation(low[i], leg.lo_rad[3 + i], leg.hi_rad[3 + i]);
      }
      if (v < best) {
        best = v;
        best_above = above;
        best_bend = bend;
        raw->reachable = reach;
        for (int i = 0; i < 3; ++i) raw->q[3 + i] = low[i];
      }
    }
  }
  raw->above = best_above;
  raw->bend = best_bend;
}

void LegIk::SolveHip(const Leg& leg, const Mat3& foot_rotation, Raw* raw) {
  const std::array<double, 6>& s = leg.sign;
  // the hip's rotation is what the lower joints leave of the foot's
  const Mat3 lower = RotX(s[3] * raw->q[3] + s[4] * raw->q[4]) * RotY(s[5] * raw->q[5]);
  // undo the yaw-pitch axis' tilt: m = Rz(flip q0) Ry(s1 q1 - tilt) Rx(s2 q2)
  const Mat3 m = leg.untilt * foot_rotation * lower.transpose();
  const double za = std::atan2(m(1, 0), m(0, 0));
  const double yb = std::atan2(-m(2, 0), std::sqrt(m(0, 0) * m(0, 0) + m(1, 0) * m(1, 0)));
  const double xc = std::atan2(m(2, 1), m(2, 2));
  // the two Euler solutions; the one within (or nearer to) the ranges, unless raw says which
  double best = std::numeric_limits<double>::infinity();
  int chosen = raw->euler;
  for (int branch = 1; branch <= 2; ++branch) {
    if (raw->euler != 0 && branch != raw->euler) continue;
    const double add = branch == 1 ? 0 : kPi;
    const std::array<double, 3> h = {Wrap(leg.yaw_flip * (za + add)),
                                     Wrap(s[1] * ((branch == 1 ? yb : kPi - yb) + leg.yaw_tilt)),
                                     Wrap(s[2] * (xc + add))};
    double v = 0;
    if (raw->euler == 0) {
      for (int i = 0; i < 3; ++i) v += Violation(h[i], leg.lo_rad[i], leg.hi_rad[i]);
    }
    if (v < best) {
      best = v;
      chosen = branch;
      for (int i = 0; i < 3; ++i) raw->q[i] = h[i];
    }
  }
  raw->euler = chosen;
}

LegIkResult LegIk::Solve(Side side, const Pose& foot, FootPoint point) const {
  const Leg& leg = this->leg(side);
  LegAngles q{};
  bool clamped = false;
  if (!Finite(foot)) {
    for (int i = 0; i < 6; ++i) q[i] = Limit(leg, i, 0, &clamped);
    return Finish(side, q, false, clamped, foot, point);
  }
  const Mat3& rt = foot.rotation;
  // the hip centre seen from the ankle roll anchor, in the foot's frame
  const Vec3 roll = foot.position + rt * (leg.roll_in_foot - leg.point[static_cast<int>(point)]);
  Raw raw;
  SolveLower(leg, rt.transpose() * (leg.hip - roll), &raw);
  // past a limit the lower joints are held there and the hip turns the foot as near as it can
  for (int i = 3; i < 6; ++i) {
    q[i] = Limit(leg, i, raw.q[i], &clamped);
    raw.q[i] = DegToRad(q[i]);
  }
  SolveHip(leg, rt, &raw);
  for (int i = 0; i < 3; ++i) q[i] = Limit(leg, i, raw.q[i], &clamped);
  return Finish(side, q, raw.reachable, clamped, foot, point);
}

LegIkResult LegIk::SolveWithYawPitch(Side side, const Pose& foot, double yaw_pitch_deg,
                                     FootPoint point) const {
  const Leg& leg = this->leg(side);
  LegAngles q{};
  bool clamped = false;
  if (!Finite(foot) || !std::isfinite(yaw_pitch_deg)) {
    for (int i = 0; i < 6; ++i) q[i] = Limit(leg, i, 0, &clamped);
    return Finish(side, q, false, clamped, foot, point);
  }
  q[0] = LimitDeg(leg, 0, yaw_pitch_deg, &clamped);
  const double want = DegToRad(q[0]);
  const Mat3& rt = foot.rotation;
  const Vec3 roll_from_point = leg.roll_in_foot - leg.point[static_cast<int>(point)];
  // the full solution for the target foot turned by psi about its own z axis (the sole's
  // normal) through the target point; g(psi): how far its yaw-pitch is from the given one
  auto g = [&](double psi, Raw* raw) {
    const double c = std::cos(psi), sn = std::sin(psi);
    Mat3 rz;
    rz << c, -sn, 0, sn, c, 0, 0, 0, 1;
    const Mat3 r = rt * rz;
    const Vec3 roll = foot.position + r * roll_from_point;
    SolveLower(leg, r.transpose() * (leg.hip - roll), raw);
    SolveHip(leg, r, raw);
    return Wrap(raw->q[0] - want);
  };
  // g(psi) = 0 by secant steps, from psi = 0 (the full solution) and a small step beside it
  Raw best_raw;
  double x0 = 0, g0 = g(x0, &best_raw), best_g = std::abs(g0);
  if (best_g > kYawTol) {
    Raw raw = best_raw;  // the branches of the full solution, kept
    double x1 = 1e-5, g1 = g(x1, &raw);
    for (int it = 0; it < kYawIterations; ++it) {
      if (std::abs(g1) < best_g) {
        best_g = std::abs(g1);
        best_raw = raw;
      }
      if (best_g <= kYawTol) break;
      const double slope = (g1 - g0) / (x1 - x0);
      if (!(std::abs(slope) > 1e-9)) break;  // the yaw-pitch does not turn this foot
      const double step = std::clamp(-g1 / slope, -0.5, 0.5);
      x0 = x1;
      g0 = g1;
      x1 = Wrap(x1 + step);
      g1 = g(x1, &raw);
    }
  }
  // the given yaw-pitch, exactly; the rest within the ranges
  for (int i = 1; i < 6; ++i) q[i] = Limit(leg, i, best_raw.q[i], &clamped);
  const bool met = best_g <= kYawTol;
  return Finish(side, q, best_raw.reachable && met, clamped, foot, point);
}

LegPairResult LegIk::SolveCoupled(const Pose& left, const Pose& right, FootPoint point,
                                  double left_weight) const {
  const LegIkResult l = Solve(Side::kLeft, left, point);
  const LegIkResult r = Solve(Side::kRight, right, point);
  LegPairResult out;
  out.yaw_pitch_deg = left_weight * l.angles_deg[0] + (1 - left_weight) * r.angles_deg[0];
  out.left = SolveWithYawPitch(Side::kLeft, left, out.yaw_pitch_deg, point);
  out.right = SolveWithYawPitch(Side::kRight, right, out.yaw_pitch_deg, point);
  return out;
}

Pose LegIk::FootPose(Side side, const LegAngles& angles_deg, FootPoint point) const {
  const Leg& leg = this->leg(side);
  std::array<double, 6> t{};
  for (int i = 1; i < 6; ++i) t[i] = leg.sign[i] * DegToRad(angles_deg[i]);
  // yaw-pitch and roll, then the three pitches about the same x axis
  const Mat3 r01 = AxisRotation(leg.axis[0], DegToRad(angles_deg[0])) * RotY(t[1]);
  const Vec3 knee = leg.hip - r01 * (RotX(t[2]) * leg.b);
  const Vec3 ankle = knee - r01 * (RotX(t[2] + t[3]) * leg.a);
  const Mat3 r4 = r01 * RotX(t[2] + t[3] + t[4]);
  const Vec3 roll = ankle - r4 * leg.d;
  const Mat3 r = r4 * RotY(t[5]);
  return {roll + r * (leg.point[static_cast<int>(point)] - leg.roll_in_foot), r};
}

LegIkResult LegIk::Finish(Side side, const LegAngles& q_deg, bool reachable, bool clamped,
                          const Pose& foot, FootPoint point) const {
  LegIkResult out;
  out.angles_deg = q_deg;
  out.status = !reachable ? IkStatus::kUnreachable : (clamped ? IkStatus::kClamped : IkStatus::kOk);
  if (!Finite(foot)) {
    out.position_error = out.orientation_error = std::numeric_limits<double>::infinity();
    return out;
  }
  const Pose got = FootPose(side, q_deg, point);
  out.position_error = (got.position - foot.position).norm();
  out.orientation_error = RotationAngle(got.rotation, foot.rotation);
  return out;
}

void SetLegAngles(Side side, const LegAngles& angles_deg, robot::JointArray<double>* q_deg) {
  const int first = FirstLegJoint(side);
  for (int i = 0; i < 6; ++i) (*q_deg)[first + i] = angles_deg[i];
  (*q_deg)[side == Side::kLeft ? robot::kLle7 : robot::kRle7] = 0;
}

}  // namespace ksobi::kinematics
