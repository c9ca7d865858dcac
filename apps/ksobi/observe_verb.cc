// `ksobi observe --teacher SKILL | --recording FILE [--every K] [--absolute] -o SEED.json`:
// keyframe sampling (the thesis's KS step) and the seed's kick next to the teacher's

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/learn/observe.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/sampling/observation.h"
#include "ksobi/sampling/sampler.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "ksobi/task/evaluate.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct ObserveOpts {
  std::string teacher, recording, name, out, start;
  std::vector<std::string> params;
  int every = 3, type = 0, trials = 1;
  double settle = skill::kDefaultSettle;
  bool absolute = false, trim = false, json = false;
  uint64_t seed = 1;
};
// the human-readable report of `j` (the --json object)
void PrintObservation(const ObserveOpts& o, const nlohmann::json& j, const std::string& reduction) {
  std::printf(
      "observed %d cycles, sampled every %d: %d keyframes (%s), plant keyframe %d, kick "
      "keyframe %d%s\n",
      j["observations"].get<int>(), o.every, j["keyframes"].get<int>(),
      o.absolute ? "absolute" : "relative", j["plant_keyframe"].get<int>(),
      j["kick_keyframe"].get<int>(), o.trim ? " (after the trim)" : "");
  std::printf("%s\n", reduction.c_str());
  std::printf("%-10s %10s  %s\n", "kick", "distance", "failure");
  auto row = [&](const char* kick, const char* distance, const char* failure) {
    std::printf("%-10s %9.2fm  %s\n", kick, j[distance].get<double>(),
                j[failure].is_null() ? "-" : j[failure].get<std::string>().c_str());
  };
  if (!o.teacher.empty()) row("teacher", "teacher_distance", "teacher_failure");
  row("seed", "seed_distance", "seed_failure");
  std::printf("wrote %s\n", o.out.c_str());
}

void RunObserve(const ObserveOpts& o) {
  learn::ObserveConfig oc;
  oc.teacher = o.teacher;
  oc.recording = o.recording;
  oc.skill_name = o.name;
  oc.skill_params = o.params;
  if (!o.start.empty()) oc.recording_start = ParseStart(o.start);
  oc.sampler.every = o.every;
  oc.sampler.absolute = o.absolute;
  oc.robot_type = o.type;
  oc.settle = o.settle;
  oc.trim = o.trim ? "required" : "never";
  learn::Observed ob = learn::Observe(oc);
  const sim::WorldFactory wf = sim::MakeWorldFactory(sim::MakeScene(1, o.type));
  const robot::NaoDescription nao = robot::MakeNao(o.type);
  const sampling::SampleResult& res = ob.sampled;
  skill::Skill& seed = ob.seed;
  const skill::Skill& teacher = ob.teacher;
  const task::StartPose teacher_start = ob.teacher_start;
  const task::StartPose start = ob.seed_start;
  const int clamped = ob.clamped;
  seed.metadata[skill::kMetaRobotType] = std::to_string(o.type);
  skill::SaveSkills(o.out, {seed});

  // the parameter count before and after the thesis's reduction
  reduce::ReductionConfig rc;
  const auto params = reduce::Parametrization::Build(seed, nao, rc);

  // the seed's kick next to the teacher's
  task::FitnessConfig f;
  task::KickTaskConfig tc;
  tc.settle = o.settle;
  const task::Evaluation es =
      task::EvaluateSkill(wf, task::KickTask(tc), f, seed, start, o.trials, o.seed, 2);
  // keyframe indices of the written seed (with --trim: counted from its plant keyframe),
  // and of the observation before any trim
  const int removed = o.trim ? res.plant_keyframe : 0;
  const int seed_plant = res.plant_keyframe < 0 ? -1 : res.plant_keyframe - removed;
  const int seed_kick = res.kick_keyframe < 0 ? -1 : res.kick_keyframe - removed;
  nlohmann::json j = {
      {"keyframes", seed.keyframes.size()},
      {"plant_keyframe", seed_plant},
      {"kick_keyframe", seed_kick},
      {"observed_plant_keyframe", res.plant_keyframe},
      {"observed_kick_keyframe", res.kick_keyframe},
      {"trimmed", o.trim},
      {"start", {start.dx, start.dy, start.yaw}},
      {"kicking_leg", res.kicking_leg},
      {"observations", res.observations},
      {"every", o.every},
      {"seed_distance", es.ball_x},
      {"seed_failure",
       es.failures ? nlohmann::json(task::FailureName(es.first_failure)) : nlohmann::json()},
      {"seed_fitness", es.fitness},
      {"parameters_total", params.summary().total_angles},
      {"parameters_reduced", params.summary().angle_params},
      {"parameters_start", params.summary().start_params},
      {"clamped_targets", clamped},
      {"out", o.out}};
  if (!o.teacher.empty()) {
    task::KickTaskConfig tt = tc;
    tt.set_executor(ob.executor);
    const task::Evaluation et =
        task::EvaluateSkill(wf, task::KickTask(tt), f, teacher, teacher_start, o.trials, o.seed, 2);
    j["teacher_distance"] = et.ball_x;
    j["teacher_failure"] =
        et.failures ? nlohmann::json(task::FailureName(et.first_failure)) : nlohmann::json();
  } else {
    j["teacher_distance"] = nullptr;
  }
  if (o.json)
    std::printf("%s\n", j.dump().c_str());
  else
    PrintObservation(o, j, params.summary().Report());
}

}  // namespace

void RegisterObserve(CLI::App& app) {
  auto o = std::make_shared<ObserveOpts>();

  CLI::App* cmd = app.add_subcommand(
      "observe", "keyframe sampling: observe a teacher (live or recorded) into a seed skill");
  auto* t = cmd->add_option("--teacher", o->teacher,
                            "teacher skill, run live in the embedded world (.xml: slot executor)");
  auto* r = cmd->add_option("--recording", o->recording,
                            "recorded trajectory CSV (time + one column per joint)");
  t->excludes(r);
  cmd->add_option("--skill", o->name, "skill name in the teacher file");
  cmd->add_option("--params", o->params, "parameter files for a .skl teacher");
  cmd->add_option("--every", o->every, "sample every K cycles (3: 16.67 Hz, as the thesis)")
      ->check(kPositive);
  cmd->add_flag("--absolute", o->absolute, "all keyframes absolute (the thesis's footnote)");
  cmd->add_flag(
      "--trim", o->trim,
      "remove the keyframes before the plant; the seed starts at the teacher's plant pose "
      "(live teacher only)");
  cmd->add_option("--start", o->start,
                  "seed start pose DX,DY,YAW for a recording (default: -0.2,0,0)");
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--trials", o->trials, "trials when comparing the kicks")->check(kPositive);
  cmd->add_option("--seed", o->seed, "seed of the comparison trials");
  cmd->add_option("-o,--out", o->out, "seed skill to write (.json, .skl or .xml)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { RunObserve(*o); });
}

}  // namespace ksobi::app
