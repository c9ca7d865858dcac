#include "ksobi/eval/backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ksobi/common/rng.h"

namespace ksobi::eval {
namespace {

// a noisy sphere: deterministic in (x, seed); throws for x[0] > 100
class Sphere final : public Worker {
 public:
  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    if (!x.empty() && x[0] > 100) throw std::runtime_error("boom");
    Rng r(seed);
    double f = 0;
    for (double v : x) f += v * v;
    EvalResult e;
    e.fitness = f + 0.01 * r.Normal();
    if (f > 50) {
      e.status = EvalStatus::kFailed;
      e.penalty = -f;
    }
    return e;
  }
};

std::vector<Job> Jobs(int n) {
  std::vector<Job> jobs;
  Rng r(3);
  for (int i = 0; i < n; ++i)
    jobs.push_back({{r.Normal() * 5, r.Normal() * 5, r.Normal()}, 1000u + i});
  return jobs;
}

TEST(Backend, ThreadsGiveTheSameResultsAsSerialInOrder) {
  const WorkerFactory f = [] { return std::make_unique<Sphere>(); };
  auto serial = MakeSerialBackend(f);
  auto threads = MakeThreadBackend(f, 3);
  EXPECT_EQ(threads->workers(), 3);
  for (int batch = 0; batch < 5; ++batch) {
    const auto jobs = Jobs(37 + batch);
    const auto a = serial->EvaluateBatch(jobs), b = threads->EvaluateBatch(jobs);
    ASSERT_EQ(a.size(), jobs.size());
    ASSERT_EQ(b.size(), jobs.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].fitness, b[i].fitness);
      EXPECT_EQ(a[i].status, b[i].status);
    }
  }
  EXPECT_TRUE(threads->EvaluateBatch({}).empty());
}

TEST(Backend, AWorkerThatThrowsIsRecordedForRetry) {
  auto b = MakeThreadBackend([] { return std::make_unique<Sphere>(); }, 2);
  auto jobs = Jobs(6);
  jobs[2].x[0] = 1000;
  const auto r = b->EvaluateBatch(jobs);
  EXPECT_EQ(r[2].status, EvalStatus::kRetry);
  EXPECT_EQ(r[2].detail, "worker threw: boom");
  EXPECT_EQ(r[1].status == EvalStatus::kRetry, false);
  // the backend keeps serving
  EXPECT_EQ(b->EvaluateBatch(Jobs(4)).size(), 4u);
}

}  // namespace
}  // namespace ksobi::eval
