// `ksobi demo`: the whole KS + O pipeline of the thesis on the embedded world, then the
// kick-off pair against the formations, Table 1 and an HTML report (learn::RunDemo)

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "ksobi/learn/demo.h"
#include "ksobi/report/report.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterDemo(CLI::App& app) {
  struct Opts {
    learn::DemoConfig demo;
    std::string out, resume;
    std::vector<std::string> games;
  };
  auto o = std::make_shared<Opts>();
  o->demo.teacher = std::string(KSOBI_DATA_DIR) + "/skills/teacher_kick.xml";
  o->demo.data_dir = KSOBI_DATA_DIR;
  CLI::App* cmd = app.add_subcommand(
      "demo", "the thesis's KS + O pipeline end to end: Table 1 and an HTML report");
  cmd->add_option("--out", o->out, "run directory (default runs/demo-<timestamp>)");
  cmd->add_option("--budget", o->demo.budget,
                  "quick (minutes: 20 x 100 then 20 x 50 per optimization) | full (the thesis: "
                  "200 x 400) | tiny (seconds: the tests' pipeline check, figures meaningless)")
      ->check(CLI::IsMember({"quick", "full", "tiny"}))
      ->capture_default_str();
  cmd->add_option("--threads", o->demo.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--seed", o->demo.seed, "seed of everything random")->capture_default_str();
  cmd->add_option("--resume", o->resume, "continue the demo in this directory");
  cmd->add_option("--teacher", o->demo.teacher, "teacher skill to observe")->capture_default_str();
  cmd->add_option("--params", o->demo.teacher_params, "parameter files for a .skl teacher");
  cmd->add_option("--games", o->games,
                  "games run directories (ksobi games --out DIR) for the report's Table 2 "
                  "section")
      ->check(CLI::ExistingDirectory);
  cmd->callback([o] {
    const auto t0 = Clock::now();
    std::string dir = o->resume.empty() ? o->out : o->resume;
    if (dir.empty()) {
      char stamp[32];
      const std::time_t now = std::time(nullptr);
      std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
      dir = std::string("runs/demo-") + stamp;
    }
    std::fprintf(stderr, "ksobi demo: run directory %s\n", dir.c_str());
    const learn::StopOnSignals signals;
    // every line and every fifth generation, with the time since the start
    const learn::RunControl control = ConsoleControl("demo", false, signals.stop(), 5, &t0);
    const learn::DemoResult r = learn::RunDemo(o->demo, dir, control);
    if (r.interrupted) {
      throw ExitStatus{InterruptedStatus(signals.signal()),
                       "interrupted: resume with  ksobi demo --resume " + dir};
    }
    std::printf("\n%s\n%s\n%s", r.table1.c_str(), r.kickoff_table.c_str(),
                r.approach_table.c_str());
    const std::string html = report::WriteReport(dir, dir + "/report.html", o->games);
    std::printf("\nwrote %s (%.0f s)\n", html.c_str(),
                std::chrono::duration<double>(Clock::now() - t0).count());
  });
}

}  // namespace ksobi::app
