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

/// One `name<TAB>value` line of a parameter file.
struct SklParam {
  std::string value;
  std::string source;  ///< the parameter file ("": the value came from elsewhere)
  int line = 0;
};

/// A line of a parameter file that league agents skip although it names a parameter.
struct SkippedParamLine {
  std::string why;  ///< e.g. "parameter 'crouch' has no value"
  std::string source;
  int line = 0;
};

/// What a .skl file's `$name`s are replaced from.
struct SklParams {
  std::map<std::string, SklParam> values;
  /// The skipped lines by the name they start with: no TAB ("crouch", "crouch 5") or no
  /// value ("crouch<TAB>"); the last one of each name.
  std::map<std::string, SkippedParamLine> skipped;
  /// The parameter files read, in order; from_files false: the values came from elsewhere
  /// (ParseSkl with a map).
  std::vector<std::string> files;
  bool from_files = false;
};

/// Reads name<TAB>value parameter files as UT Austin Villa's agents do; later files override
/// earlier keys. Lines starting '#' are skipped; a line starting "/*" opens a block comment
/// closed by a line that is exactly "*/"; the value is everything after the first TAB (a
/// trailing CR is dropped). What UT's agents skip silently is skipped with a warning
/// ("file:line: warning: ...", appended to `warnings` if given): a line without a TAB (but
/// blank lines and "//" comments), a parameter without a value or with only spaces (an
/// earlier file's value of it stays), and the rest of a file after a block comment that is never
/// closed. Throws InputError for an unreadable file.
SklParams ReadSklParams(const std::vector<std::string>& paths,
                        std::vector<std::string>* warnings = nullptr);
/// The values of ReadSklParams(paths), warnings dropped.
std::map<std::string, std::string> ReadParamFiles(const std::vector<std::string>& paths);

/// Parses .skl text; `source` names the file in errors. Returns every skill in file order,
/// REFLECTSKILL ones included (skill::Mirror of the named earlier skill, with the new name).
/// Accepts UT effector names (EFF_LL3) and SimSpark ones (lle3).
///
/// A parameter's value is pasted in as text, as UT does; `params` come from no file (ReadSkl
/// reads parameter files).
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

/// Reads the parameter files (ReadSklParams, in order; their warnings go to
/// `param_warnings`) and parses the .skl file at `path`. An error in a value pasted in (e.g.
/// "expected a number, found 'abc'") names the parameter file and line of the value, and the .skl
/// line that uses it. A `$name` without a value names the skipped line of a parameter file that has
/// the name, if any; else, without parameter files, says that the skill uses the parameter and that
/// its parameter file is given with --params.
std::vector<Skill> ReadSkl(const std::string& path, const std::vector<std::string>& param_files,
                           const RangePolicy& range = {},
                           std::vector<std::string>* param_warnings = nullptr);

/// Writes skills as .skl: per keyframe STARTSTATE, settar for absolute joints, inctar for
/// relative ones, setscale for joints with a scale, wait HOLD end, ENDSTATE. Numbers are
/// written in shortest round-trip form, so reading back gives bit-identical doubles;
/// metadata entries become "# ksobi-meta KEY VALUE" lines before STARTSKILL ('%', control
/// characters, spaces in keys and leading/trailing spaces in values are %XX-escaped).
/// Angles of joints without a target are not written. Throws InputError for a skill name
/// that cannot be read back (empty, a keyword, whitespace, '#' or '$') and for non-finite numbers.
std::string WriteSkl(const std::vector<Skill>& skills);

}  // namespace ksobi::skill
