// `ksobi bench cmaes`: evaluations to 1e-8 on the reference functions against the reference
// medians, and the optimizer's own time per generation at n = 62, lambda = 200

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/optimize/benchmark.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterBenchCmaes(CLI::App& bench) {
  auto o = std::make_shared<optimize::BenchmarkOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = bench.add_subcommand(
      "cmaes", "CMA-ES: evaluations to 1e-8 vs the reference, overhead per generation");
  cmd->add_option("--functions", o->functions, "sphere ellipsoid rosenbrock cigar discus");
  cmd->add_option("--dimensions", o->dimensions, "n values");
  cmd->add_option("--seeds", o->seeds, "runs per function and dimension")->check(kPositive);
  cmd->add_option("--threads", o->threads, "runs in parallel (results do not depend on it)");
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([o, json] {
    if (const auto e = o->Validate(); !e.empty()) throw InputError("bench cmaes", 0, e);
    const optimize::BenchmarkReport r = optimize::RunBenchmarks(*o);
    if (!*json) {
      std::printf("%s", r.ToMarkdown().c_str());
      return;
    }
    nlohmann::json cells = nlohmann::json::object();
    for (const auto& c : r.cells) {
      auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
      cells[c.function + "_" + std::to_string(c.n)] = {
          {"function", c.function},
          {"n", c.n},
          {"lambda", c.lambda},
          {"median_evals", num(c.median_evaluations)},
          {"success_rate", c.runs ? static_cast<double>(c.successes) / c.runs : 0.0},
          {"runs", c.runs},
          {"reference_median", num(c.reference_median)},
          {"ratio_to_reference", num(c.ratio)}};
    }
    nlohmann::json j = {{"functions", cells}, {"seeds", o->seeds}};
    if (r.has_overhead) {
      j["overhead_ms_per_generation"] = r.overhead.ms_per_generation;
      j["overhead_n"] = r.overhead.n;
      j["overhead_lambda"] = r.overhead.lambda;
    }
    std::printf("%s\n", j.dump().c_str());
  });
}

}  // namespace ksobi::app
