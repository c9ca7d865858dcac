#include "ksobi/optimize/benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "ksobi/common/error.h"
#include "ksobi/optimize/benchmark_functions.h"
#include "ksobi/optimize/cmaes.h"

namespace ksobi::optimize {

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

template <typename T>
double Median(std::vector<T> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? static_cast<double>(v[h]) : 0.5 * (static_cast<double>(v[h - 1]) + v[h]);
}

struct Reference {
  const char* function;
  int n;
  double cmaes;
  double pycma;
};
// docs/cmaes-reference.md 3.2, fixed x0, medians of 10 seeds
constexpr Reference kReferences[] = {
    {"sphere", 10, 1488, 1497},     {"sphere", 40, 5263, 5251},
    {"ellipsoid", 10, 4440, 4210},  {"ellipsoid", 40, 49952, 48486},
    {"rosenbrock", 10, 5317, 5326}, {"rosenbrock", 40, 63319, 63927},
    {"cigar", 10, 4033, 3960},      {"cigar", 40, 16224, 16042},
    {"discus", 10, 3218, 3104},     {"discus", 40, 21336, 20768},
};

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::string BenchmarkOptions::Validate() const {
  if (functions.empty()) return "functions: empty";
  for (const auto& f : functions) {
    if (!FindBenchmarkFunction(f)) return "functions: unknown function '" + f + "'";
  }
  if (dimensions.empty()) return "dimensions: empty";
  for (int n : dimensions) {
    if (n < 2) return "dimensions: each must be >= 2";
  }
  if (seeds < 1) return "seeds: must be >= 1";
  if (lambda != 0 && lambda < 2) return "lambda: must be 0 or >= 2";
  if (!(sigma0 > 0)) return "sigma0: must be > 0";
  if (!(target > -std::numeric_limits<double>::infinity())) return "target: invalid";
  if (!(budget_factor > 0)) return "budget_factor: must be > 0";
  if (threads < 1) return "threads: must be >= 1";
  if (overhead && (overhead_n < 1 || overhead_lambda < 2 || overhead_generations < 1)) {
    return "overhead_*: need n >= 1, lambda >= 2, generations >= 1";
  }
  return "";
}

double ReferenceMedian(const std::string& function, int n, bool pycma) {
  for (const auto& r : kReferences) {
    if (function == r.function && n == r.n) return pycma ? r.pycma : r.cmaes;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

BenchmarkRun RunBenchmarkOnce(const std::string& function, int n, uint64_t seed,
                              const BenchmarkOptions& options) {
  const BenchmarkFunction* bf = FindBenchmarkFunction(function);
  if (!bf) throw InputError("benchmark", 0, "unknown function '" + function + "'");
  Options o;
  o.n = n;
  o.lambda = options.lambda;
  o.x0 = Eigen::VectorXd::Constant(n, options.x0);
  o.sigma0 = options.sigma0;
  o.seed = seed;
  o.max_evaluations = static_cast<int64_t>(options.budget_factor * n);
  Cmaes es(o);

  BenchmarkRun run;
  run.function = function;
  run.n = n;
  run.lambda = es.lambda();
  run.seed = seed;
  run.best_f = std::numeric_limits<double>::infinity();
  std::vector<double> values;
  Clock::duration optimizer_time{};
  while (!es.Done()) {
    const auto t0 = Clock::now();
    const Eigen::MatrixXd& x = es.Ask();
    optimizer_time += Clock::now() - t0;
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      const double v = bf->f(x.col(k));
      ++run.evaluations;
      run.best_f = std::min(run.best_f, v);
      if (run.evals_to_target < 0 && v < options.target) run.evals_to_target = run.evaluations;
      values[k] = v;
    }
    const auto t1 = Clock::now();
    es.Tell(values);
    optimizer_time += Clock::now() - t1;
    if (run.evals_to_target >= 0) break;
  }
  run.generations = es.generation();
  run.reason = run.evals_to_target >= 0 ? "target" : ToString(es.GetSummary().reason);
  run.ms_per_generation = Ms(optimizer_time) / std::max<int64_t>(1, run.generations);
  return run;
}

BenchmarkReport RunBenchmarks(const BenchmarkOptions& options,
                              const std::function<void(const BenchmarkRun&)>& progress) {
  const std::string error = options.Validate();
  if (!error.empty()) throw InputError("benchmark options", 0, error);
  BenchmarkReport report;
  report.options = options;

  // one job per (function, n, seed); results stored by job index
  struct Job {
    size_t cell;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (const auto& f : options.functions) {
    for (int n : options.dimensions) {
      BenchmarkCell cell;
      cell.function = f;
      cell.n = n;
      cell.run_list.resize(options.seeds);
      report.cells.push_back(cell);
      for (int s = 0; s < options.seeds; ++s) {
        jobs.push_back({report.cells.size() - 1, options.first_seed + static_cast<uint64_t>(s)});
      }
    }
  }
  std::atomic<size_t> next{0};
  std::mutex mutex;
  auto worker = [&] {
    for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      BenchmarkCell& cell = report.cells[jobs[j].cell];
      BenchmarkRun run = RunBenchmarkOnce(cell.function, cell.n, jobs[j].seed, options);
      std::lock_guard<std::mutex> lock(mutex);
      if (progress) progress(run);
      cell.run_list[jobs[j].seed - options.first_seed] = std::move(run);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < options.threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  for (BenchmarkCell& cell : report.cells) {
    std::vector<int64_t> evals, gens;
    for (const BenchmarkRun& r : cell.run_list) {
      cell.lambda = r.lambda;
      ++cell.runs;
      if (r.evals_to_target < 0) continue;
      ++cell.successes;
      evals.push_back(r.evals_to_target);
      gens.push_back(r.generations);
    }
    cell.median_evaluations = Median(evals);
    cell.median_generations = Median(gens);
    cell.min_evaluations = evals.empty() ? 0 : *std::min_element(evals.begin(), evals.end());
    cell.max_evaluations = evals.empty() ? 0 : *std::max_element(evals.begin(), evals.end());
    cell.reference_median = ReferenceMedian(cell.function, cell.n);
    cell.reference_median_pycma = ReferenceMedian(cell.function, cell.n, true);
    cell.ratio = cell.median_evaluations / cell.reference_median;
  }
  if (options.overhead) {
    report.has_overhead = true;
    report.overhead =
        MeasureOverhead(options.overhead_n, options.overhead_lambda, options.overhead_generations);
  }
  return report;
}

OverheadResult MeasureOverhead(int n, int lambda, int generations, uint64_t seed) {
  constexpr int kWarmup = 10;
  Options o;
  o.n = n;
  o.lambda = lambda;
  o.x0 = Eigen::VectorXd::Constant(n, 3.0);
  o.sigma0 = 2.0;
  o.seed = seed;
  o.max_generations = kWarmup + generations;
  // only the generation budget ends this run
  o.max_run_generations = o.max_generations;
  o.tol_fun = o.tol_fun_hist = o.tol_x = 0;
  o.no_effect_axis = o.no_effect_coord = o.stagnation = false;
  o.flat_fitness_generations = 0;
  Cmaes es(o);
  std::vector<double> values, per_gen;
  double ask_total = 0, tell_total = 0;
  for (int g = 0; !es.Done(); ++g) {
    const auto t0 = Clock::now();
    const Eigen::MatrixXd& x = es.Ask();
    const auto t1 = Clock::now();
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = Sphere(x.col(k));
    const auto t2 = Clock::now();
    es.Tell(values);
    const auto t3 = Clock::now();
    if (g < kWarmup) continue;
    ask_total += Ms(t1 - t0);
    tell_total += Ms(t3 - t2);
    per_gen.push_back(Ms(t1 - t0) + Ms(t3 - t2));
  }
  OverheadResult r;
  r.n = n;
  r.lambda = lambda;
  r.generations = static_cast<int>(per_gen.size());
  r.ms_per_generation = Median(per_gen);
  const double count = std::max<size_t>(1, per_gen.size());
  r.mean_ms_per_generation = (ask_total + tell_total) / count;
  r.ask_ms = ask_total / count;
  r.tell_ms = tell_total / count;
  return r;
}

std::string BenchmarkReport::ToMarkdown() const {
  std::string out =
      "| function | n | lambda | successes | median evals to target | min-max | median gens | "
      "reference cmaes 0.9.1 | reference pycma 4.4 | ratio to cmaes |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const BenchmarkCell& c : cells) {
    const bool any = c.successes > 0;
    out +=
        "| " + c.function + " | " + std::to_string(c.n) + " | " + std::to_string(c.lambda) + " | " +
        std::to_string(c.successes) + "/" + std::to_string(c.runs) + " | " +
        (any ? Fmt("%.0f", c.median_evaluations) : "-") + " | " +
        (any ? std::to_string(c.min_evaluations) + "-" + std::to_string(c.max_evaluations) : "-") +
        " | " + (any ? Fmt("%.0f", c.median_generations) : "-") + " | " +
        (std::isnan(c.reference_median) ? "-" : Fmt("%.0f", c.reference_median)) + " | " +
        (std::isnan(c.reference_median_pycma) ? "-" : Fmt("%.0f", c.reference_median_pycma)) +
        " | " + (std::isfinite(c.ratio) ? Fmt("%.3f", c.ratio) : "-") + " |\n";
  }
  if (has_overhead) {
    out += "\noverhead (ask + tell, f excluded) at n = " + std::to_string(overhead.n) +
           ", lambda = " + std::to_string(overhead.lambda) + ": " +
           Fmt("%.3f", overhead.ms_per_generation) + " ms/generation median (mean " +
           Fmt("%.3f", overhead.mean_ms_per_generation) + ", ask " + Fmt("%.3f", overhead.ask_ms) +
           ", tell " + Fmt("%.3f", overhead.tell_ms) + ", " + std::to_string(overhead.generations) +
           " generations)\n";
  }
  return out;
}

std::string BenchmarkReport::ToJsonLines() const {
  std::string out;
  for (const BenchmarkCell& c : cells) {
    for (const BenchmarkRun& r : c.run_list) {
      nlohmann::ordered_json j;
      j["impl"] = "ksobi";
      j["func"] = r.function;
      j["dim"] = r.n;
      j["seed"] = r.seed;
      j["protocol"] = "fixed";
      j["lambda"] = r.lambda;
      j["target"] = options.target;
      j["fail_prob"] = 0.0;
      j["fail_mode"] = nullptr;
      if (r.evals_to_target >= 0) {
        j["evals_to_target"] = r.evals_to_target;
      } else {
        j["evals_to_target"] = nullptr;
      }
      j["evals"] = r.evaluations;
      j["gens"] = r.generations;
      j["best_f"] = r.best_f;
      j["reason"] = r.reason;
      j["noise"] = 0.0;
      j["ms_per_gen_optimizer"] = r.ms_per_generation;
      out += j.dump() + "\n";
    }
  }
  return out;
}

}  // namespace ksobi::optimize
