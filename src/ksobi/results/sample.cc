#include "ksobi/results/sample.h"

#include <cmath>

namespace ksobi::results {

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double SampleSd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double StandardError(const std::vector<double>& v) {
  return v.empty() ? 0.0 : SampleSd(v) / std::sqrt(static_cast<double>(v.size()));
}

}  // namespace ksobi::results
