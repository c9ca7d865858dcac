#include "ksobi/learn/approach_run.h"

#include <cstdio>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/learn/records.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

namespace {

behavior::ApproachParams SeedSet(const ApproachRunConfig& c) {
  behavior::ApproachParams p =
      c.params.empty() ? behavior::ApproachParams{} : behavior::LoadApproachParams(c.params);
  if (!c.mode.empty()) p.mode = behavior::StabilizeModeFromName(c.mode);
  return p;
}

ApproachRunResult Execute(ApproachRunConfig c, const std::string& dir, bool resume,
                          const RunControl& control) {
  if (const std::string e = c.Validate(); !e.empty())
    throw InputError("ksobi approach optimize", 0, e);
  ApproachRunResult out;
  out.dir = dir;
  const behavior::ApproachParams seed = SeedSet(c);
  const skill::Skill kick = skill::LoadSkill(c.kick);
  const behavior::WalkParams walk = behavior::LoadWalkParams(c.walk, c.robot_type);
  const sim::WorldFactory worlds = c.world.Factory(c.robot_type);
  const int threads = c.world.Workers(ResolveThreads(c.threads));
  const bool anywhere = c.objective.experiment == "anywhere";
  // the kick's fixed-spot distance, once per run (recorded: a resumed run keeps it)
  if (c.objective.reference_distance_m <= 0)
    c.objective.reference_distance_m =
        behavior::ReferenceDistance(worlds, kick, c.reference_trials, c.optimize.seed, threads);
  const ApproachObjective objective(seed, kick, walk, c.objective);
  out.parameters = objective.size();
  std::unique_ptr<eval::MpiSession> mpi;
  std::unique_ptr<eval::Backend> backend =
      MakeRunBackend(c.backend, objective.Factory(worlds), threads,
                     c.job_timeout > 0 ? c.job_timeout : 30 + 30.0 * c.objective.trials, &mpi,
                     &out.mpi_worker, control);
  if (out.mpi_worker) return out;
  out.backend = backend->name();
  out.workers = backend->workers();
  if (resume) ClearRunFinished(dir);
  if (!resume) {
    RefuseExistingRun(dir);
    c.world.RecordPhysics();
    if (!c.params.empty()) c.params_copy = CopyIntoRun(dir, c.params, "seed_params.json");
    c.kick_copy = CopyIntoRun(dir, c.kick, "kick.json");
    c.walk_copy = CopyIntoRun(dir, c.walk, "walk.json");
    nlohmann::json record = ToRecord(c);
    record["parameters"] = out.parameters;
    record["workers"] = out.workers;
    record["stabilize"] = std::string(behavior::StabilizeModeName(seed.mode));
    nlohmann::json keys = nlohmann::json::array();
    for (const auto& r : objective.space()) keys.push_back(r.key);
    record["searched_keys"] = keys;
    WriteRunRecord(dir, "approach_optimize", record);
  }
  char ref[64];
  std::snprintf(ref, sizeof ref, "%.2f", c.objective.reference_distance_m);
  control.Log(kick.name + ", " + std::string(behavior::StabilizeModeName(seed.mode)) +
              " stabilization, " + std::to_string(out.parameters) + " parameters, " +
              c.objective.experiment + " experiment, " + std::to_string(c.objective.trials) +
              " trial(s) per candidate, fixed-spot distance " + ref + " m, " + out.backend + " x " +
              std::to_string(out.workers) + (resume ? ", resuming the run " : ", run ") + dir);
  out.summary = RunGenerations(objective, *backend, c.optimize, dir, resume, "approach", control);

  behavior::ApproachParams mean;
  std::string error;
  const bool have_mean = objective.Decode(out.summary.mean_x, &mean, &error);
  if (have_mean)
    ApproachObjective::SaveSet(mean,
                               {{"optimized_from", "final CMA-ES mean (not scored)"},
                                {"optimized_generation", out.summary.generations},
                                {"optimized_run_seed", c.optimize.seed},
                                {"experiment", c.objective.experiment},
                                {"kick", kick.name}},
                               dir + "/mean.json");
  if (c.validate > 0 && !out.summary.interrupted) {
    backend.reset();
    const uint64_t vseed = task::TrialSeed(c.optimize.seed ^ 0x76616c6964ull, 0);
    std::vector<std::pair<std::string, std::string>> options;
    if (out.has_best()) options.push_back({"best", dir + "/best.json"});
    if (have_mean) options.push_back({"mean", dir + "/mean.json"});
    std::vector<eval::ValidatedOption> results;
    behavior::ApproachRunConfig rc = c.objective.run;
    rc.trials = c.validate;
    rc.seed = vseed;
    rc.threads = threads;
    rc.reference_trials = c.reference_trials;
    for (const auto& [label, file] : options) {
      const behavior::ApproachParams p = behavior::LoadApproachParams(file);
      const behavior::ApproachEvaluation e =
          anywhere ? behavior::RunAnywhere(worlds, kick, p, walk, rc)
                   : behavior::RunBoxExperiment(worlds, kick, p, walk, rc);
      eval::ValidatedOption v;
      v.label = label;
      v.fitness = e.success.rate;
      v.trials = e.trials;
      v.fall_rate = e.fall_rate;
      v.failure_rate = 1 - e.success.rate;
      results.push_back(v);
      char line[256];
      std::snprintf(line, sizeof line,
                    "validation of the %s over %d trials: success %.1f %% (95 %% CI %.1f-%.1f), "
                    "falls %.1f %%, mean distance %.2f m",
                    label.c_str(), e.trials, 100 * e.success.rate, 100 * e.success.lo,
                    100 * e.success.hi, 100 * e.fall_rate, e.mean_distance_m);
      control.Log(line);
    }
    if (!results.empty()) {
      out.validation = eval::ChooseValidated(std::move(results), 1.0);
      out.chosen_from = options[out.validation->chosen].first;
      nlohmann::json chosen = ParseJson(ReadFile(options[out.validation->chosen].second),
                                        options[out.validation->chosen].second);
      chosen["about"]["chosen_from"] = out.chosen_from;
      chosen["about"]["validation_success_rate"] =
          out.validation->results[out.validation->chosen].fitness;
      WriteFileAtomic(dir + "/chosen.json", chosen.dump(1) + "\n");
      WriteFileAtomic(dir + "/validation.json", out.validation->ToJson(1.0, vseed));
      control.Log("chosen: the " + out.chosen_from + ", " + dir + "/chosen.json");
    }
  }
  if (!out.summary.interrupted) MarkRunFinished(dir, out.summary);
  out.config = std::move(c);
  return out;
}

}  // namespace

ApproachRunConfig::ApproachRunConfig() {
  optimize.generations = 40;
  optimize.sigma0 = 1.0;
  optimize.population = 12;
}

std::string ApproachRunConfig::Validate() const {
  if (kick.empty()) return "a kick is required (--kick)";
  if (walk.empty()) return "a walk set is required";
  if (!mode.empty() && mode != "keyframe" && mode != "dynamic" && mode != "momentum")
    return "--stabilize must be keyframe, dynamic or momentum";
  if (robot_type < 0 || robot_type > 4) return "--type must be 0..4";
  if (const std::string e = objective.Validate(); !e.empty()) return e;
  if (const std::string e = optimize.Validate(); !e.empty()) return e;
  if (validate < 0) return "--validate must be 0 or more";
  if (reference_trials < 1) return "--reference-trials must be 1 or more";
  if (backend != "threads" && backend != "mpi") return "--backend must be threads or mpi";
  if (threads < 0) return "--threads must be 0 (all cores) or more";
  if (!(job_timeout >= 0)) return "--job-timeout must be 0 or more";
  if (!world.sims.empty() && backend == "mpi")
    return "--sim: a simspark:// world runs with --backend threads";
  return "";
}

nlohmann::json ApproachRunResult::ToJson() const {
  nlohmann::json j = {
      {"run_dir", dir},
      {"generations", summary.generations},
      {"evaluations", summary.evaluations},
      {"best_fitness", JsonOrNull(summary.best_fitness)},
      {"reason", summary.reason},
      {"interrupted", summary.interrupted},
      {"best_params", has_best() ? nlohmann::json(dir + "/best.json") : nlohmann::json(nullptr)},
      {"seed", config.optimize.seed},
      {"parameters", parameters},
      {"reference_distance_m", config.objective.reference_distance_m}};
  if (validation) {
    j["chosen_params"] = dir + "/chosen.json";
    j["chosen_from"] = chosen_from;
    j["validation"] = nlohmann::json::parse(validation->ToJson(1.0, 0));
  }
  return j;
}

ApproachRunResult RunApproachOptimization(ApproachRunConfig config, const std::string& dir,
                                          const RunControl& control) {
  return Execute(std::move(config), dir, false, control);
}

ApproachRunResult ResumeApproachOptimization(const std::string& dir, const ResumeOptions& resume,
                                             const RunControl& control) {
  ApproachRunConfig c;
  FromRecord(ReadRunRecord(dir), dir + "/config.json", &c);
  resume.ApplyTo(&c);
  if (!c.params_copy.empty()) c.params = dir + "/" + c.params_copy;
  if (!c.kick_copy.empty()) c.kick = dir + "/" + c.kick_copy;
  if (!c.walk_copy.empty()) c.walk = dir + "/" + c.walk_copy;
  return Execute(std::move(c), dir, true, control);
}

ApproachRunResult RunOrResumeApproachOptimization(const ApproachRunConfig& config,
                                                  const std::string& dir,
                                                  const ResumeOptions& resume,
                                                  const RunControl& control) {
  if (!HoldsCheckpoint(dir)) return RunApproachOptimization(config, dir, control);
  ApproachRunConfig recorded;
  FromRecord(ReadRunRecord(dir), dir + "/config.json", &recorded);
  RequireSameConfiguration(dir, ToRecord(recorded), ToRecord(config),
                           {"params_copy", "kick_copy", "walk_copy", "world.physics_in_effect",
                            "optimize.generations", "world.sim", "objective.reference_distance_m"});
  return ResumeApproachOptimization(dir, resume, control);
}

}  // namespace ksobi::learn
