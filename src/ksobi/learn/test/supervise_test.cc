// the supervisor's decisions: which ends are relaunched, how often, and when it stops; and a
// command that fails twice, then succeeds
#include "ksobi/learn/supervise.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ksobi/eval/optimization_run.h"
#include "ksobi/learn/run.h"

namespace ksobi::learn {
namespace {

namespace fs = std::filesystem;

LaunchEnd Exit(int code) { return LaunchEnd{false, code}; }
LaunchEnd Killed(int sig) { return LaunchEnd{true, sig}; }

TEST(Supervise, TheCommandsOwnAnswersAreFinalAndTheRestAbnormal) {
  for (int c : {0, 1, 2, 3, 100, 106, 126, 127, 130, 143}) EXPECT_FALSE(AbnormalEnd(Exit(c))) << c;
  for (int c : {4, 99, 128, 134, 137, 139, 255}) EXPECT_TRUE(AbnormalEnd(Exit(c))) << c;
  EXPECT_TRUE(AbnormalEnd(Killed(9)));
  EXPECT_TRUE(AbnormalEnd(Killed(15)));  // a signal the supervisor did not send
}

TEST(Supervise, WaitStatusesAreReadAndDescribed) {
  const LaunchEnd a = LaunchEnd::FromWaitStatus(W_EXITCODE(137, 0));
  EXPECT_FALSE(a.signaled);
  EXPECT_EQ(a.code, 137);
  EXPECT_EQ(a.Describe(), "exit status 137");
  const LaunchEnd k = LaunchEnd::FromWaitStatus(W_EXITCODE(0, 9));
  EXPECT_TRUE(k.signaled);
  EXPECT_EQ(k.code, 9);
  EXPECT_EQ(k.Describe().rfind("killed by signal 9 (", 0), 0u) << k.Describe();
}

TEST(Supervise, AnAbnormalEndIsRelaunchedWhileAttemptsRemain) {
  SuperviseState s;
  s.attempts = 2;
  SuperviseDecision d = Decide(Exit(137), s);
  EXPECT_TRUE(d.relaunch);
  EXPECT_NE(d.reason.find("exit status 137: relaunch 1 of 2"), std::string::npos) << d.reason;
  s.relaunches = 1;
  EXPECT_TRUE(Decide(Killed(9), s).relaunch);
  s.relaunches = 2;  // none left: the command's status, 128 + N for signal N
  d = Decide(Killed(9), s);
  EXPECT_FALSE(d.relaunch);
  EXPECT_EQ(d.exit_status, 137);
  EXPECT_NE(d.reason.find("no relaunch left (--attempts 2)"), std::string::npos) << d.reason;
  EXPECT_EQ(Decide(Exit(134), s).exit_status, 134);
}

TEST(Supervise, ANormalEndIsTheSupervisorsStatus) {
  const SuperviseState s;
  for (int c : {0, 1, 3, 130}) {
    const SuperviseDecision d = Decide(Exit(c), s);
    EXPECT_FALSE(d.relaunch) << c;
    EXPECT_EQ(d.exit_status, c);
    EXPECT_EQ(d.reason, "");
  }
}

TEST(Supervise, NoRelaunchAfterTheUserInterruptedOrTheRunFinished) {
  SuperviseState s;
  s.user_signal = 2;
  SuperviseDecision d = Decide(Killed(9), s);
  EXPECT_FALSE(d.relaunch);
  EXPECT_EQ(d.exit_status, 130);
  EXPECT_NE(d.reason.find("interrupted by signal 2"), std::string::npos) << d.reason;
  EXPECT_EQ(Decide(Exit(0), s).exit_status, 0);  // it still finished
  s.user_signal = 15;
  EXPECT_EQ(Decide(Exit(1), s).exit_status, 143);
  SuperviseState f;
  f.run_finished = true;  // e.g. killed after the results were written
  d = Decide(Exit(137), f);
  EXPECT_FALSE(d.relaunch);
  EXPECT_EQ(d.exit_status, 0);
  EXPECT_NE(d.reason.find("finished.json"), std::string::npos) << d.reason;
}

TEST(Supervise, TheBackOffDoublesUpTo30Seconds) {
  EXPECT_EQ(BackoffSeconds(1, 1), 1);
  EXPECT_EQ(BackoffSeconds(1, 2), 2);
  EXPECT_EQ(BackoffSeconds(1, 4), 8);
  EXPECT_EQ(BackoffSeconds(1, 10), 30);
  EXPECT_EQ(BackoffSeconds(0, 3), 0);
}

TEST(Supervise, TheRunDirectoryIsTheCommandsOutOrResume) {
  EXPECT_EQ(RunDirectoryOf({"mpirun", "-np", "3", "ksobi", "optimize", "s.json", "--out", "runs/a",
                            "--or-resume"}),
            "runs/a");
  EXPECT_EQ(RunDirectoryOf({"ksobi", "optimize", "-o", "b"}), "b");
  EXPECT_EQ(RunDirectoryOf({"ksobi", "optimize", "--out=c"}), "c");
  EXPECT_EQ(RunDirectoryOf({"ksobi", "optimize", "--resume", "d"}), "d");
  EXPECT_EQ(RunDirectoryOf({"ksobi", "optimize", "s.json"}), "");
  EXPECT_EQ(RunDirectoryOf({"ksobi", "optimize", "--out"}), "");  // no value
}

struct Dir {
  std::string path =
      (fs::temp_directory_path() / ("ksobi_supervise_" + std::to_string(::getpid()))).string();
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
};

// a command that counts its launches in a file and fails (exit 9) the first `fails` times
std::vector<std::string> FailingCommand(const std::string& counter, int fails) {
  return {"/bin/sh", "-c",
          "n=$(cat '" + counter + "' 2>/dev/null || echo 0); echo $((n + 1)) > '" + counter +
              "'; [ $n -ge " + std::to_string(fails) + " ] || exit 9"};
}

int Launches(const std::string& counter) {
  std::ifstream in(counter);
  int n = 0;
  in >> n;
  return n;
}

TEST(Supervise, ACommandThatFailsTwiceIsRelaunchedUntilItSucceeds) {
  const Dir d;
  SuperviseConfig c;
  c.command = FailingCommand(d.path + "/n", 2);
  c.backoff_s = 0;
  std::vector<std::string> lines;
  EXPECT_EQ(Supervise(c, [&](const std::string& l) { lines.push_back(l); }), 0);
  EXPECT_EQ(Launches(d.path + "/n"), 3);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("exit status 9: relaunch 1 of 5"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("relaunch 2 of 5"), std::string::npos) << lines[1];
}

TEST(Supervise, ItGivesUpAfterItsAttemptsAndStopsAtAFinishedRun) {
  const Dir d;
  SuperviseConfig c;
  c.command = FailingCommand(d.path + "/n", 100);
  c.backoff_s = 0;
  c.attempts = 2;
  EXPECT_EQ(Supervise(c, {}), 9);
  EXPECT_EQ(Launches(d.path + "/n"), 3);
  // the run's directory says it finished: the failing command is not relaunched
  c.command = FailingCommand(d.path + "/m", 100);
  c.run_dir = d.path;
  eval::RunSummary s;
  s.reason = "generations";
  MarkRunFinished(d.path, s);
  EXPECT_EQ(Supervise(c, {}), 0);
  EXPECT_EQ(Launches(d.path + "/m"), 1);
  // a command that cannot run is not relaunched (127)
  c.command = {d.path + "/no-such-program"};
  EXPECT_EQ(Supervise(c, {}), 127);
}

}  // namespace
}  // namespace ksobi::learn
