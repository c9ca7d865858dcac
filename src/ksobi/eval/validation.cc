#include "ksobi/eval/validation.h"

#include <nlohmann/json.hpp>

namespace ksobi::eval {

ValidationChoice ChooseValidated(std::vector<ValidatedOption> results, double max_fall_rate) {
  ValidationChoice c;
  double best = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    const ValidatedOption& v = results[i];
    const bool safe = v.trials > 0 && v.fall_rate <= max_fall_rate;
    // safe options by fitness; if none is safe, the one that fell least (then by fitness)
    const bool better = c.chosen < 0 || (safe && !c.safe) || (safe && c.safe && v.fitness > best) ||
                        (!safe && !c.safe &&
                         (v.fall_rate < results[c.chosen].fall_rate ||
                          (v.fall_rate == results[c.chosen].fall_rate && v.fitness > best)));
    if (better) {
      c.chosen = static_cast<int>(i);
      c.safe = safe;
      best = v.fitness;
    }
  }
  c.results = std::move(results);
  return c;
}

ValidationChoice ChooseByValidation(const task::WorldFactory& make_world,
                                    const task::KickTask& task, const task::FitnessConfig& fitness,
                                    const std::vector<ValidationOption>& options, int trials,
                                    uint64_t seed, int threads, double max_fall_rate) {
  std::vector<ValidatedOption> results;
  for (const ValidationOption& o : options) {
    const skill::Skill& s = o.skill;
    const task::Evaluation e = task::EvaluateSkill(make_world, task, fitness, s,
                                                   task::SkillStartPose(s), trials, seed, threads);
    int falls = 0;
    for (const auto& t : e.per_trial) falls += t.result.failure == task::Failure::kFell;
    ValidatedOption v;
    v.label = o.label;
    v.fitness = e.fitness;
    v.trials = e.trials;
    v.fall_rate = e.trials ? static_cast<double>(falls) / e.trials : 1.0;
    v.failure_rate = e.trials ? static_cast<double>(e.failures) / e.trials : 1.0;
    results.push_back(v);
  }
  return ChooseValidated(std::move(results), max_fall_rate);
}

std::string ValidationChoice::ToJson(double max_fall_rate, uint64_t seed) const {
  nlohmann::json opts = nlohmann::json::array();
  int trials = 0;
  for (const auto& r : results) {
    opts.push_back({{"option", r.label},
                    {"fitness", r.fitness},
                    {"fall_rate", r.fall_rate},
                    {"failure_rate", r.failure_rate},
                    {"trials", r.trials}});
    trials = r.trials;
  }
  return nlohmann::json{
             {"options", opts},
             {"chosen", chosen >= 0 ? nlohmann::json(results[chosen].label) : nlohmann::json()},
             {"chosen_is_safe", safe},
             {"max_fall_rate", max_fall_rate},
             {"trials", trials},
             {"seed", seed}}
             .dump(1) +
         "\n";
}

}  // namespace ksobi::eval
