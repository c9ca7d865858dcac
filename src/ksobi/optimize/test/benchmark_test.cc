#include "ksobi/optimize/benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "ksobi/optimize/benchmark_functions.h"

namespace ksobi::optimize {
namespace {

// KSOBI_OPTIMIZE_BENCH_SEEDS overrides the number of seeds (e.g. for sanitizer builds)
int Seeds() {
  const char* env = std::getenv("KSOBI_OPTIMIZE_BENCH_SEEDS");
  return env ? std::max(1, std::atoi(env)) : 20;
}

TEST(BenchmarkFunctions, ValuesAtKnownPoints) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(10), one = Eigen::VectorXd::Ones(10);
  for (const auto& f : BenchmarkFunctions()) {
    const Eigen::VectorXd& opt = std::string(f.name) == "rosenbrock" ? one : zero;
    EXPECT_EQ(f.f(opt), 0.0) << f.name;
  }
  const Eigen::VectorXd three = Eigen::VectorXd::Constant(10, 3.0);
  EXPECT_DOUBLE_EQ(Sphere(three), 90.0);
  EXPECT_DOUBLE_EQ(Cigar(three), 9.0 + 1e6 * 81.0);
  EXPECT_DOUBLE_EQ(Discus(three), 9e6 + 81.0);
  EXPECT_DOUBLE_EQ(Rosenbrock(three), 9 * (100.0 * 36 + 4));
  EXPECT_NEAR(Ellipsoid(Eigen::VectorXd::Unit(10, 9)), 1e6, 1e-6);
  EXPECT_DOUBLE_EQ(Ellipsoid(Eigen::VectorXd::Unit(10, 0)), 1.0);
  EXPECT_NEAR(Rastrigin(Eigen::VectorXd::Constant(2, 0.5)), 40.5, 1e-12);
  EXPECT_EQ(FindBenchmarkFunction("nope"), nullptr);
}

// reference 3.2 / 5 item 6: medians of evaluations to f < 1e-8 from x0 = 3, sigma0 = 2,
// within 10 % (quadratics) or 15 % (Rosenbrock) of cmaes 0.9.1, all quadratic runs
// successful, Rosenbrock >= 80 % (10-D) / 70 % (40-D)
TEST(Benchmark, MediansMatchTheReference) {
  BenchmarkOptions b;
  b.seeds = Seeds();
  b.threads = 2;
  b.overhead = false;
  const BenchmarkReport report = RunBenchmarks(b);
  std::cout << report.ToMarkdown();
  ASSERT_EQ(report.cells.size(), 10u);
  for (const BenchmarkCell& c : report.cells) {
    SCOPED_TRACE(c.function + " n=" + std::to_string(c.n));
    EXPECT_EQ(c.runs, b.seeds);
    EXPECT_EQ(c.lambda, c.n == 10 ? 10 : 15);
    ASSERT_FALSE(std::isnan(c.reference_median));
    const bool rosen = c.function == "rosenbrock";
    const double tol = rosen ? 0.15 : 0.10;
    EXPECT_GE(c.ratio, 1 - tol) << c.median_evaluations << " vs " << c.reference_median;
    EXPECT_LE(c.ratio, 1 + tol) << c.median_evaluations << " vs " << c.reference_median;
    if (rosen) {
      EXPECT_GE(c.successes, (c.n == 10 ? 0.8 : 0.7) * c.runs);
    } else {
      EXPECT_EQ(c.successes, c.runs);
    }
  }
  // JSON lines in the reference bench's row format
  const std::string lines = report.ToJsonLines();
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 10 * b.seeds);
  EXPECT_NE(lines.find("\"ms_per_gen_optimizer\""), std::string::npos);
}

TEST(Benchmark, RunsAreIndependentOfThreads) {
  BenchmarkOptions b;
  b.functions = {"sphere"};
  b.dimensions = {5};
  b.seeds = 4;
  b.overhead = false;
  const BenchmarkReport one = RunBenchmarks(b);
  b.threads = 3;
  const BenchmarkReport three = RunBenchmarks(b);
  ASSERT_EQ(one.cells.size(), 1u);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(one.cells[0].run_list[s].evals_to_target, three.cells[0].run_list[s].evals_to_target);
    EXPECT_EQ(one.cells[0].run_list[s].seed, static_cast<uint64_t>(s));
  }
  b.functions = {"nope"};
  EXPECT_NE(b.Validate().find("nope"), std::string::npos);
}

// overhead of ask + tell at kick scale; printed, not asserted (no timing assertions in
// unit tests): the goal is < 2 ms per generation
TEST(Benchmark, OverheadMeasurement) {
  const OverheadResult r = MeasureOverhead(62, 200, 30);
  std::cout << "overhead n=62 lambda=200: " << r.ms_per_generation << " ms/generation (ask "
            << r.ask_ms << ", tell " << r.tell_ms << ")\n";
  EXPECT_EQ(r.generations, 30);
  EXPECT_EQ(r.n, 62);
  EXPECT_EQ(r.lambda, 200);
  EXPECT_GT(r.ms_per_generation, 0.0);
  EXPECT_NEAR(r.ask_ms + r.tell_ms, r.mean_ms_per_generation, 1e-9);
}

}  // namespace
}  // namespace ksobi::optimize
