#pragma once
/// `ksobi demo` as a library: the thesis's KS + O pipeline on the embedded world. Observe the
/// teacher into a seed (from its plant keyframe on), reduce it, search its start pose,
/// optimize it with CMA-ES (initial; then the accuracy variant from the learned kick and the
/// air variant from the accuracy kick), each choice validated against its start, evaluate
/// every kick (summary.json: Table 1), and evaluate the shipped kick-off pair against the
/// formations (the Table 3 analogue). Every step leaves its files in the run directory; a
/// resumed demo skips what is done and continues an interrupted optimization.

#include <string>
#include <vector>

#include "ksobi/learn/run.h"
#include "ksobi/results/kick_summary.h"
#include "ksobi/task/evaluate.h"

namespace ksobi::learn {

/// The sizes of a demo; BudgetFor names three.
struct Budget {
  int population = 20, generations_initial = 100, generations_variant = 50, eval_trials = 200;
  int trials_initial = 3, trials_variant = 3;  ///< noisy trials per candidate (mean fitness)
  int keyframes_after_kick = 10;  ///< keyframes after the kick keyframe still optimized
  int start_search_trials = 6;    ///< trials per point of the start-pose grid search
  double sigma0 = 1.0;            ///< initial CMA-ES step (deg; cm for the start x/y)
  double sigma0_variant = 1.0;    ///< the variants refine the learned kick
  int validation_trials = 40;     ///< deciding among the best, the final mean and the start
  double max_fall_rate = 0.05;    ///< an option above it is chosen only if all are
  int kickoff_trials = 200;       ///< kick-offs of the shipped pair per formation
  int sampling_every = 3;         ///< cycles between two observed keyframes
  int approach_trials = 100;      ///< approaches of the shipped learned kick per experiment
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("population", s.population);
    v("generations_initial", s.generations_initial);
    v("generations_variants", s.generations_variant);
    v("trials_per_candidate_initial", s.trials_initial);
    v("trials_per_candidate_variants", s.trials_variant);
    v("keyframes_after_kick_optimized", s.keyframes_after_kick);
    v("start_search_trials", s.start_search_trials);
    v("sigma0", s.sigma0);
    v("sigma0_variants", s.sigma0_variant);
    v("evaluation_trials", s.eval_trials);
    v("validation_trials", s.validation_trials);
    v("max_fall_rate_of_chosen", s.max_fall_rate);
    v("kickoff_trials", s.kickoff_trials);
    v("sampling_every_cycles", s.sampling_every);
    v("approach_trials", s.approach_trials);
  }
};

/// "quick" (minutes: 20 x 100, then 20 x 50), "full" (the thesis: 200 x 400 each) or "tiny"
/// (seconds: the tests' pipeline check, 6 x 3 with 1-4 trials, its figures meaningless);
/// InputError for another name.
Budget BudgetFor(const std::string& name);

struct DemoConfig {
  std::string budget = "quick";
  uint64_t seed = 1;
  std::string teacher;                      ///< the teacher skill's file
  std::vector<std::string> teacher_params;  ///< its parameter files (a .skl teacher)
  std::string data_dir;  ///< the shipped data (kick-off pair, formations, its learning curve)
  int threads = 0;       ///< 0: all cores
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("budget", s.budget);
    v("seed", s.seed);
    v("teacher", s.teacher);
    v("teacher_params", s.teacher_params);
    v("threads", s.threads);
  }
};

struct DemoResult {
  bool interrupted = false;
  std::vector<results::KickSummary> rows;  ///< the Table 1 rows done
  std::string table1;                      ///< Table 1 as text
  std::string kickoff_table;               ///< the kick-off table as text ("" if not run)
  std::string approach_table;              ///< the approach experiments as text
};

/// Runs (or, if DIR/config.json exists, resumes) the demo in `dir`; a resumed demo takes its
/// budget, seed and teacher from the record. Logs a line per step and progress.
DemoResult RunDemo(DemoConfig config, const std::string& dir, const RunControl& control);

/// One Table 1 row of an evaluation: the mean distance with its standard error and 95 % CI,
/// the fall and failure rates, and the angle and air distance of the kicks without failure.
results::KickSummary SummarizeKicks(const std::string& key, const std::string& name,
                                    const task::Evaluation& e);
/// Its eval/<row>.json: every trial, and the flight of the first trial without failure.
results::KickEval KickEvalOf(const std::string& key, const std::string& name,
                             const task::Evaluation& e);

}  // namespace ksobi::learn
