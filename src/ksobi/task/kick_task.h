#pragma once
/// The kick episode of the thesis's optimization (section 5.2): a robot at a start pose
/// relative to the ball at the centre spot settles, the play mode switches to kick-off, the
/// skill runs, and the world is simulated until the ball has stopped. It measures where the
/// ball went and detects the failures the fitness functions punish.

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/perception.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/runner.h"
#include "ksobi/skill/skill.h"

namespace ksobi::task {

/// Why an episode failed (a fitness of -1 in the thesis).
enum class Failure {
  kNone,
  kFell,            ///< torso tilt or height beyond the thresholds, before the ball stopped
  kKickedBackward,  ///< ball x < -0.25 m at any time
  kRanIntoBall,     ///< touched the ball before the kick keyframe (or while settling)
  kMissedBall,      ///< never touched the ball (touch task)
  kTouchedTwice,    ///< touched the ball in two separate contacts (touch task)
  kWorldFault,      ///< physics blow-up (not the candidate's fault: re-evaluate)
  kInvalid,         ///< the candidate could not be built (NaN parameters, invalid skill)
};
std::string_view FailureName(Failure f);

/// Seeded noise on each trial's start (uniform in +/- the given half-widths).
struct NoiseConfig {
  double start_xy = 0.01;  ///< m, on the torso's start offset
  double start_yaw = 1.0;  ///< deg
  double ball_xy = 0.005;  ///< m, on the ball's position
};

struct KickTaskConfig {
  double settle = skill::kDefaultSettle;  ///< s standing in the start pose before the skill
  double time_limit = 15.0;               ///< s after the skill starts
  double ball_x =
      0.0;  ///< m, x of the ball's spot (0: the centre spot); distances are measured from it
  double target_x = 15.0;  ///< m, the target point (the opponent goal centre)
  double target_y = 0.0;
  double fall_tilt_deg = sim::kFallTiltDeg;    ///< torso tilt that counts as fallen
  double fall_height = sim::kFallTorsoHeight;  ///< m, torso centre height that counts as fallen
  double backward_x = -0.25;     ///< m: a ball this far along the target direction (negative:
                                 ///< behind its start) is kicked backward
  double still_distance = 0.01;  ///< m: the ball has stopped when it moves less than this ...
  double still_time = 0.5;       ///< ... in this many seconds
  double air_height = 0.5;       ///< m, ball centre height for the air distance
  double after_skill =
      1.0;  ///< s simulated at least after the skill ends (a late fall still counts)
  bool stop_on_failure =
      true;  ///< end the episode at the first failure (faster; the result is -1 anyway)
  bool require_touch = false;  ///< a never-touched ball is a failure (touch task)
  bool single_touch = false;   ///< a second separate contact is a failure (touch task)
  bool slot_executor = false;  ///< run the skill with the FC Portugal slot executor
  NoiseConfig noise;
  std::string Validate() const;
  /// The executor the skill runs on (slot_executor).
  skill::ExecutorKind executor() const { return skill::ExecutorKindOf(slot_executor); }
  void set_executor(skill::ExecutorKind kind) {
    slot_executor = kind == skill::ExecutorKind::kSlot;
  }
};

/// Torso offset from the ball: x (m, along +x, the kick direction), y (m), yaw (deg, 0 = facing
/// +x).
struct StartPose {
  double dx = -0.2, dy = 0.0, yaw = 0.0;
};
/// From the skill's metadata "start_pose", else the default; throws InputError if malformed.
StartPose SkillStartPose(const skill::Skill& s);
/// `start` with one trial's noise: dx, dy, then yaw, each plus a uniform draw from `rng` in
/// +/- its half-width.
StartPose WithNoise(const StartPose& start, const NoiseConfig& noise, Rng& rng);
/// The skill's kick keyframe (metadata "kick_keyframe"), -1 without one.
int KickKeyframeOf(const skill::Skill& s);

struct KickResult {
  Failure failure = Failure::kNone;
  std::string detail;  ///< human-readable detail of the failure
  double spot_x = 0;   ///< x of the ball's spot before the noise (KickTaskConfig::ball_x)
  Vec3 ball_start = Vec3::Zero();
  Vec3 ball_final = Vec3::Zero();
  double angle_offset_deg = 0;  ///< between the kick direction and the target direction
  double air_distance = 0;      ///< m travelled along x before first descending below air_height
  double max_height = 0;        ///< m, highest ball centre minus its radius
  bool goal_path =
      false;  ///< the ball's path crosses the goal line between the posts (from the centre)
  bool touched = false;
  int touches = 0;               ///< separate contacts
  double first_touch_time = -1;  ///< s after the skill started
  int first_touch_keyframe = -1;
  /// the game stopped (sim::IsStopOfPlay: a goal, the ball out) and the trial ended there, the
  /// ball measured where play stopped (both servers then place it anew); `goal`: it scored,
  /// for the side that attacks the target (the left team toward +x)
  bool play_stopped = false;
  bool goal = false;
  double duration = 0;           ///< s simulated after the skill started
  StartPose start;               ///< the start pose actually used (noise included)
  std::vector<Vec3> trajectory;  ///< ball centre each cycle from the skill's start

  /// Final ball x measured from the ball's spot: the fitness's "final ball x".
  double distance() const { return ball_final.x() - spot_x; }
};

/// Air distance of a trajectory: the x where the ball first descends below `height` after
/// having been above it, minus the start x; 0 if it never rose above `height`.
double AirDistance(const std::vector<Vec3>& trajectory, double height);
/// True if the path from `start` crosses the line x = goal_x inside |y| < half_width (and
/// below the crossbar); a ball that stops short is extrapolated along its start-to-final line.
bool CrossesGoal(const std::vector<Vec3>& trajectory, const Vec3& start, const Vec3& final_pos,
                 double goal_x, double half_width, double height);

/// The failures and measurements of one kick trial, cycle by cycle, written into its result:
/// the kick task's, and the approach's once its kick has started (behavior/approach).
class KickJudge {
 public:
  KickJudge(const KickTaskConfig& c, const skill::Skill& s, const Vec3& ball, bool record,
            KickResult* r)
      : c_(c),
        r_(*r),
        ball_(ball),
        record_(record),
        num_keyframes_(static_cast<int>(s.keyframes.size())),
        kick_keyframe_(KickKeyframeOf(s)),
        still_cycles_(std::max(1, sim::CyclesIn(c.still_time))),
        after_cycles_(sim::CyclesIn(c.after_skill)),
        recent_(still_cycles_ + 1, ball) {
    // "backward" is measured along the direction from the ball's start to the target
    const Eigen::Vector2d d(c.target_x - ball.x(), c.target_y - ball.y());
    toward_target_ = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0);
    if (record) r_.trajectory.reserve(sim::CyclesIn(c.time_limit) + 1);
  }

  /// The first failure counts.
  void Fail(Failure f, const std::string& why) {
    if (r_.failure == Failure::kNone) {
      r_.failure = f;
      r_.detail = why;
    }
  }

  /// After a settle cycle; false ends the trial.
  bool Settling(const sim::Simulator& w) {
    if (w.fault().active) {
      Fail(Failure::kWorldFault, w.fault().what);
      return false;
    }
    const sim::Perception& p = w.perception(0);
    if (p.touching_ball) Fail(Failure::kRanIntoBall, "touched the ball while settling");
    if (Fallen(p)) Fail(Failure::kFell, "fell while settling");
    return r_.failure == Failure::kNone || !c_.stop_on_failure;
  }

  /// After skill cycle `cycle` (from 0), in which `keyframe` was active; true ends the trial.
  bool Observe(const sim::Perception& p, int cycle, int keyframe, bool skill_over) {
    if (record_) r_.trajectory.push_back(p.ball_pos);
    recent_[cycle % recent_.size()] = p.ball_pos;
    r_.max_height = std::max(r_.max_height, p.ball_pos.z() - sim::kBallRadius);
    if (p.touching_ball && !prev_touch_) Touch(cycle, keyframe);
    prev_touch_ = p.touching_ball;
    if ((p.ball_pos - ball_).head<2>().dot(toward_target_) < c_.backward_x)
      Fail(Failure::kKickedBackward,
           "ball " + std::to_string(-c_.backward_x) + " m behind its start (away from the target)");
    if (Fallen(p))
      Fail(Failure::kFell,
           "fell " + std::to_string((cycle + 1) * sim::kCycle) + " s after the start");
    if (r_.failure != Failure::kNone && c_.stop_on_failure) return true;
    if (sim::IsStopOfPlay(p.play_mode)) {
      r_.play_stopped = true;
      r_.goal =
          p.play_mode == (c_.target_x >= 0 ? sim::PlayMode::kGoalLeft : sim::PlayMode::kGoalRight);
      return true;
    }
    // the ball has stopped: moved less than still_distance over still_time, skill over
    if (skill_over && skill_end_ < 0) skill_end_ = cycle;
    return skill_over && cycle >= still_cycles_ && cycle - skill_end_ >= after_cycles_ &&
           (p.ball_pos - recent_[(cycle + 1) % recent_.size()]).norm() < c_.still_distance;
  }

  /// The measurements after `cycles` skill cycles, the ball at `ball_final`.
  void Finish(const Vec3& ball_final, int cycles) {
    r_.duration = cycles * sim::kCycle;
    r_.ball_final = ball_final;
    if (c_.require_touch && !r_.touched) Fail(Failure::kMissedBall, "never touched the ball");
    const Vec3 d = r_.ball_final - r_.ball_start;
    const Vec3 target(c_.target_x - r_.ball_start.x(), c_.target_y - r_.ball_start.y(), 0);
    if (d.head<2>().norm() < 1e-6) {
      r_.angle_offset_deg = 180.0;
    } else {
      const double a = std::atan2(d.y(), d.x()) - std::atan2(target.y(), target.x());
      r_.angle_offset_deg = std::abs(WrapDeg(RadToDeg(a)));
    }
    std::vector<Vec3> path;
    if (!r_.trajectory.empty()) {
      path.reserve(r_.trajectory.size() + 1);
      path.push_back(r_.ball_start);
      path.insert(path.end(), r_.trajectory.begin(), r_.trajectory.end());
      r_.air_distance = AirDistance(path, c_.air_height);
    }
    r_.goal_path = CrossesGoal(path, r_.ball_start, r_.ball_final, c_.target_x, sim::kGoalWidth / 2,
                               sim::kGoalHeight);
  }

 private:
  bool Fallen(const sim::Perception& p) const {
    return sim::Fallen(p, c_.fall_tilt_deg, c_.fall_height);
  }

  // a fresh contact in skill cycle `cycle`
  void Touch(int cycle, int keyframe) {
    ++r_.touches;
    if (!r_.touched) {
      r_.touched = true;
      r_.first_touch_time = (cycle + 1) * sim::kCycle;
      r_.first_touch_keyframe = keyframe < 0 ? num_keyframes_ : keyframe;
      if (kick_keyframe_ >= 0 && r_.first_touch_keyframe < kick_keyframe_) {
        Fail(Failure::kRanIntoBall,
             "touched the ball in keyframe " + std::to_string(r_.first_touch_keyframe) +
                 ", before the kick keyframe " + std::to_string(kick_keyframe_));
      }
    }
    if (c_.single_touch && r_.touches > 1)
      Fail(Failure::kTouchedTwice, "touched the ball a second time");
  }

  const KickTaskConfig& c_;
  KickResult& r_;
  Vec3 ball_;
  bool record_;
  int num_keyframes_, kick_keyframe_, still_cycles_, after_cycles_;
  std::vector<Vec3> recent_;  // ring of the last ball positions
  Eigen::Vector2d toward_target_;
  bool prev_touch_ = false;
  int skill_end_ = -1;  // cycle at which the skill was over
};

/// One kick task: immutable configuration; RunTrial uses the caller's world (one per thread).
class KickTask {
 public:
  explicit KickTask(KickTaskConfig config) : config_(std::move(config)) {}
  const KickTaskConfig& config() const { return config_; }

  /// Runs one trial of `s` for robot 0 of `world` (reset first). The noise of the trial is
  /// drawn from `seed`; the same seed gives the same result.
  KickResult RunTrial(sim::Simulator& world, const skill::Skill& s, const StartPose& start,
                      uint64_t seed, bool record_trajectory = true) const;

 private:
  KickTaskConfig config_;
};

/// Seed of trial `trial` of an evaluation seeded with `seed`.
uint64_t TrialSeed(uint64_t seed, int trial);

}  // namespace ksobi::task
