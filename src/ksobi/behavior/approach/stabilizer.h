#pragma once
/// Stabilization over the plant foot (thesis section 6.2): the equations that shift the
/// centre of mass with the arms (6.2.1), the plant ankle in single support and the ankles
/// with the opposite hip rolls in double support (6.2.2), each refusing what it cannot do,
/// and the Stabilizer that applies them to a pose's joint targets as offsets. The equations
/// work in the thesis's frame: x forward, y the robot's left, metres; angles in degrees.
/// See docs/approach.md.
#include <Eigen/Core>
#include <string>

#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/kinematic_model.h"
#include "ksobi/robot/nao.h"

namespace ksobi::behavior {

/// An equation's answer: angles (deg), or refused with the reason (an asin argument outside
/// [-1, 1], a zero length, a value that is not finite, an angle outside its joint's range).
struct StabilizeAngles {
  bool ok = false;
  std::string why;      ///< why it was refused ("" when ok)
  double a = 0, b = 0;  ///< arms: A1 (shoulder pitch), A2 (shoulder roll); ankle: pitch, roll
};

/// 6.2.1: A1 = atan(dir.x / |dir.y|) - 90, A2 = asin(dir.y / (|armCom| cos A1)), with `dir`
/// the CoM's way to go already multiplied by bodyMass / armMass and `arm_com_m` the magnitude
/// of the arm's centre of mass relative to the shoulder. The thesis writes atan(dir.x / dir.y),
/// right for a move to the left (dir.y > 0) but swinging the arms backward for a forward move
/// to the right: |dir.y| makes the right move the left one's mirror image. dir.y = 0 gives
/// A1 = 0 or -180 (atan of +-inf); dir = 0 and cos A1 = 0 are refused, as is |asin| > 1.
StabilizeAngles ArmAngles(const Vec2& dir, double arm_com_m);

/// 6.2.2, one foot on the ground: Pitch = asin(M / (M - m_foot) dir.x / comMagX +
/// sin(Pitch_old)), Roll likewise with dir.y and comMagY; `dir` unscaled, com_mag_x (_y) the
/// magnitude of the CoM relative to the foot in the xz (yz) plane.
StabilizeAngles SingleSupportAnkle(const Vec2& dir, double body_mass, double foot_mass,
                                   double com_mag_x, double com_mag_y, double pitch_old_deg,
                                   double roll_old_deg);

/// 6.2.2, both feet on the ground: theta = theta0 + asin(dir.y M / (leg (M - llm - rlm) +
/// llCom llm + rlCom rlm)); the ankle rolls go from theta0 to theta, the hip rolls by the
/// opposite amount (the feet stay flat). Returns theta in `a`.
StabilizeAngles DoubleSupportRoll(double dir_y, double body_mass, double leg_m, double llm,
                                  double rlm, double ll_com_m, double rl_com_m, double theta0_deg);

/// How the approach stabilizes the robot between the plant and the kick, and during the
/// kick's double support.
enum class StabilizeMode {
  kKeyframe,  ///< stabilization keyframes (a held pose with optimized offsets): the baseline
  kDynamic,   ///< the equations on the CoM the targets predict (the thesis's method)
  kMomentum,  ///< the same actuators toward the capture point of the measured CoM
};
std::string_view StabilizeModeName(StabilizeMode m);
/// "keyframe", "dynamic" or "momentum"; InputError otherwise.
StabilizeMode StabilizeModeFromName(const std::string& name);

/// The Stabilizer's switches and gains.
struct StabilizeConfig {
  bool arms = true;                 ///< 6.2.1 first
  bool ankles = true;               ///< then 6.2.2
  bool hips = true;                 ///< in double support, the hip rolls with the ankle rolls
  double arm_weight = 1;            ///< of the way from the arms' angles to the equations' (0..1)
  double ankle_threshold_m = 0.02;  ///< the ankles act only when the arms leave more than this
  double max_offset_deg = 12;       ///< largest offset on any joint
  /// momentum mode: the desired point moved against the CoM velocity by this many
  /// 1/omega (1: the capture point), and against the measured-minus-predicted CoM
  double capture_gain = 0.5;
  double capture_gain_lateral = 0.2;  ///< the same to the sides
  double measured_gain = 0;
  double com_height_m = 0.26;       ///< the pendulum's height for omega = sqrt(g / h)
  double velocity_filter = 0.5;     ///< weight of a new CoM velocity sample (per cycle)
  double velocity_deadband = 0.03;  ///< m/s: each component of the tip velocity less this
  double max_rate_deg = 1.0;        ///< deg per cycle an offset changes at most (0: any)
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("arms", s.arms);
    v("ankles", s.ankles);
    v("hips", s.hips);
    v("arm_weight", s.arm_weight);
    v("ankle_threshold_m", s.ankle_threshold_m);
    v("max_offset_deg", s.max_offset_deg);
    v("capture_gain", s.capture_gain);
    v("capture_gain_lateral", s.capture_gain_lateral);
    v("measured_gain", s.measured_gain);
    v("com_height_m", s.com_height_m);
    v("velocity_filter", s.velocity_filter);
    v("velocity_deadband", s.velocity_deadband);
    v("max_rate_deg", s.max_rate_deg);
  }
  std::string Validate() const;
};

/// What one Solve did.
struct StabilizeStep {
  Vec2 error = Vec2::Zero();     ///< m, desired minus the (predicted) CoM before, thesis frame
  Vec2 residual = Vec2::Zero();  ///< m, the same after the offsets (predicted)
  bool arms_used = false, ankles_used = false, hips_used = false;
  int refusals = 0;  ///< equations refused this time (their part left out)
  std::string last_refusal;
};

/// The centre of mass seen from a foot's sole, in the thesis's frame (x forward, y left,
/// z up; the sole taken as flat on the ground), from the joint angles `q_deg`.
Eigen::Vector3d ComInSole(const kinematics::KinematicModel& km, const robot::JointArray<double>& q,
                          kinematics::Side sole);

/// Puts the centre of mass over a point of the plant foot by offsets on the arm, ankle and
/// hip joints. Constant description; per-run state (the CoM velocity filter) inside.
class Stabilizer {
 public:
  Stabilizer(const robot::NaoDescription& robot, kinematics::Side plant, StabilizeMode mode,
             StabilizeConfig config);
  /// The offsets (deg, written into `offsets`, others zero) that move the CoM predicted by
  /// `targets` + offsets to `desired` (m, thesis frame, from the plant sole). `double_support`:
  /// both feet on the ground (the ankle rolls with the hips), else the plant ankle alone. In
  /// momentum mode `tipping` (m, the same frame) is how far the CoM really is from where the
  /// perceived angles put it with the plant sole flat (the robot tipping over a foot's edge;
  /// 0 while the sole stands flat, whatever the motion), `tip_velocity` (m/s) the CoM's speed
  /// from that rotation (the gyro's tilt rates times the pendulum height, TipVelocity): the
  /// goal moves by -capture_gain (forward; capture_gain_lateral to the sides) x the (filtered)
  /// velocity / omega - measured_gain x tipping,
  /// so the robot leans back against a topple as it starts (the capture point of the
  /// tipping) and follows the motion the pose asks for.
  StabilizeStep Solve(const robot::JointArray<double>& targets, bool double_support,
                      const Vec2& desired, const Vec2& tipping, const Vec2& tip_velocity,
                      robot::JointArray<double>* offsets);
  /// m/s, thesis frame: the CoM's speed from the torso's tilt rates `gyro_dps` (the GYR
  /// perceptor: deg/s about the torso's right, forward, up axes) at the pendulum height.
  Vec2 TipVelocity(const Vec3& gyro_dps) const;
  /// Forgets the velocity filter (a new phase).
  void Reset();
  StabilizeMode mode() const { return mode_; }
  /// m/s, the filtered tip velocity of the last momentum Solve (thesis frame).
  const Vec2& com_velocity() const { return velocity_; }

 private:
  Vec2 Com(const robot::JointArray<double>& q) const;
  // the double-support equation's lengths: the plant leg's hip above its sole and each leg's
  // centre of mass from its sole, in the yz plane (m)
  struct LegGeometry {
    double leg_m = 0;
    double com_m[2] = {0, 0};
  };
  LegGeometry Legs(const robot::JointArray<double>& q) const;
  const robot::NaoDescription* robot_;
  kinematics::KinematicModel km_;
  kinematics::Side plant_;
  StabilizeMode mode_;
  StabilizeConfig config_;
  double body_mass_ = 0, arm_mass_ = 0, foot_mass_ = 0, leg_mass_[2] = {0, 0};
  double pitch_sign_[2] = {1, 1}, roll_sign_[2] = {1, 1}, hip_per_ankle_[2] = {-1, -1};
  bool have_last_ = false;
  Vec2 velocity_ = Vec2::Zero();
  robot::JointArray<double> last_offsets_{};
};

}  // namespace ksobi::behavior
