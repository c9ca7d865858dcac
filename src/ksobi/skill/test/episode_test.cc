// the episode helper: place, settle, start a skill
#include "ksobi/skill/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/referee.h"
#include "ksobi/skill/executor.h"

namespace ksobi::skill {
namespace {

using namespace robot;

const NaoDescription& Nao() {
  static const NaoDescription nao = MakeNao(0);
  return nao;
}

// a world that records what is done to it; its perceived angles are whatever the test sets
class FakeWorld final : public sim::Simulator {
 public:
  explicit FakeWorld(bool sets_joint_angles = true) : sets_joint_angles_(sets_joint_angles) {}

  int num_robots() const override { return 1; }
  int num_joints(int) const override { return Nao().num_joints(); }
  const NaoDescription& description(int) const override { return Nao(); }
  void Reset() override {}
  void SetJointVelocity(int, int joint, double v) override { velocity[joint] = v; }
  void Step() override {
    ++steps;
    p_.time += sim::kCycle;
  }
  const sim::Perception& perception(int) const override { return p_; }
  const sim::Fault& fault() const override { return fault_; }
  double time() const override { return p_.time; }
  void PlaceRobot(int, double x, double y, double yaw, bool) override {
    placements.push_back({x, y, yaw, static_cast<double>(steps)});
  }
  void PlaceBall(const Vec3& pos, const Vec3&) override { ball = pos; }
  bool SetJointAngles(int, const JointArray<double>& deg) override {
    if (!sets_joint_angles_) return false;
    angles = deg;
    p_.joint_deg = deg;
    return true;
  }
  void SetPlayMode(sim::PlayMode m) override { mode = m; }
  void KickOff(sim::Team) override { mode = sim::PlayMode::kKickOffLeft; }
  const sim::Referee& referee() const override { return referee_; }
  void SetRefereeConfig(const sim::RefereeConfig&) override {}

  sim::Perception& perceived() { return p_; }

  int steps = 0;
  std::vector<std::array<double, 4>> placements;  // x, y, yaw, steps before
  JointArray<double> angles{}, velocity{};
  Vec3 ball = Vec3::Constant(-1);
  sim::PlayMode mode = sim::PlayMode::kBeforeKickOff;

 private:
  bool sets_joint_angles_;
  sim::Perception p_;
  sim::Fault fault_;
  sim::Referee referee_;
};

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

TEST(SkillEpisode, PlacesTheRobotInTheSkillsFirstPoseAtTheStart) {
  FakeWorld w;
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s);
  EXPECT_EQ(ep.Place(-0.2, 0.05, 10), 0);
  EXPECT_EQ(w.angles, FirstPose(s, Nao()));
  EXPECT_EQ(w.angles[kLle4], -40);
  EXPECT_EQ(w.angles[kLae1], Nao().StandingPose()[kLae1]);
  ASSERT_EQ(w.placements.size(), 1u);
  EXPECT_EQ(w.placements[0], (std::array<double, 4>{-0.2, 0.05, 10, 0}));
  EXPECT_EQ(w.steps, 0);
  EXPECT_EQ(ep.targets(), FirstPose(s, Nao()));
  EXPECT_FALSE(ep.started());
  EXPECT_FALSE(ep.done());
  EXPECT_EQ(ep.keyframe(), -1);
}

TEST(SkillEpisode, OnAWorldWithoutJointAnglesTakesThePoseBehindTheStart) {
  FakeWorld w(false);
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s);
  EXPECT_EQ(ep.Place(-0.2, 0.05, 10), sim::CyclesIn(kPoseTime));
  EXPECT_EQ(w.steps, 50);
  ASSERT_EQ(w.placements.size(), 2u);
  EXPECT_EQ(w.placements[0], (std::array<double, 4>{-0.2 - kPoseDistance, 0.05, 10, 0}));
  EXPECT_EQ(w.placements[1], (std::array<double, 4>{-0.2, 0.05, 10, 50}));
}

TEST(SkillEpisode, SettlesForTheRoundedNumberOfCycles) {
  EXPECT_EQ(sim::CyclesIn(kDefaultSettle), 150);
  EXPECT_EQ(sim::CyclesIn(0.5), 25);
  EXPECT_EQ(sim::CyclesIn(0.03), 2);
  EXPECT_EQ(sim::CyclesIn(0.0), 0);
  FakeWorld w;
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s);
  ep.Place(0, 0, 0);
  EXPECT_TRUE(ep.Settle(0.5));
  EXPECT_EQ(w.steps, 25);
  EXPECT_NEAR(w.time(), 0.5, 1e-12);
  EXPECT_TRUE(ep.Settle(0));
  EXPECT_EQ(w.steps, 25);
  // carry_on is asked after each step; false stops the settle there
  int asked = 0;
  EXPECT_FALSE(ep.Settle(1.0, [&] { return ++asked < 3; }));
  EXPECT_EQ(asked, 3);
  EXPECT_EQ(w.steps, 28);
  EXPECT_TRUE(ep.Settle(0.1, [&] { return ++asked > 0; }));
  EXPECT_EQ(w.steps, 33);
  EXPECT_FALSE(ep.started());
}

TEST(SkillEpisode, HoldsThePoseWithThePdControllerAndSendsItsCommands) {
  FakeWorld w;
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s);
  ep.Place(0, 0, 0);
  w.perceived().joint_deg[kRae1] -= 10;  // 10 deg short of the held pose
  ep.Drive();
  EXPECT_EQ(w.steps, 0);
  // p 0.15 and d 0.01 rad/s per degree, the error 10 deg, the previous error 0
  EXPECT_NEAR(ep.command()[kRae1], 1.6, 1e-12);
  EXPECT_NEAR(ep.command()[kLle4], 0, 1e-12);
  EXPECT_EQ(w.velocity, ep.command());
  ep.Cycle();
  EXPECT_EQ(w.steps, 1);
  EXPECT_NEAR(ep.command()[kRae1], 1.5, 1e-12);  // the error has not changed
}

TEST(SkillEpisode, ContinueRunsAKeyframeSkillOnTheHoldingExecutorFreshOnANewOne) {
  const Skill s = TwoKeyframes();
  double first_command[2] = {0, 0};
  for (Handover h : {Handover::kContinue, Handover::kFresh}) {
    FakeWorld w;
    SkillEpisode ep(w, 0, Nao(), &s, ExecutorKind::kKeyframe, h);
    ep.Place(0, 0, 0);
    w.perceived().joint_deg[kRae1] -= 10;
    ep.Settle(0.02);
    const Executor* hold = &ep.executor();
    ep.Start();
    EXPECT_TRUE(ep.started());
    EXPECT_EQ(&ep.executor() == hold, h == Handover::kContinue);
    EXPECT_EQ(ep.executor().kind(), ExecutorKind::kKeyframe);
    ep.Cycle();
    EXPECT_EQ(ep.keyframe(), 0);
    first_command[h == Handover::kFresh] = ep.command()[kRae1];
  }
  // the same 10 deg error: the holding executor remembers it (no D term), a new one does not
  EXPECT_NEAR(first_command[0], 1.5, 1e-12);
  EXPECT_NEAR(first_command[1], 1.6, 1e-12);
}

TEST(SkillEpisode, RunsASlotSkillOnASlotExecutorUntilItsEnd) {
  FakeWorld w;
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s, ExecutorKind::kSlot);
  ep.Place(0, 0, 0);
  ep.Settle(0.1);
  EXPECT_EQ(ep.executor().kind(), ExecutorKind::kKeyframe);  // the hold
  ep.Start();
  EXPECT_EQ(ep.kind(), ExecutorKind::kSlot);
  EXPECT_EQ(ep.executor().kind(), ExecutorKind::kSlot);
  int cycles = 0;
  while (!ep.done() && cycles < 100) {
    ep.Cycle();
    ++cycles;
  }
  EXPECT_EQ(cycles, 8);  // 0.1 s + 0.06 s of slots
  EXPECT_EQ(ep.keyframe(), -1);
}

TEST(SkillEpisode, WithoutASkillHoldsThePoseItIsGiven) {
  FakeWorld w;
  SkillEpisode ep(w, 0, Nao(), nullptr);
  ep.Place(1, 2, 90);
  EXPECT_EQ(w.angles, Nao().StandingPose());
  JointArray<double> crouch = Nao().StandingPose();
  crouch[kLle4] = -60;
  ep.Hold(crouch);
  EXPECT_EQ(ep.targets()[kLle4], -60);
  EXPECT_TRUE(ep.Settle(0.2));
  EXPECT_LT(w.velocity[kLle4], 0);
  EXPECT_FALSE(ep.done());
}

TEST(SkillEpisode, BeginAtCentreSpotPlacesSettlesPlaysOnAndStarts) {
  FakeWorld w;
  const Skill s = TwoKeyframes();
  SkillEpisode ep(w, 0, Nao(), &s, ExecutorKind::kKeyframe, Handover::kFresh);
  BeginAtCentreSpot(w, ep, -0.18, -0.05, 5, 0.4);
  ASSERT_EQ(w.placements.size(), 1u);
  EXPECT_EQ(w.placements[0], (std::array<double, 4>{-0.18, -0.05, 5, 0}));
  EXPECT_EQ(w.ball, Vec3(0, 0, sim::kBallRadius));
  EXPECT_EQ(w.steps, 20);
  EXPECT_EQ(w.mode, sim::PlayMode::kPlayOn);
  EXPECT_TRUE(ep.started());
  EXPECT_FALSE(ep.done());
}

TEST(SkillEpisode, StandsAtItsStartOnTheEmbeddedWorld) {
  const auto model = sim::WorldModel::Create(sim::MakeScene(1, 0));
  sim::MujocoWorld w(model, 1);
  Skill s = TwoKeyframes();
  s.keyframes.erase(s.keyframes.begin());  // relative only: the first pose is the standing pose
  SkillEpisode ep(w, 0, model->description(0), &s);
  ep.Place(-1.0, 2.0, 30);
  EXPECT_TRUE(ep.Settle(1.0));
  const sim::Perception& p = w.perception(0);
  EXPECT_NEAR(p.torso_pos.x(), -1.0, 0.03);
  EXPECT_NEAR(p.torso_pos.y(), 2.0, 0.03);
  EXPECT_NEAR(sim::Heading(p.torso_rot), 30, 3);
  EXPECT_NEAR(p.joint_deg[kLae1], -90, 2);
  EXPECT_NEAR(p.joint_deg[kLle4], 0, 2);
  EXPECT_FALSE(sim::Fallen(p));
  EXPECT_NEAR(w.time(), 1.0, 1e-9);
}

}  // namespace
}  // namespace ksobi::skill
