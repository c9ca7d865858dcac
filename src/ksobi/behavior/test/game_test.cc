#include "ksobi/behavior/team/game.h"

#include <gtest/gtest.h>

#include <cmath>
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
