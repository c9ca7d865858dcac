#pragma once
/// ksobi's native skill format (JSON, versioned; docs/skill-format.md). Lossless: every
/// value of the skill model is kept, doubles round-trip exactly.

#include <string>
#include <vector>

#include "ksobi/skill/skill.h"

namespace ksobi::skill {

inline constexpr int kJsonFormatVersion = 1;

/// Parses one skill object or {"skills": [...]}; `source` names the file in errors.
/// Throws InputError naming the source, line (for syntax errors) and the field.
std::vector<Skill> ParseSkillJson(const std::string& text, const std::string& source);
/// One skill -> a skill object; several -> {"format", "version", "skills": [...]}.
std::string WriteSkillJson(const std::vector<Skill>& skills);

}  // namespace ksobi::skill
