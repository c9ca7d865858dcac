#include "ksobi/skill/formats/skill_io.h"

#include <cstdio>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/skill/formats/fcp_xml.h"
#include "ksobi/skill/formats/json_format.h"
#include "ksobi/skill/formats/skl.h"

namespace ksobi::skill {

Format FormatOf(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".json") return Format::kJson;
  if (ext == ".skl") return Format::kSkl;
  if (ext == ".xml") return Format::kFcpXml;
  throw InputError(path, 0, "unknown skill format '" + ext + "' (expected .json, .skl or .xml)");
}

ExecutorKind ChooseExecutor(const std::string& path, const Skill& s, bool force_slot) {
  if (force_slot || FormatOf(path) == Format::kFcpXml) return ExecutorKind::kSlot;
  const auto it = s.metadata.find(kMetaExecutor);
  return ExecutorKindOf(it != s.metadata.end() && it->second == "slot");
}

bool UsesSlotExecutor(const std::string& path, const Skill& s) {
  return ChooseExecutor(path, s) == ExecutorKind::kSlot;
}

std::vector<Skill> LoadSkills(const std::string& path, const std::vector<std::string>& param_files,
                              const RangePolicy& range) {
  std::vector<std::string> to_stderr;
  RangePolicy policy = range;
  if (!policy.warnings) policy.warnings = &to_stderr;
  std::vector<Skill> skills;
  switch (FormatOf(path)) {
    case Format::kJson:
      skills = ParseSkillJson(ReadFile(path), path);
      break;
    case Format::kSkl: {
      // the parameter files' warnings (lines league agents skip) always go to stderr
      std::vector<std::string> param_warnings;
      auto report = [&] {
        for (const std::string& w : param_warnings) std::fprintf(stderr, "%s\n", w.c_str());
      };
      try {
        skills = ReadSkl(path, param_files, policy, &param_warnings);
      } catch (const InputError&) {
        report();  // before the error they may explain
        throw;
      }
      report();
      break;
    }
    case Format::kFcpXml:
      skills = {ReadFcpXml(path, policy)};
      break;
  }
  for (const std::string& w : to_stderr) std::fprintf(stderr, "%s\n", w.c_str());
  return skills;
}

Skill LoadSkill(const std::string& path, const std::string& name,
                const std::vector<std::string>& param_files, const RangePolicy& range) {
  std::vector<Skill> all = LoadSkills(path, param_files, range);
  if (all.empty()) throw InputError(path, 0, "no skill in file");
  if (name.empty()) return all.front();
  std::string names;
  for (auto& s : all) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(path, 0, "no skill named '" + name + "' (the file has: " + names + ")");
}

void SaveSkills(const std::string& path, const std::vector<Skill>& skills) {
  std::string text;
  switch (FormatOf(path)) {
    case Format::kJson:
      text = WriteSkillJson(skills);
      break;
    case Format::kSkl:
      text = WriteSkl(skills);
      break;
    case Format::kFcpXml:
      if (skills.size() != 1) throw InputError(path, 0, "a slot XML file holds exactly one skill");
      text = WriteFcpXml(skills[0]);
      break;
  }
  WriteFileAtomic(path, text);
}

}  // namespace ksobi::skill
