#pragma once
/// `ksobi approach optimize` as a library: CMA-ES over an approach parameter set's searched
/// keys (ApproachObjective) against the fixed-box experiment or the approach from anywhere,
/// in a run directory with its record, copies of the seed set and the kick, checkpoints and
/// resume, on threads or under MPI; the best and the final mean validated on fresh trials
/// into DIR/chosen.json (the set to ship).
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/validation.h"
#include "ksobi/learn/approach_objective.h"
#include "ksobi/learn/kick_run.h"  // ResumeOptions
#include "ksobi/learn/run.h"
#include "ksobi/learn/world_config.h"

namespace ksobi::learn {

struct ApproachRunConfig {
  std::string params;  ///< the seed parameter set's file ("" : the built-in defaults)
  std::string mode;    ///< overrides the seed's stabilization ("" keeps it)
  std::string kick;    ///< the kick's skill file
  std::string walk;    ///< the walk set's file
  int robot_type = 0;
  ApproachObjectiveConfig objective;
  eval::OptimizeConfig optimize;
  int validate = 100;  ///< trials validating the best and the mean (0: none)
  int reference_trials = 20;
  WorldConfig world;
  std::string backend = "threads";  ///< threads | mpi
  int threads = 0;                  ///< 0: all cores
  double job_timeout = 0;           ///< --backend mpi; 0: 30 s + 30 s x trials
  /// set by the run: its copies (read on resume)
  std::string params_copy, kick_copy, walk_copy;
  ApproachRunConfig();
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("params", s.params);
    v("mode", s.mode);
    v("kick", s.kick);
    v("walk", s.walk);
    v("robot_type", s.robot_type);
    v("objective", s.objective);
    v("optimize", s.optimize);
    v("validate", s.validate);
    v("reference_trials", s.reference_trials);
    v("world", s.world);
    v("backend", s.backend);
    v("threads", s.threads);
    v("job_timeout", s.job_timeout);
    v("params_copy", s.params_copy);
    v("kick_copy", s.kick_copy);
    v("walk_copy", s.walk_copy);
  }
  std::string Validate() const;
};

struct ApproachRunResult {
  bool mpi_worker = false;  ///< this process was an MPI worker rank: nothing below is set
  std::string dir;
  ApproachRunConfig config;
  int parameters = 0;
  std::string backend;
  int workers = 0;
  eval::RunSummary summary;
  std::optional<eval::ValidationChoice> validation;
  std::string chosen_from;  ///< "best" or "mean" (with validation)
  bool has_best() const { return std::isfinite(summary.best_fitness); }
  /// `ksobi approach optimize --json`: run_dir, generations, evaluations, best_fitness,
  /// reason, interrupted, best_params, seed, parameters, reference_distance_m (+
  /// chosen_params, chosen_from, validation).
  nlohmann::json ToJson() const;
};

/// A new run in `dir` (refused if it holds a run). The final mean is DIR/mean.json.
ApproachRunResult RunApproachOptimization(ApproachRunConfig config, const std::string& dir,
                                          const RunControl& control);
/// The run in `dir`, continued from its checkpoint with its recorded configuration.
ApproachRunResult ResumeApproachOptimization(const std::string& dir, const ResumeOptions& resume,
                                             const RunControl& control);
/// --or-resume: the run in `dir` if it holds a checkpoint (the same configuration required),
/// else a new one there.
ApproachRunResult RunOrResumeApproachOptimization(const ApproachRunConfig& config,
                                                  const std::string& dir,
                                                  const ResumeOptions& resume,
                                                  const RunControl& control);

}  // namespace ksobi::learn
