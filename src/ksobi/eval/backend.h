#pragma once
/// Evaluation backends: a batch of candidate vectors in, one result per candidate out, in
/// order. Every worker owns its mutable state (its world); the immutable model is shared.
/// A job is a pure function of (x, seed), so every backend gives identical results.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/optimize/cmaes.h"

namespace ksobi::eval {

/// optimize's status: the backends report what the optimizer is told.
using EvalStatus = optimize::EvalStatus;

struct EvalResult {
  double fitness = 0;
  EvalStatus status = EvalStatus::kOk;
  double penalty = 0;  ///< for failures: larger is better (e.g. seconds survived)
  std::string detail;  ///< why it failed, for logs
  double seconds = 0;  ///< wall time of the evaluation
  /// a job's own result where the fitness does not say it all (a game's, as JSON text):
  /// carried whole by every backend
  std::string record;
};

struct Job {
  std::vector<double> x;
  uint64_t seed = 0;
};

/// The objective as one worker sees it.
class Worker {
 public:
  virtual ~Worker() = default;
  /// Must be deterministic in (x, seed). May throw: the backend records kRetry.
  virtual EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) = 0;
};
using WorkerFactory = std::function<std::unique_ptr<Worker>()>;

class Backend {
 public:
  virtual ~Backend() = default;
  /// Evaluates every job; never throws for a job's own failure.
  virtual std::vector<EvalResult> EvaluateBatch(const std::vector<Job>& jobs) = 0;
  virtual int workers() const = 0;
  virtual std::string name() const = 0;
};

/// One worker in the calling thread.
std::unique_ptr<Backend> MakeSerialBackend(const WorkerFactory& factory);
/// `threads` persistent workers (0: all cores), jobs handed out dynamically.
std::unique_ptr<Backend> MakeThreadBackend(const WorkerFactory& factory, int threads);

/// Runs `worker.Evaluate`, turning an exception into a kRetry result (used by all backends).
EvalResult SafeEvaluate(Worker& worker, const Job& job);

}  // namespace ksobi::eval
