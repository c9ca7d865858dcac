#pragma once
/// The walk optimization's objective: a vector of walk parameters (named keys of a seed
/// parameter set, each with bounds and an optimizer unit) decoded into a behavior::WalkParams
/// and scored by the mean fitness of K seeded trials of a go-to-target course
/// (behavior::RunWalkCourse). Immutable and shared; each worker owns a world. An
/// eval::RunProblem, so eval::OptimizationRun optimizes it (checkpoint, resume) and keeps the
/// best set as RUN_DIR/best.json (a walk parameter file) with its record in best_record.json.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_course.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/eval/backend.h"
#include "ksobi/eval/run_problem.h"
#include "ksobi/learn/param_space.h"

namespace ksobi::learn {

/// One searched walk parameter (learn/param_space.h).
using WalkParamRange = ParamRange;
/// The parameters a walk optimization searches by default (timing, posture, sway, step
/// sizes, swing, feedback gains), with bounds inside what WalkParams::Validate accepts.
std::vector<WalkParamRange> DefaultWalkSpace();
/// The default ranges of `keys` (all of them if empty); InputError naming an unknown key.
std::vector<WalkParamRange> WalkSpace(const std::vector<std::string>& keys);

struct WalkObjectiveConfig {
  std::string course = "gototarget";  ///< behavior::CourseByName
  behavior::CourseConfig course_config;
  int trials = 2;                 ///< course trials per candidate (mean fitness)
  std::vector<std::string> keys;  ///< the searched parameters; empty: DefaultWalkSpace()
  std::string Validate() const;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("course", s.course);
    v("course_config", s.course_config);
    v("trials", s.trials);
    v("keys", s.keys);
  }
};

class WalkObjective final : public eval::RunProblem {
 public:
  /// `seed_json`: the seed set's file content (its per-type overrides are kept in what is
  /// saved); `type`: the robot type the run walks.
  WalkObjective(nlohmann::json seed_json, int type, const std::string& source,
                WalkObjectiveConfig config);

  int size() const { return static_cast<int>(space_.size()); }
  const std::vector<WalkParamRange>& space() const { return space_; }
  const behavior::WalkParams& seed() const { return seed_; }
  const behavior::WalkCourse& course() const { return course_; }
  const WalkObjectiveConfig& config() const { return config_; }

  std::vector<double> Initial() const override;  ///< the seed's values, inside the bounds
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  std::vector<double> Units() const override;
  /// DIR/best.json (SaveSet) and DIR/best_record.json (the BestCandidate).
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const eval::BestCandidate& b) const override;
  bool LoadBest(const std::string& dir, eval::BestCandidate* b) const override;

  /// x -> a parameter set; false with `*error` on a wrong size, a NaN or a set Validate refuses.
  bool Decode(const std::vector<double>& x, behavior::WalkParams* out, std::string* error) const;
  /// A decoded set as a parameter file: the robot type's resolved set, the seed's overrides of
  /// the other types kept, `about` (the run's record of it) under "about".
  void SaveSet(const behavior::WalkParams& p, const nlohmann::json& about,
               const std::string& path) const;
  /// Workers: kOk with the mean course fitness; kFailed if x does not decode; kRetry on a
  /// world fault. Worlds of one robot from `make_world`.
  eval::WorkerFactory Factory(sim::WorldFactory make_world) const;
  /// Workers that score each candidate in every world of `make_worlds` (the same trials in
  /// each; the fitness their mean): a set that walks on rcssserver3d and the embedded world.
  eval::WorkerFactory Factory(std::vector<sim::WorldFactory> make_worlds) const;

 private:
  nlohmann::json seed_json_;
  int type_;
  behavior::WalkParams seed_;
  behavior::WalkCourse course_;
  std::vector<WalkParamRange> space_;
  WalkObjectiveConfig config_;
};

}  // namespace ksobi::learn
