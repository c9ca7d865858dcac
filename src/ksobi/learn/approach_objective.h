#pragma once
/// The approach optimization's objective (issue 20): a vector of approach parameters (named
/// keys of behavior::ApproachParams, dotted into its parts: "plant.swing_s", each with bounds
/// and an optimizer unit) decoded into a parameter set and scored by the mean ApproachFitness
/// of K seeded trials of the fixed-box experiment (start points uniform in a square around
/// the ideal start) or of the approach from anywhere. An eval::RunProblem, so
/// eval::OptimizationRun optimizes it (checkpoints, resume) and keeps the best set as
/// RUN_DIR/best.json (an approach parameter file) with its record in best_record.json.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/approach/approach_eval.h"
#include "ksobi/eval/backend.h"
#include "ksobi/eval/run_problem.h"
#include "ksobi/learn/param_space.h"

namespace ksobi::learn {

/// One searched approach parameter (learn/param_space.h).
using ApproachParamRange = ParamRange;
/// The parameters searched by default for a stabilization mode (the plant's place and timing,
/// the ideal start; the keyframe's offsets, or the CoM goal and the stabilizer's gains), with
/// bounds inside what ApproachParams::Validate accepts.
std::vector<ApproachParamRange> DefaultApproachSpace(behavior::StabilizeMode mode);
/// Every parameter a run may search, with its default bounds.
std::vector<ApproachParamRange> AllApproachParams();
/// The ranges of `keys` (the mode's default if empty); InputError naming an unknown key.
std::vector<ApproachParamRange> ApproachSpace(const std::vector<std::string>& keys,
                                              behavior::StabilizeMode mode);

struct ApproachObjectiveConfig {
  std::string experiment = "box";   ///< box | anywhere
  behavior::ApproachRunConfig run;  ///< its box, distances, min_fraction (trials unused)
  int trials = 20;                  ///< trials per candidate (mean fitness)
  std::vector<std::string> keys;    ///< the searched parameters; empty: the mode's default
  /// m, the kick's fixed-spot distance the fitness and min_fraction measure against (the run
  /// measures it once and records it)
  double reference_distance_m = 0;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("experiment", s.experiment);
    v("box_m", s.run.box_m);
    v("yaw_deg", s.run.yaw_deg);
    v("min_fraction", s.run.min_fraction);
    v("min_distance_m", s.run.min_distance_m);
    v("max_distance_m", s.run.max_distance_m);
    v("both_feet", s.run.both_feet);
    v("trials", s.trials);
    v("keys", s.keys);
    v("reference_distance_m", s.reference_distance_m);
  }
  std::string Validate() const;
};

class ApproachObjective final : public eval::RunProblem {
 public:
  /// `seed`: the starting parameter set (its mode chooses the default space); `kick`, `walk`:
  /// what it approaches with (kept by copy).
  ApproachObjective(behavior::ApproachParams seed, skill::Skill kick, behavior::WalkParams walk,
                    ApproachObjectiveConfig config);
  int size() const { return static_cast<int>(space_.size()); }
  const std::vector<ApproachParamRange>& space() const { return space_; }
  const behavior::ApproachParams& seed() const { return seed_; }
  const ApproachObjectiveConfig& config() const { return config_; }
  std::vector<double> Initial() const override;
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  std::vector<double> Units() const override;
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const eval::BestCandidate& b) const override;
  bool LoadBest(const std::string& dir, eval::BestCandidate* b) const override;
  /// x -> a parameter set; false with `*error` on a wrong size, a NaN or a set Validate refuses.
  bool Decode(const std::vector<double>& x, behavior::ApproachParams* out,
              std::string* error) const;
  /// A set as a parameter file with `about` (the run's record) under "about".
  static void SaveSet(const behavior::ApproachParams& p, const nlohmann::json& about,
                      const std::string& path);
  /// Workers, each with a world from `make_world` and the kick's geometry measured there:
  /// kOk with the mean fitness of trials TrialSeed(seed, 0..K-1); kFailed if x does not
  /// decode; kRetry on a world fault.
  eval::WorkerFactory Factory(sim::WorldFactory make_world) const;

 private:
  behavior::ApproachParams seed_;
  skill::Skill kick_;
  behavior::WalkParams walk_;
  std::vector<ApproachParamRange> space_;
  ApproachObjectiveConfig config_;
};

}  // namespace ksobi::learn
