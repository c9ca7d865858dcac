// `ksobi evaluate SKILL ...`: the kick episode, its metrics, fitness and failure reasons

#include <atomic>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/sim/simspark/simspark_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "ksobi/task/evaluate.h"
#include "verbs.h"

namespace ksobi::app {

nlohmann::json EvaluationJson(const task::Evaluation& e, const task::FitnessConfig& f) {
  nlohmann::json per = nlohmann::json::array();
  for (const auto& t : e.per_trial) {
    const auto& r = t.result;
    per.push_back({{"seed", t.seed},
                   {"fitness", t.fitness},
                   {"failure", r.failure == task::Failure::kNone
                                   ? nlohmann::json()
                                   : nlohmann::json(task::FailureName(r.failure))},
                   {"detail", r.detail},
                   {"ball_final", {r.ball_final.x(), r.ball_final.y()}},
                   {"air_distance", r.air_distance},
                   {"angle_offset_deg", r.angle_offset_deg},
                   {"max_height", r.max_height},
                   {"touched", r.touched},
                   {"first_touch_keyframe", r.first_touch_keyframe},
                   {"goal_path", r.goal_path},
                   {"goal", r.goal},
                   {"play_stopped", r.play_stopped},
                   {"start", {r.start.dx, r.start.dy, r.start.yaw}}});
  }
  return {{"fitness", e.fitness},
          {"fitness_function", f.name},
          {"failure",
           e.failures == 0 ? nlohmann::json() : nlohmann::json(task::FailureName(e.first_failure))},
          {"failures", e.failures},
          {"failure_rate", e.trials ? static_cast<double>(e.failures) / e.trials : 0.0},
          {"ball_final", {e.ball_x, e.ball_y}},
          {"distance", e.distance},
          {"air_distance", e.air_distance},
          {"angle_offset_deg", e.angle_offset_deg},
          {"max_height", e.max_height},
          {"trials", e.trials},
          {"seed", e.seed},
          {"per_trial", per}};
}

void FailIfAllWorldFaults(const task::Evaluation& e, const std::string& where) {
  if (e.per_trial.empty()) return;
  for (const auto& t : e.per_trial) {
    if (t.result.failure != task::Failure::kWorldFault) return;
  }
  throw WorldFaultRun("every trial (" + std::to_string(e.per_trial.size()) + ") " + where +
                      " hit a world fault (" + e.per_trial[0].result.detail +
                      "): the figures measure no kick");
}

task::StartPose ParseStart(const std::string& text) {
  task::StartPose p;
  char c1 = 0, c2 = 0;
  std::istringstream is(text);
  if (!(is >> p.dx >> c1 >> p.dy >> c2 >> p.yaw) || c1 != ',' || c2 != ',') {
    throw InputError("--start", 0, "expected DX,DY,YAW (m, m, deg), got '" + text + "'");
  }
  return p;
}

namespace {

struct EvaluateOpts {
  std::string file, name, start, fitness = "initial";
  std::vector<std::string> params;
  SimOptions sim;
  double settle = skill::kDefaultSettle, touch_weight = 1.0, ball_x = 0.0;
  int type = 0, trials = 1, threads = 1;
  uint64_t seed = 1;
  bool json = false, slot = false;
};
void RunEvaluate(const EvaluateOpts& o) {
  const std::vector<sim::SimsparkAddress> servers = o.sim.Servers();
  const skill::Skill s = skill::LoadSkill(o.file, o.name, o.params);
  task::FitnessConfig f;
  f.name = o.fitness;
  f.touch_weight = o.touch_weight;
  if (const auto e = f.Validate(); !e.empty()) throw InputError("--fitness", 0, e);
  task::KickTaskConfig tc;
  tc.settle = o.settle;
  tc.ball_x = o.ball_x;
  tc.set_executor(skill::ChooseExecutor(o.file, s, o.slot));
  task::AdaptTaskToFitness(f, &tc);
  if (const auto e = tc.Validate(); !e.empty()) throw InputError("task config", 0, e);
  const task::StartPose start = o.start.empty() ? task::SkillStartPose(s) : ParseStart(o.start);
  const task::WorldFactory factory = o.sim.Factory(o.type);
  int threads = o.threads;
  if (!servers.empty()) {
    // a server hosts one episode at a time: one worker per server
    if (threads != static_cast<int>(servers.size()) && threads != 1 && !o.json) {
      std::fprintf(stderr,
                   "ksobi evaluate: --threads %d ignored: one worker per --sim server (%zu)\n",
                   threads, servers.size());
    }
    threads = static_cast<int>(servers.size());
  }
  const task::Evaluation e =
      task::EvaluateSkill(factory, task::KickTask(tc), f, s, start, o.trials, o.seed, threads);
  nlohmann::json j = EvaluationJson(e, f);
  j["skill"] = s.name;
  j["start"] = {start.dx, start.dy, start.yaw};
  j["robot_type"] = o.type;
  j["sim"] = servers.empty() ? nlohmann::json("embedded") : nlohmann::json::array();
  for (const auto& a : servers) j["sim"].push_back(a.ToString());
  j["physics"] = o.sim.physics;
  std::string where = servers.empty() ? "embedded" : "on";
  for (const auto& a : servers) where += " " + a.ToString();
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    FailIfAllWorldFaults(e, where);
    return;
  }
  std::printf("%s: %s fitness %.3f over %d trial(s) (seed %llu), failures %d\n", s.name.c_str(),
              f.name.c_str(), e.fitness, e.trials, static_cast<unsigned long long>(e.seed),
              e.failures);
  std::printf(
      "  ball at (%.2f, %.2f), %.2f m from its spot, angle offset %.1f deg, air distance %.2f m, "
      "max height %.2f m\n",
      e.ball_x, e.ball_y, e.distance, e.angle_offset_deg, e.air_distance, e.max_height);
  for (size_t i = 0; i < e.per_trial.size() && e.per_trial.size() > 1; ++i) {
    const auto& t = e.per_trial[i];
    std::printf(
        "  trial %zu: fitness %.3f ball (%.2f, %.2f)%s%s\n", i, t.fitness, t.result.ball_final.x(),
        t.result.ball_final.y(), t.result.failure == task::Failure::kNone ? "" : " failure: ",
        t.result.failure == task::Failure::kNone
            ? ""
            : (std::string(task::FailureName(t.result.failure)) + " (" + t.result.detail + ")")
                  .c_str());
  }
  if (e.trials == 1 && e.failures)
    std::printf("  failure: %s (%s)\n", std::string(task::FailureName(e.first_failure)).c_str(),
                e.per_trial[0].result.detail.c_str());
  FailIfAllWorldFaults(e, where);
}

}  // namespace

void RegisterEvaluate(CLI::App& app) {
  auto o = std::make_shared<EvaluateOpts>();

  CLI::App* cmd =
      app.add_subcommand("evaluate", "run the kick episode: metrics, fitness, failure reasons");
  cmd->add_option("skill", o->file, "skill file (.json, .skl, .xml)")->required();
  cmd->add_option("--skill", o->name, "skill name in the file (default: the first)");
  cmd->add_option("--params", o->params, "parameter files for .skl");
  cmd->add_option(
      "--start", o->start,
      "torso offset from the ball DX,DY,YAW (m, m, deg); default: the skill's metadata");
  cmd->add_option("--settle", o->settle, "seconds standing before the skill (league optimizers: 3)")
      ->check(kNonNegative);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--ball-x", o->ball_x,
                  "x of the ball's spot (default 0, the centre spot; e.g. -10 so that no goal net "
                  "stops a long kick); "
                  "the fitness measures from it");
  cmd->add_option("--fitness", o->fitness, "initial | accuracy | air | touch");
  cmd->add_option("--touch-weight", o->touch_weight,
                  "touch fitness: 10 - W x the distance the ball moved (default 1)");
  cmd->add_option("--trials", o->trials, "trials (mean fitness)")->check(kPositive);
  cmd->add_option("--threads", o->threads, "worker threads")->check(kPositive);
  cmd->add_option("--seed", o->seed, "seed of the trial noise");
  cmd->add_flag("--slot", o->slot, "run with the slot executor (default for .xml)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddSimOptions(cmd, &o->sim);
  cmd->callback([o] { RunEvaluate(*o); });
}

}  // namespace ksobi::app
