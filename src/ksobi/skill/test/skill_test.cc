#include "ksobi/skill/skill.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/common/error.h"

namespace ksobi::skill {
namespace {

using namespace robot;

Skill Sample() {
  Skill s;
  s.name = "sample";
  s.metadata[kMetaStartPose] = "-0.2,0.05,10";
  Keyframe a;
  a.Set(kLle3, 20, 1.5);
  a.Set(kLae2, 30);
  a.Set(kRle6, 5);
  a.hold = 0.1;
  Keyframe b;
  b.Increment(kLle3, 5);
  b.Increment(kHe1, 10);
  b.hold = 0.05;
  s.keyframes = {a, b};
  return s;
}

TEST(Skill, MirrorSwapsSidesAndFlipsRollYawJoints) {
  const Skill m = Mirror(Sample(), "m");
  EXPECT_EQ(m.name, "m");
  const Keyframe& a = m.keyframes[0];
  EXPECT_EQ(a.joints[kRle3].mode, TargetMode::kAbsolute);
  EXPECT_DOUBLE_EQ(a.joints[kRle3].angle, 20);  // pitch keeps its sign
  EXPECT_EQ(a.joints[kRle3].scale, 1.5);
  EXPECT_DOUBLE_EQ(a.joints[kRae2].angle, -30);  // roll flips
  EXPECT_DOUBLE_EQ(a.joints[kLle6].angle, -5);
  EXPECT_EQ(a.joints[kLle3].mode, TargetMode::kNone);
  EXPECT_DOUBLE_EQ(m.keyframes[1].joints[kHe1].angle, 10);  // head yaw: REFLECTSKILL keeps it
  EXPECT_EQ(m.metadata.at(kMetaStartPose), "-0.2,-0.05,-10");
}

TEST(Skill, MirrorTwiceIsTheIdentity) {
  const Skill s = Sample();
  Skill twice = Mirror(Mirror(s), s.name);
  EXPECT_EQ(twice.keyframes, s.keyframes);
  EXPECT_EQ(twice.metadata.at(kMetaStartPose), "-0.2,0.05,10");
}

TEST(Skill, StartPoseMetadataRoundTripsAndRejectsMalformedText) {
  Skill s;
  s.name = "kick";
  double dx = 1, dy = 2, yaw = 3;
  EXPECT_FALSE(StartPoseOf(s, &dx, &dy, &yaw));
  EXPECT_EQ(dx, 1);  // untouched when absent
  SetStartPose(&s, -0.1234567890123, 0.05, -13.6);
  ASSERT_TRUE(StartPoseOf(s, &dx, &dy, &yaw));
  EXPECT_EQ(dx, -0.1234567890123);  // shortest round-trip text: exact
  EXPECT_EQ(dy, 0.05);
  EXPECT_EQ(yaw, -13.6);
  // the mirror flips dy and yaw through the same text
  const Skill m = Mirror(s);
  ASSERT_TRUE(StartPoseOf(m, &dx, &dy, &yaw));
  EXPECT_EQ(dy, -0.05);
  EXPECT_EQ(yaw, 13.6);
  // and the kicking leg, when named
  s.metadata["kicking_leg"] = "left";
  EXPECT_EQ(Mirror(s).metadata.at("kicking_leg"), "right");
  EXPECT_EQ(Mirror(Mirror(s)).metadata.at("kicking_leg"), "left");
  for (const char* bad : {"-0.2,0", "-0.2;0;0", "-0.2,0,0 x", "nan,0,0", "a,b,c"}) {
    s.metadata[kMetaStartPose] = bad;
    try {
      StartPoseOf(s, &dx, &dy, &yaw);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("kick"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("start_pose"), std::string::npos) << e.what();
    }
  }
}

TEST(Skill, RelativeAndAbsoluteKeyframes) {
  const Skill s = Sample();
  EXPECT_TRUE(s.keyframes[0].IsAbsolute());
  EXPECT_FALSE(s.keyframes[0].IsRelative());
  EXPECT_TRUE(s.keyframes[1].IsRelative());
  EXPECT_EQ(s.keyframes[0].NumTargets(), 3);
  EXPECT_NEAR(s.Duration(), 0.15, 1e-12);
  const auto acc = AccumulatedTargets(s, JointArray<double>{});
  EXPECT_DOUBLE_EQ(acc[1][kLle3], 25);
  EXPECT_DOUBLE_EQ(acc[1][kHe1], 10);
}

TEST(Skill, TrimBeforeDrivesTheSameTargetsFromThere) {
  Skill s = Sample();
  Keyframe c;
  c.Increment(kLle3, -3, 0.5);
  c.Increment(kRle6, 2);
  c.hold = 0.2;
  s.keyframes.push_back(c);
  s.metadata[kMetaKickKeyframe] = "2";
  s.metadata[kMetaPlantKeyframe] = "0";
  const NaoDescription nao = MakeNao(0);
  const JointArray<double> start = nao.StandingPose();
  const Skill t = TrimBefore(s, 1, nao, start);
  ASSERT_EQ(t.keyframes.size(), 2u);
  EXPECT_TRUE(t.keyframes[0].IsAbsolute());
  EXPECT_EQ(t.keyframes[0].NumTargets(), nao.num_joints());
  EXPECT_EQ(t.keyframes[1], s.keyframes[2]);
  EXPECT_DOUBLE_EQ(t.keyframes[0].hold, s.keyframes[1].hold);
  // the same targets after every remaining keyframe, whatever the trimmed skill starts from
  const auto full = AccumulatedTargets(s, start),
             trimmed = AccumulatedTargets(t, JointArray<double>{});
  for (int j = 0; j < nao.num_joints(); ++j) {
    EXPECT_DOUBLE_EQ(trimmed[0][j], full[1][j]) << j;
    EXPECT_DOUBLE_EQ(trimmed[1][j], full[2][j]) << j;
  }
  EXPECT_DOUBLE_EQ(trimmed[0][kLle3], 25);
  EXPECT_DOUBLE_EQ(trimmed[0][kLae1], start[kLae1]);  // never set: the start's
  // scales persist: the one set in keyframe 0 now in the first keyframe
  EXPECT_EQ(t.keyframes[0].joints[kLle3].scale, std::optional<double>(1.5));
  EXPECT_FALSE(t.keyframes[0].joints[kHe1].scale.has_value());
  EXPECT_EQ(t.metadata.at(kMetaKickKeyframe), "1");
  EXPECT_EQ(t.metadata.at(kMetaPlantKeyframe), "0");
  EXPECT_EQ(t.metadata.at("trimmed_before"), "1");
  EXPECT_EQ(t.metadata.count(kMetaStartPose), 0u);
  EXPECT_EQ(TrimBefore(t, 1, nao, start).metadata.at("trimmed_before"), "2");  // counts on
  EXPECT_EQ(TrimBefore(s, 0, nao, start), s);
  EXPECT_THROW(TrimBefore(s, 3, nao, start), std::invalid_argument);
  EXPECT_THROW(TrimBefore(s, -1, nao, start), std::invalid_argument);
}

TEST(Skill, ValidateNamesKeyframeAndJoint) {
  const auto nao = MakeNao(0);
  EXPECT_EQ(Validate(Sample(), nao), "");
  Skill s = Sample();
  s.keyframes[1].Increment(kLle3, 90);  // 20 + 90 > 100
  EXPECT_EQ(Validate(s, nao),
            "keyframe 1, joint lle3: target 110 deg outside the range -25 .. 100");
  s = Sample();
  s.keyframes[0].hold = 0;
  EXPECT_EQ(Validate(s, nao).rfind("keyframe 0: hold time must be > 0", 0), 0u);
  s = Sample();
  s.keyframes[0].Set(kLle7, 10);
  EXPECT_EQ(Validate(s, nao), "keyframe 0, joint lle7: robot type 0 has no such joint");
  EXPECT_EQ(Validate(s, MakeNao(4)), "");
  s = Sample();
  s.keyframes[1].joints[kHe1].angle = std::nan("");
  EXPECT_EQ(Validate(s, nao), "keyframe 1, joint he1: angle is not a number");
  s = Sample();
  s.keyframes.clear();  // nothing to run: refused, not run as a no-op
  EXPECT_EQ(Validate(s, nao), "the skill has no keyframes");
}

TEST(Skill, ClampToRangesKeepsAccumulatedTargetsInRange) {
  const auto nao = MakeNao(0);
  Skill s;
  s.name = "c";
  Keyframe a;
  a.Set(kLle4, 2.5);  // a measured knee 1.5 deg past its stop
  Keyframe b;
  b.Increment(kLle4, -0.5);
  Keyframe c;
  c.Increment(kLle4, -10);
  s.keyframes = {a, b, c};
  EXPECT_NE(Validate(s, nao), "");
  EXPECT_EQ(ClampToRanges(&s, nao), 1);
  EXPECT_EQ(Validate(s, nao), "");
  const auto t = AccumulatedTargets(s, nao.StandingPose());
  EXPECT_DOUBLE_EQ(t[0][kLle4], 1);
  EXPECT_DOUBLE_EQ(t[1][kLle4], 0.5);
  EXPECT_DOUBLE_EQ(t[2][kLle4], -9.5);
}

TEST(Skill, OneClampForTargetsPastTheStops) {
  const auto nao = MakeNao(0);
  const robot::JointSpec& knee = nao.joints[kLle4];  // -130 .. 1
  EXPECT_EQ(ClampToRange(knee, -211.33), -130);
  EXPECT_EQ(ClampToRange(knee, 5), 1);
  EXPECT_EQ(ClampToRange(knee, -20), -20);
  EXPECT_FALSE(OutsideRange(knee, 1 + 1e-10));  // Validate's tolerance
  EXPECT_TRUE(OutsideRange(knee, 1 + 1e-8));
  std::vector<std::string> warnings;
  RangePolicy{.warnings = &warnings}.Clamped("f.skl", 4, "angle 5 of EFF_LL4 outside", "1");
  RangePolicy{}.Clamped("f.skl", 4, "dropped", "1");
  EXPECT_EQ(
      warnings,
      (std::vector<std::string>{"f.skl:4: warning: angle 5 of EFF_LL4 outside, clamped to 1"}));
  try {
    RangePolicy{.strict = true, .warnings = &warnings}.Clamped("f.skl", 4,
                                                               "angle 5 of EFF_LL4 outside", "1");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.skl:4: angle 5 of EFF_LL4 outside");
  }
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(Skill, DefaultResetPoseIsMirrorSymmetric) {
  const auto q = DefaultResetPose();
  for (int j = 0; j < kNumBaseJoints; ++j)
    EXPECT_DOUBLE_EQ(q[MirrorJoint(j)], MirrorSign(j) * q[j]);
  EXPECT_DOUBLE_EQ(q[kLle4], -30);
  EXPECT_DOUBLE_EQ(q[kRae4], 50);
}

}  // namespace
}  // namespace ksobi::skill
