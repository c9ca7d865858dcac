#include "ksobi/eval/backend.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace ksobi::eval {

EvalResult SafeEvaluate(Worker& worker, const Job& job) {
  const auto t0 = std::chrono::steady_clock::now();
  EvalResult r;
  try {
    r = worker.Evaluate(job.x, job.seed);
  } catch (const std::exception& e) {
    r = {};
    r.status = EvalStatus::kRetry;
    r.detail = std::string("worker threw: ") + e.what();
  } catch (...) {
    r = {};
    r.status = EvalStatus::kRetry;
    r.detail = "worker threw an unknown exception";
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {

class SerialBackend final : public Backend {
 public:
  explicit SerialBackend(const WorkerFactory& f) : worker_(f()) {}
  std::vector<EvalResult> EvaluateBatch(const std::vector<Job>& jobs) override {
    std::vector<EvalResult> out;
    out.reserve(jobs.size());
    for (const Job& j : jobs) out.push_back(SafeEvaluate(*worker_, j));
    return out;
  }
  int workers() const override { return 1; }
  std::string name() const override { return "serial"; }

 private:
  std::unique_ptr<Worker> worker_;
};

// persistent threads; a batch is split dynamically (next job index under a mutex)
class ThreadBackend final : public Backend {
 public:
  ThreadBackend(const WorkerFactory& f, int n) {
    for (int i = 0; i < n; ++i) workers_.push_back(f());
    for (int i = 0; i < n; ++i) threads_.emplace_back([this, i] { Loop(i); });
  }
  ~ThreadBackend() override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  std::vector<EvalResult> EvaluateBatch(const std::vector<Job>& jobs) override {
    std::vector<EvalResult> out(jobs.size());
    std::unique_lock<std::mutex> lock(mu_);
    jobs_ = &jobs;
    out_ = &out;
    next_ = 0;
    done_ = 0;
    ++batch_;
    cv_.notify_all();
    done_cv_.wait(lock, [&] { return done_ == jobs.size(); });
    jobs_ = nullptr;
    out_ = nullptr;
    return out;
  }
  int workers() const override { return static_cast<int>(workers_.size()); }
  std::string name() const override { return "threads"; }

 private:
  void Loop(int w) {
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mu_);
    while (true) {
      cv_.wait(lock, [&] { return stop_ || (batch_ != seen && jobs_ && next_ < jobs_->size()); });
      if (stop_) return;
      while (jobs_ && next_ < jobs_->size()) {
        const size_t i = next_++;
        const Job& job = (*jobs_)[i];
        std::vector<EvalResult>* out = out_;
        lock.unlock();
        EvalResult r = SafeEvaluate(*workers_[w], job);
        lock.lock();
        (*out)[i] = std::move(r);
        if (++done_ == jobs_->size()) done_cv_.notify_all();
      }
      seen = batch_;
    }
  }

  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable cv_, done_cv_;
  const std::vector<Job>* jobs_ = nullptr;
  std::vector<EvalResult>* out_ = nullptr;
  size_t next_ = 0, done_ = 0;
  uint64_t batch_ = 0;
  bool stop_ = false;
};

}  // namespace

std::unique_ptr<Backend> MakeSerialBackend(const WorkerFactory& factory) {
  return std::make_unique<SerialBackend>(factory);
}

std::unique_ptr<Backend> MakeThreadBackend(const WorkerFactory& factory, int threads) {
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (threads == 1) return MakeSerialBackend(factory);
  return std::make_unique<ThreadBackend>(factory, threads);
}

}  // namespace ksobi::eval
