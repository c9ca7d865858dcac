// `ksobi kickoff optimize|evaluate`: the two-agent kick-off (thesis 5.5-5.6): the joint
// CMA-ES optimization of toucher, kicker and the kicker's delay, and the goal rate against
// opponent formations (the Table 3 analogue)

#include <mujoco/mujoco.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "ksobi/behavior/kickoff_objective.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "verbs.h"

namespace ksobi::app {
namespace {

std::atomic<bool> g_kickoff_stop{false};
void OnKickoffSignal(int) { g_kickoff_stop = true; }

// the kick-off episode's settle and the fitness's goal bonus, as both verbs take them
void AddEpisodeOptions(CLI::App* cmd, double* settle, double* goal_bonus,
                       double* goal_time_weight) {
  cmd->add_option("--settle", *settle,
                  "s standing at the start poses before the kick-off (default 3)")
      ->check(kNonNegative);
  cmd->add_option("--goal-bonus", *goal_bonus,
                  "kickoff fitness: added for a legal goal (default 0, the thesis's formula)");
  cmd->add_option("--goal-time-weight", *goal_time_weight,
                  "kickoff fitness: subtracted from a legal goal's fitness per s from the first "
                  "touch to the goal (default 0, the thesis's formula)")
      ->check(kNonNegative);
}

const std::string kData = KSOBI_DATA_DIR;

// the default players: optimized kickoff skills if shipped, else toucher + learned kick
std::string DefaultToucher() {
  const std::string k = kData + "/skills/kickoff_toucher.json";
  return std::filesystem::exists(k) ? k : kData + "/skills/toucher.json";
}
std::string DefaultKicker() {
  const std::string k = kData + "/skills/kickoff_kicker.json";
  return std::filesystem::exists(k) ? k : kData + "/skills/learned_kick.json";
}

nlohmann::json Num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json EvalJson(const task::KickoffEvaluation& e, const std::string& formation) {
  std::vector<double> xs, air, tgoal;
  for (const auto& t : e.per_trial) {
    if (t.result.failure == task::KickoffFailure::kNone) {
      xs.push_back(t.result.ball_final.x());
      air.push_back(t.result.air_distance);
    }
    if (t.result.goal) tgoal.push_back(t.result.time_to_goal);
  }
  nlohmann::json per = nlohmann::json::array();
  for (const auto& t : e.per_trial) {
    const task::KickoffResult& r = t.result;
    per.push_back({{"seed", t.seed},
                   {"fitness", t.fitness},
                   {"failure", std::string(task::KickoffFailureName(r.failure))},
                   {"failed_robot", r.failed_robot == task::kToucher  ? "toucher"
                                    : r.failed_robot == task::kKicker ? "kicker"
                                                                      : ""},
                   {"detail", r.detail},
                   {"end", r.end},
                   {"goal", r.goal},
                   {"ball_final", {r.ball_final.x(), r.ball_final.y()}},
                   {"air_distance", r.air_distance},
                   {"toucher_touch_s", r.toucher_touch_time},
                   {"kicker_touch_s", r.kicker_touch_time},
                   {"time_to_goal_s", r.time_to_goal}});
  }
  return {{"formation", formation},
          {"trials", e.trials},
          {"goals", e.goals},
          {"goal_rate", e.goal_rate},
          {"goals_disallowed", e.goals_disallowed},
          {"mean_time_to_goal_s", Num(e.mean_time_to_goal)},
          {"mean_time_touch_to_goal_s", Num(e.mean_time_touch_to_goal)},
          {"fitness", e.fitness},
          {"failures", e.failures},
          {"failure_counts", e.failure_counts},
          {"mean_ball_x", Num(e.mean_ball_x)},
          {"sd_ball_x", Num(e.sd_ball_x)},
          {"mean_air_distance", Num(e.mean_air_distance)},
          {"ball_x", xs},
          {"air_distance", air},
          {"seed", e.seed},
          {"per_trial", per}};
}

struct Players {
  skill::Skill toucher, kicker;
  task::KickoffPlayers view;
};

void LoadPlayers(const std::string& toucher, const std::string& kicker, double delay,
                 double toucher_delay, Players* p) {
  p->toucher = skill::LoadSkill(toucher);
  p->kicker = skill::LoadSkill(kicker);
  if (skill::UsesSlotExecutor(toucher, p->toucher) || skill::UsesSlotExecutor(kicker, p->kicker)) {
    throw InputError("ksobi kickoff", 0,
                     "the kickoff runs keyframe skills only (no slot-executor .xml)");
  }
  p->view.toucher = &p->toucher;
  p->view.kicker = &p->kicker;
  p->view.toucher_start = task::SkillStartPose(p->toucher);
  p->view.kicker_start = task::SkillStartPose(p->kicker);
  p->view.kicker_delay = std::isfinite(delay) ? delay : behavior::SkillKickoffDelay(p->kicker);
  p->view.toucher_delay =
      std::isfinite(toucher_delay) ? toucher_delay : behavior::SkillKickoffDelay(p->toucher);
}

}  // namespace

nlohmann::json EvaluateKickoffTable(const KickoffEvalOptions& o) {
  Players p;
  LoadPlayers(o.toucher.empty() ? DefaultToucher() : o.toucher,
              o.kicker.empty() ? DefaultKicker() : o.kicker, o.delay, o.toucher_delay, &p);
  // "" = no opponents, "all" = every shipped formation, else a file
  std::vector<std::string> files;
  if (o.formation == "all")
    files = task::FormationFiles(kData + "/formations");
  else if (!o.formation.empty() && o.formation != "none")
    files = {o.formation};
  task::KickoffTaskConfig tc;
  tc.server_rule = o.server_rule;
  tc.settle = o.settle;
  tc.toucher_min_move = o.toucher_min_move;
  if (const auto e = tc.Validate(); !e.empty()) throw InputError("ksobi kickoff evaluate", 0, e);
  const task::KickoffTask task(tc);
  task::KickoffFitnessConfig fc;
  fc.goal_bonus = o.goal_bonus;
  fc.goal_time_weight = o.goal_time_weight;
  nlohmann::json j;
  auto run = [&](const task::Formation* f, const std::string& label) {
    // on servers: one agent connection per player, one worker per server
    const task::WorldFactory wf = o.sim.Factory(task::KickoffScene(f));
    const int threads =
        o.sim.Servers().empty() ? o.threads : static_cast<int>(o.sim.Servers().size());
    const auto t0 = std::chrono::steady_clock::now();
    const task::KickoffEvaluation e =
        task::EvaluateKickoff(wf, task, fc, p.view, f, o.trials, o.seed, threads);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o.json) {
      std::fprintf(stderr,
                   "%-16s %3d trials: goals %3d (%5.1f %%), disallowed %d, failures %d, ball x "
                   "%.2f m, %.1f s\n",
                   label.c_str(), e.trials, e.goals, 100 * e.goal_rate, e.goals_disallowed,
                   e.failures, std::isfinite(e.mean_ball_x) ? e.mean_ball_x : -1.0, s);
    }
    return EvalJson(e, label);
  };
  // load every formation first: a malformed file fails before anything runs
  std::vector<task::Formation> formations;
  for (const auto& file : files) formations.push_back(task::LoadFormation(file));
  j = run(nullptr, "none");
  if (!formations.empty()) {
    j["formations"] = nlohmann::json::array();
    for (const auto& f : formations) j["formations"].push_back(run(&f, f.name));
  }
  j["toucher"] = o.toucher.empty() ? DefaultToucher() : o.toucher;
  j["kicker"] = o.kicker.empty() ? DefaultKicker() : o.kicker;
  j["kicker_delay_s"] = p.view.kicker_delay;
  j["toucher_delay_s"] = p.view.toucher_delay;
  j["rule"] = o.server_rule ? "server" : "2014";
  j["settle_s"] = o.settle;
  j["goal_bonus"] = o.goal_bonus;
  j["goal_time_weight"] = o.goal_time_weight;
  j["sim"] = o.sim.Servers().empty() ? nlohmann::json("embedded") : nlohmann::json(o.sim.sims);
  j["physics"] = o.sim.physics;
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    WriteFileAtomic(o.out + "/kickoff_eval.json", j.dump(1) + "\n");
  }
  return j;
}

namespace {

struct OptOpts {
  std::string toucher, kicker, kicker_reduced, out, resume;
  int population = 8, generations = 5, trials = 1, threads = 1, last_frame = -1;
  double sigma = 2.0, delay0 = std::nan(""), delay_min = 0.0, delay_max = 3.0, toucher_step = 1.0;
  double settle = task::KickoffTaskConfig{}.settle, goal_bonus = 0.0, goal_time_weight = 0.0;
  double halfway_margin = 0.0, toucher_min_move = 0.0;
  uint64_t seed = 1;
  bool fixed_toucher = false, json = false;
  SimOptions sim;           ///< the world: embedded (with --physics) or rcssserver3d servers
  bool sims_given = false;  ///< --sim on the command line (with --resume: replaces the run's)
  bool generations_given =
      false;  ///< --generations on the command line (with --resume: extend the run to it)
};

nlohmann::json ToJson(const OptOpts& o) {
  nlohmann::json j = {{"toucher", o.toucher},
                      {"kicker", o.kicker},
                      {"population", o.population},
                      {"generations", o.generations},
                      {"trials", o.trials},
                      {"seed", o.seed},
                      {"sigma0", o.sigma},
                      {"delay0", Num(o.delay0)},
                      {"delay_min", o.delay_min},
                      {"delay_max", o.delay_max},
                      {"kicker_last_frame", o.last_frame},
                      {"kicker_reduced", o.kicker_reduced},
                      {"toucher_step", o.toucher_step},
                      {"settle", o.settle},
                      {"goal_bonus", o.goal_bonus},
                      {"goal_time_weight", o.goal_time_weight},
                      {"halfway_margin", o.halfway_margin},
                      {"toucher_min_move", o.toucher_min_move},
                      {"fixed_toucher", o.fixed_toucher}};
  j.update(o.sim.ToJson());
  return j;
}

void RunOptimize(OptOpts o) {
  std::string dir = o.out;
  if (!o.resume.empty()) {
    dir = o.resume;
    const auto j = nlohmann::json::parse(eval::ReadRunConfig(dir));
    const int generations = o.generations;
    o.toucher = RunSeedFile(j, dir, "toucher_copy", j.at("toucher").get<std::string>());
    o.kicker = RunSeedFile(j, dir, "kicker_copy", j.at("kicker").get<std::string>());
    o.population = j.at("population");
    o.trials = j.at("trials");
    o.seed = j.at("seed");
    o.sigma = j.at("sigma0");
    o.delay0 = j.at("delay0").is_null() ? std::nan("") : j.at("delay0").get<double>();
    o.delay_min = j.value("delay_min", 0.0);
    o.delay_max = j.at("delay_max");
    o.toucher_step = j.value("toucher_step", 1.0);
    o.settle = j.value("settle", 1.0);  // runs before the setting existed used 1 s
    o.goal_bonus = j.value("goal_bonus", 0.0);
    o.goal_time_weight = j.value("goal_time_weight", 0.0);
    o.halfway_margin = j.value("halfway_margin", 0.0);
    o.toucher_min_move = j.value("toucher_min_move", 0.0);
    o.fixed_toucher = j.value("fixed_toucher", false);
    o.sim.FromJson(j, o.sims_given);  // --sim given again: the run's servers now
    o.last_frame = j.at("kicker_last_frame");
    o.kicker_reduced =
        RunSeedFile(j, dir, "kicker_reduced_copy", j.value("kicker_reduced", std::string()));
    // --resume alone finishes the run as configured; with --generations N it runs to N
    o.generations = o.generations_given ? generations : j.at("generations").get<int>();
  }
  if (o.toucher.empty()) o.toucher = kData + "/skills/toucher.json";
  if (o.kicker.empty()) o.kicker = kData + "/skills/learned_kick.json";
  if (dir.empty()) dir = "runs/kickoff-" + std::to_string(o.seed);
  // the players' worlds: embedded with --physics, or one connection per player per --sim server
  const sim::SceneConfig scene = task::KickoffScene(nullptr);
  const task::WorldFactory worlds = o.sim.Factory(scene);
  const robot::NaoDescription nao = robot::MakeNao(scene.robots.at(0).type);
  const skill::Skill ts = skill::LoadSkill(o.toucher), ks = skill::LoadSkill(o.kicker);
  reduce::ReductionConfig kr;
  // default: the kicker's kick keyframe + 10 (the recovery frozen, as in the demo)
  kr.last_keyframe = o.last_frame >= 0 ? o.last_frame : reduce::LastKeyframeAfterKick(ks, 10);
  auto tp =
      std::make_shared<const reduce::Parametrization>(reduce::Parametrization::Build(ts, nao, {}));
  auto kp = std::make_shared<const reduce::Parametrization>(
      o.kicker_reduced.empty() ? reduce::Parametrization::Build(ks, nao, kr)
                               : reduce::Parametrization::FromJson(ReadFile(o.kicker_reduced),
                                                                   o.kicker_reduced, ks, nao));
  behavior::KickoffObjectiveConfig kc;
  kc.trials = o.trials;
  kc.delay0 = std::isfinite(o.delay0) ? o.delay0 : behavior::SkillKickoffDelay(ks);
  kc.delay_min = std::min(o.delay_min, kc.delay0);
  kc.delay_max = o.delay_max;
  kc.toucher_step = o.toucher_step;
  kc.optimize_toucher = !o.fixed_toucher;
  kc.task.settle = o.settle;
  kc.task.halfway_margin = o.halfway_margin;
  kc.task.toucher_min_move = o.toucher_min_move;
  kc.fitness.goal_bonus = o.goal_bonus;
  kc.fitness.goal_time_weight = o.goal_time_weight;
  const behavior::KickoffObjective objective(tp, kp, kc);
  // on rcssserver3d: one worker per server, each with an agent connection per player
  const bool network = !o.sim.Servers().empty();
  auto backend = eval::MakeThreadBackend(
      objective.Factory(worlds), network ? static_cast<int>(o.sim.Servers().size()) : o.threads);
  eval::OptimizeConfig oc;
  oc.population = o.population;
  oc.generations = o.generations;
  oc.sigma0 = o.sigma;
  oc.seed = o.seed;
  if (const auto e = oc.Validate(); !e.empty()) throw InputError("ksobi kickoff optimize", 0, e);
  nlohmann::json resolved = ToJson(o);
  resolved["parameters"] = objective.size();
  resolved["toucher_parameters"] = objective.toucher_size();
  resolved["kicker_parameters"] = kp->size();
  resolved["fitness"] = "kickoff";
  resolved["mujoco_version"] = mj_versionString();
  resolved["ksobi_version"] = KSOBI_VERSION;
  std::unique_ptr<eval::OptimizationRun> run;
  if (!o.resume.empty()) {
    run = eval::OptimizationRun::Resume(objective, *backend, oc, dir);
  } else {
    // copies of the seeds as the run saw them, read back by --resume
    resolved["toucher_copy"] = "seed_toucher.json";
    resolved["kicker_copy"] = "seed_kicker.json";
    if (!o.kicker_reduced.empty()) resolved["kicker_reduced_copy"] = "seed_kicker_reduced.json";
    run = std::make_unique<eval::OptimizationRun>(objective, *backend, oc, dir,
                                                  resolved.dump(1) + "\n");
    skill::SaveSkills(dir + "/seed_toucher.json", {ts});
    skill::SaveSkills(dir + "/seed_kicker.json", {ks});
    if (!o.kicker_reduced.empty()) {
      WriteFileAtomic(dir + "/seed_kicker_reduced.json", ReadFile(o.kicker_reduced));
    }
  }
  if (!o.json) {
    std::fprintf(stderr,
                 "ksobi kickoff optimize: %d parameters (toucher %d, kicker %d, delay 1), %d "
                 "trial(s), run %s\n",
                 objective.size(), objective.toucher_size(), kp->size(), o.trials, dir.c_str());
  }
  std::signal(SIGINT, OnKickoffSignal);
  std::signal(SIGTERM, OnKickoffSignal);
  const auto t0 = std::chrono::steady_clock::now();
  int64_t first = -1;
  const eval::RunSummary s = run->Run(
      [&](const eval::GenerationStats& st, int total) {
        if (first < 0) first = st.generation - 1;
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta =
            el / std::max<int64_t>(1, st.generation - first) * (total - st.generation);
        if (!o.json) {
          std::fprintf(stderr,
                       "gen %4lld/%d  best %8.3f  so far %8.3f  mean %8.3f  fail %3d  %5.2f "
                       "evals/s  ETA %.0fs\n",
                       static_cast<long long>(st.generation), total, st.best,
                       std::isfinite(st.best_so_far) ? st.best_so_far : -1.0, st.mean, st.failures,
                       st.evals_per_s, eta);
        }
      },
      &g_kickoff_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  // the final mean too (the recommendation under noise)
  behavior::KickoffCandidate mean;
  std::string error;
  if (objective.Decode(s.mean_x, &mean, &error)) {
    behavior::SaveCandidate(
        mean, dir + "/mean_toucher.json", dir + "/mean_kicker.json",
        [&](skill::Skill* sk) { eval::MarkAsFinalMean("kickoff", s.generations, o.seed, sk); });
  }
  nlohmann::json j = {{"run_dir", dir},
                      {"generations", s.generations},
                      {"evaluations", s.evaluations},
                      {"best_fitness", Num(s.best_fitness)},
                      {"reason", s.reason},
                      {"interrupted", s.interrupted},
                      {"best_toucher", dir + "/best_toucher.json"},
                      {"best_kicker", dir + "/best_kicker.json"},
                      {"seed", o.seed},
                      {"parameters", objective.size()}};
  // every evaluation failed: there is no best candidate (and no best_*.json)
  const bool has_best = std::isfinite(s.best_fitness);
  if (!has_best) j["best_toucher"] = j["best_kicker"] = nullptr;
  if (o.json)
    std::printf("%s\n", j.dump().c_str());
  else if (!has_best)
    std::fprintf(stderr,
                 "%s after %lld generations: every candidate failed, no best pair (the final mean: "
                 "%s/mean_*.json)\n",
                 s.reason.c_str(), static_cast<long long>(s.generations), dir.c_str());
  else
    std::fprintf(
        stderr,
        "%s after %lld generations: best fitness %.3f (%s/best_toucher.json, best_kicker.json)\n",
        s.reason.c_str(), static_cast<long long>(s.generations), s.best_fitness, dir.c_str());
}

}  // namespace

void RegisterKickoff(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "kickoff", "the two-agent kick-off: joint optimization and goal rates vs formations");
  cmd->require_subcommand(1);

  auto e = std::make_shared<KickoffEvalOptions>();
  CLI::App* ev = cmd->add_subcommand(
      "evaluate", "goal rate of a toucher + kicker pair, alone and against formations");
  ev->add_option("--toucher", e->toucher,
                 "toucher skill (default: data/skills/kickoff_toucher.json or toucher.json)");
  ev->add_option("--kicker", e->kicker,
                 "kicker skill (default: data/skills/kickoff_kicker.json or learned_kick.json)");
  ev->add_option("--formation", e->formation,
                 "opponent formation file, or `all` (data/formations/*.json)");
  ev->add_option("--trials", e->trials, "trials per formation")->check(kPositive);
  ev->add_option("--seed", e->seed, "seed of the trial noise");
  ev->add_option("--threads", e->threads, "worker threads")->check(kPositive);
  ev->add_option("--delay", e->delay,
                 "kicker start delay after the kick-off, s; negative: it starts that long before, "
                 "in BeforeKickOff (default: kicker metadata, else 0)");
  ev->add_option("--toucher-delay", e->toucher_delay,
                 "toucher start delay after the kick-off, s; negative: before it (default: toucher "
                 "metadata, else 0)");
  AddEpisodeOptions(ev, &e->settle, &e->goal_bonus, &e->goal_time_weight);
  ev->add_flag("--server-rule", e->server_rule,
               "the current server's kick-off goal rule instead of the 2014 one");
  ev->add_option("--toucher-min-move", e->toucher_min_move,
                 "m the ball must have moved from its spot when the kicker first touches it, "
                 "else the toucher missed (default 0: any touch counts)")
      ->check(CLI::Range(0.0, 1.0));
  ev->add_option("-o,--out", e->out, "write DIR/kickoff_eval.json (for the report)");
  ev->add_flag("--json", e->json, "print one JSON object");
  AddSimOptions(ev, &e->sim);
  ev->callback([e] {
    const nlohmann::json j = EvaluateKickoffTable(*e);
    if (e->json) std::printf("%s\n", j.dump().c_str());
  });

  auto o = std::make_shared<OptOpts>();
  CLI::App* op = cmd->add_subcommand(
      "optimize", "CMA-ES over toucher + kicker parameters + the kicker's delay");
  op->add_option("--toucher", o->toucher, "toucher seed (default data/skills/toucher.json)");
  op->add_option("--kicker", o->kicker, "kicker seed (default data/skills/learned_kick.json)");
  op->add_option("--population", o->population, "lambda")->check(CLI::Range(2, 100000));
  op->add_option("--generations", o->generations, "generations")->check(kPositive);
  op->add_option("--trials", o->trials, "trials per candidate")->check(kPositive);
  op->add_option("--seed", o->seed, "seed of CMA-ES and of the trial noise");
  op->add_option("--sigma", o->sigma, "initial step (deg, cm, 10 ms, 0.1 s for the delay)");
  op->add_option("--delay", o->delay0,
                 "start value of the kicker delay, s; negative: before the kick-off (default: the "
                 "kicker's metadata, else 0)");
  op->add_option("--delay-min", o->delay_min,
                 "lower bound of the kicker delay, s (at most the start value)");
  op->add_option("--delay-max", o->delay_max, "upper bound of the kicker delay, s");
  op->add_option("--kicker-last-frame", o->last_frame,
                 "kicker keyframes after this one are frozen (default: its kick keyframe + 10)");
  op->add_option("--kicker-reduced", o->kicker_reduced,
                 "the kicker's parametrization from `ksobi reduce` (instead of the default "
                 "reduction with --kicker-last-frame)");
  op->add_option(
        "--toucher-step", o->toucher_step,
        "the toucher's step relative to the kicker's (default 1; e.g. 0.1 for a small graze)")
      ->check(kPositive);
  op->add_flag("--fixed-toucher", o->fixed_toucher,
               "do not optimize the toucher: fit the kicker and the delay to it");
  AddEpisodeOptions(op, &o->settle, &o->goal_bonus, &o->goal_time_weight);
  op->add_option("--halfway-margin", o->halfway_margin,
                 "m: a player counts as in the opponent half already this far behind the halfway "
                 "line while the candidates are scored (default 0, the server's line)")
      ->check(kNonNegative);
  op->add_option("--toucher-min-move", o->toucher_min_move,
                 "m the ball must have moved from its spot when the kicker first touches it, "
                 "else the toucher missed (default 0: any touch counts)")
      ->check(CLI::Range(0.0, 1.0));
  op->add_option("--threads", o->threads, "worker threads");
  op->add_option("-o,--out", o->out, "run directory (default runs/kickoff-<seed>)");
  op->add_option("--resume", o->resume,
                 "continue the run in this directory (its seeds are the run's copies; with "
                 "--generations N: up to N)");
  op->add_flag("--json", o->json, "print one JSON object at the end");
  AddSimOptions(op, &o->sim);
  op->callback([o, op] {
    OptOpts run = *o;
    run.generations_given = op->count("--generations") > 0;
    run.sims_given = op->count("--sim") > 0;
    RunOptimize(run);
  });
}

}  // namespace ksobi::app
