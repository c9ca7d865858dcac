// `ksobi optimize SKILL ...`: CMA-ES over a skill's reduced parameters (learn::KickRun), on
// threads, under MPI or on SimSpark servers; the flags map onto a learn::KickRunConfig

#include <cstdio>

#include "ksobi/learn/kick_run.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct OptimizeOpts {
  learn::KickRunConfig run;
  std::string out, resume;
  bool or_resume = false, json = false;
};

void Report(const learn::KickRunResult& r, bool json) {
  if (json) {
    std::printf("%s\n", r.ToJson().dump().c_str());
    return;
  }
  const auto& s = r.summary;
  if (!r.has_best()) {
    std::fprintf(stderr,
                 "ksobi optimize: %s after %lld generations, %lld evaluations: every candidate "
                 "failed, no best skill\n",
                 s.reason.c_str(), static_cast<long long>(s.generations),
                 static_cast<long long>(s.evaluations));
  } else {
    std::fprintf(stderr,
                 "ksobi optimize: %s after %lld generations, %lld evaluations: best fitness %.3f, "
                 "best skill %s/best.json\n",
                 s.reason.c_str(), static_cast<long long>(s.generations),
                 static_cast<long long>(s.evaluations), s.best_fitness, r.dir.c_str());
  }
}

// --validate, --max-fall-rate, --validate-sim
void AddValidationOptions(CLI::App* cmd, learn::KickRunConfig* run) {
  learn::KickRunConfig& c = *run;
  cmd->add_option("--validate", c.validate,
                  "after the run, evaluate the best candidate and the final mean on N fresh trials "
                  "and write chosen.json")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--max-fall-rate", c.max_fall_rate,
                  "with --validate: prefer options that fell in at most this fraction")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--validate-sim", c.validate_sims,
                  "with --validate: validate on this simspark:// server instead of the run's world "
                  "(e.g. an embedded run's choice on rcssserver3d); repeat for several servers");
}

}  // namespace

void AddCmaesOptions(CLI::App* cmd, eval::OptimizeConfig* optimize, const char* sigma_help,
                     const char* seed_help) {
  cmd->add_option("--population", optimize->population, "lambda (0: CMA-ES default)")
      ->capture_default_str();
  cmd->add_option("--generations", optimize->generations, "generations")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--seed", optimize->seed, seed_help)->capture_default_str();
  cmd->add_option("--sigma", optimize->sigma0, sigma_help)->capture_default_str();
  cmd->add_option("--restarts", optimize->restarts, "none | ipop | bipop")->capture_default_str();
}

void AddBackendOptions(CLI::App* cmd, int* threads, std::string* backend, double* job_timeout,
                       const std::string& timeout_default) {
  cmd->add_option("--threads", *threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--backend", *backend, "threads | mpi (run under mpirun)")
      ->check(CLI::IsMember({"threads", "mpi"}))
      ->capture_default_str();
  cmd->add_option("--job-timeout", *job_timeout,
                  "--backend mpi: seconds before a job that has not come back goes to another "
                  "rank, which is given up (0: " +
                      timeout_default + ")")
      ->check(kNonNegative)
      ->capture_default_str();
}

void RegisterOptimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeOpts>();
  learn::KickRunConfig& c = o->run;
  CLI::App* cmd =
      app.add_subcommand("optimize", "CMA-ES over a skill's reduced parameters (threads or MPI)");
  cmd->add_option("skill", c.skill, "seed skill");
  cmd->add_option("--skill", c.skill_name, "skill name in the file");
  cmd->add_option("--params", c.skill_params, "parameter files for a .skl skill");
  cmd->add_option("--reduced", c.reduced,
                  "parametrization from `ksobi reduce` (default: the default reduction)");
  cmd->add_option("--fitness", c.objective.fitness.name, "initial | accuracy | air | touch")
      ->capture_default_str();
  cmd->add_option("--touch-weight", c.objective.fitness.touch_weight,
                  "touch fitness: 10 - W x the distance the ball moved")
      ->capture_default_str();
  AddCmaesOptions(cmd, &c.optimize,
                  "initial step (deg for angles and yaw, cm for x/y, 10 ms for holds)");
  cmd->add_option("--trials", c.objective.trials, "trials per candidate (mean fitness)")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--settle", c.objective.task.settle, "seconds standing before the skill")
      ->capture_default_str();
  cmd->add_option("--type", c.robot_type, "NAO type")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  cmd->add_option("--ball-x", c.objective.task.ball_x,
                  "x of the ball's spot (0: the centre spot; e.g. -10 so that no goal net stops a "
                  "long kick); the fitness measures from it")
      ->capture_default_str();
  AddBackendOptions(cmd, &c.threads, &c.backend, &c.job_timeout,
                    "30 + 10 x trials x (settle + 15 s time limit)");
  cmd->add_option("-o,--out", o->out, "run directory (default runs/optimize-<seed>)");
  CLI::Option* resume =
      cmd->add_option("--resume", o->resume,
                      "continue the run in this directory (its seeds are the run's copies; with "
                      "--generations N: up to N; with --sim: the run's servers now)");
  cmd->add_flag("--or-resume", o->or_resume,
                "if --out holds a run with a checkpoint, resume it (refused if these options "
                "differ from its record), else start it there: for `ksobi supervise`")
      ->excludes(resume);
  cmd->add_flag("--json", o->json, "print one JSON object at the end");
  AddSimOptions(cmd, &c.world, "worker thread");
  AddValidationOptions(cmd, &c);
  cmd->callback([o, cmd] {
    const learn::StopOnSignals signals;
    const learn::RunControl control = ConsoleControl("optimize", o->json, signals.stop());
    const learn::ResumeOptions ro =
        ResumeOptionsOf(*cmd, o->run.optimize.generations, o->run.world.sims);
    const std::string dir =
        o->out.empty() ? "runs/optimize-" + std::to_string(o->run.optimize.seed) : o->out;
    learn::KickRunResult r;
    if (!o->resume.empty())
      r = learn::ResumeKickOptimization(o->resume, ro, control);
    else if (o->or_resume)
      r = learn::RunOrResumeKickOptimization(o->run, dir, ro, control);
    else
      r = learn::RunKickOptimization(o->run, dir, control);
    if (r.mpi_worker) return;
    Report(r, o->json);
    EndRun(r.summary, signals.signal());
  });
}

}  // namespace ksobi::app
