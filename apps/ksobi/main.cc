// ksobi: keyframe sampling, optimization and behaviour integration for RoboCup 3D.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "verbs.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ksobi: learn RoboCup 3D skills by keyframe sampling, optimization and behaviour "
      "integration"};
  app.set_version_flag("--version", KSOBI_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 done; 1 an error (bad input, a file that cannot be read or written); 3 "
      "every trial of an evaluation (evaluate, transfer, trace, kickoff evaluate) or every "
      "evaluation of a run (optimize, kickoff optimize) hit a world fault, e.g. no server "
      "answered --sim; 100-127 a command line that could not be parsed; 130 (143) a run "
      "stopped by Ctrl-C (SIGTERM) after its checkpoint (--resume continues it).");
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (speed figures)");
  bench->require_subcommand(1);
  ksobi::app::RegisterBenchSim(*bench);
  ksobi::app::RegisterCalibrate(app);
  ksobi::app::RegisterSkill(app);
  ksobi::app::RegisterEvaluate(app);
  ksobi::app::RegisterReduce(app);
  ksobi::app::RegisterObserve(app);
  ksobi::app::RegisterOptimize(app);
  ksobi::app::RegisterReport(app);
  ksobi::app::RegisterDemo(app);
  ksobi::app::RegisterBenchCmaes(*bench);
  ksobi::app::RegisterBenchEvaluate(*bench);
  ksobi::app::RegisterServe(app);
  ksobi::app::RegisterBenchServe(*bench);
  ksobi::app::RegisterBenchSoak(*bench);
  ksobi::app::RegisterKickoff(app);
  ksobi::app::RegisterTrace(app);
  ksobi::app::RegisterTransfer(app);
  ksobi::app::RegisterSupervise(app);
  ksobi::app::RegisterWalk(app);
  ksobi::app::RegisterWorldModel(app);
  ksobi::app::RegisterGame(app);
  ksobi::app::RegisterAgent(app);
  ksobi::app::RegisterRules(app);
  ksobi::app::RegisterGetup(app);
  ksobi::app::RegisterApproach(app);
  ksobi::app::RegisterBenchWalk(*bench);
  app.failure_message([argc, argv](const CLI::App* a, const CLI::Error& e) {
    return ksobi::app::CommandLineError(*a, e, argc, argv);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ksobi::app::ExitStatus& e) {
    if (!e.message.empty()) std::fprintf(stderr, "ksobi: %s\n", e.message.c_str());
    return e.code;
  } catch (const ksobi::app::WorldFaultRun& e) {
    std::fprintf(stderr, "ksobi: %s\n", e.what());
    return ksobi::app::kExitWorldFaults;
  } catch (const std::exception& e) {
    // an error that names its verb ("ksobi optimize: ...") is not prefixed again
    const std::string what = e.what();
    std::fprintf(stderr, "%s%s\n", what.rfind("ksobi", 0) == 0 ? "" : "ksobi: ", what.c_str());
    return 1;
  }
  return 0;
}
