#pragma once
/// Summary figures of a sample (a run's trials, a batch's games): mean, sample standard
/// deviation and the standard error of the mean.

#include <vector>

namespace ksobi::results {

/// The mean (0 for an empty sample).
double Mean(const std::vector<double>& v);
/// The sample standard deviation (n - 1; 0 for fewer than two values).
double SampleSd(const std::vector<double>& v);
/// The standard error of the mean, SampleSd / sqrt(n) (0 for an empty sample).
double StandardError(const std::vector<double>& v);

}  // namespace ksobi::results
