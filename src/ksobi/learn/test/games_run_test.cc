// many games: the same per-game results on one thread and on two, a run directory that
// resumes (only the missing games are played) and drops a torn last line
#include "ksobi/learn/games_run.h"
#include "ksobi/learn/server_game.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/test/temp_dir.h"

namespace ksobi::learn {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// two small teams of type 0 (a goalkeeper and one or two field players) as files in `dir`
GamesConfig Small(const std::string& dir) {
  fs::create_directories(dir);
  const std::string team = R"({"name": "NAME", "kickoff_set_play": false, "long_kicks": false,
    "players": [{"unum": 1, "type": 0, "role": "goalkeeper", "home_x": -14.5, "home_y": 0},
                {"unum": 2, "type": 0, "role": "field", "home_x": -1.5, "home_y": 0}]})";
  for (const char* n : {"a", "b"}) {
    std::string t = team;
    t.replace(t.find("NAME"), 4, n);
    std::ofstream(dir + "/" + n + ".json") << t;
  }
  GamesConfig c;
  c.left = dir + "/a.json";
  c.right = dir + "/b.json";
  c.games = 3;
  c.seed = 5;
  c.game.half_time_s = 2;
  c.data_dir = KSOBI_DATA_DIR;
  return c;
}

nlohmann::json WithoutTimes(const behavior::GameResult& r) {
  nlohmann::json j = behavior::GameResultToJson(r);
  j.erase("wall_s");
  j.erase("real_time_factor");
  return j;
}

TEST(Games, TwoThreadsPlayTheSameGamesAsOne) {
  TempDir teams;
  GamesConfig c = Small(teams.path);
  c.threads = 1;
  const GamesSummary one = RunGames(c, {});
  c.threads = 2;
  const GamesSummary two = RunGames(c, {});
  ASSERT_EQ(one.games, 3);
  ASSERT_EQ(two.games, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(WithoutTimes(one.per_game[i]), WithoutTimes(two.per_game[i])) << i;
    EXPECT_FALSE(one.per_game[i].fault) << one.per_game[i].fault_what;
  }
  // and game i alone is game i of the batch
  EXPECT_EQ(WithoutTimes(PlayGame(c, 1)), WithoutTimes(one.per_game[1]));
  EXPECT_EQ(one.wins + one.losses + one.ties, 3);
  const nlohmann::json j = GamesSummaryToJson(one);
  for (const char* k :
       {"games", "wins", "losses", "ties", "mean_goal_difference", "stderr", "per_game"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Games, ARunDirectoryResumesWithTheMissingGamesOnly) {
  TempDir teams, run;
  GamesConfig c = Small(teams.path);
  c.out = run.path;
  c.games = 1;
  const GamesSummary first = RunGames(c, {});
  ASSERT_EQ(first.games, 1);
  // a torn line after the finished game (an interrupted write) is dropped
  { std::ofstream(run.path + "/games.jsonl", std::ios::app) << "{\"game\": 1, \"sco"; }
  c.games = 2;
  std::vector<std::string> news;
  RunControl rc;
  rc.log = [&news](const std::string& l) { news.push_back(l); };
  const GamesSummary second = RunGames(c, rc);
  ASSERT_EQ(second.games, 2);
  EXPECT_EQ(WithoutTimes(second.per_game[0]), WithoutTimes(first.per_game[0]));
  // the record counts the games the run plays now, and the reader of the report sees both
  EXPECT_EQ(LoadGamesRun(run.path).config.at("games"), 2);
  EXPECT_EQ(LoadGamesRun(run.path).games.size(), 2u);
  bool warned = false;
  for (const std::string& l : news) warned |= l.find("torn last line") != std::string::npos;
  EXPECT_TRUE(warned);
  // two whole lines now
  const std::string lines = ReadFile(run.path + "/games.jsonl");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 2);
  // another run's settings in the same directory are refused
  c.game.half_time_s = 3;
  EXPECT_THROW(RunGames(c, {}), InputError);
}

TEST(ServerGame, BadConfigurationsAreRefusedBeforeAnyAgentStarts) {
  ServerGameConfig c;
  c.left = std::string(KSOBI_DATA_DIR) + "/teams/ksobi.json";
  c.right = std::string(KSOBI_DATA_DIR) + "/teams/baseline.json";
  c.agent_program = "/nonexistent/ksobi";
  c.out_dir = ::testing::TempDir();
  EXPECT_EQ(c.Validate(), "");
  ServerGameConfig bad = c;
  bad.game_time_s = 2 * c.half_time_s + 1;
  EXPECT_NE(bad.Validate().find("game_time_s"), std::string::npos);
  EXPECT_THROW(RunServerGame(bad), InputError);
  bad = c;
  bad.players = 12;
  EXPECT_NE(bad.Validate().find("players"), std::string::npos);
  bad = c;
  bad.out_dir = "/nonexistent/dir";
  EXPECT_NE(bad.Validate().find("/nonexistent/dir"), std::string::npos);
  bad = c;
  bad.right = c.out_dir + "/no_team.json";
  EXPECT_THROW(RunServerGame(bad), InputError);  // the team file, before any agent
}

TEST(ServerGame, NoServerIsTheResultsFaultWithNoAgentStarted) {
  ServerGameConfig c;
  c.left = std::string(KSOBI_DATA_DIR) + "/teams/ksobi.json";
  c.right = std::string(KSOBI_DATA_DIR) + "/teams/baseline.json";
  c.agent_program = "/nonexistent/ksobi";
  c.out_dir = ::testing::TempDir();
  c.address.monitor_port = 1;  // nothing listens there
  const ServerGameResult r = RunServerGame(c);
  EXPECT_TRUE(r.fault);
  EXPECT_NE(r.fault_what.find("monitor port 1"), std::string::npos) << r.fault_what;
  EXPECT_EQ(r.agents, 0);
  const nlohmann::json j = ServerGameResultToJson(r);
  EXPECT_EQ(j.at("agents"), 0);
  EXPECT_TRUE(j.at("fault").get<bool>());
}

}  // namespace
}  // namespace ksobi::learn
