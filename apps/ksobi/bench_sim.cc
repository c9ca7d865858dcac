// `ksobi bench sim`: agent cycles per second of the embedded world against bare mj_step
// loops on the same generated model, for one robot + ball and for 22 robots.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

using Clock = std::chrono::steady_clock;

struct Rates {
  double world = 0;        ///< agent cycles per second of MujocoWorld
  double bare = 0;         ///< the same physics by plain mj_step calls
  nlohmann::json profile;  ///< with --profile: where the world's cycles spend their time
};

// MuJoCo's timers (mjData::timer) read this clock, in ms, once mjcb_time points at it
mjtNum ProfileClockMs() {
  return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

// every robot stands in place, its joints held by the UT-style P controller; the bare loop
// then replays the motor controls and applied joint forces the world produced, from the same
// start state, so both integrate the same motion and only our bookkeeping differs
Rates Measure(const std::shared_ptr<const sim::WorldModel>& model, int cycles, bool profile) {
  sim::MujocoWorld w(model, 1);
  const int n = w.num_robots();
  for (int r = 0; r < n; ++r) {
    w.SetJointAngles(r, model->description(r).StandingPose());
    // each team in its own half (the referee pushes a player out of the other one)
    const bool right = model->scene().robots[r].team == sim::Team::kRight;
    w.PlaceRobot(r, (right ? 1 : -1) * (13.0 - 1.2 * (r % 11)), -6.0 + 1.2 * (r / 11),
                 right ? 180 : 0);
  }
  auto control = [&] {
    for (int r = 0; r < n; ++r) {
      const auto pose = model->description(r).StandingPose();
      const auto& p = w.perception(r);
      for (int j = 0; j < w.num_joints(r); ++j)
        w.SetJointVelocity(r, j, 0.15 * (pose[j] - p.joint_deg[j]));
    }
  };
  for (int i = 0; i < 50; ++i) {  // settle
    control();
    w.Step();
  }
  const mjModel* m = model->mj();
  mjData* start = mj_copyData(nullptr, m, w.raw_data());
  std::vector<mjtNum> ctrl(static_cast<size_t>(cycles) * m->nu),
      qfrc(static_cast<size_t>(cycles) * m->nv);
  Rates rates;
  double busy = 0;
  // with --profile: MuJoCo's timers over the measured cycles, and the constraint problem's
  // size and solver iterations at each cycle's last sub-step
  double nefc = 0, ncon = 0, iters = 0;
  int max_iters = 0;
  if (profile) {
    std::fill(std::begin(w.raw_data()->timer), std::end(w.raw_data()->timer), mjTimerStat{});
    mjcb_time = ProfileClockMs;
  }
  for (int i = 0; i < cycles; ++i) {
    const auto t0 = Clock::now();
    control();
    w.Step();
    busy += std::chrono::duration<double>(Clock::now() - t0).count();
    nefc += w.raw_data()->nefc;
    ncon += w.raw_data()->ncon;
    iters += w.raw_data()->solver_iter;
    max_iters = std::max(max_iters, w.raw_data()->solver_iter);
    std::copy_n(w.raw_data()->ctrl, m->nu, ctrl.begin() + static_cast<long>(i) * m->nu);
    std::copy_n(w.raw_data()->qfrc_applied, m->nv, qfrc.begin() + static_cast<long>(i) * m->nv);
  }
  rates.world = cycles / busy;
  if (profile) {
    mjcb_time = nullptr;
    // ms per cycle of each stage (a stage's time includes the stages nested in it)
    nlohmann::json ms;
    for (int t = 0; t < mjNTIMER; ++t) {
      if (w.raw_data()->timer[t].number > 0)
        ms[mjTIMERSTRING[t]] = w.raw_data()->timer[t].duration / cycles;
    }
    rates.profile = {{"ms_per_cycle", 1000 * busy / cycles},
                     {"mujoco_ms_per_cycle", ms},
                     {"nv", m->nv},
                     {"mean_nefc", nefc / cycles},
                     {"mean_ncon", ncon / cycles},
                     {"mean_solver_iterations", iters / cycles},
                     {"max_solver_iterations", max_iters}};
  }
  if (w.fault().active)
    std::fprintf(stderr, "warning: world fault during bench: %s\n", w.fault().what.c_str());
  const int sub = model->substeps();
  const auto t0 = Clock::now();
  for (int i = 0; i < cycles; ++i) {
    std::copy_n(ctrl.begin() + static_cast<long>(i) * m->nu, m->nu, start->ctrl);
    std::copy_n(qfrc.begin() + static_cast<long>(i) * m->nv, m->nv, start->qfrc_applied);
    for (int s = 0; s < sub; ++s) mj_step(m, start);
  }
  rates.bare = cycles / std::chrono::duration<double>(Clock::now() - t0).count();
  mj_deleteData(start);
  return rates;
}

}  // namespace

void RegisterBenchSim(CLI::App& bench) {
  struct Opts {
    int cycles = 5000;
    int cycles22 = 500;
    int type = 0;
    bool json = false;
    bool vision = false;
    bool profile = false;
    std::string solver = "Newton";
    std::string cone = "elliptic";
    std::vector<std::string> physics;
  };
  auto opts = std::make_shared<Opts>();
  CLI::App* cmd =
      bench.add_subcommand("sim", "agent cycles per second: our world vs bare mj_step (one core)");
  cmd->add_option("--cycles", opts->cycles, "cycles for the one-robot scenes")->check(kPositive);
  cmd->add_option("--cycles22", opts->cycles22, "cycles for the 22-robot scene")->check(kPositive);
  cmd->add_option("--type", opts->type, "NAO type 0..4")->check(CLI::Range(0, 4));
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->add_flag("--vision", opts->vision,
                "the robots' cameras on (SceneConfig::vision: Perception::vision every 3rd cycle)");
  cmd->add_flag("--profile", opts->profile,
                "also report where each scene's cycles go (MuJoCo's stage timers in ms per "
                "cycle, constraint rows, contacts, solver iterations); key profile");
  cmd->add_option("--solver", opts->solver, "MuJoCo constraint solver")
      ->check(CLI::IsMember({"Newton", "CG", "PGS"}));
  cmd->add_option("--cone", opts->cone, "MuJoCo friction cone")
      ->check(CLI::IsMember({"elliptic", "pyramidal"}));
  AddPhysicsOption(cmd, &opts->physics);
  cmd->callback([opts] {
    sim::SceneConfig scene1 = sim::MakeScene(1, opts->type),
                     scene22 = sim::MakeScene(22, opts->type);
    scene1.physics.solver = scene22.physics.solver = opts->solver;
    scene1.physics.cone = scene22.physics.cone = opts->cone;
    scene1.vision = scene22.vision = opts->vision;
    scene1 = WithPhysics(std::move(scene1), opts->physics);  // --physics has the last word
    scene22 = WithPhysics(std::move(scene22), opts->physics);
    const auto model1 = sim::WorldModel::Create(scene1);
    const auto model22 = sim::WorldModel::Create(scene22);
    if (!opts->json)
      std::printf(
          "ksobi bench sim: %d cycles (one robot + ball), %d cycles (22 robots), one core\n",
          opts->cycles, opts->cycles22);
    const Rates one = Measure(model1, opts->cycles, opts->profile);
    const Rates many = Measure(model22, opts->cycles22, opts->profile);
    const double world = one.world, bare = one.bare, world22 = many.world, bare22 = many.bare;
    const double overhead = bare / world - 1.0;
    nlohmann::json j = {
        {"world_cycles_per_s", world},
        {"bare_cycles_per_s", bare},
        {"overhead_fraction", overhead},
        {"real_time_factor", world * sim::kCycle},
        {"world22_cycles_per_s", world22},
        {"bare22_cycles_per_s", bare22},
        {"substeps_per_cycle", model1->substeps()},
        {"timestep_s", model1->scene().physics.timestep},
        {"robot_type", opts->type},
        {"solver", opts->solver},
        {"cone", opts->cone},
        {"vision", opts->vision},
        {"physics", opts->physics},
        {"mujoco_version", mj_versionString()},
    };
    if (opts->profile) j["profile"] = {{"one", one.profile}, {"many", many.profile}};
    if (opts->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf(
        "  one robot + ball : world %8.0f cycles/s (%.0fx real time), bare mj_step %8.0f cycles/s, "
        "overhead %+.1f %%\n",
        world, world * sim::kCycle, bare, 100 * overhead);
    std::printf(
        "  22 robots + ball : world %8.0f cycles/s (%.1fx real time), bare mj_step %8.0f "
        "cycles/s\n",
        world22, world22 * sim::kCycle, bare22);
    std::printf("  (%d MuJoCo sub-steps of %.4f s per %.2f s cycle; MuJoCo %s)\n",
                model1->substeps(), model1->scene().physics.timestep, sim::kCycle,
                mj_versionString());
    if (opts->profile) std::printf("  profile: %s\n", j["profile"].dump(2).c_str());
  });
}

}  // namespace ksobi::app
