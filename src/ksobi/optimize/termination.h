#pragma once
/// Termination reasons of the CMA-ES and the small fixed-capacity histories they use.

#include <string>
#include <string_view>
#include <vector>

namespace ksobi::optimize {

/// Why a run (or the whole optimization) ended. Criteria of docs/cmaes-reference.md 2.1.
enum class TerminationReason {
  kNone,  ///< still running
  // global: end the optimization, no restart
  kMaxGenerations,  ///< Options::max_generations reached (total over restarts)
  kMaxEvaluations,  ///< Options::max_evaluations reached (failed and retried ones count)
  kTargetFitness,   ///< a successful f reached Options::target_f
  kAllFailed,       ///< Options::max_failed_generations generations in a row without any ranking
  // run-local: end the current run; a restart strategy begins a new one
  kMaxRunGenerations,  ///< generations of this run reached Options::max_run_generations
  kTolFun,             ///< range of recent best f and this generation's f below tol_fun
  kTolFunHist,         ///< range of recent best f below tol_fun_hist
  kTolX,               ///< every sigma sqrt(C_ii) and sigma |p_c,i| below tol_x * sigma0
  kTolUpSigma,         ///< sigma / sigma0 above tol_up_sigma * sqrt(max eigenvalue of C)
  kTolFacUpX,          ///< some sigma sqrt(C_ii) above tol_fac_up_x * sigma0 (sigma0 far too small)
  kConditionCov,       ///< condition number of C above max_condition
  kNoEffectAxis,       ///< 0.1 sigma along a principal axis does not change the mean
  kNoEffectCoord,      ///< 0.2 sigma sqrt(C_ii) does not change a mean coordinate
  kStagnation,         ///< best and median f have not improved over the stagnation window
  kFlatFitness,        ///< best f equals the f at rank ceil(0.75 k) of the k successes
  kNumericalError,     ///< the covariance matrix lost finiteness (eigensolver failed)
};

/// Stable identifier ("tolfun", "max_evaluations", ...), used in reports and checkpoints.
const char* ToString(TerminationReason reason);
/// One-line meaning for reports.
const char* Describe(TerminationReason reason);
/// Inverse of ToString; false if unknown.
bool TerminationReasonFromString(std::string_view text, TerminationReason* reason);
/// True for the criteria that end only the current run (restart triggers).
bool IsRunLocal(TerminationReason reason);

/// Fixed-capacity ring buffer of doubles, oldest first; Push never allocates.
class History {
 public:
  explicit History(int capacity = 0) { Reset(capacity); }
  /// Empties the buffer and sets the capacity (allocates).
  void Reset(int capacity);
  void Clear() { head_ = size_ = 0; }
  /// Appends v, dropping the oldest value when full.
  void Push(double v);
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(data_.size()); }
  bool full() const { return size_ == capacity(); }
  /// i = 0 is the oldest value.
  double operator[](int i) const { return data_[(head_ + i) % data_.size()]; }
  /// Values oldest first, and back (values.size() <= capacity).
  std::vector<double> ToVector() const;
  void Assign(const std::vector<double>& values);

 private:
  std::vector<double> data_;
  int head_ = 0;  // index of the oldest value
  int size_ = 0;
};

}  // namespace ksobi::optimize
