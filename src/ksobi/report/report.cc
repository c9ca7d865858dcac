#include "ksobi/report/report.h"

#include "ksobi/report/approach_report.h"
#include "ksobi/report/games_report.h"
#include "ksobi/report/kickoff_report.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <system_error>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr std::array<const char*, 3> kCurves = {"initial", "accuracy", "air"};

// ---------------------------------------------------------------------------------------------
// files

// the whole file, or nullopt if it does not exist
std::optional<std::string> ReadIfExists(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), 0, "not a regular file");
  return ReadFile(path.string());
}

std::string FileTime(const fs::path& path) {
  std::error_code ec;
  const auto ft = fs::last_write_time(path, ec);
  if (ec) return "";
  const auto sys = std::chrono::file_clock::to_sys(ft);
  const std::time_t t = std::chrono::system_clock::to_time_t(
      std::chrono::time_point_cast<std::chrono::system_clock::duration>(sys));
  std::tm tm{};
  if (!localtime_r(&t, &tm)) return "";
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
  return buf;
}

std::string Now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  if (!localtime_r(&t, &tm)) return "";
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// json

void Flatten(const nlohmann::ordered_json& v, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_object()) {
    if (v.empty() && !prefix.empty()) out.emplace_back(prefix, "{}");
    for (auto it = v.begin(); it != v.end(); ++it) {
      Flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else if (v.is_array()) {
    const bool scalars = std::all_of(v.begin(), v.end(),
                                     [](const auto& e) { return !e.is_object() && !e.is_array(); });
    if (scalars) {
      out.emplace_back(prefix, v.dump());
    } else {
      for (size_t i = 0; i < v.size(); ++i) {
        Flatten(v[i], prefix + "[" + std::to_string(i) + "]", out);
      }
    }
  } else if (v.is_string()) {
    out.emplace_back(prefix, v.get<std::string>());
  } else {
    out.emplace_back(prefix, v.dump());
  }
}

// ---------------------------------------------------------------------------------------------
// html

std::string Esc(std::string_view s) { return XmlEscape(s); }

const char* kDash = "\u2014";

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return kDash;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string PlusMinus(double mean, double sd, int decimals) {
  if (!std::isfinite(mean)) return kDash;
  if (!std::isfinite(sd)) return Fixed(mean, decimals);
  return Fixed(mean, decimals) + " \u00b1 " + Fixed(sd, decimals);
}

std::string RowLabel(const std::string& key) {
  if (key == "teacher") return "Teacher";
  if (key == "seed") return "Seed (observed)";
  if (key == "learned") return "Learned";
  if (key == "accuracy") return "Accuracy";
  if (key == "air") return "Air distance";
  return key;
}

// one colour per kick, the same in every plot and table
std::string RowColor(const std::string& key, const std::vector<std::string>& extra_keys) {
  for (size_t i = 0; i < kRows.size(); ++i) {
    if (key == kRows[i]) return PaletteColor(static_cast<int>(i));
  }
  const auto it = std::find(extra_keys.begin(), extra_keys.end(), key);
  return PaletteColor(static_cast<int>(kRows.size()) + static_cast<int>(it - extra_keys.begin()));
}

std::string CurveTitle(const std::string& name) {
  if (name == "initial") return "Initial kick";
  if (name == "accuracy") return "Accuracy kick";
  if (name == "air") return "Air distance kick";
  return name;
}

std::string Swatch(const std::string& color) {
  return "<span class=\"swatch\" style=\"background:" + Esc(color) + "\"></span>";
}

// a config value under one of the given (flattened) keys, top level first
std::string ConfigLookup(const RunData& run, std::initializer_list<const char*> keys) {
  for (const char* k : keys) {
    for (const auto& [key, value] : run.config) {
      if (key == k && !value.empty()) return value;
    }
  }
  for (const char* k : keys) {
    const std::string suffix = std::string(".") + k;
    for (const auto& [key, value] : run.config) {
      if (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0 && !value.empty()) {
        return value;
      }
    }
  }
  return "";
}

const char* kCss = R"css(
:root { --fg: #1d2330; --muted: #667085; --line: #d9dde3; --head: #f1f3f6; --accent: #1f5fa8; }
* { box-sizing: border-box; }
body { margin: 0; background: #eef0f3; color: var(--fg);
  font: 14px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif; }
main { max-width: 1060px; margin: 24px auto; padding: 28px 36px 40px; background: #fff;
  border: 1px solid var(--line); border-radius: 6px; }
header { border-bottom: 2px solid var(--fg); padding-bottom: 10px; margin-bottom: 8px; }
header .kicker { text-transform: uppercase; letter-spacing: 0.08em; font-size: 11px;
  color: var(--muted); margin: 0; }
h1 { font-size: 24px; margin: 2px 0 6px; }
h2 { font-size: 18px; margin: 34px 0 10px; padding-bottom: 4px; border-bottom: 1px solid var(--line); }
h3 { font-size: 15px; margin: 18px 0 6px; }
.meta { color: var(--muted); font-size: 13px; margin: 0; }
.meta span + span::before { content: "\00b7"; margin: 0 8px; }
nav { font-size: 13px; margin: 10px 0 0; }
nav a { color: var(--accent); text-decoration: none; margin-right: 14px; }
nav a:hover { text-decoration: underline; }
table { border-collapse: collapse; font-size: 13px; margin: 6px 0; }
th, td { border: 1px solid var(--line); padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: var(--head); font-weight: 600; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.na, p.na, span.na { color: var(--muted); font-style: italic; }
td.kick { white-space: nowrap; }
td.kick small { display: block; color: var(--muted); font-size: 12px; }
.tables { display: flex; flex-wrap: wrap; gap: 28px; align-items: flex-start; }
p.caption { font-size: 12px; color: var(--muted); margin: 2px 0 0; max-width: 640px; }
table.ref { font-size: 12px; }
table.ref caption, table.main caption { caption-side: top; text-align: left; font-weight: 600;
  font-size: 13px; padding-bottom: 4px; }
table.config td:first-child { font-family: ui-monospace, SFMono-Regular, Menlo, Consolas, monospace;
  font-size: 12px; white-space: nowrap; }
.swatch { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin-right: 6px; }
figure { margin: 14px 0 22px; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
svg.plot { max-width: 100%; height: auto; border: 1px solid var(--line); border-radius: 4px; }
pre { background: #f6f7f9; border: 1px solid var(--line); border-radius: 4px; padding: 10px 12px;
  overflow: auto; font-size: 12px; line-height: 1.4; }
code { font-family: ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; font-size: 12.5px; }
ul.inputs { padding-left: 18px; font-size: 13px; }
footer { margin-top: 36px; color: var(--muted); font-size: 12px; border-top: 1px solid var(--line);
  padding-top: 8px; }
@media print { body { background: #fff; } main { border: 0; margin: 0; } }
)css";

// a thesis Table 1 row: distance, notes
struct ThesisRow {
  const char* key;
  const char* kick;
  const char* distance;
  const char* notes;
};
constexpr std::array<ThesisRow, 5> kThesis = {{
    {"teacher", "FCPortugal", "about 17", "based on empirical data and verbal confirmation"},
    {"seed", "Observed seed", "about 15", ""},
    {"learned", "Learned kick", "20.0 (\u00b1 0.12)", ""},
    {"accuracy", "Accuracy kick", "18.8 (\u00b1 0.29)",
     "placement 1.3\u00b0 (\u00b1 1.78\u00b0) from the target angle"},
    {"air", "Air distance kick", "19.2 (\u00b1 0.38)", "11.4 m (\u00b1 0.25 m) higher than 0.5 m"},
}};

void RenderTable1(const RunData& run, const std::vector<std::string>& extra, std::string& h) {
  h += "<div class=\"tables\">\n<div>\n<table class=\"main\">\n";
  h += "<caption>This run</caption>\n";
  h +=
      "<tr><th>Kick</th><th class=\"num\">Avg distance (m)</th><th class=\"num\">\u00b1 stderr</th>"
      "<th class=\"num\">95 % CI</th><th class=\"num\">Fall rate</th>"
      "<th class=\"num\">Angle error (deg)</th><th class=\"num\">Air distance (m)</th>"
      "<th class=\"num\">Trials</th></tr>\n";
  std::vector<std::string> keys(kRows.begin(), kRows.end());
  keys.insert(keys.end(), extra.begin(), extra.end());
  for (const std::string& key : keys) {
    const auto it = std::find_if(run.summary.begin(), run.summary.end(),
                                 [&](const KickSummary& k) { return k.key == key; });
    h += "<tr><td class=\"kick\">" + Swatch(RowColor(key, extra)) + Esc(RowLabel(key));
    if (it == run.summary.end()) {
      h += "</td><td class=\"na\" colspan=\"7\">not available</td></tr>\n";
      continue;
    }
    const KickSummary& k = *it;
    if (!k.name.empty() && k.name != key) h += "<small>" + Esc(k.name) + "</small>";
    h += "</td>";
    h += "<td class=\"num\">" + Fixed(k.mean_distance, 2) + "</td>";
    h += "<td class=\"num\">" +
         (std::isfinite(k.stderr_m) ? "\u00b1 " + Fixed(k.stderr_m, 2) : std::string(kDash)) +
         "</td>";
    h += "<td class=\"num\">" +
         (std::isfinite(k.ci_lo) && std::isfinite(k.ci_hi)
              ? "[" + Fixed(k.ci_lo, 2) + ", " + Fixed(k.ci_hi, 2) + "]"
              : std::string(kDash)) +
         "</td>";
    h += "<td class=\"num\">" +
         (std::isfinite(k.fall_rate) ? Fixed(100 * k.fall_rate, 1) + " %" : std::string(kDash)) +
         "</td>";
    h += "<td class=\"num\">" + PlusMinus(k.angle_error_deg, k.angle_error_sd_deg, 2) + "</td>";
    h += "<td class=\"num\">" + PlusMinus(k.air_distance, k.air_distance_sd, 2) + "</td>";
    h += "<td class=\"num\">" + (k.trials >= 0 ? std::to_string(k.trials) : std::string(kDash)) +
         "</td></tr>\n";
  }
  h += "</table>\n<p class=\"caption\">Mean final ball distance over the evaluation trials, its "
       "standard error and 95 % confidence interval; fall rate is the share of trials in which "
       "the robot fell. Angle error (mean \u00b1 sd) is the deviation from the target direction; "
       "air distance (mean \u00b1 sd) is how far the ball travels before descending to 0.5 m.</p>\n"
       "</div>\n";

  h += "<div>\n<table class=\"ref\">\n<caption>Thesis, Table 1 (for reference)</caption>\n";
  h += "<tr><th>Kick</th><th class=\"num\">Avg distance (m)</th><th>Notes</th></tr>\n";
  for (const ThesisRow& r : kThesis) {
    h += "<tr><td>" + Swatch(RowColor(r.key, extra)) + Esc(r.kick) + "</td><td class=\"num\">" +
         Esc(r.distance) + "</td><td>" + Esc(r.notes) + "</td></tr>\n";
  }
  h += "</table>\n</div>\n</div>\n";
}

void RenderCurves(const RunData& run, std::string& h) {
  for (const char* name : kCurves) {
    const auto it = std::find_if(run.curves.begin(), run.curves.end(),
                                 [&](const LearningCurve& c) { return c.name == name; });
    const std::string file = std::string("opt_") + name + "/stats.csv";
    h += "<h3>" + Esc(CurveTitle(name)) + "</h3>\n";
    if (it == run.curves.end()) {
      h += "<p class=\"na\"><code>" + Esc(file) + "</code>: not available</p>\n";
      continue;
    }
    std::vector<double> g, best, mean, so_far;
    double final_best = kNaN;
    int64_t failures = 0, evaluations = 0;
    // stats.csv's wall_s is each generation's own: the run's is their sum
    const double wall = results::TotalWallSeconds(it->rows);
    for (const GenerationStats& r : it->rows) {
      g.push_back(static_cast<double>(r.generation));
      best.push_back(r.best);
      mean.push_back(r.mean);
      so_far.push_back(r.best_so_far);
      if (std::isfinite(r.best_so_far)) final_best = r.best_so_far;
      failures += r.failures;
      evaluations = r.evaluations;
    }
    Plot p(760, 330, CurveTitle(name) + ": CMA-ES learning curve", "generation", "fitness");
    p.Line(g, best, PaletteColor(0), "best of generation");
    p.Line(g, mean, PaletteColor(1), "mean of generation");
    p.Line(g, so_far, PaletteColor(2), "best so far", true);
    h += "<figure>\n" + p.Svg() + "<figcaption>From <code>" + Esc(file) +
         "</code>: " + std::to_string(it->rows.size()) + " generations, " +
         std::to_string(evaluations) + " evaluations, " + std::to_string(failures) +
         " failed episodes; best fitness so far " + Fixed(final_best, 3) +
         (std::isfinite(wall) ? "; wall time " + Fixed(wall, 1) + " s" : "") +
         ".</figcaption>\n</figure>\n";
  }
}

void RenderFlight(const RunData& run, const std::vector<std::string>& extra, std::string& h) {
  Plot p(760, 330, "Ball flight, side view", "distance x (m)", "height z (m)");
  bool any = false;
  for (const KickEval& e : run.evals) {
    if (e.trajectory.empty()) continue;
    std::vector<double> xs, zs;
    for (const auto& q : e.trajectory) {
      xs.push_back(q[0]);
      zs.push_back(q[2]);
    }
    p.Line(xs, zs, RowColor(e.key, extra), RowLabel(e.key));
    any = true;
  }
  if (!any) {
    h += "<p class=\"na\">Ball trajectories: not available (no <code>eval/&lt;row&gt;.json</code> "
         "with a trajectory).</p>\n";
    return;
  }
  p.Include(0, 0);
  p.HLine(0.5, "air distance height (0.5 m)");
  h += "<figure>\n" + p.Svg() +
       "<figcaption>Ball centre every 0.02 s in one representative trial per kick. The air "
       "distance is measured up to where the ball descends through 0.5 m.</figcaption>\n"
       "</figure>\n";
}

void RenderLanding(const RunData& run, const std::vector<std::string>& extra, std::string& h) {
  const bool any = std::any_of(run.evals.begin(), run.evals.end(),
                               [](const KickEval& e) { return !e.trials.empty(); });
  if (!any) {
    h += "<p class=\"na\">Landing points: not available (no <code>eval/&lt;row&gt;.json</code> "
         "with trials).</p>\n";
    return;
  }
  Plot p(760, 420, "Landing points, top view", "x (m)", "y (m)");
  p.Segment(0, 0, 15, 0, "#555555", true);
  p.Label(4, 0, "target direction");
  p.Segment(15, -1.05, 15, 1.05, "#333333");
  p.Include(0, 0);
  bool any_failed = false;
  for (const KickEval& e : run.evals) {
    std::vector<double> ox, oy, fx, fy;
    for (const Trial& t : e.trials) {
      (t.failure.empty() ? ox : fx).push_back(t.x);
      (t.failure.empty() ? oy : fy).push_back(t.y);
    }
    const std::string color = RowColor(e.key, extra);
    p.Scatter(ox, oy, color, RowLabel(e.key));
    // failed trials: crosses in the kick's colour, one shared legend entry below
    p.Scatter(fx, fy, color, "", Marker::kCross);
    any_failed = any_failed || !fx.empty();
  }
  // posts on top of the points
  p.Scatter({15, 15}, {1.05, -1.05}, "#222222", "goal posts", Marker::kSquare);
  if (any_failed) p.Scatter({}, {}, "#555555", "failed trial", Marker::kCross);
  p.EqualAspect();
  h += "<figure>\n" + p.Svg() +
       "<figcaption>Final ball position of every trial (crosses: failed trials). The dashed "
       "line is the target direction from the kick spot to the goal centre (15, 0); squares are "
       "the goal posts at (15, \u00b11.05). Equal scale in x and y.</figcaption>\n</figure>\n";

  // per-kick trial statistics
  h += "<table>\n<tr><th>Kick</th><th class=\"num\">Trials</th><th class=\"num\">Failed</th>"
       "<th>Failure reasons</th><th class=\"num\">Mean final x (m)</th>"
       "<th class=\"num\">Mean angle offset (deg)</th><th class=\"num\">Mean air distance (m)</th>"
       "<th class=\"num\">Mean max height (m)</th></tr>\n";
  for (const KickEval& e : run.evals) {
    std::map<std::string, int> reasons;
    double sx = 0, sa = 0, sair = 0, sh = 0;
    int nx = 0, na = 0, nair = 0, nh = 0, failed = 0;
    auto add = [](double v, double& s, int& n) {
      if (std::isfinite(v)) s += v, ++n;
    };
    for (const Trial& t : e.trials) {
      if (!t.failure.empty()) {
        ++failed;
        ++reasons[t.failure];
        continue;
      }
      add(t.x, sx, nx);
      add(t.angle_offset_deg, sa, na);
      add(t.air_distance, sair, nair);
      add(t.max_height, sh, nh);
    }
    std::string why;
    for (const auto& [r, n] : reasons) {
      if (!why.empty()) why += ", ";
      why += Esc(r) + " \u00d7" + std::to_string(n);
    }
    auto mean = [](double s, int n) { return n ? Fixed(s / n, 2) : std::string(kDash); };
    h += "<tr><td class=\"kick\">" + Swatch(RowColor(e.key, extra)) + Esc(RowLabel(e.key));
    if (!e.name.empty() && e.name != e.key) h += "<small>" + Esc(e.name) + "</small>";
    h += "</td><td class=\"num\">" + std::to_string(e.trials.size()) + "</td><td class=\"num\">" +
         std::to_string(failed) + "</td><td>" + (why.empty() ? kDash : why) +
         "</td><td class=\"num\">" + mean(sx, nx) + "</td><td class=\"num\">" + mean(sa, na) +
         "</td><td class=\"num\">" + mean(sair, nair) + "</td><td class=\"num\">" + mean(sh, nh) +
         "</td></tr>\n";
  }
  h += "</table>\n<p class=\"caption\">Means over the successful trials of each "
       "<code>eval/&lt;row&gt;.json</code>.</p>\n";
}

// the kicks beyond the five rows, for colours and extra table rows: from the summary and the
// eval files in *extra, from the summary alone (only those get Table 1 rows) in *extra_table
void ExtraKeys(const RunData& run, std::vector<std::string>* extra,
               std::vector<std::string>* extra_table) {
  auto note_key = [&](const std::string& key) {
    if (std::find(kRows.begin(), kRows.end(), key) == kRows.end() &&
        std::find(extra->begin(), extra->end(), key) == extra->end()) {
      extra->push_back(key);
    }
  };
  for (const auto& k : run.summary) note_key(k.key);
  *extra_table = *extra;
  for (const auto& e : run.evals) note_key(e.key);
}

// the run's name from its configuration, else the directory's name
std::string ReportTitle(const RunData& run) {
  std::string title = ConfigLookup(run, {"name", "run_name", "title"});
  if (title.empty()) {
    fs::path p(run.dir);
    if (p.filename().empty()) p = p.parent_path();
    title = p.filename().string();
    if (title.empty()) title = run.dir;
  }
  return title;
}

// the run's date from its configuration, else the time summary.json was written
std::string ReportDate(const RunData& run) {
  std::string date = ConfigLookup(run, {"date", "created", "started", "start_time", "timestamp"});
  if (date.empty() && !run.summary_mtime.empty()) date = run.summary_mtime + " (summary.json)";
  return date;
}

// the document's head and the page header with the navigation
void RenderHead(const RunData& run, const std::string& title, const std::string& date,
                std::string& h) {
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<title>ksobi report: " +
       Esc(title) + "</title>\n<style>" + kCss +
       "</style>\n</head>\n"
       "<body>\n<main>\n<header>\n<p class=\"kicker\">ksobi kick learning report</p>\n<h1>" +
       Esc(title) + "</h1>\n<p class=\"meta\"><span>Run directory <code>" + Esc(run.dir) +
       "</code></span>";
  if (!date.empty()) h += "<span>Date " + Esc(date) + "</span>";
  h += "<span>Generated " + Esc(Now());
#ifdef KSOBI_VERSION
  h += " by ksobi " + Esc(KSOBI_VERSION);
#endif
  h += "</span></p>\n<nav><a href=\"#results\">Kick distances</a><a href=\"#curves\">Learning "
       "curves</a><a href=\"#flight\">Ball flight</a><a href=\"#landing\">Landing points</a>"
       "<a href=\"#config\">Configuration</a><a href=\"#reduction\">Parameter reduction</a>"
       "<a href=\"#inputs\">Input files</a></nav>\n</header>\n";
}

// config.json as a key/value table
void RenderConfig(const RunData& run, std::string& h) {
  if (!run.has_config) {
    h += "<p class=\"na\"><code>config.json</code>: not available</p>\n";
  } else if (run.config.empty()) {
    h += "<p class=\"na\"><code>config.json</code> is empty</p>\n";
  } else {
    h += "<table class=\"config\">\n<tr><th>Key</th><th>Value</th></tr>\n";
    for (const auto& [k, v] : run.config) {
      h += "<tr><td>" + Esc(k) + "</td><td>" + Esc(v) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
}

// which inputs were found
void RenderInputs(const RunData& run, std::string& h) {
  auto item = [&](const std::string& file, bool found) {
    h += "<li><code>" + Esc(file) + "</code>: " +
         (found ? std::string("read") : std::string("<span class=\"na\">not available</span>")) +
         "</li>\n";
  };
  item("summary.json", true);
  item("config.json", run.has_config);
  item("reduction.txt", run.reduction.has_value());
  for (const char* name : kCurves) {
    const bool found = std::any_of(run.curves.begin(), run.curves.end(),
                                   [&](const LearningCurve& c) { return c.name == name; });
    item(std::string("opt_") + name + "/stats.csv", found);
  }
  std::vector<std::string> eval_keys(kRows.begin(), kRows.end());
  for (const auto& e : run.evals) {
    if (std::find(eval_keys.begin(), eval_keys.end(), e.key) == eval_keys.end()) {
      eval_keys.push_back(e.key);
    }
  }
  for (const std::string& key : eval_keys) {
    const bool found = std::any_of(run.evals.begin(), run.evals.end(),
                                   [&](const KickEval& e) { return e.key == key; });
    item("eval/" + key + ".json", found);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// parsing

std::vector<std::pair<std::string, std::string>> ParseConfig(const std::string& text,
                                                             const std::string& source) {
  // ordered: the table follows the file
  const auto root = ParseOrderedJson(text, source);
  if (!root.is_object()) throw InputError(source, 0, "expected a JSON object");
  std::vector<std::pair<std::string, std::string>> out;
  Flatten(root, "", out);
  return out;
}

RunData LoadRun(const std::string& run_dir) {
  const fs::path dir(run_dir);
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(run_dir, 0, "run directory not found");
  if (!fs::is_directory(dir, ec)) throw InputError(run_dir, 0, "not a directory");
  RunData run;
  run.dir = run_dir;

  const fs::path summary = dir / "summary.json";
  const auto s = ReadIfExists(summary);
  if (!s) throw InputError(summary.string(), 0, "not found (every run directory has one)");
  run.summary = results::ParseSummary(*s, summary.string());
  run.summary_mtime = FileTime(summary);

  const fs::path config = dir / "config.json";
  if (const auto c = ReadIfExists(config)) {
    run.config = ParseConfig(*c, config.string());
    run.has_config = true;
  }
  run.reduction = ReadIfExists(dir / "reduction.txt");
  run.games_dirs = GamesRunsIn(run_dir);

  for (const char* name : kCurves) {
    const fs::path p = dir / (std::string("opt_") + name) / "stats.csv";
    if (const auto t = ReadIfExists(p))
      run.curves.push_back({name, results::ParseStatsCsv(*t, p.string())});
  }

  // the five rows first, then any other eval/*.json sorted by name
  std::vector<std::string> keys(kRows.begin(), kRows.end());
  std::vector<std::string> others;
  if (fs::is_directory(dir / "eval", ec)) {
    for (const auto& entry : fs::directory_iterator(dir / "eval", ec)) {
      const fs::path& p = entry.path();
      if (p.extension() != ".json") continue;
      const std::string stem = p.stem().string();
      if (std::find(keys.begin(), keys.end(), stem) == keys.end()) others.push_back(stem);
    }
  }
  std::sort(others.begin(), others.end());
  keys.insert(keys.end(), others.begin(), others.end());
  for (const std::string& key : keys) {
    const fs::path p = dir / "eval" / (key + ".json");
    if (const auto t = ReadIfExists(p))
      run.evals.push_back(results::ParseKickEval(*t, p.string(), key));
  }
  return run;
}

// ---------------------------------------------------------------------------------------------
// rendering

std::string RenderHtml(const RunData& run) {
  std::vector<std::string> extra, extra_table;
  ExtraKeys(run, &extra, &extra_table);
  const std::string title = ReportTitle(run);
  const std::string date = ReportDate(run);

  std::string h;
  h.reserve(1 << 16);
  RenderHead(run, title, date, h);

  h += "<section id=\"results\">\n<h2>Kick distances (Table 1)</h2>\n";
  RenderTable1(run, extra_table, h);
  h += "</section>\n";

  h += "<section id=\"curves\">\n<h2>Learning curves (Figure 8)</h2>\n";
  RenderCurves(run, h);
  h += "</section>\n";

  h += "<section id=\"flight\">\n<h2>Ball flight</h2>\n";
  RenderFlight(run, extra, h);
  h += "</section>\n";

  h += "<section id=\"landing\">\n<h2>Landing points</h2>\n";
  RenderLanding(run, extra, h);
  h += "</section>\n";

  h += "<section id=\"config\">\n<h2>Configuration</h2>\n";
  RenderConfig(run, h);
  h += "</section>\n";

  h += "<section id=\"reduction\">\n<h2>Parameter reduction</h2>\n";
  if (run.reduction) {
    h += "<pre>" + Esc(*run.reduction) + "</pre>\n";
  } else {
    h += "<p class=\"na\"><code>reduction.txt</code>: not available</p>\n";
  }
  h += "</section>\n";

  // the two-agent kickoff (ksobi kickoff optimize/evaluate -o RUN_DIR/kickoff), when present
  if (fs::is_directory(fs::path(run.dir) / "kickoff"))
    h += RenderKickoffSection((fs::path(run.dir) / "kickoff").string());

  // the approach experiments (RUN_DIR/approach/*.json: the demo, or ksobi approach --json)
  if (fs::is_directory(fs::path(run.dir) / "approach"))
    h += RenderApproachSection((fs::path(run.dir) / "approach").string());

  // the games of Table 2 (ksobi games --out RUN_DIR/games/NAME, or given), when present
  if (!run.games_dirs.empty()) h += RenderGamesSection(run.games_dirs);

  h += "<section id=\"inputs\">\n<h2>Input files</h2>\n<ul class=\"inputs\">\n";
  RenderInputs(run, h);
  h += "</ul>\n</section>\n";

  h += "<footer>Self-contained report: inline CSS and SVG, no external resources. Thesis "
       "reference values from Table 1, section 5.4.</footer>\n</main>\n</body>\n</html>\n";
  return h;
}

std::string WriteReport(const std::string& run_dir, const std::string& out_path,
                        const std::vector<std::string>& games_dirs) {
  RunData run = LoadRun(run_dir);
  for (const std::string& d : games_dirs)
    if (std::find(run.games_dirs.begin(), run.games_dirs.end(), d) == run.games_dirs.end())
      run.games_dirs.push_back(d);
  const std::string html = RenderHtml(run);
  const std::string out =
      out_path.empty() ? (fs::path(run_dir) / "report.html").string() : out_path;
  WriteFileAtomic(out, html);
  return out;
}

}  // namespace ksobi::report
