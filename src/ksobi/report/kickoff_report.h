#pragma once
/// The kickoff section of the HTML report: the joint optimization's learning curve
/// (DIR/stats.csv of `ksobi kickoff optimize`), and the goal rates per formation and the
/// times to goal (DIR/kickoff_eval.json of `ksobi kickoff evaluate -o DIR`). Either file may
/// be missing; bad input throws InputError naming the file.

#include <string>

namespace ksobi::report {

/// One HTML fragment (<section>...</section>, inline SVG) for the kickoff files in
/// `dir`; a short note when neither file is there.
std::string RenderKickoffSection(const std::string& dir);

}  // namespace ksobi::report
