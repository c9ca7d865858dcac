#include "ksobi/task/formation.h"

#include <gtest/gtest.h>

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/task/kickoff_task.h"

namespace ksobi::task {
namespace {

const std::string kDir = std::string(KSOBI_DATA_DIR) + "/formations";

// the InputError message of parsing `text` as "bad.json" ("" if it parses)
std::string ErrorOf(const std::string& text) {
  try {
    ParseFormation(text, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Formation, ShippedFormationsLoad) {
  const auto files = FormationFiles(kDir);
  ASSERT_GE(files.size(), 4u);
  bool keeper = false, tracking = false;
  for (const auto& f : files) {
    const Formation fm = LoadFormation(f);
    EXPECT_FALSE(fm.name.empty()) << f;
    EXPECT_FALSE(fm.robots.empty()) << f;
    for (const auto& r : fm.robots) {
      EXPECT_GT(r.x, 0.0) << f;
      keeper |= r.goalkeeper && r.x > 14.0;
    }
    tracking |= fm.keeper_tracks_ball;
  }
  EXPECT_TRUE(keeper);
  EXPECT_TRUE(tracking);
}

TEST(Formation, MalformedFilesNameFileAndField) {
  EXPECT_NE(ErrorOf("{").find("bad.json"), std::string::npos);
  EXPECT_NE(
      ErrorOf(R"({"name": "a", "robots": [{"y": 3}]})").find("bad.json: robots[0].x: missing"),
      std::string::npos);
  EXPECT_NE(ErrorOf(R"({"name": "a", "robots": [{"x": 5, "y": 0}, {"x": "3", "y": 3}]})")
                .find("robots[1].x"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"name": "a", "robots": [{"x": -3, "y": 0}]})").find("own half"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"name": "a", "robots": [{"x": 1.0, "y": 0.5}]})").find("centre circle"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"name": "a", "robots": [{"x": 5, "y": 0, "speed": 1}]})")
                .find("robots[0].speed: unknown"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"robots": [{"x": 5, "y": 0}]})").find("name"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"name": "a", "keeper_tracks_ball": true, "robots": [{"x": 5, "y": 0}]})")
                .find("no goalkeeper"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(R"({"name": "a", "robots": [{"x": 5, "y": 0}, {"x": 5.1, "y": 0}]})").find("0.3 m"),
      std::string::npos);
  EXPECT_EQ(ErrorOf(R"({"name": "a", "robots": [{"x": 5, "y": 0, "role": "goalkeeper"}]})"), "");
  EXPECT_THROW(LoadFormation(kDir + "/does_not_exist.json"), InputError);
}

TEST(Formation, RobotsStandForThreeSeconds) {
  for (const auto& f : FormationFiles(kDir)) {
    const Formation fm = LoadFormation(f);
    const auto model = sim::WorldModel::Create(KickoffScene(&fm));
    sim::MujocoWorld w(model, 1);
    w.Reset();
    PlaceFormation(w, fm);
    for (int k = 0; k < 2; ++k) w.PlaceRobot(k, -3.0 - k, 5.0, 0);
    w.SetPlayMode(sim::PlayMode::kPlayOn);
    for (int c = 0; c < 150; ++c) w.Step();  // 3 s, the motors hold the placed pose
    for (size_t i = 0; i < fm.robots.size(); ++i) {
      const sim::Perception& p = w.perception(kFirstOpponent + static_cast<int>(i));
      EXPECT_LT(sim::TiltDeg(p.torso_rot), 20.0) << f << " robot " << i;
      EXPECT_NEAR(p.torso_pos.x(), fm.robots[i].x, 0.1) << f << " robot " << i;
    }
  }
}

TEST(Formation, GoalThroughAFormationIsDetected) {
  const Formation fm = LoadFormation(kDir + "/keeper.json");
  const auto model = sim::WorldModel::Create(KickoffScene(&fm));
  sim::MujocoWorld w(model, 1);
  w.Reset();
  PlaceFormation(w, fm);
  for (int k = 0; k < 2; ++k) w.PlaceRobot(k, -3.0 - k, 5.0, 0);
  w.SetPlayMode(sim::PlayMode::kPlayOn);
  // past the goalkeeper at y = 0, toward the goal at y = 0.7
  w.PlaceBall(Vec3(12.0, 0.7, sim::kBallRadius), Vec3(8.0, 0.0, 0.0));  // rolls about 5 m
  bool goal = false;
  for (int c = 0; c < 100 && !goal; ++c) {
    w.Step();
    goal = w.referee().play_mode() == sim::PlayMode::kGoalLeft;
  }
  EXPECT_TRUE(goal);
  EXPECT_EQ(w.referee().score_left(), 1);
}

}  // namespace
}  // namespace ksobi::task
