#pragma once
/// The reference benchmark of docs/cmaes-reference.md 3.2 and the overhead measurement of
/// 3.6, as plain structs for the `ksobi bench cmaes` verb.
///
/// Protocol ("fixed" start, 3.1): x0 = (3, ..., 3), sigma0 = 2, default lambda, one run per
/// seed without restarts, default termination criteria plus a budget of 1e4 n evaluations;
/// the count is the index of the first evaluation with f < 1e-8 (every call of f counted);
/// the median is over the successful runs.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ksobi::optimize {

/// What to run.
struct BenchmarkOptions {
  /// Names (benchmark_functions.h)
  std::vector<std::string> functions = {"sphere", "ellipsoid", "rosenbrock", "cigar", "discus"};
  std::vector<int> dimensions = {10, 40};  ///< n values
  int seeds = 20;                          ///< runs per (function, n)
  uint64_t first_seed = 0;                 ///< seeds first_seed .. first_seed + seeds - 1
  int lambda = 0;                          ///< population size; 0 = default
  double x0 = 3.0;                         ///< every coordinate of the initial mean
  double sigma0 = 2.0;                     ///< initial step size
  double target = 1e-8;                    ///< success: f < target
  double budget_factor = 1e4;              ///< evaluation budget per run = budget_factor * n
  int threads = 1;                         ///< runs in parallel (results do not depend on it)
  bool overhead = true;            ///< also measure the overhead at overhead_n, overhead_lambda
  int overhead_n = 62;             ///< dimension of the overhead measurement
  int overhead_lambda = 200;       ///< population of the overhead measurement
  int overhead_generations = 300;  ///< timed generations (after 10 untimed)

  /// "" if valid, else what is wrong, field name first.
  std::string Validate() const;
};

/// One run.
struct BenchmarkRun {
  std::string function;  ///< function name
  int n = 0;             ///< dimension
  int lambda = 0;        ///< population size
  uint64_t seed = 0;     ///< seed
  /// 1-based index of the first evaluation with f < target; -1 = not reached
  int64_t evals_to_target = -1;
  int64_t evaluations = 0;       ///< evaluations made
  int64_t generations = 0;       ///< generations made
  double best_f = 0;             ///< best f seen
  std::string reason;            ///< "target" or the termination reason
  double ms_per_generation = 0;  ///< optimizer time (ask + tell, f excluded) per generation, ms
};

/// Statistics of one (function, n) cell.
struct BenchmarkCell {
  std::string function;           ///< function name
  int n = 0;                      ///< dimension
  int lambda = 0;                 ///< population size
  int runs = 0;                   ///< runs made
  int successes = 0;              ///< runs that reached the target
  double median_evaluations = 0;  ///< median evals_to_target over successes (NaN if none)
  int64_t min_evaluations = 0;    ///< smallest evals_to_target over successes
  int64_t max_evaluations = 0;    ///< largest evals_to_target over successes
  double median_generations = 0;  ///< median generations over successes
  /// Cmaes 0.9.1 median, reference 3.2 table (NaN if not tabulated)
  double reference_median = 0;
  double reference_median_pycma = 0;   ///< pycma 4.4 median, same table (NaN if not tabulated)
  double ratio = 0;                    ///< median_evaluations / reference_median
  std::vector<BenchmarkRun> run_list;  ///< every run, by seed
};

/// Optimizer time per generation.
struct OverheadResult {
  int n = 0;                          ///< dimension
  int lambda = 0;                     ///< population size
  int generations = 0;                ///< timed generations
  double ms_per_generation = 0;       ///< median of ask + tell time per generation, ms
  double mean_ms_per_generation = 0;  ///< mean of the same, ms
  double ask_ms = 0;                  ///< mean Ask time, ms
  double tell_ms = 0;                 ///< mean Tell time, ms
};

/// Everything RunBenchmarks measured.
struct BenchmarkReport {
  BenchmarkOptions options;
  std::vector<BenchmarkCell> cells;  ///< by function, then n
  bool has_overhead = false;
  OverheadResult overhead;

  /// A Markdown table (one row per cell) and the overhead line.
  std::string ToMarkdown() const;
  /// One JSON object per run in the row format of cmaes_ref_bench.py, so that its
  /// --summarize tabulates ksobi next to the references.
  std::string ToJsonLines() const;
};

/// The reference medians of docs/cmaes-reference.md 3.2 (fixed x0); NaN if not tabulated.
double ReferenceMedian(const std::string& function, int n, bool pycma = false);

/// One run of the protocol above (throws InputError for an unknown function).
BenchmarkRun RunBenchmarkOnce(const std::string& function, int n, uint64_t seed,
                              const BenchmarkOptions& options);

/// Runs every (function, n, seed) and the overhead measurement. `progress` (optional) is
/// called after each run, serialized. Throws InputError if the options are invalid.
BenchmarkReport RunBenchmarks(const BenchmarkOptions& options,
                              const std::function<void(const BenchmarkRun&)>& progress = {});

/// Ask + tell time per generation on the sphere (f excluded) at (n, lambda).
OverheadResult MeasureOverhead(int n = 62, int lambda = 200, int generations = 300,
                               uint64_t seed = 1);

}  // namespace ksobi::optimize
