#pragma once
/// A success rate over trials with its 95 % confidence interval (Wilson's score interval,
/// which stays inside [0, 1] and is honest near 0 % and 100 %).

namespace ksobi::results {

struct Proportion {
  int successes = 0, trials = 0;
  double rate = 0;        ///< successes / trials (0 without trials)
  double lo = 0, hi = 1;  ///< the 95 % interval
};

/// Throws std::invalid_argument unless 0 <= successes <= trials.
Proportion WilsonInterval(int successes, int trials);

}  // namespace ksobi::results
