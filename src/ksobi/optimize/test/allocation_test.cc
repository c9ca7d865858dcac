// Counts heap allocations in the Ask/Tell hot path (reference 4.3 / style: hot loops do not
// allocate). malloc is interposed for the whole test binary; counting is on only inside
// the measured window. Not available under AddressSanitizer, which owns malloc.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>

#include "ksobi/optimize/benchmark_functions.h"
#include "ksobi/optimize/cmaes.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define KSOBI_COUNT_MALLOC 0
#else
#define KSOBI_COUNT_MALLOC 1
#endif

#if KSOBI_COUNT_MALLOC
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* malloc(size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(p, size);
}
}
#endif

namespace ksobi::optimize {
namespace {

TEST(Allocation, AskAndTellDoNotAllocate) {
#if !KSOBI_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting is unavailable under AddressSanitizer";
#else
  for (const auto& [n, lambda] : std::vector<std::pair<int, int> >{{62, 200}, {10, 10}}) {
    Options o;
    o.n = n;
    o.lambda = lambda;
    o.x0 = Eigen::VectorXd::Constant(n, 3.0);
    o.sigma0 = 2.0;
    o.lower = Eigen::VectorXd::Constant(n, -10.0);  // the bounds path too
    o.upper = Eigen::VectorXd::Constant(n, 10.0);
    o.max_generations = 60;
    Cmaes es(o);
    std::vector<double> values(lambda);
    std::vector<EvalStatus> status(lambda, EvalStatus::kOk);
    long allocations = 0;
    for (int g = 0; !es.Done(); ++g) {
      g_allocations = 0;
      g_counting = g >= 5;  // after warm-up
      const Eigen::MatrixXd& x = es.Ask();
      for (Eigen::Index k = 0; k < x.cols(); ++k) {
        values[k] = Ellipsoid(x.col(k));
        status[k] = k % 7 == 3 ? EvalStatus::kFailed : EvalStatus::kOk;
      }
      es.Tell(values, status);
      g_counting = false;
      allocations += g_allocations;
    }
    EXPECT_EQ(allocations, 0) << "n=" << n << " lambda=" << lambda;
  }
  // the counter itself works
  g_allocations = 0;
  g_counting = true;
  std::vector<double>* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations, 2);
#endif
}

}  // namespace
}  // namespace ksobi::optimize
