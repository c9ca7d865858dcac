#include "ksobi/optimize/cmaes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/optimize/checkpoint.h"

namespace ksobi::optimize {

namespace {

constexpr int kStagnationCapacity = 20000;  // longest stagnation window (tutorial appendix)

// candidate states in CmaesState::cand_state
constexpr int kPending = 0;
constexpr int kDoneOk = 1;
constexpr int kDoneFailed = 2;

// median of data[0, m), reordering it; m >= 1
double MedianInPlace(double* data, int m) {
  const int half = m / 2;
  std::nth_element(data, data + half, data + m);
  const double upper = data[half];
  if (m % 2 == 1) return upper;
  const double lower = *std::max_element(data, data + half);
  return 0.5 * (lower + upper);
}

std::string FormatDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int StagnationMinWindow(int n, int lambda) {
  return 100 + static_cast<int>(std::ceil(100.0 * std::pow(n, 1.5) / lambda));
}

const char* ToString(RestartStrategy strategy) {
  switch (strategy) {
    case RestartStrategy::kNone:
      return "none";
    case RestartStrategy::kIpop:
      return "ipop";
    case RestartStrategy::kBipop:
      return "bipop";
  }
  return "?";
}

bool RestartStrategyFromString(std::string_view text, RestartStrategy* strategy) {
  for (RestartStrategy s :
       {RestartStrategy::kNone, RestartStrategy::kIpop, RestartStrategy::kBipop}) {
    if (text == ToString(s)) {
      *strategy = s;
      return true;
    }
  }
  return false;
}

std::string Options::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  if (n < 1) return "n: must be >= 1 (is " + std::to_string(n) + ")";
  if (lambda != 0 && lambda < 2) return "lambda: must be 0 (default) or >= 2";
  if (!(finite(sigma0) && sigma0 > 0)) return "sigma0: must be finite and > 0";
  if (x0.size() != 0 && x0.size() != n) return "x0: size must be n or 0";
  if (x0.size() != 0 && !x0.allFinite()) return "x0: must be finite";
  if (lower.size() != upper.size()) return "lower/upper: give both or neither";
  if (lower.size() != 0) {
    if (lower.size() != n) return "lower/upper: size must be n";
    for (int i = 0; i < n; ++i) {
      if (std::isnan(lower[i]) || std::isnan(upper[i])) return "lower/upper: NaN";
      if (!(lower[i] < upper[i])) {
        return "lower/upper: lower < upper required (coordinate " + std::to_string(i) + ")";
      }
      if (lower[i] == std::numeric_limits<double>::infinity() ||
          upper[i] == -std::numeric_limits<double>::infinity()) {
        return "lower/upper: empty interval (coordinate " + std::to_string(i) + ")";
      }
      if (x0.size() != 0 && (x0[i] < lower[i] || x0[i] > upper[i])) {
        return "x0: outside the box (coordinate " + std::to_string(i) + ")";
      }
    }
  }
  if (!(alpha_cov > 0 && alpha_cov <= 2)) return "alpha_cov: must be in (0, 2]";
  if (eigen_gap < 0) return "eigen_gap: must be >= 0";
  if (max_generations < 0) return "max_generations: must be >= 0";
  if (max_evaluations < 0) return "max_evaluations: must be >= 0";
  if (max_failed_generations < 0) return "max_failed_generations: must be >= 0";
  if (max_run_generations < 0) return "max_run_generations: must be >= 0";
  if (!(tol_fun >= 0)) return "tol_fun: must be >= 0";
  if (!(tol_fun_hist >= 0)) return "tol_fun_hist: must be >= 0";
  if (!(tol_x >= 0)) return "tol_x: must be >= 0";
  if (!(tol_up_sigma > 0)) return "tol_up_sigma: must be > 0";
  if (!(tol_fac_up_x > 0)) return "tol_fac_up_x: must be > 0";
  if (!(max_condition > 1)) return "max_condition: must be > 1";
  if (flat_fitness_generations < 0) return "flat_fitness_generations: must be >= 0";
  if (max_retries < 0) return "max_retries: must be >= 0";
  if (max_restarts < 0) return "max_restarts: must be >= 0";
  if (!(finite(population_factor) && population_factor > 1)) {
    return "population_factor: must be finite and > 1";
  }
  return "";
}

// ---------------------------------------------------------------------------
// construction and runs

Cmaes::Cmaes(const Options& options) : options_(options), eigen_solver_(std::max(options.n, 1)) {
  const std::string error = options.Validate();
  if (!error.empty()) throw InputError("cmaes options", 0, error);
  const int n = options.n;
  if (options.lower.size() != 0) bounds_ = BoxTransform(options.lower, options.upper);

  // resolve x0 (phenotype), then its genotype
  if (options_.x0.size() == 0) {
    options_.x0 = Eigen::VectorXd::Zero(n);
    if (bounds_.active()) {
      for (int i = 0; i < n; ++i) {
        const double lb = options.lower[i], ub = options.upper[i];
        options_.x0[i] =
            (std::isfinite(lb) && std::isfinite(ub)) ? 0.5 * (lb + ub) : std::clamp(0.0, lb, ub);
      }
    }
  }
  x0_genotype_ = bounds_.ToGenotype(options_.x0);
  default_lambda_ = options.lambda != 0 ? options.lambda : DefaultPopulationSize(n);
  options_.lambda = default_lambda_;

  state_.rng = Rng(options.seed);
  state_.rng_at_ask = state_.rng;
  state_.large_lambda = default_lambda_;
  state_.runs.reserve(std::min(options.max_restarts, 1000) + 1);
  StartRun(default_lambda_, options.sigma0, false);
}

void Cmaes::ConfigureRun() {
  const int n = options_.n;
  params_ = DefaultStrategyParameters(n, state_.lambda, options_.alpha_cov, options_.active);
  if (options_.eigen_gap > 0) params_.eigen_gap = options_.eigen_gap;
  max_run_generations_ =
      options_.max_run_generations > 0
          ? options_.max_run_generations
          : static_cast<int64_t>(100 + 150 * (n + 3.0) * (n + 3.0) / std::sqrt(state_.lambda));
  const int lam = state_.lambda;
  bd_.resize(n, n);
  z_.resize(n, lam);
  y_.resize(n, lam);
  x_.resize(n, lam);
  population_.resize(n, lam);
  y_scaled_.resize(n, lam);
  y_w_.resize(n);
  z_w_.resize(n);
  tmp_.resize(n);
  gen_params_.weights.resize(lam);
  gen_weights_.resize(lam);
  order_.resize(lam);
  cls_.resize(lam);
  key_.resize(lam);
  scratch_.resize(std::max(lam, kStagnationCapacity));
  state_.best_history.Reset(10 + static_cast<int>(std::ceil(30.0 * n / lam)));
  state_.stag_best.Reset(kStagnationCapacity);
  state_.stag_median.Reset(kStagnationCapacity);
}

void Cmaes::StartRun(int lambda, double sigma0, bool small_regime) {
  const int n = options_.n;
  CmaesState& s = state_;
  s.lambda = lambda;
  ConfigureRun();
  s.mean = x0_genotype_;
  s.sigma = sigma0;
  s.cov = Eigen::MatrixXd::Identity(n, n);
  s.eigvec = Eigen::MatrixXd::Identity(n, n);
  s.axis_len = Eigen::VectorXd::Ones(n);
  s.p_sigma = Eigen::VectorXd::Zero(n);
  s.p_c = Eigen::VectorXd::Zero(n);
  s.eigen_update = 0;
  s.run_generation = 0;
  s.run_updates = 0;
  s.run_start_evaluations = s.evaluations;
  s.run_best_f = std::numeric_limits<double>::infinity();
  s.flat_generations = 0;
  s.failed_generations = 0;
  s.numerical_error = false;
  s.run_sigma0 = sigma0;
  s.small_regime = small_regime;
  if (s.best_x.size() != n) s.best_x = Eigen::VectorXd::Zero(n);
  s.in_flight = false;
  s.cand_state.assign(lambda, kPending);
  s.values.assign(lambda, std::numeric_limits<double>::quiet_NaN());
  s.retries.assign(lambda, 0);
  s.eval_index.assign(lambda, 0);
  UpdateBd();
}

void Cmaes::UpdateBd() {
  // B D, column i of B scaled by D_i
  const int n = options_.n;
  for (int j = 0; j < n; ++j) bd_.col(j) = state_.eigvec.col(j) * state_.axis_len[j];
}

RunRecord Cmaes::CurrentRun() const {
  const CmaesState& s = state_;
  RunRecord r;
  r.lambda = s.lambda;
  r.sigma0 = s.run_sigma0;
  r.small_regime = s.small_regime;
  r.generations = s.run_generation;
  r.evaluations = s.evaluations - s.run_start_evaluations;
  // +inf means the run had no successful evaluation yet
  if (std::isfinite(s.run_best_f) || s.run_best_f == -std::numeric_limits<double>::infinity()) {
    r.best_f = options_.maximize ? -s.run_best_f : s.run_best_f;
  }
  return r;
}

void Cmaes::EndRun(TerminationReason reason) {
  CmaesState& s = state_;
  RunRecord r = CurrentRun();
  r.reason = reason;
  s.runs.push_back(r);
  if (s.small_regime) {
    s.small_evaluations += r.evaluations;
  } else {
    s.large_evaluations += r.evaluations;
  }
}

void Cmaes::Restart() {
  CmaesState& s = state_;
  ++s.restarts;
  auto next_large = [&] {
    return std::max(s.large_lambda + 1,
                    static_cast<int>(std::lround(s.large_lambda * options_.population_factor)));
  };
  if (options_.restarts == RestartStrategy::kBipop && s.small_evaluations < s.large_evaluations) {
    // small regime: lambda_s = floor(lambda_def (1/2 lambda_large / lambda_def)^(u^2)),
    // sigma_s = sigma0 10^(-2u), lambda_large = the next large population size
    const double u = s.rng.Uniform();
    const double ratio = 0.5 * next_large() / default_lambda_;
    const int lam =
        std::max(2, static_cast<int>(std::floor(default_lambda_ * std::pow(ratio, u * u))));
    StartRun(lam, options_.sigma0 * std::pow(10.0, -2.0 * u), true);
    return;
  }
  s.large_lambda = next_large();
  StartRun(s.large_lambda, options_.sigma0, false);
}

// ---------------------------------------------------------------------------
// ask

void Cmaes::Sample() {
  CmaesState& s = state_;
  s.rng_at_ask = s.rng;
  // standard normals by the Marsaglia polar method, both values of each pair used
  double* z = z_.data();
  const Eigen::Index total = z_.size();
  for (Eigen::Index i = 0; i < total; i += 2) {
    double u, v, r2;
    do {
      u = 2.0 * s.rng.Uniform() - 1.0;
      v = 2.0 * s.rng.Uniform() - 1.0;
      r2 = u * u + v * v;
    } while (r2 >= 1.0 || r2 == 0.0);
    const double f = std::sqrt(-2.0 * std::log(r2) / r2);
    z[i] = u * f;
    if (i + 1 < total) z[i + 1] = v * f;
  }
  // y = B D z ~ N(0, C), x = m + sigma y
  y_.noalias() = bd_ * z_;
  for (Eigen::Index k = 0; k < x_.cols(); ++k) x_.col(k) = s.mean + s.sigma * y_.col(k);
  bounds_.ToPhenotype(x_, population_);
}

const Eigen::MatrixXd& Cmaes::Ask() {
  KSOBI_CHECK(!Done());
  CmaesState& s = state_;
  if (!s.in_flight) {
    Sample();
    s.in_flight = true;
    std::fill(s.cand_state.begin(), s.cand_state.end(), kPending);
    std::fill(s.values.begin(), s.values.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(s.retries.begin(), s.retries.end(), 0);
    std::fill(s.eval_index.begin(), s.eval_index.end(), 0);
  }
  return population_;
}

// ---------------------------------------------------------------------------
// tell

void Cmaes::Report(int k, double value, EvalStatus status) {
  CmaesState& s = state_;
  KSOBI_CHECK(s.in_flight);
  KSOBI_CHECK(k >= 0 && k < s.lambda);
  KSOBI_CHECK(s.cand_state[k] == kPending);
  ++s.evaluations;
  if (status == EvalStatus::kRetry) {
    ++s.retried_evaluations;
    if (++s.retries[k] <= options_.max_retries) return;  // stays pending
    status = EvalStatus::kFailed;                        // keeps crashing: its own fault
    value = std::numeric_limits<double>::quiet_NaN();
  }
  if (status == EvalStatus::kOk && std::isnan(value)) status = EvalStatus::kFailed;
  if (status == EvalStatus::kFailed) ++s.failed_evaluations;
  s.cand_state[k] = status == EvalStatus::kOk ? kDoneOk : kDoneFailed;
  s.values[k] = value;
  s.eval_index[k] = s.evaluations;
}

std::vector<int> Cmaes::Pending() const {
  std::vector<int> out;
  if (!state_.in_flight) return out;
  for (int k = 0; k < state_.lambda; ++k) {
    if (state_.cand_state[k] == kPending) out.push_back(k);
  }
  return out;
}

TellResult Cmaes::Tell() {
  KSOBI_CHECK(state_.in_flight);
  TellResult result;
  result.retry = Pending();
  if (!result.retry.empty()) return result;
  CompleteGeneration();
  result.completed = true;
  return result;
}

TellResult Cmaes::Tell(std::span<const double> values, std::span<const EvalStatus> status) {
  CmaesState& s = state_;
  KSOBI_CHECK(s.in_flight);
  KSOBI_CHECK(static_cast<int>(values.size()) == s.lambda);
  KSOBI_CHECK(status.empty() || static_cast<int>(status.size()) == s.lambda);
  for (int k = 0; k < s.lambda; ++k) {
    if (s.cand_state[k] != kPending) continue;
    Report(k, values[k], status.empty() ? EvalStatus::kOk : status[k]);
  }
  return Tell();
}

void Cmaes::CompleteGeneration() {
  CmaesState& s = state_;
  const int lam = s.lambda;

  // ranking: successes by f, then graded failures by penalty, then ungraded failures;
  // ties by candidate index (deterministic)
  int n_ok = 0, n_graded = 0;
  for (int k = 0; k < lam; ++k) {
    if (s.cand_state[k] == kDoneOk) {
      cls_[k] = 0;
      key_[k] = Internal(s.values[k]);
      ++n_ok;
    } else if (!std::isnan(s.values[k])) {
      cls_[k] = 1;
      key_[k] = Internal(s.values[k]);
      ++n_graded;
    } else {
      cls_[k] = 2;
      key_[k] = 0;
    }
  }
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [this](int a, int b) {
    if (cls_[a] != cls_[b]) return cls_[a] < cls_[b];
    if (key_[a] != key_[b]) return key_[a] < key_[b];
    return a < b;
  });

  // best so far (successes only)
  double gen_lo = 0, gen_hi = 0;
  if (n_ok > 0) {
    const int best = order_[0];
    gen_lo = key_[best];
    gen_hi = key_[order_[n_ok - 1]];
    s.run_best_f = std::min(s.run_best_f, gen_lo);
    if (gen_lo < s.best_f) {
      s.has_best = true;
      s.best_f = gen_lo;
      s.best_x = population_.col(best);
      s.best_evaluation = s.eval_index[best];
    }
  }

  // distribution update from the ranked candidates only: ungraded failures, and a tie at
  // the worst value (a constant failure value passed as a fitness), carry no ranking
  // information among themselves and are left out, unless rank_ungraded_failures; a
  // ranking needs at least two candidates
  int informative = n_ok + n_graded;
  if (!options_.rank_ungraded_failures && informative >= 2) {
    const int last = order_[informative - 1];
    int first_tied = informative - 1;
    while (first_tied > 0 && cls_[order_[first_tied - 1]] == cls_[last] &&
           key_[order_[first_tied - 1]] == key_[last]) {
      --first_tied;
    }
    if (first_tied < informative - 1) informative = first_tied;
  }
  const int ranked = options_.rank_ungraded_failures && informative > 0 ? lam : informative;
  const bool updated = ranked >= 2 && Update(ranked);
  if (!updated && n_ok + n_graded < 2) {
    ++s.failed_generations;  // failures took the ranking away (ties are FlatFitness's)
  } else {
    s.failed_generations = 0;
  }
  ++s.generation;
  ++s.run_generation;
  s.in_flight = false;

  // histories of successful f
  if (n_ok > 0) {
    s.best_history.Push(gen_lo);
    s.stag_best.Push(gen_lo);
    for (int i = 0; i < n_ok; ++i) scratch_[i] = key_[order_[i]];
    s.stag_median.Push(MedianInPlace(scratch_.data(), n_ok));
    const int q = static_cast<int>(std::ceil(0.75 * n_ok)) - 1;
    if (n_ok >= 2 && key_[order_[q]] == gen_lo) {
      ++s.flat_generations;
    } else {
      s.flat_generations = 0;
    }
  } else {
    s.flat_generations = 0;
  }

  if (options_.check_invariants) CheckInvariants();

  // termination and restarts
  const TerminationReason global = CheckGlobal();
  if (global != TerminationReason::kNone) {
    EndRun(global);
    s.reason = global;
    return;
  }
  const TerminationReason local = CheckRun(n_ok, gen_lo, gen_hi);
  if (local != TerminationReason::kNone) {
    EndRun(local);
    if (options_.restarts != RestartStrategy::kNone && s.restarts < options_.max_restarts) {
      Restart();
    } else {
      s.reason = local;
    }
  }
}

bool Cmaes::Update(int k) {
  CmaesState& s = state_;
  const StrategyParameters& p = params_;  // nominal: time constants c_sigma, d_sigma, c_c
  const int n = options_.n;

  // selection parameters of a population of the k ranked candidates
  const StrategyParameters* pk = &params_;
  if (k < s.lambda) {
    FillStrategyParameters(n, k, options_.alpha_cov, options_.active, &gen_params_);
    pk = &gen_params_;
  }

  // weights by rank; tied candidates share the mean weight of the ranks they occupy
  // (ties among ungraded failures stay broken by index)
  double* gw = gen_weights_.data();
  for (int i = 0; i < k; ++i) gw[i] = pk->weights[i];
  bool tied = false;
  for (int a = 0; a < k;) {
    int b = a + 1;
    const int ca = cls_[order_[a]];
    while (ca != 2 && b < k && cls_[order_[b]] == ca && key_[order_[b]] == key_[order_[a]]) ++b;
    if (b - a > 1) {
      double mean_w = 0;
      for (int i = a; i < b; ++i) mean_w += gw[i];
      mean_w /= b - a;
      for (int i = a; i < b; ++i) gw[i] = mean_w;
      tied = true;
    }
    a = b;
  }
  // positive weights are a prefix (block means keep the weights non-increasing)
  int n_pos = 0;
  double pos_sum = 0, pos_sq = 0;
  while (n_pos < k && gw[n_pos] > 0) {
    pos_sum += gw[n_pos];
    pos_sq += gw[n_pos] * gw[n_pos];
    ++n_pos;
  }
  if (n_pos == 0) return false;  // everything tied: no ranking information
  double mu_eff = pk->mu_eff, sum_w = pk->sum_weights;
  if (tied) {
    for (int i = 0; i < n_pos; ++i) gw[i] /= pos_sum;
    mu_eff = pos_sum * pos_sum / pos_sq;
    sum_w = 0;
    for (int i = 0; i < k; ++i) sum_w += gw[i];
  }

  // recombination (41-42): <y>_w and <z>_w over the positive weights
  y_w_.setZero();
  z_w_.setZero();
  for (int i = 0; i < n_pos; ++i) {
    const int c = order_[i];
    y_w_.noalias() += gw[i] * y_.col(c);
    z_w_.noalias() += gw[i] * z_.col(c);
  }
  s.mean.noalias() += (p.c_m * s.sigma) * y_w_;

  // step-size path (43); C^{-1/2} <y>_w = B D^{-1} B^T B D <z>_w = B <z>_w
  tmp_.noalias() = s.eigvec * z_w_;
  s.p_sigma =
      (1.0 - p.c_sigma) * s.p_sigma + std::sqrt(p.c_sigma * (2.0 - p.c_sigma) * mu_eff) * tmp_;
  const double ps_norm = s.p_sigma.norm();

  // stall indicator h_sigma, with g = number of updates before this one
  const double correction =
      std::sqrt(1.0 - std::pow(1.0 - p.c_sigma, 2.0 * static_cast<double>(s.run_updates + 1)));
  const bool h_sigma = ps_norm / correction < (1.4 + 2.0 / (n + 1.0)) * p.chi_n;

  // covariance path (45)
  s.p_c *= 1.0 - p.c_c;
  if (h_sigma) s.p_c.noalias() += std::sqrt(p.c_c * (2.0 - p.c_c) * mu_eff) * y_w_;

  // active weights (46): negative ones rescaled by n / ||C^{-1/2} y||^2 = n / ||z||^2
  for (int i = 0; i < k; ++i) {
    const int c = order_[i];
    double w = gw[i];
    if (w < 0) w *= n / std::max(z_.col(c).squaredNorm(), 1e-300);
    y_scaled_.col(i) = std::sqrt(std::abs(w)) * y_.col(c);
  }

  // covariance (47), lower triangle, then mirrored
  const double c1 = pk->c1, c_mu = pk->c_mu;
  const double delta_h = h_sigma ? 0.0 : p.c_c * (2.0 - p.c_c);
  const double decay = 1.0 + c1 * delta_h - c1 - c_mu * sum_w;
  s.cov *= decay;
  auto lower = s.cov.selfadjointView<Eigen::Lower>();
  lower.rankUpdate(s.p_c, c1);
  if (c_mu > 0) {
    lower.rankUpdate(y_scaled_.leftCols(n_pos), c_mu);
    if (k > n_pos) lower.rankUpdate(y_scaled_.middleCols(n_pos, k - n_pos), -c_mu);
  }
  for (int j = 1; j < n; ++j) {
    for (int i = 0; i < j; ++i) s.cov(i, j) = s.cov(j, i);
  }

  // step size (44)
  s.sigma *= std::exp((p.c_sigma / p.d_sigma) * (ps_norm / p.chi_n - 1.0));

  // lazy eigendecomposition every eigen_gap updates
  ++s.run_updates;
  if (s.run_updates - s.eigen_update >= p.eigen_gap) Decompose();
  return true;
}

void Cmaes::Decompose() {
  CmaesState& s = state_;
  const int n = options_.n;
  s.eigen_update = s.run_updates;
  // reads the lower triangle
  if (!eigen_solver_.Compute(s.cov) || !eigen_solver_.eigenvalues().allFinite()) {
    s.numerical_error = true;
    return;
  }
  const Eigen::VectorXd& ev = eigen_solver_.eigenvalues();
  const double max_ev = ev.maxCoeff();
  if (!(max_ev > 0)) {
    s.numerical_error = true;
    return;
  }
  // guard tiny or negative eigenvalues (condition beyond 1e15; ConditionCov fires first)
  const double floor = max_ev * 1e-15;
  bool clipped = false;
  for (int i = 0; i < n; ++i) {
    double d2 = ev[i];
    if (d2 < floor) {
      d2 = floor;
      clipped = true;
    }
    s.axis_len[i] = std::sqrt(d2);
  }
  s.eigvec = eigen_solver_.eigenvectors();
  UpdateBd();
  if (clipped) {
    s.cov.noalias() = bd_ * bd_.transpose();
    for (int j = 1; j < n; ++j) {
      for (int i = 0; i < j; ++i) s.cov(i, j) = s.cov(j, i);
    }
  }
}

TerminationReason Cmaes::CheckGlobal() const {
  const CmaesState& s = state_;
  const Options& o = options_;
  if (!std::isnan(o.target_f) && s.has_best && s.best_f <= Internal(o.target_f)) {
    return TerminationReason::kTargetFitness;
  }
  if (o.max_evaluations > 0 && s.evaluations >= o.max_evaluations) {
    return TerminationReason::kMaxEvaluations;
  }
  if (o.max_generations > 0 && s.generation >= o.max_generations) {
    return TerminationReason::kMaxGenerations;
  }
  if (o.max_failed_generations > 0 && s.failed_generations >= o.max_failed_generations) {
    return TerminationReason::kAllFailed;
  }
  return TerminationReason::kNone;
}

TerminationReason Cmaes::CheckRun(int n_ok, double gen_lo, double gen_hi) {
  const CmaesState& s = state_;
  const Options& o = options_;
  const int n = o.n;
  if (s.numerical_error) return TerminationReason::kNumericalError;
  if (s.run_generation >= max_run_generations_) return TerminationReason::kMaxRunGenerations;

  // f-based criteria over the best-f history (successful f only)
  const History& h = s.best_history;
  if (h.full() && h.size() > 0) {
    double lo = h[0], hi = h[0];
    for (int i = 1; i < h.size(); ++i) {
      lo = std::min(lo, h[i]);
      hi = std::max(hi, h[i]);
    }
    if (o.tol_fun > 0 && n_ok > 0 && std::max(hi, gen_hi) - std::min(lo, gen_lo) < o.tol_fun) {
      return TerminationReason::kTolFun;
    }
    if (o.tol_fun_hist > 0 && hi - lo < o.tol_fun_hist) return TerminationReason::kTolFunHist;
  }

  // x-based criteria
  const double sigma = s.sigma, sigma0 = s.run_sigma0;
  if (o.tol_x > 0) {
    const double tol = o.tol_x * sigma0;
    bool all_small = true;
    for (int i = 0; i < n && all_small; ++i) {
      all_small = sigma * std::sqrt(s.cov(i, i)) < tol && sigma * std::abs(s.p_c[i]) < tol;
    }
    if (all_small) return TerminationReason::kTolX;
  }
  const double d_max = s.axis_len.maxCoeff(), d_min = s.axis_len.minCoeff();
  if (sigma / sigma0 > o.tol_up_sigma * d_max) return TerminationReason::kTolUpSigma;
  for (int i = 0; i < n; ++i) {
    if (sigma * std::sqrt(s.cov(i, i)) > o.tol_fac_up_x * sigma0) {
      return TerminationReason::kTolFacUpX;
    }
  }
  if ((d_max / d_min) * (d_max / d_min) > o.max_condition) return TerminationReason::kConditionCov;
  if (o.no_effect_axis) {
    const int a = static_cast<int>(s.run_generation % n);
    const double step = 0.1 * sigma * s.axis_len[a];
    bool no_effect = true;
    for (int j = 0; j < n && no_effect; ++j) {
      no_effect = s.mean[j] + step * s.eigvec(j, a) == s.mean[j];
    }
    if (no_effect) return TerminationReason::kNoEffectAxis;
  }
  if (o.no_effect_coord) {
    for (int i = 0; i < n; ++i) {
      if (s.mean[i] + 0.2 * sigma * std::sqrt(s.cov(i, i)) == s.mean[i]) {
        return TerminationReason::kNoEffectCoord;
      }
    }
  }

  // stagnation: over the last max(100 + 100 n^1.5 / lambda, 20 % of the run) generations,
  // the medians of the newest 30 % of best and median f are no better than those of the
  // oldest 30 % (window length of pycma's tolstagnation: the tutorial's 120 + 30 n / lambda
  // stopped discus-40 runs while C was still learning the scale, f not yet improving)
  if (o.stagnation) {
    const int min_len = StagnationMinWindow(n, s.lambda);
    const int size = s.stag_best.size();
    if (size >= min_len) {
      const int w = std::min(size, std::max(min_len, static_cast<int>(0.2 * s.run_generation)));
      const int m = std::max(1, static_cast<int>(0.3 * w));
      const int start = size - w;
      auto median_of = [&](const History& hist, int from) {
        for (int i = 0; i < m; ++i) scratch_[i] = hist[from + i];
        return MedianInPlace(scratch_.data(), m);
      };
      const bool best_stalled = median_of(s.stag_best, size - m) >= median_of(s.stag_best, start);
      const bool median_stalled =
          median_of(s.stag_median, size - m) >= median_of(s.stag_median, start);
      if (best_stalled && median_stalled) return TerminationReason::kStagnation;
    }
  }
  if (o.flat_fitness_generations > 0 && s.flat_generations >= o.flat_fitness_generations) {
    return TerminationReason::kFlatFitness;
  }
  return TerminationReason::kNone;
}

void Cmaes::CheckInvariants() const {
  const CmaesState& s = state_;
  KSOBI_CHECK(std::isfinite(s.sigma) && s.sigma > 0);
  KSOBI_CHECK(s.mean.allFinite() && s.p_sigma.allFinite() && s.p_c.allFinite());
  KSOBI_CHECK(s.cov.allFinite());
  const double scale = s.cov.cwiseAbs().maxCoeff();
  KSOBI_CHECK((s.cov - s.cov.transpose()).cwiseAbs().maxCoeff() <= 1e-14 * scale);
  SymmetricEigen check(options_.n);
  KSOBI_CHECK(check.Compute(s.cov, false) && check.eigenvalues().minCoeff() > 0);
  KSOBI_CHECK(s.axis_len.allFinite() && s.axis_len.minCoeff() > 0);
}

// ---------------------------------------------------------------------------
// inspection

Eigen::VectorXd Cmaes::Mean() const {
  Eigen::VectorXd m(options_.n);
  for (int i = 0; i < options_.n; ++i) m[i] = bounds_.ToPhenotype(i, state_.mean[i]);
  return m;
}

Summary Cmaes::GetSummary() const {
  const CmaesState& s = state_;
  Summary out;
  out.reason = s.reason;
  out.reason_text = ToString(s.reason);
  out.seed = options_.seed;
  out.n = options_.n;
  out.generations = s.generation;
  out.evaluations = s.evaluations;
  out.failed_evaluations = s.failed_evaluations;
  out.retried_evaluations = s.retried_evaluations;
  out.restarts = s.restarts;
  out.lambda = s.lambda;
  out.has_best = s.has_best;
  if (s.has_best) {
    out.best_f = options_.maximize ? -s.best_f : s.best_f;
    out.best_x = s.best_x;
    out.best_evaluation = s.best_evaluation;
  }
  out.mean = Mean();
  out.sigma = s.sigma;
  out.axis_ratio = s.axis_len.maxCoeff() / s.axis_len.minCoeff();
  out.runs = s.runs;
  if (!Done()) {
    RunRecord r = CurrentRun();
    out.runs.push_back(r);
  }
  return out;
}

std::string Summary::BriefReport() const {
  std::string out = "CMA-ES ";
  out += reason == TerminationReason::kNone
             ? "running"
             : std::string("stopped: ") + reason_text + " (" + Describe(reason) + ")";
  out += "; " + std::to_string(evaluations) + " evaluations (" +
         std::to_string(failed_evaluations) + " failed, " + std::to_string(retried_evaluations) +
         " retried), " + std::to_string(generations) + " generations, " + std::to_string(restarts) +
         " restarts, lambda " + std::to_string(lambda);
  if (has_best) {
    out += "; best f " + FormatDouble(best_f) + " at evaluation " + std::to_string(best_evaluation);
  } else {
    out += "; no successful evaluation";
  }
  out += "; sigma " + FormatDouble(sigma) + ", axis ratio " + FormatDouble(axis_ratio) + "; seed " +
         std::to_string(seed);
  return out;
}

std::string Summary::FullReport() const {
  std::string out = BriefReport();
  out += "\n";
  if (has_best) {
    out += "best x:";
    for (Eigen::Index i = 0; i < best_x.size(); ++i)
      out.append(" ").append(FormatDouble(best_x[i]));
    out += "\n";
  }
  out += "mean:";
  for (Eigen::Index i = 0; i < mean.size(); ++i) out.append(" ").append(FormatDouble(mean[i]));
  out += "\n";
  for (size_t r = 0; r < runs.size(); ++r) {
    const RunRecord& run = runs[r];
    char line[256];
    std::snprintf(line, sizeof line,
                  "run %zu%s: lambda %d, sigma0 %.6g, %lld generations, %lld evaluations, "
                  "best f %s, %s\n",
                  r, run.small_regime ? " (small)" : "", run.lambda, run.sigma0,
                  static_cast<long long>(run.generations), static_cast<long long>(run.evaluations),
                  std::isnan(run.best_f) ? "-" : FormatDouble(run.best_f).c_str(),
                  run.reason == TerminationReason::kNone ? "running" : ToString(run.reason));
    out += line;
  }
  return out;
}

// ---------------------------------------------------------------------------
// checkpoints

void Cmaes::Save(const std::string& path) const { WriteCheckpoint(path, options_, state_); }

Cmaes Cmaes::Load(const std::string& path) {
  CheckpointData data = ReadCheckpoint(path);
  return FromState(data.options, std::move(data.state), path);
}

Cmaes Cmaes::FromState(const Options& options, CmaesState state, const std::string& source) {
  auto fail = [&](const std::string& what) { throw InputError(source, 0, what); };
  const std::string error = options.Validate();
  if (!error.empty()) fail("options: " + error);
  Cmaes es(options);
  const int n = options.n;
  const int lam = state.lambda;
  if (lam < 2) fail("state: lambda must be >= 2");
  auto vec_ok = [n](const Eigen::VectorXd& v) { return v.size() == n && v.allFinite(); };
  auto mat_ok = [n](const Eigen::MatrixXd& m) {
    return m.rows() == n && m.cols() == n && m.allFinite();
  };
  if (!vec_ok(state.mean)) fail("state: mean must have n finite entries");
  if (!vec_ok(state.p_sigma) || !vec_ok(state.p_c)) fail("state: paths must have n finite entries");
  if (!mat_ok(state.cov) || !mat_ok(state.eigvec)) fail("state: C and B must be finite n x n");
  if (!vec_ok(state.axis_len) || !(state.axis_len.minCoeff() > 0)) {
    fail("state: D must have n positive entries");
  }
  if (!(std::isfinite(state.sigma) && state.sigma > 0)) fail("state: sigma must be finite and > 0");
  if (!(std::isfinite(state.run_sigma0) && state.run_sigma0 > 0)) fail("state: run sigma0 invalid");
  if (state.best_x.size() != n) fail("state: best x must have n entries");
  if (state.generation < 0 || state.evaluations < 0 || state.run_generation < 0 ||
      state.run_updates < 0 || state.eigen_update < 0 || state.eigen_update > state.run_updates ||
      state.run_generation > state.generation || state.run_start_evaluations > state.evaluations) {
    fail("state: inconsistent counters");
  }
  const size_t ulam = static_cast<size_t>(lam);
  if (state.cand_state.size() != ulam || state.values.size() != ulam ||
      state.retries.size() != ulam || state.eval_index.size() != ulam) {
    fail("state: per-candidate arrays must have lambda entries");
  }
  for (int c : state.cand_state) {
    if (c != kPending && c != kDoneOk && c != kDoneFailed) fail("state: bad candidate state");
  }

  // histories are stored without capacity: re-create them for this run's lambda
  const std::vector<double> best_hist = state.best_history.ToVector();
  const std::vector<double> stag_best = state.stag_best.ToVector();
  const std::vector<double> stag_median = state.stag_median.ToVector();
  es.state_ = std::move(state);
  es.ConfigureRun();
  if (static_cast<int>(best_hist.size()) > es.state_.best_history.capacity() ||
      static_cast<int>(stag_best.size()) > es.state_.stag_best.capacity() ||
      static_cast<int>(stag_median.size()) > es.state_.stag_median.capacity()) {
    fail("state: termination history longer than its capacity");
  }
  es.state_.best_history.Assign(best_hist);
  es.state_.stag_best.Assign(stag_best);
  es.state_.stag_median.Assign(stag_median);
  es.UpdateBd();

  // the generation in flight: sample it again from the generator state before it was asked
  if (es.state_.in_flight) {
    const std::array<uint64_t, 4> after = es.state_.rng.state();
    es.state_.rng = es.state_.rng_at_ask;
    es.Sample();
    if (es.state_.rng.state() != after) {
      fail("state: generator states before and after the generation in flight disagree");
    }
  }
  return es;
}

// ---------------------------------------------------------------------------

Summary Optimize(const Options& options, const Objective& f) {
  Cmaes es(options);
  std::vector<double> values;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = f(x.col(k));
    es.Tell(values);
  }
  return es.GetSummary();
}

}  // namespace ksobi::optimize
