#pragma once
/// Analytic inverse kinematics of one leg of SimSpark's NAO (types 0-4): a foot pose in the
/// torso frame in, the six leg joint angles out. See docs/kinematics.md for the derivation.
///
/// The chain, read from the description (no built-in lengths): three hip hinges through one
/// point (yaw-pitch about an axis in the torso's xz plane, 45 deg off vertical on the NAO;
/// roll about y; pitch about x), the knee and the ankle pitch about x, the ankle roll about y,
/// with every link offset in the leg's yz plane. Type 4's toe is a child of the foot and does
/// not move it: the IK leaves it at 0 (SetLegAngles writes 0); forward kinematics includes it.
/// No allocation; const and thread-safe.

#include <array>

#include "ksobi/common/geometry.h"
#include "ksobi/kinematics/kinematic_model.h"
#include "ksobi/kinematics/pose.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"

namespace ksobi::kinematics {

/// Leg joint angles in degrees, in JointId order: hip yaw-pitch, hip roll, hip pitch, knee,
/// ankle pitch, ankle roll (lle1..lle6 or rle1..rle6).
using LegAngles = std::array<double, 6>;

enum class IkStatus : int {
  kOk = 0,      ///< the pose is met (to rounding) within the joint limits
  kClamped,     ///< met only past a joint limit: the angles are held at the limits
  kUnreachable  ///< too far from (or too near to) the hip: the leg is stretched (or folded)
                ///< towards it; with a given yaw-pitch also when no turn of the foot about
                ///< its normal makes it fit; also for a target that is not finite (then
                ///< the angles are 0 held within the ranges and the errors infinite)
};

const char* IkStatusName(IkStatus status);

struct LegIkResult {
  IkStatus status = IkStatus::kOk;
  LegAngles angles_deg{};        ///< always finite and within the joint limits
  double position_error = 0;     ///< m: the target point's distance from where it ends up
  double orientation_error = 0;  ///< rad: angle of the rotation from the foot's reached
                                 ///< orientation to the target's
};

struct LegPairResult {
  LegIkResult left, right;
  double yaw_pitch_deg = 0;  ///< the hip yaw-pitch both legs got
};

class LegIk {
 public:
  /// Reads both legs of `robot`. Throws InputError if a leg is not of the shape above.
  explicit LegIk(const robot::NaoDescription& robot);

  /// All six joints for the foot pose `foot` (torso frame; position of `point`, rotation of
  /// the foot body's frame). Unreachable: the foot keeps its orientation and the hip-ankle
  /// line its direction, the leg stretched or folded as far as it goes; past a limit: the
  /// lower joints are clamped first, the hip then turns the foot as near as it can.
  LegIkResult Solve(Side side, const Pose& foot, FootPoint point = FootPoint::kSole) const;

  /// The five joints below the hip yaw-pitch, whose angle is given (degrees; clamped to its
  /// range): the target point and the sole's normal (the foot frame's z axis) are met, the
  /// foot's turn about that normal is what is left over, reported as orientation_error. It
  /// is the full solution for the target turned about its normal by the angle whose
  /// yaw-pitch is the given one (a secant search over that angle from 0, the full
  /// solution's: 5-8 full solutions as a rule, at most 14). Past a limit the joints are
  /// clamped without a second pass.
  LegIkResult SolveWithYawPitch(Side side, const Pose& foot, double yaw_pitch_deg,
                                FootPoint point = FootPoint::kSole) const;

  /// Both legs with one common hip yaw-pitch, as the league's agents command it: each leg
  /// solved alone, then both again with left_weight * left + (1 - left_weight) * right.
  LegPairResult SolveCoupled(const Pose& left, const Pose& right,
                             FootPoint point = FootPoint::kSole, double left_weight = 0.5) const;

  /// Forward kinematics of one leg alone: the foot pose (rotation of the foot frame, position
  /// of `point`) in the torso frame for the six angles (degrees).
  Pose FootPose(Side side, const LegAngles& angles_deg, FootPoint point = FootPoint::kSole) const;

  /// Range of leg joint i (0..5) of `side`, degrees.
  double min_deg(Side side, int i) const;
  double max_deg(Side side, int i) const;

 private:
  struct Leg {
    std::array<Vec3, 6> axis;          ///< unit hinge axes, torso frame (construction pose)
    std::array<double, 6> sign{};      ///< axis i = sign * (x or y) for i >= 1 (the solver's frame)
    std::array<double, 6> lo{}, hi{};  ///< degrees, the description's
    std::array<double, 6> lo_rad{}, hi_rad{};  ///< the same in rad
    Vec3 hip = Vec3::Zero();                   ///< the hip hinges' common anchor, torso frame
    Vec3 b = Vec3::Zero();                     ///< hip - knee anchor (construction pose)
    Vec3 a = Vec3::Zero();                     ///< knee - ankle pitch anchor
    Vec3 d = Vec3::Zero();                     ///< ankle pitch anchor - ankle roll anchor
    double len_a = 0, len_b = 0, ang_a = 0, ang_b = 0;           ///< |a|, |b|, their angles in yz
    double knee_base = 0, cos_knee_base = 1, sin_knee_base = 0;  ///< ang_b - ang_a
    double yaw_flip = 1, yaw_tilt = 0;  ///< hip yaw-pitch axis = yaw_flip * Ry(yaw_tilt) z
    Mat3 untilt = Mat3::Identity();     ///< Ry(-yaw_tilt)
    Vec3 roll_in_foot = Vec3::Zero();   ///< ankle roll anchor from the foot centre, foot frame
    std::array<Vec3, kNumFootPoints> point{};  ///< FootPointOffset
  };
  /// Angles in rad, wrapped to (-pi, pi], branches chosen by the ranges, not yet clamped.
  struct Raw {
    std::array<double, 6> q{};
    bool reachable = true;
    /// the branches taken (0: not yet, chosen by the ranges; then kept): the hip above (+1)
    /// or below (-1) the sole's plane seen from the ankle; the knee's bend -1 or +1; the
    /// hip's Euler solution 1 or 2
    int above = 0, bend = 0, euler = 0;
  };
  const Leg& leg(Side side) const { return legs_[static_cast<int>(side)]; }
  /// Knee, ankle pitch and roll (raw->q[3..5]) from the hip centre seen from the ankle roll
  /// anchor in the foot frame.
  static void SolveLower(const Leg& leg, const Vec3& hip_in_foot, Raw* raw);
  /// The hip's three (raw->q[0..2]) from the foot's rotation and raw->q[3..5].
  static void SolveHip(const Leg& leg, const Mat3& foot_rotation, Raw* raw);
  /// Angle i (rad) held within its range, in degrees; `clamped` set if it was past it.
  static double Limit(const Leg& leg, int i, double rad, bool* clamped);
  static double LimitDeg(const Leg& leg, int i, double deg, bool* clamped);
  /// The result for angles within their limits (degrees): status and the reached pose's error.
  LegIkResult Finish(Side side, const LegAngles& q_deg, bool reachable, bool clamped,
                     const Pose& foot, FootPoint point) const;

  std::array<Leg, 2> legs_;
};

/// Writes a leg's angles (degrees) into a whole-body angle array, and 0 for that side's toe
/// (type 4; harmless for the others).
void SetLegAngles(Side side, const LegAngles& angles_deg, robot::JointArray<double>* q_deg);

/// The first JointId of a side's leg (kLle1 or kRle1).
inline int FirstLegJoint(Side side) { return side == Side::kLeft ? robot::kLle1 : robot::kRle1; }

}  // namespace ksobi::kinematics
