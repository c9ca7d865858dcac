#pragma once
/// The two-agent kick-off of the thesis (sections 5.5-5.6): a toucher and a kicker of team
/// Left stand at their start poses beside the ball at the centre spot, optionally with an
/// opponent formation of team Right, the play mode switches to KickOff_Left, the toucher's
/// skill starts at once and the kicker's after a delay. The referee's kick-off rules are in
/// force with two agents as well: the kicker may score only after the toucher touched the
/// ball, and the toucher's second touch before anyone else's is a foul. It measures where
/// the ball went, whether and when a (legal) goal was scored, and the failures the kickoff
/// fitness punishes.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/runner.h"
#include "ksobi/skill/skill.h"
#include "ksobi/task/evaluate.h"
#include "ksobi/task/formation.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::task {

/// World robot indices of the kickoff scene (opponents follow from kFirstOpponent).
inline constexpr int kToucher = 0;
inline constexpr int kKicker = 1;
inline constexpr int kFirstOpponent = 2;

/// Why a kickoff trial failed (a kickoff fitness of -1).
enum class KickoffFailure {
  kNone,
  kFell,            ///< toucher or kicker: torso tilt or height beyond the thresholds
  kRanIntoBall,     ///< a touch while settling, or the kicker's before its kick keyframe
  kWrongOrder,      ///< the kicker touched the ball before the toucher
  kTouchedTwice,    ///< the toucher touched again before the kicker (the taker's double touch)
  kToucherMissed,   ///< the toucher never touched the ball
  kKickerMissed,    ///< the kicker never touched the ball
  kKickedBackward,  ///< ball x below backward_x
  /// toucher or kicker with its torso at x >= 0 in BeforeKickOff: the server pushes a player
  /// out of the opponent half then (domain notes 7.3), so that kick-off could not be played
  kOpponentHalf,
  kWorldFault,  ///< physics blow-up: not the candidate's fault, evaluate again
  kInvalid,     ///< a skill does not validate; nothing simulated
};
std::string_view KickoffFailureName(KickoffFailure f);

/// Metadata key of the kicker's start delay after the kick-off (s) in a kicker skill file.
inline constexpr const char* kMetaKickoffDelay = "kickoff_delay";

/// The kicker's delay from its skill's metadata (0 if absent or malformed).
double SkillKickoffDelay(const skill::Skill& kicker);

struct KickoffTaskConfig {
  /// s standing at the start poses before the kick-off (or before an early start)
  double settle = skill::kDefaultSettle;
  double time_limit = 20.0;                    ///< s after the kick-off
  double fall_tilt_deg = sim::kFallTiltDeg;    ///< torso tilt that counts as fallen
  double fall_height = sim::kFallTorsoHeight;  ///< m, torso centre height that counts as fallen
  double backward_x = -0.25;                   ///< m, ball x that counts as a backward kick
  double still_distance = 0.01;  ///< m: the ball has stopped when it moves less than this ...
  double still_time = 0.5;       ///< ... in this many seconds
  double air_height = 0.5;       ///< m, ball centre height for the air distance
  double after_skills = 1.0;     ///< s simulated at least after both skills ended
  double goal_margin = 0.2;      ///< s simulated after a goal or a stop of play
  bool stop_on_failure = true;   ///< end at the first failure (the fitness is -1 anyway)
  /// m: in_opponent_half already at torso x >= -halfway_margin (0: the server's line). An
  /// optimization can keep its players this far behind the line, so that the start noise
  /// and the settling do not carry them over it.
  double halfway_margin = 0.0;
  /// false: the 2014 rule of the thesis (the second player's touch legalizes a goal);
  /// true: the current server's (a goal needs an opponent's touch or a touch outside the
  /// centre circle, so a toucher + kicker kick-off at the centre spot cannot score).
  bool server_rule = false;
  /// m: the toucher's touch counts only if the ball has moved at least this far from its
  /// start when the kicker first touches it (else toucher_missed). 0: any touch counts. A
  /// graze of a few millimetres embedded is not seen on rcssserver3d (docs/calibration.md);
  /// an optimization can ask for a firmer touch.
  double toucher_min_move = 0.0;
  double keeper_step = 0.05;  ///< m the tracking goalkeeper is moved per placement
  int keeper_period = 5;  ///< cycles between two goalkeeper placements (0.05 m / 0.1 s = 0.5 m/s)
  NoiseConfig noise;      ///< per robot start noise and ball noise
  std::string Validate() const;
};

/// The kickoff fitness (thesis section 5.5): -1 for any failure, wrong touch order or a
/// missed ball, else base + final ball x + weight * air distance (+ goal_bonus -
/// goal_time_weight * time from the first touch to the goal, for a legal goal).
struct KickoffFitnessConfig {
  double base = 100.0;
  double air_weight = 2.0;
  double failure_value = -1.0;
  /// added for a legal goal (0: the thesis's formula, where a ball that goes out over the
  /// goal line beside the goal scores about the same as a goal)
  double goal_bonus = 0.0;
  /// for a legal goal, subtracted per second from the first touch to the goal (0: the
  /// thesis's formula; > 0 rewards the quick kick-off the thesis reports, <= 3 s)
  double goal_time_weight = 0.0;
};

/// The two players of a kickoff candidate (skills kept by reference).
struct KickoffPlayers {
  const skill::Skill* toucher = nullptr;
  StartPose toucher_start;  ///< relative to the ball, as the kick task's start pose
  const skill::Skill* kicker = nullptr;
  StartPose kicker_start;
  /// s after the kick-off at which the kicker's skill starts; negative: that long before the
  /// kick-off, during BeforeKickOff (after the settle), so its approach steps are done when
  /// play starts (the ball is held at the centre until then; touching it is ran_into_ball)
  double kicker_delay = 0.0;
  /// The same for the toucher (0: it starts at the kick-off).
  double toucher_delay = 0.0;
};

struct KickoffResult {
  KickoffFailure failure = KickoffFailure::kNone;
  int failed_robot = -1;  ///< kToucher or kKicker (-1: none or not a robot's fault)
  std::string detail;
  Vec3 ball_start = Vec3::Zero();
  Vec3 ball_final = Vec3::Zero();  ///< at rest, or where it was when play stopped
  double air_distance = 0;         ///< m, as the kick task's
  double max_height = 0;           ///< m above the ground
  bool goal = false;               ///< a legal goal of team Left (Goal_Left)
  bool goal_disallowed = false;    ///< the ball went in but the rules gave a goal kick
  double time_to_goal = -1;        ///< s from the kick-off to the goal, -1 without one
  double time_touch_to_goal = -1;  ///< s from the first touch to the goal
  int first_touch_robot = -1;      ///< world robot index
  double toucher_touch_time = -1;  ///< s after the kick-off, first contact
  double kicker_touch_time = -1;
  int toucher_touches = 0;  ///< separate contacts before the kicker's first
  bool opponent_touched = false;
  std::string end;               ///< why the trial ended ("goal", "ball_stopped", "out", ...)
  double duration = 0;           ///< s simulated after the kick-off
  std::vector<Vec3> trajectory;  ///< ball centre each cycle from the kick-off (if recorded)
};

double KickoffFitness(const KickoffFitnessConfig& config, const KickoffResult& r);

/// The robots a kickoff scene needs: toucher and kicker (team Left, type `type`) and one
/// Right robot per formation robot.
std::vector<sim::RobotSpec> KickoffRobots(const Formation* formation, int type = 0);

/// What the judge sees of one agent cycle after the kick-off.
struct KickoffCycle {
  bool touch[2] = {false, false};  ///< toucher / kicker in contact with the ball this cycle
  bool opponent_touch = false;     ///< any opponent in contact
  bool fallen[2] = {false, false};
  int kicker_keyframe = -1;  ///< the kicker's active keyframe before this cycle (-1: none)
  bool skills_done = false;  ///< both skills have ended
  Vec3 ball = Vec3::Zero();  ///< ball centre after this cycle
  sim::PlayMode mode = sim::PlayMode::kPlayOn;  ///< play mode after this cycle
};

/// The kickoff's rules and measurements as pure logic, one cycle at a time (RunTrial feeds
/// it from the world; tests feed it scripted cycles).
class KickoffJudge {
 public:
  /// `kick_keyframe`: the kicker's kick keyframe (-1: no early-touch check).
  KickoffJudge(const KickoffTaskConfig& config, int kick_keyframe, const Vec3& ball_start);
  /// One cycle; returns true when the trial is over.
  bool Observe(const KickoffCycle& c);
  /// A world fault ends the trial (not the candidate's fault).
  void Fault(const std::string& what);
  /// The result after the last cycle (missed balls, air distance); call once.
  KickoffResult Finish(bool keep_trajectory);
  const KickoffResult& result() const { return r_; }

 private:
  void Fail(KickoffFailure f, int robot, const std::string& why);

  const KickoffTaskConfig& c_;
  int kick_keyframe_;
  KickoffResult r_;
  std::vector<Vec3> path_, recent_;
  bool prev_touch_[2] = {false, false};
  int cycles_ = 0, skills_end_ = -1, stop_cycle_ = -1, still_cycles_ = 1, after_cycles_ = 0,
      margin_cycles_ = 0;
  double first_touch_time_ = -1;
  Vec3 prev_ball_ = Vec3::Zero();
  bool over_ = false;
};

/// A scene of KickoffRobots(formation, type) with the default physics.
sim::SceneConfig KickoffScene(const Formation* formation, int type = 0);

/// Puts the opponents of `formation` (world robots kFirstOpponent..) at their spots in the
/// standing pose, whose joint targets are written to `poses[i]` (i = formation robot) if
/// given, so their motors can hold it.
void PlaceFormation(sim::Simulator& w, const Formation& formation,
                    std::vector<robot::JointArray<double>>* poses = nullptr);

/// One kickoff task: immutable configuration; RunTrial uses the caller's world, whose robots
/// must be KickoffRobots(formation) (one world per thread).
class KickoffTask {
 public:
  explicit KickoffTask(KickoffTaskConfig config) : config_(std::move(config)) {}
  const KickoffTaskConfig& config() const { return config_; }

  /// Runs one trial (the world is reset first); its noise is drawn from `seed`. The referee
  /// of `world` gets the two-agent kick-off rules (RefereeConfig::kickoff_rules_min_agents 2).
  KickoffResult RunTrial(sim::Simulator& world, const KickoffPlayers& players,
                         const Formation* formation, uint64_t seed,
                         bool record_trajectory = false) const;

 private:
  KickoffTaskConfig config_;
};

struct KickoffTrial {
  uint64_t seed = 0;
  double fitness = 0;
  KickoffResult result;
};

/// Means and rates over the trials of one kickoff evaluation.
struct KickoffEvaluation {
  double fitness = 0;  ///< mean kickoff fitness
  int trials = 0;
  int failures = 0;  ///< trials with a failure
  int goals = 0;     ///< legal goals
  int goals_disallowed = 0;
  double goal_rate = 0;                ///< goals / trials
  double mean_time_to_goal = 0;        ///< s, over the goals (NaN without goals)
  double mean_time_touch_to_goal = 0;  ///< s, over the goals (NaN without goals)
  double mean_ball_x = 0,
         sd_ball_x = 0;          ///< m, final ball x over the trials without failure (NaN if none)
  double mean_air_distance = 0;  ///< m, over the trials without failure (NaN if none)
  std::map<std::string, int> failure_counts;  ///< by KickoffFailureName
  uint64_t seed = 0;
  std::vector<KickoffTrial> per_trial;  ///< in trial order
};

/// Runs trials 0..K-1 (trial i seeded with TrialSeed(seed, i)) on `threads` workers, each
/// with its own world from `make_world` (whose robots must be KickoffRobots(formation)).
/// Results do not depend on the number of threads.
KickoffEvaluation EvaluateKickoff(const WorldFactory& make_world, const KickoffTask& task,
                                  const KickoffFitnessConfig& fitness,
                                  const KickoffPlayers& players, const Formation* formation,
                                  int trials, uint64_t seed, int threads = 1,
                                  bool keep_trajectories = false);

}  // namespace ksobi::task
