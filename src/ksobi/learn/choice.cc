#include "ksobi/learn/choice.h"

#include <cstdio>
#include <filesystem>

#include "ksobi/common/file_io.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {

std::optional<skill::Skill> FinalMeanSkill(const KickObjective& objective,
                                           const eval::RunSummary& summary, uint64_t run_seed) {
  skill::Skill ms;
  task::StartPose mp;
  std::string error;
  if (!objective.Decode(summary.mean_x, &ms, &mp, &error)) return std::nullopt;
  skill::SetStartPose(&ms, mp.dx, mp.dy, mp.yaw);
  if (objective.config().task.slot_executor) ms.metadata[skill::kMetaExecutor] = "slot";
  eval::MarkAsFinalMean(objective.config().fitness.name, summary.generations, run_seed, &ms);
  return ms;
}

std::vector<eval::ValidationOption> FinishedRunOptions(const std::string& dir,
                                                       const KickObjective& objective,
                                                       const eval::RunSummary& summary,
                                                       uint64_t run_seed) {
  std::vector<eval::ValidationOption> options;
  if (std::filesystem::exists(dir + "/best.json"))
    options.push_back({"best", skill::LoadSkill(dir + "/best.json")});
  if (auto mean = FinalMeanSkill(objective, summary, run_seed))
    options.push_back({"mean", std::move(*mean)});
  return options;
}

std::optional<Choice> ChooseAndSave(const std::string& dir, const sim::WorldFactory& worlds,
                                    const KickObjective& objective,
                                    const std::vector<eval::ValidationOption>& options,
                                    const ChoiceConfig& config, const RunControl& control) {
  if (options.empty()) return std::nullopt;
  task::KickTaskConfig tc = objective.config().task;
  task::AdaptTaskToFitness(objective.config().fitness, &tc);
  Choice c;
  c.validation =
      eval::ChooseByValidation(worlds, task::KickTask(tc), objective.config().fitness, options,
                               config.trials, config.seed, config.threads, config.max_fall_rate);
  for (const auto& v : c.validation.results) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "validation of the %s over %d trials: fitness %.3f, fall rate %.1f %%",
                  v.label.c_str(), v.trials, v.fitness, 100 * v.fall_rate);
    control.Log(line);
  }
  c.label = options[c.validation.chosen].label;
  c.skill = options[c.validation.chosen].skill;
  c.skill.metadata["chosen_from"] = c.label;
  c.json = c.validation.ToJson(config.max_fall_rate, config.seed);
  skill::SaveSkills(dir + "/chosen.json", {c.skill});
  WriteFileAtomic(dir + "/validation.json", c.json);
  control.Log("chosen: the " + c.label + ", " + dir + "/chosen.json");
  return c;
}

}  // namespace ksobi::learn
