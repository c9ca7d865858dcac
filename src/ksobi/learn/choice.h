#pragma once
/// The kick a finished optimization recommends: its best candidate (DIR/best.json), its final
/// CMA-ES mean, and any other options (the run's start) are evaluated again on fresh trials
/// (eval::ChooseByValidation); the choice is saved as DIR/chosen.json, the figures as
/// DIR/validation.json. Used by `ksobi optimize --validate` and by every demo optimization.

#include <optional>
#include <string>
#include <vector>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/validation.h"
#include "ksobi/learn/kick_objective.h"
#include "ksobi/learn/run.h"

namespace ksobi::learn {

/// The skill the final mean of `summary` decodes to, with its start pose, marked as a final
/// mean (eval::MarkAsFinalMean) and run with the run's executor; none if it does not decode.
std::optional<skill::Skill> FinalMeanSkill(const KickObjective& objective,
                                           const eval::RunSummary& summary, uint64_t run_seed);

/// The best candidate (DIR/best.json, if the run has one) and the final mean (if it decodes).
std::vector<eval::ValidationOption> FinishedRunOptions(const std::string& dir,
                                                       const KickObjective& objective,
                                                       const eval::RunSummary& summary,
                                                       uint64_t run_seed);

struct ChoiceConfig {
  int trials = 40;              ///< validation trials per option
  uint64_t seed = 0;            ///< their seeds: task::TrialSeed(seed, i)
  int threads = 1;              ///< worker threads (one per server on servers)
  double max_fall_rate = 0.05;  ///< options that fall more are chosen only if all do
};

struct Choice {
  eval::ValidationChoice validation;
  std::string label;   ///< the chosen option's ("best", "mean", "start")
  skill::Skill skill;  ///< the chosen skill, metadata "chosen_from" = label
  std::string json;    ///< DIR/validation.json's text
};

/// Validates `options` on `worlds` with the objective's task and fitness, saves the choice
/// (DIR/chosen.json, DIR/validation.json) and logs a line per option. No options: none.
std::optional<Choice> ChooseAndSave(const std::string& dir, const sim::WorldFactory& worlds,
                                    const KickObjective& objective,
                                    const std::vector<eval::ValidationOption>& options,
                                    const ChoiceConfig& config, const RunControl& control);

}  // namespace ksobi::learn
