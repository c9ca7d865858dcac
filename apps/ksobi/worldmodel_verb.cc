// `ksobi worldmodel evaluate`: how well the perceptor-built world model (behavior::WorldModel)
// knows the robot's pose, the ball and the other robots while it walks about the embedded
// world with its cameras on (behavior::EvaluateWorldModel). The flags map onto its config.

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/behavior/worldmodel/world_model_eval.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct WorldModelOpts {
  behavior::WorldModelEvalConfig eval;
  int others = 4, type = 0;
  bool json = false;
};

void EvaluateWorldModelVerb(const WorldModelOpts& o) {
  const behavior::WalkParams params =
      behavior::LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/normal.json", o.type);
  const sim::SceneConfig scene = behavior::WorldModelEvalScene(o.others, o.type);
  const behavior::WorldModelEvaluation e = behavior::EvaluateWorldModel(
      sim::MakeWorldFactory(scene, {}, o.eval.seed), params, scene.robots, o.eval);
  const nlohmann::json j = behavior::WorldModelEvaluationToJson(e);
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("world model: %d trials of %.0f s, %d other robots (seed %llu), %d cycles\n",
              e.trials, o.eval.seconds, o.others, static_cast<unsigned long long>(e.seed),
              e.cycles);
  std::printf("  localized %.1f %% of the cycles, %.2f landmarks per fix; falls %d, faults %d\n",
              100 * e.localized_fraction, e.mean_fix_landmarks, e.falls, e.faults);
  std::printf("  self     %.3f m mean, %.3f m p95\n", e.self_error_m.mean, e.self_error_m.p95);
  std::printf("  heading  %.2f deg mean, %.2f deg p95\n", e.heading_error_deg.mean,
              e.heading_error_deg.p95);
  std::printf("  ball     %.3f m mean, %.3f m p95 (seen within %.1f s: %.1f %% of the cycles)\n",
              e.ball_error_m.mean, e.ball_error_m.p95, o.eval.ball_seen_s,
              100 * e.ball_seen_fraction);
  std::printf("  players  %.3f m mean, %.3f m p95 (seen within 1 s)\n", e.player_error_m.mean,
              e.player_error_m.p95);
}

}  // namespace

void RegisterWorldModel(CLI::App& app) {
  CLI::App* wm = app.add_subcommand(
      "worldmodel", "the world model built from the perceptors (restricted vision, gyro)");
  wm->require_subcommand(1);
  auto o = std::make_shared<WorldModelOpts>();
  CLI::App* ev = wm->add_subcommand(
      "evaluate",
      "a robot walks about with a ball and other robots: its estimate against the ground truth");
  ev->add_option("--trials", o->eval.trials, "trials")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  ev->add_option("--seed", o->eval.seed, "seed of the trials and the worlds")
      ->capture_default_str();
  ev->add_option("--seconds", o->eval.seconds, "s of walking per trial")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  ev->add_option("--others", o->others, "other robots standing about")
      ->check(CLI::Range(0, 21))
      ->capture_default_str();
  ev->add_option("--head-pan", o->eval.head_pan_deg, "deg the head's yaw swings (0: fixed)")
      ->check(CLI::Range(0.0, 119.0))
      ->capture_default_str();
  ev->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  ev->add_flag("--json", o->json, "print one JSON object");
  ev->callback([o] { EvaluateWorldModelVerb(*o); });
}

}  // namespace ksobi::app
