#pragma once
/// `ksobi getup optimize` as a library: CMA-ES over one side's get-up skill
/// (learn::GetupObjective) in a run directory that records the whole configuration
/// (config.json), keeps copies of the seed pair, checkpoints every generation and resumes.
/// The best candidate is DIR/best.json, the final mean DIR/mean.json.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/learn/getup_objective.h"
#include "ksobi/learn/kick_run.h"  // ResumeOptions
#include "ksobi/learn/run.h"
#include "ksobi/learn/world_config.h"

namespace ksobi::learn {

struct GetupRunConfig {
  /// directory of the seeds getup_front.json, getup_back.json, getup_side.json
  std::string skills;
  int robot_type = 0;
  GetupObjectiveConfig objective;
  eval::OptimizeConfig optimize;
  WorldConfig world;
  int threads = 1;  ///< 0: all cores (on servers: one per server)
  /// set by the run: its copies of the seeds (seed_getup_front.json, ... in the run directory)
  std::string front_copy, back_copy, side_copy;

  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("skills", s.skills);
    v("robot_type", s.robot_type);
    v("objective", s.objective);
    v("optimize", s.optimize);
    v("world", s.world);
    v("threads", s.threads);
    v("front_copy", s.front_copy);
    v("back_copy", s.back_copy);
    v("side_copy", s.side_copy);
  }
  /// "" or what is wrong, naming the option.
  std::string Validate() const;
};

struct GetupRunResult {
  std::string dir;
  GetupRunConfig config;
  int parameters = 0;
  eval::RunSummary summary;
  bool has_best() const { return std::isfinite(summary.best_fitness); }
  /// `ksobi getup optimize --json`: run_dir, generations, evaluations, best_fitness, reason,
  /// interrupted, best_skill, mean_skill, seed, parameters, from.
  nlohmann::json ToJson() const;
};

/// A new run in `dir` (refused if it holds a run).
GetupRunResult RunGetupOptimization(GetupRunConfig config, const std::string& dir,
                                    const RunControl& control);
/// The run in `dir`, continued from its checkpoint with its recorded configuration (more
/// generations if resume.generations > 0).
GetupRunResult ResumeGetupOptimization(const std::string& dir, const ResumeOptions& resume,
                                       const RunControl& control);

}  // namespace ksobi::learn
