// `ksobi bench walk`: cycles per second of the walk engine alone (IK and all), and of a
// walking robot in the embedded world next to a standing one (one core)

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

// world cycles per second of `n` robots (both teams, each in its own half, far apart) each
// walking with `request` on its own driver, one world step a cycle; *falls: how many fell
double CrowdRate(const behavior::WalkParams& p, int type, int n,
                 const behavior::WalkRequest& request, int cycles,
                 const std::vector<std::string>& physics, int* falls) {
  const sim::SceneConfig scene = WithPhysics(sim::MakeScene(n, type), physics);
  const auto world = sim::MakeWorldFactory(scene)();
  world->Reset();
  std::vector<behavior::WalkDriver> drivers;
  drivers.reserve(n);
  for (int r = 0; r < n; ++r) {
    const bool right = scene.robots[r].team == sim::Team::kRight;
    const int k = right ? r - (n + 1) / 2 : r;
    behavior::WalkStart s;
    s.settle = 0;
    s.x = (right ? 1 : -1) * (1.5 + 4.5 * (k % 3));
    s.y = -7.5 + 3.8 * (k / 3);
    s.heading_deg = right ? 180 : 0;
    drivers.emplace_back(*world, r, p, s);
  }
  const int settle = sim::CyclesIn(0.2);
  const auto t0 = Clock::now();
  for (int i = 0; i < settle + cycles; ++i) {
    for (auto& d : drivers) d.Command(i < settle ? behavior::WalkRequest{} : request);
    world->Step();
  }
  const double rate = (settle + cycles) / Seconds(t0);
  *falls = 0;
  for (int r = 0; r < n; ++r) *falls += sim::Fallen(world->perception(r));
  return rate;
}

}  // namespace

void RegisterBenchWalk(CLI::App& bench) {
  struct Opts {
    int cycles = 100000, world_cycles = 3000, type = 0, robots = 22, crowd_cycles = 500;
    std::string set = "normal";
    std::vector<std::string> physics;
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
  cmd->add_option("--robots", o->robots, "robots of the crowd scene (both teams)")
      ->check(CLI::Range(2, 22));
  cmd->add_option("--crowd-cycles", o->crowd_cycles, "cycles of the crowd scene")->check(kPositive);
  AddPhysicsOption(cmd, &o->physics, " (the crowd scene)");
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
    // the crowd: every robot walking a circle (radius 1 m), and the same robots standing
    int crowd_falls = 0, crowd_stand_falls = 0;
    const behavior::WalkRequest circle{0.8 * p.max_forward_mps(), 0, 0.8 * p.max_forward_mps()};
    const double crowd_walking =
        CrowdRate(p, o->type, o->robots, circle, o->crowd_cycles, o->physics, &crowd_falls);
    const double crowd_standing =
        CrowdRate(p, o->type, o->robots, {}, o->crowd_cycles, o->physics, &crowd_stand_falls);
    const nlohmann::json j = {{"engine_cycles_per_s", engine},
                              {"engine_us_per_cycle", 1e6 / engine},
                              {"walking_world_cycles_per_s", walking},
                              {"standing_world_cycles_per_s", standing},
                              {"walking_over_standing", walking / standing},
                              {"walking_fell", fell_walk},
                              {"crowd_robots", o->robots},
                              {"crowd_walking_cycles_per_s", crowd_walking},
                              {"crowd_standing_cycles_per_s", crowd_standing},
                              {"crowd_walking_falls", crowd_falls},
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
    std::printf("  %d robots        : walking %8.0f cycles/s, standing %8.0f cycles/s (%d fell)\n",
                o->robots, crowd_walking, crowd_standing, crowd_falls);
  });
}

}  // namespace ksobi::app
