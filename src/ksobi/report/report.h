#pragma once
/// The run report: reads the files a demo run leaves in RUN_DIR (summary.json, config.json,
/// reduction.txt, opt_*/stats.csv, eval/<row>.json) and renders one self-contained HTML page
/// (inline CSS and SVG, no external resources). The result files are read by results/, the
/// code that writes them; bad input throws ksobi::InputError naming file and line.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ksobi/results/kick_summary.h"
#include "ksobi/results/stats.h"

namespace ksobi::report {

using results::GenerationStats;
using results::KickEval;
using results::KickSummary;
using results::kNaN;
using results::kRows;
using results::Trial;

/// One learning curve: opt_<name>/stats.csv.
struct LearningCurve {
  std::string name;                   ///< "initial", "accuracy" or "air"
  std::vector<GenerationStats> rows;  ///< in file order
};

/// Everything a report shows; optional parts are empty when their file is missing.
struct RunData {
  std::string dir;                   ///< the run directory as given
  std::vector<KickSummary> summary;  ///< present rows: kRows order, then other keys sorted
  bool has_config = false;
  std::vector<std::pair<std::string, std::string>> config;  ///< flattened "a.b" -> value
  std::optional<std::string> reduction;                     ///< reduction.txt
  std::vector<LearningCurve> curves;  ///< present curves in initial, accuracy, air order
  std::vector<KickEval> evals;        ///< present eval files in kRows order
  std::string summary_mtime;          ///< summary.json modification time (local, text)
  /// games run directories for the Table 2 section (RUN_DIR/games/* and any given); the
  /// section is left out when there are none
  std::vector<std::string> games_dirs;
};

/// Flattens a JSON object into (dotted key, value text) pairs in file order.
std::vector<std::pair<std::string, std::string>> ParseConfig(const std::string& text,
                                                             const std::string& source);

/// Reads a run directory. Throws InputError if RUN_DIR or its summary.json is missing, or a
/// file present is malformed.
RunData LoadRun(const std::string& run_dir);

/// The whole HTML page.
std::string RenderHtml(const RunData& run);

/// LoadRun + RenderHtml, written to out_path (default RUN_DIR/report.html) atomically, with
/// the games runs `games_dirs` (`ksobi games --out DIR`) added to the Table 2 section.
/// Returns the path written.
std::string WriteReport(const std::string& run_dir, const std::string& out_path = "",
                        const std::vector<std::string>& games_dirs = {});

}  // namespace ksobi::report
