#include "ksobi/optimize/strategy_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ksobi/common/check.h"

namespace ksobi::optimize {

int DefaultPopulationSize(int n) {
  KSOBI_CHECK(n >= 1);
  return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n))));
}

StrategyParameters DefaultStrategyParameters(int n, int lambda, double alpha_cov, bool active) {
  KSOBI_CHECK(n >= 1);
  if (lambda == 0) lambda = DefaultPopulationSize(n);
  StrategyParameters p;
  p.weights.resize(lambda);
  FillStrategyParameters(n, lambda, alpha_cov, active, &p);
  return p;
}

void FillStrategyParameters(int n, int lambda, double alpha_cov, bool active,
                            StrategyParameters* out) {
  KSOBI_CHECK(n >= 1);
  KSOBI_CHECK(lambda >= 2);
  KSOBI_CHECK(alpha_cov > 0);
  StrategyParameters& p = *out;
  KSOBI_CHECK(p.weights.size() >= lambda);
  p.n = n;
  p.lambda = lambda;
  p.mu = lambda / 2;
  p.alpha_cov = alpha_cov;
  const double dn = n;
  double* w = p.weights.data();

  // raw weights (49): positive for rank <= mu, <= 0 after
  for (int i = 0; i < lambda; ++i) w[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  double pos_sum = 0, pos_sq = 0, neg_sum = 0, neg_sq = 0;
  for (int i = 0; i < p.mu; ++i) {
    pos_sum += w[i];
    pos_sq += w[i] * w[i];
  }
  for (int i = p.mu; i < lambda; ++i) {
    neg_sum += w[i];
    neg_sq += w[i] * w[i];
  }
  p.mu_eff = pos_sum * pos_sum / pos_sq;
  p.mu_eff_neg = neg_sq > 0 ? neg_sum * neg_sum / neg_sq : 0.0;

  // learning rates (57), (58) without the 1/4 in the c_mu numerator
  p.c1 = alpha_cov / ((dn + 1.3) * (dn + 1.3) + p.mu_eff);
  p.c_mu = std::min(1.0 - p.c1, alpha_cov * (p.mu_eff - 2.0 + 1.0 / p.mu_eff) /
                                    ((dn + 2.0) * (dn + 2.0) + alpha_cov * p.mu_eff / 2.0));

  // scale of the negative weights (50)-(52); c_mu = 0 only for mu_eff = 1 (lambda <= 3)
  const double inf = std::numeric_limits<double>::infinity();
  p.alpha_mu_neg = p.c_mu > 0 ? 1.0 + p.c1 / p.c_mu : inf;
  p.alpha_mu_eff_neg = 1.0 + 2.0 * p.mu_eff_neg / (p.mu_eff + 2.0);
  p.alpha_posdef_neg = p.c_mu > 0 ? (1.0 - p.c1 - p.c_mu) / (dn * p.c_mu) : inf;
  p.alpha_neg = std::min({p.alpha_mu_neg, p.alpha_mu_eff_neg, p.alpha_posdef_neg});

  // final weights (53): positive ones sum to 1, negative ones to -alpha_neg
  double raw_pos_sum = 0, abs_neg_sum = 0;
  for (int i = 0; i < lambda; ++i) {
    if (w[i] > 0) raw_pos_sum += w[i];
    if (w[i] < 0) abs_neg_sum -= w[i];
  }
  p.sum_weights = 0;
  for (int i = 0; i < lambda; ++i) {
    if (w[i] >= 0) {
      w[i] /= raw_pos_sum;
    } else {
      w[i] = active ? p.alpha_neg * w[i] / abs_neg_sum : 0.0;
    }
    p.sum_weights += w[i];
  }

  // step size and cumulation (54)-(56)
  p.c_m = 1.0;
  p.c_sigma = (p.mu_eff + 2.0) / (dn + p.mu_eff + 5.0);
  p.d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((p.mu_eff - 1.0) / (dn + 1.0)) - 1.0) + p.c_sigma;
  p.c_c = (4.0 + p.mu_eff / dn) / (dn + 4.0 + 2.0 * p.mu_eff / dn);
  p.chi_n = std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (21.0 * dn * dn));
  p.eigen_gap = std::max(1, static_cast<int>(std::floor(1.0 / (10.0 * dn * (p.c1 + p.c_mu)))));
}

}  // namespace ksobi::optimize
