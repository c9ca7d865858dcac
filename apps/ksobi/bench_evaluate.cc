// `ksobi bench evaluate`: time of one kick episode on one core, and K trials on N threads
// against one thread (scaling)

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "ksobi/task/evaluate.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

// the machine's own parallel speedup: a pure arithmetic loop on 1 and on n threads, so the
// evaluation scaling can be read against what the cores deliver at all
double MachineSpeedup(int n) {
  using Clock = std::chrono::steady_clock;
  auto spin = [] {
    volatile double x = 0;
    for (long i = 0; i < 150000000L; ++i) x = x + static_cast<double>(i) * 1e-9;
  };
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) spin();
  const double serial = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();
  std::vector<std::thread> ts;
  for (int i = 0; i < n; ++i) ts.emplace_back(spin);
  for (auto& t : ts) t.join();
  return serial / std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

namespace {

struct BenchEvaluateOpts {
  std::string skill = std::string(KSOBI_DATA_DIR) + "/skills/kick_short_left.json";
  std::vector<std::string> params;
  int episodes = 10, trials = 20, threads = 0;
  double settle = skill::kDefaultSettle;
  bool json = false;
};
void RunBenchEvaluate(const BenchEvaluateOpts& o) {
  using Clock = std::chrono::steady_clock;
  const skill::Skill s = skill::LoadSkill(o.skill, "", o.params);
  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  task::WorldFactory factory = [model] { return std::make_unique<sim::MujocoWorld>(model, 1); };
  task::KickTaskConfig tc;
  tc.settle = o.settle;
  const task::KickTask kt(tc);
  task::FitnessConfig f;
  const task::StartPose start = task::SkillStartPose(s);
  // one core: episodes back to back in one world
  sim::MujocoWorld w(model, 1);
  double sim_seconds = 0;
  auto t0 = Clock::now();
  for (int i = 0; i < o.episodes; ++i) {
    const task::KickResult r = kt.RunTrial(w, s, start, task::TrialSeed(1, i));
    sim_seconds += r.duration + tc.settle;
  }
  const double one = std::chrono::duration<double>(Clock::now() - t0).count();
  const double ms_per_episode = 1000 * one / o.episodes;
  // scaling: the same K trials on 1 and on N threads
  const int n = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  t0 = Clock::now();
  const task::Evaluation e1 = task::EvaluateSkill(factory, kt, f, s, start, o.trials, 5, 1);
  const double wall1 = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();
  const task::Evaluation en = task::EvaluateSkill(factory, kt, f, s, start, o.trials, 5, n);
  const double walln = std::chrono::duration<double>(Clock::now() - t0).count();
  const double speedup = wall1 / walln;
  const double machine = MachineSpeedup(n);
  nlohmann::json j = {{"ms_per_episode", ms_per_episode},
                      {"simulated_s_per_episode", sim_seconds / o.episodes},
                      {"episodes", o.episodes},
                      {"settle_s", tc.settle},
                      {"trials", o.trials},
                      {"threads", n},
                      {"trials_per_s_1_thread", o.trials / wall1},
                      {"trials_per_s_n_threads", o.trials / walln},
                      {"speedup", speedup},
                      {"scaling_efficiency", speedup / n},
                      {"machine_speedup", machine},
                      {"scaling_vs_machine", speedup / machine},
                      {"same_result", e1.fitness == en.fitness}};
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("ksobi bench evaluate: %s\n", s.name.c_str());
  std::printf(
      "  one core: %.1f ms per episode (%.2f s simulated: %.1f s settle + skill + ball "
      "rolling)\n",
      ms_per_episode, sim_seconds / o.episodes, tc.settle);
  std::printf(
      "  %d trials: 1 thread %.2f trials/s, %d threads %.2f trials/s: speedup %.2f (%.0f %% of "
      "linear), same result %s\n",
      o.trials, o.trials / wall1, n, o.trials / walln, speedup, 100 * speedup / n,
      e1.fitness == en.fitness ? "yes" : "NO");
  std::printf(
      "  machine baseline: a pure arithmetic loop on %d threads runs %.2fx faster than on one; "
      "the evaluation reaches %.0f %% of that\n",
      n, machine, 100 * speedup / machine);
}

}  // namespace

void RegisterBenchEvaluate(CLI::App& bench) {
  auto o = std::make_shared<BenchEvaluateOpts>();

  CLI::App* cmd = bench.add_subcommand(
      "evaluate", "kick episode time (one core) and trial scaling over threads");
  cmd->add_option("--skill", o->skill, "skill to evaluate");
  cmd->add_option("--params", o->params, "parameter files for a .skl skill");
  cmd->add_option("--episodes", o->episodes, "episodes timed on one core")->check(kPositive);
  cmd->add_option("--trials", o->trials, "trials for the scaling measurement")->check(kPositive);
  cmd->add_option("--threads", o->threads, "threads for the scaling measurement (0: all cores)");
  cmd->add_option("--settle", o->settle, "seconds standing before the skill");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { RunBenchEvaluate(*o); });
}

}  // namespace ksobi::app
