// The league agent's pieces on the embedded world: the modelled world (perception through
// the world model) and one player run as an agent.

#include "ksobi/behavior/team/agent.h"
#include "ksobi/behavior/team/game.h"
#include "ksobi/behavior/team/model_view.h"
#include "ksobi/behavior/team/rules_check.h"
#include "ksobi/behavior/walk/walk_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ksobi/behavior/worldmodel/modelled_world.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

const std::string kData = KSOBI_DATA_DIR;

std::unique_ptr<sim::Simulator> SeeingWorld(int robots, uint64_t seed = 4) {
  sim::SceneConfig scene = sim::MakeScene(robots, 0);
  scene.vision = true;
  return sim::MakeWorldFactory(scene, {}, seed)();
}

TEST(ModelledWorld, ARobotsPerceptionIsItsWorldModelsEstimate) {
  const auto world = SeeingWorld(2);
  world->Reset();
  WorldModelConfig wc;
  wc.team = "left";
  wc.unum = 1;
  ModelledWorld mw(*world, {{0, wc}});
  EXPECT_TRUE(mw.modelled(0));
  EXPECT_FALSE(mw.modelled(1));
  // the ball not seen yet: where every kick-off has it
  world->SetPlayMode(sim::PlayMode::kPlayOn);  // (before a kick-off it is held at the centre)
  world->PlaceBall(Vec3(-1.5, 2.5, sim::kBallRadius));
  EXPECT_NEAR(mw.perception(0).ball_pos.head<2>().norm(), 0.0, 1e-12);
  mw.PlaceRobot(0, -3, 2, 30);
  mw.PlaceRobot(1, 5, -5, 180);
  for (int i = 0; i < 100; ++i) mw.Step();
  ASSERT_FALSE(mw.fault().active);
  const sim::Perception& est = mw.perception(0);
  const sim::Perception& truth = world->perception(0);
  EXPECT_LT((est.torso_pos - truth.torso_pos).head<2>().norm(), 0.15);
  EXPECT_LT(std::abs(WrapDeg(sim::Heading(est.torso_rot) - sim::Heading(truth.torso_rot))), 3.0);
  EXPECT_LT((est.ball_pos - truth.ball_pos).head<2>().norm(), 0.2);
  EXPECT_NE(est.torso_pos.x(), truth.torso_pos.x());  // an estimate, not the truth
  EXPECT_NE(est.ball_pos.x(), truth.ball_pos.x());
  EXPECT_EQ(est.joint_deg, truth.joint_deg);  // the perceptors pass through
  EXPECT_EQ(est.time, truth.time);
  EXPECT_FALSE(sim::Fallen(est));
  // a robot not modelled is the world's
  EXPECT_EQ(mw.perception(1).torso_pos, world->perception(1).torso_pos);
  EXPECT_LT(mw.model(0).SelfAge(), 0.1);
}

TEST(ModelledWorld, RefusesARobotNotInTheWorldOrListedTwice) {
  const auto world = SeeingWorld(1);
  EXPECT_THROW(ModelledWorld(*world, {{1, {}}}), InputError);
  EXPECT_THROW(ModelledWorld(*world, {{-1, {}}}), InputError);
  EXPECT_THROW(ModelledWorld(*world, {{0, {}}, {0, {}}}), InputError);
}

TEST(ModelView, TheTeamsViewIsWhatItsPlayersSaw) {
  TeamConfig left, right;
  left.players = {{1, 0, "field", -5, 0}, {2, 0, "field", -5, 2}};
  right.players = {{1, 0, "field", -5, 0}};
  right.ground_truth = true;
  const sim::SceneConfig scene = GameScene(left, right);
  EXPECT_TRUE(scene.vision);  // a team on its models: the cameras on
  const auto world = sim::MakeWorldFactory(scene, {}, 6)();
  world->Reset();
  world->SetPlayMode(sim::PlayMode::kPlayOn);
  ModelledWorld mw(*world, {{0, {.team = "left", .unum = 1}}, {1, {.team = "left", .unum = 2}}});
  mw.PlaceRobot(0, -3, 0, 0);
  mw.PlaceRobot(1, -1.8, 1.3, -90);  // in 0's view
  mw.PlaceRobot(2, -1, 0.5, 180);
  world->PlaceBall(Vec3(-2, 0.4, sim::kBallRadius));
  for (int i = 0; i < 60; ++i) mw.Step();
  const FieldView v = ModelView(mw, {0, 1}, left);
  ASSERT_TRUE(v.own[0] && v.own[1]);
  EXPECT_LT((*v.own[0] - world->perception(0).torso_pos.head<2>()).norm(), 0.15);
  EXPECT_LT((*v.own[1] - world->perception(1).torso_pos.head<2>()).norm(), 0.15);
  EXPECT_LT((v.ball - Vec2(-2, 0.4)).norm(), 0.2);
  ASSERT_EQ(v.opponents.size(), 1u);
  EXPECT_LT((v.opponents[0] - world->perception(2).torso_pos.head<2>()).norm(), 0.3);
  // a player not controlled here is where a teammate saw it (player 2 is in 1's view)
  const FieldView alone = ModelView(mw, {0, -1}, left);
  ASSERT_TRUE(alone.own[1].has_value());
  EXPECT_LT((*alone.own[1] - world->perception(1).torso_pos.head<2>()).norm(), 0.3);
  // no view without the controlled robots' models
  EXPECT_FALSE(GameScene(right, right).vision);
}

TeamConfig Pair() {
  TeamConfig t;
  t.name = "left";  // the embedded world's vision names the teams left and right
  t.kickoff_set_play = false;
  t.long_kicks = false;
  t.players.push_back({1, 0, "goalkeeper", -14.5, 0});
  t.players.push_back({2, 0, "field", -4, 1.5});
  return t;
}

std::unique_ptr<sim::Simulator> OneRobot(int type) {
  return sim::MakeWorldFactory(sim::MakeScene(1, type))();
}

TEST(Agent, BeamsToItsSpotAndStaysLocalizedOnItsPerceptorsAlone) {
  const auto assets = LoadTeamAssets(Pair(), kData, OneRobot);
  const auto world = SeeingWorld(1);
  world->Reset();  // BeforeKickOff
  AgentConfig c;
  c.team_name = "left";
  c.unum = 2;
  c.max_time_s = 4;
  const AgentResult r = RunAgent(*world, sim::Team::kLeft, *assets, c);
  EXPECT_FALSE(r.fault) << r.fault_what;
  EXPECT_EQ(r.ended, "max_time");
  EXPECT_EQ(r.cycles, 200);
  EXPECT_EQ(r.beams, 1);
  EXPECT_EQ(r.stats.falls, 0);
  EXPECT_GT(r.localized_fraction, 0.8);
  EXPECT_EQ(r.side, sim::Team::kLeft);
  const Vec3 at = world->perception(0).torso_pos;  // the truth
  EXPECT_LT(std::hypot(at.x() + 4, at.y() - 1.5), 0.3);
  const nlohmann::json j = AgentResultToJson(r);
  EXPECT_EQ(j.at("cycles"), 200);
  EXPECT_EQ(j.at("side"), "left");
}

TEST(Agent, APlayerJoiningDuringPlayGoesForTheBallWithoutABeam) {
  const auto assets = LoadTeamAssets(Pair(), kData, OneRobot);
  const auto world = SeeingWorld(1);
  world->Reset();
  world->PlaceRobot(0, -2, 0, 0);
  world->PlaceBall(Vec3(-0.8, 0.3, sim::kBallRadius));
  world->SetPlayMode(sim::PlayMode::kPlayOn);
  AgentConfig c;
  c.team_name = "left";
  c.unum = 2;
  c.max_time_s = 3;
  const AgentResult r = RunAgent(*world, sim::Team::kLeft, *assets, c);
  EXPECT_FALSE(r.fault) << r.fault_what;
  EXPECT_EQ(r.beams, 0);
  EXPECT_EQ(r.cycles, 150);
  EXPECT_GT(r.ball_seen_fraction, 0.5);
  // it walked toward the ball (a dribbling team: behind it, toward the right goal)
  EXPECT_LT(std::hypot(world->perception(0).torso_pos.x() + 0.8,
                       world->perception(0).torso_pos.y() - 0.3),
            1.0);
}

TEST(Agent, RefusesANumberNotInTheTeamAWorldOfManyRobotsOrNoSide) {
  const auto assets = LoadTeamAssets(Pair(), kData, OneRobot);
  const auto one = SeeingWorld(1);
  const auto two = SeeingWorld(2);
  AgentConfig c;
  c.unum = 7;
  EXPECT_THROW(RunAgent(*one, sim::Team::kLeft, *assets, c), InputError);
  c.unum = 2;
  EXPECT_THROW(RunAgent(*two, sim::Team::kLeft, *assets, c), InputError);
  EXPECT_THROW(RunAgent(*one, sim::Team::kNone, *assets, c), InputError);
  c.head.pan_deg = std::nan("");
  EXPECT_THROW(RunAgent(*one, sim::Team::kLeft, *assets, c), InputError);
}

TEST(ChargeTrial, AtFullSpeedTheWalkerIsTakenOffAtAWalkNot) {
  sim::SceneConfig scene = sim::MakeScene(1, 0);
  scene.robots = {{0, sim::Team::kLeft, 4}, {0, sim::Team::kRight, 3}};
  const WalkParams walk = LoadWalkParams(kData + "/walk/normal.json", 0);
  auto trial = [&](double speed, double gap) {
    const auto world = sim::MakeWorldFactory(scene)();
    world->Reset();
    ChargeTrialConfig c;
    c.forward_mps = speed;
    c.gap_m = gap;
    return RunChargeTrial(*world, walk, walk, c);
  };
  const ChargeTrialResult fast = trial(1.0, 3.0);
  EXPECT_FALSE(fast.fault) << fast.fault_what;
  EXPECT_TRUE(fast.charged);
  EXPECT_GT(fast.speed_mps, 0.4);
  EXPECT_GT(fast.time_s, fast.contact_s);
  EXPECT_NEAR(fast.walker_end.x(), -1.8, 0.3);
  EXPECT_NEAR(fast.walker_end.y(), -10.5, 0.3);  // the ball at (5, 5): the other touch line
  const ChargeTrialResult slow = trial(0.3, 1.2);
  EXPECT_FALSE(slow.charged);
  EXPECT_GT(slow.contact_s, 0);
  EXPECT_LT(slow.speed_mps, 0.4);
}

}  // namespace
}  // namespace ksobi::behavior
