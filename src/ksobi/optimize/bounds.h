#pragma once
/// Box bounds as a genotype -> phenotype transformation.
///
/// CMA-ES samples and learns on an unconstrained genotype; the caller only ever sees the
/// phenotype, which lies inside [lower, upper]. Per coordinate the map is
///   - the identity in the interior [lb + al, ub - au],
///   - a quadratic within a margin of each finite bound, lb + (x - (lb - al))^2 / (4 al) near
///     lb and ub - (x - (ub + au))^2 / (4 au) near ub (value and slope continuous; slope 0 at
///     the bound itself, reached at the genotype lb - al or ub + au),
///   - mirrored at lb - al and ub + au beyond that (periodic when both bounds are finite),
/// with margins al = min((ub - lb)/2, (1 + |lb|)/20), au = min((ub - lb)/2, (1 + |ub|)/20).
/// This is the linear-quadratic boundary transformation recommended by the reference
/// (section 3.7: resample-then-clip fails when the optimum is on a bound; the transform
/// reaches it, because every bound value has a whole neighbourhood of genotypes mapping
/// close to it). Infinite entries make that side unbounded.

#include <Eigen/Core>

namespace ksobi::optimize {

class BoxTransform {
 public:
  /// No bounds: the identity.
  BoxTransform() = default;
  /// lower, upper: size n, lower < upper per coordinate; +-inf allowed (that side open).
  BoxTransform(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

  /// False for the identity (no bounds, or all entries infinite).
  bool active() const { return active_; }
  int size() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Phenotype of coordinate i for genotype value x; always within [lower_i, upper_i].
  double ToPhenotype(int i, double x) const;
  /// A genotype value mapping to y (y clamped to the box first): the inverse on the
  /// principal branch [lb - al, ub + au].
  double ToGenotype(int i, double y) const;

  /// Column-wise map of genotypes (n x k) to phenotypes (n x k); no allocation.
  void ToPhenotype(const Eigen::Ref<const Eigen::MatrixXd>& genotypes,
                   Eigen::Ref<Eigen::MatrixXd> phenotypes) const;
  /// Inverse of a single phenotype vector (size n).
  Eigen::VectorXd ToGenotype(const Eigen::Ref<const Eigen::VectorXd>& phenotype) const;

 private:
  bool active_ = false;
  Eigen::VectorXd lower_, upper_;  // bounds (+-inf = open)
  Eigen::VectorXd al_, au_;        // margins of the quadratic pieces (0 where open)
};

}  // namespace ksobi::optimize
