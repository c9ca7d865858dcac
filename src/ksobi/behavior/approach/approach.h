#pragma once
/// The approach (thesis section 6): a robot walks to a stand point behind the ball (going
/// around it when not behind, slowing as it nears), switches to planting inside a bounding
/// box of the ideal start point (6.1), sets its plant foot by leg IK in one step at an
/// optimized place relative to the ball, stabilizes over it (6.2: keyframes, the thesis's
/// dynamic equations, or a momentum-aware capture point), and continues the kick from its
/// plant keyframe. The walk and the plant see the robot's own perceptors; the robot's and the
/// ball's places come from the world's ground truth (the stand-in for self-localization, as
/// the walk course's go-to). See docs/approach.md.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/approach/plant_step.h"
#include "ksobi/behavior/approach/stabilizer.h"
#include "ksobi/behavior/walk/walk_course.h"
#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/kinematics/pose.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

/// 6.1's six values: how far the robot may be from the ideal start point toward each side
/// (m, in the kick's frame: left / right of the kick direction, front = toward the ball) and
/// how far turned each way (deg) to switch from walking to planting.
struct BoundingBox {
  double left_m = 0.03, right_m = 0.03, front_m = 0.03, back_m = 0.03;
  double ccw_deg = 6, cw_deg = 6;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("left_m", s.left_m);
    v("right_m", s.right_m);
    v("front_m", s.front_m);
    v("back_m", s.back_m);
    v("ccw_deg", s.ccw_deg);
    v("cw_deg", s.cw_deg);
  }
  std::string Validate() const;
};

/// Where the robot is against its ideal start point, in the kick's frame: m to the right of
/// the kick direction, m along it (toward the ball), deg counter-clockwise.
struct StartOffset {
  double right_m = 0, forward_m = 0, ccw_deg = 0;
};
/// True if `o` is inside `box`.
bool InBox(const StartOffset& o, const BoundingBox& box);

/// Everything the approach optimizes and switches, for one kick (data/approach/KICK.json).
struct ApproachParams {
  BoundingBox box;
  /// the ideal start moved from where the kicking foot stands as in the kick (m, kick frame:
  /// right of the kick direction, along it; mirrored for the other foot)
  double start_right_m = 0, start_forward_m = 0;
  /// the plant foot's target moved from its ideal place (the kick's plant pose at its start
  /// pose) in the kick's frame: m right, m forward, deg counter-clockwise
  double plant_right_m = 0, plant_forward_m = 0, plant_ccw_deg = 0;
  /// of the kicking foot's offset from its place in the kick (relative to the ideal plant),
  /// the plant foot follows it (0: the plant is placed from the ball alone)
  double plant_follow = 0.5;
  /// the torso's end pose moved from the kick's plant pose (m, right and forward, plant frame)
  double torso_right_m = 0, torso_forward_m = 0;
  PlantStepConfig plant;
  StabilizeMode mode = StabilizeMode::kMomentum;
  StabilizeConfig stabilize;
  double stabilize_s = 1.5;  ///< s between the plant and the kick's first keyframe
  /// in those, every joint moves from the plant's last pose to the kick's first (the kick
  /// then starts where its keyframes do; the kicking foot settles onto its edge as on the
  /// fixed spot) over the first to_kick_pose_s of them; else the plant's pose is held
  bool to_kick_pose = true;
  double to_kick_pose_s = 0.5;
  /// the CoM goal moved from the kick's plant-pose CoM (m, thesis frame: forward, left)
  double com_forward_m = 0, com_left_m = 0;
  /// keyframe mode: the stabilization keyframe's offsets on the plant's last pose (deg; the
  /// rolls signed toward the robot's left)
  double key_ankle_pitch_deg = 0, key_ankle_roll_deg = 0, key_hip_roll_deg = 0;
  /// the kicking leg adapted by the IK to where its foot stands (the kick's pose for it moved
  /// by the foot's offset from its place in the kick, in the plant frame) from the end of the
  /// plant through the kick's double support, released over release_s once the kick lifts it
  bool retarget = true;
  double release_s = 0.3;
  /// the stabilizer also during the kick's double support, toward the kick's own CoM;
  /// released like the retarget
  bool stabilize_kick = true;
  // walking to the ball
  std::string walk_set = "normal";  ///< data/walk/NAME.json
  GoToConfig go_to;
  double nav_ball_angle_deg = 40;  ///< not behind the ball by more than this: go around it
  double nav_ball_dist_m = 0.45;   ///< m, the circle around the ball it goes around on
  double foot_hysteresis_s = 0.5;  ///< s a chosen kicking foot is kept
  /// deg: near the stand point, turned from the kick's heading by more than this, the steps
  /// shrink by this over the angle (0: off)
  double turn_slow_deg = 30;
  double near_ball_mps = 0;  ///< m/s, the most it steps within 1 m of the ball (0: no limit)
  double time_limit_s = 25;  ///< s to reach the box
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("box", s.box);
    v("start_right_m", s.start_right_m);
    v("start_forward_m", s.start_forward_m);
    v("plant_right_m", s.plant_right_m);
    v("plant_forward_m", s.plant_forward_m);
    v("plant_ccw_deg", s.plant_ccw_deg);
    v("plant_follow", s.plant_follow);
    v("torso_right_m", s.torso_right_m);
    v("torso_forward_m", s.torso_forward_m);
    v("plant", s.plant);
    v("stabilize", s.stabilize);
    v("stabilize_s", s.stabilize_s);
    v("to_kick_pose", s.to_kick_pose);
    v("to_kick_pose_s", s.to_kick_pose_s);
    v("com_forward_m", s.com_forward_m);
    v("com_left_m", s.com_left_m);
    v("key_ankle_pitch_deg", s.key_ankle_pitch_deg);
    v("key_ankle_roll_deg", s.key_ankle_roll_deg);
    v("key_hip_roll_deg", s.key_hip_roll_deg);
    v("retarget", s.retarget);
    v("release_s", s.release_s);
    v("stabilize_kick", s.stabilize_kick);
    v("walk_set", s.walk_set);
    v("go_to", s.go_to);
    v("nav_ball_angle_deg", s.nav_ball_angle_deg);
    v("nav_ball_dist_m", s.nav_ball_dist_m);
    v("foot_hysteresis_s", s.foot_hysteresis_s);
    v("turn_slow_deg", s.turn_slow_deg);
    v("near_ball_mps", s.near_ball_mps);
    v("time_limit_s", s.time_limit_s);
  }
  std::string Validate() const;
};
/// The parameters as a kick with `kicking_leg` uses them. A file's sideways values are the
/// left-footed kick's (start_right_m, plant_right_m, plant_ccw_deg, torso_right_m, com_left_m,
/// the stabilization keyframe's rolls, the box's sides and turns): for a right-footed kick
/// (the mirror the approach offers) they are reflected, as the kick itself is.
ApproachParams ForKickingLeg(const ApproachParams& p, kinematics::Side kicking_leg);

/// Reads a parameter file (every key optional; an unknown key, a wrong type or a value out
/// of range is an InputError naming the file and the field).
ApproachParams LoadApproachParams(const std::string& path);
nlohmann::json ApproachParamsToJson(const ApproachParams& p);

/// The kick's geometry the approach aims at, from its plant keyframe (its first pose) and its
/// start pose, and the walk's standing pose. Frames: the kick frame K has its origin on the
/// ground under the ball, y along the kick direction, x to its right, z up; "plant frame" is
/// the plant sole's (flat).
struct KickGeometry {
  kinematics::Side kick_leg = kinematics::Side::kLeft, plant = kinematics::Side::kRight;
  robot::JointArray<double> kick_pose{};  ///< deg, the kick's first pose
  kinematics::Pose plant_in_kick;         ///< the plant sole (flat) in K
  kinematics::Pose kick_foot_in_plant;    ///< the kicking sole (flat) in the plant frame
  kinematics::Pose torso_in_plant;        ///< the torso in the plant frame, kick pose
  Vec2 com_in_plant = Vec2::Zero();       ///< m, the kick pose's CoM, thesis frame (fwd, left)
  kinematics::Pose stand_torso_in_kick;   ///< the ideal start: the standing torso (flat) in K
  /// where to place a robot standing (the trainer's torso pose, upright, z = 0) so that it
  /// settles there: the box experiment's start (differs from the above by the settling)
  kinematics::Pose stand_place_in_kick;
  /// the first keyframe from which the kicking sole is 1 cm above its plant-pose height (the
  /// end of the kick's double support), and the kick keyframe
  int lift_keyframe = 0, kick_keyframe = 0;
};
/// InputError if the kick has no kicking_leg metadata and its legs do not tell (the foot
/// that lifts is the kicking one), or no start pose.
KickGeometry MakeKickGeometry(const skill::Skill& kick, const robot::NaoDescription& robot,
                              const robot::JointArray<double>& standing_pose);

/// Measures the kick's feet where the fixed-spot kick has them: robot 0 of `world` placed in
/// the kick's first pose at its start pose from a ball on the centre spot and settled 3 s (the
/// kick task's set-up, no noise), its soles then seen from the ball (the world's ground truth
/// of the torso, the measured angles); and a robot placed standing for the walk and settled
/// (WalkDriver), its kicking sole seen from its torso and from where it was placed. Sets
/// plant_in_kick, kick_foot_in_plant, stand_torso_in_kick and stand_place_in_kick: a robot
/// placed upright settles onto its feet and moves by centimetres, so the poses the kinematics
/// predict are not where it stands.
void CalibrateKickGeometry(sim::Simulator& world, const skill::Skill& kick, const WalkParams& walk,
                           KickGeometry* g);

/// The kick frame in the world for a ball at `ball` kicked in direction `dir_rad` (from +x,
/// counter-clockwise).
kinematics::Pose KickFrame(const Vec3& ball, double dir_rad);
/// A field pose (m, m, rad heading: the forward axis's direction) of a torso pose.
Pose2 FieldPose(const kinematics::Pose& torso_world);
/// The ideal start in the kick frame: the standing torso (or, with `placement`, where the
/// trainer places it to stand there) moved by the parameters' start offsets (`ap` as
/// ForKickingLeg gives it for g's kick).
kinematics::Pose IdealStart(const KickGeometry& g, const ApproachParams& ap, bool placement);
/// The robot at field pose `robot` against the ideal start in kick frame `kick_world` (`ap` as
/// ForKickingLeg gives it).
StartOffset OffsetFromIdeal(const Pose2& robot, const kinematics::Pose& kick_world,
                            const KickGeometry& g, const ApproachParams& ap);

/// Where an approach trial starts.
struct ApproachStart {
  /// the box experiment: placed standing at the ideal start moved by `offset`, it plants at
  /// once (no walking); otherwise placed at (x, y, heading) and walks first
  bool at_ideal = true;
  StartOffset offset;
  double x = -2, y = 0, heading_deg = 0;
  Vec3 ball = Vec3(0, 0, 0.042);  ///< the ball's place (at rest)
  Vec2 target = Vec2(15, 0);      ///< the kick's target: the kick direction is toward it
  double settle_s = 2;            ///< s standing before anything
  bool beam_noise = false;
};

/// One approach: how it ended and what it measured.
struct ApproachResult {
  bool success = false;
  /// "" or the first failure: plant_unreachable, fell, ran_into_ball, kicked_backward,
  /// approach_timeout, short_kick (below the distance asked), world_fault, invalid
  std::string failure;
  std::string detail;
  std::string phase;  ///< where it ended: walk, plant, stabilize, kick
  kinematics::Side kick_leg = kinematics::Side::kLeft;
  StartOffset planted_from;    ///< the robot against its ideal start when it began to plant
  double walk_s = 0;           ///< s walking
  double time_to_kick_s = -1;  ///< s from the start to the kick's first touch of the ball
  /// s no approach with this walk and kick can beat: the straight way to the nearest ideal
  /// start at the walk set's largest forward speed, plus the kick's own time from its first
  /// keyframe to the touch (no turning, no plant, no stabilization); -1 without a touch
  double time_floor_s = -1;
  double distance_m = 0;         ///< m, the ball's travel along the kick direction
  double angle_error_deg = 180;  ///< deg, between the ball's travel and the kick direction
  Vec3 ball_start = Vec3::Zero(), ball_final = Vec3::Zero();
  int stabilizer_refusals = 0;  ///< equations refused (their part left out)
  double max_plant_ik_error_m = 0;
  bool fault = false;
  /// the kick scored: the trial ends as the game stops (both servers put the ball back on the
  /// centre spot after a goal); a goal succeeds whatever distance the line left the ball
  bool goal = false;
};

/// The kicks an approach can choose from (the skill and its mirror for the other foot) with
/// their geometries; the caller keeps the skills alive.
struct ApproachKick {
  const skill::Skill* skill = nullptr;
  KickGeometry geometry;
};
struct ApproachKicks {
  std::vector<ApproachKick> kicks;  ///< one per kicking foot offered
};
/// The kick and, with `both_feet`, its mirror (kept in `mirror_store`), their geometries
/// measured on `world` (CalibrateKickGeometry; nullptr: from the kinematics alone).
ApproachKicks MakeApproachKicks(const skill::Skill& kick, const robot::NaoDescription& robot,
                                const WalkParams& walk, bool both_feet, skill::Skill* mirror_store,
                                sim::Simulator* world = nullptr);

/// One robot's approach and kick, cycle by cycle: walking into the box (unless it starts
/// there), the IK plant, the stabilization and the kick from its plant keyframe. Command sets
/// the robot's joint velocities for one cycle and the caller steps the world, so several
/// robots can act in one step (a game). The robot's and the ball's places come from the
/// world's ground truth. RunApproach is one trial of it.
class ApproachBehavior {
 public:
  enum class Phase { kWalk, kPlant, kStabilize, kKick, kFailed };
  /// `driver` walks the robot (the behaviour borrows it: it must outlive the behaviour);
  /// `params` as in the file (each kick gets ForKickingLeg's); the kick at `target` from the
  /// ball lying at `ball`; `walk_first` false: plant at once (the box experiment).
  ApproachBehavior(sim::Simulator& world, int robot, WalkDriver& driver, const ApproachKicks& kicks,
                   const ApproachParams& params, const WalkParams& walk, const Vec3& ball,
                   const Vec2& target, bool walk_first);
  ~ApproachBehavior();
  ApproachBehavior(const ApproachBehavior&) = delete;
  ApproachBehavior& operator=(const ApproachBehavior&) = delete;

  /// This cycle's joint velocities; the phase they belong to. kFailed: nothing was commanded
  /// (approach_timeout, plant_unreachable: failure() and detail(), failed_in() the phase).
  Phase Command();

  Phase phase() const { return phase_; }
  int kick_index() const { return chosen_; }  ///< the kick chosen (index in the kicks)
  const std::string& failure() const { return failure_; }
  const std::string& detail() const { return detail_; }
  Phase failed_in() const { return failed_in_; }
  /// the robot against its ideal start when it began to plant (valid from the plant on)
  const StartOffset& planted_from() const { return planted_from_; }
  double max_plant_ik_error_m() const { return max_plant_ik_error_m_; }
  int stabilizer_refusals() const { return refusals_; }
  /// the CoM goal of the last cycle (m, thesis frame from the plant sole)
  const Vec2& com_goal() const { return goal_now_; }
  /// in the kick: the keyframe this cycle's command belonged to, and whether the kick's
  /// keyframes are over
  int keyframe() const { return kf_; }
  bool kick_done() const;

 private:
  void BeginPlant();
  void BeginStabilize();
  void BeginKick();
  void Send(skill::Executor& e);
  Vec2 Tipping() const;
  robot::JointArray<double> Adapted(const robot::JointArray<double>& q, double weight) const;

  sim::Simulator& world_;
  int robot_;
  WalkDriver& driver_;
  const ApproachKicks& kicks_;
  const WalkParams& walk_;
  std::vector<ApproachParams> sided_;
  kinematics::Pose kick_world_;
  Vec3 ball_;
  kinematics::KinematicModel km_;
  kinematics::LegIk ik_;
  Phase phase_ = Phase::kWalk, failed_in_ = Phase::kWalk;
  std::string failure_, detail_;
  int chosen_ = 0, cycles_ = 0;
  double held_ = 1e9;
  StartOffset planted_from_;
  double max_plant_ik_error_m_ = 0;
  int refusals_ = 0;
  kinematics::Pose delta_;
  std::unique_ptr<PlantStep> step_;
  std::unique_ptr<Stabilizer> stab_;
  std::unique_ptr<skill::Executor> exec_, kexec_;
  robot::JointArray<double> targets_{}, planted_{}, base_{}, entry_{}, offsets_{}, command_{};
  Vec2 com_goal_ = Vec2::Zero(), goal_now_ = Vec2::Zero();
  bool plant_done_ = false;
  int stab_i_ = 0, stab_n_ = 0, kcycles_ = 0, lift_cycle_ = -1, kf_ = -1;
};

/// One cycle of an approach, for traces (`ksobi approach experiment --trace`): ground truth
/// of the torso and the ball, the soles placed by the measured angles under the true torso.
struct ApproachTraceRow {
  double t = 0;       ///< s since the settle ended
  std::string phase;  ///< walk, plant, stabilize, kick
  int keyframe = -1;  ///< the kick's keyframe, -1 before
  Vec3 torso = Vec3::Zero();
  double heading_deg = 0, tilt_deg = 0;
  Vec3 ball = Vec3::Zero();
  Vec3 plant_sole = Vec3::Zero(), kick_sole = Vec3::Zero();  ///< m, world
  /// m, thesis frame from the plant sole: the CoM of the measured angles, and its goal
  Vec2 com = Vec2::Zero(), com_goal = Vec2::Zero();
};
std::string ApproachTraceCsvHeader();
std::string ApproachTraceCsvRow(int trial, const ApproachTraceRow& r);
using ApproachTrace = std::function<void(const ApproachTraceRow&)>;

/// One approach trial of robot 0 of `world` (reset first): placed as `start` says, it walks
/// (unless at_ideal), plants, stabilizes and kicks; measured by ground truth until the ball
/// stops. `min_distance_m`: a kick shorter than this fails as short_kick.
ApproachResult RunApproach(sim::Simulator& world, const ApproachKicks& kicks,
                           const ApproachParams& params, const WalkParams& walk,
                           const ApproachStart& start, double min_distance_m,
                           const ApproachTrace& trace = nullptr);

}  // namespace ksobi::behavior
