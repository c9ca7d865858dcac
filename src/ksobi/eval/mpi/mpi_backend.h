#pragma once
/// The MPI evaluation backend (Debian's OpenMPI): rank 0 runs the optimizer and hands jobs
/// to ranks 1..N-1 dynamically; the other ranks evaluate. The only code that includes
/// <mpi.h>. Without MPI at build time every function reports "not available".

#include <functional>
#include <memory>
#include <string>

#include "ksobi/eval/backend.h"

namespace ksobi::eval {

/// True if this build has the MPI backend.
bool MpiCompiled();

/// MPI for the lifetime of the object (MPI_Init_thread / MPI_Finalize). Throws
/// std::runtime_error("MPI backend not available ...") in a build without MPI.
///
/// On rank 0, after its backend gave up a rank, the destructor leaves MPI_Finalize to the
/// process's exit, after everything it wrote and printed: then rank 0 sends SIGCONT to the
/// given-up ranks on its host (a stopped rank would never finalize), so that they finish
/// their job, take the stop and finalize with the others; if MPI_Finalize has not returned
/// after the job timeout + 10 s, the process exits without it (with its exit status) and
/// mpirun ends the job.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

/// On rank 0: the backend. A job that has not come back within `job_timeout_s` (or whose
/// rank failed) is sent to another live rank and its rank is given up (`log` says so); with
/// no live rank left rank 0 evaluates itself. With one rank it evaluates locally. While it
/// waits for results it polls, yielding for 1 ms after a message, then sleeping 50 us doubled
/// up to 1 ms, so it uses next to no CPU.
std::unique_ptr<Backend> MakeMpiBackend(const WorkerFactory& factory, double job_timeout_s,
                                        std::function<void(const std::string&)> log = {});
/// On ranks > 0: serves jobs until rank 0's backend is destroyed. It waits for a job the
/// same way, with sleeps up to 5 ms (an idle rank uses next to no CPU).
void RunMpiWorker(const WorkerFactory& factory);

}  // namespace ksobi::eval
