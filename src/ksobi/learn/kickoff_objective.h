#pragma once
/// The joint kickoff optimization (thesis section 5.5): the toucher's and the kicker's
/// reduced parameters (two reduce::Parametrizations, start poses included) plus the
/// kicker's start delay, concatenated into one vector, scored by the mean kickoff fitness
/// over K seeded trials. KickoffObjective is immutable and shared; its workers
/// (eval::Worker) each own a world, so the thread backend runs them. It is an
/// eval::RunProblem, so eval::OptimizationRun optimizes it (config.json, stats.csv,
/// checkpoint.json, resume) and keeps the best pair as best_toucher.json / best_kicker.json.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/eval/backend.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/task/kickoff_task.h"

namespace ksobi::learn {

using task::kMetaKickoffDelay;
using task::SkillKickoffDelay;

struct KickoffObjectiveConfig {
  task::KickoffTaskConfig task;
  task::KickoffFitnessConfig fitness;
  int trials = 1;          ///< trials per candidate (mean fitness)
  double delay0 = 0.0;     ///< s, the timing parameter's start value
  double delay_min = 0.0;  ///< s, its bounds
  double delay_max = 3.0;
  /// The toucher's optimizer units are multiplied by this: a step smaller than the
  /// kicker's, because a graze of a few centimetres turns into a miss at 0.3 deg.
  double toucher_step = 1.0;
  /// false: the toucher is not optimized (its parameters stay at their start values and
  /// are not part of x): the kicker and the delay are fitted to a given toucher.
  bool optimize_toucher = true;
  std::string Validate() const;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("task", s.task);
    v("fitness", s.fitness);
    v("trials", s.trials);
    v("delay0", s.delay0);
    v("delay_min", s.delay_min);
    v("delay_max", s.delay_max);
    v("toucher_step", s.toucher_step);
    v("optimize_toucher", s.optimize_toucher);
  }
};

/// A decoded candidate: both skills (start poses in their metadata too) and the delay.
struct KickoffCandidate {
  skill::Skill toucher, kicker;
  task::StartPose toucher_start, kicker_start;
  double kicker_delay = 0;
  /// The players view of this candidate (points into it: keep it alive).
  task::KickoffPlayers players() const;
};

class KickoffObjective final : public eval::RunProblem {
 public:
  KickoffObjective(std::shared_ptr<const reduce::Parametrization> toucher,
                   std::shared_ptr<const reduce::Parametrization> kicker,
                   KickoffObjectiveConfig config);

  /// toucher parameters (unless the toucher is fixed), then kicker parameters, then the delay.
  int size() const;
  int toucher_size() const;  ///< the toucher's share of x (0 when it is fixed)
  std::vector<double> Initial() const override;
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  /// The optimizer's unit of each parameter (deg, cm, 10 ms, and 0.1 s for the delay).
  std::vector<double> Units() const override;
  /// The best pair as DIR/best_toucher.json and DIR/best_kicker.json (the record in both).
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const eval::BestCandidate& b) const override;
  bool LoadBest(const std::string& dir, eval::BestCandidate* b) const override;
  /// x -> candidate; false with `*error` on a wrong size or a NaN.
  bool Decode(const std::vector<double>& x, KickoffCandidate* out, std::string* error) const;
  /// Workers: kOk with the mean fitness; kFailed when every trial failed (penalty = mean
  /// seconds simulated before the failure) or x does not decode; kRetry on a world fault.
  /// Workers on worlds from `make_world` (embedded, or rcssserver3d connections, one per
  /// worker: sim::MakeWorldFactory of task::KickoffScene(nullptr)); a world must hold exactly
  /// the two players (InputError otherwise).
  eval::WorkerFactory Factory(task::WorldFactory make_world) const;
  const KickoffObjectiveConfig& config() const { return config_; }

 private:
  /// toucher, kicker and delay entries in the order of x (the toucher's dropped when fixed)
  std::vector<double> Joined(const std::vector<double>& toucher, const std::vector<double>& kicker,
                             double delay) const;

  std::shared_ptr<const reduce::Parametrization> toucher_, kicker_;
  KickoffObjectiveConfig config_;
};

/// Writes a candidate as two skill files (start_pose metadata; the kicker with
/// kickoff_delay), each tagged by `tag` (eval::WriteBestMetadata for a scored candidate,
/// eval::MarkAsFinalMean for the final mean).
void SaveCandidate(const KickoffCandidate& c, const std::string& toucher_path,
                   const std::string& kicker_path, const std::function<void(skill::Skill*)>& tag);

}  // namespace ksobi::learn
