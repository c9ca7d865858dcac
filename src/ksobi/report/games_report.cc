#include "ksobi/report/games_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "ksobi/learn/games_run.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {
namespace {

namespace fs = std::filesystem;

// "ksobi" for "data/teams/ksobi.json"
std::string TeamName(const nlohmann::json& config, const char* key) {
  const std::string path = config.value(key, std::string("?"));
  return fs::path(path).stem().string();
}

struct Row {
  std::string dir, left, right;
  double half_time_s = 0;
  int planned = 0;
  learn::GamesSummary s;
};

}  // namespace

std::vector<std::string> GamesRunsIn(const std::string& run_dir) {
  std::vector<std::string> out;
  const fs::path g = fs::path(run_dir) / "games";
  if (!fs::is_directory(g)) return out;
  for (const auto& e : fs::directory_iterator(g))
    if (e.is_directory() && fs::exists(e.path() / "config.json")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string RenderGamesSection(const std::vector<std::string>& dirs) {
  std::string h = "<section id=\"games\">\n<h2>Games (Table 2)</h2>\n";
  if (dirs.empty()) {
    h += "<p class=\"na\">no games run given (<code>ksobi games --out DIR</code>, then "
         "<code>ksobi report RUN --games DIR</code>)</p>\n</section>\n";
    return h;
  }
  std::vector<Row> rows;
  for (const std::string& d : dirs) {
    const learn::GamesRun run = learn::LoadGamesRun(d);
    Row r;
    r.dir = d;
    r.left = TeamName(run.config, "left");
    r.right = TeamName(run.config, "right");
    r.half_time_s = run.config.value("half_time_s", 0.0);
    r.planned = run.config.value("games", 0);
    r.s = learn::Summarize(run.games);
    rows.push_back(std::move(r));
  }
  h += "<p>Each row: the left team against the right, every game seeded from the run's seed "
       "(<code>ksobi games</code>). Goal difference: left minus right, mean &plusmn; standard "
       "error. The thesis (1000 games of 2 &times; 300 s each): with the kick-off +1.017 "
       "&plusmn; 0.029 (775-6-219) against FC Portugal 2013, +0.335 without it; +0.385 with "
       "against without.</p>\n";
  h += "<table>\n<tr><th>left</th><th>right</th><th>half (s)</th><th>games</th><th>W-L-T</th>"
       "<th>goal difference</th><th>goals for</th><th>goals against</th><th>possession</th>"
       "<th>falls per game (left, right)</th><th>faults</th></tr>\n";
  for (const Row& r : rows) {
    const learn::GamesSummary& s = r.s;
    h += "<tr><td>" + XmlEscape(r.left) + "</td><td>" + XmlEscape(r.right) + "</td><td>" +
         FormatNumber("%.0f", r.half_time_s) + "</td><td>" + std::to_string(s.games) +
         (s.games < r.planned ? " of " + std::to_string(r.planned) : "") + "</td><td>" +
         std::to_string(s.wins) + "-" + std::to_string(s.losses) + "-" + std::to_string(s.ties) +
         "</td><td>" + FormatNumber("%+.3f", s.mean_goal_difference) + " &plusmn; " +
         FormatNumber("%.3f", s.stderr_goal_difference) + "</td><td>" +
         FormatNumber("%.2f", s.goals_left) + "</td><td>" + FormatNumber("%.2f", s.goals_right) +
         "</td><td>" + FormatNumber("%.0f %%", 100 * s.possession_left) + "</td><td>" +
         FormatNumber("%.1f", s.falls_left) + ", " + FormatNumber("%.1f", s.falls_right) +
         "</td><td>" + std::to_string(s.faults) + "</td></tr>\n";
  }
  h += "</table>\n";
  // the differences between rows against the same opponent at the same half time
  std::string diffs;
  for (size_t a = 0; a < rows.size(); ++a)
    for (size_t b = a + 1; b < rows.size(); ++b) {
      const Row &x = rows[a], &y = rows[b];
      if (x.right != y.right || x.half_time_s != y.half_time_s || x.left == y.left) continue;
      if (x.s.games < 2 || y.s.games < 2) continue;
      const double d = x.s.mean_goal_difference - y.s.mean_goal_difference;
      const double se = std::hypot(x.s.stderr_goal_difference, y.s.stderr_goal_difference);
      diffs += "<li>" + XmlEscape(x.left) + " minus " + XmlEscape(y.left) + " against " +
               XmlEscape(x.right) + ": " + FormatNumber("%+.3f", d) + " &plusmn; " +
               FormatNumber("%.3f", se) + " goals per game (" +
               FormatNumber("%.1f", se > 0 ? d / se : 0.0) +
               " standard errors; the goal of issue 21: at least +0.5)</li>\n";
    }
  if (!diffs.empty()) h += "<ul>\n" + diffs + "</ul>\n";

  // pictures: the running mean goal difference, and the histogram of goal differences
  Plot run(640, 320, "Mean goal difference as the games come in", "games",
           "mean goal difference (left - right)");
  Plot hist(640, 320, "Goal differences", "goal difference (left - right)", "share of games");
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::vector<behavior::GameResult>& g = rows[i].s.per_game;
    if (g.empty()) continue;
    const std::string label = rows[i].left + " vs " + rows[i].right;
    std::vector<double> n, mean;
    std::map<int, int> count;
    double sum = 0;
    for (size_t k = 0; k < g.size(); ++k) {
      const int d = g[k].score_left - g[k].score_right;
      sum += d;
      ++count[d];
      n.push_back(static_cast<double>(k + 1));
      mean.push_back(sum / static_cast<double>(k + 1));
    }
    run.Line(n, mean, PaletteColor(static_cast<int>(i)), label);
    std::vector<double> xs, share;
    for (int d = count.begin()->first; d <= count.rbegin()->first; ++d) {
      xs.push_back(d);
      share.push_back(count.count(d) ? static_cast<double>(count[d]) / g.size() : 0.0);
    }
    hist.Line(xs, share, PaletteColor(static_cast<int>(i)), label);
    hist.Scatter(xs, share, PaletteColor(static_cast<int>(i)), "");
  }
  run.HLine(0, "0");
  h += run.Svg() + "\n" + hist.Svg() + "\n";
  h += "<p>Runs: ";
  for (size_t i = 0; i < rows.size(); ++i)
    h += (i ? ", " : "") + std::string("<code>") + XmlEscape(rows[i].dir) + "</code>";
  h += "</p>\n</section>\n";
  return h;
}

}  // namespace ksobi::report
