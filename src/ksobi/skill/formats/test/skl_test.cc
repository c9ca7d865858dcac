#include "ksobi/skill/formats/skl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "ksobi/common/error.h"
#include "ksobi/robot/joints.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/test/lockstep.h"

namespace ksobi::skill {
namespace {

using namespace robot;

// the example files; KSOBI_SKL_TEST_DATA may name the folder, else it sits next to this file
std::string DataPath(const std::string& name) {
#ifdef KSOBI_SKL_TEST_DATA
  return std::string(KSOBI_SKL_TEST_DATA) + "/" + name;
#else
  return (std::filesystem::path(__FILE__).parent_path() / "data" / name).string();
#endif
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// the message of the InputError that parsing throws, or "no error"
std::string ErrorOf(const std::string& text, const std::map<std::string, std::string>& params = {},
                    const RangePolicy& range = {}) {
  try {
    ParseSkl(text, "bad.skl", params, range);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// one skill with one state whose body starts on line 3
std::string Wrap(const std::string& body) {
  return "STARTSKILL A\nSTARTSTATE\n" + body + "\nENDSTATE\nENDSKILL\n";
}

// "" if the skills are identical field by field, else the first difference (for readable
// failures; the tests check operator== as well)
std::string Diff(const Keyframe& a, const Keyframe& b) {
  if (a.hold != b.hold) return "hold " + std::to_string(a.hold) + " != " + std::to_string(b.hold);
  for (int j = 0; j < kMaxJoints; ++j) {
    const JointTarget &x = a.joints[j], &y = b.joints[j];
    const std::string name(EffectorName(j));
    if (x.mode != y.mode) return name + ": mode differs";
    if (x.angle != y.angle)
      return name + ": angle " + std::to_string(x.angle) + " != " + std::to_string(y.angle);
    if (x.scale != y.scale) return name + ": scale differs";
  }
  return "";
}

std::string Diff(const Skill& a, const Skill& b) {
  if (a.name != b.name) return "name " + a.name + " != " + b.name;
  if (a.metadata != b.metadata) return a.name + ": metadata differs";
  if (a.keyframes.size() != b.keyframes.size()) return a.name + ": number of keyframes differs";
  for (size_t i = 0; i < a.keyframes.size(); ++i) {
    const std::string d = Diff(a.keyframes[i], b.keyframes[i]);
    if (!d.empty()) return a.name + ", keyframe " + std::to_string(i) + ", " + d;
  }
  return "";
}

std::string Diff(const std::vector<Skill>& a, const std::vector<Skill>& b) {
  if (a.size() != b.size()) return "number of skills differs";
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string d = Diff(a[i], b[i]);
    if (!d.empty()) return d;
  }
  return "";
}

const std::vector<std::string> kBothParams = {DataPath("example_params.txt"),
                                              DataPath("example_params_override.txt")};

TEST(SklParams, ReadsSkippingCommentsAndOverridesInOrder) {
  const auto p = ReadParamFiles({DataPath("example_params.txt")});
  EXPECT_EQ(p.size(), 6u);
  EXPECT_EQ(p.at("crouch_hip"), "20");  // the 99 inside the block comment is skipped
  EXPECT_EQ(p.at("kick_swing"), "45");
  EXPECT_EQ(p.count("// a line without a tab is ignored"), 0u);
  EXPECT_EQ(ReadParamFiles(kBothParams).at("kick_swing"), "50");
  EXPECT_EQ(ReadParamFiles({kBothParams[1], kBothParams[0]}).at("kick_swing"), "45");
}

TEST(SklParams, ValueIsEverythingAfterTheFirstTab) {
  const auto path = WriteTemp("tabs.txt", "a\tb\tc\r\n#x\t1\nempty\t\n");
  const auto p = ReadParamFiles({path});
  EXPECT_EQ(p.at("a"), "b\tc");
  EXPECT_EQ(p.count("empty"), 0u);  // no value: skipped, as UT's agents skip it
  EXPECT_EQ(p.count("#x"), 0u);
}

// what UT's agents skip silently is skipped with a warning naming the file and line
TEST(SklParams, SkipsWhatLeagueAgentsSkipWithAWarning) {
  const auto first = WriteTemp("first.txt", "crouch\t20\nlift\t5\n");
  const auto second = WriteTemp("second.txt",
                                "// a comment\n\n  \ncrouch\t\nlift 7\nswing\nkick\t \r\n"
                                "gain\t2\n/* open\nlate\t1\n");
  std::vector<std::string> warnings;
  const SklParams p = ReadSklParams({first, second}, &warnings);
  EXPECT_EQ(p.values.at("crouch").value, "20");  // an empty value keeps the earlier file's
  EXPECT_EQ(p.values.at("crouch").source, first);
  EXPECT_EQ(p.values.at("crouch").line, 1);
  EXPECT_EQ(p.values.at("lift").value, "5");
  EXPECT_EQ(p.values.at("gain").line, 8);
  EXPECT_EQ(p.values.count("kick"), 0u);
  EXPECT_EQ(p.values.count("late"), 0u);  // after the block comment that is never closed
  EXPECT_EQ(p.files, (std::vector<std::string>{first, second}));
  EXPECT_TRUE(p.from_files);
  const std::vector<std::string> want = {
      second + ":4: warning: parameter 'crouch' has no value: skipped, as league agents do",
      second +
          ":5: warning: no TAB in 'lift 7' (a parameter is name<TAB>value): skipped, as league "
          "agents do",
      second +
          ":6: warning: no TAB in 'swing' (a parameter is name<TAB>value): skipped, as league "
          "agents do",
      second + ":7: warning: parameter 'kick' has no value: skipped, as league agents do",
      second +
          ":9: warning: block comment not closed by a line '*/': the rest of the file is "
          "skipped, as league agents do"};
  EXPECT_EQ(warnings, want);
  EXPECT_EQ(p.skipped.at("lift").line, 5);
  EXPECT_EQ(p.skipped.at("swing").source, second);
}

// "crouch<TAB>abc": the error names the parameter file's line, and the .skl line using it
TEST(SklParams, AnErrorInAPastedValueNamesTheParameterLine) {
  const auto params = WriteTemp("bad_value.txt", "# kick\nlift\t10\ncrouch\tabc\n");
  const auto skl = WriteTemp("uses.skl", Wrap("settar EFF_LL3 ( 5 + $crouch ) end\nwait 1 end"));
  try {
    ReadSkl(skl, {params});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), params +
                                         ":3: the value 'abc' of parameter 'crouch' does not fit "
                                         "where " +
                                         skl + ":3 uses $crouch: expected a number, found 'abc'");
  }
  // the same value, valid: no error; an error next to a good value stays the .skl's
  const auto good = WriteTemp("good_value.txt", "crouch\t-( 2 * 3 )\n");
  EXPECT_EQ(ReadSkl(skl, {good})[0].keyframes[0].joints[kLle3].angle, -1);
  const auto after =
      WriteTemp("after.skl", Wrap("settar EFF_LL3 $crouch EFF_XX 1 end\nwait 1 end"));
  try {
    ReadSkl(after, {good});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), after + ":3: unknown joint 'EFF_XX'");
  }
}

// "crouch" without a value: the error names the line league agents skip
TEST(SklParams, AParameterWithoutAValueNamesItsLine) {
  const auto params = WriteTemp("no_value.txt", "lift\t10\ncrouch\n");
  const auto skl = WriteTemp("uses2.skl", Wrap("settar EFF_LL3 $crouch end\nwait 1 end"));
  try {
    ReadSkl(skl, {params});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              params + ":2: no TAB in 'crouch' (a parameter is name<TAB>value), and " + skl +
                  ":3 uses $crouch (league agents skip the line too)");
  }
  // not in any file: the files are named; no file at all: say how to give it
  const auto other = WriteTemp("other.txt", "lift\t10\n");
  try {
    ReadSkl(skl, {other});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              skl + ":3: unknown parameter '$crouch' (not in " + other + ")");
  }
  try {
    ReadSkl(skl, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              skl + ":3: the skill uses parameter 'crouch': give its parameter file with --params");
  }
}

TEST(SklParams, Errors) {
  const std::string missing = testing::TempDir() + "/no_such_params.txt";
  try {
    ReadParamFiles({missing});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open file");
  }
}

Skill ExpectedKickLeft(double swing) {
  const auto reset = DefaultResetPose();
  Skill s;
  s.name = "SKILL_KSOBI_KICK_LEFT";
  s.metadata = {{"kick_keyframe", "2"}, {"start_pose", "-0.18,0.05,10"}};
  Keyframe lean;
  for (int j = kLle1; j <= kRle6; ++j) lean.Set(j, reset[j]);
  lean.Set(kLle2, 8);
  lean.Set(kRle2, 8);
  lean.Set(kLle6, -8);
  lean.Set(kRle6, -8);
  lean.hold = 0.2;
  Keyframe lift;
  lift.Increment(kLle3, -10);
  lift.Increment(kLle4, -60);
  lift.Increment(kLle5, 15);
  lift.hold = 0.16;
  Keyframe swing_kf;
  swing_kf.Set(kLle3, swing - 5, 1.5);
  swing_kf.Set(kLle4, -10, 1.5);
  swing_kf.Set(kLle5, 10);
  swing_kf.hold = 0.12;
  Keyframe recover;
  for (int j = kLle1; j <= kLle6; ++j) recover.Set(j, reset[j]);
  recover.joints[kLle3].scale = 1;
  recover.joints[kLle4].scale = 1;
  recover.hold = 0.5;
  s.keyframes = {lean, lift, swing_kf, recover};
  return s;
}

TEST(SklRead, GoldenExamples) {
  const auto skills = ReadSkl(DataPath("examples.skl"), kBothParams);
  ASSERT_EQ(skills.size(), 4u);
  EXPECT_EQ(skills[0].name, "SKILL_KSOBI_STAND");
  EXPECT_EQ(skills[1].name, "SKILL_KSOBI_CROUCH");
  EXPECT_EQ(skills[2].name, "SKILL_KSOBI_KICK_LEFT");
  EXPECT_EQ(skills[3].name, "SKILL_KSOBI_KICK_RIGHT");

  // stand: reset of every part = the default pose on the 22 base joints, toes untouched
  const Skill& stand = skills[0];
  ASSERT_EQ(stand.keyframes.size(), 1u);
  const auto reset = DefaultResetPose();
  for (int j = 0; j < kNumBaseJoints; ++j) {
    EXPECT_EQ(stand.keyframes[0].joints[j].mode, TargetMode::kAbsolute) << j;
    EXPECT_EQ(stand.keyframes[0].joints[j].angle, reset[j]) << j;
    EXPECT_FALSE(stand.keyframes[0].joints[j].scale) << j;
  }
  EXPECT_EQ(stand.keyframes[0].joints[kLle7].mode, TargetMode::kNone);
  EXPECT_EQ(stand.keyframes[0].joints[kLae1].angle, -50);
  EXPECT_EQ(stand.keyframes[0].joints[kRae2].angle, -30);
  EXPECT_EQ(stand.keyframes[0].joints[kRle6].angle, 6);
  EXPECT_EQ(stand.keyframes[0].hold, 0.5);
  EXPECT_EQ(stand.metadata, (std::map<std::string, std::string>{{"robot_type", "4"}}));

  // crouch: "( -$crouch_knee - $crouch_hip )" pastes to ( --40 - 20 ) = 20
  const Skill& crouch = skills[1];
  ASSERT_EQ(crouch.keyframes.size(), 1u);
  Keyframe c;
  for (int j : {kLle3, kRle3}) c.Set(j, 20);
  for (int j : {kLle4, kRle4}) c.Set(j, -40);
  for (int j : {kLle5, kRle5}) c.Set(j, 20);
  c.hold = 0.1 + 0.1 * 2;
  EXPECT_EQ(Diff(crouch.keyframes[0], c), "");
  EXPECT_NE(crouch.keyframes[0].hold, 0.4);
  EXPECT_TRUE(crouch.metadata.empty());

  EXPECT_EQ(Diff(skills[2], ExpectedKickLeft(50)), "");
  EXPECT_EQ(skills[2].keyframes[2].joints[kLle3].angle, 45);

  // REFLECTSKILL = Mirror, with the start pose mirrored too
  EXPECT_EQ(Diff(skills[3], Mirror(skills[2], "SKILL_KSOBI_KICK_RIGHT")), "");
  EXPECT_EQ(skills[3].keyframes[0].joints[kLle2].angle, -8);
  EXPECT_EQ(skills[3].keyframes[0].joints[kRle6].angle, 8);
  EXPECT_EQ(skills[3].keyframes[2].joints[kRle3].angle, 45);
  EXPECT_EQ(skills[3].keyframes[2].joints[kRle3].scale, 1.5);
  EXPECT_EQ(skills[3].keyframes[1].joints[kRle4].mode, TargetMode::kRelative);
  EXPECT_EQ(skills[3].keyframes[2].joints[kLle3].mode, TargetMode::kNone);
  EXPECT_EQ(skills[3].metadata.at("kick_keyframe"), "2");
  EXPECT_NE(skills[3].metadata.at("start_pose"), skills[2].metadata.at("start_pose"));

  for (const Skill& s : skills) EXPECT_EQ(Validate(s, MakeNao(4)), "") << s.name;
}

TEST(SklRead, ParameterFileOrderChangesTheKick) {
  const auto skills = ReadSkl(DataPath("examples.skl"), {DataPath("example_params.txt")});
  EXPECT_EQ(Diff(skills[2], ExpectedKickLeft(45)), "");
  EXPECT_EQ(skills[2].keyframes[2].joints[kLle3].angle, 40);
}

TEST(SklRead, MacroCombinationsWithinAState) {
  const auto s = ParseSkl(Wrap("inctar lle3 5 EFF_LL3 2 EFF_LL4 -1 end\n"
                               "settar EFF_LL4 -20 EFF_LL5 3 EFF_LL5 4 end\n"
                               "setscale he1 2 EFF_LL4 0.5 end\n"
                               "wait 0.02 end"),
                          "t.skl", {});
  const Keyframe& k = s.at(0).keyframes.at(0);
  EXPECT_EQ(k.joints[kLle3].mode, TargetMode::kRelative);  // two inctars add up
  EXPECT_EQ(k.joints[kLle3].angle, 7);
  EXPECT_EQ(k.joints[kLle4].mode, TargetMode::kAbsolute);  // settar overrides inctar
  EXPECT_EQ(k.joints[kLle4].angle, -20);
  EXPECT_EQ(k.joints[kLle4].scale, 0.5);
  EXPECT_EQ(k.joints[kLle5].angle, 4);
  EXPECT_EQ(k.joints[kHe1].mode, TargetMode::kNone);  // setscale alone keeps the mode
  EXPECT_EQ(k.joints[kHe1].scale, 2);
  EXPECT_EQ(k.NumTargets(), 3);
}

TEST(SklRead, ExpressionsAndLayout) {
  // no spaces needed around operators; newlines inside an expression; unary chains
  const auto s = ParseSkl(Wrap("settar EFF_LL3(1+2*3-4/2)EFF_LL4 -\n(2*(3+\n4)) EFF_LL5 - -+1.5e1\n"
                               "EFF_LL6 .5 EFF_LL2 2. end wait $t end"),
                          "t.skl", {{"t", "(0.5)"}});
  const Keyframe& k = s.at(0).keyframes.at(0);
  EXPECT_EQ(k.joints[kLle3].angle, 5);
  EXPECT_EQ(k.joints[kLle4].angle, -14);
  EXPECT_EQ(k.joints[kLle5].angle, 15);
  EXPECT_EQ(k.joints[kLle6].angle, 0.5);
  EXPECT_EQ(k.joints[kLle2].angle, 2);
  EXPECT_EQ(k.hold, 0.5);
}

TEST(SklWrite, ExactText) {
  Skill s;
  s.name = "SKILL_X";
  s.metadata = {{"kick_keyframe", "0"}};
  Keyframe k;
  k.Set(kLle3, 25.5);
  k.Increment(kRle4, -0.1, 1.25);
  k.joints[kHe2].scale = 0.5;
  k.hold = 0.3;
  s.keyframes = {k};
  EXPECT_EQ(WriteSkl({s}),
            "# ksobi-meta kick_keyframe 0\n"
            "STARTSKILL SKILL_X\n"
            "STARTSTATE\n"
            "settar EFF_LL3 25.5 end\n"
            "inctar EFF_RL4 -0.1 end\n"
            "setscale EFF_H2 0.5 EFF_RL4 1.25 end\n"
            "wait 0.3 end\n"
            "ENDSTATE\n"
            "ENDSKILL\n\n");
}

TEST(SklWrite, RoundTripIsBitIdentical) {
  Skill a;
  a.name = "kick.v2-left";
  a.metadata = {{"start_pose", "-0.2,0.05,0"},
                {"note", " two  spaces, 100% \n newline $x # hash "},
                {"key with space", ""},
                {"", "empty key"}};
  Keyframe k1;
  k1.Set(kLle3, 0.1);
  k1.Set(kLle4, -1.0 / 3.0, 1.0 / 7.0);
  k1.Set(kLle5, -0.0);
  k1.Set(kLle7, 4.9406564584124654e-324);
  k1.Increment(kRle3, 123456.789e10);
  k1.Increment(kRle7, -1e-300);
  k1.joints[kHe1].scale = 0.0;
  k1.hold = 0.1 + 0.2;
  Keyframe k2;  // empty keyframe: only a wait
  k2.hold = 1e-3;
  a.keyframes = {k1, k2};
  Skill b = Mirror(a, "b");
  b.metadata.clear();

  const std::string text = WriteSkl({a, b});
  const auto back = ParseSkl(text, "rt.skl", {});
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(Diff(back[0], a), "");
  EXPECT_TRUE(back[0] == a);
  EXPECT_EQ(Diff(back[1], b), "");
  EXPECT_TRUE(back[1] == b);
  EXPECT_TRUE(std::signbit(back[0].keyframes[0].joints[kLle5].angle));
  EXPECT_EQ(WriteSkl(back), text);

  // the golden skills survive too
  const auto ex = ReadSkl(DataPath("examples.skl"), kBothParams);
  const auto ex_back = ParseSkl(WriteSkl(ex), "ex.skl", {});
  EXPECT_EQ(Diff(ex_back, ex), "");
  EXPECT_TRUE(ex_back == ex);
}

TEST(SklWrite, RejectsWhatCannotBeReadBack) {
  Skill s;
  s.keyframes.resize(1);
  for (const std::string name : {"", "a b", "a#b", "a$b", "ENDSKILL"}) {
    s.name = name;
    EXPECT_THROW(WriteSkl({s}), InputError) << name;
  }
  s.name = "ok";
  s.keyframes[0].Set(kLle3, std::numeric_limits<double>::quiet_NaN());
  try {
    WriteSkl({s});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "skill 'ok': keyframe 0, EFF_LL3: angle is not finite");
  }
}

TEST(SklRead, MetadataBelongsToTheFollowingSkill) {
  const auto s = ParseSkl("# ksobi-meta a 1\n" + Wrap("wait 1 end") +
                              "#ksobi-meta b 2\n# ksobi-metax c 3\n"
                              "REFLECTSKILL A B # ksobi-meta d 4\n# ksobi-meta e 5\n",
                          "m.skl", {});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].metadata, (std::map<std::string, std::string>{{"a", "1"}}));
  EXPECT_EQ(s[1].metadata, (std::map<std::string, std::string>{{"a", "1"}, {"b", "2"}}));
}

TEST(SklRead, MalformedInputs) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Wrap("settar EFF_XX3 1 end\nwait 1 end"), "bad.skl:3: unknown joint 'EFF_XX3'"},
      {Wrap("settar llj3 1 end\nwait 1 end"), "bad.skl:3: unknown joint 'llj3'"},
      {Wrap("inctar EFF_LL3 1e308 * 10 end"), "bad.skl:3: expression result is not finite"},
      {Wrap("inctar EFF_LL3 1e999 end"), "bad.skl:3: number out of range '1e999'"},
      {Wrap("inctar EFF_LL3 $x end"), "bad.skl:3: expected a number, found 'nan'"},
      {Wrap("inctar EFF_LL3 (2 -\n 1) / (1 - 1) end"), "bad.skl:4: division by zero"},
      {Wrap("inctar EFF_LL3 25end wait 1 end"), "bad.skl:3: malformed number '25end'"},
      {Wrap("inctar EFF_LL3 1e+ end"), "bad.skl:3: malformed number '1e+'"},
      {Wrap("wait -0.5 end"), "bad.skl:3: hold time must be > 0"},
      {Wrap("wait 1 - 1 end"), "bad.skl:3: hold time must be > 0"},
      {Wrap("settar EFF_LL3 10\nwait 0.1 end"),
       "bad.skl:4: missing 'end' of 'settar' (line 3) before 'wait'"},
      {Wrap("wait 0.1"), "bad.skl:4: missing 'end' of 'wait' (line 3) before 'ENDSTATE'"},
      {Wrap("reset LEG_LEFT\n\nwait 1 end"),
       "bad.skl:5: missing 'end' of 'reset' (line 3) before 'wait'"},
      {"STARTSKILL A\nSTARTSTATE\nwait 0.1 end\n",
       "bad.skl:3: missing ENDSTATE (state started at line 2)"},
      {"STARTSKILL A\nSTARTSTATE\nwait 0.1 end\nENDSTATE\n\n",
       "bad.skl:5: missing ENDSKILL of skill 'A' (started at line 1)"},
      {"STARTSKILL A\nSTARTSTATE\nsettar EFF_LL3 1",
       "bad.skl:3: missing 'end' of 'settar' (line 3) at end of file"},
      {"STARTSKILL A\nSTARTSTATE\nwait 1 end\nENDSTATE\nSTARTSKILL B\n",
       "bad.skl:5: missing ENDSKILL of skill 'A' before 'STARTSKILL'"},
      {Wrap("wait 1 end\nSTARTSTATE"), "bad.skl:4: missing ENDSTATE before 'STARTSTATE'"},
      {Wrap("settar EFF_LL3 $kick end\nwait 1 end"), "bad.skl:3: unknown parameter '$kick'"},
      {Wrap("settar EFF_LL3 $ end"), "bad.skl:3: '$' without a parameter name"},
      {Wrap("settar EFF_LL3 (\n1 + 2 end\nwait 1 end"), "bad.skl:3: unbalanced parenthesis"},
      {Wrap("settar EFF_LL3 1 + 2) end"), "bad.skl:3: unbalanced parenthesis"},
      {Wrap("settar EFF_LL3 1 ) end"), "bad.skl:3: unbalanced parenthesis"},
      {Wrap("settarr EFF_LL3 1 end"), "bad.skl:3: unknown keyword 'settarr'"},
      {"# x\nSTARTSKIL A\n", "bad.skl:2: unknown keyword 'STARTSKIL'"},
      {"STARTSTATE\n", "bad.skl:1: unexpected 'STARTSTATE' outside a skill"},
      {Wrap("wait 1 end") + "REFLECTSKILL B C\n", "bad.skl:6: REFLECTSKILL of unknown skill 'B'"},
      {"", "bad.skl: no skills in file"},
      {"# only a comment\n\n", "bad.skl: no skills in file"},
      {Wrap("wait 1 end") + Wrap("wait 1 end"),
       "bad.skl:6: duplicate skill name 'A' (first defined at line 1)"},
      {Wrap("wait 1 end") + "REFLECTSKILL A A\n",
       "bad.skl:6: duplicate skill name 'A' (first defined at line 1)"},
      {Wrap("settar EFF_LL3 1 end"), "bad.skl:4: state without wait"},
      {Wrap("wait 1 end wait 2 end"), "bad.skl:3: state with more than one wait"},
      {Wrap("wait 1 end\nsetfoot LEG_LEFT 0 0 0 0 0 0 end"),
       "bad.skl:4: 'setfoot' is not supported yet (needs inverse kinematics)"},
      {Wrap("STARTCURVE LEG_LEFT"),
       "bad.skl:3: 'STARTCURVE' is not supported yet (needs inverse kinematics)"},
      {Wrap("stabilize LEG_LEFT 0 0 end"),
       "bad.skl:3: 'stabilize' is not supported yet (needs inverse kinematics)"},
      {Wrap("reset LEG_MIDDLE end"), "bad.skl:3: unknown body part 'LEG_MIDDLE'"},
      {Wrap("setscale EFF_LL3 -1 end"), "bad.skl:3: scale of EFF_LL3 must be >= 0 (got -1)"},
      {Wrap("settar end wait 1 end"), "bad.skl:3: 'settar' without joints"},
      {Wrap("wait 1 end end"), "bad.skl:3: unexpected 'end'"},
      {Wrap("wait 1 end , "), "bad.skl:3: unexpected character ','"},
      {"STARTSKILL A\nENDSKILL\n", "bad.skl:2: skill 'A' has no states"},
      {"STARTSKILL\nSTARTSTATE\n",
       "bad.skl:2: missing skill name after STARTSKILL (found 'STARTSTATE')"},
      {Wrap("settar EFF_LL3 " + std::string(100000, '(')),
       "bad.skl:3: expression nested too deeply"},
      {Wrap("settar EFF_LL3 " + std::string(100000, '-') + "1"),
       "bad.skl:3: expression nested too deeply"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(ErrorOf(text, {{"x", "nan"}}), expected) << text.substr(0, 200);
  }
}

// targets outside the joint ranges, as UT's executor runs them: clamped whenever a target is
// set, increments added to the clamped target and the sum clamped again
constexpr const char* kOutOfRange =
    "STARTSKILL A\n"
    "STARTSTATE\n"
    "settar EFF_LL4 -211.33 EFF_LL3 120 EFF_LL5 10 end\n"  // 3: below and above the ranges
    "wait 0.1 end\n"
    "ENDSTATE\n"
    "STARTSTATE\n"
    "inctar EFF_LL4 10 EFF_LL3 -5 end\n"  // 7: -130 + 10 = -120, 100 - 5 = 95
    "wait 0.1 end\n"
    "ENDSTATE\n"
    "STARTSTATE\n"
    "inctar EFF_LL4 -20 end\n"             // 11: -120 - 20 = -140 -> -130
    "inctar EFF_LL5 70 EFF_LL6 -50 end\n"  // 12: 10 + 70 = 80 -> 75; lle6 never set: as written
    "wait 0.1 end\n"
    "ENDSTATE\n"
    "STARTSTATE\n"
    "settar EFF_LL4 -211.33 end\n"  // 16: -130
    "inctar EFF_LL4 100 end\n"      // 17: -130 + 100 = -30 (not -211.33 + 100)
    "wait 0.1 end\n"
    "ENDSTATE\n"
    "ENDSKILL\n"
    "REFLECTSKILL A B\n";

TEST(SklRead, TargetsOutsideTheRangesAreClampedAsUtRunsThem) {
  std::vector<std::string> warnings;
  const auto skills = ParseSkl(kOutOfRange, "league.skl", {}, {.warnings = &warnings});
  ASSERT_EQ(skills.size(), 2u);
  const Skill& a = skills[0];
  ASSERT_EQ(a.keyframes.size(), 4u);
  auto expect = [&](int k, int j, TargetMode mode, double angle) {
    EXPECT_EQ(a.keyframes[k].joints[j].mode, mode) << k << " " << EffectorName(j);
    EXPECT_DOUBLE_EQ(a.keyframes[k].joints[j].angle, angle) << k << " " << EffectorName(j);
  };
  expect(0, kLle4, TargetMode::kAbsolute, -130);
  expect(0, kLle3, TargetMode::kAbsolute, 100);
  expect(0, kLle5, TargetMode::kAbsolute, 10);
  expect(1, kLle4, TargetMode::kRelative, 10);  // adds to the clamped -130
  expect(1, kLle3, TargetMode::kRelative, -5);
  expect(2, kLle4, TargetMode::kRelative, -10);  // shortened to reach -130
  expect(2, kLle5, TargetMode::kRelative, 65);
  expect(2, kLle6, TargetMode::kRelative, -50);  // the executor clamps it from where it stands
  expect(3, kLle4, TargetMode::kAbsolute, -30);

  const auto targets = AccumulatedTargets(a, MakeNao(4).StandingPose());
  EXPECT_DOUBLE_EQ(targets[0][kLle4], -130);
  EXPECT_DOUBLE_EQ(targets[1][kLle4], -120);
  EXPECT_DOUBLE_EQ(targets[1][kLle3], 95);
  EXPECT_DOUBLE_EQ(targets[2][kLle4], -130);
  EXPECT_DOUBLE_EQ(targets[2][kLle5], 75);
  EXPECT_DOUBLE_EQ(targets[3][kLle4], -30);

  EXPECT_EQ(warnings,
            (std::vector<std::string>{
                "league.skl:3: warning: angle -211.33 of EFF_LL4 outside the range -130 .. 1, "
                "clamped to -130",
                "league.skl:3: warning: angle 120 of EFF_LL3 outside the range -25 .. 100, "
                "clamped to 100",
                "league.skl:11: warning: angle -140 (inctar -20 on -120) of EFF_LL4 outside the "
                "range -130 .. 1, clamped to -130",
                "league.skl:12: warning: angle 80 (inctar 70 on 10) of EFF_LL5 outside the range "
                "-45 .. 75, clamped to 75",
                "league.skl:16: warning: angle -211.33 of EFF_LL4 outside the range -130 .. 1, "
                "clamped to -130"}));

  // the reflected skill mirrors the clamped one, which is what UT's reflection runs (the
  // right leg's ranges mirror the left's)
  EXPECT_EQ(skills[1], Mirror(a, "B"));
  // lle6 -50 from standing leaves the range: Validate still says so, as before
  EXPECT_NE(Validate(a, MakeNao(4)), "");
  Skill without_lle6 = a;
  without_lle6.keyframes[2].joints[kLle6] = {};
  EXPECT_EQ(Validate(without_lle6, MakeNao(4)), "");
  EXPECT_EQ(Validate(Mirror(without_lle6), MakeNao(4)), "");

  // no list: clamped all the same, nothing reported
  EXPECT_EQ(ParseSkl(kOutOfRange, "league.skl", {}), skills);
}

TEST(SklRead, ClampedSkillDrivesTheTargetsUtsExecutorDrives) {
  // the same skill in memory, unclamped: KeyframeExecutor clamps when it sets targets, as UT
  Skill raw;
  raw.keyframes.resize(3);
  raw.keyframes[0].Set(kLle4, -211.33);
  raw.keyframes[1].Increment(kLle4, 10);
  raw.keyframes[2].Increment(kLle4, -20);
  for (auto& k : raw.keyframes) k.hold = 0.1;
  const Skill parsed = ParseSkl(Wrap("settar EFF_LL4 -211.33 end\nwait 0.1 end\nENDSTATE\n"
                                     "STARTSTATE\ninctar EFF_LL4 10 end\nwait 0.1 end\nENDSTATE\n"
                                     "STARTSTATE\ninctar EFF_LL4 -20 end\nwait 0.1 end"),
                                "t.skl", {})
                           .at(0);
  std::vector<double> seen;
  for (const auto& t : RunInLockstep<KeyframeExecutor>(MakeNao(4), raw, parsed)) {
    if (seen.empty() || seen.back() != t[kLle4]) seen.push_back(t[kLle4]);
  }
  EXPECT_EQ(seen, (std::vector<double>{-130, -120, -130}));
}

TEST(SklRead, StrictRefusesTargetsOutsideTheRanges) {
  const RangePolicy strict{.strict = true};
  EXPECT_EQ(ErrorOf(Wrap("wait 1 end\nsettar EFF_LL3 120 end"), {}, strict),
            "bad.skl:4: angle 120 of EFF_LL3 outside the range -25 .. 100");
  EXPECT_EQ(
      ErrorOf(Wrap("settar rle2 20 end\ninctar lle3 500 end\ninctar rle2 -70 end\nwait 1 end"), {},
              strict),
      "bad.skl:5: angle -50 (inctar -70 on 20) of rle2 outside the range -45 .. 25");
  EXPECT_EQ(ErrorOf(kOutOfRange, {}, strict),
            "bad.skl:3: angle -211.33 of EFF_LL4 outside the range -130 .. 1");
  // an increment across states, on a target the skill set
  EXPECT_EQ(ErrorOf("STARTSKILL A\nSTARTSTATE\nsettar EFF_LL4 -125 end wait 1 end\nENDSTATE\n"
                    "STARTSTATE\ninctar EFF_LL4 -10 end wait 1 end\nENDSTATE\nENDSKILL\n",
                    {}, strict),
            "bad.skl:6: angle -135 (inctar -10 on -125) of EFF_LL4 outside the range -130 .. 1");
  // the default clamps them
  EXPECT_EQ(ErrorOf(Wrap("wait 1 end\nsettar EFF_LL3 120 end")), "no error");
  const auto s =
      ParseSkl(Wrap("settar rle2 20 end\ninctar lle3 500 end\ninctar rle2 -70 end\nwait 1 end"),
               "t.skl", {});
  EXPECT_EQ(s.at(0).keyframes.at(0).joints[kRle2].angle, -45);
  EXPECT_EQ(s.at(0).keyframes.at(0).joints[kRle2].mode, TargetMode::kAbsolute);
  EXPECT_EQ(s.at(0).keyframes.at(0).joints[kLle3].angle, 500);  // never set: left to the executor
  // what is not a finite number is an error either way
  for (const std::string& text :
       {Wrap("settar EFF_LL3 $x end\nwait 1 end"), Wrap("settar EFF_LL3 1e999 end\nwait 1 end")}) {
    EXPECT_NE(ErrorOf(text, {{"x", "nan"}}), "no error") << text;
    EXPECT_NE(ErrorOf(text, {{"x", "inf"}}), "no error") << text;
  }
  EXPECT_EQ(ErrorOf(Wrap("settar EFF_LL3 1e999 end\nwait 1 end")),
            "bad.skl:3: number out of range '1e999'");
}

TEST(SklRead, SubstitutionKeepsLineNumbersAndSkipsComments) {
  // a multi-line value stays on its line; '$' in comments is not substituted
  EXPECT_EQ(
      ErrorOf(Wrap("# $nope\nsettar EFF_LL3 $v end\nsettar EFF_XX 1 end"), {{"v", "1\n+\n2"}}),
      "bad.skl:5: unknown joint 'EFF_XX'");
  // a '#' pasted in from a value comments out the rest of the line
  EXPECT_EQ(ErrorOf(Wrap("wait $v end"), {{"v", "1 # x"}}),
            "bad.skl:4: missing 'end' of 'wait' (line 3) before 'ENDSTATE'");
}

TEST(SklRead, MissingFile) {
  const std::string missing = testing::TempDir() + "/no_such.skl";
  try {
    ReadSkl(missing, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open file");
  }
}

TEST(SklRead, MutatedInputsNeverCrash) {
  std::ifstream in(DataPath("examples.skl"));
  const std::string base((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(base.empty());
  const auto params = ReadParamFiles(kBothParams);
  const std::string alphabet = "()+-*/.e0123456789 \n#$_aEND";
  std::mt19937 rng(12345);
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t pos = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t.erase(pos, 1 + rng() % 8);
          break;
        case 1:
          t.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          t.resize(pos);
          break;
      }
      if (t.empty()) t.push_back('x');
    }
    try {
      ParseSkl(t, "fuzz.skl", params);
      ++parsed;
    } catch (const InputError&) {
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace ksobi::skill
