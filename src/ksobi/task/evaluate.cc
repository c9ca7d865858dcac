#include "ksobi/task/evaluate.h"

#include <algorithm>

#include "ksobi/sim/trials.h"

namespace ksobi::task {

Evaluation Aggregate(std::vector<TrialOutcome> trials, uint64_t seed) {
  Evaluation e;
  e.seed = seed;
  e.trials = static_cast<int>(trials.size());
  for (const auto& t : trials) {
    e.fitness += t.fitness;
    e.ball_x += t.result.ball_final.x();
    e.distance += t.result.distance();
    e.ball_y += t.result.ball_final.y();
    e.air_distance += t.result.air_distance;
    e.angle_offset_deg += t.result.angle_offset_deg;
    e.max_height += t.result.max_height;
    if (t.result.failure != Failure::kNone) {
      if (e.failures == 0) e.first_failure = t.result.failure;
      ++e.failures;
    }
  }
  if (e.trials > 0) {
    const double n = e.trials;
    e.fitness /= n;
    e.ball_x /= n;
    e.distance /= n;
    e.ball_y /= n;
    e.air_distance /= n;
    e.angle_offset_deg /= n;
    e.max_height /= n;
  }
  e.per_trial = std::move(trials);
  return e;
}

Evaluation EvaluateSkill(const WorldFactory& make_world, const KickTask& task,
                         const FitnessConfig& fitness, const skill::Skill& s,
                         const StartPose& start, int trials, uint64_t seed, int threads,
                         bool keep_trajectories) {
  std::vector<TrialOutcome> out(std::max(0, trials));
  sim::RunTrials(make_world, trials, threads, [&](sim::Simulator& world, int i) {
    TrialOutcome& t = out[i];
    t.seed = TrialSeed(seed, i);
    t.result = task.RunTrial(world, s, start, t.seed, true);
    t.fitness = Fitness(fitness, t.result);
    if (!keep_trajectories) {
      t.result.trajectory.clear();
      t.result.trajectory.shrink_to_fit();
    }
  });
  return Aggregate(std::move(out), seed);
}

}  // namespace ksobi::task
