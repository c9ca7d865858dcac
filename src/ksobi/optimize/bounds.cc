#include "ksobi/optimize/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ksobi/common/check.h"

namespace ksobi::optimize {

BoxTransform::BoxTransform(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
    : lower_(lower), upper_(upper) {
  KSOBI_CHECK(lower.size() == upper.size());
  const int n = static_cast<int>(lower.size());
  al_ = Eigen::VectorXd::Zero(n);
  au_ = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    const double lb = lower[i], ub = upper[i];
    KSOBI_CHECK(lb < ub);
    const bool has_lb = std::isfinite(lb), has_ub = std::isfinite(ub);
    const double half =
        (has_lb && has_ub) ? (ub - lb) / 2 : std::numeric_limits<double>::infinity();
    if (has_lb) al_[i] = std::min(half, (1 + std::abs(lb)) / 20);
    if (has_ub) au_[i] = std::min(half, (1 + std::abs(ub)) / 20);
    active_ |= has_lb || has_ub;
  }
}

double BoxTransform::ToPhenotype(int i, double x) const {
  if (!active_) return x;
  const double lb = lower_[i], ub = upper_[i], al = al_[i], au = au_[i];
  const bool has_lb = al > 0, has_ub = au > 0;
  // interior: identity
  if ((!has_lb || x >= lb + al) && (!has_ub || x <= ub - au)) return x;
  // fold onto the principal branch [lo, hi]
  const double lo = lb - al, hi = ub + au;
  if (has_lb && has_ub) {
    const double period = 2 * (hi - lo);
    if (x < lo || x > lo + period) {
      x = std::fmod(x - lo, period);
      if (x < 0) x += period;
      x += lo;
    }
    if (x > hi) x = 2 * hi - x;
  } else if (has_lb) {
    if (x < lo) x = 2 * lo - x;
  } else {
    if (x > hi) x = 2 * hi - x;
  }
  // quadratic pieces next to the bounds
  double y = x;
  if (has_lb && x < lb + al) {
    y = lb + (x - lo) * (x - lo) / (4 * al);
  } else if (has_ub && x > ub - au) {
    y = ub - (x - hi) * (x - hi) / (4 * au);
  }
  return std::clamp(y, lb, ub);  // no-op except for rounding
}

double BoxTransform::ToGenotype(int i, double y) const {
  if (!active_) return y;
  const double lb = lower_[i], ub = upper_[i], al = al_[i], au = au_[i];
  y = std::clamp(y, lb, ub);
  if (al > 0 && y < lb + al) return lb - al + 2 * std::sqrt(al * (y - lb));
  if (au > 0 && y > ub - au) return ub + au - 2 * std::sqrt(au * (ub - y));
  return y;
}

void BoxTransform::ToPhenotype(const Eigen::Ref<const Eigen::MatrixXd>& genotypes,
                               Eigen::Ref<Eigen::MatrixXd> phenotypes) const {
  KSOBI_CHECK(genotypes.rows() == phenotypes.rows() && genotypes.cols() == phenotypes.cols());
  if (!active_) {
    phenotypes = genotypes;
    return;
  }
  KSOBI_CHECK(genotypes.rows() == size());
  for (Eigen::Index k = 0; k < genotypes.cols(); ++k) {
    for (Eigen::Index i = 0; i < genotypes.rows(); ++i) {
      phenotypes(i, k) = ToPhenotype(static_cast<int>(i), genotypes(i, k));
    }
  }
}

Eigen::VectorXd BoxTransform::ToGenotype(const Eigen::Ref<const Eigen::VectorXd>& phenotype) const {
  if (!active_) return phenotype;
  KSOBI_CHECK(phenotype.size() == size());
  Eigen::VectorXd x(phenotype.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = ToGenotype(static_cast<int>(i), phenotype[i]);
  return x;
}

}  // namespace ksobi::optimize
