// `ksobi getup evaluate --from front|back|side --trials N [--type T] [--seed S] [--json]
// [--sim simspark://HOST:PORT]`: N get-ups (learn::EvaluateGetups) from a topple onto that side,
// "side" alternating left and right. `ksobi getup optimize --from front|back`: CMA-ES over
// that side's get-up skill (learn::RunGetupOptimization). `ksobi getup push`: standing robots
// pushed (behavior::RunPushEpisode).

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/fall/getup_episode.h"
#include "ksobi/common/error.h"
#include "ksobi/common/json.h"
#include "ksobi/learn/getup_run.h"
#include "ksobi/robot/joints.h"
#include "ksobi/task/kick_task.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

std::string DefaultSkills() { return std::string(KSOBI_DATA_DIR) + "/skills"; }

struct EvalOpts {
  learn::GetupEvalConfig eval;
  bool json = false;
  std::string trace;  // CSV of every cycle
};

void RunEvaluate(EvalOpts o) {
  if (o.eval.skills.empty()) o.eval.skills = DefaultSkills();
  FILE* trace = o.trace.empty() ? nullptr : std::fopen(o.trace.c_str(), "w");
  if (!o.trace.empty() && !trace) throw InputError(o.trace, 0, "cannot write the trace");
  if (trace) std::fputs(behavior::GetupTraceCsvHeader().c_str(), trace);
  const learn::GetupEvaluation e = learn::EvaluateGetups(
      o.eval,
      trace ? [trace](int i, const behavior::GetupTraceRow&
                                 r) { std::fputs(behavior::GetupTraceCsvRow(i, r).c_str(), trace); }
            : std::function<void(int, const behavior::GetupTraceRow&)>());
  if (trace) std::fclose(trace);
  const std::vector<sim::SimsparkAddress> servers = o.eval.world.Servers();
  if (o.json) {
    nlohmann::json j = e.ToJson();
    j["from"] = o.eval.from;
    j["robot_type"] = o.eval.robot_type;
    j["seed"] = o.eval.seed;
    j["skills"] = o.eval.skills;
    j["sim"] = servers.empty() ? nlohmann::json("embedded") : nlohmann::json::array();
    for (const auto& a : servers) j["sim"].push_back(a.ToString());
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("get-up from %s, type %d, %d trials (seed %llu): success %.0f%%", o.eval.from.c_str(),
              o.eval.robot_type, e.trials, static_cast<unsigned long long>(o.eval.seed),
              100 * e.success_rate);
  if (e.successes > 0)
    std::printf(", time to stand mean %.2f s, max %.2f s\n", e.mean_time_s, e.max_time_s);
  else
    std::printf(", none stood within %.0f s\n", o.eval.trial.seconds);
  std::printf("  lying on the side asked: %d of %d; not toppled: %d; world faults: %d\n",
              e.lying_as_asked, e.trials, e.not_toppled, e.faults);
}

// the trial's settings both verbs share
void AddTrialOptions(CLI::App* cmd, learn::GetupTrialConfig* t) {
  cmd->add_option("--seconds", t->seconds, "s from the get-up's start to the stand")
      ->capture_default_str();
  cmd->add_option("--pose-noise", t->pose_noise_deg,
                  "deg, the fall pose's joints moved by up to this (the landing varies)")
      ->capture_default_str();
}

struct OptimizeOpts {
  learn::GetupRunConfig run;
  std::string out, resume;
  bool json = false;
};

struct PushOpts {
  double dv = 0.6, direction_deg = 0;
  int trials = 10, type = 0;
  uint64_t seed = 1;
  std::string skills;
  bool json = false;
};

void RunPush(const PushOpts& o) {
  const behavior::GetupSkills skills =
      behavior::LoadGetupSkills(o.skills.empty() ? DefaultSkills() : o.skills, o.type);
  int fell = 0, ok = 0, pushed = 0;
  double sum = 0;
  nlohmann::json runs = nlohmann::json::array();
  for (int i = 0; i < o.trials; ++i) {
    const uint64_t seed = task::TrialSeed(o.seed, i);
    const auto world = sim::MakeWorldFactory(sim::MakeScene(1, o.type), {}, seed)();
    behavior::PushEpisodeConfig c;
    const double a = (o.direction_deg + 360.0 * i / o.trials) * M_PI / 180;
    c.dv = Vec3(o.dv * std::cos(a), o.dv * std::sin(a), 0);
    const behavior::PushResult r = behavior::RunPushEpisode(*world, 0, skills, c);
    pushed += r.pushed;
    fell += r.fell;
    ok += r.getup.success;
    if (r.getup.success) sum += r.getup.time_to_stand_s;
    runs.push_back(
        {{"direction_deg", a * 180 / M_PI},
         {"fell", r.fell},
         {"success", r.getup.success},
         {"time_to_stand_s", JsonOrNull(r.getup.success ? r.getup.time_to_stand_s : NAN)},
         {"lying", behavior::FallStateName(r.getup.lying)}});
  }
  const double rate = static_cast<double>(ok) / o.trials;
  if (o.json) {
    std::printf("%s\n", nlohmann::json({{"success_rate", rate},
                                        {"fell", fell},
                                        {"pushed", pushed},
                                        {"trials", o.trials},
                                        {"dv", o.dv},
                                        {"robot_type", o.type},
                                        {"mean_time_s", JsonOrNull(ok ? sum / ok : NAN)},
                                        {"runs", runs}})
                            .dump()
                            .c_str());
    return;
  }
  std::printf(
      "pushes of %.2f m/s, type %d, %d trials (directions evenly around): fell %d, "
      "standing after %.0f%%\n",
      o.dv, o.type, o.trials, fell, 100 * rate);
}

}  // namespace

void RegisterGetup(CLI::App& app) {
  CLI::App* getup = app.add_subcommand("getup", "fall detection and get-up");
  getup->require_subcommand(1);
  {
    auto o = std::make_shared<EvalOpts>();
    learn::GetupEvalConfig& c = o->eval;
    CLI::App* cmd = getup->add_subcommand(
        "evaluate", "topple a robot onto a side N times, get it up, measure (success, time)");
    cmd->add_option("--from", c.from, "the side it lies on")
        ->check(CLI::IsMember({"front", "back", "side", "left", "right"}))
        ->required();
    cmd->add_option("--trials", c.trials, "get-ups (trial seeds from --seed)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--type", c.robot_type, "NAO type")->check(CLI::Range(0, 4));
    cmd->add_option("--seed", c.seed, "seed of the trials' fall variations")->capture_default_str();
    cmd->add_flag("--json", o->json, "print one JSON object");
    cmd->add_option("--skills", c.skills,
                    "directory of getup_front.json, getup_back.json, getup_side.json (default "
                    "data/skills)");
    cmd->add_option("--trace", o->trace, "CSV file of every cycle");
    AddTrialOptions(cmd, &c.trial);
    AddSimOptions(cmd, &c.world, "episode");
    cmd->callback([o] { RunEvaluate(*o); });
  }
  {
    auto o = std::make_shared<OptimizeOpts>();
    learn::GetupRunConfig& c = o->run;
    c.optimize.generations = 100;
    c.optimize.sigma0 = 5;
    CLI::App* cmd = getup->add_subcommand(
        "optimize", "CMA-ES over one side's get-up skill (angles and holds, mirrored left/right)");
    cmd->add_option("--from", c.objective.from,
                    "front | back | side: the skill optimized (side: the left's, mirrored)")
        ->check(CLI::IsMember({"front", "back", "side"}));
    cmd->add_option(
        "--skills", c.skills,
        "directory of the seeds getup_front.json, getup_back.json, getup_side.json (default "
        "data/skills)");
    cmd->add_option("--type", c.robot_type, "NAO type")->check(CLI::Range(0, 4));
    cmd->add_option("--trials", c.objective.trials, "get-ups per candidate (mean fitness)")
        ->check(kPositive)
        ->capture_default_str();
    AddCmaesOptions(cmd, &c.optimize, "initial step (deg for angles, 10 ms for holds)",
                    "seed of CMA-ES and of the trials");
    AddTrialOptions(cmd, &c.objective.trial);
    cmd->add_option("--trial-sides", c.objective.trial_sides,
                    "sides the trials topple onto in turn, e.g. front,back,side (default --from)");
    cmd->add_option("--hold-max", c.objective.hold_max, "s, upper bound of the holds")
        ->capture_default_str();
    cmd->add_flag("!--asymmetric", c.objective.symmetric,
                  "optimize the right limbs apart from the left (default: mirrored)");
    cmd->add_option("--threads", c.threads, "worker threads (0: all cores)")
        ->check(kNonNegative)
        ->capture_default_str();
    cmd->add_option("-o,--out", o->out, "run directory (default runs/getup-FROM-<seed>)");
    cmd->add_option("--resume", o->resume,
                    "continue the run in this directory (--generations N: up to N)");
    cmd->add_flag("--json", o->json, "print one JSON object at the end");
    AddSimOptions(cmd, &c.world, "worker thread");
    cmd->callback([o, cmd] {
      const learn::StopOnSignals signals;
      const learn::RunControl control = ConsoleControl("getup optimize", o->json, signals.stop());
      learn::GetupRunResult r;
      if (!o->resume.empty()) {
        r = learn::ResumeGetupOptimization(
            o->resume, ResumeOptionsOf(*cmd, o->run.optimize.generations, o->run.world.sims),
            control);
      } else {
        learn::GetupRunConfig c = o->run;
        if (c.skills.empty()) c.skills = DefaultSkills();
        const std::string dir = o->out.empty() ? "runs/getup-" + c.objective.from + "-" +
                                                     std::to_string(c.optimize.seed)
                                               : o->out;
        r = learn::RunGetupOptimization(c, dir, control);
      }
      if (o->json) {
        std::printf("%s\n", r.ToJson().dump().c_str());
      } else {
        std::fprintf(stderr,
                     "ksobi getup optimize: %s after %lld generations, %lld evaluations: best "
                     "fitness %.3f, best skill %s/best.json\n",
                     r.summary.reason.c_str(), static_cast<long long>(r.summary.generations),
                     static_cast<long long>(r.summary.evaluations), r.summary.best_fitness,
                     r.dir.c_str());
      }
      EndRun(r.summary, signals.signal());
    });
  }
  {
    auto o = std::make_shared<PushOpts>();
    CLI::App* cmd = getup->add_subcommand(
        "push", "push standing robots (directions evenly around), measure who stands after");
    cmd->add_option("--dv", o->dv, "m/s added to the torso's velocity")->capture_default_str();
    cmd->add_option("--direction", o->direction_deg, "deg of the first push (0: forward)");
    cmd->add_option("--trials", o->trials, "pushes")->check(CLI::PositiveNumber);
    cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
    cmd->add_option("--seed", o->seed, "seed of the worlds' beam noise");
    cmd->add_option("--skills", o->skills, "directory of the get-up skills (default data/skills)");
    cmd->add_flag("--json", o->json, "print one JSON object");
    cmd->callback([o] { RunPush(*o); });
  }
}

}  // namespace ksobi::app
