#pragma once
/// Reading and writing skills in any supported format, chosen by the file extension:
/// .json (ksobi native), .skl (UT Austin Villa, with parameter files), .xml (FC Portugal slots).

#include <string>
#include <vector>

#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::skill {

enum class Format { kJson, kSkl, kFcpXml };

/// Throws InputError for an unknown extension.
Format FormatOf(const std::string& path);
/// The executor for `s` (loaded from `path`): the slot executor if `force_slot` (a --slot
/// flag), for an FC Portugal XML file, or with metadata executor = "slot" (written e.g. by an
/// optimization of a slot skill); else the keyframe executor. Build it with MakeExecutor.
ExecutorKind ChooseExecutor(const std::string& path, const Skill& s, bool force_slot = false);
/// ChooseExecutor(path, s) == ExecutorKind::kSlot.
bool UsesSlotExecutor(const std::string& path, const Skill& s);
/// All skills of a file. `param_files` are used by .skl (later files override); the lines of
/// them that league agents skip are reported on stderr ("file:line: warning: ...").
/// League files (.skl, .xml) with finite targets outside the joint ranges load as the
/// league's agents run them, clamped (ParseSkl, ParseFcpXml); `range` decides whether they
/// are refused (strict) and where the "file:line: warning: ..." lines go: into
/// range.warnings, or, if that is nullptr, to stderr, one line each. JSON (ksobi's own
/// format) always refuses targets outside the ranges.
std::vector<Skill> LoadSkills(const std::string& path,
                              const std::vector<std::string>& param_files = {},
                              const RangePolicy& range = {});
/// One skill by name (empty: the first). Throws InputError if the name is not in the file.
Skill LoadSkill(const std::string& path, const std::string& name = "",
                const std::vector<std::string>& param_files = {}, const RangePolicy& range = {});
/// Writes atomically (temporary file, then rename). Slot XML holds one skill.
void SaveSkills(const std::string& path, const std::vector<Skill>& skills);

}  // namespace ksobi::skill
