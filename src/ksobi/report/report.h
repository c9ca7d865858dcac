#pragma once
/// The run report: reads the files a demo run leaves in RUN_DIR (summary.json, config.json,
/// reduction.txt, opt_*/stats.csv, eval/<row>.json) and renders one self-contained HTML page
/// (inline CSS and SVG, no external resources). Parsing is done here, with no dependency on
/// the layers that wrote the files; bad input throws ksobi::InputError naming file and line.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ksobi::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The Table 1 rows, in order: summary.json keys and eval/<row>.json names.
inline constexpr std::array<const char*, 5> kRows = {"teacher", "seed", "learned", "accuracy",
                                                     "air"};

/// One summary.json entry (a Table 1 row). NaN / -1 = not given.
struct KickSummary {
  std::string key;                    ///< summary.json key ("teacher", "seed", ...)
  std::string name;                   ///< the kick's name
  double mean_distance = kNaN;        ///< mean ball distance (m)
  double stderr_m = kNaN;             ///< standard error of the mean distance (m)
  double ci_lo = kNaN, ci_hi = kNaN;  ///< 95 % confidence interval of the mean (m)
  double fall_rate = kNaN;            ///< fraction of trials where the robot fell (0..1)
  int64_t trials = -1;                ///< number of trials
  double angle_error_deg = kNaN;      ///< mean angle error from the target direction (deg)
  double angle_error_sd_deg = kNaN;   ///< its standard deviation (deg)
  double air_distance = kNaN;         ///< mean distance travelled above 0.5 m (m)
  double air_distance_sd = kNaN;      ///< its standard deviation (m)
  double fitness = kNaN;              ///< mean fitness
};

/// One stats.csv row (one CMA-ES generation).
struct GenerationStats {
  int64_t generation = 0;
  double best = kNaN, mean = kNaN, median = kNaN;  ///< fitness of the generation
  double best_so_far = kNaN;                       ///< best fitness so far (may be -inf early)
  double sigma = kNaN, condition = kNaN;           ///< step size, covariance condition
  int64_t evaluations = 0;                         ///< evaluations so far
  int64_t failures = 0;                            ///< failed episodes in the generation
  double wall_s = kNaN, evals_per_s = kNaN;        ///< wall time so far (s), throughput
};

/// One learning curve: opt_<name>/stats.csv.
struct LearningCurve {
  std::string name;                   ///< "initial", "accuracy" or "air"
  std::vector<GenerationStats> rows;  ///< in file order
};

/// One evaluation trial of eval/<row>.json.
struct Trial {
  double x = kNaN, y = kNaN;       ///< ball_final, field frame (m)
  double angle_offset_deg = kNaN;  ///< angle from the target direction (deg)
  double air_distance = kNaN;      ///< distance above 0.5 m (m)
  double max_height = kNaN;        ///< highest ball centre (m)
  std::string failure;             ///< empty when the trial succeeded
};

/// One eval/<row>.json.
struct KickEval {
  std::string key;   ///< row ("teacher", ...)
  std::string name;  ///< the kick's name
  std::vector<Trial> trials;
  std::vector<std::array<double, 3>> trajectory;  ///< ball centre every 0.02 s (m)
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
};

/// Parses summary.json text; `source` names the file in errors.
std::vector<KickSummary> ParseSummary(const std::string& text, const std::string& source);
/// Parses a stats.csv (header row, then one row per generation; columns by header name).
std::vector<GenerationStats> ParseStatsCsv(const std::string& text, const std::string& source);
/// Parses an eval/<row>.json.
KickEval ParseEval(const std::string& text, const std::string& source, const std::string& key);
/// Flattens a JSON object into (dotted key, value text) pairs in file order.
std::vector<std::pair<std::string, std::string>> ParseConfig(const std::string& text,
                                                             const std::string& source);

/// Reads a run directory. Throws InputError if RUN_DIR or its summary.json is missing, or a
/// file present is malformed.
RunData LoadRun(const std::string& run_dir);

/// The whole HTML page.
std::string RenderHtml(const RunData& run);

/// LoadRun + RenderHtml, written to out_path (default RUN_DIR/report.html) atomically.
/// Returns the path written.
std::string WriteReport(const std::string& run_dir, const std::string& out_path = "");

}  // namespace ksobi::report
