// `ksobi optimize SKILL --reduced PARAMS.json ...`: CMA-ES over the reduced parameters of a
// skill, on threads or under MPI, with progress, statistics, the best skill and checkpoints

#include <mujoco/mujoco.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/format.h"
#include "ksobi/eval/kick_objective.h"
#include "ksobi/eval/mpi/mpi_backend.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/validation.h"
#include "ksobi/sim/simspark/simspark_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct OptimizeOpts {
  std::string skill_file, skill_name, reduced, fitness = "initial", out, resume,
                                               backend = "threads";
  std::vector<std::string> skill_params, validate_sims;
  SimOptions sim;
  int population = 0, generations = 50, trials = 1, threads = 0, type = 0, validate = 0;
  double sigma = 3.0, settle = skill::kDefaultSettle, max_fall_rate = 0.05, touch_weight = 1.0,
         ball_x = 0.0;
  uint64_t seed = 1;
  std::string restarts = "none";
  bool json = false;
};

nlohmann::json ToJson(const OptimizeOpts& o) {
  nlohmann::json j = {{"skill", o.skill_file},
                      {"skill_name", o.skill_name},
                      {"skill_params", o.skill_params},
                      {"reduced", o.reduced},
                      {"fitness", o.fitness},
                      {"population", o.population},
                      {"generations", o.generations},
                      {"trials", o.trials},
                      {"seed", o.seed},
                      {"sigma0", o.sigma},
                      {"settle", o.settle},
                      {"robot_type", o.type},
                      {"restarts", o.restarts},
                      {"validate", o.validate},
                      {"max_fall_rate", o.max_fall_rate},
                      {"touch_weight", o.touch_weight},
                      {"ball_x", o.ball_x}};
  j.update(o.sim.ToJson());
  j["validate_sim"] = o.validate_sims;
  return j;
}

void FromJson(const nlohmann::json& j, OptimizeOpts* o, bool keep_servers) {
  o->skill_file = j.at("skill");
  o->skill_name = j.at("skill_name");
  o->skill_params = j.at("skill_params").get<std::vector<std::string>>();
  o->reduced = j.at("reduced");
  o->fitness = j.at("fitness");
  o->population = j.at("population");
  o->generations = j.at("generations");
  o->trials = j.at("trials");
  o->seed = j.at("seed");
  o->sigma = j.at("sigma0");
  o->settle = j.at("settle");
  o->type = j.at("robot_type");
  o->restarts = j.at("restarts");
  o->validate = j.value("validate", 0);
  o->max_fall_rate = j.value("max_fall_rate", 0.05);
  o->sim.FromJson(j, keep_servers);
  o->validate_sims = j.value("validate_sim", std::vector<std::string>{});
  o->touch_weight = j.value("touch_weight", 1.0);
  o->ball_x = j.value("ball_x", 0.0);
}

}  // namespace

std::string RunSeedFile(const nlohmann::json& config, const std::string& run_dir,
                        const char* copy_key, const std::string& recorded) {
  return config.contains(copy_key) ? run_dir + "/" + config.at(copy_key).get<std::string>()
                                   : recorded;
}

namespace {

std::string Duration(double s) {
  char b[64];
  if (s < 120)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 7200)
    std::snprintf(b, sizeof b, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(b, sizeof b, "%.1fh", s / 3600);
  return b;
}

}  // namespace

void RegisterOptimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeOpts>();
  CLI::App* cmd =
      app.add_subcommand("optimize", "CMA-ES over a skill's reduced parameters (threads or MPI)");
  cmd->add_option("skill", o->skill_file, "seed skill");
  cmd->add_option("--skill", o->skill_name, "skill name in the file");
  cmd->add_option("--params", o->skill_params, "parameter files for a .skl skill");
  cmd->add_option("--reduced", o->reduced,
                  "parametrization from `ksobi reduce` (default: the default reduction)");
  cmd->add_option("--fitness", o->fitness, "initial | accuracy | air | touch");
  cmd->add_option("--touch-weight", o->touch_weight,
                  "touch fitness: 10 - W x the distance the ball moved (default 1)");
  cmd->add_option("--population", o->population, "lambda (0: CMA-ES default)");
  cmd->add_option("--generations", o->generations, "generations")->check(kPositive);
  cmd->add_option("--trials", o->trials, "trials per candidate (mean fitness)")->check(kPositive);
  cmd->add_option("--seed", o->seed, "seed of CMA-ES and of the trial noise");
  cmd->add_option("--sigma", o->sigma,
                  "initial step (deg for angles and yaw, cm for x/y, 10 ms for holds)");
  cmd->add_option("--settle", o->settle, "seconds standing before the skill");
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--ball-x", o->ball_x,
                  "x of the ball's spot (default 0, the centre spot; e.g. -10 so that no goal net "
                  "stops a long kick); "
                  "the fitness measures from it");
  cmd->add_option("--restarts", o->restarts, "none | ipop | bipop");
  cmd->add_option("--threads", o->threads, "worker threads (0: all cores)");
  cmd->add_option("--backend", o->backend, "threads | mpi (run under mpirun)")
      ->check(CLI::IsMember({"threads", "mpi"}));
  cmd->add_option("-o,--out", o->out, "run directory (default runs/optimize-<seed>)");
  cmd->add_option("--resume", o->resume,
                  "continue the run in this directory (its seeds are the run's copies; with "
                  "--generations N: up to N)");
  cmd->add_option("--validate", o->validate,
                  "after the run, evaluate the best candidate and the final mean on N fresh trials "
                  "and write chosen.json")
      ->check(kNonNegative);
  cmd->add_option("--max-fall-rate", o->max_fall_rate,
                  "with --validate: prefer options that fell in at most this fraction")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--json", o->json, "print one JSON object at the end");
  AddSimOptions(cmd, &o->sim, "worker thread");
  cmd->add_option("--validate-sim", o->validate_sims,
                  "with --validate: validate on this simspark:// server instead of the run's world "
                  "(e.g. an embedded "
                  "run's choice on rcssserver3d); repeat for several servers");
  cmd->callback([o, cmd] {
    OptimizeOpts opt = *o;
    std::string dir = opt.out;
    std::optional<bool> slot_executor;  // recorded by the run (resume)
    if (!opt.resume.empty()) {
      dir = opt.resume;
      const auto cfg = nlohmann::json::parse(eval::ReadRunConfig(dir));
      // a server's ports change between sessions: --sim given again names the run's servers now
      FromJson(cfg, &opt, cmd->count("--sim") > 0);
      // --resume alone finishes the run as configured; with --generations N it runs to N
      if (cmd->count("--generations") > 0) opt.generations = o->generations;
      if (cfg.contains(
              "skill_copy")) {  // the copy is one ksobi JSON skill: no name, no parameter files
        opt.skill_file = RunSeedFile(cfg, dir, "skill_copy", opt.skill_file);
        opt.skill_name.clear();
        opt.skill_params.clear();
        slot_executor = cfg.at("slot_executor").get<bool>();
      }
      opt.reduced = RunSeedFile(cfg, dir, "reduced_copy", opt.reduced);
    }
    if (opt.skill_file.empty())
      throw InputError("ksobi optimize", 0, "a seed skill is required (or --resume RUN_DIR)");
    if (dir.empty()) dir = "runs/optimize-" + std::to_string(opt.seed);
    const skill::Skill seed = skill::LoadSkill(opt.skill_file, opt.skill_name, opt.skill_params);
    const robot::NaoDescription nao = robot::MakeNao(opt.type);
    std::shared_ptr<const reduce::Parametrization> params;
    if (opt.reduced.empty()) {
      params = std::make_shared<const reduce::Parametrization>(
          reduce::Parametrization::Build(seed, nao, {}));
    } else {
      params = std::make_shared<const reduce::Parametrization>(
          reduce::Parametrization::FromJson(ReadFile(opt.reduced), opt.reduced, seed, nao));
    }
    eval::KickObjectiveConfig kc;
    kc.fitness.name = opt.fitness;
    kc.fitness.touch_weight = opt.touch_weight;
    if (const auto e = kc.fitness.Validate(); !e.empty()) throw InputError("--fitness", 0, e);
    kc.task.settle = opt.settle;
    kc.task.ball_x = opt.ball_x;
    if (const auto e = kc.task.Validate(); !e.empty()) throw InputError("--ball-x", 0, e);
    kc.task.slot_executor =
        slot_executor ? *slot_executor : skill::UsesSlotExecutor(opt.skill_file, seed);
    kc.trials = opt.trials;
    const eval::KickObjective objective(params, kc);
    const std::vector<sim::SimsparkAddress> servers = opt.sim.Servers();
    if (!opt.validate_sims.empty()) {  // checked before the run, not after it
      if (sim::ParseSimOption(opt.validate_sims, "--validate-sim").empty()) {
        throw InputError("--validate-sim", 0, "expected simspark://HOST:PORT[,MONITOR_PORT]");
      }
      if (opt.validate == 0)
        throw InputError("--validate-sim", 0, "needs --validate N (the validation trials)");
    }
    // the run's worlds (embedded, or one connection per --sim server), for the validation too
    const task::WorldFactory worlds = opt.sim.Factory(opt.type);
    eval::WorkerFactory workers = objective.Factory(worlds);
    if (!servers.empty()) {
      if (opt.backend == "mpi")
        throw InputError("--sim", 0, "a simspark:// world runs with --backend threads");
      // a server hosts one episode at a time: one worker thread per server
      if (opt.threads != 0 && opt.threads != static_cast<int>(servers.size()) && !opt.json) {
        std::fprintf(stderr,
                     "ksobi optimize: --threads %d ignored: one worker per --sim server (%zu)\n",
                     opt.threads, servers.size());
      }
      opt.threads = static_cast<int>(servers.size());
    }
    eval::OptimizeConfig oc;
    oc.population = opt.population;
    oc.generations = opt.generations;
    oc.sigma0 = opt.sigma;
    oc.seed = opt.seed;
    oc.restarts = opt.restarts;
    if (const auto e = oc.Validate(); !e.empty()) throw InputError("ksobi optimize", 0, e);

    std::unique_ptr<eval::MpiSession> mpi;
    std::unique_ptr<eval::Backend> backend;
    if (opt.backend == "mpi") {
      mpi = std::make_unique<eval::MpiSession>(nullptr, nullptr);
      if (mpi->rank() != 0) {
        eval::RunMpiWorker(workers);
        return;
      }
      backend = eval::MakeMpiBackend(workers);
    } else {
      backend = eval::MakeThreadBackend(workers, opt.threads);
    }
    nlohmann::json resolved = ToJson(opt);
    resolved["parameters"] = params->size();
    resolved["backend"] = backend->name();
    resolved["workers"] = backend->workers();
    resolved["mujoco_version"] = mj_versionString();
    resolved["ksobi_version"] = KSOBI_VERSION;
    std::unique_ptr<eval::OptimizationRun> run;
    if (!opt.resume.empty()) {
      run = eval::OptimizationRun::Resume(objective, *backend, oc, dir);
    } else {
      // copies of the seed (and its reduction) as the run saw them, read back by --resume
      resolved["skill_copy"] = "seed.json";
      resolved["slot_executor"] = kc.task.slot_executor;
      if (!opt.reduced.empty()) resolved["reduced_copy"] = "seed_reduced.json";
      run = std::make_unique<eval::OptimizationRun>(objective, *backend, oc, dir,
                                                    resolved.dump(1) + "\n");
      skill::SaveSkills(dir + "/seed.json", {seed});
      if (!opt.reduced.empty()) WriteFileAtomic(dir + "/seed_reduced.json", ReadFile(opt.reduced));
    }
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    if (!opt.json) {
      std::fprintf(stderr,
                   "ksobi optimize: %s, %d parameters, fitness %s, %d trial(s) per candidate, %s x "
                   "%d, run %s\n",
                   seed.name.c_str(), params->size(), opt.fitness.c_str(), opt.trials,
                   backend->name().c_str(), backend->workers(), dir.c_str());
    }
    const auto t0 = std::chrono::steady_clock::now();
    int64_t first_gen = -1;
    const eval::RunSummary s = run->Run(
        [&](const eval::GenerationStats& st, int total) {
          if (first_gen < 0) first_gen = st.generation - 1;
          const double el =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double per = el / std::max<int64_t>(1, st.generation - first_gen);
          if (!opt.json) {
            std::fprintf(stderr,
                         "gen %4lld/%d  best %8.3f  so far %8.3f  mean %8.3f  fail %3d  sigma "
                         "%6.3f  %6.1f evals/s  ETA %s\n",
                         static_cast<long long>(st.generation), total, st.best,
                         std::isfinite(st.best_so_far) ? st.best_so_far : -1.0, st.mean,
                         st.failures, st.sigma, st.evals_per_s,
                         Duration(per * (total - st.generation)).c_str());
          }
        },
        &g_stop);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    nlohmann::json j = {{"run_dir", dir},
                        {"generations", s.generations},
                        {"evaluations", s.evaluations},
                        {"best_fitness", s.best_fitness},
                        {"reason", s.reason},
                        {"interrupted", s.interrupted},
                        {"best_skill", dir + "/best.json"},
                        {"seed", opt.seed},
                        {"parameters", params->size()}};
    // every evaluation failed: there is no best candidate (and no best.json)
    const bool has_best = std::isfinite(s.best_fitness);
    if (!has_best) j["best_skill"] = nullptr;
    if (opt.validate > 0 && !s.interrupted) {
      // the best single evaluation vs the final mean, on fresh trials (eval/validation.h)
      // the run's network worlds hang up first: a server hosts one agent's episode at a time
      if (!servers.empty()) {
        run.reset();
        backend.reset();
      }
      std::vector<eval::ValidationOption> options;
      if (std::filesystem::exists(dir + "/best.json"))
        options.push_back({"best", skill::LoadSkill(dir + "/best.json")});
      skill::Skill ms;
      task::StartPose mp;
      std::string error;
      if (objective.Decode(s.mean_x, &ms, &mp, &error)) {
        skill::SetStartPose(&ms, mp.dx, mp.dy, mp.yaw);
        if (kc.task.slot_executor) ms.metadata[skill::kMetaExecutor] = "slot";
        eval::MarkAsFinalMean(opt.fitness, s.generations, opt.seed, &ms);
        options.push_back({"mean", ms});
      }
      if (!options.empty()) {
        task::KickTaskConfig tc = kc.task;
        task::AdaptTaskToFitness(kc.fitness, &tc);
        task::WorldFactory wf = worlds;
        const uint64_t vseed =
            task::TrialSeed(opt.seed ^ 0x76616c6964ull, 0);  // independent of the run's trials
        int threads = opt.threads > 0
                          ? opt.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        if (!opt.validate_sims.empty()) {  // one worker per validation server
          SimOptions vs = opt.sim;
          vs.sims = opt.validate_sims;
          threads = static_cast<int>(vs.Servers().size());
          wf = vs.NetworkFactory(opt.type);
          j["validation_sim"] = opt.validate_sims;
        }
        const eval::ValidationChoice c =
            eval::ChooseByValidation(wf, task::KickTask(tc), kc.fitness, options, opt.validate,
                                     vseed, threads, opt.max_fall_rate);
        skill::Skill chosen = options[c.chosen].skill;
        chosen.metadata["chosen_from"] = options[c.chosen].label;
        skill::SaveSkills(dir + "/chosen.json", {chosen});
        WriteFileAtomic(dir + "/validation.json", c.ToJson(opt.max_fall_rate, vseed));
        j["chosen_skill"] = dir + "/chosen.json";
        j["chosen_from"] = options[c.chosen].label;
        j["validation"] = nlohmann::json::parse(c.ToJson(opt.max_fall_rate, vseed));
        if (!opt.json) {
          for (const auto& v : c.results) {
            std::fprintf(stderr,
                         "validation of the %s over %d trials: fitness %.3f, fall rate %.1f %%\n",
                         v.label.c_str(), v.trials, v.fitness, 100 * v.fall_rate);
          }
          std::fprintf(stderr, "chosen: the %s, %s/chosen.json\n", options[c.chosen].label.c_str(),
                       dir.c_str());
        }
      }
    }
    if (opt.json)
      std::printf("%s\n", j.dump().c_str());
    else if (!has_best)
      std::fprintf(
          stderr,
          "%s after %lld generations, %lld evaluations: every candidate failed, no best skill\n",
          s.reason.c_str(), static_cast<long long>(s.generations),
          static_cast<long long>(s.evaluations));
    else
      std::fprintf(stderr,
                   "%s after %lld generations, %lld evaluations: best fitness %.3f, best skill "
                   "%s/best.json\n",
                   s.reason.c_str(), static_cast<long long>(s.generations),
                   static_cast<long long>(s.evaluations), s.best_fitness, dir.c_str());
  });
}

}  // namespace ksobi::app
