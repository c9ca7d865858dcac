#pragma once
/// The result files of kick evaluations in a run directory: summary.json (one row per kick:
/// Table 1) and eval/<row>.json (every trial and one ball flight). The one writer (runs) and
/// the one reader (resume, reports).

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ksobi::results {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The Table 1 rows, in order: summary.json keys and eval/<row>.json names.
inline constexpr std::array<const char*, 5> kRows = {"teacher", "seed", "learned", "accuracy",
                                                     "air"};

/// One summary.json entry (a Table 1 row). Read from a file: NaN / -1 = not given.
struct KickSummary {
  std::string key;                    ///< summary.json key ("teacher", "seed", ...)
  std::string name;                   ///< the kick's name
  double mean_distance = kNaN;        ///< mean ball x at the end, failures included (m)
  double stderr_m = kNaN;             ///< standard error of the mean distance (m)
  double ci_lo = kNaN, ci_hi = kNaN;  ///< 95 % confidence interval of the mean (m)
  double fall_rate = kNaN;            ///< fraction of trials where the robot fell (0..1)
  double failure_rate = kNaN;         ///< fraction of trials that failed for any reason
  int64_t trials = -1;                ///< number of trials
  double fitness = kNaN;              ///< mean fitness
  double angle_error_deg = kNaN;      ///< mean angle from the target direction (deg; no failures)
  double angle_error_sd_deg = kNaN;   ///< its standard deviation (deg)
  double air_distance = kNaN;         ///< mean distance travelled above 0.5 m (m; no failures)
  double air_distance_sd = kNaN;      ///< its standard deviation (m)
  int64_t kicks_without_failure = -1;
  double max_height = kNaN;  ///< mean highest ball centre (m)
};

/// summary.json's text: an object of the rows by key (the keys sorted, one field a line).
std::string SummaryJson(const std::vector<KickSummary>& rows);
/// Parses summary.json: the present rows in kRows order, then the other keys sorted.
/// InputError naming `source`, the line or the field.
std::vector<KickSummary> ParseSummary(const std::string& text, const std::string& source);

/// One evaluation trial of eval/<row>.json.
struct Trial {
  double x = kNaN, y = kNaN;       ///< ball_final, field frame (m)
  double angle_offset_deg = kNaN;  ///< angle from the target direction (deg)
  double air_distance = kNaN;      ///< distance above 0.5 m (m)
  double max_height = kNaN;        ///< highest ball centre (m)
  uint64_t seed = 0;               ///< the trial's seed
  std::string failure;             ///< empty when the trial succeeded
};

/// One eval/<row>.json.
struct KickEval {
  std::string key;   ///< row ("teacher", ...), from the file name
  std::string name;  ///< the kick's name
  std::vector<Trial> trials;
  std::vector<std::array<double, 3>> trajectory;  ///< ball centre every cycle (m)
};

/// eval/<row>.json's text (one line).
std::string KickEvalJson(const KickEval& e);
/// Parses an eval/<row>.json; `key` is its row.
KickEval ParseKickEval(const std::string& text, const std::string& source, const std::string& key);

}  // namespace ksobi::results
