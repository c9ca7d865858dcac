#pragma once
/// Scoring a candidate kick: the mean fitness over K seeded trials, optionally on several
/// threads (each with its own world from one shared model).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/sim/simulator.h"
#include "ksobi/task/fitness.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::task {

/// Makes a fresh world (one per worker thread).
using WorldFactory = sim::WorldFactory;

struct TrialOutcome {
  uint64_t seed = 0;
  double fitness = 0;
  KickResult result;
};

/// Means over the trials of one evaluation.
struct Evaluation {
  double fitness = 0;  ///< mean fitness
  int trials = 0;
  int failures = 0;  ///< trials with a failure
  Failure first_failure = Failure::kNone;
  double ball_x = 0, ball_y = 0;  ///< mean final ball position
  double distance = 0;            ///< mean final ball x minus the spot's x (KickTaskConfig::ball_x)
  double air_distance = 0, angle_offset_deg = 0, max_height = 0;
  uint64_t seed = 0;
  std::vector<TrialOutcome> per_trial;
};

/// Aggregates trial outcomes (in trial order) into an Evaluation.
Evaluation Aggregate(std::vector<TrialOutcome> trials, uint64_t seed);

/// Runs trials 0..K-1 of `s` (trial i seeded with TrialSeed(seed, i)) on `threads` workers.
/// Results do not depend on the number of threads. Trajectories are kept only if asked.
Evaluation EvaluateSkill(const WorldFactory& make_world, const KickTask& task,
                         const FitnessConfig& fitness, const skill::Skill& s,
                         const StartPose& start, int trials, uint64_t seed, int threads = 1,
                         bool keep_trajectories = false);

}  // namespace ksobi::task
