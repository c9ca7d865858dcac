#include "ksobi/skill/formats/skill_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ksobi/common/error.h"

namespace ksobi::skill {
namespace {

using namespace robot;

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }
std::string Tmp(const std::string& f) {
  return (std::filesystem::temp_directory_path() / ("ksobi_io_" + f)).string();
}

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
  EXPECT_EQ(LoadSkill(Data("kick_short_left.skl"), "kick_short_right",
                      {Data("kick_short_left_params.txt")})
                .name,
            "kick_short_right");
}

TEST(SkillIo, LeagueFilesLoadClampedWithWarnings) {
  const std::string skl = Tmp("league.skl");
  {
    std::ofstream(skl)
        << "STARTSKILL get_up\nSTARTSTATE\nsettar EFF_LL4 -211.33 end\nwait 0.5 end\n"
           "ENDSTATE\nENDSKILL\n";
  }
  const std::string xml = Tmp("league.xml");
  {
    std::ofstream(xml) << "<behavior>\n<slot delta=\"0.5\"><move id=\"9\" angle=\"5\"/></slot>\n"
                          "</behavior>\n";
  }
  std::vector<std::string> warnings;
  EXPECT_EQ(LoadSkill(skl, "", {}, {.warnings = &warnings}).keyframes[0].joints[kLle4].angle, -130);
  EXPECT_EQ(LoadSkill(xml, "", {}, {.warnings = &warnings}).keyframes[0].joints[kRle4].angle, 1);
  EXPECT_EQ(
      warnings,
      (std::vector<std::string>{
          skl +
              ":3: warning: angle -211.33 of EFF_LL4 outside the range -130 .. 1, clamped to -130",
          xml + ":2: warning: angle 5 of joint rle4 (id 9) outside its range -130 .. 1, clamped to "
                "1"}));

  // without a list the loader writes them to stderr, one line each
  testing::internal::CaptureStderr();
  const auto all = LoadSkills(skl);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), warnings[0] + "\n");
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(Validate(all[0], MakeNao(0)), "");

  // strict: refused, naming file, line and joint
  for (const std::string& f : {skl, xml}) {
    try {
      LoadSkills(f, {}, {.strict = true});
      FAIL() << f << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(f + ":", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    }
  }

  // ksobi's own JSON keeps refusing them
  Skill s = LoadSkill(Data("stand.json"));
  s.keyframes[0].Set(kLle4, 5);
  SaveSkills(Tmp("out_of_range.json"), {s});
  EXPECT_THROW(LoadSkill(Tmp("out_of_range.json"), "", {}, {.warnings = &warnings}), InputError);
}

TEST(SkillIo, ErrorsNameTheFile) {
  try {
    LoadSkill(Data("kick_short_left.skl"));  // without its parameter file
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kick_short_left.skl:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(
                  "the skill uses parameter 'crouch': give its parameter file with --params"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LoadSkills("x.txt"), InputError);
  EXPECT_THROW(LoadSkills(Tmp("does_not_exist.json")), InputError);
  EXPECT_THROW(LoadSkill(Data("stand.json"), "nope"), InputError);
  EXPECT_THROW(SaveSkills(Tmp("two.xml"), {Skill{}, Skill{}}), InputError);
}

}  // namespace
}  // namespace ksobi::skill
