#pragma once
/// `ksobi kickoff optimize|evaluate` as a library: the joint CMA-ES optimization of the
/// kick-off pair (toucher, kicker, the kicker's delay) in a run directory with its record,
/// seed copies, checkpoints and resume; and the goal rates of a pair without opponents and
/// against formations (the Table 3 analogue).

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/learn/kick_run.h"
#include "ksobi/learn/kickoff_objective.h"
#include "ksobi/learn/run.h"
#include "ksobi/learn/world_config.h"

namespace ksobi::learn {

struct KickoffRunConfig {
  std::string toucher, kicker;            ///< seed skills
  std::vector<std::string> skill_params;  ///< parameter files of .skl seeds
  std::string kicker_reduced;  ///< the kicker's `ksobi reduce` file; "": default reduction
  int kicker_last_frame = -1;  ///< default reduction: frozen after it (-1: kick keyframe + 10)
  /// delay0 NaN: the kicker's metadata (SkillKickoffDelay); delay_min is at most delay0
  KickoffObjectiveConfig objective;
  eval::OptimizeConfig optimize;
  WorldConfig world;
  int threads = 1;  ///< 0: all cores (on servers: one per server)
  std::string toucher_copy, kicker_copy, kicker_reduced_copy;  ///< set by the run

  KickoffRunConfig();
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("toucher", s.toucher);
    v("kicker", s.kicker);
    v("skill_params", s.skill_params);
    v("kicker_reduced", s.kicker_reduced);
    v("kicker_last_frame", s.kicker_last_frame);
    v("objective", s.objective);
    v("optimize", s.optimize);
    v("world", s.world);
    v("threads", s.threads);
    v("toucher_copy", s.toucher_copy);
    v("kicker_copy", s.kicker_copy);
    v("kicker_reduced_copy", s.kicker_reduced_copy);
  }
};

/// Reads a run's record: this code's (record 2), or the flat one written before it.
KickoffRunConfig ReadKickoffRunConfig(const nlohmann::json& record, const std::string& source);

struct KickoffRunResult {
  std::string dir;
  KickoffRunConfig config;
  int parameters = 0, toucher_parameters = 0, kicker_parameters = 0;
  eval::RunSummary summary;
  bool has_best() const { return std::isfinite(summary.best_fitness); }
  /// `ksobi kickoff optimize --json`: run_dir, generations, evaluations, best_fitness, reason,
  /// interrupted, best_toucher, best_kicker, seed, parameters.
  nlohmann::json ToJson() const;
};

/// A new run in `dir`; the final mean is saved as DIR/mean_toucher.json, mean_kicker.json.
KickoffRunResult RunKickoffOptimization(KickoffRunConfig config, const std::string& dir,
                                        const RunControl& control);
/// The run in `dir`, continued from its checkpoint.
KickoffRunResult ResumeKickoffOptimization(const std::string& dir, const ResumeOptions& resume,
                                           const RunControl& control);
/// `ksobi kickoff optimize --or-resume`: the run in `dir` continued if it holds a checkpoint,
/// else a new run there; InputError if the recorded configuration differs from `config` in
/// more than what --resume may change and the run's copies of its seeds (as
/// RunOrResumeKickOptimization).
KickoffRunResult RunOrResumeKickoffOptimization(const KickoffRunConfig& config,
                                                const std::string& dir, const ResumeOptions& resume,
                                                const RunControl& control);

/// The goal rates of a pair (`ksobi kickoff evaluate`, the demo's kick-off step).
struct KickoffEvalConfig {
  std::string toucher, kicker;            ///< skill files
  std::vector<std::string> skill_params;  ///< parameter files of .skl skills
  std::vector<std::string> formations;    ///< opponent formation files (after "none")
  std::string out;                        ///< "" or a directory for kickoff_eval.json
  int trials = 20, threads = 1;           ///< threads 0: all cores
  uint64_t seed = 1;
  double delay = std::nan("");          ///< NaN: the kicker's metadata
  double toucher_delay = std::nan("");  ///< NaN: the toucher's metadata
  task::KickoffTaskConfig task;         ///< settle, server_rule, toucher_min_move, ...
  task::KickoffFitnessConfig fitness;   ///< goal_bonus, goal_time_weight
  WorldConfig world;
};
/// Without opponents, then against each formation: the JSON of `ksobi kickoff evaluate
/// --json` (also written to OUT/kickoff_eval.json); a line per formation to control.log.
nlohmann::json EvaluateKickoffTable(const KickoffEvalConfig& config, const RunControl& control);

}  // namespace ksobi::learn
