#include "ksobi/eval/mpi/mpi_backend.h"

#include <stdexcept>

#ifdef KSOBI_HAVE_MPI
#include <mpi.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <thread>
#include <vector>
#endif

namespace ksobi::eval {

#ifndef KSOBI_HAVE_MPI

bool MpiCompiled() { return false; }
MpiSession::MpiSession(int*, char***) {
  throw std::runtime_error(
      "MPI backend not available: this ksobi was built without MPI (install libopenmpi-dev and "
      "rebuild)");
}
MpiSession::~MpiSession() = default;
std::unique_ptr<Backend> MakeMpiBackend(const WorkerFactory&, double,
                                        std::function<void(const std::string&)>) {
  throw std::runtime_error("MPI backend not available: this ksobi was built without MPI");
}
void RunMpiWorker(const WorkerFactory&) { throw std::runtime_error("MPI backend not available"); }

#else

namespace {

constexpr int kTagJob = 1, kTagResult = 2, kTagStop = 3, kTagHello = 4;

// A wait for a message: for 1 ms after the last message each empty probe yields the core
// (the next message is often that close: a job after a result), then it sleeps, 50 us
// doubled up to `max_us`. A rank waiting at 5 ms wakes 200 times a second (MPI_Probe would
// busy-poll a core for as long as the rank waits).
class Backoff {
 public:
  explicit Backoff(int max_us) : max_us_(max_us) {}
  void Sleep() {
    if (std::chrono::steady_clock::now() - since_ < std::chrono::milliseconds(1)) {
      std::this_thread::yield();
      return;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(2 * us_, max_us_);
  }
  void Reset() {
    us_ = kMinUs;
    since_ = std::chrono::steady_clock::now();
  }

 private:
  static constexpr int kMinUs = 50;
  int max_us_, us_ = kMinUs;
  std::chrono::steady_clock::time_point since_ = std::chrono::steady_clock::now();
};

// A worker's first message: its pid and host, for rank 0 to wake the worker (SIGCONT) if it
// was given up while stopped, before it ends the job.
struct Hello {
  int32_t pid = 0;
  char host[64] = {};
};

// What rank 0's backend gave up (one MPI job per process): the ranks, the hellos, the job
// timeout.
struct GivenUp {
  std::vector<int> ranks;
  std::map<int, Hello> hellos;
  double timeout_s = 0;
};
GivenUp& Lost() {
  static GivenUp g;
  return g;
}

std::string HostName() {
  char h[64] = {};
  ::gethostname(h, sizeof h - 1);
  return h;
}

void ReceiveHello(int source, MPI_Status* st) {
  int count = 0;
  MPI_Get_count(st, MPI_BYTE, &count);
  Hello h;
  std::vector<char> b(std::max(count, 0));
  MPI_Recv(b.data(), count, MPI_BYTE, source, kTagHello, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (b.size() == sizeof h) {
    std::memcpy(&h, b.data(), sizeof h);
    h.host[sizeof h.host - 1] = 0;
    Lost().hellos[source] = h;
  }
}

// At exit, after a rank was given up. MPI_Finalize waits for every rank (Open MPI 4.1), and
// a stopped rank never comes; MPI_Abort with a stopped or busy rank made mpirun 4.1.4 hang or
// crash in about one try in three here. So the given-up ranks on this host are woken
// (SIGCONT) to finish their job, take the stop and finalize with the others. If
// MPI_Finalize has not returned after the job timeout + 10 s (a hung rank, or a stopped one
// on another host), the process exits without it and mpirun ends the job.
void FinalizeAtExit(int status, void*) {
  std::fflush(stdout);
  std::fflush(stderr);
  for (int k = 0, flag = 1; flag && k < 1000; ++k) {  // hellos not yet received
    MPI_Status st;
    flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagHello, MPI_COMM_WORLD, &flag, &st);
    if (flag) ReceiveHello(st.MPI_SOURCE, &st);
  }
  const std::string host = HostName();
  for (int r : Lost().ranks) {
    const auto it = Lost().hellos.find(r);
    if (it != Lost().hellos.end() && it->second.pid > 0 && host == it->second.host)
      ::kill(it->second.pid, SIGCONT);
  }
  const double wait_s = Lost().timeout_s + 10;
  std::thread([status, wait_s] {
    std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
    std::fprintf(stderr,
                 "ksobi: MPI_Finalize did not return within %.0f s (a given-up rank hangs): "
                 "exiting without it\n",
                 wait_s);
    ::_exit(status);
  }).detach();
  MPI_Finalize();
}

// job: int64 id, uint64 seed, int32 n, n doubles
std::vector<char> PackJob(int64_t id, const Job& j) {
  const int32_t n = static_cast<int32_t>(j.x.size());
  std::vector<char> b(8 + 8 + 4 + 8 * static_cast<size_t>(n));
  std::memcpy(b.data(), &id, 8);
  std::memcpy(b.data() + 8, &j.seed, 8);
  std::memcpy(b.data() + 16, &n, 4);
  if (n) std::memcpy(b.data() + 20, j.x.data(), 8 * static_cast<size_t>(n));
  return b;
}

bool UnpackJob(const std::vector<char>& b, int64_t* id, Job* j) {
  if (b.size() < 20) return false;
  int32_t n = 0;
  std::memcpy(id, b.data(), 8);
  std::memcpy(&j->seed, b.data() + 8, 8);
  std::memcpy(&n, b.data() + 16, 4);
  if (n < 0 || b.size() != 20 + 8 * static_cast<size_t>(n)) return false;
  j->x.resize(n);
  if (n) std::memcpy(j->x.data(), b.data() + 20, 8 * static_cast<size_t>(n));
  return true;
}

// result: int64 id, int32 status, double fitness, penalty, seconds, int32 len, detail,
// int32 len, record
std::vector<char> PackResult(int64_t id, const EvalResult& r) {
  const int32_t status = static_cast<int32_t>(r.status);
  const std::string d = r.detail.substr(0, 1000);
  const int32_t len = static_cast<int32_t>(d.size());
  const int32_t rlen = static_cast<int32_t>(r.record.size());
  std::vector<char> b(8 + 4 + 24 + 4 + d.size() + 4 + r.record.size());
  char* p = b.data();
  std::memcpy(p, &id, 8);
  std::memcpy(p + 8, &status, 4);
  std::memcpy(p + 12, &r.fitness, 8);
  std::memcpy(p + 20, &r.penalty, 8);
  std::memcpy(p + 28, &r.seconds, 8);
  std::memcpy(p + 36, &len, 4);
  if (len) std::memcpy(p + 40, d.data(), d.size());
  std::memcpy(p + 40 + d.size(), &rlen, 4);
  if (rlen) std::memcpy(p + 44 + d.size(), r.record.data(), r.record.size());
  return b;
}

bool UnpackResult(const std::vector<char>& b, int64_t* id, EvalResult* r) {
  if (b.size() < 44) return false;
  int32_t status = 0, len = 0;
  const char* p = b.data();
  std::memcpy(id, p, 8);
  std::memcpy(&status, p + 8, 4);
  std::memcpy(&r->fitness, p + 12, 8);
  std::memcpy(&r->penalty, p + 20, 8);
  std::memcpy(&r->seconds, p + 28, 8);
  std::memcpy(&len, p + 36, 4);
  if (len < 0 || b.size() < 44 + static_cast<size_t>(len) || status < 0 || status > 2) return false;
  int32_t rlen = 0;
  std::memcpy(&rlen, p + 40 + len, 4);
  if (rlen < 0 || b.size() != 44 + static_cast<size_t>(len) + static_cast<size_t>(rlen))
    return false;
  r->status = static_cast<EvalStatus>(status);
  r->detail.assign(p + 40, static_cast<size_t>(len));
  r->record.assign(p + 44 + len, static_cast<size_t>(rlen));
  return true;
}

std::vector<char> Receive(int source, int tag, MPI_Status* st) {
  int count = 0;
  MPI_Get_count(st, MPI_BYTE, &count);
  std::vector<char> b(count);
  MPI_Recv(b.data(), count, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return b;
}

class MpiBackend final : public Backend {
 public:
  MpiBackend(const WorkerFactory& f, double timeout, std::function<void(const std::string&)> log)
      : factory_(f), timeout_(timeout), log_(std::move(log)) {
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    alive_.assign(size_, true);
  }
  ~MpiBackend() override {
    // every rank, also those given up after a timeout (a slow rank must still end)
    for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kTagStop, MPI_COMM_WORLD);
  }
  int workers() const override { return std::max(1, size_ - 1); }
  std::string name() const override { return "mpi"; }

  std::vector<EvalResult> EvaluateBatch(const std::vector<Job>& jobs) override {
    using Clock = std::chrono::steady_clock;
    std::vector<EvalResult> out(jobs.size());
    std::vector<bool> have(jobs.size(), false);
    std::deque<int64_t> queue;
    for (size_t i = 0; i < jobs.size(); ++i) queue.push_back(static_cast<int64_t>(i));
    std::vector<int64_t> busy(size_, -1);
    std::vector<Clock::time_point> started(size_);
    size_t done = 0;
    Backoff wait(1000);  // results it is owed: at most 1 ms late
    while (done < jobs.size()) {
      // hand out jobs to idle live ranks
      for (int r = 1; r < size_ && !queue.empty(); ++r) {
        if (!alive_[r] || busy[r] >= 0) continue;
        const int64_t id = queue.front();
        queue.pop_front();
        const std::vector<char> b =
            PackJob(id + static_cast<int64_t>(batch_) * (1LL << 32), jobs[id]);
        if (MPI_Send(b.data(), static_cast<int>(b.size()), MPI_BYTE, r, kTagJob, MPI_COMM_WORLD) !=
            MPI_SUCCESS) {
          GiveUp(r, "a job could not be sent to it");
          queue.push_front(id);
          continue;
        }
        busy[r] = id;
        started[r] = Clock::now();
      }
      // no live worker: evaluate here so the run goes on
      bool any_alive = false;
      for (int r = 1; r < size_; ++r) any_alive |= alive_[r];
      if (!any_alive) {
        if (!local_) local_ = factory_();
        while (!queue.empty()) {
          const int64_t id = queue.front();
          queue.pop_front();
          if (!have[id]) {
            out[id] = SafeEvaluate(*local_, jobs[id]);
            have[id] = true;
            ++done;
          }
        }
        continue;
      }
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        wait.Reset();
        const int src = st.MPI_SOURCE;
        if (st.MPI_TAG == kTagHello) {
          ReceiveHello(src, &st);
          continue;
        }
        const std::vector<char> b = Receive(src, st.MPI_TAG, &st);
        if (st.MPI_TAG != kTagResult) continue;
        int64_t wire = 0;
        EvalResult r;
        if (UnpackResult(b, &wire, &r) && (wire >> 32) == static_cast<int64_t>(batch_)) {
          const int64_t id = wire & 0xffffffffLL;
          if (id >= 0 && id < static_cast<int64_t>(jobs.size()) && !have[id]) {
            out[id] = std::move(r);
            have[id] = true;
            ++done;
          }
        }
        if (src > 0 && src < size_) busy[src] = -1;
        continue;
      }
      // timeouts: the job goes to another rank, the silent rank is given up
      for (int r = 1; r < size_; ++r) {
        if (busy[r] >= 0 &&
            std::chrono::duration<double>(Clock::now() - started[r]).count() > timeout_) {
          char why[96];
          std::snprintf(why, sizeof why, "no result within the job timeout (%.3g s)", timeout_);
          GiveUp(r, why);
          if (!have[busy[r]]) queue.push_back(busy[r]);
          busy[r] = -1;
        }
      }
      wait.Sleep();
    }
    ++batch_;
    return out;
  }

 private:
  void GiveUp(int rank, const std::string& why) {
    alive_[rank] = false;
    Lost().ranks.push_back(rank);
    Lost().timeout_s = timeout_;
    if (log_) {
      log_("MPI rank " + std::to_string(rank) + ": " + why +
           "; its job goes to another rank and the rank is given up (at the end it is sent "
           "SIGCONT, to end with the others)");
    }
  }

  WorkerFactory factory_;
  double timeout_;
  std::function<void(const std::string&)> log_;
  int size_ = 1;
  std::vector<bool> alive_;
  std::unique_ptr<Worker> local_;
  uint64_t batch_ = 0;
};

}  // namespace

bool MpiCompiled() { return true; }

MpiSession::MpiSession(int* argc, char*** argv) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  }
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  if (rank_ == 0 && !Lost().ranks.empty()) {
    ::on_exit(FinalizeAtExit, nullptr);  // glibc: the handler gets the exit status
    return;
  }
  MPI_Finalize();
}

std::unique_ptr<Backend> MakeMpiBackend(const WorkerFactory& factory, double timeout,
                                        std::function<void(const std::string&)> log) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) return MakeSerialBackend(factory);
  return std::make_unique<MpiBackend>(factory, timeout, std::move(log));
}

void RunMpiWorker(const WorkerFactory& factory) {
  Hello hello;
  hello.pid = static_cast<int32_t>(::getpid());
  std::snprintf(hello.host, sizeof hello.host, "%s", HostName().c_str());
  MPI_Send(&hello, sizeof hello, MPI_BYTE, 0, kTagHello, MPI_COMM_WORLD);
  std::unique_ptr<Worker> worker = factory();
  Backoff wait(5000);  // a job may be long in coming (validation, the end of the run)
  while (true) {
    MPI_Status st;
    int flag = 0;
    if (MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) != MPI_SUCCESS) return;
    if (!flag) {
      wait.Sleep();
      continue;
    }
    wait.Reset();
    if (st.MPI_TAG == kTagStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    const std::vector<char> b = Receive(0, st.MPI_TAG, &st);
    if (st.MPI_TAG != kTagJob) continue;
    int64_t id = 0;
    Job job;
    EvalResult r;
    if (UnpackJob(b, &id, &job)) {
      r = SafeEvaluate(*worker, job);
    } else {
      r.status = EvalStatus::kRetry;
      r.detail = "malformed job message";
    }
    const std::vector<char> out = PackResult(id, r);
    if (MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, 0, kTagResult,
                 MPI_COMM_WORLD) != MPI_SUCCESS)
      return;
    wait.Reset();  // the next job is likely on its way
  }
}

#endif

}  // namespace ksobi::eval
