#include "ksobi/behavior/team/game.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "ksobi/common/error.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

const std::string kData = KSOBI_DATA_DIR;

std::unique_ptr<sim::Simulator> OneRobot(int type) {
  return sim::MakeWorldFactory(sim::MakeScene(1, type))();
}

// a small team: a goalkeeper and field players of type 0 at the given spots
TeamConfig Small(const std::string& name, bool kickoff, bool long_kicks, int field_players) {
  TeamConfig t;
  t.name = name;
  t.kickoff_set_play = kickoff;
  t.long_kicks = long_kicks;
  t.players.push_back({1, 0, "goalkeeper", -14.5, 0});
  const double spots[][2] = {{-1.5, 0}, {-3, 2}, {-6, -2}};
  for (int i = 0; i < field_players; ++i)
    t.players.push_back({i + 2, 0, "field", spots[i][0], spots[i][1]});
  return t;
}

GameResult Play(const TeamAssets& l, const TeamAssets& r, uint64_t seed, double half,
                std::string* log = nullptr) {
  const auto world = sim::MakeWorldFactory(GameScene(l.config, r.config), {}, seed)();
  GameConfig c;
  c.half_time_s = half;
  c.seed = seed;
  return RunGame(*world, l, r, c, log);
}

TEST(Game, AShortGameRunsToTheEndAndRepeatsForTheSameSeed) {
  const auto ksobi = LoadTeamAssets(Small("ks", true, true, 2), kData, OneRobot);
  const auto base = LoadTeamAssets(Small("base", false, false, 2), kData, OneRobot);
  EXPECT_EQ(ksobi->kicker_unum + ksobi->toucher_unum, 2 + 3);  // the two field players
  std::string log;
  const GameResult a = Play(*ksobi, *base, 7, 4.0, &log);
  EXPECT_FALSE(a.fault) << a.fault_what;
  EXPECT_NEAR(a.game_time_s, 8.0, 1e-6);  // both halves
  EXPECT_EQ(a.kickoffs_left + a.kickoffs_right, 2 + static_cast<int>(a.goals.size()));
  EXPECT_EQ(a.score_left + a.score_right, static_cast<int>(a.goals.size()));
  EXPECT_GE(a.possession_left, 0.0);
  EXPECT_LE(a.possession_left, 1.0);
  // the log: the monitor stream, a full state first, one message per line
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.rfind("((FieldLength", 0), 0u);
  EXPECT_NE(log.find("(team_left ks)"), std::string::npos);
  const GameResult b = Play(*ksobi, *base, 7, 4.0);
  nlohmann::json ja = GameResultToJson(a), jb = GameResultToJson(b);
  for (auto* j : {&ja, &jb}) {
    j->erase("wall_s");
    j->erase("real_time_factor");
  }
  EXPECT_EQ(ja, jb);
  // the result reads back
  EXPECT_EQ(GameResultToJson(GameResultFromJson(GameResultToJson(a))), GameResultToJson(a));
}

TEST(Game, TheKickOffSetPlayRunsAtTheTeamsOwnKickOff) {
  // the set-play team kicks off in one of the halves: its pair runs there
  const auto ksobi = LoadTeamAssets(Small("ks", true, false, 2), kData, OneRobot);
  const auto base = LoadTeamAssets(Small("base", false, false, 1), kData, OneRobot);
  const GameResult r = Play(*ksobi, *base, 3, 5.0);
  EXPECT_FALSE(r.fault) << r.fault_what;
  EXPECT_GE(r.kickoffs_left, 1);
  EXPECT_EQ(r.left.set_plays, r.kickoffs_left);  // one per own kick-off
  EXPECT_EQ(r.right.set_plays, 0);
}

// the ball player of a long-kicking team: an approach and kick when no opponent is near the
// ball, a dribble while one is within dribble_pressure_m (it would reach the ball first)
TEST(Team, TheBallPlayerDribblesWhileAnOpponentIsNearTheBall) {
  const auto ks = LoadTeamAssets(Small("ks", false, true, 1), kData, OneRobot);
  const auto base = LoadTeamAssets(Small("base", false, false, 1), kData, OneRobot);
  ASSERT_DOUBLE_EQ(ks->config.dribble_pressure_m, 1.2);
  auto mode_with_ball_at = [&](const Vec3& ball) {
    const auto world = sim::MakeWorldFactory(GameScene(ks->config, base->config), {}, 3)();
    world->Reset();
    TeamPlay left(*world, sim::Team::kLeft, {0, 1}, *ks),
        right(*world, sim::Team::kRight, {2, 3}, *base);
    left.Beam(false);
    right.Beam(false);  // the opponent's field player stands at (1.5, 0)
    world->SetPlayMode(sim::PlayMode::kPlayOn);
    world->PlaceBall(ball);
    for (int i = 0; i < 60; ++i) {  // the beamed players land (50 cycles), then play
      left.Command();
      world->Step();
      left.Observe();
      world->PlaceBall(ball);  // the ball stays put: only the choice is tested
    }
    EXPECT_EQ(left.ball_player(), 1);
    return left.mode(1);
  };
  EXPECT_EQ(mode_with_ball_at(Vec3(0.9, 0, sim::kBallRadius)), TeamPlay::Mode::kDribble);
  EXPECT_EQ(mode_with_ball_at(Vec3(-1, 3, sim::kBallRadius)), TeamPlay::Mode::kApproach);
}

// a team that controls one of its players (a league agent's) and knows the field from its
// view: an opponent the view puts next to the ball (no robot is there) makes it dribble
TEST(Team, APlayerControlledAloneDecidesFromTheTeamsView) {
  const auto ks = LoadTeamAssets(Small("ks", false, true, 1), kData, OneRobot);
  const auto base = LoadTeamAssets(Small("base", false, false, 1), kData, OneRobot);
  const Vec2 ball(-1, 3);
  auto mode_with_opponent_at = [&](std::optional<Vec2> opponent) {
    const auto world = sim::MakeWorldFactory(GameScene(ks->config, base->config), {}, 3)();
    world->Reset();
    TeamPlay left(*world, sim::Team::kLeft, {-1, 1}, *ks);  // the goalkeeper is not ours
    left.SetViewSource([&] {
      FieldView v = left.GroundTruthView();
      EXPECT_FALSE(v.own[0].has_value());
      EXPECT_TRUE(v.own[1].has_value());
      EXPECT_EQ(v.opponents.size(), 3u);  // every robot it does not control
      v.opponents.clear();
      if (opponent) v.opponents.push_back(*opponent);
      return v;
    });
    left.Beam(false);
    world->SetPlayMode(sim::PlayMode::kPlayOn);
    for (int i = 0; i < 60; ++i) {
      world->PlaceBall(Vec3(ball.x(), ball.y(), sim::kBallRadius));
      left.Command();
      world->Step();
      left.Observe();
    }
    EXPECT_EQ(left.ball_player(), 1);
    return left.mode(1);
  };
  EXPECT_EQ(mode_with_opponent_at(Vec2(-1.5, 3.2)), TeamPlay::Mode::kDribble);
  EXPECT_EQ(mode_with_opponent_at(std::nullopt), TeamPlay::Mode::kApproach);
}

TEST(Game, BadConfigurationsAreRefused) {
  GameConfig c;
  c.half_time_s = 0;
  EXPECT_NE(c.Validate(), "");
  c.half_time_s = std::nan("");
  EXPECT_NE(c.Validate(), "");
  c = GameConfig{};
  c.log_interval = 0;
  EXPECT_NE(c.Validate(), "");
  EXPECT_EQ(GameConfig{}.Validate(), "");
  EXPECT_THROW(GameResultFromJson(nlohmann::json{{"score_left", 1}}), InputError);
}

TEST(Game, TheGamesWorldHasTheCrowdsPhysics) {
  const sim::SceneConfig s = GameScene(Small("l", false, false, 1), Small("r", false, false, 1));
  EXPECT_EQ(s.physics.solver_iterations, kGameSolverIterations);
  EXPECT_EQ(s.physics.motor_constraint_solimp, 0.999);
  EXPECT_EQ(sim::PhysicsConfig{}.motor_constraint_solimp, 0.9999);  // the calibrated default
  EXPECT_EQ(s.Validate(), "");
}

}  // namespace
}  // namespace ksobi::behavior
