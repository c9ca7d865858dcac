#pragma once
/// The kick optimization's objective: a parameter vector is decoded into a skill and start
/// pose (reduce::Parametrization), run for K seeded trials of the kick task, and scored by
/// the mean fitness. Immutable and shared; each worker gets its own world.

#include <memory>

#include "ksobi/eval/backend.h"
#include "ksobi/eval/run_problem.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/task/evaluate.h"

namespace ksobi::learn {

struct KickObjectiveConfig {
  task::KickTaskConfig task;
  task::FitnessConfig fitness;
  int trials = 1;  ///< trials per candidate (mean fitness)
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("task", s.task);
    v("fitness", s.fitness);
    v("trials", s.trials);
  }
};

class KickObjective final : public eval::RunProblem {
 public:
  KickObjective(std::shared_ptr<const reduce::Parametrization> params, KickObjectiveConfig config);
  /// Workers, each with its own world from `make_world` (embedded or network:
  /// sim::MakeWorldFactory). Evaluate(x, seed): kOk with the mean fitness; kFailed if x does
  /// not decode (NaN) or every trial failed (penalty = mean seconds before the failure, so
  /// later falls rank higher); kRetry if a trial hit a world fault.
  eval::WorkerFactory Factory(task::WorldFactory make_world) const;
  /// The skill and start pose a vector decodes to (for saving the best).
  bool Decode(const std::vector<double>& x, skill::Skill* s, task::StartPose* start,
              std::string* error) const;
  const KickObjectiveConfig& config() const { return config_; }
  const reduce::Parametrization& parametrization() const { return *params_; }

  // RunProblem: the parametrization's vector; the best candidate is RUN_DIR/best.json, a
  // skill whose metadata reproduce its fitness (ksobi evaluate best.json --seed S --trials K).
  std::vector<double> Initial() const override { return params_->initial(); }
  std::vector<double> Lower() const override { return params_->lower(); }
  std::vector<double> Upper() const override { return params_->upper(); }
  std::vector<double> Units() const override { return params_->units(); }
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const eval::BestCandidate& b) const override;
  bool LoadBest(const std::string& dir, eval::BestCandidate* b) const override;

 private:
  std::shared_ptr<const reduce::Parametrization> params_;
  KickObjectiveConfig config_;
};

}  // namespace ksobi::learn
