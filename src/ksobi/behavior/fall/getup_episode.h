#pragma once
/// One get-up: a robot toppled onto a side (FallOver), lying still, then a controller on the
/// perceptors only (FallDetector) runs the get-up skill for the side it lies on (getup_front,
/// getup_back, getup_side mirrored for the right), and again if it is still down when the
/// skill ends, until it stands or the time is up. Ground truth only
/// measures: the robot stands when the torso is up (tilt below stand_tilt_deg) and its centre
/// above stand_height_m; a get-up succeeds when a standing stretch that lasts stand_hold_s
/// begins within `seconds` of the first get-up's start (a pass through upright is not a
/// stand). `ksobi getup evaluate`, the get-up optimization and the tests run it.

#include <cstdint>
#include <functional>
#include <string>

#include "ksobi/behavior/fall/fall.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

/// The get-up skills (data/skills/getup_front.json, getup_back.json, getup_side.json): face
/// down, on the back, on the left side; lying on the right the side skill runs mirrored.
struct GetupSkills {
  skill::Skill front, back;
  /// The skill of a lying side (kRight: the left side's skill mirrored); kStanding throws
  /// std::logic_error.
  const skill::Skill& For(FallState lying) const;
  /// Sets the skill of a side (kLeft or kRight: the left side's skill, its mirror follows).
  void Set(FallState lying, skill::Skill s);

 private:
  skill::Skill side_left_, side_right_;
};
/// Loads them from `dir` (data/skills): for robot type T each skill from dir/typeT/NAME.json
/// where that file exists (a type's own get-up), else from dir/NAME.json. Without a
/// getup_side.json the sides use the back's skill (as UT's agent treats side falls as falls
/// on the back), with a warning on stderr.
GetupSkills LoadGetupSkills(const std::string& dir, int robot_type = 0);
/// The file LoadGetupSkills reads for skill `name` (getup_front, ...) of robot type T: "" if
/// neither dir/typeT/NAME.json nor dir/NAME.json exists.
std::string GetupSkillFile(const std::string& dir, const std::string& name, int robot_type);
/// N: the contact force on the feet this cycle (the norms of every FRP sensor's force).
double FeetLoad(const sim::Perception& p);
/// The skill the controller runs for a side the detector reports (kStanding: none).
const skill::Skill* GetupSkillFor(const GetupSkills& skills, FallState lying);

/// One cycle of an episode, for traces (`ksobi getup evaluate --trace`).
struct GetupTraceRow {
  double t = 0;             ///< s since the controller started
  FallState detected{};     ///< the detector's state after the cycle
  int attempt = 0;          ///< get-up skills started so far
  int keyframe = -1;        ///< the executor's keyframe, -1 when none runs
  double torso_z = 0;       ///< m, ground truth
  double tilt_deg = 0;      ///< deg, ground truth
  double feet_n = 0;        ///< N, the force on the feet (FRP, all sensors)
  bool standing = false;    ///< the standing test of the config holds this cycle
  Vec3 acc = Vec3::Zero();  ///< m/s^2, the detector's filtered accelerometer (torso frame)
  const robot::JointArray<double>* measured = nullptr;  ///< deg
  const robot::JointArray<double>* target = nullptr;    ///< deg
};

/// The trace as CSV (`ksobi getup evaluate --trace`): the header line, then one line per row
/// of trial `trial` (measured and target angles of the base joints, deg).
std::string GetupTraceCsvHeader();
std::string GetupTraceCsvRow(int trial, const GetupTraceRow& row);

struct GetupEpisodeConfig {
  FallState from = FallState::kBack;  ///< the side to topple the robot onto
  double seconds = 5;                 ///< s from the get-up's start to be standing
  double stand_hold_s = 1;            ///< s the robot must then stay standing
  double fall_timeout = 3;            ///< s at most to fall and lie still
  double stand_tilt_deg = 30;         ///< deg: standing when the torso tilts less
  double stand_height_m = 0.30;       ///< m: and its centre is higher
  /// and the feet (FRP) carry at least this share of its weight (a robot kneeling upright
  /// lifts its torso past stand_height_m too)
  double stand_feet_share = 0.5;
  double x = -6, y = 3, heading_deg = 0;
  bool beam_noise = true;
  /// 0: the fall as FallOverPose makes it; else the seed of its variation: every joint of the
  /// fall pose moved by a uniform offset in +-pose_noise_deg (the robot lands differently)
  uint64_t noise_seed = 0;
  double pose_noise_deg = 5;                        ///< deg
  std::function<void(const GetupTraceRow&)> trace;  ///< every cycle, if set
};

struct GetupResult {
  FallState lying = FallState::kStanding;  ///< where the detector saw it lie before the get-up
  /// RunGetupEpisode: the topple left the robot fallen (a varied fall pose may stay up; such a
  /// trial measures no get-up)
  bool toppled = true;
  bool success = false;          ///< a stand of stand_hold_s began within config.seconds
  double time_to_stand_s = -1;   ///< s from the get-up's start to that stand, -1 if none
  bool standing_at_end = false;  ///< ground truth at the end of the episode
  int attempts = 0;              ///< get-up skills started
  double min_tilt_deg = 180;     ///< deg, the most upright the torso came (a search signal)
  double max_torso_z = 0;        ///< m, the highest the torso centre came
  /// m, the highest the torso centre came while the torso was up (tilt < stand_tilt_deg) on
  /// the feet (stand_feet_share), 0 if it never was: how near a failed get-up came to a stand
  /// (a search signal)
  double best_upright_z = 0;
  double longest_stand_s = 0;  ///< s, the longest stretch the standing test held
  /// the most the torso's front came to face the ground: the downward component of its
  /// forward axis, ground truth (-1 lying on the back, 0 on a side or upright, 1 face down); a
  /// search signal for a get-up that rolls onto the front
  double max_face_down = -1;
  double fall_s = 0;  ///< s the topple took
  bool fault = false;
  std::string fault_what;
};

/// Topples robot `robot` onto config.from (FallOver), then RunGetupController.
GetupResult RunGetupEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                            const GetupEpisodeConfig& config);

/// The get-up controller cycle by cycle, on the perceptors only: the skill of the side the
/// detector reports starts once the robot lies still (kStillCycles), again when it ends with
/// the robot still down, and at once in place of a running skill when the robot lies still on
/// another side (a get-up from the back that tipped it face down). Command sets one robot's
/// joint velocities and leaves the step to the caller (a game's robots share it); Observe
/// feeds the cycle's perceptors to the detector. RunGetupController is one episode of it.
class GetupBehavior {
 public:
  /// `exec` holds the targets the robot has (they persist), `detector` its history; both are
  /// borrowed. A robot already lying still (the detector says so) may start at once.
  GetupBehavior(const GetupSkills& skills, skill::Executor* exec, FallDetector* detector);
  /// This cycle's joint velocities for `robot` of `world` (a skill started when due).
  void Command(sim::Simulator& world, int robot);
  /// After the world's step: the detector sees robot's perceptors.
  void Observe(const sim::Perception& p);
  int attempts() const { return attempts_; }
  /// the side the first skill started for (kStanding before any)
  FallState first_lying() const { return first_; }
  /// a get-up skill is running
  bool running() const { return attempts_ > 0 && !exec_->done(); }
  const skill::Executor& executor() const { return *exec_; }

 private:
  const GetupSkills& skills_;
  skill::Executor* exec_;
  FallDetector* detector_;
  int still_ = 0, attempts_ = 0;
  FallState running_for_ = FallState::kStanding, first_ = FallState::kStanding;
  robot::JointArray<double> command_{};
};

/// The get-up controller and the measurement from where the robot is now (fallen or not):
/// `exec` holds the targets the robot has (they persist), `detector` its history. The skill
/// of the side the detector reports starts once the robot lies still (kStillCycles), again
/// when it ends with the robot still down, and at once in place of a running skill when the
/// robot lies still on another side (a get-up from the back that tipped it face down). Runs
/// config.seconds + config.stand_hold_s at most; stops early once a stand has lasted
/// stand_hold_s. The time counts from this call.
GetupResult RunGetupController(sim::Simulator& world, int robot, const GetupSkills& skills,
                               const GetupEpisodeConfig& config, skill::Executor* exec,
                               FallDetector* detector);

/// A standing robot pushed (issue 19: "a standing robot that is pushed recovers or gets up").
struct PushEpisodeConfig {
  Vec3 dv{0.6, 0, 0};     ///< m/s added to the torso's velocity, world frame (+x: forward at 0 deg)
  double settle_s = 1.0;  ///< s standing (the front get-up's last pose held) before the push
  /// the controller's and the measurement's settings (`from` unused); a stand must last 2 s
  /// here, longer than a push takes to topple the robot
  GetupEpisodeConfig getup = [] {
    GetupEpisodeConfig c;
    c.stand_hold_s = 2;
    return c;
  }();
};

struct PushResult {
  bool pushed = false;  ///< the world applied the push (Simulator::PushRobot)
  bool fell = false;    ///< the detector saw the robot fallen after the push
  GetupResult getup;    ///< from the push on: success = standing (again) for stand_hold_s
};

/// Places robot `robot` standing (the standing pose; the world's beam noise if
/// config.getup.beam_noise), holds it settle_s, pushes it by dv and runs RunGetupController
/// from there: a robot that stays up succeeds at once (time 0), one that falls must get up.
PushResult RunPushEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                          const PushEpisodeConfig& config);

}  // namespace ksobi::behavior
