#pragma once
/// The joint kickoff optimization (thesis section 5.5): the toucher's and the kicker's
/// reduced parameters (two reduce::Parametrizations, start poses included) plus the
/// kicker's start delay, concatenated into one vector, scored by the mean kickoff fitness
/// over K seeded trials. KickoffObjective is immutable and shared; its workers
/// (eval::Worker) each own a world, so the thread backend runs them. KickoffRun is the
/// CMA-ES run over it, with the files of eval::OptimizationRun (config.json, stats.csv,
/// checkpoint.json) and the best pair as best_toucher.json / best_kicker.json.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/eval/backend.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/task/kickoff_task.h"

namespace ksobi::behavior {

/// Metadata key of the kicker's start delay after the kick-off (s) in a kicker skill file.
inline constexpr const char* kMetaKickoffDelay = "kickoff_delay";

/// The kicker's delay from its skill's metadata (0 if absent or malformed).
double SkillKickoffDelay(const skill::Skill& kicker);

struct KickoffObjectiveConfig {
  task::KickoffTaskConfig task;
  task::KickoffFitnessConfig fitness;
  int trials = 1;          ///< trials per candidate (mean fitness)
  double delay0 = 0.0;     ///< s, the timing parameter's start value
  double delay_min = 0.0;  ///< s, its bounds
  double delay_max = 3.0;
  std::string Validate() const;
};

/// A decoded candidate: both skills (start poses in their metadata too) and the delay.
struct KickoffCandidate {
  skill::Skill toucher, kicker;
  task::StartPose toucher_start, kicker_start;
  double kicker_delay = 0;
  /// The players view of this candidate (points into it: keep it alive).
  task::KickoffPlayers players() const;
};

class KickoffObjective {
 public:
  /// `model` must hold task::KickoffRobots(nullptr) (the two players, no opponents).
  KickoffObjective(std::shared_ptr<const sim::WorldModel> model,
                   std::shared_ptr<const reduce::Parametrization> toucher,
                   std::shared_ptr<const reduce::Parametrization> kicker,
                   KickoffObjectiveConfig config);

  /// toucher parameters, then kicker parameters, then the delay.
  int size() const;
  std::vector<double> initial() const;
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  /// The optimizer's unit of each parameter (deg, cm, 10 ms, and 0.1 s for the delay).
  std::vector<double> scale() const;
  /// x -> candidate; false with `*error` on a wrong size or a NaN.
  bool Decode(const std::vector<double>& x, KickoffCandidate* out, std::string* error) const;
  /// Workers: kOk with the mean fitness; kFailed when every trial failed (penalty = mean
  /// seconds simulated before the failure) or x does not decode; kRetry on a world fault.
  eval::WorkerFactory Factory() const;
  const KickoffObjectiveConfig& config() const { return config_; }
  const std::shared_ptr<const sim::WorldModel>& model() const { return model_; }

 private:
  std::shared_ptr<const sim::WorldModel> model_;
  std::shared_ptr<const reduce::Parametrization> toucher_, kicker_;
  KickoffObjectiveConfig config_;
};

/// One CMA-ES run of a kickoff objective in RUN_DIR; resumable from its checkpoint.
class KickoffRun {
 public:
  /// A new run (RUN_DIR created; must not hold a checkpoint); `resolved_config_json` is
  /// written to config.json. Throws InputError on a bad configuration.
  KickoffRun(const KickoffObjective& objective, eval::Backend& backend, eval::OptimizeConfig config,
             std::string run_dir, const std::string& resolved_config_json);
  /// Continues the run in RUN_DIR from checkpoint.json (drops later stats rows).
  static std::unique_ptr<KickoffRun> Resume(const KickoffObjective& objective,
                                            eval::Backend& backend, eval::OptimizeConfig config,
                                            std::string run_dir);
  ~KickoffRun();
  /// Runs until config.generations are done, CMA-ES terminates or `stop` is set.
  eval::RunSummary Run(const eval::ProgressFn& progress = {},
                       const std::atomic<bool>* stop = nullptr);

 private:
  struct NoFiles {};
  KickoffRun(const KickoffObjective& objective, eval::Backend& backend, eval::OptimizeConfig config,
             std::string run_dir, NoFiles);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a candidate as two skill files (start_pose metadata; the kicker with
/// kickoff_delay), tagged with `fitness` and `note` in their metadata.
void SaveCandidate(const KickoffCandidate& c, const std::string& toucher_path,
                   const std::string& kicker_path, double fitness, const std::string& note);

}  // namespace ksobi::behavior
