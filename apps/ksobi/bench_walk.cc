// `ksobi bench walk`: cycles per second of the walk engine alone (IK and all), and of a
// walking robot in the embedded world next to a standing one (one core)

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// engine cycles per second, walking forward, sideways and turning on made-up upright sensors
double EngineRate(const behavior::WalkParams& p, int type, int cycles) {
  const robot::NaoDescription nao = robot::MakeNao(type);
  behavior::WalkEngine e(nao, p);
  behavior::WalkSensors s;
  s.acc_mps2 = Vec3(0, 0, 9.81);
  robot::JointArray<double> q = e.standing_pose();
  const behavior::WalkRequest r{0.2, 0.05, 0.3};
  const auto t0 = Clock::now();
  for (int i = 0; i < cycles; ++i) {
    s.joint_deg = q;
    s.gyro_dps.x() = 0.1 * (i % 7);
    e.Cycle(r, s, &q);
  }
  return cycles / Seconds(t0);
}

// world cycles per second of one robot walking with `request` (zero: standing)
double WorldRate(const behavior::WalkParams& p, int type, const behavior::WalkRequest& request,
                 int cycles, bool* fell) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type))();
  behavior::WalkEpisodeConfig c;
  c.request = request;
  c.start.settle = 0.2;
  c.seconds = cycles * sim::kCycle;
  const auto t0 = Clock::now();
  const behavior::WalkResult r = behavior::RunWalkEpisode(*world, 0, p, c);
  *fell = r.fell;
  return (r.cycles + sim::CyclesIn(c.start.settle)) / Seconds(t0);
}

}  // namespace

void RegisterBenchWalk(CLI::App& bench) {
  struct Opts {
    int cycles = 100000, world_cycles = 3000, type = 0;
    std::string set = "normal";
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = bench.add_subcommand(
      "walk", "cycles per second: the walk engine alone, a walking vs a standing robot");
  cmd->add_option("--cycles", o->cycles, "engine cycles")->check(kPositive);
  cmd->add_option("--world-cycles", o->world_cycles, "world cycles per robot")->check(kPositive);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--set", o->set, "the parameter set of data/walk/")
      ->check(CLI::IsMember({"normal", "sprint", "approach"}));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] {
    const behavior::WalkParams p = behavior::LoadWalkParams(
        std::string(KSOBI_DATA_DIR) + "/walk/" + o->set + ".json", o->type);
    const double engine = EngineRate(p, o->type, o->cycles);
    bool fell_walk = false, fell_stand = false;
    // forward at 0.8 of the limit on a circle (a minute straight ahead would leave the field)
    const double walking =
        WorldRate(p, o->type, {0.8 * p.max_forward_mps(), 0, 0.3}, o->world_cycles, &fell_walk);
    const double standing = WorldRate(p, o->type, {}, o->world_cycles, &fell_stand);
    const nlohmann::json j = {{"engine_cycles_per_s", engine},
                              {"engine_us_per_cycle", 1e6 / engine},
                              {"walking_world_cycles_per_s", walking},
                              {"standing_world_cycles_per_s", standing},
                              {"walking_over_standing", walking / standing},
                              {"walking_fell", fell_walk},
                              {"robot_type", o->type},
                              {"set", p.name}};
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf("ksobi bench walk: type %d, set '%s', one core\n", o->type, p.name.c_str());
    std::printf("  walk engine alone : %10.0f cycles/s (%.2f us per cycle)\n", engine,
                1e6 / engine);
    std::printf(
        "  embedded world    : walking %8.0f cycles/s, standing %8.0f cycles/s, ratio %.2f%s\n",
        walking, standing, walking / standing, fell_walk ? " (the walker fell)" : "");
  });
}

}  // namespace ksobi::app
