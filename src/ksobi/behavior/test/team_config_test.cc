#include "ksobi/behavior/team/team_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ksobi/common/error.h"

namespace ksobi::behavior {
namespace {

std::string Teams(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/teams/" + f; }

TEST(TeamConfig, TheShippedTeamsLoad) {
  for (const char* f : {"ksobi.json", "ksobi_no_kickoff.json", "baseline.json"}) {
    const TeamConfig t = LoadTeamConfig(Teams(f));
    EXPECT_EQ(t.players.size(), 11u) << f;
    EXPECT_EQ(t.players[0].role, "goalkeeper") << f;
  }
  EXPECT_TRUE(LoadTeamConfig(Teams("ksobi.json")).kickoff_set_play);
  EXPECT_FALSE(LoadTeamConfig(Teams("ksobi_no_kickoff.json")).kickoff_set_play);
  const TeamConfig b = LoadTeamConfig(Teams("baseline.json"));
  EXPECT_FALSE(b.long_kicks);
  EXPECT_FALSE(b.kickoff_set_play);
}

// a team file with `edit` applied to the shipped one, read back: the error's text ("" if none)
std::string ErrorOf(const std::string& from, const std::string& to) {
  std::ifstream in(Teams("ksobi.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path =
      (std::filesystem::temp_directory_path() / "ksobi_team_test.json").string();
  std::filesystem::remove(path);
  std::ofstream(path) << text;
  try {
    LoadTeamConfig(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

TEST(TeamConfig, BadFilesAreRefusedNamingTheField) {
  EXPECT_EQ(ErrorOf("\"name\": \"ksobi\"", "\"name\": \"ksobi\""), "");
  EXPECT_NE(ErrorOf("\"name\": \"ksobi\"", "\"name\": \"k s\"").find("name"), std::string::npos);
  // an unknown key inside a player is named with its index
  EXPECT_NE(ErrorOf("\"unum\": 4,", "\"unum\": 4, \"speed\": 2,").find("players[3].speed"),
            std::string::npos);
  EXPECT_NE(ErrorOf("\"unum\": 4,", "\"unum\": 3,").find("unum: 3 twice"), std::string::npos);
  EXPECT_NE(ErrorOf("\"unum\": 4,", "\"unum\": 12,").find("players[3].unum"), std::string::npos);
  EXPECT_NE(ErrorOf("\"unum\": 4,", "\"unum\": \"4\",").find("players[3].unum"), std::string::npos);
  EXPECT_NE(ErrorOf("\"role\": \"field\"", "\"role\": \"goalkeeper\"").find("one goalkeeper"),
            std::string::npos);
  EXPECT_NE(ErrorOf("\"home_x\": -11", "\"home_x\": -16").find("players[1].home_x"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("\"formation_follow\": 0.6", "\"formation_follow\": 2").find("formation_follow"),
      std::string::npos);
  EXPECT_NE(ErrorOf("\"dribble_pressure_m\": 1.2", "\"dribble_pressure_m\": -1")
                .find("dribble_pressure_m"),
            std::string::npos);
}

TEST(TeamConfig, TheLeaguesCompositionLimits) {
  TeamConfig t = LoadTeamConfig(Teams("ksobi.json"));
  ASSERT_EQ(t.Validate(), "");
  TeamConfig eight = t;  // 8 of type 0
  for (int i = 0; i < 8; ++i) eight.players[i].type = 0;
  EXPECT_NE(eight.Validate().find("at most 7 of one type"), std::string::npos);
  TeamConfig two = t;  // 6 + 4 of two types, one of a third: 10 of two types
  for (int i = 0; i < 11; ++i) two.players[i].type = i < 6 ? 0 : (i < 10 ? 1 : 2);
  EXPECT_NE(two.Validate().find("at most 9 of any two types"), std::string::npos);
  TeamConfig kinds = t;  // 5 + 4 + 2 of three types: allowed
  for (int i = 0; i < 11; ++i) kinds.players[i].type = i < 5 ? 0 : (i < 9 ? 1 : 2);
  EXPECT_EQ(kinds.Validate(), "");
  TeamConfig small = t;  // a smaller team need not mix types
  small.players.resize(3);
  for (auto& p : small.players) p.type = 0;
  EXPECT_EQ(small.Validate(), "");
}

}  // namespace
}  // namespace ksobi::behavior
