#pragma once
/// The interface between a CMA-ES run (eval::OptimizationRun) and what it optimizes: a kick
/// (learn::KickObjective) or a kickoff pair (learn::KickoffObjective). The vector's meaning
/// (values, bounds, units, start pose) is reduce::Parametrization's.

#include <cstdint>
#include <string>
#include <vector>

#include "ksobi/reduce/parametrization.h"
#include "ksobi/skill/skill.h"

namespace ksobi::eval {

/// The best successful candidate of a run, as recorded with its files.
struct BestCandidate {
  double fitness = 0;
  uint64_t trial_seed = 0;  ///< the trial noise it was scored on
  int64_t generation = 0;   ///< 1-based generation that found it
  uint64_t run_seed = 0;
};

/// What an OptimizationRun searches: the parameter vector's start, bounds and units, and
/// how the best candidate is written to and read back from the run directory. CMA-ES works
/// in units (x / unit), so the steps are comparable across kinds of parameters.
class RunProblem {
 public:
  virtual ~RunProblem() = default;
  virtual std::vector<double> Initial() const = 0;  ///< physical units
  virtual std::vector<double> Lower() const = 0;
  virtual std::vector<double> Upper() const = 0;
  virtual std::vector<double> Units() const = 0;  ///< the optimizer's unit of each parameter
  /// Writes the files of the best candidate `x` into `dir` (nothing if x does not decode).
  virtual void SaveBest(const std::string& dir, const std::vector<double>& x,
                        const BestCandidate& b) const = 0;
  /// Reads back what SaveBest wrote; false if there is none.
  virtual bool LoadBest(const std::string& dir, BestCandidate* b) const = 0;
};

/// The best candidate's record in a saved skill's metadata (optimized_fitness, ..._trial_seed,
/// ..._trials, ..._generation, ..._run_seed, ..._fitness_function), and reading it back
/// (false if the file is missing or holds no record). A "chosen_from" label inherited from
/// the seed is removed.
void WriteBestMetadata(const BestCandidate& b, const std::string& fitness_function, int trials,
                       skill::Skill* s);
bool ReadBestMetadata(const std::string& skill_file, BestCandidate* b);
/// Marks a skill decoded from a run's final mean: the best-candidate record it inherited
/// from its seed (and its "chosen_from") is removed, the mean was never scored, and
/// "optimized_from" says so.
void MarkAsFinalMean(const std::string& fitness_function, int64_t generation, uint64_t run_seed,
                     skill::Skill* s);

}  // namespace ksobi::eval
