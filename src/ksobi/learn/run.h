#pragma once
/// What every run in a directory shares: its record (config.json), copies of the files it
/// started from, stop requests, progress, and the CMA-ES generations (eval::OptimizationRun)
/// started or resumed with progress and an ETA. The kick, kick-off and demo runs are built
/// on it; the command line only maps its options onto their configurations.

#include <atomic>
#include <functional>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/eval/backend.h"
#include "ksobi/eval/mpi/mpi_backend.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/run_problem.h"

namespace ksobi::learn {

/// After each generation of an optimization.
struct Progress {
  std::string step;  ///< the run's step ("optimize", "kickoff", "initial", ...)
  eval::GenerationStats stats;
  int total_generations = 0;
  double elapsed_s = 0;  ///< since this process started the step
  double eta_s = 0;      ///< at the pace of this process's generations
};

/// How a caller watches and stops a run. Every member may be empty.
struct RunControl {
  std::function<void(const Progress&)> progress;
  std::function<void(const std::string&)> log;  ///< one line of news (no newline)
  const std::atomic<bool>* stop = nullptr;      ///< set: stop after the generation (checkpointed)
  void Log(const std::string& line) const {
    if (log) log(line);
  }
};

/// SIGINT and SIGTERM set stop() while it lives (the previous handlers come back after);
/// signal() is the signal that arrived, 0 if none. One at a time.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
  const std::atomic<bool>* stop() const;
  int signal() const;
};

/// The record version written by this code: config.json {"record": 2, "kind": ..., ...}.
inline constexpr int kRecordVersion = 2;

/// `config` (an object) with "record", "kind", "ksobi_version" and the embedded engine's
/// version added, written to DIR/config.json atomically (the directory created).
void WriteRunRecord(const std::string& dir, const std::string& kind, nlohmann::json config);
/// Creates `dir` for a new run. InputError, before anything is written, if it holds a run
/// already (a checkpoint: --resume it, or another --out) or cannot hold one: "" or the root
/// directory; an existing file; an existing directory that is not empty and holds no run
/// record (config.json), e.g. --out / or --out . (the run's files would mix with others); a
/// directory it cannot write in; a new path below a file or below a directory it cannot
/// write in. The message names the path and the reason.
void RefuseExistingRun(const std::string& dir);
/// True if `dir` holds a run to continue (DIR/checkpoint.json).
bool HoldsCheckpoint(const std::string& dir);
/// --or-resume: InputError unless the configuration a run in `dir` recorded and the one given
/// again (both ToRecord of the run's configuration) agree in every key but `ignored` (dotted
/// keys: what --resume may change, what the run sets itself). The message names the keys
/// that differ with both values.
void RequireSameConfiguration(const std::string& dir, const nlohmann::json& recorded,
                              const nlohmann::json& given,
                              std::initializer_list<const char*> ignored);
/// The dotted keys ("optimize.seed") whose values differ between two records, objects
/// compared key by key (a key in one only differs), except `ignored` and the keys below them.
std::vector<std::string> RecordDifferences(const nlohmann::json& a, const nlohmann::json& b,
                                           std::initializer_list<const char*> ignored);

/// DIR/finished.json (reason, generations, evaluations, best fitness): written when a run
/// verb has done all it was asked, the generations and any validation. `ksobi supervise` does
/// not relaunch a run that finished. A resumed run removes it before it goes on.
void MarkRunFinished(const std::string& dir, const eval::RunSummary& summary);
void ClearRunFinished(const std::string& dir);
bool RunFinished(const std::string& dir);
/// DIR/config.json; InputError if missing ("not a ksobi run directory") or malformed.
nlohmann::json ReadRunRecord(const std::string& dir);
/// A copy of `file` as DIR/name (its bytes), for --resume to read back: the original may
/// change after the run began. Returns the name.
std::string CopyIntoRun(const std::string& dir, const std::string& file, const std::string& name);
/// DIR/name if config[copy_key] names a copy, else `fallback`.
std::string RunCopy(const nlohmann::json& config, const std::string& dir, const char* copy_key,
                    const std::string& fallback);

/// The backend of a run verb's --backend: "threads" (`threads` workers) or "mpi". Under MPI a
/// worker rank serves jobs here until rank 0 is done and gets null with `*worker_rank` set;
/// rank 0 gets the MPI backend (`job_timeout_s` before a job goes to another rank). `*mpi`
/// holds the MPI session for as long as the backend is used.
std::unique_ptr<eval::Backend> MakeRunBackend(const std::string& backend,
                                              const eval::WorkerFactory& workers, int threads,
                                              double job_timeout_s,
                                              std::unique_ptr<eval::MpiSession>* mpi,
                                              bool* worker_rank, const RunControl& control);

/// Starts (resume: continues from DIR/checkpoint.json) the CMA-ES generations of `problem`
/// in `dir` and runs them to `optimize.generations` or a stop, reporting progress as `step`.
/// A new run refuses a directory holding a checkpoint. DIR/config.json is not written here.
eval::RunSummary RunGenerations(const eval::RunProblem& problem, eval::Backend& backend,
                                const eval::OptimizeConfig& optimize, const std::string& dir,
                                bool resume, const std::string& step, const RunControl& control);

/// The keys of `record` among `keys` (a flat record's part that is one struct now).
nlohmann::json FlatRecordPart(const nlohmann::json& record,
                              std::initializer_list<const char*> keys);

/// "12s", "3m05s", "1.5h".
std::string Duration(double seconds);

}  // namespace ksobi::learn
