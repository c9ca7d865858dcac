#pragma once
/// The games section of the HTML report (issue 21, the thesis's Table 2): one row per games
/// run directory (`ksobi games --out DIR`: DIR/config.json and DIR/games.jsonl, a run still
/// playing too) with its games, W-L-T, mean goal difference and its standard error, goals,
/// possession and falls per game; the differences between rows against the same opponent
/// (the kick-off's advantage: with minus without) with their standard errors; the thesis's
/// values beside; and pictures: each row's running mean goal difference over its games and
/// its goal-difference histogram. Bad input throws InputError naming the file and line.

#include <string>
#include <vector>

namespace ksobi::report {

/// One HTML fragment (<section id="games">...</section>, inline SVG) for the runs in `dirs`
/// (in that order); a short note when `dirs` is empty.
std::string RenderGamesSection(const std::vector<std::string>& dirs);

/// The games run directories a report of RUN_DIR shows by default: RUN_DIR/games/* that hold
/// a config.json, sorted by name.
std::vector<std::string> GamesRunsIn(const std::string& run_dir);

}  // namespace ksobi::report
