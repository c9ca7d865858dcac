#include "ksobi/report/games_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ksobi/behavior/team/game.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/games_run.h"
#include "ksobi/report/report.h"

namespace ksobi::report {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("ksobi_games_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// a games run directory as `ksobi games --out` leaves it, with the given scores (left, right)
void WriteRun(const fs::path& dir, const std::string& left, int planned,
              const std::vector<std::pair<int, int>>& scores, const std::string& tail = "") {
  fs::create_directories(dir);
  std::ofstream(dir / "config.json") << nlohmann::json{
      {"kind", "games"},
      {"record", 2},
      {"left", "data/teams/" + left + ".json"},
      {"right", "data/teams/baseline.json"},
      {"games", planned},
      {"seed", 1},
      {"half_time_s", 30.0}}.dump();
  std::ofstream out(dir / "games.jsonl");
  for (size_t i = 0; i < scores.size(); ++i) {
    behavior::GameResult r;
    r.score_left = scores[i].first;
    r.score_right = scores[i].second;
    nlohmann::json j = behavior::GameResultToJson(r);
    j["game"] = static_cast<int>(i);
    out << j.dump() << "\n";
  }
  out << tail;
}

TEST(GamesReport, RowsDifferencesAndPicturesOfTheRuns) {
  const fs::path d = Fresh("rows");
  // with: +1, +2, 0, -1 (mean +0.5); without: 0, 0, -1, +1 (mean 0); a torn line at its end
  WriteRun(d / "games" / "a_kickoff", "ksobi", 4, {{1, 0}, {2, 0}, {0, 0}, {0, 1}});
  WriteRun(d / "games" / "b_no_kickoff", "ksobi_no_kickoff", 10, {{0, 0}, {1, 1}, {0, 1}, {1, 0}},
           "{\"score_le");
  const std::vector<std::string> dirs = GamesRunsIn(d.string());
  ASSERT_EQ(dirs.size(), 2u);
  EXPECT_NE(dirs[0].find("a_kickoff"), std::string::npos);
  const learn::GamesRun torn = learn::LoadGamesRun(dirs[1]);
  EXPECT_EQ(torn.games.size(), 4u);  // the torn line skipped, the file left alone
  const std::string h = RenderGamesSection(dirs);
  EXPECT_NE(h.find("<td>2-1-1</td><td>+0.500 &plusmn; 0.645</td>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td>4 of 10</td><td>1-1-2</td><td>+0.000"), std::string::npos) << h;
  // with minus without against the same opponent: +0.5 +/- hypot(0.645, 0.408)
  EXPECT_NE(h.find("ksobi minus ksobi_no_kickoff against baseline: +0.500 &plusmn; 0.764"),
            std::string::npos)
      << h;
  EXPECT_EQ(h.find("NaN"), std::string::npos);
  EXPECT_NE(h.find("Mean goal difference as the games come in"), std::string::npos);
  EXPECT_NE(h.find("<svg"), std::string::npos);
  // the whole report picks RUN_DIR/games/* up
  std::ofstream(d / "summary.json") << "{}";
  const std::string page = ReadFile(WriteReport(d.string()));
  EXPECT_NE(page.find("<section id=\"games\">"), std::string::npos);
  fs::remove_all(d);
}

TEST(GamesReport, ABadRunIsNamed) {
  const fs::path d = Fresh("bad");
  WriteRun(d / "r", "ksobi", 3, {{1, 0}}, "{\"game\": 1, \"score_left\": 1}\n{\"game\": 2}\n");
  try {
    RenderGamesSection({(d / "r").string()});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("games.jsonl:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RenderGamesSection({(d / "missing").string()}), InputError);
  // a report without games has no games section
  std::ofstream(d / "summary.json") << "{}";
  EXPECT_EQ(RenderHtml(LoadRun(d.string())).find("<section id=\"games\">"), std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace ksobi::report
