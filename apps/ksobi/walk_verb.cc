// `ksobi walk run|evaluate|optimize`: one walk at a requested velocity, measured
// (behavior::RunWalkEpisode); the go-to-target course figures of a parameter set
// (learn::EvaluateWalkCourse); CMA-ES over a set against the course (learn::WalkRun). The flags
// map onto the library's configurations.

#include <cstdio>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/walk_run.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

std::string SetFile(const std::string& params, const std::string& set) {
  return params.empty() ? std::string(KSOBI_DATA_DIR) + "/walk/" + set + ".json" : params;
}

// --params FILE | --set NAME
void AddSetOptions(CLI::App* cmd, std::string* params, std::string* set) {
  auto* p = cmd->add_option("--params", *params, "walk parameter set (JSON)");
  cmd->add_option("--set", *set, "a shipped parameter set of data/walk/")
      ->check(CLI::IsMember({"normal", "sprint", "approach"}))
      ->excludes(p)
      ->capture_default_str();
}

struct WalkOpts {
  behavior::WalkEpisodeConfig episode;
  std::string params, set = "normal", trace;
  int type = 0;
  uint64_t seed = 1;
  bool json = false, keyframe = false;
  SimOptions sim;
};

void RunWalk(const WalkOpts& o) {
  const std::string file = SetFile(o.params, o.set);
  const behavior::WalkParams params = behavior::LoadWalkParams(file, o.type);
  behavior::WalkEpisodeConfig c = o.episode;
  c.start.executor = o.keyframe ? skill::ExecutorKind::kKeyframe : skill::ExecutorKind::kSlot;
  c.record = !o.trace.empty();
  const sim::WorldFactory make =
      sim::MakeWorldFactory(o.sim.Scene(sim::MakeScene(1, o.type)), o.sim.Network(), o.seed);
  const std::unique_ptr<sim::Simulator> world = make();
  const behavior::WalkResult r = behavior::RunWalkEpisode(*world, 0, params, c);
  if (!o.trace.empty()) WriteFileAtomic(o.trace, behavior::WalkTraceCsv(r.trajectory));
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

struct EvalOpts {
  learn::WalkEvalConfig eval;
  std::string params, set = "normal";
  bool json = false;
};

void EvaluateWalk(const EvalOpts& o) {
  learn::WalkEvalConfig c = o.eval;
  c.params = SetFile(o.params, o.set);
  const nlohmann::json j = learn::EvaluateWalkCourse(c);
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("course %s, walk '%s' type %d, %d trials (seed %llu)\n", c.course.c_str(),
              j["set"].get<std::string>().c_str(), c.robot_type, c.trials,
              static_cast<unsigned long long>(c.seed));
  std::printf("  targets reached %d / %d, finished %d, falls %d (%.1f %%), time-outs %d\n",
              j["targets_reached"].get<int>(), j["targets_total"].get<int>(),
              j["finished"].get<int>(), j["falls"].get<int>(), 100 * j["fall_rate"].get<double>(),
              j["timeouts"].get<int>());
  if (!j["mean_course_time_s"].is_null())
    std::printf("  mean course time %.2f s (finished courses)\n",
                j["mean_course_time_s"].get<double>());
  std::printf("  mean fitness %.3f\n", j["mean_fitness"].get<double>());
}

struct OptimizeOpts {
  learn::WalkRunConfig run;
  std::string params, set = "normal", out, resume;
  bool or_resume = false, json = false;
};

void OptimizeWalk(const OptimizeOpts& o, const CLI::App& cmd) {
  const learn::StopOnSignals signals;
  const learn::RunControl control = ConsoleControl("walk optimize", o.json, signals.stop());
  const learn::ResumeOptions ro =
      ResumeOptionsOf(cmd, o.run.optimize.generations, o.run.world.sims);
  learn::WalkRunConfig c = o.run;
  c.params = SetFile(o.params, o.set);
  const std::string dir = o.out.empty() ? "runs/walk-" + std::to_string(c.optimize.seed) : o.out;
  learn::WalkRunResult r;
  if (!o.resume.empty())
    r = learn::ResumeWalkOptimization(o.resume, ro, control);
  else if (o.or_resume)
    r = learn::RunOrResumeWalkOptimization(c, dir, ro, control);
  else
    r = learn::RunWalkOptimization(c, dir, control);
  if (r.mpi_worker) return;
  if (o.json) {
    std::printf("%s\n", r.ToJson().dump().c_str());
  } else if (r.has_best()) {
    std::fprintf(stderr,
                 "ksobi walk optimize: %s after %lld generations, %lld evaluations: best fitness "
                 "%.3f, best set %s/best.json%s\n",
                 r.summary.reason.c_str(), static_cast<long long>(r.summary.generations),
                 static_cast<long long>(r.summary.evaluations), r.summary.best_fitness,
                 r.dir.c_str(), r.validation ? (", chosen " + r.dir + "/chosen.json").c_str() : "");
  }
  EndRun(r.summary, signals.signal());
}

// --course, --trials, --seed, --type, and the course's start
void AddCourseOptions(CLI::App* cmd, std::string* course, int* trials, int* type,
                      behavior::CourseConfig* cc) {
  cmd->add_option("--course", *course, "the course")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(behavior::kWalkCourses),
                                                     std::end(behavior::kWalkCourses))))
      ->capture_default_str();
  cmd->add_option("--trials", *trials, "course trials (each its own noise)")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--type", *type, "NAO type")->check(CLI::Range(0, 4))->capture_default_str();
  cmd->add_option("--settle", cc->start.settle, "s standing before the course")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--fall-penalty", cc->fall_penalty, "fitness lost by a course that fell")
      ->capture_default_str();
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
  cmd->add_option("--settle", o->episode.start.settle, "s standing before the walk")
      ->check(kNonNegative);
  AddSetOptions(cmd, &o->params, &o->set);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--seed", o->seed, "the world's seed (placement noise)");
  cmd->add_flag("--keyframe-controller", o->keyframe,
                "drive the joints by the keyframe executor's P controller (default: the slot "
                "executor's dead-beat controller)");
  cmd->add_option("--trace", o->trace,
                  "CSV of every walking cycle: torso, engine phase, sole forces, leg joints "
                  "measured and targeted");
  AddSimOptions(cmd, &o->sim);
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { RunWalk(*o); });

  auto e = std::make_shared<EvalOpts>();
  CLI::App* ev = walk->add_subcommand(
      "evaluate", "a parameter set on the go-to-target course: targets reached, time, falls");
  AddSetOptions(ev, &e->params, &e->set);
  AddCourseOptions(ev, &e->eval.course, &e->eval.trials, &e->eval.robot_type,
                   &e->eval.course_config);
  ev->add_option("--seed", e->eval.seed, "seed of the trials' noise")->capture_default_str();
  ev->add_option("--threads", e->eval.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  AddSimOptions(ev, &e->eval.world);
  ev->add_flag("--json", e->json, "print one JSON object");
  ev->callback([e] { EvaluateWalk(*e); });

  auto op = std::make_shared<OptimizeOpts>();
  learn::WalkRunConfig& c = op->run;
  CLI::App* opt = walk->add_subcommand(
      "optimize", "CMA-ES over a walk parameter set against the go-to-target course");
  AddSetOptions(opt, &op->params, &op->set);
  AddCourseOptions(opt, &c.objective.course, &c.objective.trials, &c.robot_type,
                   &c.objective.course_config);
  opt->add_option("--keys", c.objective.keys,
                  "the searched parameters (default: timing, posture, sway, steps, gains)");
  AddCmaesOptions(opt, &c.optimize, "initial step in each parameter's unit");
  opt->add_option("--validate", c.validate,
                  "after the run, course trials validating the best and the final mean "
                  "(chosen.json)")
      ->check(kNonNegative)
      ->capture_default_str();
  opt->add_option("--max-fall-rate", c.max_fall_rate,
                  "with --validate: prefer sets that fell in at most this fraction")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  opt->add_flag("--also-embedded", c.also_embedded,
                "with --sim: score each candidate on the embedded world too (the same trials; "
                "the mean of both), and validate on both: a set that walks on both worlds");
  AddBackendOptions(opt, &c.threads, &c.backend, &c.job_timeout,
                    "30 + 10 x trials x the course's time limits");
  opt->add_option("-o,--out", op->out, "run directory (default runs/walk-<seed>)");
  CLI::Option* resume = opt->add_option(
      "--resume", op->resume,
      "continue the run in this directory (with --generations N: up to N; with --sim: the "
      "run's servers now)");
  opt->add_flag("--or-resume", op->or_resume,
                "if --out holds a run with a checkpoint, resume it, else start it there")
      ->excludes(resume);
  AddSimOptions(opt, &c.world, "worker thread");
  opt->add_flag("--json", op->json, "print one JSON object at the end");
  opt->callback([op, opt] { OptimizeWalk(*op, *opt); });
}

}  // namespace ksobi::app
