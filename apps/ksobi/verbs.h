#pragma once
// each verb registers its CLI11 subcommand

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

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

/// A seed file of the run in `run_dir` on --resume: the run's own copy, if its config.json
/// records one under `copy_key` (since session 6: the path the run was started with may have
/// been overwritten since, e.g. by shipping the run's best under the seed's name), else
/// `recorded`, the path in config.json.
std::string RunSeedFile(const nlohmann::json& config, const std::string& run_dir,
                        const char* copy_key, const std::string& recorded);

/// The world options of a verb that runs episodes: --sim (repeatable), --connect-timeout,
/// --cycle-timeout (sim_options.cc).
struct SimOptions {
  std::vector<std::string> sims;
  std::vector<std::string> physics;  ///< --physics KEY=VALUE: the embedded world's physics
  int connect_timeout_ms = sim::kDefaultConnectTimeoutMs;
  int cycle_timeout_ms = sim::kDefaultCycleTimeoutMs;

  /// The --sim servers (empty: the embedded world); InputError naming --sim.
  std::vector<sim::SimsparkAddress> Servers() const;
  /// `scene` with the --physics settings applied; InputError naming --physics.
  sim::SceneConfig Scene(sim::SceneConfig scene) const;
  /// Where --sim's servers are, with the timeouts (no servers: the embedded world).
  sim::NetworkOptions Network() const;
  /// One world per call (sim::MakeWorldFactory): the embedded world of `scene` with the
  /// --physics settings without --sim servers, else network worlds with the scene's robots.
  sim::WorldFactory Factory(sim::SceneConfig scene) const;
  /// The same for one robot of `type`.
  sim::WorldFactory Factory(int type) const;
  /// Network worlds of one robot of `type`; InputError naming --sim without servers.
  sim::WorldFactory NetworkFactory(int type) const;
  /// For a run's config.json (--resume reads them back; a config without them keeps the defaults).
  /// `keep_servers`: --sim was given again with --resume and stays (a restarted server
  /// listens on new ports); everything else comes from the record.
  nlohmann::json ToJson() const;
  void FromJson(const nlohmann::json& j, bool keep_servers = false);
};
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
void RegisterKickoff(CLI::App& app);
void RegisterTrace(CLI::App& app);
void RegisterTransfer(CLI::App& app);

/// `ksobi kickoff evaluate`'s options (also the demo's kickoff step).
struct KickoffEvalOptions {
  std::string toucher, kicker;  ///< "": the shipped defaults
  std::string
      formation;    ///< "": no opponents only; "all": then every shipped formation; else a file
  std::string out;  ///< "" or a directory for kickoff_eval.json
  int trials = 20, threads = 1;
  uint64_t seed = 1;
  double delay = std::nan("");          ///< not given: the kicker's metadata
  double toucher_delay = std::nan("");  ///< not given: the toucher's metadata
  double settle = skill::kDefaultSettle, goal_bonus = 0.0, goal_time_weight = 0.0;
  double toucher_min_move = 0.0;  ///< m, KickoffTaskConfig::toucher_min_move
  bool server_rule = false;
  bool json = false;  ///< quiet: no progress lines on stderr
  SimOptions sim;     ///< --sim: the kick-offs on a SimSpark server (one agent per player)
};
/// The goal rate of a toucher + kicker pair without opponents, then against the formations:
/// the JSON of `ksobi kickoff evaluate --json` (also written to out/kickoff_eval.json).
nlohmann::json EvaluateKickoffTable(const KickoffEvalOptions& o);

}  // namespace ksobi::app
