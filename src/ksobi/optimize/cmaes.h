#pragma once
/// CMA-ES with an ask/tell interface: vectors in, vectors out. Knows nothing about what is
/// being optimized.
///
/// The algorithm is the default (mu/mu_w, lambda)-CMA-ES with active covariance update of
/// Hansen's tutorial (arXiv:1604.00772), exactly as specified in docs/cmaes-reference.md
/// sections 1-2: default parameters in strategy_parameters.h (c_mu WITHOUT the 1/4 in the
/// numerator, the CyberAgent `cmaes` 0.9.1 / 2016 tutorial variant; tutorial c_sigma),
/// negative weights rescaled by n / ||C^{-1/2} y||^2, the h_sigma stall rule, lazy
/// eigendecomposition every StrategyParameters::eigen_gap updates, the termination criteria
/// of section 2.1, IPOP/BIPOP restarts, box bounds by the transformation of bounds.h, and
/// checkpoints from which a resumed run continues bit-identically (checkpoint.h).
///
/// Usage:
///   Options o;  o.n = 10;  o.sigma0 = 0.5;  o.seed = 7;
///   Cmaes es(o);
///   while (!es.Done()) {
///     const Eigen::MatrixXd& x = es.Ask();           // n x lambda phenotypes (columns)
///     for (int k = 0; k < x.cols(); ++k) f[k] = F(x.col(k));
///     es.Tell(f);                                    // or with per-candidate statuses
///   }
///   std::cout << es.GetSummary().BriefReport();
///
/// Failed evaluations (docs/cmaes-reference.md 3.4 and 4.3 item 2). Every result is reported
/// with an EvalStatus:
///   kOk      the value is the fitness.
///   kFailed  the candidate's own fault (the robot fell, the kick missed). It ranks after
///            every kOk candidate, so it never beats a success, and it never enters the
///            best-so-far or the f-based termination tests. The value is an optional graded
///            penalty in the same sense as the fitness (smaller is better when minimizing,
///            larger when maximizing, e.g. the time until the fall) that orders the failures
///            among themselves; such graded failures take part in the update like any
///            candidate. NaN = no penalty: ungraded failures carry no ranking information
///            among themselves and are LEFT OUT of the update (Options::rank_ungraded_failures
///            ranks them last by index instead, as the reference's "rank worst").
///   kRetry   not the candidate's fault (worker crash, world fault, timeout): the result is
///            discarded and the candidate stays pending; Tell returns its index and the
///            caller re-evaluates the SAME phenotype (Candidate(k)) and reports again. The
///            search trajectory is then identical to a run without faults. After
///            Options::max_retries retries the candidate counts as kFailed without penalty
///            (one that always crashes the simulator is its own fault), so nothing stalls.
///   A kOk value that is NaN counts as kFailed without penalty, and a tie of two or more
///   kOk values at the worst value (a constant failure value such as -1 fed in as a fitness)
///   is treated like ungraded failures: indistinguishable, left out. Other ties share the
///   mean weight of the ranks they occupy.
/// The update uses the k ranked candidates as a population of size k: weights, mu_eff, c1,
/// c_mu and the negative-weight scale of (n, k) from strategy_parameters.h, with the time
/// constants c_sigma, d_sigma, c_c of the nominal lambda (so the paths stay unbiased under
/// random selection); k == lambda is exactly the textbook update. A generation with k < 2
/// carries no ranking information: mean, sigma, C and the paths stay unchanged (the
/// generation counter advances, new samples are drawn); Options::max_failed_generations
/// generations in a row with fewer than two successes or graded failures stop with
/// TerminationReason::kAllFailed (all-equal values end in FlatFitness instead).
/// Why: reference 3.4 measured +16 ... +29 % evaluations on the sphere and +38 ... +43 % on the
/// ellipsoid at 20 % x-independent failures when they are ranked worst (their negative
/// weights inject random directions into C), +16 ... +28 % for resample / median fill. Here,
/// 20 seeds, default lambda, x0 = 3, sigma0 = 2, 20 % random failures: left out (default)
/// +13 % sphere-10, +13 % sphere-40, +20 % ellipsoid-10, +26 % ellipsoid-40; ranked last
/// +21 / +18 / +36 / +38 %; kRetry +25 % everywhere (the evaluations lost). At 70 % random
/// failures ranked last, 0/20 runs reach 1e-8 on sphere-10, ellipsoid-10 and ellipsoid-40 (C
/// degenerates towards condition 1e14); left out, 20/20 everywhere (sphere-10: 3.9 x the
/// fault-free evaluations; kRetry 3.4 x = 1 / 0.3). Use kRetry for x-independent faults,
/// kFailed with a graded penalty for x-dependent ones.
///
/// Determinism: one ksobi::Rng seeded from Options::seed drives sampling and BIPOP; the same
/// options give bit-identical results on the same build and machine (Eigen's products are
/// deterministic for fixed sizes, but blocking depends on the CPU's cache sizes, so another
/// machine may differ in the last bits). The caller may evaluate candidates in any order or
/// in parallel; results are keyed by candidate index, never by completion order.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "ksobi/common/rng.h"
#include "ksobi/optimize/bounds.h"
#include "ksobi/optimize/strategy_parameters.h"
#include "ksobi/optimize/symmetric_eigen.h"
#include "ksobi/optimize/termination.h"

namespace ksobi::optimize {

/// What an evaluation produced (see the failure policy above).
/// The one status of an evaluation, from the backends (eval) to the optimizer; the values
/// travel as integers between MPI ranks.
enum class EvalStatus : int {
  kOk = 0,      ///< the value is the fitness
  kFailed = 1,  ///< the candidate's fault (the robot fell); value = graded penalty or NaN;
                ///< ranked after all kOk
  kRetry = 2,   ///< not the candidate's fault (a worker threw or died, a world fault);
                ///< re-evaluate the same candidate
};

/// Restart strategy when a run-local termination criterion fires (IsRunLocal).
enum class RestartStrategy {
  kNone,   ///< no restarts: the run-local reason ends the optimization
  kIpop,   ///< restart from x0 with lambda multiplied by population_factor (Auger & Hansen 2005)
  kBipop,  ///< interleave IPOP runs with small-population runs (Hansen 2009)
};

const char* ToString(RestartStrategy strategy);
bool RestartStrategyFromString(std::string_view text, RestartStrategy* strategy);

/// Configuration. Plain values with in-class defaults; Validate() before use (the Cmaes
/// constructor does). Units: x0, bounds, sigma0 in the units of the optimized vector.
struct Options {
  // problem
  int n = 0;  ///< dimension, >= 1 (required)
  /// Initial mean (phenotype, inside the box); empty = 0, or the box centre where both bounds are
  /// finite
  Eigen::VectorXd x0;
  double sigma0 = 0.3;    ///< initial step size (> 0); about 1/4 of the range to search
  int lambda = 0;         ///< population size (>= 2); 0 = 4 + floor(3 ln n)
  uint64_t seed = 1;      ///< seed of the generator; recorded in the summary and checkpoint
  Eigen::VectorXd lower;  ///< box lower bounds (size n, -inf = open) or empty = no box
  Eigen::VectorXd upper;  ///< box upper bounds (size n, +inf = open) or empty = no box
  /// Maximize f (minimizes -f internally; f reported in the user's sign)
  bool maximize = false;

  // strategy (the defaults are the reference's)
  bool active = true;  ///< active covariance update with negative weights
  /// Scale of c1 and c_mu (the tutorial suggests ~0.5 on noisy problems)
  double alpha_cov = 2.0;
  /// Updates between eigendecompositions; 0 = max(1, floor(1/(10 n (c1 + c_mu))))
  int eigen_gap = 0;

  // termination: global (ends the optimization)
  int64_t max_generations = 0;  ///< total generations over all runs; 0 = no limit
  /// Total evaluations over all runs, failed and retried ones included; 0 = no limit
  int64_t max_evaluations = 0;
  /// Stop when a successful f <= target_f (>= when maximizing); NaN = off
  double target_f = std::numeric_limits<double>::quiet_NaN();
  /// AllFailed: stop after this many consecutive generations with fewer than 2 successes or graded
  /// failures; 0 = off
  int max_failed_generations = 10;

  // termination: per run (ends the run; a restart strategy starts the next one)
  int64_t max_run_generations = 0;  ///< generations per run; 0 = 100 + 150 (n+3)^2 / sqrt(lambda)
  /// TolFun: range of the last 10 + ceil(30 n / lambda) best f and this generation's f; 0 = off
  double tol_fun = 1e-12;
  double tol_fun_hist = 1e-12;  ///< TolFunHist: range of the same best-f history alone; 0 = off
  /// TolX, relative to the run's sigma0: all sigma sqrt(C_ii) and sigma |p_c,i| below; 0 = off
  double tol_x = 1e-12;
  /// TolUpSigma: sigma / sigma0 > this * sqrt(max eigenvalue of C); inf = off
  double tol_up_sigma = 1e20;
  double tol_fac_up_x = 1e3;    ///< TolFacUpX: some sigma sqrt(C_ii) > this * sigma0; inf = off
  double max_condition = 1e14;  ///< ConditionCov: condition number of C above this; inf = off
  /// NoEffectAxis: mean + 0.1 sigma sqrt(lambda_i) b_i == mean, i = g mod n
  bool no_effect_axis = true;
  /// NoEffectCoord: mean_i + 0.2 sigma sqrt(C_ii) == mean_i for some i
  bool no_effect_coord = true;
  /// Stagnation over max(100 + 100 n^1.5 / lambda, 20 % of the run) generations (<= 20000)
  bool stagnation = true;
  /// FlatFitness after this many flat generations in a row; 0 = off
  int flat_fitness_generations = 2;

  // failures
  /// kRetry reports per candidate before it counts as kFailed without penalty
  int max_retries = 3;
  /// Rank kFailed-without-penalty last (by index, negative weights) instead of leaving them out of
  /// the update
  bool rank_ungraded_failures = false;

  // restarts
  /// What to do when a run-local criterion fires
  RestartStrategy restarts = RestartStrategy::kNone;
  int max_restarts = 9;  ///< restarts after the first run
  /// IPOP / BIPOP-large: lambda multiplier per large restart (> 1)
  double population_factor = 2.0;

  /// KSOBI_CHECK the state invariants after every update (tests; costs an O(n^3) eigensolve)
  bool check_invariants = false;

  /// "" if valid, else what is wrong, field name first.
  std::string Validate() const;
};

/// One run between restarts.
struct RunRecord {
  int lambda = 0;             ///< population size of the run
  double sigma0 = 0;          ///< initial step size of the run
  bool small_regime = false;  ///< BIPOP small-population run
  int64_t generations = 0;    ///< generations of the run
  int64_t evaluations = 0;    ///< evaluations of the run
  /// Best successful f of the run (user's sign), NaN = none
  double best_f = std::numeric_limits<double>::quiet_NaN();
  TerminationReason reason = TerminationReason::kNone;  ///< why it ended (kNone: still running)
};

/// Result of an optimization (or a snapshot while it runs).
struct Summary {
  TerminationReason reason = TerminationReason::kNone;  ///< kNone while running
  std::string reason_text;                              ///< ToString(reason)
  uint64_t seed = 0;                                    ///< Options::seed
  int n = 0;                                            ///< dimension
  int64_t generations = 0;          ///< total generations (Tell calls that completed)
  int64_t evaluations = 0;          ///< total evaluations, including failed and retried ones
  int64_t failed_evaluations = 0;   ///< results that counted as kFailed
  int64_t retried_evaluations = 0;  ///< results reported as kRetry
  int restarts = 0;                 ///< restarts performed
  int lambda = 0;                   ///< population size of the current (last) run
  bool has_best = false;            ///< a successful evaluation exists
  double best_f = std::numeric_limits<double>::quiet_NaN();  ///< best successful f (user's sign)
  Eigen::VectorXd best_x;                                    ///< its phenotype (empty if none)
  int64_t best_evaluation = 0;  ///< 1-based evaluation index of the best
  /// Phenotype of the current mean (the recommended solution under noise)
  Eigen::VectorXd mean;
  double sigma = 0;             ///< current step size
  double axis_ratio = 1;        ///< sqrt(condition number of C)
  std::vector<RunRecord> runs;  ///< every run so far, the current one last

  /// One line: reason, counters, best f.
  std::string BriefReport() const;
  /// Several lines: the brief report, best x, and one line per run.
  std::string FullReport() const;
};

/// Outcome of Tell.
struct TellResult {
  bool completed = false;  ///< the generation was complete and the update was done
  /// Candidates still without a final result (re-evaluate Candidate(k), report again)
  std::vector<int> retry;
};

/// The complete mutable state. Public for checkpoints and inspection; change it only
/// through Cmaes. Vectors are genotypes unless noted.
struct CmaesState {
  // distribution
  int lambda = 0;            ///< population size of the current run
  Eigen::VectorXd mean;      ///< m (genotype)
  double sigma = 0;          ///< step size
  Eigen::MatrixXd cov;       ///< C (full, exactly symmetric)
  Eigen::MatrixXd eigvec;    ///< B of the last eigendecomposition (columns)
  Eigen::VectorXd axis_len;  ///< D: square roots of the eigenvalues of the last decomposition
  Eigen::VectorXd p_sigma;   ///< step-size path
  Eigen::VectorXd p_c;       ///< covariance path
  int64_t eigen_update = 0;  ///< run_updates at the last eigendecomposition

  // counters
  int64_t generation = 0;           ///< generations completed, all runs
  int64_t evaluations = 0;          ///< reported results, all runs (kRetry included)
  int64_t failed_evaluations = 0;   ///< results that counted as failed
  int64_t retried_evaluations = 0;  ///< kRetry results
  int64_t run_generation = 0;       ///< generations of the current run
  /// Distribution updates of the current run (h_sigma, eigen schedule)
  int64_t run_updates = 0;
  int64_t run_start_evaluations = 0;  ///< evaluations when the current run began

  Rng rng;  ///< the generator (seeded from Options::seed)

  // best so far (successful evaluations only; internal sign: minimized)
  bool has_best = false;
  double best_f = std::numeric_limits<double>::infinity();  ///< internal sign
  Eigen::VectorXd best_x;                                   ///< phenotype
  int64_t best_evaluation = 0;                              ///< 1-based evaluation index
  /// Best of the current run, internal sign
  double run_best_f = std::numeric_limits<double>::infinity();

  // termination histories (successful f only, internal sign)
  History best_history;          ///< generation-best f, last 10 + ceil(30 n / lambda)
  History stag_best;             ///< generation-best f for Stagnation (<= 20000)
  History stag_median;           ///< generation-median f for Stagnation (<= 20000)
  int flat_generations = 0;      ///< consecutive flat-fitness generations
  int failed_generations = 0;    ///< consecutive generations with < 2 successes or graded failures
  bool numerical_error = false;  ///< the last eigendecomposition failed

  // restarts
  int restarts = 0;               ///< restarts performed
  double run_sigma0 = 0;          ///< sigma0 of the current run
  bool small_regime = false;      ///< BIPOP: the current run is a small-population run
  int large_lambda = 0;           ///< lambda of the latest large (IPOP) run
  int64_t large_evaluations = 0;  ///< BIPOP: evaluations spent in large runs (incl. the first)
  int64_t small_evaluations = 0;  ///< BIPOP: evaluations spent in small runs
  std::vector<RunRecord> runs;    ///< finished runs

  TerminationReason reason = TerminationReason::kNone;  ///< global reason, kNone while running

  // the generation in flight (asked, not yet completed)
  bool in_flight = false;
  Rng rng_at_ask;                   ///< generator state before this generation was sampled
  std::vector<int> cand_state;      ///< per candidate: 0 pending, 1 ok, 2 failed
  std::vector<double> values;       ///< per candidate: reported value (user's sign), NaN if none
  std::vector<int> retries;         ///< per candidate: kRetry reports so far
  std::vector<int64_t> eval_index;  ///< per candidate: 1-based evaluation index of the final result
};

/// The optimizer. Not thread-safe: one thread calls Ask/Report/Tell; evaluations may run
/// anywhere.
class Cmaes {
 public:
  /// Throws InputError if options.Validate() fails.
  explicit Cmaes(const Options& options);

  /// The candidates of the current generation: n x lambda phenotypes, one per column,
  /// inside the box if bounds are set. Samples a new generation only if none is in flight,
  /// so calling Ask again before the generation completes returns the same candidates.
  /// lambda may change between generations (restarts). Requires !Done().
  const Eigen::MatrixXd& Ask();
  /// Phenotype of candidate k of the generation in flight.
  Eigen::MatrixXd::ConstColXpr Candidate(int k) const { return population_.col(k); }

  /// Records the result of candidate k (0 <= k < lambda, still pending). Results may come in
  /// any order. Every call counts as one evaluation.
  void Report(int k, double value, EvalStatus status = EvalStatus::kOk);
  /// Indices of the candidates without a final result.
  std::vector<int> Pending() const;
  /// Completes the generation if every candidate has a final result (update, termination
  /// tests, restarts); otherwise returns the pending indices and changes nothing.
  TellResult Tell();
  /// Reports values[k] with status[k] (kOk for all if status is empty) for every candidate
  /// still pending, then Tell(). Candidates that already have a final result are skipped, so
  /// after a retry the caller may re-evaluate the returned indices in place and call this
  /// again with the same arrays. values.size() == lambda.
  TellResult Tell(std::span<const double> values, std::span<const EvalStatus> status = {});

  /// True once a global termination reason is set (Summary::reason).
  bool Done() const { return state_.reason != TerminationReason::kNone; }

  const Options& options() const { return options_; }
  /// Strategy parameters of the current run (lambda changes with restarts).
  const StrategyParameters& parameters() const { return params_; }
  const CmaesState& state() const { return state_; }
  const BoxTransform& bounds() const { return bounds_; }
  int lambda() const { return state_.lambda; }
  int64_t generation() const { return state_.generation; }
  int64_t evaluations() const { return state_.evaluations; }
  double sigma() const { return state_.sigma; }
  /// Phenotype of the current mean.
  Eigen::VectorXd Mean() const;
  Summary GetSummary() const;

  /// Writes the full state (and the options) atomically; throws InputError on I/O failure.
  /// May be called at any time, also mid-generation: the finished results are kept and
  /// the pending candidates are asked again, identically, after Load.
  void Save(const std::string& path) const;
  /// Restores an optimizer saved by Save; the resumed run is bit-identical to an
  /// uninterrupted one. Throws InputError naming the file if it is corrupt or truncated.
  static Cmaes Load(const std::string& path);
  /// Builds an optimizer from saved options and state (used by Load; checks consistency and
  /// throws InputError naming `source`).
  static Cmaes FromState(const Options& options, CmaesState state, const std::string& source);

 private:
  void ConfigureRun();  // parameters, workspace and history capacities for state_.lambda
  void StartRun(int lambda, double sigma0, bool small_regime);
  void Restart();
  void UpdateBd();
  void Sample();
  void CompleteGeneration();
  bool Update(int ranked);  // false if the ranking carries no information
  void Decompose();
  TerminationReason CheckGlobal() const;
  TerminationReason CheckRun(int n_ok, double gen_lo, double gen_hi);
  void EndRun(TerminationReason reason);
  RunRecord CurrentRun() const;  // the current run's record, without its reason
  void CheckInvariants() const;
  double Internal(double user_value) const { return options_.maximize ? -user_value : user_value; }

  Options options_;
  BoxTransform bounds_;
  Eigen::VectorXd x0_genotype_;
  int default_lambda_ = 0;
  int64_t max_run_generations_ = 0;
  StrategyParameters params_;
  CmaesState state_;

  // workspace (sized per run, never allocated per generation)
  SymmetricEigen eigen_solver_;
  Eigen::MatrixXd bd_;          // B D
  Eigen::MatrixXd z_;           // n x lambda standard normal samples
  Eigen::MatrixXd y_;           // B D z
  Eigen::MatrixXd x_;           // genotypes m + sigma y
  Eigen::MatrixXd population_;  // phenotypes
  Eigen::MatrixXd y_scaled_;    // columns sqrt(|w_i°|) y_{i:lambda}
  Eigen::VectorXd y_w_, z_w_, tmp_;
  StrategyParameters gen_params_;    // selection parameters for fewer ranked candidates
  std::vector<double> gen_weights_;  // this generation's weights by rank
  std::vector<int> order_;           // candidate indices by rank
  std::vector<int> cls_;             // 0 ok, 1 graded failure, 2 ungraded failure
  std::vector<double> key_;          // internal-sign sort key
  std::vector<double> scratch_;      // medians
};

/// Shortest stagnation window in generations, 100 + ceil(100 n^1.5 / lambda).
int StagnationMinWindow(int n, int lambda);

/// A plain objective: phenotype -> f.
using Objective = std::function<double(const Eigen::Ref<const Eigen::VectorXd>&)>;

/// Runs ask/tell serially until Done() and returns the summary (all results kOk).
Summary Optimize(const Options& options, const Objective& f);

}  // namespace ksobi::optimize
