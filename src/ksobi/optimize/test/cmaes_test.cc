#include "ksobi/optimize/cmaes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"
#include "ksobi/optimize/benchmark_functions.h"

namespace ksobi::optimize {
namespace {

Options Basic(int n, uint64_t seed) {
  Options o;
  o.n = n;
  o.x0 = Eigen::VectorXd::Constant(n, 3.0);
  o.sigma0 = 2.0;
  o.seed = seed;
  o.check_invariants = true;
  return o;
}

// only the generation budget ends the run
Options BudgetOnly(Options o, int64_t generations) {
  o.max_generations = generations;
  o.max_run_generations = generations + 1;
  o.tol_fun = o.tol_fun_hist = o.tol_x = 0;
  o.no_effect_axis = o.no_effect_coord = o.stagnation = false;
  o.flat_fitness_generations = 0;
  return o;
}

// every candidate of every generation, concatenated column-wise
struct Trace {
  std::vector<Eigen::MatrixXd> populations;
  Summary summary;
  CmaesState state;
};

Trace RunTrace(const Options& o, const std::function<double(const Vector&)>& f) {
  Cmaes es(o);
  Trace t;
  std::vector<double> values;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    t.populations.push_back(x);
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = f(x.col(k));
    es.Tell(values);
  }
  t.summary = es.GetSummary();
  t.state = es.state();
  return t;
}

void ExpectSameTrace(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.populations.size(), b.populations.size());
  for (size_t g = 0; g < a.populations.size(); ++g) {
    ASSERT_TRUE(a.populations[g] == b.populations[g]) << "generation " << g;
  }
  EXPECT_TRUE(a.state.mean == b.state.mean);
  EXPECT_EQ(a.state.sigma, b.state.sigma);
  EXPECT_TRUE(a.state.cov == b.state.cov);
  EXPECT_TRUE(a.state.p_sigma == b.state.p_sigma);
  EXPECT_TRUE(a.state.p_c == b.state.p_c);
  EXPECT_EQ(a.state.rng.ToString(), b.state.rng.ToString());
}

TEST(Cmaes, OptionsValidate) {
  Options o;
  EXPECT_NE(o.Validate().find("n:"), std::string::npos);
  o.n = 3;
  EXPECT_EQ(o.Validate(), "");
  o.sigma0 = 0;
  EXPECT_NE(o.Validate().find("sigma0"), std::string::npos);
  o.sigma0 = 1;
  o.lambda = 1;
  EXPECT_NE(o.Validate().find("lambda"), std::string::npos);
  o.lambda = 0;
  o.x0 = Eigen::VectorXd::Zero(2);
  EXPECT_NE(o.Validate().find("x0"), std::string::npos);
  EXPECT_THROW(Cmaes{o}, InputError);
  o.x0.resize(0);
  o.population_factor = 1.0;
  EXPECT_NE(o.Validate().find("population_factor"), std::string::npos);
}

TEST(Cmaes, AskIsIdempotentAndReportOrderDoesNotMatter) {
  Options o = BudgetOnly(Basic(6, 11), 30);
  Cmaes a(o), b(o);
  std::vector<double> values;
  while (!a.Done()) {
    const Eigen::MatrixXd xa = a.Ask();
    ASSERT_TRUE(a.Ask() == xa);  // asking again returns the same generation
    const Eigen::MatrixXd& xb = b.Ask();
    ASSERT_TRUE(xa == xb);
    values.resize(xa.cols());
    for (Eigen::Index k = 0; k < xa.cols(); ++k) values[k] = Ellipsoid(xa.col(k));
    ASSERT_TRUE(a.Tell(values).completed);
    for (int k = b.lambda() - 1; k >= 0; --k) b.Report(k, values[k]);  // reverse order
    ASSERT_TRUE(b.Pending().empty());
    ASSERT_TRUE(b.Tell().completed);
  }
  EXPECT_TRUE(a.state().mean == b.state().mean);
  EXPECT_EQ(a.GetSummary().reason, TerminationReason::kMaxGenerations);
  EXPECT_EQ(a.generation(), 30);
  EXPECT_EQ(a.evaluations(), 30 * a.lambda());
}

TEST(Cmaes, SameSeedSameResultDifferentSeedDifferentResult) {
  const Options o = BudgetOnly(Basic(10, 7), 100);
  const Trace a = RunTrace(o, Ellipsoid);
  const Trace b = RunTrace(o, Ellipsoid);
  ExpectSameTrace(a, b);
  EXPECT_EQ(a.summary.best_f, b.summary.best_f);
  EXPECT_EQ(a.summary.seed, 7u);
  Options o2 = o;
  o2.seed = 8;
  const Trace c = RunTrace(o2, Ellipsoid);
  EXPECT_FALSE(a.populations[0] == c.populations[0]);
}

TEST(Cmaes, RankInvariance) {
  const Options o = BudgetOnly(Basic(10, 3), 100);
  const Trace a = RunTrace(o, Ellipsoid);
  const Trace b = RunTrace(o, [](const Vector& x) { return 3 * Ellipsoid(x) + 7; });
  const Trace c = RunTrace(o, [](const Vector& x) { return std::cbrt(Ellipsoid(x)); });
  ExpectSameTrace(a, b);
  ExpectSameTrace(a, c);
}

TEST(Cmaes, MaximizeIsMinimizeOfTheNegative) {
  Options o = Basic(10, 5);
  o.target_f = 1e-10;
  const Trace mini = RunTrace(o, Sphere);
  Options om = o;
  om.maximize = true;
  om.target_f = -1e-10;
  const Trace maxi = RunTrace(om, [](const Vector& x) { return -Sphere(x); });
  ExpectSameTrace(mini, maxi);
  EXPECT_EQ(maxi.summary.reason, TerminationReason::kTargetFitness);
  EXPECT_EQ(maxi.summary.best_f, -mini.summary.best_f);
  EXPECT_LE(maxi.summary.best_f, 0.0);
  EXPECT_GE(maxi.summary.best_f, -1e-10);
  EXPECT_TRUE(maxi.summary.best_x == mini.summary.best_x);
}

TEST(Cmaes, TargetAndBudgets) {
  Options o = Basic(10, 1);
  o.target_f = 1e-8;
  const Trace t = RunTrace(o, Sphere);
  EXPECT_EQ(t.summary.reason, TerminationReason::kTargetFitness);
  EXPECT_LE(t.summary.best_f, 1e-8);
  EXPECT_NEAR(Sphere(t.summary.best_x), t.summary.best_f, 0.0);
  EXPECT_GT(t.summary.best_evaluation, 0);
  EXPECT_LE(t.summary.best_evaluation, t.summary.evaluations);

  o.target_f = std::numeric_limits<double>::quiet_NaN();
  o.max_evaluations = 95;
  const Trace e = RunTrace(o, Sphere);
  EXPECT_EQ(e.summary.reason, TerminationReason::kMaxEvaluations);
  EXPECT_EQ(e.summary.evaluations, 100);  // ends after the generation that crossed the budget
  o.max_evaluations = 0;
  o.max_generations = 7;
  EXPECT_EQ(RunTrace(o, Sphere).summary.generations, 7);
  EXPECT_NE(e.summary.BriefReport().find("max_evaluations"), std::string::npos);
}

// reference 5 item 13
TEST(Cmaes, TerminationOnConvergence) {
  for (uint64_t seed : {1, 2, 3}) {
    const Trace t = RunTrace(Basic(10, seed), Sphere);
    SCOPED_TRACE(t.summary.BriefReport());
    EXPECT_TRUE(t.summary.reason == TerminationReason::kTolFun ||
                t.summary.reason == TerminationReason::kTolX);
    EXPECT_LT(t.summary.best_f, 1e-11);
    EXPECT_GT(t.summary.generations, 150);  // references: 232-263
    EXPECT_LT(t.summary.generations, 350);
  }
}

TEST(Cmaes, TerminationOnFlatFitness) {
  const Trace t = RunTrace(Basic(10, 1), [](const Vector&) { return 1.0; });
  EXPECT_EQ(t.summary.reason, TerminationReason::kFlatFitness);
  EXPECT_LE(t.summary.generations, 10 + 30 + 2);
}

TEST(Cmaes, TinySigmaStopsOrRecovers) {
  Options o = Basic(10, 1);
  o.sigma0 = 1e-8;
  o.max_evaluations = 100000;
  const Trace t = RunTrace(o, Sphere);
  SCOPED_TRACE(t.summary.BriefReport());
  EXPECT_TRUE(t.summary.reason == TerminationReason::kTolFacUpX || t.summary.best_f < 1e-8);
  EXPECT_NE(t.summary.reason, TerminationReason::kMaxEvaluations);
}

TEST(Cmaes, InvariantsHoldOnIllConditionedProblems) {
  // check_invariants aborts on a violation
  for (auto f : {Ellipsoid, Cigar, Discus, Rosenbrock}) {
    Options o = Basic(12, 4);
    o.max_evaluations = 30000;
    const Trace t = RunTrace(o, f);
    EXPECT_NE(t.summary.reason, TerminationReason::kNumericalError);
    EXPECT_TRUE(t.state.cov.allFinite());
  }
}

TEST(Cmaes, LazyEigendecompositionStillConverges) {
  Options o = Basic(10, 2);
  o.eigen_gap = 5;
  o.target_f = 1e-8;
  const Trace t = RunTrace(o, Ellipsoid);
  EXPECT_EQ(t.summary.reason, TerminationReason::kTargetFitness);
  EXPECT_EQ(t.state.eigen_update % 5, 0);
}

// ---------------------------------------------------------------------------
// failed evaluations

// 70 % of the candidates fail at random (independent of x); reports them as kFailed
TEST(Cmaes, ProgressWith70PercentRandomFailures) {
  const int n = 10;
  for (uint64_t seed : {1, 2, 3}) {
    Options o = Basic(n, seed);
    o.target_f = 1e-8;
    o.max_evaluations = 200000;
    Cmaes es(o);
    Rng faults(100 + seed);
    std::vector<double> values;
    std::vector<EvalStatus> status;
    int64_t failed = 0;
    while (!es.Done()) {
      const Eigen::MatrixXd& x = es.Ask();
      values.assign(x.cols(), 0.0);
      status.assign(x.cols(), EvalStatus::kOk);
      for (Eigen::Index k = 0; k < x.cols(); ++k) {
        if (faults.Uniform() < 0.7) {
          status[k] = EvalStatus::kFailed;
          values[k] = std::numeric_limits<double>::quiet_NaN();
          ++failed;
        } else {
          values[k] = Sphere(x.col(k));
        }
      }
      es.Tell(values, status);
    }
    const Summary s = es.GetSummary();
    SCOPED_TRACE(s.BriefReport());
    EXPECT_EQ(s.reason, TerminationReason::kTargetFitness);
    EXPECT_EQ(s.failed_evaluations, failed);
    EXPECT_GT(failed, s.evaluations / 2);
    EXPECT_LE(s.best_f, 1e-8);
  }
}

// the same with the failure value as a plain fitness (kick: maximize distance, -1 = fell)
TEST(Cmaes, ProgressWhen70PercentReturnTheFailureValue) {
  const int n = 10;
  Options o = Basic(n, 9);
  o.lambda = 20;  // with 10, all-failed generations (0.7^10) in a row trip FlatFitness
  o.maximize = true;
  o.max_evaluations = 200000;
  o.target_f = 100 - 1e-8;
  Cmaes es(o);
  Rng faults(77);
  std::vector<double> values;
  double first_gen_best = -1;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      values[k] = faults.Uniform() < 0.7 ? -1.0 : 100.0 - Sphere(x.col(k)) / 10;
    }
    es.Tell(values);
    if (es.generation() == 1) first_gen_best = es.GetSummary().best_f;
  }
  const Summary s = es.GetSummary();
  SCOPED_TRACE(s.BriefReport());
  EXPECT_EQ(s.reason, TerminationReason::kTargetFitness);
  EXPECT_GT(s.best_f, first_gen_best);
  EXPECT_LT(Sphere(s.mean), 1e-5);
}

// reference 5 item 10: 20 % random failures, every run still reaches 1e-8 and the median
// stays within 1.1 x the reference 3.4 median of the comparable policy (cmaes 0.9.1):
// left out ~ resample (1800 sphere-10, 5288 ellipsoid-10), ranked last ~ rank worst
// (1925, 6317)
TEST(Cmaes, TwentyPercentRandomFailures) {
  struct Case {
    double (*f)(const Vector&);
    bool rank_last;
    double reference;
  };
  for (const Case& c : {Case{Sphere, false, 1800}, Case{Ellipsoid, false, 5288},
                        Case{Sphere, true, 1925}, Case{Ellipsoid, true, 6317}}) {
    std::vector<int64_t> hits;
    for (uint64_t seed = 0; seed < 20; ++seed) {
      Options o = Basic(10, seed);
      o.check_invariants = false;
      o.rank_ungraded_failures = c.rank_last;
      o.max_evaluations = 100000;
      Cmaes es(o);
      Rng faults(20000 + seed);
      std::vector<double> values;
      std::vector<EvalStatus> status;
      int64_t evals = 0, hit = -1;
      while (!es.Done() && hit < 0) {
        const Eigen::MatrixXd& x = es.Ask();
        values.assign(x.cols(), 0.0);
        status.assign(x.cols(), EvalStatus::kOk);
        for (Eigen::Index k = 0; k < x.cols(); ++k) {
          ++evals;
          if (faults.Uniform() < 0.2) {
            status[k] = EvalStatus::kFailed;
            values[k] = std::numeric_limits<double>::quiet_NaN();
          } else {
            values[k] = c.f(x.col(k));
            if (hit < 0 && values[k] < 1e-8) hit = evals;
          }
        }
        es.Tell(values, status);
      }
      EXPECT_GT(hit, 0) << "seed " << seed;
      hits.push_back(hit);
    }
    std::sort(hits.begin(), hits.end());
    const double median = 0.5 * (hits[9] + hits[10]);
    EXPECT_LE(median, 1.1 * c.reference) << "rank_last " << c.rank_last;
    EXPECT_GE(median, 0.8 * c.reference) << "rank_last " << c.rank_last;
  }
}

TEST(Cmaes, GradedPenaltiesOrderFailures) {
  // every candidate fails, but the penalty (distance to the origin) carries the signal
  Options o = Basic(5, 3);
  o.max_generations = 300;
  Cmaes es(o);
  std::vector<double> values;
  std::vector<EvalStatus> status;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    values.resize(x.cols());
    status.assign(x.cols(), EvalStatus::kFailed);
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = Sphere(x.col(k));
    es.Tell(values, status);
  }
  const Summary s = es.GetSummary();
  EXPECT_FALSE(s.has_best);  // failures never become the best
  EXPECT_TRUE(std::isnan(s.best_f));
  EXPECT_LT(Sphere(s.mean), 1e-6);
  EXPECT_EQ(s.failed_evaluations, s.evaluations);
}

TEST(Cmaes, FailuresRankAfterEverySuccess) {
  // one success per generation, always the worst true f: the mean still follows it
  Options o = Basic(4, 1);
  o.max_generations = 200;
  Cmaes es(o);
  std::vector<double> values;
  std::vector<EvalStatus> status;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    values.resize(x.cols());
    status.assign(x.cols(), EvalStatus::kFailed);
    int worst = 0;
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      values[k] = Sphere(x.col(k));
      if (values[k] > values[worst]) worst = static_cast<int>(k);
    }
    // failures get much better penalties than the success's f: ranking must still put the
    // success first
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      if (k != worst) values[k] = -1e9;
    }
    status[worst] = EvalStatus::kOk;
    es.Tell(values, status);
  }
  const Summary s = es.GetSummary();
  EXPECT_TRUE(s.has_best);
  EXPECT_GT(s.best_f, 0.0);  // never one of the failures' -1e9
}

TEST(Cmaes, AllFailedLeavesTheDistributionAndStops) {
  Options o = Basic(6, 2);
  o.max_failed_generations = 5;
  Cmaes es(o);
  const Eigen::VectorXd mean0 = es.state().mean;
  const double sigma0 = es.sigma();
  std::vector<double> values;
  std::vector<EvalStatus> status;
  int generations = 0;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    values.assign(x.cols(), std::numeric_limits<double>::quiet_NaN());
    status.assign(x.cols(), EvalStatus::kFailed);
    es.Tell(values, status);
    ++generations;
    ASSERT_TRUE(es.state().mean == mean0);
    ASSERT_EQ(es.sigma(), sigma0);
    ASSERT_TRUE(es.state().cov == Eigen::MatrixXd::Identity(6, 6));
  }
  EXPECT_EQ(generations, 5);
  EXPECT_EQ(es.GetSummary().reason, TerminationReason::kAllFailed);
  EXPECT_FALSE(es.GetSummary().has_best);
}

// x-independent faults reported as kRetry: re-evaluating the same candidates leaves the
// trajectory identical to a fault-free run
TEST(Cmaes, RetryReevaluatesTheSameCandidates) {
  Options o = BudgetOnly(Basic(8, 4), 80);
  o.max_retries = 100;
  const Trace clean = RunTrace(o, Ellipsoid);

  Cmaes es(o);
  Rng faults(5);
  std::vector<double> values;
  std::vector<EvalStatus> status;
  int64_t retries = 0;
  size_t g = 0;
  while (!es.Done()) {
    const Eigen::MatrixXd x = es.Ask();
    ASSERT_TRUE(x == clean.populations[g++]);
    values.assign(x.cols(), 0.0);
    status.assign(x.cols(), EvalStatus::kOk);
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = Ellipsoid(x.col(k));
    // the first attempt of ~30 % of the candidates crashes, sometimes twice
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      if (faults.Uniform() < 0.3) status[k] = EvalStatus::kRetry;
    }
    TellResult r = es.Tell(values, status);
    while (!r.completed) {
      ASSERT_FALSE(r.retry.empty());
      for (int k : r.retry) {
        ++retries;
        ASSERT_TRUE(es.Candidate(k) == x.col(k));  // the same phenotype again
        status[k] = faults.Uniform() < 0.2 ? EvalStatus::kRetry : EvalStatus::kOk;
        values[k] = Ellipsoid(es.Candidate(k));
      }
      r = es.Tell(values, status);
    }
  }
  const Summary s = es.GetSummary();
  EXPECT_GT(retries, 0);
  EXPECT_EQ(s.retried_evaluations, retries);
  EXPECT_EQ(s.evaluations, clean.summary.evaluations + retries);
  EXPECT_EQ(s.failed_evaluations, 0);
  EXPECT_TRUE(es.state().mean == clean.state.mean);
  EXPECT_TRUE(es.state().cov == clean.state.cov);
  EXPECT_EQ(es.sigma(), clean.state.sigma);
}

TEST(Cmaes, RetryLimitCountsAsFailed) {
  Options o = Basic(3, 1);
  o.max_retries = 2;
  Cmaes es(o);
  es.Ask();
  for (int k = 1; k < es.lambda(); ++k) es.Report(k, 1.0 + k);
  es.Report(0, 0, EvalStatus::kRetry);
  es.Report(0, 0, EvalStatus::kRetry);
  EXPECT_EQ(es.Pending(), std::vector<int>{0});
  EXPECT_FALSE(es.Tell().completed);
  es.Report(0, 0, EvalStatus::kRetry);  // third retry: over the limit
  EXPECT_TRUE(es.Pending().empty());
  EXPECT_TRUE(es.Tell().completed);
  EXPECT_EQ(es.GetSummary().failed_evaluations, 1);
  EXPECT_EQ(es.GetSummary().retried_evaluations, 3);
  EXPECT_EQ(es.GetSummary().best_f, 2.0);  // the failed candidate 0 is not the best
}

// ---------------------------------------------------------------------------
// restarts

TEST(Cmaes, IpopRestartsOnRastriginAndDoublesLambda) {
  Options o = Basic(10, 1);
  o.restarts = RestartStrategy::kIpop;
  o.target_f = 1e-8;
  o.max_evaluations = 400000;
  const Trace t = RunTrace(o, Rastrigin);
  const Summary& s = t.summary;
  SCOPED_TRACE(s.FullReport());
  ASSERT_GE(s.restarts, 1);
  ASSERT_EQ(s.runs.size(), static_cast<size_t>(s.restarts + 1));
  for (size_t r = 0; r < s.runs.size(); ++r) {
    EXPECT_EQ(s.runs[r].lambda, 10 << r);
    EXPECT_EQ(s.runs[r].sigma0, 2.0);
    if (r + 1 < s.runs.size()) {
      EXPECT_TRUE(IsRunLocal(s.runs[r].reason));
    }
  }
  EXPECT_GT(s.lambda, 10);
  // the first run ends in a local minimum; the larger populations find better ones
  EXPECT_GT(s.runs[0].best_f, 0.5);
  EXPECT_LT(s.best_f, s.runs[0].best_f);
}

TEST(Cmaes, BipopInterleavesSmallAndLargeRuns) {
  Options o = Basic(10, 2);
  o.restarts = RestartStrategy::kBipop;
  o.max_restarts = 6;
  o.max_evaluations = 300000;
  const Trace t = RunTrace(o, Rastrigin);
  const Summary& s = t.summary;
  SCOPED_TRACE(s.FullReport());
  ASSERT_GE(s.restarts, 3);
  bool small = false, large = false;
  int last_large = 10;
  for (size_t r = 1; r < s.runs.size(); ++r) {
    const RunRecord& run = s.runs[r];
    if (run.small_regime) {
      small = true;
      EXPECT_GE(run.lambda, 2);
      EXPECT_LE(run.lambda, last_large);
      EXPECT_LE(run.sigma0, 2.0);
      EXPECT_GE(run.sigma0, 2.0 / 100);
    } else {
      large = true;
      EXPECT_EQ(run.lambda, 2 * last_large);
      last_large = run.lambda;
      EXPECT_EQ(run.sigma0, 2.0);
    }
  }
  EXPECT_TRUE(small);
  EXPECT_TRUE(large);
}

// ---------------------------------------------------------------------------
// bounds at the API level

TEST(Cmaes, AskedPhenotypesStayInTheBox) {
  Options o = Basic(5, 6);
  o.x0 = Eigen::VectorXd::Constant(5, 0.5);
  o.sigma0 = 3;  // far wider than the box
  o.lower = Eigen::VectorXd::Constant(5, 0.0);
  o.upper = Eigen::VectorXd::Constant(5, 1.0);
  o.max_generations = 50;
  Cmaes es(o);
  std::vector<double> values;
  while (!es.Done()) {
    const Eigen::MatrixXd& x = es.Ask();
    ASSERT_GE(x.minCoeff(), 0.0);
    ASSERT_LE(x.maxCoeff(), 1.0);
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = Rastrigin(x.col(k));
    es.Tell(values);
  }
  const Summary s = es.GetSummary();
  EXPECT_GE(s.mean.minCoeff(), 0.0);
  EXPECT_LE(s.mean.maxCoeff(), 1.0);
  EXPECT_DOUBLE_EQ(Rastrigin(s.best_x), s.best_f);
}

}  // namespace
}  // namespace ksobi::optimize
