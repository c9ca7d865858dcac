#include "ksobi/learn/walk_run.h"

#include <cstdio>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/learn/records.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

namespace {

// the validated figures of one set over the validation course trials
eval::ValidatedOption Validated(const std::string& label, const behavior::CourseEvaluation& e) {
  eval::ValidatedOption v;
  v.label = label;
  v.fitness = e.mean_fitness;
  v.trials = e.trials;
  v.fall_rate = e.fall_rate;
  v.failure_rate = e.trials ? 1.0 - static_cast<double>(e.finished) / e.trials : 1.0;
  return v;
}

WalkRunResult Execute(WalkRunConfig c, const std::string& dir, bool resume,
                      const RunControl& control) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError("ksobi walk optimize", 0, e);
  WalkRunResult out;
  out.dir = dir;
  const nlohmann::json seed_json = ParseJson(ReadFile(c.params), c.params);
  const WalkObjective objective(seed_json, c.robot_type, c.params, c.objective);
  out.parameters = objective.size();
  const sim::WorldFactory worlds = c.world.Factory(c.robot_type);
  const int threads = c.world.Workers(c.threads);
  std::unique_ptr<eval::MpiSession> mpi;
  // the worlds a candidate is scored in: the run's, and with also_embedded the embedded too
  std::vector<sim::WorldFactory> scored = {worlds};
  if (c.also_embedded)
    scored.push_back(sim::MakeWorldFactory(c.world.Scene(sim::MakeScene(1, c.robot_type)), {}));
  std::unique_ptr<eval::Backend> backend = MakeRunBackend(
      c.backend, objective.Factory(scored), threads,
      c.job_timeout > 0 ? c.job_timeout
                        : 30 + 10.0 * c.objective.trials * static_cast<double>(scored.size()) *
                                   (c.objective.course_config.start.settle + 1 +
                                    behavior::CourseSeconds(objective.course())),
      &mpi, &out.mpi_worker, control);
  if (out.mpi_worker) return out;
  out.backend = backend->name();
  out.workers = backend->workers();
  if (resume) ClearRunFinished(dir);
  if (!resume) {
    RefuseExistingRun(dir);
    c.world.RecordPhysics();
    c.params_copy = CopyIntoRun(dir, c.params, "seed_params.json");
    nlohmann::json record = ToRecord(c);
    record["parameters"] = out.parameters;
    record["workers"] = out.workers;
    nlohmann::json keys = nlohmann::json::array();
    for (const auto& r : objective.space()) keys.push_back(r.key);
    record["searched_keys"] = keys;
    WriteRunRecord(dir, "walk_optimize", record);
  }
  control.Log(objective.seed().name + " (type " + std::to_string(c.robot_type) + "), " +
              std::to_string(out.parameters) + " parameters, course " + c.objective.course + ", " +
              std::to_string(c.objective.trials) + " trial(s) per candidate, " + out.backend +
              " x " + std::to_string(out.workers) + (resume ? ", resuming the run " : ", run ") +
              dir);
  out.summary = RunGenerations(objective, *backend, c.optimize, dir, resume, "walk", control);

  // the final mean (the recommendation under noise), then the validation of both
  behavior::WalkParams mean;
  std::string error;
  const bool have_mean = objective.Decode(out.summary.mean_x, &mean, &error);
  if (have_mean)
    objective.SaveSet(mean,
                      {{"optimized_from", "final CMA-ES mean (not scored)"},
                       {"optimized_generation", out.summary.generations},
                       {"optimized_run_seed", c.optimize.seed},
                       {"course", c.objective.course},
                       {"robot_type", c.robot_type}},
                      dir + "/mean.json");
  if (c.validate > 0 && !out.summary.interrupted) {
    if (!c.world.Servers().empty()) backend.reset();  // a server hosts one episode at a time
    const uint64_t vseed = task::TrialSeed(c.optimize.seed ^ 0x76616c6964ull, 0);
    std::vector<std::pair<std::string, std::string>> options;
    if (out.has_best()) options.push_back({"best", dir + "/best.json"});
    if (have_mean) options.push_back({"mean", dir + "/mean.json"});
    std::vector<eval::ValidatedOption> results;
    for (const auto& [label, file] : options) {
      const behavior::WalkParams p = behavior::LoadWalkParams(file, c.robot_type);
      // in every scored world, together (a fall anywhere counts)
      std::vector<behavior::CourseResult> trials;
      for (size_t w = 0; w < scored.size(); ++w) {
        behavior::CourseEvaluation one =
            behavior::EvaluateCourse(scored[w], p, objective.course(), c.objective.course_config,
                                     c.validate, vseed, w == 0 ? threads : 1);
        for (behavior::CourseResult& r : one.per_trial) trials.push_back(std::move(r));
      }
      const behavior::CourseEvaluation e =
          behavior::SummarizeCourse(objective.course().name, vseed, std::move(trials));
      results.push_back(Validated(label, e));
      char line[256];
      std::snprintf(line, sizeof line,
                    "validation of the %s over %d courses: fitness %.3f, targets %d/%d, fall "
                    "rate %.1f %%",
                    label.c_str(), e.trials, e.mean_fitness, e.targets_reached, e.targets_total,
                    100 * e.fall_rate);
      control.Log(line);
    }
    if (!results.empty()) {
      out.validation = eval::ChooseValidated(std::move(results), c.max_fall_rate);
      out.chosen_from = options[out.validation->chosen].first;
      nlohmann::json chosen = ParseJson(ReadFile(options[out.validation->chosen].second),
                                        options[out.validation->chosen].second);
      chosen["about"]["chosen_from"] = out.chosen_from;
      WriteFileAtomic(dir + "/chosen.json", chosen.dump(1) + "\n");
      WriteFileAtomic(dir + "/validation.json", out.validation->ToJson(c.max_fall_rate, vseed));
      control.Log("chosen: the " + out.chosen_from + ", " + dir + "/chosen.json");
    }
  }
  if (!out.summary.interrupted) MarkRunFinished(dir, out.summary);
  out.config = std::move(c);
  return out;
}

}  // namespace

WalkRunConfig::WalkRunConfig() {
  optimize.generations = 50;
  optimize.sigma0 = 1.0;
}

std::string WalkRunConfig::Validate() const {
  if (params.empty()) return "a seed parameter set is required (--params, --set or --resume)";
  if (robot_type < 0 || robot_type > 4) return "--type must be 0..4";
  if (const std::string e = objective.Validate(); !e.empty()) return e;
  if (const std::string e = optimize.Validate(); !e.empty()) return e;
  if (validate < 0) return "--validate must be 0 or more";
  if (backend != "threads" && backend != "mpi") return "--backend must be threads or mpi";
  if (threads < 0) return "--threads must be 0 (all cores) or more";
  if (!(job_timeout >= 0)) return "--job-timeout must be 0 (from the course length) or more";
  if (also_embedded && world.sims.empty())
    return "--also-embedded: the run's world is already the embedded one (give --sim)";
  if (!world.sims.empty() && backend == "mpi")
    return "--sim: a simspark:// world runs with --backend threads";
  return "";
}

nlohmann::json WalkRunResult::ToJson() const {
  nlohmann::json j = {
      {"run_dir", dir},
      {"generations", summary.generations},
      {"evaluations", summary.evaluations},
      {"best_fitness", JsonOrNull(summary.best_fitness)},
      {"reason", summary.reason},
      {"interrupted", summary.interrupted},
      {"best_params", has_best() ? nlohmann::json(dir + "/best.json") : nlohmann::json(nullptr)},
      {"seed", config.optimize.seed},
      {"parameters", parameters}};
  if (validation) {
    j["chosen_params"] = dir + "/chosen.json";
    j["chosen_from"] = chosen_from;
    j["validation"] = nlohmann::json::parse(validation->ToJson(config.max_fall_rate, 0));
  }
  return j;
}

WalkRunResult RunWalkOptimization(WalkRunConfig config, const std::string& dir,
                                  const RunControl& control) {
  return Execute(std::move(config), dir, false, control);
}

WalkRunResult ResumeWalkOptimization(const std::string& dir, const ResumeOptions& resume,
                                     const RunControl& control) {
  WalkRunConfig c;
  FromRecord(ReadRunRecord(dir), dir + "/config.json", &c);
  resume.ApplyTo(&c);
  if (!c.params_copy.empty()) c.params = dir + "/" + c.params_copy;
  return Execute(std::move(c), dir, true, control);
}

WalkRunResult RunOrResumeWalkOptimization(const WalkRunConfig& config, const std::string& dir,
                                          const ResumeOptions& resume, const RunControl& control) {
  if (!HoldsCheckpoint(dir)) return RunWalkOptimization(config, dir, control);
  WalkRunConfig recorded;
  FromRecord(ReadRunRecord(dir), dir + "/config.json", &recorded);
  RequireSameConfiguration(
      dir, ToRecord(recorded), ToRecord(config),
      {"params_copy", "world.physics_in_effect", "optimize.generations", "world.sim"});
  return ResumeWalkOptimization(dir, resume, control);
}

nlohmann::json EvaluateWalkCourse(const WalkEvalConfig& c) {
  const behavior::WalkParams p = behavior::LoadWalkParams(c.params, c.robot_type);
  const behavior::WalkCourse course = behavior::CourseByName(c.course);
  const behavior::CourseEvaluation e =
      behavior::EvaluateCourse(c.world.Factory(c.robot_type), p, course, c.course_config, c.trials,
                               c.seed, c.world.Workers(c.threads));
  nlohmann::json j = behavior::CourseEvaluationToJson(e);
  j["params"] = c.params;
  j["set"] = p.name;
  j["robot_type"] = c.robot_type;
  j["sim"] = c.world.sims.empty() ? nlohmann::json("embedded") : nlohmann::json(c.world.sims);
  return j;
}

}  // namespace ksobi::learn
