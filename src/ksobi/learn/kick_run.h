#pragma once
/// `ksobi optimize` as a library: CMA-ES over a seed skill's reduced parameters, in a run
/// directory that records the whole configuration (config.json), keeps copies of the seed
/// and its reduction, checkpoints every generation and resumes; on threads, under MPI or on
/// SimSpark servers; optionally validated into DIR/chosen.json.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/learn/choice.h"
#include "ksobi/learn/kick_objective.h"
#include "ksobi/learn/run.h"
#include "ksobi/learn/world_config.h"

namespace ksobi::learn {

struct KickRunConfig {
  std::string skill;                      ///< the seed skill's file
  std::string skill_name;                 ///< its name in the file ("": the first)
  std::vector<std::string> skill_params;  ///< parameter files of a .skl skill
  std::string reduced;                    ///< `ksobi reduce`'s file; "": the default reduction
  int robot_type = 0;
  KickObjectiveConfig objective;  ///< task (executor, noise, limits), fitness, trials
  eval::OptimizeConfig optimize;
  int validate = 0;  ///< validation trials after the run (0: none)
  double max_fall_rate = 0.05;
  std::vector<std::string> validate_sims;  ///< validate on these servers instead
  WorldConfig world;
  std::string backend = "threads";  ///< threads | mpi
  int threads = 0;                  ///< 0: all cores (on servers: one per server)
  /// --backend mpi: seconds before a job that has not come back goes to another rank and its
  /// rank is given up; 0: JobTimeout()'s default from the episode length
  double job_timeout = 0;
  // set by the run: its copies of the seed and the reduction (read back on resume)
  std::string skill_copy, reduced_copy;

  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("skill", s.skill);
    v("skill_name", s.skill_name);
    v("skill_params", s.skill_params);
    v("reduced", s.reduced);
    v("robot_type", s.robot_type);
    v("objective", s.objective);
    v("optimize", s.optimize);
    v("validate", s.validate);
    v("max_fall_rate", s.max_fall_rate);
    v("validate_sim", s.validate_sims);
    v("world", s.world);
    v("backend", s.backend);
    v("threads", s.threads);
    v("job_timeout", s.job_timeout);
    v("skill_copy", s.skill_copy);
    v("reduced_copy", s.reduced_copy);
  }
  /// "" or what is wrong, naming the option.
  std::string Validate() const;
  /// job_timeout, or if 0 a generous bound on what one job (the candidate's trials) costs:
  /// 30 s + 10 x trials x the longest episode (settle + time limit, simulated seconds), e.g.
  /// 210 s for one trial of the default 3 + 15 s. The embedded world runs an episode in a
  /// small fraction of its simulated time, so only a stopped or hung rank reaches it.
  double JobTimeout() const;
};

/// Reads a run's record: this code's (record 2), or the flat one written before it.
KickRunConfig ReadKickRunConfig(const nlohmann::json& record, const std::string& source);

/// What a resumed run may change: more generations, the servers' new addresses.
struct ResumeOptions {
  int generations = 0;            ///< 0: as recorded
  std::vector<std::string> sims;  ///< given again: the run's servers now
  /// Applies them to a recorded run configuration (any with optimize.generations and
  /// world.sims: the kick, kick-off, walk and get-up runs).
  template <class RunConfig>
  void ApplyTo(RunConfig* c) const {
    if (generations > 0) c->optimize.generations = generations;
    if (!sims.empty()) c->world.sims = sims;
  }
};

struct KickRunResult {
  bool mpi_worker = false;  ///< this process was an MPI worker rank: nothing below is set
  std::string dir;
  KickRunConfig config;
  int parameters = 0;
  std::string backend;
  int workers = 0;
  eval::RunSummary summary;
  std::optional<Choice> choice;
  bool has_best() const;
  /// `ksobi optimize --json`: run_dir, generations, evaluations, best_fitness, reason,
  /// interrupted, best_skill, seed, parameters (+ chosen_skill, chosen_from, validation,
  /// validation_sim).
  nlohmann::json ToJson() const;
};

/// A new run in `dir` (refused if it holds a checkpoint).
KickRunResult RunKickOptimization(KickRunConfig config, const std::string& dir,
                                  const RunControl& control);
/// The run in `dir`, continued from its checkpoint with its recorded configuration.
KickRunResult ResumeKickOptimization(const std::string& dir, const ResumeOptions& resume,
                                     const RunControl& control);
/// `ksobi optimize --or-resume` (for `ksobi supervise`'s relaunches): the run in `dir`
/// continued if it holds a checkpoint, else a new run there. InputError if the recorded
/// configuration differs from `config` in more than what --resume may change (`resume`) and
/// what the run sets itself (its copies of the seeds, the slot executor, the physics in
/// effect).
KickRunResult RunOrResumeKickOptimization(const KickRunConfig& config, const std::string& dir,
                                          const ResumeOptions& resume, const RunControl& control);

}  // namespace ksobi::learn
