// the fall detector: synthetic accelerometer sequences, and robots toppled in the embedded world

#include "ksobi/behavior/fall/fall.h"

#include <gtest/gtest.h>

#include "ksobi/behavior/fall/fall_over.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/episode.h"

namespace ksobi::behavior {
namespace {

constexpr double g = 9.81;

FallState Feed(FallDetector& d, const Vec3& acc, int cycles, const Vec3& gyro = Vec3::Zero()) {
  for (int i = 0; i < cycles; ++i) d.Update(acc, gyro);
  return d.state();
}

TEST(FallDetector, StandingStaysStanding) {
  FallDetector d;
  EXPECT_EQ(Feed(d, {0.3, -0.2, g}, 200), FallState::kStanding);
  EXPECT_FALSE(d.fallen());
  // a 30 degree lean forward is no fall
  EXPECT_EQ(Feed(d, {0, -g * 0.5, g * 0.87}, 200), FallState::kStanding);
}

TEST(FallDetector, EachSideFromItsAxis) {
  const struct {
    Vec3 acc;
    FallState want;
  } cases[] = {{{0, g, 0.3}, FallState::kBack},
               {{0, -g, 0.3}, FallState::kFront},
               {{g, 0, 0.3}, FallState::kLeft},
               {{-g, 0, 0.3}, FallState::kRight}};
  for (const auto& c : cases) {
    FallDetector d;
    Feed(d, {0, 0, g}, 50);
    EXPECT_EQ(Feed(d, c.acc, 100), c.want) << FallStateName(c.want);
    EXPECT_TRUE(d.fallen());
  }
}

TEST(FallDetector, LowPassIgnoresASpike) {
  FallDetector d;
  Feed(d, {0, 0, g}, 50);
  // one cycle of a hard knock (a foot landing) reads far off, then upright again
  d.Update({0, -40, -20}, Vec3::Zero());
  EXPECT_EQ(Feed(d, {0, 0, g}, 50), FallState::kStanding);
}

TEST(FallDetector, TakesSomeCyclesThenStaysFallenUntilUpright) {
  FallDetector d;
  Feed(d, {0, 0, g}, 50);
  // the low-pass (0.1) needs a few cycles to pass 6.5 on y, plus the confirmation
  int cycles = 0;
  while (!d.fallen() && cycles < 100) d.Update({0, g, 0}, Vec3::Zero()), ++cycles;
  EXPECT_GE(cycles, 5);
  EXPECT_LE(cycles, 20);
  EXPECT_EQ(d.state(), FallState::kBack);
  // half way up (45 degrees): still fallen on the back (hysteresis)
  EXPECT_EQ(Feed(d, {0, g * 0.7, g * 0.7}, 100), FallState::kBack);
  // rolled onto the front
  EXPECT_EQ(Feed(d, {0, -g, 0}, 100), FallState::kFront);
  EXPECT_EQ(Feed(d, {0, 0, g}, 100), FallState::kStanding);
}

TEST(FallDetector, StillFromTheGyro) {
  FallDetector d;
  Feed(d, {0, g, 0}, 50, {0, 200, 0});
  EXPECT_FALSE(d.still());
  Feed(d, {0, g, 0}, 50, {1, 2, 0});
  EXPECT_TRUE(d.still());
}

TEST(FallDetector, Names) {
  for (FallState s : {FallState::kStanding, FallState::kFront, FallState::kBack, FallState::kLeft,
                      FallState::kRight})
    EXPECT_EQ(FallStateFromName(FallStateName(s)), s);
  EXPECT_THROW(FallStateFromName("up"), std::exception);
}

// the embedded world: placed upright, the detector says standing; toppled, it names the side
TEST(FallDetectorWorld, StandingRobotIsStanding) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  auto exec = skill::MakeExecutor(skill::ExecutorKind::kSlot, world->description(0));
  FallDetector d;
  skill::PlaceInPose(*world, 0, world->description(0).StandingPose(), -6, 3, 0);
  world->SetPlayMode(sim::PlayMode::kPlayOn);
  exec->SetTargets(world->description(0).StandingPose());
  robot::JointArray<double> cmd{};
  for (int i = 0; i < 150; ++i) {
    exec->Cycle(world->perception(0).joint_deg, &cmd);
    for (int j = 0; j < world->num_joints(0); ++j) world->SetJointVelocity(0, j, cmd[j]);
    world->Step();
    d.Update(world->perception(0).acc, world->perception(0).gyro);
    ASSERT_FALSE(d.fallen()) << "cycle " << i;
  }
}

class FallWorld : public ::testing::TestWithParam<std::tuple<FallState, int>> {};

TEST_P(FallWorld, ToppledRobotLiesOnThatSide) {
  const auto [side, type] = GetParam();
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type), {}, 3)();
  auto exec = skill::MakeExecutor(skill::ExecutorKind::kSlot, world->description(0));
  FallDetector d;
  FallOver(*world, 0, side, -6, 3, 30, true, exec.get(), &d);
  EXPECT_EQ(d.state(), side) << FallStateName(d.state());
  EXPECT_TRUE(d.still());
  EXPECT_TRUE(sim::Fallen(world->perception(0)));  // ground truth agrees
}

INSTANTIATE_TEST_SUITE_P(Sides, FallWorld,
                         ::testing::Combine(::testing::Values(FallState::kFront, FallState::kBack,
                                                              FallState::kLeft, FallState::kRight),
                                            ::testing::Values(0, 4)));

}  // namespace
}  // namespace ksobi::behavior
