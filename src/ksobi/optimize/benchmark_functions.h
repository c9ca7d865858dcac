#pragma once
/// Classic test functions of docs/cmaes-reference.md 3.1 (all minimized, f* = 0).

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace ksobi::optimize {

using Vector = Eigen::Ref<const Eigen::VectorXd>;

/// sum x_i^2.
double Sphere(const Vector& x);
/// Axis-parallel ellipsoid with condition 1e6: sum 10^(6 i / (n - 1)) x_i^2, i = 0 .. n-1.
double Ellipsoid(const Vector& x);
/// sum_{i < n-1} 100 (x_i^2 - x_{i+1})^2 + (x_i - 1)^2; minimum at (1, ..., 1).
double Rosenbrock(const Vector& x);
/// One long axis: x_0^2 + 1e6 sum_{i > 0} x_i^2.
double Cigar(const Vector& x);
/// One short axis: 1e6 x_0^2 + sum_{i > 0} x_i^2.
double Discus(const Vector& x);
/// Multimodal: 10 n + sum (x_i^2 - 10 cos(2 pi x_i)).
double Rastrigin(const Vector& x);

/// A named test function.
struct BenchmarkFunction {
  const char* name;
  double (*f)(const Vector& x);
};

/// sphere, ellipsoid, rosenbrock, cigar, discus, rastrigin.
const std::vector<BenchmarkFunction>& BenchmarkFunctions();
/// nullptr if unknown.
const BenchmarkFunction* FindBenchmarkFunction(std::string_view name);

}  // namespace ksobi::optimize
