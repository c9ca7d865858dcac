// `ksobi approach experiment|evaluate`: the approach's two experiments (behavior/approach):
// the fixed box of thesis 6.2.3 (start points uniform in a square around the ideal start, an
// IK plant, stabilization, the kick) and the approach from anywhere within a distance range.
// The flags map onto behavior::ApproachRunConfig and the parameter file.

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/approach/approach_eval.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/approach_run.h"
#include "ksobi/skill/formats/skill_io.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct ApproachOpts {
  behavior::ApproachRunConfig run;
  std::string kick = std::string(KSOBI_DATA_DIR) + "/skills/learned_kick.json";
  std::string params, stabilize, walk_params, distance = "0.5..5", trace;
  int type = 0;
  bool json = false, per_trial = false;
  SimOptions sim;
};

// the parameter file: --params, else data/approach/KICK.json where it exists, else defaults
behavior::ApproachParams Params(const ApproachOpts& o, const std::string& kick_name) {
  std::string file = o.params;
  const std::string shipped = std::string(KSOBI_DATA_DIR) + "/approach/" + kick_name + ".json";
  if (file.empty() && std::filesystem::exists(shipped)) file = shipped;
  behavior::ApproachParams p =
      file.empty() ? behavior::ApproachParams{} : behavior::LoadApproachParams(file);
  if (!o.stabilize.empty()) p.mode = behavior::StabilizeModeFromName(o.stabilize);
  return p;
}

void Run(ApproachOpts o, bool anywhere) {
  if (anywhere) {
    const size_t dots = o.distance.find("..");
    try {
      if (dots == std::string::npos) throw std::invalid_argument("no ..");
      o.run.min_distance_m = std::stod(o.distance.substr(0, dots));
      o.run.max_distance_m = std::stod(o.distance.substr(dots + 2));
    } catch (const std::exception&) {
      throw InputError("--from-distance: expected MIN..MAX in metres, got '" + o.distance + "'");
    }
  }
  o.run.threads = learn::ResolveThreads(o.run.threads);
  const skill::Skill kick = skill::LoadSkill(o.kick);
  const std::string kick_name = std::filesystem::path(o.kick).stem().string();
  const behavior::ApproachParams params = Params(o, kick_name);
  const std::string walk_file =
      o.walk_params.empty() ? std::string(KSOBI_DATA_DIR) + "/walk/" + params.walk_set + ".json"
                            : o.walk_params;
  const behavior::WalkParams walk = behavior::LoadWalkParams(walk_file, o.type);
  const sim::WorldFactory make = o.sim.Factory(o.type);
  o.run.threads = o.sim.Workers(o.run.threads);
  std::string csv;
  behavior::ApproachTrialTrace trace;
  if (!o.trace.empty()) {
    csv = behavior::ApproachTraceCsvHeader();
    trace = [&csv](int i, const behavior::ApproachTraceRow& r) {
      csv += behavior::ApproachTraceCsvRow(i, r);
    };
  }
  const behavior::ApproachEvaluation e =
      anywhere ? behavior::RunAnywhere(make, kick, params, walk, o.run, trace)
               : behavior::RunBoxExperiment(make, kick, params, walk, o.run, trace);
  if (!o.trace.empty()) WriteFileAtomic(o.trace, csv);
  if (o.json) {
    nlohmann::json j = behavior::ApproachEvaluationToJson(e, o.per_trial);
    j["kick"] = o.kick;
    j["walk"] = walk_file;
    j["robot_type"] = o.type;
    j["threads"] = o.run.threads;
    j["sim"] = o.sim.sims.empty() ? nlohmann::json("embedded") : nlohmann::json(o.sim.sims);
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("%s approach, %s stabilization, %s: %d trials (seed %llu)\n", e.experiment.c_str(),
              e.mode.c_str(), kick_name.c_str(), e.trials, static_cast<unsigned long long>(e.seed));
  std::printf(
      "  success %.1f %% (95 %% CI %.1f-%.1f %%): kicks of at least %.2f m (%.0f %% of the "
      "fixed-spot %.2f m)\n",
      100 * e.success.rate, 100 * e.success.lo, 100 * e.success.hi, e.min_distance_m,
      100 * o.run.min_fraction, e.reference_distance_m);
  std::printf("  mean distance %.2f m, angle error %.1f deg, time to kick %.2f s, falls %.1f %%\n",
              e.mean_distance_m, e.mean_angle_error_deg, e.mean_time_to_kick_s, 100 * e.fall_rate);
  for (const auto& [why, n] : e.failures) std::printf("  %-18s %d\n", why.c_str(), n);
}

void AddOptions(CLI::App* cmd, ApproachOpts* o) {
  cmd->add_option("--kick", o->kick, "the kick (its first keyframe is the plant pose)")
      ->capture_default_str();
  cmd->add_option("--params", o->params,
                  "approach parameters (JSON; default data/approach/KICK.json, else built in)");
  cmd->add_option("--stabilize", o->stabilize, "override the parameters' stabilization")
      ->check(CLI::IsMember({"keyframe", "dynamic", "momentum"}));
  cmd->add_option("--walk-params", o->walk_params, "walk set (default the parameters' walk_set)");
  cmd->add_option("--trials", o->run.trials, "trials (seeds from --seed)")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--seed", o->run.seed, "seed of the trials")->capture_default_str();
  cmd->add_option("--threads", o->run.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--min-fraction", o->run.min_fraction,
                  "a success kicks at least this fraction of the fixed-spot distance")
      ->capture_default_str();
  cmd->add_option("--reference-trials", o->run.reference_trials,
                  "fixed-spot kicks measuring that distance")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_flag("--per-trial", o->per_trial, "with --json: every trial");
  cmd->add_option("--trace", o->trace, "CSV of every cycle of every trial (ground truth)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddSimOptions(cmd, &o->sim);
}

struct OptimizeOpts {
  learn::ApproachRunConfig run;
  std::string out, resume, walk_set = "normal";
  bool json = false, or_resume = false;
};

void Optimize(OptimizeOpts o, const CLI::App& cmd) {
  const learn::StopOnSignals signals;
  const learn::RunControl control = ConsoleControl("approach optimize", o.json, signals.stop());
  const learn::ResumeOptions ro =
      ResumeOptionsOf(cmd, o.run.optimize.generations, o.run.world.sims);
  learn::ApproachRunConfig& c = o.run;
  const std::string kick_name = std::filesystem::path(c.kick).stem().string();
  const std::string shipped = std::string(KSOBI_DATA_DIR) + "/approach/" + kick_name + ".json";
  if (c.params.empty() && std::filesystem::exists(shipped)) c.params = shipped;
  if (c.walk.empty()) c.walk = std::string(KSOBI_DATA_DIR) + "/walk/" + o.walk_set + ".json";
  const std::string dir =
      o.out.empty() ? "runs/approach-" + std::to_string(c.optimize.seed) : o.out;
  learn::ApproachRunResult r;
  if (!o.resume.empty())
    r = learn::ResumeApproachOptimization(o.resume, ro, control);
  else if (o.or_resume)
    r = learn::RunOrResumeApproachOptimization(c, dir, ro, control);
  else
    r = learn::RunApproachOptimization(c, dir, control);
  if (r.mpi_worker) return;
  if (o.json)
    std::printf("%s\n", r.ToJson().dump().c_str());
  else if (r.has_best())
    std::fprintf(stderr,
                 "ksobi approach optimize: %s after %lld generations: best fitness %.3f, best set "
                 "%s/best.json%s\n",
                 r.summary.reason.c_str(), static_cast<long long>(r.summary.generations),
                 r.summary.best_fitness, r.dir.c_str(),
                 r.validation ? (", chosen " + r.dir + "/chosen.json").c_str() : "");
  EndRun(r.summary, signals.signal());
}

}  // namespace

void RegisterApproach(CLI::App& app) {
  CLI::App* ap = app.add_subcommand(
      "approach", "walk to the ball, plant the foot by IK, stabilize, kick (thesis section 6)");
  ap->require_subcommand(1);
  auto x = std::make_shared<ApproachOpts>();
  CLI::App* ex = ap->add_subcommand(
      "experiment", "thesis 6.2.3: starts uniform in a box around the ideal start, plant, kick");
  AddOptions(ex, x.get());
  ex->add_option("--box", x->run.box_m, "m, side of the square of start points")
      ->capture_default_str();
  ex->add_option("--yaw", x->run.yaw_deg, "deg, start headings uniform in +- this")
      ->capture_default_str();
  ex->callback([x] { Run(*x, false); });
  auto v = std::make_shared<ApproachOpts>();
  CLI::App* ev = ap->add_subcommand(
      "evaluate",
      "from a random place MIN..MAX m from a ball at a random spot: walk, plant, kick "
      "at the goal");
  AddOptions(ev, v.get());
  ev->add_option("--from-distance", v->distance, "MIN..MAX m from the ball")->capture_default_str();
  ev->add_flag("!--one-foot", v->run.both_feet, "kick with the kick's own foot only");
  ev->callback([v] { Run(*v, true); });

  auto op = std::make_shared<OptimizeOpts>();
  learn::ApproachRunConfig& c = op->run;
  c.kick = std::string(KSOBI_DATA_DIR) + "/skills/learned_kick.json";
  CLI::App* opt = ap->add_subcommand(
      "optimize", "CMA-ES over the approach parameters on the box experiment or from anywhere");
  opt->add_option("--kick", c.kick, "the kick")->capture_default_str();
  opt->add_option("--params", c.params, "the seed set (default data/approach/KICK.json)");
  opt->add_option("--stabilize", c.mode, "the stabilization (default the seed's)")
      ->check(CLI::IsMember({"keyframe", "dynamic", "momentum"}));
  opt->add_option("--experiment", c.objective.experiment, "what a candidate is scored on")
      ->check(CLI::IsMember({"box", "anywhere"}))
      ->capture_default_str();
  opt->add_option("--box", c.objective.run.box_m, "box experiment: m, side of the start square")
      ->capture_default_str();
  opt->add_option("--trials", c.objective.trials, "trials per candidate")
      ->check(kPositive)
      ->capture_default_str();
  opt->add_option("--keys", c.objective.keys, "the searched parameters (default: the mode's)");
  opt->add_option("--min-fraction", c.objective.run.min_fraction,
                  "a success kicks at least this fraction of the fixed-spot distance")
      ->capture_default_str();
  opt->add_option("--reference-trials", c.reference_trials, "fixed-spot kicks measuring it")
      ->check(kPositive)
      ->capture_default_str();
  opt->add_option("--validate", c.validate, "trials validating the best and the final mean")
      ->check(kNonNegative)
      ->capture_default_str();
  opt->add_option("--walk-set", op->walk_set, "the walk set of data/walk/")->capture_default_str();
  opt->add_option("--type", c.robot_type, "NAO type")->check(CLI::Range(0, 4));
  AddCmaesOptions(opt, &c.optimize, "initial step in each parameter's unit");
  AddBackendOptions(opt, &c.threads, &c.backend, &c.job_timeout, "30 + 30 x trials");
  opt->add_option("-o,--out", op->out, "run directory (default runs/approach-<seed>)");
  CLI::Option* resume = opt->add_option(
      "--resume", op->resume, "continue the run in this directory (with --generations N: up to N)");
  opt->add_flag("--or-resume", op->or_resume,
                "if --out holds a run with a checkpoint, resume it, else start it there")
      ->excludes(resume);
  AddSimOptions(opt, &c.world, "worker thread");
  opt->add_flag("--json", op->json, "print one JSON object at the end");
  opt->callback([op, opt] { Optimize(*op, *opt); });
}

}  // namespace ksobi::app
