#include "ksobi/skill/formats/skill_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "ksobi/common/error.h"

namespace ksobi::skill {
namespace {

using namespace robot;

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }
std::string Tmp(const std::string& f) { return (std::filesystem::temp_directory_path() / ("ksobi_io_" + f)).string(); }

TEST(SkillIo, JsonToSklToJsonKeepsEverything) {
  const Skill s = LoadSkill(Data("kick_short_left.json"));
  SaveSkills(Tmp("k.skl"), {s});
  const Skill back = LoadSkill(Tmp("k.skl"));
  EXPECT_EQ(back, s);  // .skl holds targets, increments, scales, holds and (as comments) metadata
  SaveSkills(Tmp("k.json"), {back});
  EXPECT_EQ(LoadSkill(Tmp("k.json")), s);
}

TEST(SkillIo, SlotExecutorFromTheFormatOrTheMetadata) {
  Skill s = LoadSkill(Data("kick_short_left.json"));
  EXPECT_FALSE(UsesSlotExecutor(Data("kick_short_left.json"), s));
  EXPECT_TRUE(UsesSlotExecutor(Data("kick_short_left.xml"), s));
  // an optimized slot skill saved as JSON keeps its executor in the metadata
  s.metadata[kMetaExecutor] = "slot";
  SaveSkills(Tmp("slot.json"), {s});
  EXPECT_TRUE(UsesSlotExecutor(Tmp("slot.json"), LoadSkill(Tmp("slot.json"))));
  s.metadata[kMetaExecutor] = "keyframe";
  EXPECT_FALSE(UsesSlotExecutor(Tmp("slot.json"), s));
}

TEST(SkillIo, JsonToXmlToJsonKeepsAnglesHoldsAndMetadata) {
  const Skill s = LoadSkill(Data("kick_short_left.json"));
  SaveSkills(Tmp("k.xml"), {s});
  const Skill back = LoadSkill(Tmp("k.xml"));
  ASSERT_EQ(back.keyframes.size(), s.keyframes.size());
  for (size_t i = 0; i < s.keyframes.size(); ++i) {
    EXPECT_EQ(back.keyframes[i].hold, s.keyframes[i].hold);
    for (int j = 0; j < kMaxJoints; ++j) {
      EXPECT_EQ(back.keyframes[i].joints[j].mode, s.keyframes[i].joints[j].mode);
      EXPECT_EQ(back.keyframes[i].joints[j].angle, s.keyframes[i].joints[j].angle);
      EXPECT_FALSE(back.keyframes[i].joints[j].scale.has_value());  // slots have no scales
    }
  }
  for (const auto& [k, v] : s.metadata) EXPECT_EQ(back.metadata.at(k), v) << k;
}

TEST(SkillIo, SklWithParamsAndReflect) {
  const auto all = LoadSkills(Data("kick_short_left.skl"), {Data("kick_short_left_params.txt")});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].name, "kick_short_right");
  EXPECT_EQ(all[1], Mirror(all[0], "kick_short_right"));
  EXPECT_EQ(LoadSkill(Data("kick_short_left.skl"), "kick_short_right", {Data("kick_short_left_params.txt")}).name,
            "kick_short_right");
}

TEST(SkillIo, ErrorsNameTheFile) {
  try {
    LoadSkill(Data("kick_short_left.skl"));  // without its parameter file
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kick_short_left.skl:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown parameter"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadSkills("x.txt"), InputError);
  EXPECT_THROW(LoadSkills(Tmp("does_not_exist.json")), InputError);
  EXPECT_THROW(LoadSkill(Data("stand.json"), "nope"), InputError);
  EXPECT_THROW(SaveSkills(Tmp("two.xml"), {Skill{}, Skill{}}), InputError);
}

}  // namespace
}  // namespace ksobi::skill
