#include "ksobi/skill/executor.h"

#include <gtest/gtest.h>

#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::skill {
namespace {

using namespace robot;

Skill Timed(std::vector<double> holds) {
  Skill s;
  s.name = "timed";
  double a = 0;
  for (double h : holds) {
    Keyframe k;
    k.Set(kHe1, a += 10);
    k.hold = h;
    s.keyframes.push_back(k);
  }
  return s;
}

TEST(KeyframeExecutor, SwitchesKeyframesOnTheExpectedCycles) {
  const auto nao = MakeNao(0);
  const Skill s = Timed({0.1, 0.05, 0.33});
  KeyframeExecutor ex(nao);
  JointArray<double> measured{}, cmd{};
  ex.Start(s, measured);
  std::vector<int> kf;
  for (int i = 0; i < 30; ++i) {
    ex.Cycle(measured, &cmd);
    kf.push_back(ex.keyframe());
  }
  // 0.1 s = 5 cycles, 0.05 s rounds up to 3 cycles, 0.33 s to 17 cycles
  for (int i = 0; i < 5; ++i) EXPECT_EQ(kf[i], 0) << i;
  for (int i = 5; i < 8; ++i) EXPECT_EQ(kf[i], 1) << i;
  for (int i = 8; i < 25; ++i) EXPECT_EQ(kf[i], 2) << i;
  for (int i = 25; i < 30; ++i) EXPECT_EQ(kf[i], -1) << i;
  EXPECT_TRUE(ex.done());
  // targets persist after the end
  EXPECT_DOUBLE_EQ(ex.targets()[kHe1], 30);
  ex.Cycle(measured, &cmd);
  EXPECT_NEAR(cmd[kHe1], 0.15 * 30, 1e-12);
}

TEST(KeyframeExecutor, RelativeKeyframesAccumulateOnTheTarget) {
  const auto nao = MakeNao(0);
  Skill s;
  s.name = "rel";
  Keyframe a;
  a.Set(kLle3, 10);
  a.hold = 0.02;
  Keyframe b;
  b.Increment(kLle3, 5);
  b.hold = 0.02;
  s.keyframes = {a, b, b, b};
  KeyframeExecutor ex(nao);
  JointArray<double> measured{}, cmd{};
  measured[kLle3] = 3;  // the measured angle does not matter: inctar adds to the target
  ex.Start(s, measured);
  std::vector<double> t;
  for (int i = 0; i < 4; ++i) {
    ex.Cycle(measured, &cmd);
    t.push_back(ex.targets()[kLle3]);
  }
  EXPECT_EQ(t, (std::vector<double>{10, 15, 20, 25}));
  // clamped to the joint range
  Skill big = s;
  big.keyframes[1].Increment(kLle3, 500);
  KeyframeExecutor ex2(nao);
  ex2.Start(big, measured);
  ex2.Cycle(measured, &cmd);
  ex2.Cycle(measured, &cmd);
  EXPECT_DOUBLE_EQ(ex2.targets()[kLle3], 100);
}

TEST(Executor, OffsetsAddToTheDrivenTargetsWithoutAccumulating) {
  const auto nao = MakeNao(0);
  Skill s;
  s.name = "rel";
  Keyframe a;
  a.Set(kLle3, 10);
  a.hold = 0.02;
  Keyframe b;
  b.Increment(kLle3, 5);
  b.hold = 0.02;
  s.keyframes = {a, b, b};
  for (ExecutorKind kind : {ExecutorKind::kKeyframe, ExecutorKind::kSlot}) {
    const auto ex = MakeExecutor(kind, nao);
    JointArray<double> measured{}, cmd{}, plain{}, off{};
    off[kLle3] = 4;
    off[kLle2] = 200;  // past the range: the driven target is clamped to it
    ex->SetOffsets(off);
    EXPECT_EQ(ex->offsets()[kLle3], 4);
    ex->set_recording(true);
    ex->Start(s, measured);
    const auto ref = MakeExecutor(kind, nao);
    ref->Start(s, measured);
    for (int i = 0; i < 3; ++i) {
      ex->Cycle(measured, &cmd);
      ref->Cycle(measured, &plain);
      // the skill's own targets are those of an executor without offsets
      EXPECT_EQ(ex->targets()[kLle3], ref->targets()[kLle3]) << i;
      // the controller drove toward target + offset: a larger command than without (the slot
      // executor's may both be at its cap)
      if (kind == ExecutorKind::kKeyframe)
        EXPECT_GT(cmd[kLle3], plain[kLle3]) << i;
      else
        EXPECT_GE(cmd[kLle3], plain[kLle3]) << i;
      EXPECT_EQ(ex->record().back().target[kLle3], ex->targets()[kLle3] + 4);
      EXPECT_EQ(ex->record().back().target[kLle2], nao.joints[kLle2].max_deg);
    }
    EXPECT_EQ(ex->targets()[kLle3], 20);  // 10 + 5 + 5: the offsets never entered the sum
  }
}

TEST(KeyframeExecutor, ControllerAndScales) {
  const auto nao = MakeNao(0);
  Skill s;
  s.name = "scale";
  Keyframe a;
  a.Set(kLle4, -20, 0.5);
  a.Set(kRle4, -20);
  a.hold = 1;
  s.keyframes = {a};
  KeyframeExecutor ex(nao);
  JointArray<double> measured{}, cmd{};
  ex.Start(s, measured);
  ex.Cycle(measured, &cmd);
  // error -20: p term -3, d term -0.2 on the first cycle; scale 0.5 halves it
  EXPECT_NEAR(cmd[kRle4], -3.2, 1e-12);
  EXPECT_NEAR(cmd[kLle4], -1.6, 1e-12);
  measured[kRle4] = -10;
  ex.Cycle(measured, &cmd);
  EXPECT_NEAR(cmd[kRle4], 0.15 * -10 + 0.01 * 10, 1e-12);
  // untouched joints hold where they were at the start
  EXPECT_DOUBLE_EQ(cmd[kHe1], 0);
  // scales persist into the next skill
  Skill t;
  t.name = "next";
  Keyframe b;
  b.Set(kLle4, -30);
  b.hold = 0.02;
  t.keyframes = {b};
  ex.Start(t, measured);
  EXPECT_DOUBLE_EQ(ex.scales()[kLle4], 0.5);
}

TEST(KeyframeExecutor, RecordsEveryCycle) {
  const auto nao = MakeNao(0);
  const Skill s = Timed({0.04, 0.04});
  KeyframeExecutor ex(nao);
  ex.set_recording(true);
  JointArray<double> measured{}, cmd{};
  ex.Start(s, measured);
  for (int i = 0; i < 5; ++i) ex.Cycle(measured, &cmd);
  ASSERT_EQ(ex.record().size(), 5u);
  EXPECT_EQ(ex.record()[2].keyframe, 1);
  EXPECT_DOUBLE_EQ(ex.record()[2].target[kHe1], 20);
  EXPECT_EQ(ex.record()[2].measured, measured);
  EXPECT_EQ(ex.record()[4].keyframe, -1);
  EXPECT_GT(ex.record()[0].command[kHe1], 0);
}

TEST(SlotExecutor, InterpolatesLinearlyAndAimsOneCycleAhead) {
  const auto nao = MakeNao(0);
  Skill s;
  s.name = "slots";
  Keyframe a;
  a.Set(kLle3, 40);
  a.hold = 0.1;  // 5 cycles
  Keyframe b;
  b.Set(kLle3, 0);
  b.Set(kRle3, 20);
  b.hold = 0.04;
  s.keyframes = {a, b};
  SlotExecutor ex(nao);
  JointArray<double> measured{}, cmd{};
  ex.Start(s, measured);
  std::vector<double> t;
  for (int i = 0; i < 8; ++i) {
    ex.Cycle(measured, &cmd);
    t.push_back(ex.targets()[kLle3]);
  }
  EXPECT_NEAR(t[0], 8, 1e-9);
  EXPECT_NEAR(t[4], 40, 1e-9);
  // second slot starts from the first slot's goal, 2 cycles to 0
  EXPECT_NEAR(t[5], 20, 1e-9);
  EXPECT_NEAR(t[6], 0, 1e-9);
  EXPECT_TRUE(ex.done());
  // dead-beat: the command covers the remaining degrees in one cycle, capped at 7.03 deg
  SlotExecutor fresh(nao);
  fresh.Start(s, measured);
  fresh.Cycle(measured, &cmd);
  EXPECT_NEAR(cmd[kLle3], 7.03 * 0.8726646259971648, 1e-9);
}

// two keyframes: knees to -40 absolute (0.1 s), then +10 relative (0.06 s)
Skill TwoKeyframes() {
  Skill s;
  s.name = "two";
  Keyframe a, b;
  a.Set(kLle4, -40);
  a.Set(kRle4, -40);
  a.hold = 0.1;
  b.Increment(kLle4, 10);
  b.hold = 0.06;
  s.keyframes = {a, b};
  return s;
}

TEST(ExecutorFactory, MakesTheKindAsked) {
  const NaoDescription nao = MakeNao(0);
  const auto k = MakeExecutor(ExecutorKind::kKeyframe, nao);
  const auto s = MakeExecutor(ExecutorKind::kSlot, nao);
  EXPECT_EQ(k->kind(), ExecutorKind::kKeyframe);
  EXPECT_EQ(s->kind(), ExecutorKind::kSlot);
  EXPECT_NE(dynamic_cast<KeyframeExecutor*>(k.get()), nullptr);
  EXPECT_NE(dynamic_cast<SlotExecutor*>(s.get()), nullptr);
  EXPECT_EQ(ExecutorName(ExecutorKind::kKeyframe), "keyframe");
  EXPECT_EQ(ExecutorName(ExecutorKind::kSlot), "slot");
  EXPECT_EQ(ExecutorKindOf(true), ExecutorKind::kSlot);
  EXPECT_EQ(ExecutorKindOf(false), ExecutorKind::kKeyframe);
}

TEST(ExecutorFactory, ChoosesFromTheFlagTheFormatAndTheMetadata) {
  Skill s = TwoKeyframes();
  EXPECT_EQ(ChooseExecutor("k.json", s), ExecutorKind::kKeyframe);
  EXPECT_EQ(ChooseExecutor("k.skl", s), ExecutorKind::kKeyframe);
  EXPECT_EQ(ChooseExecutor("k.xml", s), ExecutorKind::kSlot);
  EXPECT_EQ(ChooseExecutor("k.json", s, true), ExecutorKind::kSlot);
  // a forced slot executor needs no known format
  EXPECT_EQ(ChooseExecutor("k.unknown", s, true), ExecutorKind::kSlot);
  s.metadata[kMetaExecutor] = "slot";
  EXPECT_EQ(ChooseExecutor("k.json", s), ExecutorKind::kSlot);
  EXPECT_TRUE(UsesSlotExecutor("k.json", s));
}

TEST(ExecutorFactory, CommandsThroughTheInterfaceEqualTheExecutorsOwn) {
  const NaoDescription nao = MakeNao(0);
  const Skill s = TwoKeyframes();
  for (ExecutorKind kind : {ExecutorKind::kKeyframe, ExecutorKind::kSlot}) {
    const auto made = MakeExecutor(kind, nao);
    KeyframeExecutor kex(nao);
    SlotExecutor sex(nao);
    JointArray<double> measured = nao.StandingPose();
    made->Start(s, measured);
    kex.Start(s, measured);
    sex.Start(s, measured);
    for (int i = 0; i < 12; ++i) {
      JointArray<double> a{}, b{};
      made->Cycle(measured, &a);
      if (kind == ExecutorKind::kSlot)
        sex.Cycle(measured, &b);
      else
        kex.Cycle(measured, &b);
      EXPECT_EQ(a, b) << ExecutorName(kind) << " cycle " << i;
      measured[kLle4] += 0.3 * i;
    }
    EXPECT_TRUE(made->done());
  }
}

}  // namespace
}  // namespace ksobi::skill
