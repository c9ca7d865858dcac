#include "ksobi/learn/kick_run.h"

#include <cmath>
#include <cstdio>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/eval/mpi/mpi_backend.h"
#include "ksobi/learn/records.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {

namespace {

// the flat record of the runs before record 2 (sessions 4-11)
KickRunConfig FromFlatRecord(const nlohmann::json& j, const std::string& source) {
  nlohmann::json r = {
      {"skill", j.value("skill", "")},
      {"skill_name", j.value("skill_name", "")},
      {"skill_params", j.value("skill_params", std::vector<std::string>{})},
      {"reduced", j.value("reduced", "")},
      {"robot_type", j.value("robot_type", 0)},
      {"validate", j.value("validate", 0)},
      {"max_fall_rate", j.value("max_fall_rate", 0.05)},
      {"validate_sim", j.value("validate_sim", std::vector<std::string>{})},
      {"skill_copy", j.value("skill_copy", "")},
      {"reduced_copy", j.value("reduced_copy", "")},
      {"objective",
       {{"trials", j.value("trials", 1)},
        {"fitness",
         {{"name", j.value("fitness", "initial")}, {"touch_weight", j.value("touch_weight", 1.0)}}},
        {"task",
         {{"settle", j.value("settle", skill::kDefaultSettle)},
          {"ball_x", j.value("ball_x", 0.0)}}}}},
      {"optimize", FlatRecordPart(j, {"population", "generations", "seed", "sigma0", "restarts"})},
      {"world", FlatRecordPart(j, WorldConfig::kRecordKeys)}};
  if (j.contains("slot_executor")) r["objective"]["task"]["slot_executor"] = j["slot_executor"];
  KickRunConfig c;
  FromRecord(r, source, &c);
  return c;
}

KickRunResult Execute(KickRunConfig c, const std::string& dir, bool resume, bool slot_recorded,
                      const RunControl& control) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError("ksobi optimize", 0, e);
  KickRunResult out;
  out.dir = dir;
  const skill::Skill seed = skill::LoadSkill(c.skill, c.skill_name, c.skill_params);
  if (!slot_recorded) c.objective.task.slot_executor = skill::UsesSlotExecutor(c.skill, seed);
  const robot::NaoDescription nao = robot::MakeNao(c.robot_type);
  const auto params = std::make_shared<const reduce::Parametrization>(
      c.reduced.empty()
          ? reduce::Parametrization::Build(seed, nao, {})
          : reduce::Parametrization::FromJson(ReadFile(c.reduced), c.reduced, seed, nao));
  const KickObjective objective(params, c.objective);
  out.parameters = params->size();
  // the run's worlds (embedded, or one connection per server), for the validation too
  const sim::WorldFactory worlds = c.world.Factory(c.robot_type);
  const bool on_servers = !c.world.Servers().empty();
  if (on_servers && c.threads != 0 && c.threads != static_cast<int>(c.world.Servers().size())) {
    control.Log("--threads " + std::to_string(c.threads) +
                " ignored: one worker per --sim server (" +
                std::to_string(c.world.Servers().size()) + ")");
  }
  const int threads = c.world.Workers(c.threads);
  std::unique_ptr<eval::MpiSession> mpi;
  std::unique_ptr<eval::Backend> backend =
      MakeRunBackend(c.backend, objective.Factory(worlds), threads, c.JobTimeout(), &mpi,
                     &out.mpi_worker, control);
  if (out.mpi_worker) return out;
  out.backend = backend->name();
  out.workers = backend->workers();
  if (resume) ClearRunFinished(dir);
  if (!resume) {
    RefuseExistingRun(dir);
    c.world.RecordPhysics();
    c.skill_copy = "seed.json";
    skill::SaveSkills(dir + "/seed.json", {seed});
    if (!c.reduced.empty()) c.reduced_copy = CopyIntoRun(dir, c.reduced, "seed_reduced.json");
    nlohmann::json record = ToRecord(c);
    record["parameters"] = out.parameters;
    record["workers"] = out.workers;
    WriteRunRecord(dir, "optimize", record);
  }
  control.Log(seed.name + ", " + std::to_string(out.parameters) + " parameters, fitness " +
              c.objective.fitness.name + ", " + std::to_string(c.objective.trials) +
              " trial(s) per candidate, " + out.backend + " x " + std::to_string(out.workers) +
              (resume ? ", resuming the run " : ", run ") + dir);
  out.summary = RunGenerations(objective, *backend, c.optimize, dir, resume, "optimize", control);
  if (c.validate > 0 && !out.summary.interrupted) {
    // a server hosts one agent's episode at a time: the run's network worlds hang up first
    if (on_servers) backend.reset();
    ChoiceConfig cc;
    cc.trials = c.validate;
    cc.seed = task::TrialSeed(c.optimize.seed ^ 0x76616c6964ull, 0);  // not the run's trials
    cc.threads = threads;
    cc.max_fall_rate = c.max_fall_rate;
    sim::WorldFactory wf = worlds;
    if (!c.validate_sims.empty()) {  // one worker per validation server
      WorldConfig vs = c.world;
      vs.sims = c.validate_sims;
      cc.threads = static_cast<int>(vs.Servers().size());
      wf = vs.NetworkFactory(c.robot_type);
    }
    out.choice = ChooseAndSave(dir, wf, objective,
                               FinishedRunOptions(dir, objective, out.summary, c.optimize.seed), cc,
                               control);
  }
  // the results are written: a relaunch by `ksobi supervise` has nothing left to do
  if (!out.summary.interrupted) MarkRunFinished(dir, out.summary);
  out.config = std::move(c);
  return out;
}

}  // namespace

std::string KickRunConfig::Validate() const {
  if (skill.empty()) return "a seed skill is required (or --resume RUN_DIR)";
  if (const auto e = objective.fitness.Validate(); !e.empty()) return "--fitness: " + e;
  if (const auto e = objective.task.Validate(); !e.empty()) return e;
  if (const auto e = optimize.Validate(); !e.empty()) return e;
  if (objective.trials < 1) return "--trials must be 1 or more";
  if (backend != "threads" && backend != "mpi") return "--backend must be threads or mpi";
  if (threads < 0) return "--threads must be 0 (all cores) or more";
  if (!(job_timeout >= 0)) return "--job-timeout must be 0 (from the episode length) or more";
  if (!world.sims.empty() && backend == "mpi")
    return "--sim: a simspark:// world runs with --backend threads";
  if (!validate_sims.empty()) {
    if (sim::ParseSimOption(validate_sims, "--validate-sim").empty())
      return "--validate-sim: expected simspark://HOST:PORT[,MONITOR_PORT]";
    if (validate == 0) return "--validate-sim needs --validate N (the validation trials)";
  }
  return "";
}

double KickRunConfig::JobTimeout() const {
  if (job_timeout > 0) return job_timeout;
  return 30 + 10.0 * objective.trials * (objective.task.settle + objective.task.time_limit);
}

KickRunConfig ReadKickRunConfig(const nlohmann::json& record, const std::string& source) {
  if (!record.contains("record")) return FromFlatRecord(record, source);
  KickRunConfig c;
  FromRecord(record, source, &c);
  return c;
}

bool KickRunResult::has_best() const { return std::isfinite(summary.best_fitness); }

nlohmann::json KickRunResult::ToJson() const {
  nlohmann::json j = {{"run_dir", dir},
                      {"generations", summary.generations},
                      {"evaluations", summary.evaluations},
                      {"best_fitness", summary.best_fitness},
                      {"reason", summary.reason},
                      {"interrupted", summary.interrupted},
                      {"best_skill", dir + "/best.json"},
                      {"seed", config.optimize.seed},
                      {"parameters", parameters}};
  // every evaluation failed: there is no best candidate (and no best.json)
  if (!has_best()) j["best_skill"] = nullptr;
  if (choice) {
    j["chosen_skill"] = dir + "/chosen.json";
    j["chosen_from"] = choice->label;
    j["validation"] = nlohmann::json::parse(choice->json);
    if (!config.validate_sims.empty()) j["validation_sim"] = config.validate_sims;
  }
  return j;
}

KickRunResult RunKickOptimization(KickRunConfig config, const std::string& dir,
                                  const RunControl& control) {
  return Execute(std::move(config), dir, false, false, control);
}

KickRunResult ResumeKickOptimization(const std::string& dir, const ResumeOptions& resume,
                                     const RunControl& control) {
  const std::string source = dir + "/config.json";
  KickRunConfig c = ReadKickRunConfig(ReadRunRecord(dir), source);
  resume.ApplyTo(&c);
  // the copy is one ksobi JSON skill: no name, no parameter files
  const bool copied = !c.skill_copy.empty();
  if (copied) {
    c.skill = dir + "/" + c.skill_copy;
    c.skill_name.clear();
    c.skill_params.clear();
  }
  if (!c.reduced_copy.empty()) c.reduced = dir + "/" + c.reduced_copy;
  return Execute(std::move(c), dir, true, copied, control);
}

KickRunResult RunOrResumeKickOptimization(const KickRunConfig& config, const std::string& dir,
                                          const ResumeOptions& resume, const RunControl& control) {
  if (!HoldsCheckpoint(dir)) return RunKickOptimization(config, dir, control);
  const KickRunConfig recorded = ReadKickRunConfig(ReadRunRecord(dir), dir + "/config.json");
  RequireSameConfiguration(dir, ToRecord(recorded), ToRecord(config),
                           {"skill_copy", "reduced_copy", "objective.task.slot_executor",
                            "world.physics_in_effect", "optimize.generations", "world.sim"});
  return ResumeKickOptimization(dir, resume, control);
}

}  // namespace ksobi::learn
