// `ksobi supervise [--attempts N] -- COMMAND...`: runs COMMAND and relaunches it when it ends
// abnormally (learn::Supervise), e.g. an MPI run whose job Open MPI aborted for a lost rank

#include <cstdio>
#include <memory>

#include "ksobi/learn/supervise.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterSupervise(CLI::App& app) {
  auto c = std::make_shared<learn::SuperviseConfig>();
  CLI::App* cmd = app.add_subcommand(
      "supervise",
      "run a command and relaunch it when it ends abnormally (a signal, or an exit status other "
      "than 0-3, 100-127, 130, 143), e.g. mpirun ... optimize --or-resume");
  cmd->add_option("--attempts", c->attempts, "relaunches at most")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--backoff", c->backoff_s,
                  "seconds before the first relaunch (doubled after each, at most 30)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--run", c->run_dir,
                  "the run's directory: no relaunch once its finished.json exists (default: the "
                  "command's --out, -o or --resume)");
  cmd->add_option("command", c->command, "the command and its arguments, after --")->required();
  cmd->footer(
      "Example: ksobi supervise -- mpirun --oversubscribe -np 3 build/ksobi optimize SEED "
      "--backend mpi --out DIR --or-resume. SIGINT and SIGTERM are forwarded to the command and "
      "end the supervision; the exit status is the command's (128 + N after signal N).");
  cmd->callback([c] {
    const int code = learn::Supervise(*c, [](const std::string& line) {
      std::fprintf(stderr, "ksobi supervise: %s\n", line.c_str());
    });
    if (code != 0) throw ExitStatus{code, ""};
  });
}

}  // namespace ksobi::app
