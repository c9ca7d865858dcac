#include "ksobi/learn/getup_run.h"

#include "ksobi/common/error.h"
#include "ksobi/learn/records.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {

namespace {

GetupRunResult Execute(GetupRunConfig c, const std::string& dir, bool resume,
                       const RunControl& control) {
  if (const std::string e = c.Validate(); !e.empty())
    throw InputError("ksobi getup optimize", 0, e);
  GetupRunResult out;
  out.dir = dir;
  // the seeds: the skills directory's, or on resume the run's copies of them
  behavior::GetupSkills seeds;
  if (c.front_copy.empty()) {
    seeds = behavior::LoadGetupSkills(c.skills, c.robot_type);
  } else {
    seeds.front = skill::LoadSkill(dir + "/" + c.front_copy);
    seeds.back = skill::LoadSkill(dir + "/" + c.back_copy);
    seeds.Set(behavior::FallState::kLeft,
              skill::LoadSkill(dir + "/" + (c.side_copy.empty() ? c.back_copy : c.side_copy)));
  }
  const robot::NaoDescription nao = robot::MakeNao(c.robot_type);
  const GetupObjective objective(seeds, nao, c.objective);
  out.parameters = objective.size();
  const sim::WorldFactory worlds = c.world.Factory(c.robot_type);
  std::unique_ptr<eval::Backend> backend =
      eval::MakeThreadBackend(objective.Factory(worlds), c.world.Workers(c.threads));
  if (resume) ClearRunFinished(dir);
  if (!resume) {
    RefuseExistingRun(dir);
    c.world.RecordPhysics();
    c.front_copy = "seed_getup_front.json";
    c.back_copy = "seed_getup_back.json";
    c.side_copy = "seed_getup_side.json";
    skill::SaveSkills(dir + "/" + c.front_copy, {seeds.front});
    skill::SaveSkills(dir + "/" + c.back_copy, {seeds.back});
    skill::SaveSkills(dir + "/" + c.side_copy, {seeds.For(behavior::FallState::kLeft)});
    nlohmann::json record = ToRecord(c);
    record["parameters"] = out.parameters;
    record["parameter_names"] = objective.Names();
    record["workers"] = backend->workers();
    WriteRunRecord(dir, "getup", record);
  }
  control.Log("getup_" + c.objective.from + ", " + std::to_string(out.parameters) +
              " parameters, " + std::to_string(c.objective.trials) + " trial(s) per candidate, " +
              backend->name() + " x " + std::to_string(backend->workers()) +
              (resume ? ", resuming the run " : ", run ") + dir);
  out.summary = RunGenerations(objective, *backend, c.optimize, dir, resume, "getup", control);
  // the final mean too (the recommendation under noise)
  behavior::GetupSkills mean;
  std::string error;
  if (objective.Decode(out.summary.mean_x, &mean, &error)) {
    skill::Skill s = mean.For(c.objective.side());
    eval::MarkAsFinalMean("getup", out.summary.generations, c.optimize.seed, &s);
    s.metadata["getup_from"] = c.objective.from;
    skill::SaveSkills(dir + "/mean.json", {s});
  }
  if (!out.summary.interrupted) MarkRunFinished(dir, out.summary);
  out.config = std::move(c);
  return out;
}

}  // namespace

std::string GetupRunConfig::Validate() const {
  if (skills.empty() && (front_copy.empty() || back_copy.empty()))
    return "--skills: the directory of the seed pair is required";
  if (robot_type < 0 || robot_type > 4) return "--type must be 0..4";
  if (threads < 0) return "--threads must be 0 (all cores) or more";
  if (const auto e = objective.Validate(); !e.empty()) return e;
  return optimize.Validate();
}

nlohmann::json GetupRunResult::ToJson() const {
  nlohmann::json j = {{"run_dir", dir},
                      {"from", config.objective.from},
                      {"generations", summary.generations},
                      {"evaluations", summary.evaluations},
                      {"best_fitness", summary.best_fitness},
                      {"reason", summary.reason},
                      {"interrupted", summary.interrupted},
                      {"best_skill", dir + "/best.json"},
                      {"mean_skill", dir + "/mean.json"},
                      {"seed", config.optimize.seed},
                      {"parameters", parameters}};
  if (!has_best()) j["best_skill"] = nullptr;
  return j;
}

GetupRunResult RunGetupOptimization(GetupRunConfig config, const std::string& dir,
                                    const RunControl& control) {
  config.front_copy.clear();
  config.back_copy.clear();
  config.side_copy.clear();
  return Execute(std::move(config), dir, false, control);
}

GetupRunResult ResumeGetupOptimization(const std::string& dir, const ResumeOptions& resume,
                                       const RunControl& control) {
  GetupRunConfig c;
  FromRecord(ReadRunRecord(dir), dir + "/config.json", &c);
  resume.ApplyTo(&c);
  return Execute(std::move(c), dir, true, control);
}

}  // namespace ksobi::learn
