#include "ksobi/learn/supervise.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/learn/run.h"

namespace ksobi::learn {

namespace {

volatile sig_atomic_t g_child = 0;   // the running command's pid, 0 between launches
volatile sig_atomic_t g_signal = 0;  // SIGINT or SIGTERM the supervisor got

void OnSignal(int sig, siginfo_t* info, void*) {
  g_signal = sig;
  // sent by a process (kill, timeout, a scheduler): forward it; from the terminal (the
  // kernel) the command, in the supervisor's process group, has it already
  const pid_t child = g_child;
  if (child > 0 && info->si_code <= 0) ::kill(child, sig);
}

// SIGINT and SIGTERM go to OnSignal while it lives (system calls are interrupted, not
// restarted, so that waitpid and the back-off notice), then the previous handlers come back
class ForwardSignals {
 public:
  ForwardSignals() {
    struct sigaction sa {};
    sa.sa_sigaction = OnSignal;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    g_signal = 0;
    g_child = 0;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~ForwardSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

std::string CommandText(const std::vector<std::string>& command) {
  std::string s;
  for (const std::string& w : command) s += (s.empty() ? "" : " ") + w;
  return s.size() > 120 ? s.substr(0, 117) + "..." : s;
}

// one launch: fork, exec, wait (through the signals)
LaunchEnd Launch(const std::vector<std::string>& command) {
  const pid_t pid = SpawnCommand(command, "", "ksobi supervise");
  g_child = pid;
  if (g_signal) ::kill(pid, g_signal);  // it came between fork and here
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      g_child = 0;
      throw InputError("ksobi supervise", 0, std::string("waitpid: ") + std::strerror(errno));
    }
  }
  g_child = 0;
  return LaunchEnd::FromWaitStatus(status);
}

// the back-off, cut short by SIGINT or SIGTERM
void Wait(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!g_signal && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

std::string Seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}

}  // namespace

int SpawnCommand(const std::vector<std::string>& command, const std::string& output_path,
                 const std::string& who) {
  KSOBI_CHECK(!command.empty());
  std::vector<char*> argv;
  for (const std::string& w : command) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError(who, 0, std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    if (!output_path.empty()) {
      const int fd = ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd < 0) {
        std::fprintf(stderr, "%s: cannot write %s: %s\n", who.c_str(), output_path.c_str(),
                     std::strerror(errno));
        ::_exit(126);
      }
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execvp(argv[0], argv.data());
    const int e = errno;
    std::fprintf(stderr, "%s: cannot run %s: %s\n", who.c_str(), argv[0], std::strerror(e));
    ::_exit(e == ENOENT ? 127 : 126);
  }
  return pid;
}

LaunchEnd LaunchEnd::FromWaitStatus(int status) {
  LaunchEnd e;
  if (WIFSIGNALED(status)) {
    e.signaled = true;
    e.code = WTERMSIG(status);
  } else {
    e.code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
  return e;
}

std::string LaunchEnd::Describe() const {
  if (!signaled) return "exit status " + std::to_string(code);
  const char* name = strsignal(code);
  return "killed by signal " + std::to_string(code) + " (" + (name ? name : "?") + ")";
}

bool AbnormalEnd(const LaunchEnd& end) {
  if (end.signaled) return true;
  const int c = end.code;
  return !(c <= 3 || (c >= 100 && c <= 127) || c == 130 || c == 143);
}

SuperviseDecision Decide(const LaunchEnd& end, const SuperviseState& s) {
  SuperviseDecision d;
  const int status = end.signaled ? 128 + end.code : end.code;
  if (s.user_signal != 0) {
    d.exit_status = !end.signaled && end.code == 0 ? 0 : 128 + s.user_signal;
    d.reason = "interrupted by signal " + std::to_string(s.user_signal) +
               " (forwarded to the command, which ended with " + end.Describe() +
               "): not relaunched";
    return d;
  }
  if (!AbnormalEnd(end)) {
    d.exit_status = end.code;
    return d;
  }
  if (s.run_finished) {
    d.exit_status = 0;
    d.reason = "the command ended with " + end.Describe() +
               " after its run finished (finished.json): not relaunched";
    return d;
  }
  if (s.relaunches >= s.attempts) {
    d.exit_status = status;
    d.reason = "the command ended with " + end.Describe() + "; no relaunch left (--attempts " +
               std::to_string(s.attempts) + ")";
    return d;
  }
  d.relaunch = true;
  d.reason = "the command ended with " + end.Describe() + ": relaunch " +
             std::to_string(s.relaunches + 1) + " of " + std::to_string(s.attempts);
  return d;
}

double BackoffSeconds(double first_s, int k) {
  return std::min(30.0, first_s * std::pow(2.0, std::max(0, k - 1)));
}

std::string RunDirectoryOf(const std::vector<std::string>& command) {
  std::string dir;
  for (size_t i = 0; i < command.size(); ++i) {
    const std::string& w = command[i];
    for (const char* flag : {"--out", "-o", "--resume"}) {
      const std::string f = flag;
      if (w == f && i + 1 < command.size()) dir = command[i + 1];
      if (f.size() > 2 && w.rfind(f + "=", 0) == 0) dir = w.substr(f.size() + 1);
    }
  }
  return dir;
}

int Supervise(const SuperviseConfig& config, const std::function<void(const std::string&)>& log) {
  if (config.command.empty()) throw InputError("ksobi supervise", 0, "no command to run");
  if (config.attempts < 0) throw InputError("ksobi supervise", 0, "--attempts must be 0 or more");
  const std::string dir = config.run_dir.empty() ? RunDirectoryOf(config.command) : config.run_dir;
  const ForwardSignals signals;
  SuperviseState state;
  state.attempts = config.attempts;
  while (true) {
    const LaunchEnd end = Launch(config.command);
    state.user_signal = g_signal;
    state.run_finished = RunFinished(dir);
    const SuperviseDecision d = Decide(end, state);
    if (!d.relaunch) {
      if (!d.reason.empty() && log) log(d.reason);
      return d.exit_status;
    }
    ++state.relaunches;
    const double wait = BackoffSeconds(config.backoff_s, state.relaunches);
    if (log) log(d.reason + " in " + Seconds(wait) + ": " + CommandText(config.command));
    Wait(wait);
    if (g_signal) {
      if (log) log("interrupted by signal " + std::to_string(g_signal) + ": not relaunched");
      return 128 + g_signal;
    }
  }
}

}  // namespace ksobi::learn
