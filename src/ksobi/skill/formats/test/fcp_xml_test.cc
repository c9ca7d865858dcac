#include "ksobi/skill/formats/fcp_xml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <concepts>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>

#include "ksobi/common/error.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/test/lockstep.h"

namespace ksobi::skill {

// readable failure output for EXPECT_EQ on skills
void PrintTo(const Skill& s, std::ostream* os) {
  *os << "Skill \"" << s.name << "\" {";
  for (const auto& [k, v] : s.metadata) *os << " " << k << "=\"" << v << "\"";
  for (const auto& k : s.keyframes) {
    *os << "\n  hold " << k.hold << ":";
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      const JointTarget& t = k.joints[j];
      if (t.mode == TargetMode::kNone) continue;
      *os << " " << robot::EffectorName(j) << (t.mode == TargetMode::kRelative ? "+=" : "=")
          << t.angle;
      if (t.scale) *os << "@" << *t.scale;
    }
  }
  *os << "\n}";
}

void PrintTo(const Keyframe& k, std::ostream* os) {
  Skill s;
  s.keyframes = {k};
  PrintTo(s, os);
}

namespace {

// skill.h defaults Keyframe/Skill::operator== but JointTarget has none yet, so the
// defaulted operators cannot be instantiated; compare field by field until it has one
template <typename T>
bool Same(const T& a, const T& b) {
  if constexpr (std::equality_comparable<JointTarget>) {
    return a == b;
  } else if constexpr (std::same_as<T, Keyframe>) {
    if (a.hold != b.hold) return false;
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      const JointTarget& x = a.joints[j];
      const JointTarget& y = b.joints[j];
      if (x.mode != y.mode || x.angle != y.angle || x.scale != y.scale) return false;
    }
    return true;
  } else {
    if (a.name != b.name || a.metadata != b.metadata) return false;
    if (a.keyframes.size() != b.keyframes.size()) return false;
    for (size_t i = 0; i < a.keyframes.size(); ++i) {
      if (!Same(a.keyframes[i], b.keyframes[i])) return false;
    }
    return true;
  }
}

using namespace robot;

// FCP convention, as a user would write it: both arms hang the same way in FCP numbers,
// which ksobi sees mirrored on rae2, lae3 and lae4
constexpr const char* kStandXml = R"(<?xml version="1.0" encoding="utf-8"?>
<behavior description="stand upright, arms down" auto_head="1">
    <slot delta="0.5">
        <move id="0" angle="0"/>  <move id="1" angle="-10"/>
        <move id="2" angle="0"/>  <move id="3" angle="0"/>
        <move id="4" angle="0"/>  <move id="5" angle="0"/>
        <move id="6" angle="0"/>  <move id="7" angle="0"/>
        <move id="8" angle="0"/>  <move id="9" angle="0"/>
        <move id="10" angle="0"/> <move id="11" angle="0"/>
        <move id="12" angle="0"/> <move id="13" angle="0"/>
        <move id="14" angle="-90"/> <move id="15" angle="-90"/>
        <move id="16" angle="10"/>  <move id="17" angle="10"/>
        <move id="18" angle="90"/>  <move id="19" angle="90"/>
        <move id="20" angle="30"/>  <move id="21" angle="30"/>
    </slot>
</behavior>
)";

// knees bent, legs slightly apart (hip roll and ankle roll equal on both sides in FCP)
constexpr const char* kCrouchXml = R"(<?xml version="1.0" encoding="utf-8"?>
<behavior description="crouch" auto_head="0">
    <!-- bend -->
    <slot delta="0.3">
        <move id="4" angle="5"/>    <move id="5" angle="5"/>
        <move id="6" angle="30"/>   <move id="7" angle="30"/>
        <move id="8" angle="-60"/>  <move id="9" angle="-60"/>
        <move id="10" angle="30"/>  <move id="11" angle="30"/>
        <move id="12" angle="-5"/>  <move id="13" angle="-5"/>
    </slot>
</behavior>
)";

// lean onto the right leg, draw the left leg back, swing it forward
constexpr const char* kKickXml = R"(<?xml version="1.0" encoding="utf-8"?>
<behavior description="short kick with the left leg" auto_head="1">
    <slot delta="0.2">
        <move id="4" angle="8"/>   <move id="5" angle="-8"/>
        <move id="12" angle="-8"/> <move id="13" angle="8"/>
        <move id="17" angle="20"/>
    </slot>
    <slot delta="0.12">
        <move id="6" angle="-20"/> <move id="8" angle="-90"/>
        <move id="10" angle="40"/> <move id="22" angle="15"/>
        <move id="18" angle="-45.5"/> <move id="20" angle="60"/>
    </slot>
    <slot delta="0.08">
        <move id="6" angle="65"/>  <move id="8" angle="-5"/>
        <move id="10" angle="-10"/> <move id="22" angle="0"/>
    </slot>
</behavior>
)";

Skill Parse(const std::string& text, const std::string& name = "test",
            const RangePolicy& range = {}) {
  return ParseFcpXml(text, "test.xml", name, range);
}

// the message of the InputError the text raises, or a marker if it parses
std::string ErrorOf(const std::string& text, const RangePolicy& range = {}) {
  try {
    Parse(text, "test", range);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(FcpXml, IndexTable) {
  EXPECT_EQ(FcpIndex(kHe1), 0);
  EXPECT_EQ(FcpIndex(kHe2), 1);
  EXPECT_EQ(FcpIndex(kLle1), 2);
  EXPECT_EQ(FcpIndex(kRle1), 3);
  EXPECT_EQ(FcpIndex(kRle2), 5);
  EXPECT_EQ(FcpIndex(kLle4), 8);
  EXPECT_EQ(FcpIndex(kRle6), 13);
  EXPECT_EQ(FcpIndex(kLae1), 14);
  EXPECT_EQ(FcpIndex(kRae2), 17);
  EXPECT_EQ(FcpIndex(kLae3), 18);
  EXPECT_EQ(FcpIndex(kRae4), 21);
  EXPECT_EQ(FcpIndex(kLle7), 22);
  EXPECT_EQ(FcpIndex(kRle7), 23);
  for (int j = 0; j < kMaxJoints; ++j) {
    EXPECT_EQ(JointFromFcpIndex(FcpIndex(j)), j) << EffectorName(j);
    // FCP's index pairs are (left, right) mirror twins
    const int i = FcpIndex(j);
    if (i >= 2) {
      EXPECT_EQ(JointFromFcpIndex(i % 2 == 0 ? i + 1 : i - 1), MirrorJoint(j));
    }
  }
}

TEST(FcpXml, SignConvention) {
  int flipped = 0;
  for (int j = 0; j < kMaxJoints; ++j) flipped += FcpSign(j) < 0;
  EXPECT_EQ(flipped, 5);
  for (int j : {kRle2, kRle6, kRae2, kLae3, kLae4}) EXPECT_EQ(FcpSign(j), -1.0) << EffectorName(j);
  for (int j : {kLle2, kLle6, kLae2, kRae3, kRae4, kHe1, kLle3, kRle7}) {
    EXPECT_EQ(FcpSign(j), 1.0) << EffectorName(j);
  }
  // the convention makes mirror-twin ranges equal: FCP's left and right ranges coincide
  const auto nao = MakeNao(4);
  for (int j = 0; j < kMaxJoints; ++j) {
    const int m = MirrorJoint(j);
    const double s = FcpSign(j), sm = FcpSign(m);
    const double lo = std::min(s * nao.joints[j].min_deg, s * nao.joints[j].max_deg);
    const double lo_m = std::min(sm * nao.joints[m].min_deg, sm * nao.joints[m].max_deg);
    EXPECT_EQ(lo, lo_m) << EffectorName(j);
  }
}

TEST(FcpXml, GoldenStand) {
  const Skill s = Parse(kStandXml, "Stand");
  Skill want;
  want.name = "Stand";
  want.metadata = {{"description", "stand upright, arms down"}, {"auto_head", "1"}};
  Keyframe k;
  k.hold = 0.5;
  for (int j = 0; j < kNumBaseJoints; ++j) k.Set(j, 0);
  k.Set(kHe2, -10);
  k.Set(kLae1, -90);
  k.Set(kRae1, -90);
  k.Set(kLae2, 10);
  k.Set(kRae2, -10);  // raj2 flipped
  k.Set(kLae3, -90);  // laj3 flipped
  k.Set(kRae3, 90);
  k.Set(kLae4, -30);  // laj4 flipped
  k.Set(kRae4, 30);
  want.keyframes = {k};
  EXPECT_PRED2(Same<Skill>, s, want);
  ASSERT_EQ(s.keyframes.size(), 1u);
  EXPECT_EQ(s.keyframes[0].NumTargets(), 22);
  EXPECT_EQ(s.keyframes[0].joints[kRae2].angle, -10.0);
  EXPECT_EQ(s.keyframes[0].joints[kLae4].angle, -30.0);
  // zero angles of flipped joints stay +0
  EXPECT_FALSE(std::signbit(s.keyframes[0].joints[kRle2].angle));
  EXPECT_FALSE(std::signbit(s.keyframes[0].joints[kRle6].angle));
}

TEST(FcpXml, GoldenCrouch) {
  const Skill s = Parse(kCrouchXml, "Crouch");
  Skill want;
  want.name = "Crouch";
  want.metadata = {{"description", "crouch"}, {"auto_head", "0"}};
  Keyframe k;
  k.hold = 0.3;
  k.Set(kLle2, 5);
  k.Set(kRle2, -5);  // rlj2 flipped
  k.Set(kLle3, 30);
  k.Set(kRle3, 30);
  k.Set(kLle4, -60);
  k.Set(kRle4, -60);
  k.Set(kLle5, 30);
  k.Set(kRle5, 30);
  k.Set(kLle6, -5);
  k.Set(kRle6, 5);  // rlj6 flipped
  want.keyframes = {k};
  EXPECT_PRED2(Same<Skill>, s, want);
  EXPECT_TRUE(Validate(s, MakeNao(0)).empty()) << Validate(s, MakeNao(0));
}

TEST(FcpXml, GoldenKick) {
  const Skill s = Parse(kKickXml, "Kick_Left");
  ASSERT_EQ(s.keyframes.size(), 3u);
  EXPECT_EQ(s.metadata.at("description"), "short kick with the left leg");
  EXPECT_EQ(s.metadata.at("auto_head"), "1");
  EXPECT_EQ(s.metadata.size(), 2u);
  EXPECT_DOUBLE_EQ(s.Duration(), 0.4);

  Keyframe k0;
  k0.hold = 0.2;
  k0.Set(kLle2, 8);
  k0.Set(kRle2, 8);  // FCP -8 on rlj2
  k0.Set(kLle6, -8);
  k0.Set(kRle6, -8);   // FCP 8 on rlj6
  k0.Set(kRae2, -20);  // FCP 20 on raj2
  Keyframe k1;
  k1.hold = 0.12;
  k1.Set(kLle3, -20);
  k1.Set(kLle4, -90);
  k1.Set(kLle5, 40);
  k1.Set(kLle7, 15);
  k1.Set(kLae3, 45.5);  // FCP -45.5 on laj3
  k1.Set(kLae4, -60);   // FCP 60 on laj4
  Keyframe k2;
  k2.hold = 0.08;
  k2.Set(kLle3, 65);
  k2.Set(kLle4, -5);
  k2.Set(kLle5, -10);
  k2.Set(kLle7, 0);
  EXPECT_PRED2(Same<Keyframe>, s.keyframes[0], k0);
  EXPECT_PRED2(Same<Keyframe>, s.keyframes[1], k1);
  EXPECT_PRED2(Same<Keyframe>, s.keyframes[2], k2);
  EXPECT_EQ(s.name, "Kick_Left");
  EXPECT_TRUE(s.keyframes[2].IsAbsolute());
  EXPECT_FALSE(s.keyframes[2].joints[kRle3].mode != TargetMode::kNone);
}

Skill AbsoluteSkill() {
  Skill s;
  s.name = "Kick_Test";
  s.metadata = {{"description", "quotes \" <tags> & newline\nand\ttab"},
                {"auto_head", "0"},
                {kMetaKickKeyframe, "1"},
                {kMetaStartPose, "-0.18,0.05,12.5"},
                {kMetaRobotType, "4"},
                {"odd key.ü/x", "value with 'apostrophes'"},
                {"", "empty key"}};
  Keyframe a;
  a.hold = 0.1 + 0.2;  // not exactly 0.3
  a.Set(kLle3, 1.0 / 3.0);
  a.Set(kRle2, -12.345678901234567);
  a.Set(kRle6, 1e-7);
  a.Set(kLae4, -0.1);
  a.Set(kRae2, -94.99999999999999);
  a.Set(kRle7, 69.87654321);
  Keyframe b;
  b.hold = 0.02;
  b.Set(kHe1, -119.5);
  b.Set(kLle4, -129.999999);
  b.Set(kRle4, 1);
  s.keyframes = {a, b};
  return s;
}

TEST(FcpXml, WriteParseRoundTripIsIdentical) {
  const Skill s = AbsoluteSkill();
  const std::string xml = WriteFcpXml(s);
  const Skill back = ParseFcpXml(xml, "written.xml", s.name);
  EXPECT_PRED2(Same<Skill>, back, s) << xml;
  EXPECT_EQ(back.keyframes[0].hold, 0.1 + 0.2);
  EXPECT_EQ(back.keyframes[0].joints[kLle3].angle, 1.0 / 3.0);
  // writing again gives the same text
  EXPECT_EQ(WriteFcpXml(back), xml);
  // joint ids and signs are FCP's; metadata keys are escaped into XML names
  EXPECT_NE(xml.find(R"(<move id="5" angle="12.345678901234567" />)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<move id="20" angle="0.1" />)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<slot delta="0.30000000000000004">)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(ksobi_kick_keyframe="1")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(ksobi_odd.20key.2E.C3.BC.2Fx=)"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("ksobi_description"), std::string::npos) << xml;
}

TEST(FcpXml, WriterResolvesRelativeTargets) {
  Skill s;
  s.name = "rel";
  Keyframe k0;
  k0.hold = 0.1;
  k0.Set(kLle3, 10, 0.5);    // scale dropped
  k0.Increment(kLle4, -20);  // from 0: never set before
  k0.Set(kRle2, -5);
  Keyframe k1;
  k1.hold = 0.2;
  k1.Increment(kLle3, 15);
  k1.Increment(kRle2, -3, 0.7);
  Keyframe k2;
  k2.hold = 0.3;
  k2.Increment(kLle4, -10);
  k2.Set(kHe1, 5);
  s.keyframes = {k0, k1, k2};

  const std::string xml = WriteFcpXml(s);
  const std::string want = R"(<?xml version="1.0" encoding="utf-8"?>
<behavior auto_head="1">
    <slot delta="0.1">
        <move id="5" angle="5" />
        <move id="6" angle="10" />
        <move id="8" angle="-20" />
    </slot>
    <slot delta="0.2">
        <move id="5" angle="8" />
        <move id="6" angle="25" />
    </slot>
    <slot delta="0.3">
        <move id="0" angle="5" />
        <move id="8" angle="-30" />
    </slot>
</behavior>
)";
  EXPECT_EQ(xml, want);

  const Skill back = ParseFcpXml(xml, "rel.xml", "rel");
  ASSERT_EQ(back.keyframes.size(), 3u);
  Keyframe w0;
  w0.hold = 0.1;
  w0.Set(kLle3, 10);
  w0.Set(kLle4, -20);
  w0.Set(kRle2, -5);
  Keyframe w1;
  w1.hold = 0.2;
  w1.Set(kLle3, 25);
  w1.Set(kRle2, -8);
  Keyframe w2;
  w2.hold = 0.3;
  w2.Set(kLle4, -30);
  w2.Set(kHe1, 5);
  EXPECT_PRED2(Same<Keyframe>, back.keyframes[0], w0);
  EXPECT_PRED2(Same<Keyframe>, back.keyframes[1], w1);
  EXPECT_PRED2(Same<Keyframe>, back.keyframes[2], w2);
  EXPECT_EQ(back.metadata, (std::map<std::string, std::string>{{"auto_head", "1"}}));
}

TEST(FcpXml, WriterRejectsWhatSlotXmlCannotHold) {
  Skill empty;
  empty.name = "e";
  EXPECT_THROW(WriteFcpXml(empty), InputError);
  Skill s;
  s.name = "bad";
  Keyframe k;
  k.Set(kLle3, std::numeric_limits<double>::quiet_NaN());
  s.keyframes = {k};
  try {
    WriteFcpXml(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad: keyframe 0, joint lle3: angle is not finite");
  }
  s.keyframes[0].Set(kLle3, 1);
  s.keyframes[0].hold = 0;
  EXPECT_THROW(WriteFcpXml(s), InputError);
  s.keyframes[0].hold = 0.1;
  s.metadata["auto_head"] = "true";
  EXPECT_THROW(WriteFcpXml(s), InputError);
  s.metadata["auto_head"] = "0";
  EXPECT_NO_THROW(WriteFcpXml(s));
}

TEST(FcpXml, AcceptsWhatFcpAccepts) {
  // comments, single quotes, whitespace and '+' in numbers, an empty slot (a pause),
  // no description
  const Skill s = Parse(
      "<behavior auto_head='1'><!-- c --><slot delta=' 0.25 '><move id=' 6 ' angle='+12.5e0'/>"
      "</slot><slot delta='1'></slot></behavior>");
  ASSERT_EQ(s.keyframes.size(), 2u);
  EXPECT_EQ(s.keyframes[0].hold, 0.25);
  EXPECT_EQ(s.keyframes[0].joints[kLle3].angle, 12.5);
  EXPECT_EQ(s.keyframes[1].NumTargets(), 0);
  EXPECT_EQ(s.metadata.count("description"), 0u);
}

TEST(FcpXml, ReadFileUsesStemAsName) {
  const auto dir = std::filesystem::temp_directory_path() / "ksobi_fcp_xml_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "Kick_Left.xml";
  {
    std::ofstream out(path);
    out << kKickXml;
  }
  const Skill s = ReadFcpXml(path.string());
  EXPECT_EQ(s.name, "Kick_Left");
  EXPECT_PRED2(Same<Skill>, s, Parse(kKickXml, "Kick_Left"));
  const std::string missing = (dir / "missing.xml").string();
  try {
    ReadFcpXml(missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open file");
  }
  std::filesystem::remove_all(dir);
}

struct BadCase {
  const char* text;
  const char* message;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << testing::PrintToString(c.text); }

class FcpXmlErrors : public testing::TestWithParam<BadCase> {};

TEST_P(FcpXmlErrors, ExactMessage) { EXPECT_EQ(ErrorOf(GetParam().text), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(
    Malformed, FcpXmlErrors,
    testing::Values(
        BadCase{"", "test.xml:1: malformed XML: No document element found"},
        BadCase{
            "<behavior auto_head=\"1\">\n  <slot delta=\"0.1\">\n    <move id=\"1\" angle=\"2\"/>\n"
            "  </slt>\n</behavior>\n",
            "test.xml:4: malformed XML: Start-end tags mismatch"},
        // truncated in the middle of a move
        BadCase{
            "<behavior auto_head=\"1\">\n  <slot delta=\"0.1\">\n    <move id=\"1\" ang",
            "test.xml:3: malformed XML: Error parsing element attribute (unexpected end of file)"},
        // truncated after a complete slot
        BadCase{
            "<behavior auto_head=\"1\">\n  <slot delta=\"0.1\">\n    <move id=\"1\" angle=\"2\"/>\n"
            "  </slot>\n",
            "test.xml:4: malformed XML: Start-end tags mismatch (unexpected end of file)"},
        BadCase{"<?xml version=\"1.0\"?>\n<behaviour auto_head=\"1\"/>",
                "test.xml:2: root element is <behaviour>, expected <behavior>"},
        BadCase{"<behavior auto_head=\"1\"/><behavior auto_head=\"1\"/>",
                "test.xml:1: more than one root element"},
        BadCase{"<behavior auto_head=\"1\">\n  <slot delta=\"1\"/>\n</behavior>\n\njunk\n",
                "test.xml:5: text after the root element"},
        BadCase{"<behavior description=\"x\" auto_head=\"1\">\n</behavior>",
                "test.xml:1: behavior has no slots"},
        BadCase{"<behavior>\n  <slot>\n    <move id=\"1\" angle=\"2\"/>\n  </slot>\n</behavior>",
                "test.xml:2: <slot> has no delta attribute"},
        BadCase{"<behavior>\n  <slot delta=\"0\"><move id=\"1\" angle=\"2\"/></slot>\n</behavior>",
                "test.xml:2: slot delta must be a number > 0 (got \"0\")"},
        BadCase{
            "<behavior>\n  <slot delta=\"-0.2\"><move id=\"1\" angle=\"2\"/></slot>\n</behavior>",
            "test.xml:2: slot delta must be a number > 0 (got \"-0.2\")"},
        BadCase{
            "<behavior>\n  <slot delta=\"fast\"><move id=\"1\" angle=\"2\"/></slot>\n</behavior>",
            "test.xml:2: slot delta must be a number > 0 (got \"fast\")"},
        BadCase{
            "<behavior>\n  <slot delta=\"nan\"><move id=\"1\" angle=\"2\"/></slot>\n</behavior>",
            "test.xml:2: slot delta must be a number > 0 (got \"nan\")"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n    <move angle=\"2\"/>\n  </slot>\n</behavior>",
            "test.xml:3: <move> has no id attribute"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"1\"/>\n  </slot>\n</behavior>",
                "test.xml:3: <move> has no angle attribute"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n\n    <move id=\"31\" angle=\"2\"/>\n  </slot>\n"
            "</behavior>",
            "test.xml:4: unknown joint index 31"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"-1\" angle=\"2\"/>\n  </slot>\n"
                "</behavior>",
                "test.xml:3: unknown joint index -1"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6.0\" angle=\"2\"/>\n  </slot>\n"
            "</behavior>",
            "test.xml:3: joint index \"6.0\" is not an integer"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"NaN\"/>\n  </slot>\n"
            "</behavior>",
            "test.xml:3: angle \"NaN\" of joint lle3 (id 6) is not a finite number"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"1e999\"/>\n  </slot>\n"
            "</behavior>",
            "test.xml:3: angle \"1e999\" of joint lle3 (id 6) is not a finite number"},
        BadCase{
            "<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"30deg\"/>\n  </slot>\n"
            "</behavior>",
            "test.xml:3: angle \"30deg\" of joint lle3 (id 6) is not a number"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"1\"/>\n"
                "    <move id=\"6\" angle=\"2\"/>\n  </slot>\n</behavior>",
                "test.xml:4: joint index 6 appears twice in one slot"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\"><move id=\"6\" angle=\"1\"/></slot>\n  <pose/>\n"
                "</behavior>",
                "test.xml:3: unknown element <pose> in <behavior>"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    <mov id=\"6\" angle=\"1\"/>\n  </slot>\n"
                "</behavior>",
                "test.xml:3: unknown element <mov> in <slot>"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    hello\n  </slot>\n</behavior>",
                "test.xml:2: unexpected text in <slot>"},
        // attribute errors point at the attribute's own line
        BadCase{"<behavior\n   description=\"x\"\n   auto_head=\"yes\">\n  <slot delta=\"0.1\"/>\n"
                "</behavior>",
                "test.xml:3: auto_head must be \"0\" or \"1\" (got \"yes\")"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\"\n          angle=\"1\" "
                "speed=\"2\"/>\n"
                "  </slot>\n</behavior>",
                "test.xml:4: unknown attribute \"speed\" on <move>"},
        BadCase{"<behavior>\n  <slot delta=\"0.1\" delta=\"0.2\"/>\n</behavior>",
                "test.xml:2: duplicate attribute \"delta\" on <slot>"},
        BadCase{"<behavior ksobi_a.zz=\"1\">\n  <slot delta=\"0.1\"/>\n</behavior>",
                "test.xml:1: bad metadata attribute name \"ksobi_a.zz\""}));

// a slot past the knee's and the hip roll's stops (id 5 is rlj2, negated in FCP's convention)
constexpr const char* kOutOfRangeXml =
    "<behavior>\n"
    "  <slot delta=\"0.1\">\n"
    "    <move id=\"8\" angle=\"-211.33\"/>\n"
    "    <move id=\"6\" angle=\"120\"/> <move id=\"10\" angle=\"20\"/>\n"
    "    <move id=\"5\"\n"
    "          angle=\"-30\"/>\n"
    "  </slot>\n"
    "</behavior>\n";

TEST(FcpXml, AnglesOutsideTheRangesBecomeTheRangesEnds) {
  std::vector<std::string> warnings;
  const Skill s = Parse(kOutOfRangeXml, "test", {.warnings = &warnings});
  ASSERT_EQ(s.keyframes.size(), 1u);
  const Keyframe& k = s.keyframes[0];
  EXPECT_EQ(k.joints[kLle4].mode, TargetMode::kAbsolute);
  EXPECT_EQ(k.joints[kLle4].angle, -130);
  EXPECT_EQ(k.joints[kLle3].angle, 100);
  EXPECT_EQ(k.joints[kLle5].angle, 20);
  EXPECT_EQ(k.joints[kRle2].angle, 25);  // FCP's -30 is ksobi's 30, past rle2's 25
  EXPECT_EQ(Validate(s, MakeNao(4)), "");
  EXPECT_EQ(warnings,
            (std::vector<std::string>{
                "test.xml:3: warning: angle -211.33 of joint lle4 (id 8) outside its range -130 .. "
                "1, clamped to -130",
                "test.xml:4: warning: angle 120 of joint lle3 (id 6) outside its range -25 .. 100, "
                "clamped to 100",
                "test.xml:6: warning: angle -30 of joint rle2 (id 5) outside its range -25 .. 45 "
                "(ksobi convention: 30 outside -45 .. 25), clamped to -25"}));

  // the slot executor drives the same targets from the raw goals (it clamps goals too)
  Skill raw = s;
  raw.keyframes[0].joints[kLle4].angle = -211.33;
  raw.keyframes[0].joints[kLle3].angle = 120;
  raw.keyframes[0].joints[kRle2].angle = 30;
  const auto targets = RunInLockstep<SlotExecutor>(MakeNao(4), raw, s);
  ASSERT_FALSE(targets.empty());
  EXPECT_EQ(targets.back()[kLle4], -130);
}

TEST(FcpXml, StrictRefusesAnglesOutsideTheRanges) {
  const RangePolicy strict{.strict = true};
  EXPECT_EQ(ErrorOf(kOutOfRangeXml, strict),
            "test.xml:3: angle -211.33 of joint lle4 (id 8) outside its range -130 .. 1");
  EXPECT_EQ(ErrorOf("<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"120\"/>\n"
                    "  </slot>\n</behavior>",
                    strict),
            "test.xml:3: angle 120 of joint lle3 (id 6) outside its range -25 .. 100");
  // rlj2 is flipped: FCP's range of id 5 is ksobi's rle2 range negated
  EXPECT_EQ(ErrorOf("<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"5\" angle=\"-30\"/>\n"
                    "  </slot>\n</behavior>",
                    strict),
            "test.xml:3: angle -30 of joint rle2 (id 5) outside its range -25 .. 45 "
            "(ksobi convention: 30 outside -45 .. 25)");
  EXPECT_EQ(ErrorOf(kOutOfRangeXml), "<no error>");
  // not finite: an error either way
  EXPECT_EQ(ErrorOf("<behavior>\n  <slot delta=\"0.1\">\n    <move id=\"6\" angle=\"-inf\"/>\n"
                    "  </slot>\n</behavior>"),
            "test.xml:3: angle \"-inf\" of joint lle3 (id 6) is not a finite number");
}

TEST(FcpXml, TruncatedFilesNeverCrash) {
  // every prefix of a valid file either parses or raises InputError naming the source
  const std::string full = kKickXml;
  int parsed = 0;
  for (size_t n = 0; n < full.size(); ++n) {
    try {
      Parse(full.substr(0, n));
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("test.xml:", 0), 0u) << e.what();
    }
  }
  // only the prefixes that drop trailing whitespace are complete documents
  EXPECT_EQ(parsed, 1);
}

}  // namespace
}  // namespace ksobi::skill
