#pragma once
/// The report's approach section (issue 20): RUN_DIR/approach/*.json, each one experiment as
/// `ksobi approach experiment|evaluate --json --per-trial` writes it (box_<mode>.json,
/// anywhere.json): a table of the success rates with their intervals, failures, distances and
/// times, and per experiment a heatmap of the success over the start positions.
#include <string>

namespace ksobi::report {

/// The <section> for the approach files in `dir`; InputError naming a malformed file.
std::string RenderApproachSection(const std::string& dir);

}  // namespace ksobi::report
