#pragma once
/// Choosing the kick an optimization recommends. Under noisy fitness the best single
/// evaluation of a run is often a lucky one; the final CMA-ES mean is the recommendation
/// under noise. Both (or any options) are evaluated again on fresh validation trials, and the
/// option with the highest validated fitness among those that fell in at most
/// `max_fall_rate` of them is chosen; if none is that safe, the one that fell least (ties:
/// the higher fitness). A kick that falls often is of no use in a game, however far it goes.

#include <string>
#include <vector>

#include "ksobi/skill/skill.h"
#include "ksobi/task/evaluate.h"

namespace ksobi::eval {

struct ValidationOption {
  std::string label;   ///< e.g. "best", "mean"
  skill::Skill skill;  ///< with its start pose in the metadata
};

struct ValidatedOption {
  std::string label;
  double fitness = 0;    ///< mean fitness over the validation trials
  double fall_rate = 0;  ///< trials that fell / trials
  double failure_rate = 0;
  int trials = 0;
};

struct ValidationChoice {
  int chosen = -1;    ///< index into the options, -1 if there were none
  bool safe = false;  ///< the chosen option fell in at most max_fall_rate of the trials
  std::vector<ValidatedOption> results;  ///< one per option, in order
  /// {"options": [...], "chosen": label, "max_fall_rate": r, "trials": n, "seed": s}
  std::string ToJson(double max_fall_rate, uint64_t seed) const;
};

/// The choice among options already validated (in order), by the rule above.
ValidationChoice ChooseValidated(std::vector<ValidatedOption> results, double max_fall_rate);

/// Evaluates every option on the same `trials` seeded trials (task::TrialSeed(seed, i)) and
/// chooses as described above. Ties keep the earlier option.
ValidationChoice ChooseByValidation(const task::WorldFactory& make_world,
                                    const task::KickTask& task, const task::FitnessConfig& fitness,
                                    const std::vector<ValidationOption>& options, int trials,
                                    uint64_t seed, int threads, double max_fall_rate);

}  // namespace ksobi::eval
