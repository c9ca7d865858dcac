// `ksobi walk run --forward V --sideways V --turn W --seconds S [--params FILE | --set NAME]
// [--type T] [--seed N] [--sim ...] [--json]`: one walk (behavior::RunWalkEpisode), measured

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct WalkOpts {
  behavior::WalkEpisodeConfig episode;
  std::string params, set = "normal";
  int type = 0;
  uint64_t seed = 1;
  bool json = false, keyframe = false;
  SimOptions sim;
};

void RunWalk(const WalkOpts& o) {
  const std::string file =
      o.params.empty() ? std::string(KSOBI_DATA_DIR) + "/walk/" + o.set + ".json" : o.params;
  const behavior::WalkParams params = behavior::LoadWalkParams(file, o.type);
  behavior::WalkEpisodeConfig c = o.episode;
  c.executor = o.keyframe ? skill::ExecutorKind::kKeyframe : skill::ExecutorKind::kSlot;
  const sim::WorldFactory make =
      sim::MakeWorldFactory(o.sim.Scene(sim::MakeScene(1, o.type)), o.sim.Network(), o.seed);
  const std::unique_ptr<sim::Simulator> world = make();
  const behavior::WalkResult r = behavior::RunWalkEpisode(*world, 0, params, c);
  nlohmann::json j = behavior::WalkResultToJson(r);
  j["request"] = {{"forward_mps", c.request.forward_mps},
                  {"sideways_mps", c.request.sideways_mps},
                  {"turn_radps", c.request.turn_radps}};
  j["params"] = file;
  j["set"] = params.name;
  j["robot_type"] = o.type;
  j["seed"] = o.seed;
  j["sim"] = o.sim.sims.empty() ? "embedded" : o.sim.sims[0];
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf(
        "walk '%s' type %d for %.2f s, asked %.3f m/s forward, %.3f m/s left, %.3f rad/s turn\n",
        params.name.c_str(), o.type, r.seconds, c.request.forward_mps, c.request.sideways_mps,
        c.request.turn_radps);
    std::printf(
        "  distance %.3f m, speed %.3f m/s, lateral drift %+.3f m, heading drift %+.1f deg\n",
        r.distance_m, r.speed_mps, r.lateral_drift_m, r.heading_drift_deg);
    std::printf("  travel %+.3f m forward, %+.3f m left, turned %+.1f deg\n", r.forward_m,
                r.sideways_m, r.turn_deg);
    if (r.fell)
      std::printf("  fell at %.2f s, %.2f s fallen\n", r.fell_at_s, r.time_fallen_s);
    else
      std::printf("  did not fall\n");
    if (r.fault) std::printf("  world fault: %s\n", r.fault_what.c_str());
  }
  if (r.fault && r.cycles == 0)
    throw WorldFaultRun("ksobi walk run: the world faulted before the walk: " + r.fault_what);
}

}  // namespace

void RegisterWalk(CLI::App& app) {
  CLI::App* walk = app.add_subcommand("walk", "the omnidirectional walk engine");
  walk->require_subcommand(1);
  auto o = std::make_shared<WalkOpts>();
  CLI::App* cmd = walk->add_subcommand(
      "run", "one walk at a requested velocity, measured (distance, speed, drift, falls)");
  cmd->add_option("--forward", o->episode.request.forward_mps, "m/s forward (negative: back)");
  cmd->add_option("--sideways", o->episode.request.sideways_mps, "m/s to the robot's left");
  cmd->add_option("--turn", o->episode.request.turn_radps, "rad/s counter-clockwise");
  cmd->add_option("--seconds", o->episode.seconds, "s of walking after the settle")
      ->check(kPositive);
  cmd->add_option("--settle", o->episode.settle, "s standing before the walk")->check(kNonNegative);
  auto* params = cmd->add_option("--params", o->params, "walk parameter set (JSON)");
  cmd->add_option("--set", o->set, "a shipped parameter set of data/walk/")
      ->check(CLI::IsMember({"normal", "sprint", "approach"}))
      ->excludes(params);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--seed", o->seed, "the world's seed (placement noise)");
  cmd->add_flag("--keyframe-controller", o->keyframe,
                "drive the joints by the keyframe executor's P controller (default: the slot "
                "executor's dead-beat controller)");
  AddSimOptions(cmd, &o->sim);
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { RunWalk(*o); });
}

}  // namespace ksobi::app
