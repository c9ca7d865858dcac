#include "ksobi/task/kickoff_task.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <thread>

#include "ksobi/common/check.h"
#include "ksobi/common/format.h"
#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/runner.h"

namespace ksobi::task {
namespace {

int KickKeyframe(const skill::Skill& s) {
  auto it = s.metadata.find(skill::kMetaKickKeyframe);
  return it == s.metadata.end() ? -1 : std::atoi(it->second.c_str());
}

bool IsStopOfPlay(sim::PlayMode m) {
  return m != sim::PlayMode::kPlayOn && m != sim::PlayMode::kKickOffLeft &&
         m != sim::PlayMode::kKickOffRight;
}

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

KickoffResult KickoffTask::RunTrial(sim::Simulator& w, const KickoffPlayers& players,
                                    const Formation* formation, uint64_t seed,
                                    bool record_trajectory) const {
  const KickoffTaskConfig& c = config_;
  KickoffResult r;
  const int opponents = formation ? static_cast<int>(formation->robots.size()) : 0;
  KSOBI_CHECK(players.toucher != nullptr && players.kicker != nullptr);
  KSOBI_CHECK(w.num_robots() == kFirstOpponent + opponents);
  // the kick-off rules with two agents too, and the chosen goal rule
  sim::RefereeConfig rc = w.referee().config();
  rc.enforce_kickoff_rules = true;
  rc.kickoff_rules_min_agents = 2;
  rc.second_touch_allows_goal = !c.server_rule;
  w.SetRefereeConfig(rc);
  w.Reset();
  const skill::Skill* skills[2] = {players.toucher, players.kicker};
  for (int k = 0; k < 2; ++k) {
    if (const std::string e = skill::Validate(*skills[k], w.description(k)); !e.empty()) {
      r.failure = KickoffFailure::kInvalid;
      r.failed_robot = k;
      r.detail = std::string(RobotName(k)) + ": " + e;
      return r;
    }
  }
  // this trial's noise
  Rng rng(seed);
  StartPose start[2] = {players.toucher_start, players.kicker_start};
  for (auto& s : start) {
    s.dx += rng.Uniform(-1, 1) * c.noise.start_xy;
    s.dy += rng.Uniform(-1, 1) * c.noise.start_xy;
    s.yaw += rng.Uniform(-1, 1) * c.noise.start_yaw;
  }
  const Vec3 ball(rng.Uniform(-1, 1) * c.noise.ball_xy, rng.Uniform(-1, 1) * c.noise.ball_xy,
                  sim::kBallRadius);
  r.ball_start = ball;

  // everybody in place, holding its first pose
  const int n = w.num_robots();
  std::vector<skill::KeyframeExecutor> ex;
  ex.reserve(n);
  for (int i = 0; i < n; ++i) ex.emplace_back(w.description(i));
  for (int k = 0; k < 2; ++k) {
    const robot::JointArray<double> pose = skill::FirstPose(*skills[k], w.description(k));
    skill::PlaceInPose(w, k, pose, ball.x() + start[k].dx, ball.y() + start[k].dy, start[k].yaw);
    ex[k].SetTargets(pose);
  }
  int keeper = -1;
  if (opponents > 0) {
    std::vector<robot::JointArray<double>> poses;
    PlaceFormation(w, *formation, &poses);
    for (int i = 0; i < opponents; ++i) {
      ex[kFirstOpponent + i].SetTargets(poses[i]);
      if (formation->robots[i].goalkeeper && formation->keeper_tracks_ball)
        keeper = kFirstOpponent + i;
    }
  }
  w.PlaceBall(ball);
  w.SetPlayMode(sim::PlayMode::kBeforeKickOff);

  auto fallen = [&](const sim::Perception& p) {
    return sim::Fallen(p, c.fall_tilt_deg, c.fall_height);
  };
  auto fail = [&](KickoffFailure f, int robot, const std::string& why) {
    if (r.failure == KickoffFailure::kNone) {
      r.failure = f;
      r.failed_robot = robot;
      r.detail = why;
    }
  };
  robot::JointArray<double> cmd{};
  auto drive = [&](int i) {
    ex[i].Cycle(w.perception(i).joint_deg, &cmd);
    for (int j = 0; j < w.num_joints(i); ++j) w.SetJointVelocity(i, j, cmd[j]);
  };

  // one timeline in BeforeKickOff: everybody holds for the settle, then a player with a
  // negative delay starts that long before the kick-off; the others start at the kick-off
  // plus their delay
  const int settle_cycles = sim::CyclesIn(c.settle);
  const double lead = std::max({0.0, -players.kicker_delay, -players.toucher_delay});
  const int early_cycles = sim::CyclesIn(lead);
  const int kickoff_cycle = settle_cycles + early_cycles;
  const int start_cycle[2] = {kickoff_cycle + sim::CyclesIn(players.toucher_delay),
                              kickoff_cycle + sim::CyclesIn(players.kicker_delay)};
  const skill::Skill* skill_of[2] = {players.toucher, players.kicker};
  bool started[2] = {false, false};
  auto start_due = [&](int t) {
    for (int k = 0; k < 2; ++k) {
      if (!started[k] && t >= start_cycle[k]) {
        ex[k].Start(*skill_of[k], w.perception(k).joint_deg);
        started[k] = true;
      }
    }
  };
  for (int i = 0; i < kickoff_cycle; ++i) {
    start_due(i);
    for (int k = 0; k < n; ++k) drive(k);
    w.Step();
    if (w.fault().active) {
      fail(KickoffFailure::kWorldFault, -1, w.fault().what);
      return r;
    }
    const char* when = i < settle_cycles ? " while settling" : " before the kick-off";
    for (int k = 0; k < 2; ++k) {
      if (w.perception(k).touching_ball) {
        fail(KickoffFailure::kRanIntoBall, k,
             std::string(RobotName(k)) + " touched the ball" + when);
      }
      if (fallen(w.perception(k)))
        fail(KickoffFailure::kFell, k, std::string(RobotName(k)) + " fell" + when);
      // the server's BeforeKickOff rule: a Left player at x >= 0 is pushed back 2.5 m
      if (const double x = w.perception(k).torso_pos.x(); x >= -c.halfway_margin) {
        fail(KickoffFailure::kOpponentHalf, k,
             std::string(RobotName(k)) + " in the opponent half" + when + " (torso x " +
                 ShortestDouble(x) + " m): the server would push it 2.5 m back");
      }
    }
    if (r.failure != KickoffFailure::kNone && c.stop_on_failure) return r;
  }

  w.KickOff(sim::Team::kLeft);
  const int kick_keyframe = KickKeyframe(*players.kicker);
  const int max_cycles = sim::CyclesIn(c.time_limit);
  KickoffJudge judge(c, kick_keyframe, ball);
  for (int cycles = 0; cycles < max_cycles; ++cycles) {
    start_due(kickoff_cycle + cycles);
    KickoffCycle obs;
    obs.kicker_keyframe = ex[kKicker].keyframe();
    for (int k = 0; k < n; ++k) drive(k);
    // the scripted goalkeeper: stepped along its goal line toward the ball's y
    if (keeper >= 0 && cycles % c.keeper_period == 0 && !fallen(w.perception(keeper))) {
      const sim::Perception& kp = w.perception(keeper);
      const double limit = sim::kGoalWidth / 2 - 0.1;
      const double target = std::clamp(kp.ball_pos.y(), -limit, limit);
      const double dy = target - kp.torso_pos.y();
      if (std::abs(dy) > 0.5 * c.keeper_step) {
        const FormationRobot& fr = formation->robots[keeper - kFirstOpponent];
        w.PlaceRobot(keeper, fr.x, kp.torso_pos.y() + std::clamp(dy, -c.keeper_step, c.keeper_step),
                     fr.yaw);
      }
    }
    w.Step();
    if (w.fault().active) {
      judge.Fault(w.fault().what);
      break;
    }
    for (int k = 0; k < 2; ++k) {
      obs.touch[k] = w.perception(k).touching_ball;
      obs.fallen[k] = fallen(w.perception(k));
    }
    for (int i = kFirstOpponent; i < n; ++i) obs.opponent_touch |= w.perception(i).touching_ball;
    obs.skills_done =
        started[kToucher] && started[kKicker] && ex[kToucher].done() && ex[kKicker].done();
    obs.ball = w.perception(kToucher).ball_pos;
    obs.mode = w.referee().play_mode();
    if (judge.Observe(obs)) break;
  }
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
  if (stop_cycle_ < 0 && IsStopOfPlay(o.mode)) {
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
  std::atomic<int> next{0};
  auto work = [&] {
    std::unique_ptr<sim::Simulator> world = make_world();
    for (int i = next++; i < trials; i = next++) {
      out[i].seed = TrialSeed(seed, i);
      out[i].result = task.RunTrial(*world, players, formation, out[i].seed, keep_trajectories);
      out[i].fitness = KickoffFitness(fitness, out[i].result);
    }
  };
  const int nt = std::clamp(threads, 1, std::max(1, trials));
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();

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
