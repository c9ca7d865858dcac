#include "ksobi/results/proportion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ksobi::results {

Proportion WilsonInterval(int successes, int trials) {
  if (successes < 0 || trials < 0 || successes > trials)
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= trials");
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0) return p;
  constexpr double z = 1.959963984540054;
  const double n = trials, f = successes / n;
  p.rate = f;
  const double d = 1 + z * z / n;
  const double centre = (f + z * z / (2 * n)) / d;
  const double half = z * std::sqrt(f * (1 - f) / n + z * z / (4 * n * n)) / d;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

}  // namespace ksobi::results
