// `ksobi kickoff optimize|evaluate`: the two-agent kick-off (thesis 5.5-5.6), the joint CMA-ES
// optimization of toucher, kicker and the kicker's delay, and the goal rates against opponent
// formations (the Table 3 analogue); the flags map onto learn's configurations

#include <cstdio>
#include <filesystem>

#include "ksobi/learn/kickoff_run.h"
#include "ksobi/task/formation.h"
#include "verbs.h"

namespace ksobi::app {
namespace {

const std::string kData = KSOBI_DATA_DIR;

// the kick-off episode's settle and the fitness's goal bonus, as both verbs take them
void AddEpisodeOptions(CLI::App* cmd, task::KickoffTaskConfig* task,
                       task::KickoffFitnessConfig* fitness) {
  cmd->add_option("--settle", task->settle, "s standing at the start poses before the kick-off")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--goal-bonus", fitness->goal_bonus,
                  "kickoff fitness: added for a legal goal (0: the thesis's formula)")
      ->capture_default_str();
  cmd->add_option("--goal-time-weight", fitness->goal_time_weight,
                  "kickoff fitness: subtracted from a legal goal's fitness per s from the first "
                  "touch to the goal (0: the thesis's formula)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--toucher-min-move", task->toucher_min_move,
                  "m the ball must have moved from its spot when the kicker first touches it, "
                  "else the toucher missed (0: any touch counts)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
}

// the default players: the optimized kick-off skills if shipped, else toucher + learned kick
std::string DefaultPlayer(const char* optimized, const char* fallback) {
  const std::string k = kData + "/skills/" + optimized;
  return std::filesystem::exists(k) ? k : kData + "/skills/" + fallback;
}

struct EvalOpts {
  learn::KickoffEvalConfig eval;
  std::string formation;  ///< "" / "none": no opponents only; "all": the shipped ones; a file
  bool json = false;
};

struct OptOpts {
  learn::KickoffRunConfig run;
  std::string out, resume;
  bool fixed_toucher = false, json = false, or_resume = false;
};

// the run's configuration as the options give it (the default seeds filled in)
learn::KickoffRunConfig GivenRun(const OptOpts& o) {
  learn::KickoffRunConfig c = o.run;
  c.objective.optimize_toucher = !o.fixed_toucher;
  if (c.toucher.empty()) c.toucher = kData + "/skills/toucher.json";
  if (c.kicker.empty()) c.kicker = kData + "/skills/learned_kick.json";
  return c;
}

void RegisterEvaluate(CLI::App* cmd) {
  auto e = std::make_shared<EvalOpts>();
  learn::KickoffEvalConfig& c = e->eval;
  CLI::App* ev = cmd->add_subcommand(
      "evaluate", "goal rate of a toucher + kicker pair, alone and against formations");
  ev->add_option("--toucher", c.toucher,
                 "toucher skill (default: data/skills/kickoff_toucher.json or toucher.json)");
  ev->add_option("--kicker", c.kicker,
                 "kicker skill (default: data/skills/kickoff_kicker.json or learned_kick.json)");
  ev->add_option("--params", c.skill_params, "parameter files for .skl skills");
  ev->add_option("--formation", e->formation,
                 "opponent formation file, or `all` (data/formations/*.json)");
  ev->add_option("--trials", c.trials, "trials per formation")
      ->check(kPositive)
      ->capture_default_str();
  ev->add_option("--seed", c.seed, "seed of the trial noise")->capture_default_str();
  ev->add_option("--threads", c.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  ev->add_option("--delay", c.delay,
                 "kicker start delay after the kick-off, s; negative: it starts that long before, "
                 "in BeforeKickOff (default: kicker metadata, else 0)");
  ev->add_option("--toucher-delay", c.toucher_delay,
                 "toucher start delay after the kick-off, s; negative: before it (default: toucher "
                 "metadata, else 0)");
  AddEpisodeOptions(ev, &c.task, &c.fitness);
  ev->add_flag("--server-rule", c.task.server_rule,
               "the current server's kick-off goal rule instead of the 2014 one");
  ev->add_option("-o,--out", c.out, "write DIR/kickoff_eval.json (for the report)");
  ev->add_flag("--json", e->json, "print one JSON object");
  AddSimOptions(ev, &c.world);
  ev->callback([e] {
    learn::KickoffEvalConfig c = e->eval;
    if (c.toucher.empty()) c.toucher = DefaultPlayer("kickoff_toucher.json", "toucher.json");
    if (c.kicker.empty()) c.kicker = DefaultPlayer("kickoff_kicker.json", "learned_kick.json");
    if (e->formation == "all")
      c.formations = task::FormationFiles(kData + "/formations");
    else if (!e->formation.empty() && e->formation != "none")
      c.formations = {e->formation};
    const nlohmann::json j =
        learn::EvaluateKickoffTable(c, ConsoleControl("kickoff evaluate", e->json, nullptr));
    if (e->json) std::printf("%s\n", j.dump().c_str());
    // every kick-off of every table row a world fault: the figures measure no kick-off
    std::vector<nlohmann::json> rows = {j};
    for (const auto& f : j.value("formations", nlohmann::json::array())) rows.push_back(f);
    for (const auto& row : rows) {
      if (row.at("failure_counts").value("world_fault", 0) != row.at("trials").get<int>()) return;
    }
    throw WorldFaultRun("every kick-off trial hit a world fault (is the --sim server up?)");
  });
}

void Report(const learn::KickoffRunResult& r, bool json) {
  const auto& s = r.summary;
  if (json)
    std::printf("%s\n", r.ToJson().dump().c_str());
  else if (!r.has_best())
    std::fprintf(stderr,
                 "ksobi kickoff optimize: %s after %lld generations: every candidate failed, no "
                 "best pair (the final mean: %s/mean_*.json)\n",
                 s.reason.c_str(), static_cast<long long>(s.generations), r.dir.c_str());
  else
    std::fprintf(stderr,
                 "ksobi kickoff optimize: %s after %lld generations: best fitness %.3f "
                 "(%s/best_toucher.json, best_kicker.json)\n",
                 s.reason.c_str(), static_cast<long long>(s.generations), s.best_fitness,
                 r.dir.c_str());
}

void RegisterOptimize(CLI::App* cmd) {
  auto o = std::make_shared<OptOpts>();
  learn::KickoffRunConfig& c = o->run;
  CLI::App* op = cmd->add_subcommand(
      "optimize", "CMA-ES over toucher + kicker parameters + the kicker's delay");
  op->add_option("--toucher", c.toucher, "toucher seed (default data/skills/toucher.json)");
  op->add_option("--kicker", c.kicker, "kicker seed (default data/skills/learned_kick.json)");
  op->add_option("--params", c.skill_params, "parameter files for .skl seeds");
  op->add_option("--population", c.optimize.population, "lambda")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  op->add_option("--generations", c.optimize.generations, "generations")
      ->check(kPositive)
      ->capture_default_str();
  op->add_option("--trials", c.objective.trials, "trials per candidate")
      ->check(kPositive)
      ->capture_default_str();
  op->add_option("--seed", c.optimize.seed, "seed of CMA-ES and of the trial noise")
      ->capture_default_str();
  op->add_option("--sigma", c.optimize.sigma0, "initial step (deg, cm, 10 ms, 0.1 s for the delay)")
      ->capture_default_str();
  op->add_option("--delay", c.objective.delay0,
                 "start value of the kicker delay, s; negative: before the kick-off (default: the "
                 "kicker's metadata, else 0)");
  op->add_option("--delay-min", c.objective.delay_min,
                 "lower bound of the kicker delay, s (at most the start value)")
      ->capture_default_str();
  op->add_option("--delay-max", c.objective.delay_max, "upper bound of the kicker delay, s")
      ->capture_default_str();
  op->add_option("--kicker-last-frame", c.kicker_last_frame,
                 "kicker keyframes after this one are frozen (default: its kick keyframe + 10)");
  op->add_option("--kicker-reduced", c.kicker_reduced,
                 "the kicker's parametrization from `ksobi reduce` (instead of the default "
                 "reduction with --kicker-last-frame)");
  op->add_option("--toucher-step", c.objective.toucher_step,
                 "the toucher's step relative to the kicker's (e.g. 0.1 for a small graze)")
      ->check(kPositive)
      ->capture_default_str();
  op->add_flag("--fixed-toucher", o->fixed_toucher,
               "do not optimize the toucher: fit the kicker and the delay to it");
  AddEpisodeOptions(op, &c.objective.task, &c.objective.fitness);
  op->add_option("--halfway-margin", c.objective.task.halfway_margin,
                 "m: a player counts as in the opponent half already this far behind the halfway "
                 "line while the candidates are scored (0: the server's line)")
      ->check(kNonNegative)
      ->capture_default_str();
  op->add_option("--threads", c.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  op->add_option("-o,--out", o->out, "run directory (default runs/kickoff-<seed>)");
  op->add_option("--resume", o->resume,
                 "continue the run in this directory (its seeds are the run's copies; with "
                 "--generations N: up to N; with --sim: the run's servers now)");
  op->add_flag("--or-resume", o->or_resume,
               "if --out holds a run with a checkpoint, resume it (refused if these options "
               "differ from its record), else start it there: for `ksobi supervise`")
      ->excludes("--resume");
  op->add_flag("--json", o->json, "print one JSON object at the end");
  AddSimOptions(op, &c.world);
  op->callback([o, op] {
    const learn::StopOnSignals signals;
    const learn::RunControl control = ConsoleControl("kickoff optimize", o->json, signals.stop());
    const learn::ResumeOptions ro =
        ResumeOptionsOf(*op, o->run.optimize.generations, o->run.world.sims);
    const learn::KickoffRunConfig c = GivenRun(*o);
    const std::string dir =
        o->out.empty() ? "runs/kickoff-" + std::to_string(c.optimize.seed) : o->out;
    learn::KickoffRunResult r;
    if (!o->resume.empty())
      r = learn::ResumeKickoffOptimization(o->resume, ro, control);
    else if (o->or_resume)
      r = learn::RunOrResumeKickoffOptimization(c, dir, ro, control);
    else
      r = learn::RunKickoffOptimization(c, dir, control);
    Report(r, o->json);
    EndRun(r.summary, signals.signal());
  });
}

}  // namespace

void RegisterKickoff(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "kickoff", "the two-agent kick-off: joint optimization and goal rates vs formations");
  cmd->require_subcommand(1);
  RegisterEvaluate(cmd);
  RegisterOptimize(cmd);
}

}  // namespace ksobi::app
