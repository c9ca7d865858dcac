#pragma once
// each verb registers its CLI11 subcommand

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/learn/kick_run.h"
#include "ksobi/learn/run.h"
#include "ksobi/learn/world_config.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/runner.h"
#include "ksobi/task/evaluate.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::app {

/// ksobi's exit status when every trial of an evaluation hit a world fault (no server
/// answered --sim, or the physics blew up): the figures it printed measure no kick. 0 is
/// success, 1 an error (bad input), CLI11's 100-127 a command line it could not parse.
inline constexpr int kExitWorldFaults = 3;
/// Thrown by a verb after it printed its results, when every trial hit a world fault;
/// main() prints it and exits with kExitWorldFaults.
class WorldFaultRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// Throws WorldFaultRun when every trial of `e` hit a world fault; `where` names the trials in
/// the message (e.g. "on simspark://127.0.0.1:3100,3200").
void FailIfAllWorldFaults(const task::Evaluation& e, const std::string& where);

/// "DX,DY,YAW" (m, m, deg) of a --start option; throws InputError naming --start.
task::StartPose ParseStart(const std::string& text);

/// The world options of a verb that runs episodes (--sim, --physics, --connect-timeout,
/// --cycle-timeout: AddSimOptions).
using SimOptions = learn::WorldConfig;

/// Thrown by a verb to end the program with `code` after its message (main prints
/// "ksobi: MESSAGE" if not empty): e.g. 130 after an interrupted run was checkpointed.
struct ExitStatus {
  int code = 0;
  std::string message;
};
/// The exit status of a run stopped by a signal: 128 + the signal (130 for Ctrl-C).
inline int InterruptedStatus(int signal) { return 128 + (signal > 0 ? signal : 2); }

/// What --resume may change, as given on `cmd`: --generations N (more) and --sim (the
/// servers' new addresses); the rest comes from the run's record.
learn::ResumeOptions ResumeOptionsOf(const CLI::App& cmd, int generations,
                                     const std::vector<std::string>& sims);

/// After a run verb printed its result: ExitStatus 130 (143) if a signal stopped it, or
/// WorldFaultRun if every evaluation hit a world fault; nothing else.
void EndRun(const eval::RunSummary& summary, int signal);

using Clock = std::chrono::steady_clock;
/// How a run verb shows a run: log lines as "ksobi VERB: LINE", a progress line per
/// generation (every `every`-th and the last), nothing with `quiet` (--json). With `since`,
/// every line starts with the seconds since then instead (the demo). `stop` is set by SIGINT
/// and SIGTERM (learn::StopOnSignals).
learn::RunControl ConsoleControl(const std::string& verb, bool quiet, const std::atomic<bool>* stop,
                                 int every = 1, const Clock::time_point* since = nullptr);

/// Option checks whose errors say what is allowed ("--trials: must be a positive number, got
/// '-1'"); CLI11's own name a range up to the largest double.
extern const CLI::Validator kPositive;     ///< a number above 0
extern const CLI::Validator kNonNegative;  ///< a number, 0 or more
/// What a command-line error says: CLI11's text, with "A subcommand is required" replaced by
/// the unknown word and the verbs of its level (or the verbs a bare verb needs). `argv` as
/// given to main.
std::string CommandLineError(const CLI::App& app, const CLI::Error& e, int argc, char** argv);
/// Registers --physics KEY=VALUE (repeatable) into `physics`; `scope` starts its help (e.g.
/// "with --trace: "). Every verb that changes the embedded physics uses it.
void AddPhysicsOption(CLI::App* cmd, std::vector<std::string>* physics, const char* scope = "");
/// `scene` with the --physics settings applied (sim::ApplyPhysicsSettings); InputError naming
/// --physics.
sim::SceneConfig WithPhysics(sim::SceneConfig scene, const std::vector<std::string>& physics);
/// Registers --sim, --physics, --connect-timeout and --cycle-timeout; `what` is the unit per server
/// ("worker", "worker thread").
void AddSimOptions(CLI::App* cmd, SimOptions* o, const char* what = "worker");
/// --threads, --backend threads|mpi, --job-timeout (its 0 explained by `timeout_default`).
/// --population, --generations, --seed, --sigma (`sigma_help`: its unit), --restarts of a
/// CMA-ES run, with their defaults shown.
void AddCmaesOptions(CLI::App* cmd, eval::OptimizeConfig* optimize, const char* sigma_help,
                     const char* seed_help = "seed of CMA-ES and of the trial noise");
void AddBackendOptions(CLI::App* cmd, int* threads, std::string* backend, double* job_timeout,
                       const std::string& timeout_default);

void RegisterBenchSim(CLI::App& bench);
void RegisterCalibrate(CLI::App& app);
void RegisterSkill(CLI::App& app);
void RegisterEvaluate(CLI::App& app);
void RegisterReduce(CLI::App& app);
void RegisterObserve(CLI::App& app);
void RegisterOptimize(CLI::App& app);
void RegisterReport(CLI::App& app);
void RegisterDemo(CLI::App& app);
void RegisterBenchCmaes(CLI::App& bench);
void RegisterBenchEvaluate(CLI::App& bench);
void RegisterServe(CLI::App& app);
void RegisterBenchServe(CLI::App& bench);
void RegisterBenchSoak(CLI::App& bench);
void RegisterKickoff(CLI::App& app);
void RegisterTrace(CLI::App& app);
void RegisterTransfer(CLI::App& app);
void RegisterSupervise(CLI::App& app);
void RegisterWalk(CLI::App& app);
void RegisterGame(CLI::App& app);
void RegisterGetup(CLI::App& app);
void RegisterApproach(CLI::App& app);
void RegisterBenchWalk(CLI::App& bench);
void RegisterWorldModel(CLI::App& app);
void RegisterAgent(CLI::App& app);
void RegisterRules(CLI::App& app);

}  // namespace ksobi::app
