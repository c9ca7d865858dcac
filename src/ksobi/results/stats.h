#pragma once
/// stats.csv of an optimization run: one row per CMA-ES generation. The one writer (the run
/// appends a row per generation) and the one reader (resume, reports).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ksobi::results {

/// One generation. Read from a file, a column the file lacks is NaN (counts: 0).
struct GenerationStats {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int64_t generation = 0;
  double best = kNaN, mean = kNaN,
         median = kNaN;       ///< fitness of this generation (failures included at their value)
  double best_so_far = kNaN;  ///< best fitness so far (-inf while every candidate failed)
  double sigma = kNaN, condition = kNaN;  ///< step size, condition number of C
  int64_t evaluations = 0;                ///< so far, retries included
  int64_t failures = 0;                   ///< candidates of this generation that failed
  double wall_s = kNaN;                   ///< wall time of this generation alone (s)
  double evals_per_s = kNaN;              ///< evaluations of this generation per wall second
};

/// The header line, with its newline.
const std::string& StatsCsvHeader();
/// One row, with its newline (fitness values to 17 digits: they read back exactly).
std::string FormatStatsRow(const GenerationStats& s);
/// A whole stats.csv (header row, then rows; columns by header name, extra columns ignored).
/// InputError(source, line, ...) on a malformed file.
std::vector<GenerationStats> ParseStatsCsv(const std::string& text, const std::string& source);
/// `text` without the rows after generation `last` (a run killed between its statistics and
/// its checkpoint), starting with the header.
std::string StatsCsvUpTo(const std::string& text, int64_t last);
/// The run's wall time: the sum over its generations (NaN when no row has one).
double TotalWallSeconds(const std::vector<GenerationStats>& rows);

}  // namespace ksobi::results
