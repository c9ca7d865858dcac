#include "ksobi/optimize/termination.h"

#include "ksobi/common/check.h"

namespace ksobi::optimize {

namespace {
struct ReasonInfo {
  TerminationReason reason;
  const char* name;
  const char* description;
  bool run_local;
};
constexpr ReasonInfo kReasons[] = {
    {TerminationReason::kNone, "none", "still running", false},
    {TerminationReason::kMaxGenerations, "max_generations", "generation budget reached", false},
    {TerminationReason::kMaxEvaluations, "max_evaluations", "evaluation budget reached", false},
    {TerminationReason::kTargetFitness, "target_f", "target fitness reached", false},
    {TerminationReason::kAllFailed, "all_failed",
     "too many consecutive generations in which all evaluations failed", false},
    {TerminationReason::kMaxRunGenerations, "max_run_generations",
     "generation budget of the run reached", true},
    {TerminationReason::kTolFun, "tolfun", "recent f-values are within tol_fun", true},
    {TerminationReason::kTolFunHist, "tolfunhist", "recent best f-values are within tol_fun_hist",
     true},
    {TerminationReason::kTolX, "tolx", "step sizes below tol_x in every coordinate", true},
    {TerminationReason::kTolUpSigma, "tolupsigma",
     "sigma grew far beyond the covariance scale (sigma and C disagree)", true},
    {TerminationReason::kTolFacUpX, "tolfacupx",
     "a coordinate step size grew by tol_fac_up_x (sigma0 too small or divergence)", true},
    {TerminationReason::kConditionCov, "conditioncov",
     "condition number of C exceeds max_condition", true},
    {TerminationReason::kNoEffectAxis, "noeffectaxis",
     "a principal-axis step of 0.1 sigma does not change the mean", true},
    {TerminationReason::kNoEffectCoord, "noeffectcoord",
     "a coordinate step of 0.2 sigma does not change the mean", true},
    {TerminationReason::kStagnation, "stagnation", "best and median f stopped improving", true},
    {TerminationReason::kFlatFitness, "flatfitness",
     "best f equals the f at rank 0.75 lambda (flat fitness)", true},
    {TerminationReason::kNumericalError, "numerical_error",
     "the covariance matrix became non-finite", true},
};

const ReasonInfo& Info(TerminationReason reason) {
  for (const auto& info : kReasons) {
    if (info.reason == reason) return info;
  }
  KSOBI_CHECK(false);
  return kReasons[0];
}
}  // namespace

const char* ToString(TerminationReason reason) { return Info(reason).name; }
const char* Describe(TerminationReason reason) { return Info(reason).description; }
bool IsRunLocal(TerminationReason reason) { return Info(reason).run_local; }

bool TerminationReasonFromString(std::string_view text, TerminationReason* reason) {
  for (const auto& info : kReasons) {
    if (text == info.name) {
      *reason = info.reason;
      return true;
    }
  }
  return false;
}

void History::Reset(int capacity) {
  KSOBI_CHECK(capacity >= 0);
  data_.assign(capacity, 0.0);
  head_ = size_ = 0;
}

void History::Push(double v) {
  if (data_.empty()) return;
  const int cap = capacity();
  if (size_ < cap) {
    data_[(head_ + size_) % cap] = v;
    ++size_;
  } else {
    data_[head_] = v;
    head_ = (head_ + 1) % cap;
  }
}

std::vector<double> History::ToVector() const {
  std::vector<double> out(size_);
  for (int i = 0; i < size_; ++i) out[i] = (*this)[i];
  return out;
}

void History::Assign(const std::vector<double>& values) {
  KSOBI_CHECK(static_cast<int>(values.size()) <= capacity());
  Clear();
  for (double v : values) Push(v);
}

}  // namespace ksobi::optimize
