#include "ksobi/skill/formats/json_format.h"

#include <gtest/gtest.h>

#include "ksobi/common/error.h"

namespace ksobi::skill {
namespace {

using namespace robot;

std::string ErrorOf(const std::string& text) {
  try {
    ParseSkillJson(text, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonFormat, RoundTripIsLossless) {
  Skill s;
  s.name = "kick";
  s.metadata = {{kMetaPlantKeyframe, "2"}, {"note", "x"}};
  Keyframe a;
  a.Set(kLle3, 0.1 + 0.2, 1.0 / 3.0);  // values that need every digit
  a.Increment(kRle5, -1e-7);
  a.joints[kHe1].scale = 0.25;  // a scale without a target
  a.hold = 0.06;
  s.keyframes = {a, a};
  const auto back = ParseSkillJson(WriteSkillJson({s}), "rt.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0], s);
  Skill t = s;
  t.name = "other";
  const auto both = ParseSkillJson(WriteSkillJson({s, t}), "rt.json");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1], t);
}

TEST(JsonFormat, GoldenParse) {
  const auto s = ParseSkillJson(R"({"format": "ksobi-skill", "version": 1, "name": "g",
    "keyframes": [{"hold": 0.5, "set": {"lle3": 25, "hj1": -10}, "scale": {"lle3": 2}},
                  {"hold": 0.1, "inc": {"rle4": -5}}]})",
                                "g.json");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].keyframes[0].joints[kLle3].mode, TargetMode::kAbsolute);
  EXPECT_DOUBLE_EQ(s[0].keyframes[0].joints[kHe1].angle, -10);  // perceptor names are accepted
  EXPECT_EQ(s[0].keyframes[0].joints[kLle3].scale, 2.0);
  EXPECT_TRUE(s[0].keyframes[1].IsRelative());
  EXPECT_DOUBLE_EQ(s[0].keyframes[1].joints[kRle4].angle, -5);
}

TEST(JsonFormat, MalformedInputsNameTheFieldOrLine) {
  EXPECT_EQ(ErrorOf("{\"name\": \"a\",\n \"keyframes\": [\n {\"hold\": 0.1,}]}")
                .rfind("bad.json:3: malformed JSON", 0),
            0u);
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"hold": 0.1, "set": {"xyz": 1}}]})"),
            "bad.json: skill.keyframes[0].set: unknown joint 'xyz'");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"hold": -1}]})"),
            "bad.json: skill.keyframes[0].hold: hold time must be > 0");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"set": {}}]})"),
            "bad.json: skill.keyframes[0].hold: missing");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"hold": 1, "set": {"lle3": 200}}]})"),
            "bad.json: skill.keyframes[0].set.lle3: angle 200.000000 outside the joint range "
            "-25.000000 .. 100.000000");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"hold": 1, "set": {"lle3": "x"}}]})"),
            "bad.json: skill.keyframes[0].set.lle3: expected a number");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "version": 7, "keyframes": []})"),
            "bad.json: version: unsupported (this ksobi reads version 1)");
  EXPECT_EQ(ErrorOf(R"({"keyframes": []})"), "bad.json: skill.name: missing or not a string");
  EXPECT_EQ(ErrorOf(R"({"name": "a", "keyframes": [{"hold": 1, "wait": 2}]})"),
            "bad.json: skill.keyframes[0]: unknown field 'wait'");
  EXPECT_NE(ErrorOf("{\"name\": \"a\", \"keyframes\": [{\"hold\": 1").find("malformed JSON"),
            std::string::npos);  // truncated
}

}  // namespace
}  // namespace ksobi::skill
