#pragma once
/// Default strategy parameters of the (mu/mu_w, lambda)-CMA-ES with active covariance update
/// (Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, Table 1, eqs. 48-58).
///
/// c_mu variant: the numerator WITHOUT the 1/4, i.e.
///   c_mu = min(1 - c1, alpha_cov (mu_eff - 2 + 1/mu_eff) / ((n + 2)^2 + alpha_cov mu_eff / 2)),
/// as in the 2016 tutorial text and CyberAgent `cmaes` 0.9.1 (the "+0.0" rows of the
/// reference table, docs/cmaes-reference.md section 1.3). c_sigma is the tutorial's
/// (mu_eff + 2) / (n + mu_eff + 5), not pycma's (+3).

#include <Eigen/Core>

namespace ksobi::optimize {

/// All constants of one (n, lambda) strategy; computed once, never changed during a run.
struct StrategyParameters {
  int n = 0;                    ///< dimension
  int lambda = 0;               ///< population size
  int mu = 0;                   ///< number of positively weighted parents, floor(lambda / 2)
  double mu_eff = 0;            ///< variance effective selection mass of the positive weights
  double mu_eff_neg = 0;        ///< the same for the negative weights
  double alpha_cov = 2;         ///< learning-rate scale of c1 and c_mu
  double c1 = 0;                ///< rank-one learning rate (57)
  double c_mu = 0;              ///< rank-mu learning rate (58), variant without 1/4 (see above)
  double c_sigma = 0;           ///< step-size cumulation (55)
  double d_sigma = 0;           ///< step-size damping (55)
  double c_c = 0;               ///< covariance-path cumulation (56)
  double c_m = 1;               ///< mean learning rate (54)
  double chi_n = 0;             ///< E||N(0, I)|| approximation sqrt(n) (1 - 1/(4n) + 1/(21 n^2))
  double alpha_mu_neg = 0;      ///< (50) 1 + c1 / c_mu
  double alpha_mu_eff_neg = 0;  ///< (51) 1 + 2 mu_eff_neg / (mu_eff + 2)
  double alpha_posdef_neg = 0;  ///< (52) (1 - c1 - c_mu) / (n c_mu)
  double alpha_neg = 0;         ///< the minimum of the three above, scale of the negative weights
  Eigen::VectorXd weights;      ///< size lambda, by rank (best first): positive sum to 1, then <= 0
  double sum_weights = 0;       ///< sum of all lambda weights (enters the decay factor of C)
  /// Generations between eigendecompositions, max(1, floor(1/(10 n (c1 + c_mu))))
  int eigen_gap = 1;
};

/// lambda = 4 + floor(3 ln n) (48).
int DefaultPopulationSize(int n);

/// The tutorial defaults for dimension n >= 1 and population lambda >= 2 (0 = default).
/// `active` = false zeroes the negative weights (plain rank-mu update, sum_weights = 1).
StrategyParameters DefaultStrategyParameters(int n, int lambda = 0, double alpha_cov = 2.0,
                                             bool active = true);

/// The same into an existing *p without allocating: requires p->weights.size() >= lambda;
/// only weights[0, lambda) are written (the rest is left as is).
void FillStrategyParameters(int n, int lambda, double alpha_cov, bool active,
                            StrategyParameters* p);

}  // namespace ksobi::optimize
