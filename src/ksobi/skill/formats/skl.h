#pragma once
/// UT Austin Villa `.skl` skill files and their `name<TAB>value` parameter files
/// (docs/skill-formats.md section 1a).
///
/// Reading: `$name` is replaced textually from the parameters (outside comments, line by
/// line), then STARTSKILL / STATE / macro structure is parsed. settar, inctar, setscale,
/// reset and wait are supported; setfoot, STARTCURVE, controlpoint and stabilize need
/// inverse kinematics and are rejected. Within one state later macros override earlier
/// ones for the same joint, except that inctar adds to a target set earlier in the same
/// state (to an absolute one it stays absolute; two inctars add up), as UT executes them.
/// Comment lines "# ksobi-meta KEY VALUE" outside other code carry Skill::metadata: those
/// after the previous skill and before the end of a skill (or before a REFLECTSKILL)
/// belong to that skill. All errors are InputError("source:line: what").

#include <map>
#include <string>
#include <vector>

#include "ksobi/skill/skill.h"

namespace ksobi::skill {

/// Reads name<TAB>value parameter files; later files override earlier keys. Lines starting
/// '#' are skipped; a line starting "/*" opens a block comment closed by a line that is
/// exactly "*/"; lines without a TAB are ignored. The value is everything after the first
/// TAB (a trailing CR is dropped). Throws InputError for an unreadable file or an
/// unterminated block comment.
std::map<std::string, std::string> ReadParamFiles(const std::vector<std::string>& paths);

/// Parses .skl text; `source` names the file in errors. Returns every skill in file order,
/// REFLECTSKILL ones included (skill::Mirror of the named earlier skill, with the new name).
/// Accepts UT effector names (EFF_LL3) and SimSpark ones (lle3).
///
/// Targets outside the joint ranges of robot::MakeNao(4) follow UT's executor, which clamps
/// a target whenever it sets one: settar stores the clamped angle; an inctar on a target the
/// skill has set (by settar or reset, in this state or an earlier one) adds to the clamped
/// target and clamps the sum, stored as an absolute target in a state that set the joint
/// and as the increment that reaches the clamped sum otherwise. An inctar on a target the
/// skill never set stays as written (the executor clamps it when it runs). Each clamp is
/// reported through `range` ("file:line: warning: ..."), or refused if range.strict.
std::vector<Skill> ParseSkl(const std::string& text, const std::string& source,
                            const std::map<std::string, std::string>& params,
                            const RangePolicy& range = {});

/// Reads the parameter files (in order) and parses the .skl file at `path`.
std::vector<Skill> ReadSkl(const std::string& path, const std::vector<std::string>& param_files,
                           const RangePolicy& range = {});

/// Writes skills as .skl: per keyframe STARTSTATE, settar for absolute joints, inctar for
/// relative ones, setscale for joints with a scale, wait HOLD end, ENDSTATE. Numbers are
/// written in shortest round-trip form, so reading back gives bit-identical doubles;
/// metadata entries become "# ksobi-meta KEY VALUE" lines before STARTSKILL ('%', control
/// characters, spaces in keys and leading/trailing spaces in values are %XX-escaped).
/// Angles of joints without a target are not written. Throws InputError for a skill name
/// that cannot be read back (empty, a keyword, whitespace, '#' or '$') and for non-finite numbers.
std::string WriteSkl(const std::vector<Skill>& skills);

}  // namespace ksobi::skill
