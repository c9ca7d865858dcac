#pragma once
/// Eigendecomposition of a symmetric matrix without heap allocation after construction:
/// Householder tridiagonalization A = Q T Q^T (Eigen's, in place), T = V L V^T by
/// SelfAdjointEigenSolver::computeFromTridiagonal (implicit symmetric QR), then the
/// reflectors of Q applied to V. (SelfAdjointEigenSolver::compute forms Q with a workspace
/// it allocates on every call, and Eigen's blocked Householder product allocates too.)

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace ksobi::optimize {

class SymmetricEigen {
 public:
  /// Preallocates for n x n matrices, n >= 1.
  explicit SymmetricEigen(int n = 1);
  /// Decomposes a (n x n; only its lower triangle is read); false if the solver failed.
  bool Compute(const Eigen::MatrixXd& a, bool with_vectors = true);
  /// Ascending eigenvalues of the last Compute.
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }
  /// Orthonormal eigenvectors (columns, same order) of the last Compute with vectors.
  const Eigen::MatrixXd& eigenvectors() const { return eigenvectors_; }

 private:
  Eigen::MatrixXd packed_;          // a / scale, then T and the reflectors, packed
  Eigen::VectorXd h_coeffs_;        // reflector coefficients tau_k
  Eigen::VectorXd diag_, subdiag_;  // T
  Eigen::VectorXd v_;               // tau_k times the tail of reflector k
  Eigen::RowVectorXd w_;            // v_k^T V
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver_;
  Eigen::VectorXd eigenvalues_;
  Eigen::MatrixXd eigenvectors_;
};

}  // namespace ksobi::optimize
