#include "ksobi/task/kickoff_task.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>

#include "ksobi/common/check.h"
#include "ksobi/common/format.h"
#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/trials.h"
#include "ksobi/skill/episode.h"

namespace ksobi::task {
namespace {

const char* RobotName(int r) { return r == kToucher ? "toucher" : "kicker"; }

}  // namespace

std::string_view KickoffFailureName(KickoffFailure f) {
  switch (f) {
    case KickoffFailure::kNone:
      return "none";
    case KickoffFailure::kFell:
      return "fell";
    case KickoffFailure::kRanIntoBall:
      return "ran_into_ball";
    case KickoffFailure::kWrongOrder:
      return "wrong_touch_order";
    case KickoffFailure::kTouchedTwice:
      return "touched_twice";
    case KickoffFailure::kToucherMissed:
      return "toucher_missed";
    case KickoffFailure::kKickerMissed:
      return "kicker_missed";
    case KickoffFailure::kKickedBackward:
      return "kicked_backward";
    case KickoffFailure::kOpponentHalf:
      return "in_opponent_half";
    case KickoffFailure::kWorldFault:
      return "world_fault";
    case KickoffFailure::kInvalid:
      return "invalid_candidate";
  }
  return "unknown";
}

std::string KickoffTaskConfig::Validate() const {
  if (!(settle >= 0)) return "settle must be >= 0 s";
  if (!(halfway_margin >= 0)) return "halfway_margin must be >= 0 m";
  if (!(toucher_min_move >= 0) || toucher_min_move > 1.0)
    return "toucher_min_move must be within 0 .. 1 m";
  if (!(time_limit > 0)) return "time_limit must be > 0 s";
  if (!(fall_tilt_deg > 0 && fall_tilt_deg <= 180)) return "fall_tilt_deg must be in (0, 180]";
  if (!(after_skills >= 0) || !(goal_margin >= 0))
    return "after_skills and goal_margin must be >= 0 s";
  if (!(still_time > 0) || !(still_distance > 0))
    return "still_time and still_distance must be > 0";
  if (!(keeper_step > 0) || keeper_period < 1)
    return "keeper_step must be > 0 m and keeper_period >= 1 cycle";
  if (!(noise.start_xy >= 0 && noise.start_yaw >= 0 && noise.ball_xy >= 0))
    return "noise half-widths must be >= 0";
  return "";
}

double KickoffFitness(const KickoffFitnessConfig& c, const KickoffResult& r) {
  if (r.failure != KickoffFailure::kNone) return c.failure_value;
  const double goal = r.goal ? c.goal_bonus - c.goal_time_weight * r.time_touch_to_goal : 0.0;
  return c.base + r.ball_final.x() + c.air_weight * r.air_distance + goal;
}

std::vector<sim::RobotSpec> KickoffRobots(const Formation* formation, int type) {
  std::vector<sim::RobotSpec> robots = {{type, sim::Team::kLeft, 1}, {type, sim::Team::kLeft, 2}};
  if (formation) {
    for (size_t i = 0; i < formation->robots.size(); ++i) {
      robots.push_back(
          {type, sim::Team::kRight, formation->robots[i].goalkeeper ? 1 : static_cast<int>(i) + 2});
    }
  }
  return robots;
}

void PlaceFormation(sim::Simulator& w, const Formation& formation,
                    std::vector<robot::JointArray<double>>* poses) {
  if (poses) poses->clear();
  for (size_t i = 0; i < formation.robots.size(); ++i) {
    const FormationRobot& fr = formation.robots[i];
    const int id = kFirstOpponent + static_cast<int>(i);
    const robot::JointArray<double> pose = w.description(id).StandingPose();
    w.SetJointAngles(id, pose);
    w.PlaceRobot(id, fr.x, fr.y, fr.yaw);
    if (poses) poses->push_back(pose);
  }
}

sim::SceneConfig KickoffScene(const Formation* formation, int type) {
  sim::SceneConfig scene;
  scene.robots = KickoffRobots(formation, type);
  return scene;
}

namespace {

// the kick-off rules with two agents too, and the chosen goal rule
void SetKickoffRules(sim::Simulator& w, bool server_rule) {
  sim::RefereeConfig rc = w.referee().config();
  rc.enforce_kickoff_rules = true;
  rc.kickoff_rules_min_agents = 2;
  rc.second_touch_allows_goal = !server_rule;
  w.SetRefereeConfig(rc);
}

// the first failure counts
void Fail(KickoffResult* r, KickoffFailure f, int robot, const std::string& why) {
  if (r->failure == KickoffFailure::kNone) {
    r->failure = f;
    r->failed_robot = robot;
    r->detail = why;
  }
}

// false, with the result naming the player, if a skill does not validate for its robot
bool PlayersValid(const sim::Simulator& w, const KickoffPlayers& players, KickoffResult* r) {
  const skill::Skill* skills[2] = {players.toucher, players.kicker};
  for (int k = 0; k < 2; ++k) {
    if (const std::string e = skill::Validate(*skills[k], w.description(k)); !e.empty()) {
      Fail(r, KickoffFailure::kInvalid, k, std::string(RobotName(k)) + ": " + e);
      return false;
    }
  }
  return true;
}

// one kickoff trial's robots in one timeline: everybody holds for the settle in
// BeforeKickOff, then a player with a negative delay starts that long before the kick-off;
// the others start at the kick-off plus their delay
class KickoffRun {
 public:
  KickoffRun(sim::Simulator& w, const KickoffTaskConfig& c, const KickoffPlayers& players,
             const Formation* formation)
      : w_(w), c_(c), formation_(formation) {
    const skill::Skill* skills[2] = {players.toucher, players.kicker};
    const int n = w.num_robots();
    episodes_.reserve(n);
    for (int i = 0; i < n; ++i)
      episodes_.emplace_back(w, i, w.description(i), i < 2 ? skills[i] : nullptr);
    settle_cycles_ = sim::CyclesIn(c.settle);
    const double lead = std::max({0.0, -players.kicker_delay, -players.toucher_delay});
    kickoff_cycle_ = settle_cycles_ + sim::CyclesIn(lead);
    start_cycle_[kToucher] = kickoff_cycle_ + sim::CyclesIn(players.toucher_delay);
    start_cycle_[kKicker] = kickoff_cycle_ + sim::CyclesIn(players.kicker_delay);
  }

  // everybody in place, holding its first pose; the ball at `ball`, BeforeKickOff
  void Place(const StartPose start[2], const Vec3& ball) {
    for (int k = 0; k < 2; ++k) {
      episodes_[k].Place(ball.x() + start[k].dx, ball.y() + start[k].dy, start[k].yaw);
      prev_x_[k] = ball.x() + start[k].dx;
    }
    if (formation_ && !formation_->robots.empty()) {
      std::vector<robot::JointArray<double>> poses;
      PlaceFormation(w_, *formation_, &poses);
      for (size_t i = 0; i < poses.size(); ++i) {
        episodes_[kFirstOpponent + i].Hold(poses[i]);
        if (formation_->robots[i].goalkeeper && formation_->keeper_tracks_ball)
          keeper_ = kFirstOpponent + static_cast<int>(i);
      }
    }
    w_.PlaceBall(ball);
    w_.SetPlayMode(sim::PlayMode::kBeforeKickOff);
  }

  // the cycles before the kick-off; false if they ended the trial (a failure in `r`)
  bool BeforeKickOff(KickoffResult* r) {
    for (int i = 0; i < kickoff_cycle_; ++i) {
      Cycle(i);
      if (w_.fault().active) {
        Fail(r, KickoffFailure::kWorldFault, -1, w_.fault().what);
        return false;
      }
      JudgeBeforeKickOff(i < settle_cycles_ ? " while settling" : " before the kick-off", r);
      if (r->failure != KickoffFailure::kNone && c_.stop_on_failure) return false;
    }
    return true;
  }

  // the cycles after the kick-off, judged by `judge`, until it or the time limit ends them
  void Play(KickoffJudge* judge) {
    const int n = static_cast<int>(episodes_.size());
    for (int cycles = 0, max_cycles = sim::CyclesIn(c_.time_limit); cycles < max_cycles; ++cycles) {
      KickoffCycle obs;
      Cycle(kickoff_cycle_ + cycles, &obs, cycles);
      if (w_.fault().active) {
        judge->Fault(w_.fault().what);
        break;
      }
      for (int k = 0; k < 2; ++k) {
        obs.touch[k] = w_.perception(k).touching_ball;
        obs.fallen[k] = Fallen(w_.perception(k));
      }
      for (int i = kFirstOpponent; i < n; ++i) obs.opponent_touch |= w_.perception(i).touching_ball;
      obs.skills_done = episodes_[kToucher].done() && episodes_[kKicker].done();
      obs.ball = w_.perception(kToucher).ball_pos;
      obs.mode = w_.referee().play_mode();
      if (judge->Observe(obs)) break;
    }
  }

 private:
  bool Fallen(const sim::Perception& p) const {
    return sim::Fallen(p, c_.fall_tilt_deg, c_.fall_height);
  }

  // timeline cycle `t`: the skills due start, everybody is driven (and after the kick-off,
  // in its cycle `play`, the goalkeeper moved), the world steps
  void Cycle(int t, KickoffCycle* obs = nullptr, int play = -1) {
    for (int k = 0; k < 2; ++k) {
      if (!episodes_[k].started() && t >= start_cycle_[k]) episodes_[k].Start();
    }
    if (obs) obs->kicker_keyframe = episodes_[kKicker].keyframe();
    for (skill::SkillEpisode& e : episodes_) e.Drive();
    if (play >= 0) MoveKeeper(play);
    w_.Step();
  }

  // the scripted goalkeeper: stepped along its goal line toward the ball's y
  void MoveKeeper(int cycle) {
    if (keeper_ < 0 || cycle % c_.keeper_period != 0 || Fallen(w_.perception(keeper_))) return;
    const sim::Perception& kp = w_.perception(keeper_);
    const double limit = sim::kGoalWidth / 2 - 0.1;
    const double target = std::clamp(kp.ball_pos.y(), -limit, limit);
    const double dy = target - kp.torso_pos.y();
    if (std::abs(dy) > 0.5 * c_.keeper_step) {
      const FormationRobot& fr = formation_->robots[keeper_ - kFirstOpponent];
      w_.PlaceRobot(keeper_, fr.x,
                    kp.torso_pos.y() + std::clamp(dy, -c_.keeper_step, c_.keeper_step), fr.yaw);
    }
  }

  // the players' failures in BeforeKickOff (`when` says whether settling or early)
  void JudgeBeforeKickOff(const char* when, KickoffResult* r) {
    for (int k = 0; k < 2; ++k) {
      const sim::Perception& p = w_.perception(k);
      if (p.touching_ball)
        Fail(r, KickoffFailure::kRanIntoBall, k,
             std::string(RobotName(k)) + " touched the ball" + when);
      if (Fallen(p)) Fail(r, KickoffFailure::kFell, k, std::string(RobotName(k)) + " fell" + when);
      // the server's BeforeKickOff rule: a Left player at x >= 0 is pushed back 2.5 m
      // (both worlds' referees push it in the cycle it crosses: seen as a jump back)
      const double x = p.torso_pos.x();
      if (x >= -c_.halfway_margin) {
        Fail(r, KickoffFailure::kOpponentHalf, k,
             std::string(RobotName(k)) + " in the opponent half" + when + " (torso x " +
                 ShortestDouble(x) + " m): the server would push it 2.5 m back");
      } else if (prev_x_[k] - x > 1.0) {
        Fail(r, KickoffFailure::kOpponentHalf, k,
             std::string(RobotName(k)) + " in the opponent half" + when +
                 ": pushed back by the referee (torso x " + ShortestDouble(prev_x_[k]) + " -> " +
                 ShortestDouble(x) + " m)");
      }
      prev_x_[k] = x;
    }
  }

  sim::Simulator& w_;
  const KickoffTaskConfig& c_;
  const Formation* formation_;
  std::vector<skill::SkillEpisode> episodes_;  // toucher, kicker, then the opponents
  int keeper_ = -1;                            // the tracking goalkeeper's robot, -1: none
  int settle_cycles_ = 0, kickoff_cycle_ = 0;
  int start_cycle_[2] = {0, 0};
  double prev_x_[2] = {0, 0};  // the toucher's and kicker's torso x a cycle before
};

}  // namespace

double SkillKickoffDelay(const skill::Skill& kicker) {
  auto it = kicker.metadata.find(kMetaKickoffDelay);
  if (it == kicker.metadata.end()) return 0.0;
  char* end = nullptr;
  const double d = std::strtod(it->second.c_str(), &end);
  return end != it->second.c_str() && std::isfinite(d) && d >= -60 && d <= 60 ? d : 0.0;
}

KickoffResult KickoffTask::RunTrial(sim::Simulator& w, const KickoffPlayers& players,
                                    const Formation* formation, uint64_t seed,
                                    bool record_trajectory) const {
  const KickoffTaskConfig& c = config_;
  KickoffResult r;
  const int opponents = formation ? static_cast<int>(formation->robots.size()) : 0;
  KSOBI_CHECK(players.toucher != nullptr && players.kicker != nullptr);
  KSOBI_CHECK(w.num_robots() == kFirstOpponent + opponents);
  SetKickoffRules(w, c.server_rule);
  w.Reset();
  if (!PlayersValid(w, players, &r)) return r;
  // this trial's noise
  Rng rng(seed);
  StartPose start[2] = {players.toucher_start, players.kicker_start};
  for (StartPose& s : start) s = WithNoise(s, c.noise, rng);
  const Vec3 ball(rng.Uniform(-1, 1) * c.noise.ball_xy, rng.Uniform(-1, 1) * c.noise.ball_xy,
                  sim::kBallRadius);
  r.ball_start = ball;

  KickoffRun run(w, c, players, formation);
  run.Place(start, ball);
  if (!run.BeforeKickOff(&r)) return r;
  w.KickOff(sim::Team::kLeft);
  KickoffJudge judge(c, KickKeyframeOf(*players.kicker), ball);
  run.Play(&judge);
  return judge.Finish(record_trajectory);
}

KickoffJudge::KickoffJudge(const KickoffTaskConfig& c, int kick_keyframe, const Vec3& ball_start)
    : c_(c), kick_keyframe_(kick_keyframe) {
  r_.ball_start = ball_start;
  const int max_cycles = sim::CyclesIn(c.time_limit);
  still_cycles_ = std::max(1, sim::CyclesIn(c.still_time));
  after_cycles_ = sim::CyclesIn(c.after_skills);
  margin_cycles_ = sim::CyclesIn(c.goal_margin);
  path_.reserve(max_cycles + 2);
  path_.push_back(ball_start);
  recent_.assign(still_cycles_ + 1, ball_start);
  prev_ball_ = ball_start;
}

void KickoffJudge::Fail(KickoffFailure f, int robot, const std::string& why) {
  if (r_.failure == KickoffFailure::kNone) {
    r_.failure = f;
    r_.failed_robot = robot;
    r_.detail = why;
  }
}

void KickoffJudge::Fault(const std::string& what) {
  Fail(KickoffFailure::kWorldFault, -1, what);
  r_.end = "world_fault";
  over_ = true;
}

bool KickoffJudge::Observe(const KickoffCycle& o) {
  if (over_) return true;
  const int cycle = cycles_++;
  const double t = cycles_ * sim::kCycle;
  // touches: fresh contacts, the toucher's first
  for (int k = 0; k < 2; ++k) {
    if (o.touch[k] && !prev_touch_[k]) {
      if (first_touch_time_ < 0) {
        first_touch_time_ = t;
        r_.first_touch_robot = k;
      }
      if (k == kToucher) {
        if (r_.kicker_touch_time < 0) {
          ++r_.toucher_touches;
          if (r_.toucher_touches == 1) r_.toucher_touch_time = t;
          if (r_.toucher_touches > 1)
            Fail(KickoffFailure::kTouchedTwice, kToucher,
                 "the toucher touched the ball a second time");
        }
      } else if (r_.kicker_touch_time < 0) {
        r_.kicker_touch_time = t;
        if (r_.toucher_touches == 0) {
          Fail(KickoffFailure::kWrongOrder, kKicker,
               "the kicker touched the ball before the toucher");
        } else if (const double moved = (prev_ball_ - r_.ball_start).head<2>().norm();
                   moved < c_.toucher_min_move) {
          Fail(KickoffFailure::kToucherMissed, kToucher,
               "the toucher's touch moved the ball " + std::to_string(moved) +
                   " m, less than toucher_min_move");
        }
        if (kick_keyframe_ >= 0 && o.kicker_keyframe >= 0 && o.kicker_keyframe < kick_keyframe_) {
          Fail(KickoffFailure::kRanIntoBall, kKicker,
               "the kicker touched the ball in keyframe " + std::to_string(o.kicker_keyframe) +
                   ", before the kick keyframe " + std::to_string(kick_keyframe_));
        }
      }
    }
    prev_touch_[k] = o.touch[k];
  }
  if (o.opponent_touch) {
    r_.opponent_touched = true;
    if (first_touch_time_ < 0) {
      first_touch_time_ = t;
      r_.first_touch_robot = kFirstOpponent;
    }
  }
  if (o.ball.x() < c_.backward_x)
    Fail(KickoffFailure::kKickedBackward, -1, "ball x < " + std::to_string(c_.backward_x));
  for (int k = 0; k < 2; ++k) {
    if (o.fallen[k])
      Fail(KickoffFailure::kFell, k,
           std::string(RobotName(k)) + " fell " + std::to_string(t) + " s after the kick-off");
  }
  r_.duration = t;
  if (r_.failure != KickoffFailure::kNone && c_.stop_on_failure) {
    r_.end = "failure";
    return over_ = true;
  }
  // play stopped: a goal, the ball out, a disallowed goal or a foul
  if (stop_cycle_ < 0 && sim::IsStopOfPlay(o.mode)) {
    stop_cycle_ = cycle;
    if (o.mode == sim::PlayMode::kGoalLeft) {
      r_.goal = true;
      r_.time_to_goal = t;
      if (first_touch_time_ >= 0) r_.time_touch_to_goal = t - first_touch_time_;
      r_.ball_final = o.ball;
      path_.push_back(o.ball);
      r_.end = "goal";
    } else {
      // the referee has moved the ball to the set-piece spot: the last position counts
      r_.ball_final = prev_ball_;
      r_.goal_disallowed =
          o.mode == sim::PlayMode::kGoalKickRight && prev_ball_.x() > sim::kHalfLength - 0.5 &&
          std::abs(prev_ball_.y()) < sim::kGoalWidth / 2 && prev_ball_.z() < sim::kGoalSensorTop;
      r_.end = r_.goal_disallowed ? "goal_disallowed" : std::string(sim::PlayModeName(o.mode));
    }
  }
  if (stop_cycle_ >= 0) return over_ = cycle - stop_cycle_ >= margin_cycles_;
  path_.push_back(o.ball);
  recent_[cycle % recent_.size()] = o.ball;
  r_.max_height = std::max(r_.max_height, o.ball.z() - sim::kBallRadius);
  prev_ball_ = o.ball;
  if (o.skills_done && skills_end_ < 0) skills_end_ = cycle;
  if (o.skills_done && cycle >= still_cycles_ && cycle - skills_end_ >= after_cycles_ &&
      (o.ball - recent_[(cycle + 1) % recent_.size()]).norm() < c_.still_distance) {
    r_.end = "ball_stopped";
    return over_ = true;
  }
  return false;
}

KickoffResult KickoffJudge::Finish(bool keep_trajectory) {
  if (stop_cycle_ < 0) r_.ball_final = path_.back();
  if (r_.end.empty()) r_.end = "time_limit";
  if (r_.failure == KickoffFailure::kNone && r_.toucher_touches == 0) {
    Fail(KickoffFailure::kToucherMissed, kToucher, "the toucher never touched the ball");
  }
  if (r_.failure == KickoffFailure::kNone && r_.kicker_touch_time < 0) {
    Fail(KickoffFailure::kKickerMissed, kKicker, "the kicker never touched the ball");
  }
  r_.air_distance = AirDistance(path_, c_.air_height);
  if (keep_trajectory) r_.trajectory = std::move(path_);
  return std::move(r_);
}

KickoffEvaluation EvaluateKickoff(const WorldFactory& make_world, const KickoffTask& task,
                                  const KickoffFitnessConfig& fitness,
                                  const KickoffPlayers& players, const Formation* formation,
                                  int trials, uint64_t seed, int threads, bool keep_trajectories) {
  std::vector<KickoffTrial> out(std::max(0, trials));
  sim::RunTrials(make_world, trials, threads, [&](sim::Simulator& world, int i) {
    out[i].seed = TrialSeed(seed, i);
    out[i].result = task.RunTrial(world, players, formation, out[i].seed, keep_trajectories);
    out[i].fitness = KickoffFitness(fitness, out[i].result);
  });

  KickoffEvaluation e;
  e.seed = seed;
  e.trials = trials;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double t_goal = 0, t_touch = 0, sx = 0, sxx = 0, air = 0;
  int ok = 0;
  for (const KickoffTrial& t : out) {
    const KickoffResult& r = t.result;
    e.fitness += t.fitness;
    if (r.failure != KickoffFailure::kNone) {
      ++e.failures;
      ++e.failure_counts[std::string(KickoffFailureName(r.failure))];
    } else {
      ++ok;
      sx += r.ball_final.x();
      sxx += r.ball_final.x() * r.ball_final.x();
      air += r.air_distance;
    }
    if (r.goal) {
      ++e.goals;
      t_goal += r.time_to_goal;
      t_touch += r.time_touch_to_goal;
    }
    e.goals_disallowed += r.goal_disallowed;
  }
  if (trials > 0) {
    e.fitness /= trials;
    e.goal_rate = static_cast<double>(e.goals) / trials;
  }
  e.mean_time_to_goal = e.goals > 0 ? t_goal / e.goals : nan;
  e.mean_time_touch_to_goal = e.goals > 0 ? t_touch / e.goals : nan;
  e.mean_ball_x = ok > 0 ? sx / ok : nan;
  e.sd_ball_x = ok > 1 ? std::sqrt(std::max(0.0, (sxx - sx * sx / ok) / (ok - 1))) : nan;
  e.mean_air_distance = ok > 0 ? air / ok : nan;
  e.per_trial = std::move(out);
  return e;
}

}  // namespace ksobi::task
