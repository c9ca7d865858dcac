#include "ksobi/optimize/bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ksobi/common/rng.h"
#include "ksobi/optimize/cmaes.h"

namespace ksobi::optimize {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

BoxTransform MakeBox() {
  Eigen::VectorXd lo(4), hi(4);
  lo << -1, 0, -kInf, 2;
  hi << 1, 10, 5, kInf;
  return BoxTransform(lo, hi);
}

TEST(BoxTransform, IdentityWithoutBounds) {
  BoxTransform none;
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.ToPhenotype(0, 123.5), 123.5);
  BoxTransform open(Eigen::VectorXd::Constant(2, -kInf), Eigen::VectorXd::Constant(2, kInf));
  EXPECT_FALSE(open.active());
}

TEST(BoxTransform, AlwaysInsideTheBoxAndIdentityInTheInterior) {
  const BoxTransform box = MakeBox();
  ASSERT_TRUE(box.active());
  Rng rng(3);
  for (int t = 0; t < 200000; ++t) {
    const int i = t % 4;
    const double x = rng.Uniform(-1e3, 1e3) * (t % 3 == 0 ? 1e-3 : 1.0);
    const double y = box.ToPhenotype(i, x);
    ASSERT_GE(y, box.lower()[i]) << i << " " << x;
    ASSERT_LE(y, box.upper()[i]) << i << " " << x;
  }
  // interior points of [-1, 1]: margins are 0.1 on both sides
  EXPECT_EQ(box.ToPhenotype(0, 0.3), 0.3);
  EXPECT_EQ(box.ToPhenotype(0, -0.9), -0.9);
  EXPECT_EQ(box.ToPhenotype(1, 5.0), 5.0);
  EXPECT_EQ(box.ToPhenotype(2, -1e6), -1e6);  // open below
  EXPECT_EQ(box.ToPhenotype(3, 1e6), 1e6);    // open above
  // the bound itself is reached at lb - al / ub + au, with zero slope
  EXPECT_EQ(box.ToPhenotype(0, 1.1), 1.0);
  EXPECT_EQ(box.ToPhenotype(0, -1.1), -1.0);
}

TEST(BoxTransform, ContinuousAndPeriodic) {
  const BoxTransform box = MakeBox();
  for (int i = 0; i < 4; ++i) {
    double prev = box.ToPhenotype(i, -30.0);
    for (double x = -30.0 + 1e-4; x < 30.0; x += 1e-4) {
      const double y = box.ToPhenotype(i, x);
      // slope of the map is at most 1
      ASSERT_LE(std::abs(y - prev), 1e-4 * (1 + 1e-9)) << "i=" << i << " x=" << x;
      prev = y;
    }
  }
  // [-1, 1] with margins 0.1: period 2 * (2 + 0.2) = 4.4
  EXPECT_NEAR(box.ToPhenotype(0, 0.5 + 4.4), 0.5, 1e-12);
  EXPECT_NEAR(box.ToPhenotype(0, 0.5 - 3 * 4.4), 0.5, 1e-12);
  // mirrored beyond ub + au
  EXPECT_NEAR(box.ToPhenotype(0, 1.1 + 0.5), box.ToPhenotype(0, 1.1 - 0.5), 1e-12);
}

TEST(BoxTransform, InverseOnTheBox) {
  const BoxTransform box = MakeBox();
  Rng rng(5);
  for (int t = 0; t < 10000; ++t) {
    const int i = t % 4;
    const double lo = std::isfinite(box.lower()[i]) ? box.lower()[i] : -50;
    const double hi = std::isfinite(box.upper()[i]) ? box.upper()[i] : 50;
    const double y = rng.Uniform(lo, hi);
    EXPECT_NEAR(box.ToPhenotype(i, box.ToGenotype(i, y)), y, 1e-12 * (1 + std::abs(y)));
  }
  EXPECT_EQ(box.ToPhenotype(0, box.ToGenotype(0, 1.0)), 1.0);
  EXPECT_EQ(box.ToPhenotype(1, box.ToGenotype(1, 0.0)), 0.0);
}

// reference 3.7 / 5 item 12: f = sum (x_i - c_i)^2 on [-1, 1]^10 with c outside the box, so
// the optimum is a corner of the box (here mixed: +1 and -1 coordinates), f* = n
TEST(BoxTransform, CmaesReachesAnOptimumOnACorner) {
  const int n = 10;
  Eigen::VectorXd c(n), corner(n);
  for (int i = 0; i < n; ++i) {
    c[i] = i % 3 == 0 ? -2.0 : 2.0;
    corner[i] = i % 3 == 0 ? -1.0 : 1.0;
  }
  const double f_star = n;
  for (uint64_t seed : {1, 2, 3}) {
    Options o;
    o.n = n;
    o.x0 = Eigen::VectorXd::Zero(n);
    o.sigma0 = 0.5;
    o.seed = seed;
    o.lower = Eigen::VectorXd::Constant(n, -1.0);
    o.upper = Eigen::VectorXd::Constant(n, 1.0);
    o.max_evaluations = 20000;
    o.check_invariants = true;
    Cmaes es(o);
    int64_t evals = 0, hit = -1, outside = 0;
    std::vector<double> values;
    while (!es.Done()) {
      const Eigen::MatrixXd& x = es.Ask();
      values.resize(x.cols());
      for (Eigen::Index k = 0; k < x.cols(); ++k) {
        ++evals;
        outside += (x.col(k).array() < -1.0).any() || (x.col(k).array() > 1.0).any();
        values[k] = (x.col(k) - c).squaredNorm();
        if (hit < 0 && values[k] - f_star < 1e-8) hit = evals;
      }
      es.Tell(values);
    }
    const Summary s = es.GetSummary();
    SCOPED_TRACE(s.BriefReport());
    EXPECT_EQ(outside, 0);
    ASSERT_GT(hit, 0);
    EXPECT_LE(hit, 2000);               // pycma BoundTransform: 1458-1677
    EXPECT_TRUE(IsRunLocal(s.reason));  // converged (tolfun/tolx), not the budget
    EXPECT_LT((s.best_x - corner).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(s.best_f - f_star, 1e-11);
    // the reported mean is a phenotype too
    EXPECT_LE(s.mean.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(BoxTransform, OptionsRejectBadBoxes) {
  Options o;
  o.n = 2;
  o.lower = Eigen::Vector2d(0, 0);
  o.upper = Eigen::Vector2d(1, 0);
  EXPECT_NE(o.Validate().find("lower < upper"), std::string::npos);
  o.upper = Eigen::Vector2d(1, 1);
  o.x0 = Eigen::Vector2d(0.5, 2);
  EXPECT_NE(o.Validate().find("x0"), std::string::npos);
  o.x0 = Eigen::Vector2d(0.5, 1);
  EXPECT_EQ(o.Validate(), "");
  o.lower.resize(0);
  EXPECT_NE(o.Validate().find("both"), std::string::npos);
}

}  // namespace
}  // namespace ksobi::optimize
