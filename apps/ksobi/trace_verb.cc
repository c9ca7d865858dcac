// `ksobi trace SKILL -o FILE`: one kick trial on any world, recorded per cycle (sim/trace.h),
// for `ksobi calibrate --trace`

#include <cstdio>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/sim/trace.h"
#include "ksobi/skill/formats/skill_io.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterTrace(CLI::App& app) {
  struct Opts {
    std::string file, name, start, out;
    std::vector<std::string> params;
    SimOptions sim;
    double settle = skill::kDefaultSettle;
    int type = 0;
    uint64_t seed = 1;
    bool json = false, slot = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "trace", "record one kick trial per cycle (commands, percepts, ground truth)");
  cmd->add_option("skill", o->file, "skill file (.json, .skl, .xml)")->required();
  cmd->add_option("--skill", o->name, "skill name in the file (default: the first)");
  cmd->add_option("--params", o->params, "parameter files for .skl");
  cmd->add_option("--start", o->start,
                  "torso offset from the ball DX,DY,YAW; default: the skill's metadata");
  cmd->add_option("--settle", o->settle, "seconds standing before the skill")->check(kNonNegative);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--seed", o->seed, "seed of the trial noise");
  cmd->add_flag("--slot", o->slot, "run with the slot executor (default for .xml)");
  cmd->add_option("-o,--out", o->out, "the trace file to write")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddSimOptions(cmd, &o->sim);
  cmd->callback([o] {
    const auto servers = o->sim.Servers();
    if (servers.size() > 1) throw InputError("--sim", 0, "a trace is recorded on one world");
    const skill::Skill s = skill::LoadSkill(o->file, o->name, o->params);
    task::KickTaskConfig tc;
    tc.settle = o->settle;
    tc.set_executor(skill::ChooseExecutor(o->file, s, o->slot));
    tc.stop_on_failure = false;  // the whole episode: a fall is part of what is compared
    const task::StartPose start = o->start.empty() ? task::SkillStartPose(s) : ParseStart(o->start);
    const std::unique_ptr<sim::Simulator> world = o->sim.Factory(o->type)();
    const std::string label = servers.empty() ? "embedded" : servers[0].ToString();
    sim::TracingWorld rec(*world, label);
    const task::KickResult r =
        task::KickTask(tc).RunTrial(rec, s, start, task::TrialSeed(o->seed, 0), false);
    sim::Trace t = rec.TakeTrace();
    t.note = "ksobi trace " + o->file + " --seed " + std::to_string(o->seed) + " --settle " +
             std::to_string(o->settle) + " (" + s.name + ")";
    sim::WriteTrace(t, o->out);
    const nlohmann::json j = {{"file", o->out},
                              {"world", label},
                              {"cycles", t.cycles.size()},
                              {"failure", r.failure == task::Failure::kNone
                                              ? nlohmann::json()
                                              : nlohmann::json(task::FailureName(r.failure))},
                              {"detail", r.detail},
                              {"ball_final", {r.ball_final.x(), r.ball_final.y()}},
                              {"seed", o->seed}};
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
    } else {
      const std::string failure = r.failure == task::Failure::kNone
                                      ? ""
                                      : ", failure " + std::string(task::FailureName(r.failure));
      std::printf("%s: %zu cycles on %s, ball at (%.2f, %.2f)%s\n", o->out.c_str(), t.cycles.size(),
                  label.c_str(), r.ball_final.x(), r.ball_final.y(), failure.c_str());
    }
    // the one trial a world fault: the trace records no kick
    if (r.failure == task::Failure::kWorldFault) {
      throw WorldFaultRun("the trial on " + label + " hit a world fault (" + r.detail +
                          "): the trace records no kick");
    }
  });
}

}  // namespace ksobi::app
