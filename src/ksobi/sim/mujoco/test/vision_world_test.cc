// the embedded world's cameras (SceneConfig::vision): every 3rd cycle, what rcssserver3d's
// restricted vision gives (landmarks, ball, robots, lines in the view cone, with noise),
// seeded, and off by default without touching the physics

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/vision.h"

namespace ksobi::sim {
namespace {

SceneConfig TwoRobots(bool vision) {
  SceneConfig s = MakeScene(2);
  s.vision = vision;
  return s;
}

void Place(MujocoWorld& w) {
  w.PlaceRobot(0, -6, 1, 15);   // facing the right goal
  w.PlaceRobot(1, -3, 2, 180);  // ahead of it
}

TEST(WorldVision, SeesLandmarksBallAndRobotsEveryThirdCycle) {
  MujocoWorld w(WorldModel::Create(TwoRobots(true)), 3);
  Place(w);
  const int head = w.BodyId(0, "head");
  int seen = 0;
  for (int k = 1; k <= 9; ++k) {
    w.Step();
    const Perception& p = w.perception(0);
    EXPECT_EQ(p.has_vision, w.cycle() % 3 == 0) << k;
    if (!p.has_vision) continue;
    ++seen;
    Vec3 cam;
    Quat rot;
    w.BodyPose(head, &cam, &rot);
    // the right goal's posts ahead, the left's behind
    bool g1r = false;
    for (const SeenObject& o : p.vision.landmarks) {
      EXPECT_NE(o.name, "G1L");
      if (o.name != "G1R") continue;
      g1r = true;
      EXPECT_NEAR(o.pol.distance, (FindLandmark("G1R")->pos - cam).norm(), 0.05);
      EXPECT_LE(std::abs(o.pol.azimuth_deg), kViewHalfAngleDeg);
    }
    EXPECT_TRUE(g1r);
    ASSERT_TRUE(p.vision.ball.has_value());
    EXPECT_NEAR(p.vision.ball->distance, (p.ball_pos - cam).norm(), 0.05);
    bool other = false;
    for (const SeenPlayer& pl : p.vision.players)
      other = other || (pl.team == "right" && pl.id == 1 && !pl.parts.empty());
    EXPECT_TRUE(other);
    EXPECT_FALSE(p.vision.lines.empty());
  }
  EXPECT_EQ(seen, 3);
}

TEST(WorldVision, IsSeededAndLeavesThePhysicsAlone) {
  MujocoWorld a(WorldModel::Create(TwoRobots(true)), 5), b(WorldModel::Create(TwoRobots(true)), 5),
      c(WorldModel::Create(TwoRobots(true)), 6), off(WorldModel::Create(TwoRobots(false)), 5);
  for (MujocoWorld* w : {&a, &b, &c, &off}) {
    Place(*w);
    for (int k = 0; k < 6; ++k) w->Step();
  }
  ASSERT_TRUE(a.perception(0).has_vision);
  ASSERT_FALSE(a.perception(0).vision.landmarks.empty());
  EXPECT_EQ(a.perception(0).vision.landmarks, b.perception(0).vision.landmarks);
  EXPECT_NE(a.perception(0).vision.landmarks[0].pol, c.perception(0).vision.landmarks[0].pol);
  // off: no vision, and the same motion as with it
  EXPECT_FALSE(off.perception(0).has_vision);
  EXPECT_TRUE(off.perception(0).vision.landmarks.empty());
  EXPECT_EQ(off.perception(0).torso_pos, a.perception(0).torso_pos);
  EXPECT_EQ(off.perception(1).joint_deg, a.perception(1).joint_deg);
  // after a reset the same draws again
  const auto first = a.perception(0).vision.landmarks;
  a.Reset();
  Place(a);
  for (int k = 0; k < 6; ++k) a.Step();
  EXPECT_EQ(a.perception(0).vision.landmarks, first);
}

}  // namespace
}  // namespace ksobi::sim
