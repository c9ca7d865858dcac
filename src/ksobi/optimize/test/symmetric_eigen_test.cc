// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's eigensolver
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "ksobi/optimize/symmetric_eigen.h"

#include <gtest/gtest.h>

#include "ksobi/common/rng.h"

namespace ksobi::optimize {
namespace {

Eigen::MatrixXd RandomSpd(int n, uint64_t seed, double condition) {
  Rng rng(seed);
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) a(i, j) = rng.Normal();
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(condition, n > 1 ? i / (n - 1.0) : 0.0);
  return q * d.asDiagonal() * q.transpose();
}

void ExpectDecomposes(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  SymmetricEigen e(n);
  ASSERT_TRUE(e.Compute(a));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ref(a);
  const double scale = a.cwiseAbs().maxCoeff();
  EXPECT_LT((e.eigenvalues() - ref.eigenvalues()).cwiseAbs().maxCoeff(), 1e-13 * n * scale);
  for (int i = 1; i < n; ++i) EXPECT_LE(e.eigenvalues()[i - 1], e.eigenvalues()[i]);
  const Eigen::MatrixXd& v = e.eigenvectors();
  EXPECT_LT((v.transpose() * v - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-13 * n);
  EXPECT_LT((a * v - v * e.eigenvalues().asDiagonal()).cwiseAbs().maxCoeff(), 1e-13 * n * scale);
  // eigenvalues only
  ASSERT_TRUE(e.Compute(a, false));
  EXPECT_LT((e.eigenvalues() - ref.eigenvalues()).cwiseAbs().maxCoeff(), 1e-13 * n * scale);
}

TEST(SymmetricEigen, MatchesSelfAdjointEigenSolver) {
  for (int n : {1, 2, 3, 10, 47, 48, 62, 100}) {
    SCOPED_TRACE("n=" + std::to_string(n));
    ExpectDecomposes(RandomSpd(n, n, 1e6));
    ExpectDecomposes(RandomSpd(n, n + 1, 1.0) * 3.0);   // repeated eigenvalue
    ExpectDecomposes(Eigen::MatrixXd::Identity(n, n));  // already tridiagonal
    Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1e-3, 1e3);
    ExpectDecomposes(d.asDiagonal());
  }
}

TEST(SymmetricEigen, ReadsTheLowerTriangleOnly) {
  Eigen::MatrixXd a = RandomSpd(8, 3, 100);
  Eigen::MatrixXd garbage = a;
  garbage.triangularView<Eigen::StrictlyUpper>().setConstant(1e9);
  SymmetricEigen e1(8), e2(8);
  ASSERT_TRUE(e1.Compute(a));
  ASSERT_TRUE(e2.Compute(garbage));
  EXPECT_TRUE(e1.eigenvalues() == e2.eigenvalues());
  EXPECT_TRUE(e1.eigenvectors() == e2.eigenvectors());
}

}  // namespace
}  // namespace ksobi::optimize
