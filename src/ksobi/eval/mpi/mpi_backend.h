#pragma once
/// The MPI evaluation backend (Debian's OpenMPI): rank 0 runs the optimizer and hands jobs
/// to ranks 1..N-1 dynamically; the other ranks evaluate. The only code that includes
/// <mpi.h>. Without MPI at build time every function reports "not available".

#include <memory>
#include <string>

#include "ksobi/eval/backend.h"

namespace ksobi::eval {

/// True if this build has the MPI backend.
bool MpiCompiled();

/// MPI for the lifetime of the object (MPI_Init_thread / MPI_Finalize). Throws
/// std::runtime_error("MPI backend not available ...") in a build without MPI.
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
/// rank failed) is sent to another live rank; with no live rank left rank 0 evaluates
/// itself, so a dead worker never loses the run. With one rank it evaluates locally.
std::unique_ptr<Backend> MakeMpiBackend(const WorkerFactory& factory, double job_timeout_s = 600);
/// On ranks > 0: serves jobs until rank 0's backend is destroyed.
void RunMpiWorker(const WorkerFactory& factory);

}  // namespace ksobi::eval
