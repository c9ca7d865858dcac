// run under mpirun: the MPI backend gives the serial results, records a throwing worker for
// retry, and re-sends the job of a rank that stops answering
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "ksobi/common/rng.h"
#include "ksobi/eval/mpi/mpi_backend.h"

using namespace ksobi;
using namespace ksobi::eval;

namespace {

int g_rank = 0;

class Sphere final : public Worker {
 public:
  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    if (x[0] > 100) throw std::runtime_error("boom");
    // rank 2 hangs once on a marked job, as a stuck worker would
    if (x[0] < -100 && g_rank == 2 && !hung_) {
      hung_ = true;
      std::this_thread::sleep_for(std::chrono::seconds(4));
    }
    Rng r(seed);
    EvalResult e;
    for (double v : x) e.fitness += v * v;
    e.fitness += 0.01 * r.Normal();
    // a record of its own, longer than the detail's 1000 characters
    e.record = std::string(1500 + seed % 7, 'r') + std::to_string(seed);
    return e;
  }

 private:
  bool hung_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(&argc, &argv);
  g_rank = mpi.rank();
  const WorkerFactory f = [] { return std::make_unique<Sphere>(); };
  if (mpi.rank() != 0) {
    RunMpiWorker(f);
    return 0;
  }
  int fails = 0;
  {
    auto backend = MakeMpiBackend(f, 1.0);
    auto serial = MakeSerialBackend(f);
    std::vector<Job> jobs;
    Rng r(9);
    for (int i = 0; i < 40; ++i) jobs.push_back({{r.Normal(), r.Normal()}, 500u + i});
    for (int batch = 0; batch < 3; ++batch) {
      const auto a = backend->EvaluateBatch(jobs), b = serial->EvaluateBatch(jobs);
      for (size_t i = 0; i < jobs.size(); ++i)
        fails += a[i].fitness != b[i].fitness || a[i].record != b[i].record;
    }
    std::printf("identical to serial: %s\n", fails ? "NO" : "yes");
    jobs[3].x[0] = 1000;
    const auto t = backend->EvaluateBatch(jobs);
    const bool retry = t[3].status == EvalStatus::kRetry && t[3].detail == "worker threw: boom";
    std::printf("throwing worker recorded for retry: %s\n", retry ? "yes" : "NO");
    fails += !retry;
    // a stuck rank: its job is re-sent after the 1 s timeout and the batch completes
    std::vector<Job> hang;
    for (int i = 0; i < 6; ++i) hang.push_back({{-1000.0 - i, 0.0}, 7u + i});
    const auto h = backend->EvaluateBatch(hang), hs = serial->EvaluateBatch(hang);
    int diff = 0;
    for (size_t i = 0; i < hang.size(); ++i) diff += h[i].fitness != hs[i].fitness;
    std::printf("stuck rank's job re-sent, results complete: %s\n", diff ? "NO" : "yes");
    fails += diff;
  }
  std::printf("%s\n", fails ? "MPI CHECK FAILED" : "MPI CHECK OK");
  return fails ? 1 : 0;
}
