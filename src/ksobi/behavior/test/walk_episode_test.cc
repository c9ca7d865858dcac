// the walk in the embedded world: standing, forward, sideways, turning, determinism

#include "ksobi/behavior/walk/walk_episode.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

WalkParams Normal(int type = 0) {
  return LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/normal.json", type);
}

WalkResult Walk(const WalkEpisodeConfig& c, int type = 0, uint64_t seed = 1,
                const WalkParams* params = nullptr) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type), {}, seed)();
  return RunWalkEpisode(*world, 0, params ? *params : Normal(type), c);
}

TEST(WalkEpisode, ZeroVelocityStandsStillFor10s) {
  WalkEpisodeConfig c;
  c.seconds = 10;
  c.record = true;
  const WalkResult r = Walk(c);
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.fault);
  EXPECT_LT(r.distance_m, 0.03);
  EXPECT_LT(std::abs(r.heading_drift_deg), 2.0);
  double top = 0;
  for (const WalkSample& s : r.trajectory)
    top = std::max(top, (s.torso - r.trajectory[0].torso).norm());
  EXPECT_LT(top, 0.03);
}

// Several robots in one world, each driven by its own WalkDriver's Command before one step: both
// walk, and the one asked to stand stands.
TEST(WalkDriver, SeveralRobotsWalkInOneWorld) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(3))();
  world->Reset();
  std::vector<WalkDriver> drivers;
  for (int r = 0; r < 3; ++r) {
    WalkStart s;
    s.settle = 0;
    s.x = r == 2 ? 4 : -4;  // robot 2 is Right: in its own half, facing -x
    s.y = -3 + 3 * r;
    s.heading_deg = r == 2 ? 180 : 0;
    drivers.emplace_back(*world, r, Normal(), s);
  }
  std::vector<Vec3> start;
  for (int i = 0; i < 250; ++i) {
    if (i == 1)  // (the perceptions show the placement after the first step)
      for (int r = 0; r < 3; ++r) start.push_back(world->perception(r).torso_pos);
    for (int r = 0; r < 3; ++r) drivers[r].Command(r == 1 ? WalkRequest{} : WalkRequest{0.5, 0, 0});
    world->Step();
  }
  for (int r = 0; r < 3; ++r) ASSERT_FALSE(sim::Fallen(world->perception(r))) << "robot " << r;
  EXPECT_GT(world->perception(0).torso_pos.x() - start[0].x(), 1.0);
  EXPECT_LT(world->perception(2).torso_pos.x() - start[2].x(), -1.0);
  EXPECT_LT((world->perception(1).torso_pos - start[1]).head<2>().norm(), 0.1);
}

TEST(WalkEpisode, Forward5mKeepsHeading) {
  WalkEpisodeConfig c;
  const WalkParams p = Normal();
  c.request.forward_mps = 0.8 * p.max_forward_mps();
  c.seconds = 1.4 * 5.0 / c.request.forward_mps + 2;  // the start and a slower walk
  const WalkResult r = Walk(c);
  EXPECT_FALSE(r.fell) << r.fell_at_s;
  EXPECT_GT(r.distance_m, 5.0);
  EXPECT_LT(std::abs(r.heading_drift_deg), 5.0);
  EXPECT_LT(std::abs(r.lateral_drift_m), 0.5);
  // every foot within reach; the normal set's steps hold the back foot's ankle at its 75 deg
  // stop for part of each step (IkStatus::kClamped), which the server walks with too
  EXPECT_EQ(r.ik_unreachable, 0);
  EXPECT_GE(r.ik_not_ok, r.ik_unreachable);
}

TEST(WalkEpisode, SameSeedSameTrajectory) {
  WalkEpisodeConfig c;
  c.request = {0.15, 0.03, 0.2};
  c.seconds = 4;
  c.record = true;
  const WalkResult a = Walk(c, 0, 7), b = Walk(c, 0, 7), other = Walk(c, 0, 8);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(a.trajectory[i].torso.x(), b.trajectory[i].torso.x()) << i;
    ASSERT_EQ(a.trajectory[i].torso.y(), b.trajectory[i].torso.y()) << i;
    ASSERT_EQ(a.trajectory[i].torso.z(), b.trajectory[i].torso.z()) << i;
  }
  EXPECT_NE(a.trajectory.back().torso.x(), other.trajectory.back().torso.x());
}

TEST(WalkEpisode, SidewaysBackwardAndTurningGoTheRightWay) {
  const WalkParams p = Normal();
  WalkEpisodeConfig c;
  c.seconds = 6;
  c.request = {0, 0.8 * p.max_sideways_mps(), 0};
  const WalkResult left = Walk(c);
  EXPECT_FALSE(left.fell);
  EXPECT_GT(left.sideways_m, 0.3);
  c.request = {0, -0.8 * p.max_sideways_mps(), 0};
  const WalkResult right = Walk(c);
  EXPECT_FALSE(right.fell);
  EXPECT_LT(right.sideways_m, -0.3);
  c.request = {-0.8 * p.max_backward_mps(), 0, 0};
  const WalkResult back = Walk(c);
  EXPECT_FALSE(back.fell);
  EXPECT_LT(back.forward_m, -0.3);
  c.request = {0, 0, 0.8 * p.max_turn_radps()};
  const WalkResult ccw = Walk(c);
  EXPECT_FALSE(ccw.fell);
  EXPECT_GT(ccw.turn_deg, 60);
  c.request = {0, 0, -0.8 * p.max_turn_radps()};
  const WalkResult cw = Walk(c);
  EXPECT_FALSE(cw.fell);
  EXPECT_LT(cw.turn_deg, -60);
}

TEST(WalkEpisode, EveryTypeWalksForward) {
  for (int type = 0; type < 5; ++type) {
    WalkEpisodeConfig c;
    const WalkParams p = Normal(type);
    c.request.forward_mps = 0.8 * p.max_forward_mps();
    c.seconds = 8;
    const WalkResult r = Walk(c, type, 1, &p);
    EXPECT_FALSE(r.fell) << "type " << type << " fell at " << r.fell_at_s;
    EXPECT_GT(r.distance_m, 0.6 * c.request.forward_mps * c.seconds) << "type " << type;
  }
}

}  // namespace
}  // namespace ksobi::behavior
