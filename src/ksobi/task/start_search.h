#pragma once
/// A grid search over the start pose of a kick (torso offset from the ball), before the
/// optimizer sees it. A sampled seed reproduces its teacher's motion only approximately: its
/// steps toward the ball may come out a few centimetres longer or shorter, so at the
/// teacher's start pose it runs into the ball or misses it. The start pose is part of the
/// optimized parameters anyway (thesis section 5.2); a coarse search over it gives CMA-ES a
/// seed that touches the ball at the right moment.

#include <string>
#include <vector>

#include "ksobi/task/evaluate.h"

namespace ksobi::task {

struct StartSearchConfig {
  double dx_from = -0.10, dx_to = 0.04, dx_step = 0.01;  ///< m, offsets added to the pose's dx
  std::vector<double> dy = {-0.02, 0.0, 0.02};           ///< m, offsets added to dy
  int trials = 6;                                        ///< noisy trials per grid point
  std::string Validate() const;
};

struct StartSearchPoint {
  StartPose pose;
  double fitness = 0;  ///< mean over the trials
  int failures = 0;
};

struct StartSearchResult {
  StartPose best;
  double best_fitness = 0;
  std::vector<StartSearchPoint> grid;  ///< every point, dx-major
  std::string ToJson() const;
};

/// Evaluates `s` at every grid point around `around` (every point on the same trial seeds,
/// TrialSeed(seed, i)) and returns the point of the highest mean fitness (ties: the first).
StartSearchResult SearchStartPose(const WorldFactory& make_world, const KickTask& task,
                                  const FitnessConfig& fitness, const skill::Skill& s,
                                  const StartPose& around, const StartSearchConfig& config,
                                  uint64_t seed, int threads);

}  // namespace ksobi::task
