#include "ksobi/sim/trials.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ksobi::sim {

void RunTrials(const WorldFactory& make_world, int trials, int threads,
               const std::function<void(Simulator& world, int trial)>& trial) {
  if (trials <= 0) return;
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      const std::unique_ptr<Simulator> world = make_world();
      for (int i = next++; i < trials; i = next++) trial(*world, i);
    } catch (...) {
      next = trials;  // the others stop after their trial
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  const int n = std::clamp(threads, 1, trials);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ksobi::sim
