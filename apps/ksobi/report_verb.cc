// `ksobi report RUN_DIR [--out FILE]`: a self-contained HTML report of a run directory

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/report/report.h"

namespace ksobi::app {

void RegisterReport(CLI::App& app) {
  struct Opts {
    std::string run_dir, out;
    std::vector<std::string> games;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write RUN_DIR/report.html: Table 1, learning curves, ball flight and landing plots");
  cmd->add_option("run_dir", o->run_dir, "run directory (holds summary.json)")->required();
  cmd->add_option("--out", o->out, "output file (default RUN_DIR/report.html)");
  cmd->add_option("--games", o->games,
                  "games run directories (ksobi games --out DIR) for the Table 2 section; "
                  "RUN_DIR/games/* are shown without it")
      ->check(CLI::ExistingDirectory);
  cmd->callback([o] {
    const std::string path = report::WriteReport(o->run_dir, o->out, o->games);
    std::printf("wrote %s\n", path.c_str());
  });
}

}  // namespace ksobi::app
