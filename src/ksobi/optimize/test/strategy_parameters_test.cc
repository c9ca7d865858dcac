#include "ksobi/optimize/strategy_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ksobi::optimize {
namespace {

// docs/cmaes-reference.md 1.3, c_mu variant "+0.0" (10 significant digits as printed there)
struct TableRow {
  int n, lambda, mu;
  double mu_eff, c1, c_mu, c_sigma, d_sigma, c_c, chi_n, alpha_neg, sum_w, w1, w_last;
  int eigen_gap;
};
const TableRow kTable[] = {
    {10, 10, 5, 3.167299281, 0.01528382452, 0.02015428276, 0.2844285879, 1.284428588, 0.294990383,
     3.084726565, 1.758341277, -0.7583412769, 0.4562726469, -0.5862218288, 1},
    {40, 15, 7, 4.540915209, 0.001169432725, 0.003122500711, 0.1320305687, 1.132030569,
     0.09300921663, 6.28521508, 1.374518001, -0.3745180013, 0.3447961986, -0.3155046218, 1},
    {60, 16, 8, 4.840914501, 0.0005315570943, 0.001583586907, 0.09794995598, 1.097949956,
     0.06360029877, 7.713794291, 1.335666512, -0.3356665124, 0.3284362085, -0.2867041784, 1},
    {60, 150, 75, 39.8230525, 0.0005266604676, 0.01949015858, 0.3989871646, 1.398987165,
     0.07138987679, 7.713794291, 0.838015399, 0.161984601, 0.05970946844, -0.0199619946, 1},
    {60, 200, 100, 52.60152859, 0.00052489422, 0.0259818917, 0.4642926775, 1.464292678,
     0.07416640521, 7.713794291, 0.6244690376, 0.3755309624, 0.04739235684, -0.01116865106, 1},
};

// the same formulas evaluated in double precision by cmaes_ref_bench.py tutorial_params
// (printed with repr), for a 1e-12 comparison; also mu_eff_neg
struct ExactRow {
  int n, lambda, mu;
  double mu_eff, mu_eff_neg, c1, c_mu, c_sigma, d_sigma, c_c, chi_n, alpha_neg, sum_w, w1;
  int eigen_gap;
};
const ExactRow kExact[] = {
    {2, 6, 3, 2.0286114646100617, 2.4319189586928855, 0.1548153998964136, 0.057859085071916304,
     0.44620498737831715, 1.4462049873783172, 0.6245545390268264, 1.254272742818995,
     2.207323654840602, -1.2073236548406017, 0.6370425712412168, 1},
    {10, 10, 5, 3.1672992814107026, 3.989115019106924, 0.015283824524751714, 0.02015428276120838,
     0.2844285879463675, 1.2844285879463675, 0.29499038303562225, 3.0847265651690123,
     1.7583412769304299, -0.7583412769304296, 0.45627264690340597, 1},
    {40, 15, 7, 4.540915209075957, 5.889051308557435, 0.0011694327252618397, 0.0031225007109974066,
     0.1320305687020827, 1.1320305687020826, 0.09300921663424917, 6.28521508039776,
     1.3745180012747837, -0.37451800127478374, 0.34479619859202054, 1},
    {60, 16, 8, 4.840914500901173, 6.350720045538675, 0.0005315570942665064, 0.0015835869071729664,
     0.09794995597906872, 1.0979499559790686, 0.06360029877180444, 7.713794291073323,
     1.3356665124337552, -0.3356665124337549, 0.3284362085152189, 1},
    {60, 150, 75, 39.82305250286168, 59.418287600439186, 0.0005266604676136247, 0.01949015857561063,
     0.39898716460026673, 1.3989871646002667, 0.07138987679155619, 7.713794291073323,
     0.83801539903246, 0.16198460096753858, 0.059709468435278856, 1},
    {60, 200, 100, 52.60152859296627, 79.22767404246358, 0.0005248942200332226, 0.02598189169505371,
     0.4642926775377984, 1.4642926775377985, 0.07416640521455833, 7.713794291073323,
     0.6244690375837424, 0.37553096241625794, 0.047392356835424816, 1},
};

void ExpectRel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

TEST(StrategyParameters, DefaultPopulationSize) {
  EXPECT_EQ(DefaultPopulationSize(2), 6);
  EXPECT_EQ(DefaultPopulationSize(10), 10);
  EXPECT_EQ(DefaultPopulationSize(40), 15);
  EXPECT_EQ(DefaultPopulationSize(60), 16);
  EXPECT_EQ(DefaultStrategyParameters(10).lambda, 10);
}

TEST(StrategyParameters, MatchReferenceTable) {
  for (const TableRow& r : kTable) {
    SCOPED_TRACE("n=" + std::to_string(r.n) + " lambda=" + std::to_string(r.lambda));
    const StrategyParameters p = DefaultStrategyParameters(r.n, r.lambda);
    const double tol = 1e-9;
    EXPECT_EQ(p.mu, r.mu);
    ExpectRel(p.mu_eff, r.mu_eff, tol, "mu_eff");
    ExpectRel(p.c1, r.c1, tol, "c1");
    ExpectRel(p.c_mu, r.c_mu, tol, "c_mu");
    ExpectRel(p.c_sigma, r.c_sigma, tol, "c_sigma");
    ExpectRel(p.d_sigma, r.d_sigma, tol, "d_sigma");
    ExpectRel(p.c_c, r.c_c, tol, "c_c");
    ExpectRel(p.chi_n, r.chi_n, tol, "chi_n");
    ExpectRel(p.alpha_neg, r.alpha_neg, tol, "alpha_neg");
    ExpectRel(p.sum_weights, r.sum_w, tol, "sum of weights");
    ExpectRel(p.weights[0], r.w1, tol, "w_1");
    ExpectRel(p.weights[r.lambda - 1], r.w_last, tol, "w_lambda");
    EXPECT_EQ(p.eigen_gap, r.eigen_gap);
    EXPECT_EQ(p.c_m, 1.0);
  }
}

TEST(StrategyParameters, MatchFormulasExactly) {
  for (const ExactRow& r : kExact) {
    SCOPED_TRACE("n=" + std::to_string(r.n) + " lambda=" + std::to_string(r.lambda));
    const StrategyParameters p = DefaultStrategyParameters(r.n, r.lambda);
    const double tol = 1e-12;
    EXPECT_EQ(p.mu, r.mu);
    ExpectRel(p.mu_eff, r.mu_eff, tol, "mu_eff");
    ExpectRel(p.mu_eff_neg, r.mu_eff_neg, tol, "mu_eff_neg");
    ExpectRel(p.c1, r.c1, tol, "c1");
    ExpectRel(p.c_mu, r.c_mu, tol, "c_mu");
    ExpectRel(p.c_sigma, r.c_sigma, tol, "c_sigma");
    ExpectRel(p.d_sigma, r.d_sigma, tol, "d_sigma");
    ExpectRel(p.c_c, r.c_c, tol, "c_c");
    ExpectRel(p.chi_n, r.chi_n, tol, "chi_n");
    ExpectRel(p.alpha_neg, r.alpha_neg, tol, "alpha_neg");
    ExpectRel(p.sum_weights, r.sum_w, tol, "sum of weights");
    ExpectRel(p.weights[0], r.w1, tol, "w_1");
    EXPECT_EQ(p.eigen_gap, r.eigen_gap);
  }
}

TEST(StrategyParameters, AllWeights) {
  const std::vector<std::pair<int, std::vector<double>>> cases = {
      {2,
       {0.6370425712412168, 0.28457025743803294, 0.07838717132075033, -0.28638378259655295,
        -0.7649580940851275, -1.1559817781589212}},
      {10,
       {0.45627264690340597, 0.2707530970017852, 0.16223111715866978, 0.08523354710016448,
        0.025509591835974777, -0.08532086250759853, -0.236476601148097, -0.3674136577116645,
        -0.4829083267842344, -0.5862218287788354}},
      {40,
       {0.34479619859202054, 0.22986413239468034, 0.16263318353883477, 0.11493206619734017,
        0.07793220508496224, 0.04770111734149459, 0.02214109685066719, 0.0, -0.059116417761256125,
        -0.11199785543569635, -0.15983493464505288, -0.20350676636033865, -0.24368095714427618,
        -0.2808764481321288, -0.3155046217960348}},
  };
  for (const auto& [n, w] : cases) {
    const StrategyParameters p = DefaultStrategyParameters(n);
    ASSERT_EQ(p.weights.size(), static_cast<Eigen::Index>(w.size()));
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_NEAR(p.weights[i], w[i], 1e-12 * std::abs(w[i])) << "n=" << n << " i=" << i;
    }
  }
}

TEST(StrategyParameters, Invariants) {
  for (const auto& [n, lambda] : std::vector<std::pair<int, int>>{
           {2, 6}, {10, 10}, {40, 15}, {60, 16}, {60, 150}, {60, 200}, {5, 2}, {3, 7}}) {
    SCOPED_TRACE("n=" + std::to_string(n) + " lambda=" + std::to_string(lambda));
    const StrategyParameters p = DefaultStrategyParameters(n, lambda);
    EXPECT_NEAR(p.weights.head(p.mu).sum(), 1.0, 1e-15);
    // the negative weights sum to -alpha_neg (53)
    EXPECT_NEAR(p.weights.tail(lambda - p.mu).sum(), -p.alpha_neg, 1e-14 * p.alpha_neg);
    for (int i = 0; i < p.mu; ++i) EXPECT_GT(p.weights[i], 0);
    for (int i = p.mu; i < lambda; ++i) EXPECT_LE(p.weights[i], 0);
    for (int i = 1; i < lambda; ++i) EXPECT_LE(p.weights[i], p.weights[i - 1]);
    EXPECT_LE(p.c1 + p.c_mu, 1.0);
    EXPECT_LE((1 - p.c_c) * (1 - p.c_c), 1.0);
    // with the alpha_mu^- branch active there is no net decay of C
    if (p.alpha_neg == p.alpha_mu_neg) {
      EXPECT_NEAR(p.c1 + p.c_mu * p.sum_weights, 0.0, 1e-15);
    }
  }
  // the branch is the alpha_mu^- one exactly where the reference says so
  for (const auto& [n, lambda] : std::vector<std::pair<int, int>>{{10, 10}, {40, 15}, {60, 16}}) {
    const StrategyParameters p = DefaultStrategyParameters(n, lambda);
    EXPECT_EQ(p.alpha_neg, p.alpha_mu_neg);
  }
  for (const auto& [n, lambda] : std::vector<std::pair<int, int>>{{60, 150}, {60, 200}}) {
    const StrategyParameters p = DefaultStrategyParameters(n, lambda);
    EXPECT_EQ(p.alpha_neg, p.alpha_posdef_neg);
  }
}

TEST(StrategyParameters, InactiveHasNoNegativeWeights) {
  const StrategyParameters p = DefaultStrategyParameters(10, 10, 2.0, false);
  EXPECT_DOUBLE_EQ(p.sum_weights, 1.0);
  for (int i = p.mu; i < p.lambda; ++i) EXPECT_EQ(p.weights[i], 0.0);
}

TEST(StrategyParameters, EigenGapGrowsWithDimension) {
  // 1 / (10 n (c1 + c_mu)) exceeds 2 only in high dimension with small lambda
  EXPECT_EQ(DefaultStrategyParameters(10).eigen_gap, 1);
  const StrategyParameters p = DefaultStrategyParameters(300);
  EXPECT_EQ(p.eigen_gap, static_cast<int>(std::floor(1.0 / (10.0 * 300 * (p.c1 + p.c_mu)))));
  EXPECT_GE(p.eigen_gap, 2);
}

}  // namespace
}  // namespace ksobi::optimize
