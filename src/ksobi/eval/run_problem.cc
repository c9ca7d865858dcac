#include "ksobi/eval/run_problem.h"

#include <cstdlib>
#include <filesystem>

#include "ksobi/common/format.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::eval {

void WriteBestMetadata(const BestCandidate& b, const std::string& fitness_function, int trials,
                       skill::Skill* s) {
  // the seed's validation label and final-mean mark, not this candidate's
  for (const char* k : {"chosen_from", "optimized_from"}) s->metadata.erase(k);
  s->metadata["optimized_fitness"] = ShortestDouble(b.fitness);
  s->metadata["optimized_fitness_function"] = fitness_function;
  s->metadata["optimized_trial_seed"] = std::to_string(b.trial_seed);
  s->metadata["optimized_trials"] = std::to_string(trials);
  s->metadata["optimized_generation"] = std::to_string(b.generation);
  s->metadata["optimized_run_seed"] = std::to_string(b.run_seed);
}

void MarkAsFinalMean(const std::string& fitness_function, int64_t generation, uint64_t run_seed,
                     skill::Skill* s) {
  for (const char* k :
       {"optimized_fitness", "optimized_trial_seed", "optimized_trials", "chosen_from"})
    s->metadata.erase(k);
  s->metadata["optimized_fitness_function"] = fitness_function;
  s->metadata["optimized_generation"] = std::to_string(generation);
  s->metadata["optimized_run_seed"] = std::to_string(run_seed);
  s->metadata["optimized_from"] = "final CMA-ES mean (not scored by the run)";
}

bool ReadBestMetadata(const std::string& skill_file, BestCandidate* b) {
  if (!std::filesystem::exists(skill_file)) return false;
  const skill::Skill s = skill::LoadSkill(skill_file);
  auto get = [&](const char* k) {
    auto it = s.metadata.find(k);
    return it == s.metadata.end() ? std::string() : it->second;
  };
  if (get("optimized_fitness").empty()) return false;
  b->fitness = std::strtod(get("optimized_fitness").c_str(), nullptr);
  b->trial_seed = std::strtoull(get("optimized_trial_seed").c_str(), nullptr, 10);
  b->generation = std::atoll(get("optimized_generation").c_str());
  b->run_seed = std::strtoull(get("optimized_run_seed").c_str(), nullptr, 10);
  return true;
}

}  // namespace ksobi::eval
