#include "ksobi/behavior/worldmodel/world_model_eval.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_course.h"
#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/behavior/worldmodel/modelled_world.h"
#include "ksobi/common/error.h"
#include "ksobi/common/json.h"
#include "ksobi/common/rng.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/vision.h"
#include "ksobi/skill/episode.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::behavior {

namespace {

ErrorStats StatsOf(std::vector<double> v) {
  ErrorStats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.p95 = NAN;
    return s;
  }
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.95 * s.n)) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  s.p95 = v[k];
  return s;
}

nlohmann::json StatsJson(const ErrorStats& s) {
  return {{"mean", JsonOrNull(s.mean)}, {"p95", JsonOrNull(s.p95)}, {"n", s.n}};
}

// a random place on the field, `margin` m inside the lines
Vec2 RandomPlace(Rng& rng, double margin) {
  return Vec2(rng.Uniform(-1, 1) * (sim::kHalfLength - margin),
              rng.Uniform(-1, 1) * (sim::kHalfWidth - margin));
}

struct Series {
  std::vector<double> self, heading, ball, player;
  int cycles = 0, localized = 0, ball_seen = 0, fixes = 0, fix_landmarks = 0;
};

void RunTrial(sim::Simulator& world, const WalkParams& params,
              const std::vector<sim::RobotSpec>& robots, const WorldModelEvalConfig& c,
              uint64_t seed, Series* s, WorldModelEvaluation* e) {
  Rng rng(seed);
  const int others = static_cast<int>(robots.size()) - 1;
  world.Reset();
  // the others stand about, teammates (left) and opponents (right) alike
  for (int r = 1; r <= others; ++r) {
    const Vec2 at = RandomPlace(rng, 2.0);
    skill::PlaceInPose(world, r, world.description(r).StandingPose(), at.x(), at.y(),
                       rng.Uniform(-180, 180));
  }
  const Vec2 start = RandomPlace(rng, 3.0);
  WalkStart ws;
  ws.settle = 1.0;
  ws.x = start.x();
  ws.y = start.y();
  ws.heading_deg = rng.Uniform(-180, 180);
  ws.beam_noise = false;
  WalkDriver walk(world, 0, params, ws);
  WorldModelConfig mc = c.model;
  mc.team = sim::kEmbeddedTeamNames[static_cast<int>(robots[0].team)];
  mc.unum = robots[0].unum;
  WorldModel wm(world.description(0), mc);
  GoToConfig go;
  Pose2 target{start.x(), start.y(), 0};
  double target_until = -1;
  double next_ball = 0;
  const int cycles = sim::CyclesIn(c.seconds);
  const double t0 = world.perception(0).time;
  for (int i = 0; i < cycles; ++i) {
    const sim::Perception& p = world.perception(0);
    const double t = p.time - t0;
    wm.Update(p);
    const Pose2 truth = FieldPoseOf(p);
    // measure
    ++s->cycles;
    if (wm.self().localized) {
      ++s->localized;
      const Pose2& est = wm.self().pose;
      s->self.push_back(std::hypot(est.x - truth.x, est.y - truth.y));
      s->heading.push_back(std::abs(RadToDeg(WrapRad(est.heading - truth.heading))));
      if (wm.BallAge() <= c.ball_seen_s) {
        ++s->ball_seen;
        s->ball.push_back((wm.ball().pos - p.ball_pos.head<2>()).norm());
      }
      for (const PlayerEstimate& pe : wm.players()) {
        if (wm.time() - pe.last_seen_time > 1.0) continue;
        for (int o = 1; o <= others; ++o) {
          const sim::RobotSpec& spec = robots[o];
          if (pe.unum != spec.unum ||
              pe.team != sim::kEmbeddedTeamNames[static_cast<int>(spec.team)])
            continue;
          s->player.push_back((pe.pos - world.perception(o).torso_pos.head<2>()).norm());
        }
      }
    }
    if (p.has_vision && wm.self().last_fix_time == wm.time()) {
      ++s->fixes;
      s->fix_landmarks += wm.self().landmarks_used;
    }
    // the ball rolled past now and then
    if (t >= next_ball) {
      next_ball = t + c.ball_every_s;
      const double ahead = rng.Uniform(1.0, 4.0), side = rng.Uniform(-1.5, 1.5);
      const double h = truth.heading;
      const Vec2 at(truth.x + ahead * std::cos(h) - side * std::sin(h),
                    truth.y + ahead * std::sin(h) + side * std::cos(h));
      const double dir = rng.Uniform(-kPi, kPi), speed = rng.Uniform(0.2, 1.5);
      world.PlaceBall(
          Vec3(std::clamp(at.x(), -14.0, 14.0), std::clamp(at.y(), -9.5, 9.5), sim::kBallRadius),
          Vec3(speed * std::cos(dir), speed * std::sin(dir), 0));
    }
    // walk toward a random target, steered by the estimate
    if (t >= target_until || (wm.self().localized && Reached(wm.self().pose, target, go))) {
      const Vec2 at = RandomPlace(rng, 3.0);
      target = {at.x(), at.y(), rng.Uniform(-kPi, kPi)};
      target_until = t + 8.0;
    }
    WalkRequest req;
    if (wm.self().localized)
      req = GoToRequest(wm.self().pose, target, true, params, go);
    else
      req.turn_radps = 0.5;  // look about until a fix
    walk.Command(req);
    if (c.head_pan_deg > 0) TurnHead(world, 0, HeadPanDeg(t, c.head_pan_deg, c.head_pan_s));
    world.Step();
    if (world.fault().active) {
      ++e->faults;
      return;
    }
    if (sim::Fallen(world.perception(0))) {
      ++e->falls;
      return;
    }
  }
}

}  // namespace

sim::SceneConfig WorldModelEvalScene(int others, int type) {
  sim::SceneConfig scene;
  scene.robots.clear();
  int unum[3] = {0, 0, 0};
  for (int r = 0; r <= others; ++r) {
    const sim::Team team = r == 0 || r % 2 == 0 ? sim::Team::kLeft : sim::Team::kRight;
    scene.robots.push_back({type, team, ++unum[static_cast<int>(team)]});
  }
  scene.vision = true;
  return scene;
}

std::string WorldModelEvalConfig::Validate() const {
  if (trials < 1) return "trials must be at least 1";
  if (!(seconds > 0)) return "seconds must be above 0";
  if (!(head_pan_deg >= 0 && head_pan_deg <= 119)) return "head_pan_deg must be in [0, 119]";
  if (!(head_pan_s > 0)) return "head_pan_s must be above 0";
  if (!(ball_every_s > 0)) return "ball_every_s must be above 0";
  if (!(ball_seen_s > 0)) return "ball_seen_s must be above 0";
  return "";
}

WorldModelEvaluation EvaluateWorldModel(const sim::WorldFactory& make_world,
                                        const WalkParams& params,
                                        const std::vector<sim::RobotSpec>& robots,
                                        const WorldModelEvalConfig& config) {
  if (const std::string e = config.Validate(); !e.empty())
    throw InputError("world model evaluation: " + e);
  const std::unique_ptr<sim::Simulator> world = make_world();
  if (robots.empty() || world->num_robots() < static_cast<int>(robots.size()))
    throw InputError("world model evaluation: the world needs " + std::to_string(robots.size()) +
                     " robots (at least 1)");
  WorldModelEvaluation e;
  e.trials = config.trials;
  e.seed = config.seed;
  Series s;
  for (int i = 0; i < config.trials; ++i)
    RunTrial(*world, params, robots, config, task::TrialSeed(config.seed, i), &s, &e);
  e.cycles = s.cycles;
  e.localized_fraction = s.cycles > 0 ? static_cast<double>(s.localized) / s.cycles : NAN;
  e.ball_seen_fraction = s.localized > 0 ? static_cast<double>(s.ball_seen) / s.localized : NAN;
  e.self_error_m = StatsOf(s.self);
  e.heading_error_deg = StatsOf(s.heading);
  e.ball_error_m = StatsOf(s.ball);
  e.player_error_m = StatsOf(s.player);
  e.mean_fix_landmarks = s.fixes > 0 ? static_cast<double>(s.fix_landmarks) / s.fixes : NAN;
  return e;
}

nlohmann::json WorldModelEvaluationToJson(const WorldModelEvaluation& e) {
  return {{"trials", e.trials},
          {"seed", e.seed},
          {"cycles", e.cycles},
          {"falls", e.falls},
          {"faults", e.faults},
          {"localized_fraction", JsonOrNull(e.localized_fraction)},
          {"self_error_m", StatsJson(e.self_error_m)},
          {"heading_error_deg", StatsJson(e.heading_error_deg)},
          {"ball_error_m", StatsJson(e.ball_error_m)},
          {"ball_seen_fraction", JsonOrNull(e.ball_seen_fraction)},
          {"player_error_m", StatsJson(e.player_error_m)},
          {"mean_fix_landmarks", JsonOrNull(e.mean_fix_landmarks)}};
}

}  // namespace ksobi::behavior
