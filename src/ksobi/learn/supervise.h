#pragma once
/// `ksobi supervise`: runs a command and relaunches it when it ends abnormally. Open MPI 4.1
/// (without ULFM) aborts the whole job when one rank dies; under the supervisor, with
/// `ksobi optimize --or-resume`, the relaunched job continues the run from its checkpoint, so
/// a lost worker costs the generation it was in, not the run.

#include <functional>
#include <string>
#include <vector>

namespace ksobi::learn {

/// How one launch of the command ended.
struct LaunchEnd {
  bool signaled = false;  ///< killed by a signal
  int code = 0;           ///< the exit status, or the number of the signal
  /// From waitpid's status.
  static LaunchEnd FromWaitStatus(int status);
  /// "exit status 137", "killed by signal 9 (Killed)".
  std::string Describe() const;
};

/// Starts `command` (fork, exec; command[0] looked up in PATH) with its standard output and
/// error appended to `output_path` when not "" (the file created); returns its pid. A child
/// that cannot exec ends with 127 (not found) or 126. InputError naming `who` if fork fails.
int SpawnCommand(const std::vector<std::string>& command, const std::string& output_path,
                 const std::string& who);

/// False for the ends that are the command's answer, which a relaunch would only repeat:
/// exit status 0 (done), 1 (ksobi: an error, e.g. bad input or a file it cannot write), 2 (a
/// usage error), 3 (ksobi: every evaluation hit a world fault), 100-127 (a command line that
/// could not be parsed; 126 and 127: a command that cannot be run), 130 and 143 (stopped by
/// Ctrl-C or SIGTERM). True for every other end: a signal, or another status (mpirun's 137
/// after it aborted the job because a rank was killed).
bool AbnormalEnd(const LaunchEnd& end);

/// What the supervisor knows when a launch has ended.
struct SuperviseState {
  int relaunches = 0;         ///< done so far
  int attempts = 5;           ///< at most this many relaunches
  int user_signal = 0;        ///< SIGINT or SIGTERM the supervisor got (and forwarded); 0: none
  bool run_finished = false;  ///< the run directory says the run finished (RunFinished)
};

struct SuperviseDecision {
  bool relaunch = false;
  int exit_status = 0;  ///< without a relaunch: the supervisor's exit status
  std::string reason;   ///< for the log ("" for a normal end)
};

/// After a launch: no relaunch once the user interrupted (exit status 128 + the signal, 0 if
/// the command still ended with 0), after a normal end (its exit status), when the run
/// finished (0) or when no relaunch is left (the command's status, 128 + N for signal N);
/// otherwise a relaunch.
SuperviseDecision Decide(const LaunchEnd& end, const SuperviseState& state);

/// The wait before relaunch `k` (1, 2, ...): first_s x 2^(k-1), at most 30 s.
double BackoffSeconds(double first_s, int k);

/// The run directory a command names: the value of its last --out, -o or --resume (also
/// --out=DIR); "" if none.
std::string RunDirectoryOf(const std::vector<std::string>& command);

struct SuperviseConfig {
  std::vector<std::string> command;  ///< argv; command[0] is looked up in PATH
  int attempts = 5;                  ///< relaunches at most
  double backoff_s = 1;              ///< before the first relaunch; doubled after each
  std::string run_dir;               ///< "": RunDirectoryOf(command)
};

/// Runs the command (fork, exec, wait) and relaunches it as Decide says, with `log` told of
/// every relaunch and why, and of the end when it is not the command's own. SIGINT and
/// SIGTERM sent to the supervisor are forwarded to the command (a Ctrl-C from the terminal
/// reaches both already) and end the supervision. Returns the supervisor's exit status.
int Supervise(const SuperviseConfig& config, const std::function<void(const std::string&)>& log);

}  // namespace ksobi::learn
