#include "ksobi/learn/kickoff_run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/learn/records.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"

namespace ksobi::learn {

namespace {

// the flat record of the runs before record 2
KickoffRunConfig FromFlatRecord(const nlohmann::json& j, const std::string& source) {
  nlohmann::json task = {{"settle", j.value("settle", 1.0)},  // before the setting: 1 s
                         {"halfway_margin", j.value("halfway_margin", 0.0)},
                         {"toucher_min_move", j.value("toucher_min_move", 0.0)}};
  nlohmann::json r = {
      {"toucher", j.value("toucher", "")},
      {"kicker", j.value("kicker", "")},
      {"kicker_reduced", j.value("kicker_reduced", "")},
      {"kicker_last_frame", j.value("kicker_last_frame", -1)},
      {"toucher_copy", j.value("toucher_copy", "")},
      {"kicker_copy", j.value("kicker_copy", "")},
      {"kicker_reduced_copy", j.value("kicker_reduced_copy", "")},
      {"objective",
       {{"task", task},
        {"fitness",
         {{"goal_bonus", j.value("goal_bonus", 0.0)},
          {"goal_time_weight", j.value("goal_time_weight", 0.0)}}},
        {"trials", j.value("trials", 1)},
        {"delay0", j.contains("delay0") ? j["delay0"] : nlohmann::json(nullptr)},
        {"delay_min", j.value("delay_min", 0.0)},
        {"delay_max", j.value("delay_max", 3.0)},
        {"toucher_step", j.value("toucher_step", 1.0)},
        {"optimize_toucher", !j.value("fixed_toucher", false)}}},
      {"optimize", FlatRecordPart(j, {"population", "generations", "seed", "sigma0"})},
      {"world", FlatRecordPart(j, WorldConfig::kRecordKeys)}};
  KickoffRunConfig c;
  FromRecord(r, source, &c);
  return c;
}

KickoffRunResult Execute(KickoffRunConfig c, const std::string& dir, bool resume,
                         const RunControl& control) {
  KickoffRunResult out;
  out.dir = dir;
  if (const auto e = c.optimize.Validate(); !e.empty())
    throw InputError("ksobi kickoff optimize", 0, e);
  // the players' worlds: embedded, or one connection per player per server
  const sim::SceneConfig scene = task::KickoffScene(nullptr);
  const sim::WorldFactory worlds = c.world.Factory(scene);
  const robot::NaoDescription nao = robot::MakeNao(scene.robots.at(0).type);
  const skill::Skill ts = skill::LoadSkill(c.toucher, "", c.skill_params),
                     ks = skill::LoadSkill(c.kicker, "", c.skill_params);
  reduce::ReductionConfig kr;
  // default: the kicker's kick keyframe + 10 (the recovery frozen, as in the demo)
  kr.last_keyframe =
      c.kicker_last_frame >= 0 ? c.kicker_last_frame : reduce::LastKeyframeAfterKick(ks, 10);
  auto tp =
      std::make_shared<const reduce::Parametrization>(reduce::Parametrization::Build(ts, nao, {}));
  auto kp = std::make_shared<const reduce::Parametrization>(
      c.kicker_reduced.empty() ? reduce::Parametrization::Build(ks, nao, kr)
                               : reduce::Parametrization::FromJson(ReadFile(c.kicker_reduced),
                                                                   c.kicker_reduced, ks, nao));
  KickoffObjectiveConfig kc = c.objective;
  if (!std::isfinite(kc.delay0)) kc.delay0 = SkillKickoffDelay(ks);
  kc.delay_min = std::min(kc.delay_min, kc.delay0);
  const KickoffObjective objective(tp, kp, kc);
  out.parameters = objective.size();
  out.toucher_parameters = objective.toucher_size();
  out.kicker_parameters = kp->size();
  auto backend = eval::MakeThreadBackend(objective.Factory(worlds), c.world.Workers(c.threads));
  if (resume) ClearRunFinished(dir);
  if (!resume) {
    RefuseExistingRun(dir);
    c.world.RecordPhysics();
    // copies of the seeds as the run saw them, read back by --resume
    c.toucher_copy = "seed_toucher.json";
    c.kicker_copy = "seed_kicker.json";
    skill::SaveSkills(dir + "/seed_toucher.json", {ts});
    skill::SaveSkills(dir + "/seed_kicker.json", {ks});
    if (!c.kicker_reduced.empty())
      c.kicker_reduced_copy = CopyIntoRun(dir, c.kicker_reduced, "seed_kicker_reduced.json");
    nlohmann::json record = ToRecord(c);
    record["parameters"] = out.parameters;
    record["toucher_parameters"] = out.toucher_parameters;
    record["kicker_parameters"] = out.kicker_parameters;
    WriteRunRecord(dir, "kickoff", record);
  }
  control.Log(std::to_string(out.parameters) + " parameters (toucher " +
              std::to_string(out.toucher_parameters) + ", kicker " +
              std::to_string(out.kicker_parameters) + ", delay 1), " + std::to_string(kc.trials) +
              " trial(s), run " + dir);
  out.summary = RunGenerations(objective, *backend, c.optimize, dir, resume, "kickoff", control);
  // the final mean too (the recommendation under noise)
  KickoffCandidate mean;
  std::string error;
  if (objective.Decode(out.summary.mean_x, &mean, &error)) {
    const uint64_t seed = c.optimize.seed;
    const int64_t generations = out.summary.generations;
    SaveCandidate(
        mean, dir + "/mean_toucher.json", dir + "/mean_kicker.json",
        [&](skill::Skill* sk) { eval::MarkAsFinalMean("kickoff", generations, seed, sk); });
  }
  if (!out.summary.interrupted) MarkRunFinished(dir, out.summary);
  out.config = std::move(c);
  return out;
}

struct Players {
  skill::Skill toucher, kicker;
  task::KickoffPlayers view;
};

void LoadPlayers(const KickoffEvalConfig& c, Players* p) {
  p->toucher = skill::LoadSkill(c.toucher, "", c.skill_params);
  p->kicker = skill::LoadSkill(c.kicker, "", c.skill_params);
  if (skill::UsesSlotExecutor(c.toucher, p->toucher) ||
      skill::UsesSlotExecutor(c.kicker, p->kicker)) {
    throw InputError("ksobi kickoff", 0,
                     "the kickoff runs keyframe skills only (no slot-executor .xml)");
  }
  p->view.toucher = &p->toucher;
  p->view.kicker = &p->kicker;
  p->view.toucher_start = task::SkillStartPose(p->toucher);
  p->view.kicker_start = task::SkillStartPose(p->kicker);
  p->view.kicker_delay = std::isfinite(c.delay) ? c.delay : SkillKickoffDelay(p->kicker);
  p->view.toucher_delay =
      std::isfinite(c.toucher_delay) ? c.toucher_delay : SkillKickoffDelay(p->toucher);
}

nlohmann::json EvalJson(const task::KickoffEvaluation& e, const std::string& formation) {
  std::vector<double> xs, air;
  for (const auto& t : e.per_trial) {
    if (t.result.failure == task::KickoffFailure::kNone) {
      xs.push_back(t.result.ball_final.x());
      air.push_back(t.result.air_distance);
    }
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
          {"mean_time_to_goal_s", JsonOrNull(e.mean_time_to_goal)},
          {"mean_time_touch_to_goal_s", JsonOrNull(e.mean_time_touch_to_goal)},
          {"fitness", e.fitness},
          {"failures", e.failures},
          {"failure_counts", e.failure_counts},
          {"mean_ball_x", JsonOrNull(e.mean_ball_x)},
          {"sd_ball_x", JsonOrNull(e.sd_ball_x)},
          {"mean_air_distance", JsonOrNull(e.mean_air_distance)},
          {"ball_x", xs},
          {"air_distance", air},
          {"seed", e.seed},
          {"per_trial", per}};
}

}  // namespace

KickoffRunConfig::KickoffRunConfig() {
  optimize.population = 8;
  optimize.generations = 5;
  optimize.sigma0 = 2.0;
  objective.delay0 = std::nan("");
}

KickoffRunConfig ReadKickoffRunConfig(const nlohmann::json& record, const std::string& source) {
  if (!record.contains("record")) return FromFlatRecord(record, source);
  KickoffRunConfig c;
  FromRecord(record, source, &c);
  return c;
}

nlohmann::json KickoffRunResult::ToJson() const {
  nlohmann::json j = {{"run_dir", dir},
                      {"generations", summary.generations},
                      {"evaluations", summary.evaluations},
                      {"best_fitness", JsonOrNull(summary.best_fitness)},
                      {"reason", summary.reason},
                      {"interrupted", summary.interrupted},
                      {"best_toucher", dir + "/best_toucher.json"},
                      {"best_kicker", dir + "/best_kicker.json"},
                      {"seed", config.optimize.seed},
                      {"parameters", parameters}};
  // every evaluation failed: there is no best candidate (and no best_*.json)
  if (!has_best()) j["best_toucher"] = j["best_kicker"] = nullptr;
  return j;
}

KickoffRunResult RunKickoffOptimization(KickoffRunConfig config, const std::string& dir,
                                        const RunControl& control) {
  return Execute(std::move(config), dir, false, control);
}

KickoffRunResult ResumeKickoffOptimization(const std::string& dir, const ResumeOptions& resume,
                                           const RunControl& control) {
  KickoffRunConfig c = ReadKickoffRunConfig(ReadRunRecord(dir), dir + "/config.json");
  resume.ApplyTo(&c);
  if (!c.toucher_copy.empty()) c.toucher = dir + "/" + c.toucher_copy;
  if (!c.kicker_copy.empty()) c.kicker = dir + "/" + c.kicker_copy;
  if (!c.toucher_copy.empty() && !c.kicker_copy.empty()) c.skill_params.clear();  // JSON copies
  if (!c.kicker_reduced_copy.empty()) c.kicker_reduced = dir + "/" + c.kicker_reduced_copy;
  return Execute(std::move(c), dir, true, control);
}

KickoffRunResult RunOrResumeKickoffOptimization(const KickoffRunConfig& config,
                                                const std::string& dir, const ResumeOptions& resume,
                                                const RunControl& control) {
  if (!HoldsCheckpoint(dir)) return RunKickoffOptimization(config, dir, control);
  const KickoffRunConfig recorded = ReadKickoffRunConfig(ReadRunRecord(dir), dir + "/config.json");
  RequireSameConfiguration(dir, ToRecord(recorded), ToRecord(config),
                           {"toucher_copy", "kicker_copy", "kicker_reduced_copy",
                            "world.physics_in_effect", "optimize.generations", "world.sim"});
  return ResumeKickoffOptimization(dir, resume, control);
}

nlohmann::json EvaluateKickoffTable(const KickoffEvalConfig& c, const RunControl& control) {
  Players p;
  LoadPlayers(c, &p);
  if (const auto e = c.task.Validate(); !e.empty())
    throw InputError("ksobi kickoff evaluate", 0, e);
  const task::KickoffTask task(c.task);
  // load every formation first: a malformed file fails before anything runs
  std::vector<task::Formation> formations;
  for (const auto& file : c.formations) formations.push_back(task::LoadFormation(file));
  auto run = [&](const task::Formation* f, const std::string& label) {
    // on servers: one agent connection per player, one worker per server
    const sim::WorldFactory wf = c.world.Factory(task::KickoffScene(f));
    const auto t0 = std::chrono::steady_clock::now();
    const task::KickoffEvaluation e = task::EvaluateKickoff(
        wf, task, c.fitness, p.view, f, c.trials, c.seed, c.world.Workers(c.threads));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char line[256];
    std::snprintf(line, sizeof line,
                  "%-16s %3d trials: goals %3d (%5.1f %%), disallowed %d, failures %d, ball x "
                  "%.2f m, %.1f s",
                  label.c_str(), e.trials, e.goals, 100 * e.goal_rate, e.goals_disallowed,
                  e.failures, std::isfinite(e.mean_ball_x) ? e.mean_ball_x : -1.0, s);
    control.Log(line);
    return EvalJson(e, label);
  };
  nlohmann::json j = run(nullptr, "none");
  if (!formations.empty()) {
    j["formations"] = nlohmann::json::array();
    for (const auto& f : formations) j["formations"].push_back(run(&f, f.name));
  }
  j["toucher"] = c.toucher;
  j["kicker"] = c.kicker;
  j["kicker_delay_s"] = p.view.kicker_delay;
  j["toucher_delay_s"] = p.view.toucher_delay;
  j["rule"] = c.task.server_rule ? "server" : "2014";
  j["settle_s"] = c.task.settle;
  j["goal_bonus"] = c.fitness.goal_bonus;
  j["goal_time_weight"] = c.fitness.goal_time_weight;
  j["sim"] = c.world.sims.empty() ? nlohmann::json("embedded") : nlohmann::json(c.world.sims);
  j["physics"] = c.world.physics;
  if (!c.out.empty()) {
    std::filesystem::create_directories(c.out);
    WriteFileAtomic(c.out + "/kickoff_eval.json", j.dump(1) + "\n");
  }
  return j;
}

}  // namespace ksobi::learn
