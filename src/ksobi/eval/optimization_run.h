#pragma once
/// One CMA-ES optimization of a RunProblem (a kick, a kickoff pair): generation by
/// generation it asks the optimizer, evaluates the candidates on a backend (re-evaluating
/// what must be retried), tells the results, appends the statistics to RUN_DIR/stats.csv,
/// has the problem save its best candidate (RUN_DIR/best.json for a kick) and writes an
/// atomic checkpoint (RUN_DIR/checkpoint.json). The run's record is learn's. A run resumed from its
/// directory produces exactly the generations an uninterrupted run would.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/eval/backend.h"
#include "ksobi/eval/run_problem.h"
#include "ksobi/results/stats.h"

namespace ksobi::eval {

struct OptimizeConfig {
  int population = 0;    ///< lambda; 0 = CMA-ES default 4 + 3 ln n
  int generations = 50;  ///< generations to run
  double sigma0 = 3.0;  ///< initial step in scaled units: deg for angles and yaw, cm for start x/y,
                        ///< 10 ms for holds
  uint64_t seed = 1;    ///< CMA-ES sampling and the trial noise of every candidate
  std::string restarts = "none";  ///< none | ipop | bipop
  std::string Validate() const;
};

/// Statistics of one generation (one stats.csv row).
using results::GenerationStats;

struct RunSummary {
  bool interrupted = false;
  std::string reason;  ///< why it stopped
  int64_t generations = 0;
  int64_t evaluations = 0;
  /// Evaluations of this call that were not retried: a result of the candidate, good or
  /// failed. 0 after evaluations: every one hit a world fault (a dead server).
  int64_t judged_evaluations = 0;
  int64_t evaluations_this_call = 0;
  bool AllWorldFaults() const { return evaluations_this_call > 0 && judged_evaluations == 0; }
  double best_fitness = 0;
  std::string run_dir;
  std::vector<double>
      mean_x;  ///< the final CMA-ES mean (physical units): the recommendation under noise
};

/// Called after every generation (progress output).
using ProgressFn = std::function<void(const GenerationStats&, int total_generations)>;

class OptimizationRun {
 public:
  /// A new run in `run_dir` (created; must not hold a checkpoint): RUN_DIR/stats.csv is
  /// started. The run's record (config.json) is its caller's (learn::WriteRunRecord).
  static std::unique_ptr<OptimizationRun> Start(const RunProblem& problem, Backend& backend,
                                                OptimizeConfig config, std::string run_dir);
  /// Resumes the run in `run_dir` from its checkpoint (the objective and backend must be
  /// built from the same configuration: the caller reads its record).
  static std::unique_ptr<OptimizationRun> Resume(const RunProblem& problem, Backend& backend,
                                                 OptimizeConfig config, std::string run_dir);
  ~OptimizationRun();

  /// Runs until `config.generations` are done, the optimizer terminates, or `stop` is set
  /// (checked between generations: the last finished generation is checkpointed).
  RunSummary Run(const ProgressFn& progress = {}, const std::atomic<bool>* stop = nullptr);

  /// Seed of candidate k of generation g (the trial noise); independent of the backend.
  static uint64_t CandidateSeed(uint64_t seed, int64_t generation, int k);

 private:
  OptimizationRun(const RunProblem& problem, Backend& backend, OptimizeConfig config,
                  std::string run_dir);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ksobi::eval
