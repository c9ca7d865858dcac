// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's tridiagonalization
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "ksobi/optimize/symmetric_eigen.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/check.h"

namespace ksobi::optimize {

namespace {
int CheckedSize(int n) {
  KSOBI_CHECK(n >= 1);
  return n;
}
}  // namespace

SymmetricEigen::SymmetricEigen(int n)
    : packed_(CheckedSize(n), n),
      h_coeffs_(std::max(n - 1, 0)),
      diag_(n),
      subdiag_(std::max(n - 1, 0)),
      v_(n),
      w_(n),
      solver_(n),
      eigenvalues_(n),
      eigenvectors_(n, n) {
  // a trivial decomposition so that the solver's status is initialized (Eigen leaves it
  // unset until the first compute, and copying the solver would read it)
  diag_.setOnes();
  subdiag_.setZero();
  solver_.computeFromTridiagonal(diag_, subdiag_, Eigen::EigenvaluesOnly);
  eigenvalues_.setOnes();
  eigenvectors_.setIdentity();
}

bool SymmetricEigen::Compute(const Eigen::MatrixXd& a, bool with_vectors) {
  const Eigen::Index n = packed_.rows();
  KSOBI_CHECK(a.rows() == n && a.cols() == n);
  if (n == 1) {
    eigenvalues_[0] = a(0, 0);
    eigenvectors_(0, 0) = 1;
    return std::isfinite(a(0, 0));
  }
  // scale into [-1, 1] against over- and underflow (as SelfAdjointEigenSolver::compute)
  double scale = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    scale = std::max(scale, a.col(j).tail(n - j).cwiseAbs().maxCoeff());
  }
  if (!(scale > 0)) scale = 1;
  packed_.noalias() = a / scale;

  // A = Q T Q^T with Q = H_0 ... H_{n-2}, H_k = I - tau_k v_k v_k^T acting on rows k+1..,
  // v_k = (1, packed_(k+2.., k)); T on the diagonal and subdiagonal of packed_
  Eigen::internal::tridiagonalization_inplace(packed_, h_coeffs_);
  diag_ = packed_.diagonal();
  subdiag_ = packed_.diagonal<-1>();
  solver_.computeFromTridiagonal(
      diag_, subdiag_, with_vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (solver_.info() != Eigen::Success) return false;
  eigenvalues_ = solver_.eigenvalues() * scale;
  if (!with_vectors) return true;

  // eigenvectors of A: Q V, the reflectors applied last first
  eigenvectors_ = solver_.eigenvectors();
  for (Eigen::Index k = n - 2; k >= 0; --k) {
    const double tau = h_coeffs_[k];
    if (tau == 0) continue;
    const Eigen::Index r0 = k + 1, tail = n - r0 - 1;
    auto head_row = eigenvectors_.row(r0);
    auto rest = eigenvectors_.bottomRows(tail);
    auto v_tail = packed_.col(k).tail(tail);
    w_ = head_row;
    w_.noalias() += v_tail.transpose() * rest;
    head_row -= tau * w_;
    v_.head(tail) = tau * v_tail;
    rest.noalias() -= v_.head(tail) * w_;
  }
  return true;
}

}  // namespace ksobi::optimize
