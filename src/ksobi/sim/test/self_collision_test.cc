#include "ksobi/sim/self_collision.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ksobi::sim {
namespace {

Box Cube(const Vec3& c, double half, double yaw = 0) {
  Box b;
  b.center = c;
  b.axes = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  b.half = Vec3::Constant(half);
  return b;
}

TEST(SelfCollision, BoxOverlapIsTheLeastPenetration) {
  EXPECT_NEAR(BoxOverlap(Cube({0, 0, 0}, 0.5), Cube({0.9, 0, 0}, 0.5)), 0.1, 1e-12);
  EXPECT_NEAR(BoxOverlap(Cube({0, 0, 0}, 0.5), Cube({0.9, 0.95, 0}, 0.5)), 0.05, 1e-12);
  EXPECT_LT(BoxOverlap(Cube({0, 0, 0}, 0.5), Cube({1.2, 0, 0}, 0.5)), 0);
  // a cube turned 45 deg: its corner reaches sqrt(0.5) = 0.707 along x
  EXPECT_NEAR(BoxOverlap(Cube({0, 0, 0}, 0.5), Cube({1.1, 0, 0}, 0.5, M_PI / 4)),
              0.5 + std::sqrt(0.5) - 1.1, 1e-9);
  // the axes of separation beyond the faces: two boxes edge to edge apart
  const Box a = Cube({0, 0, 0}, 0.5, M_PI / 4);
  Box b = Cube({0, 0, 0}, 0.5);
  b.axes = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
  b.center = Vec3(0, 0, 1.5);
  EXPECT_LT(BoxOverlap(a, b), 0);
  EXPECT_NEAR(BoxOverlap(a, a), 1.0, 1e-12);  // a box in itself: its full width
}

TEST(SelfCollision, TheNaosBoxesPairsAndFrozenJoints) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const SelfColliders c = MakeSelfColliders(nao);
  // torso, upper and lower arms, thighs, shanks, feet
  ASSERT_EQ(c.bodies.size(), 11u);
  EXPECT_EQ(c.pairs.size(), 55u - 6u);  // without thigh-torso, shank-thigh, foot-shank
  for (size_t i = 0; i < c.bodies.size(); ++i) {
    const std::string& n = nao.bodies[c.bodies[i]].name;
    if (n == "torso") EXPECT_TRUE(c.freeze[i].empty());
    if (n == "lshank") EXPECT_EQ(c.freeze[i], (std::vector<int>{10, 11, 12, 13, 14, 15}));
    if (n == "rlowerarm") EXPECT_EQ(c.freeze[i], (std::vector<int>{6, 7, 8, 9}));
  }
  const SelfColliders t = MakeSelfColliders(robot::MakeNao(4));
  EXPECT_EQ(t.bodies.size(), 13u);
  EXPECT_EQ(t.pairs.size(), 78u - 8u);
  for (size_t i = 0; i < t.bodies.size(); ++i)
    if (robot::MakeNao(4).bodies[t.bodies[i]].name == "ltoe") EXPECT_EQ(t.freeze[i].size(), 7u);
}

TEST(SelfCollision, OverlappingBoxesFreezeTheirLimbsOneSecondThenTwoSecondsImmune) {
  SelfColliders c;
  c.bodies = {0, 1};
  c.freeze = {{}, {robot::kLae1, robot::kLae2}};
  c.pairs = {{0, 1}};
  const std::vector<Box> apart = {Cube({0, 0, 0}, 0.05), Cube({0.2, 0, 0}, 0.05)};
  const std::vector<Box> grazing = {Cube({0, 0, 0}, 0.05), Cube({0.07, 0, 0}, 0.05)};  // 3 cm
  const std::vector<Box> deep = {Cube({0, 0, 0}, 0.05), Cube({0.05, 0, 0}, 0.05)};     // 5 cm
  SelfCollisionState s;
  EXPECT_FALSE(s.Update(c, apart, 0));
  EXPECT_FALSE(s.Update(c, grazing, 1));  // within the tolerance
  EXPECT_FALSE(s.frozen(robot::kLae1, 1));
  EXPECT_TRUE(s.Update(c, deep, 10));
  EXPECT_TRUE(s.frozen(robot::kLae1, 10));
  EXPECT_TRUE(s.frozen(robot::kLae2, 59));
  EXPECT_FALSE(s.frozen(robot::kLae2, 60));
  EXPECT_FALSE(s.frozen(robot::kRae1, 10));  // not in the box's list
  EXPECT_FALSE(s.Update(c, deep, 100));      // thawing: not frozen again
  EXPECT_FALSE(s.frozen(robot::kLae1, 100));
  EXPECT_TRUE(s.Update(c, deep, 160));  // 1 s frozen + 2 s after
  EXPECT_TRUE(s.frozen(robot::kLae1, 160));
}

}  // namespace
}  // namespace ksobi::sim
