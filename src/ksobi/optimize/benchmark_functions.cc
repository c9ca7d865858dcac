#include "ksobi/optimize/benchmark_functions.h"

#include <cmath>
#include <numbers>

namespace ksobi::optimize {

double Sphere(const Vector& x) { return x.squaredNorm(); }

double Ellipsoid(const Vector& x) {
  const Eigen::Index n = x.size();
  if (n == 1) return x[0] * x[0];
  double f = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    f += std::pow(10.0, 6.0 * static_cast<double>(i) / static_cast<double>(n - 1)) * x[i] * x[i];
  }
  return f;
}

double Rosenbrock(const Vector& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i] * x[i] - x[i + 1], b = x[i] - 1.0;
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double Cigar(const Vector& x) { return x[0] * x[0] + 1e6 * x.tail(x.size() - 1).squaredNorm(); }

double Discus(const Vector& x) { return 1e6 * x[0] * x[0] + x.tail(x.size() - 1).squaredNorm(); }

double Rastrigin(const Vector& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    f += x[i] * x[i] - 10.0 * std::cos(2.0 * std::numbers::pi * x[i]);
  }
  return f;
}

const std::vector<BenchmarkFunction>& BenchmarkFunctions() {
  static const std::vector<BenchmarkFunction> kFunctions = {
      {"sphere", Sphere}, {"ellipsoid", Ellipsoid}, {"rosenbrock", Rosenbrock},
      {"cigar", Cigar},   {"discus", Discus},       {"rastrigin", Rastrigin},
  };
  return kFunctions;
}

const BenchmarkFunction* FindBenchmarkFunction(std::string_view name) {
  for (const auto& f : BenchmarkFunctions()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

}  // namespace ksobi::optimize
