#pragma once
/// `ksobi walk optimize|evaluate` as a library: CMA-ES over a walk parameter set's searched
/// keys against the go-to-target course (WalkObjective), in a run directory with its record,
/// a copy of the seed set, checkpoints and resume, on threads, under MPI or on SimSpark
/// servers; validated into DIR/chosen.json (the set to ship); and the course figures of a set.

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/validation.h"
#include "ksobi/learn/kick_run.h"
#include "ksobi/learn/run.h"
#include "ksobi/learn/walk_objective.h"
#include "ksobi/learn/world_config.h"

namespace ksobi::learn {

struct WalkRunConfig {
  std::string params;  ///< the seed parameter set's file
  int robot_type = 0;
  WalkObjectiveConfig objective;
  eval::OptimizeConfig optimize;
  int validate = 20;  ///< course trials validating the best and the mean (0: none)
  double max_fall_rate = 0.05;
  WorldConfig world;
  std::string backend = "threads";  ///< threads | mpi
  int threads = 0;                  ///< 0: all cores (on servers: one per server)
  double job_timeout = 0;           ///< --backend mpi; 0: 30 s + 10 x the trials' course limits
  /// with servers (world.sims): each candidate is also scored on the embedded world (the same
  /// trials; the fitness the mean of both), and the validation runs on both
  bool also_embedded = false;
  std::string params_copy;  ///< set by the run: its copy of the seed (read on resume)

  WalkRunConfig();
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("params", s.params);
    v("robot_type", s.robot_type);
    v("objective", s.objective);
    v("optimize", s.optimize);
    v("validate", s.validate);
    v("max_fall_rate", s.max_fall_rate);
    v("world", s.world);
    v("backend", s.backend);
    v("threads", s.threads);
    v("job_timeout", s.job_timeout);
    v("params_copy", s.params_copy);
    v("also_embedded", s.also_embedded);
  }
  std::string Validate() const;
};

struct WalkRunResult {
  bool mpi_worker = false;  ///< this process was an MPI worker rank: nothing below is set
  std::string dir;
  WalkRunConfig config;
  int parameters = 0;
  std::string backend;
  int workers = 0;
  eval::RunSummary summary;
  std::optional<eval::ValidationChoice> validation;
  std::string chosen_from;  ///< "best" or "mean" (with validation)
  bool has_best() const { return std::isfinite(summary.best_fitness); }
  /// `ksobi walk optimize --json`: run_dir, generations, evaluations, best_fitness, reason,
  /// interrupted, best_params, seed, parameters (+ chosen_params, chosen_from, validation).
  nlohmann::json ToJson() const;
};

/// A new run in `dir` (refused if it holds a run). The final mean is saved as DIR/mean.json.
WalkRunResult RunWalkOptimization(WalkRunConfig config, const std::string& dir,
                                  const RunControl& control);
/// The run in `dir`, continued from its checkpoint with its recorded configuration.
WalkRunResult ResumeWalkOptimization(const std::string& dir, const ResumeOptions& resume,
                                     const RunControl& control);
/// --or-resume: as RunOrResumeKickOptimization.
WalkRunResult RunOrResumeWalkOptimization(const WalkRunConfig& config, const std::string& dir,
                                          const ResumeOptions& resume, const RunControl& control);

/// The course figures of one parameter set (`ksobi walk evaluate`).
struct WalkEvalConfig {
  std::string params;  ///< parameter file
  int robot_type = 0;
  std::string course = "gototarget";
  behavior::CourseConfig course_config;
  int trials = 10, threads = 1;  ///< threads 0: all cores (on servers: one per server)
  uint64_t seed = 1;
  WorldConfig world;
};
/// behavior::CourseEvaluationToJson plus params, set, robot_type, sim.
nlohmann::json EvaluateWalkCourse(const WalkEvalConfig& config);

}  // namespace ksobi::learn
