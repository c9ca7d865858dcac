#include "ksobi/report/kickoff_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/report/report.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {
namespace {

std::string Fixed(const nlohmann::json& v, const char* fmt) {
  if (!v.is_number()) return "&ndash;";
  return FormatNumber(fmt, v.get<double>());
}

std::string Row(const nlohmann::json& e) {
  std::string s = "<tr><td>" + XmlEscape(e.value("formation", std::string("?"))) + "</td>";
  s += "<td>" + std::to_string(e.value("trials", 0)) + "</td>";
  s += "<td>" + Fixed(e.value("goal_rate", nlohmann::json()), "%.1f") + "</td>";
  s += "<td>" + Fixed(e.value("mean_time_to_goal_s", nlohmann::json()), "%.2f") + "</td>";
  s += "<td>" + Fixed(e.value("mean_time_touch_to_goal_s", nlohmann::json()), "%.2f") + "</td>";
  s += "<td>" + Fixed(e.value("mean_ball_x", nlohmann::json()), "%.2f") + "</td>";
  s += "<td>" + std::to_string(e.value("failures", 0)) + "</td></tr>\n";
  return s;
}

}  // namespace

std::string RenderKickoffSection(const std::string& dir) {
  namespace fs = std::filesystem;
  std::string html = "<section id=\"kickoff\">\n<h2>Two-agent kickoff</h2>\n";
  bool any = false;
  const std::string stats = dir + "/stats.csv";
  if (fs::exists(stats)) {
    any = true;
    const std::vector<GenerationStats> rows = results::ParseStatsCsv(ReadFile(stats), stats);
    std::vector<double> g, best, mean, so_far;
    for (const auto& r : rows) {
      g.push_back(static_cast<double>(r.generation));
      best.push_back(r.best);
      mean.push_back(r.mean);
      so_far.push_back(r.best_so_far);
    }
    Plot p(640, 320, "Kickoff learning curve (CMA-ES)", "generation", "kickoff fitness");
    p.Line(g, so_far, PaletteColor(0), "best so far");
    p.Line(g, best, PaletteColor(1), "generation best", true);
    p.Line(g, mean, PaletteColor(2), "generation mean", true);
    html += p.Svg() + "\n";
  }
  const std::string eval = dir + "/kickoff_eval.json";
  if (fs::exists(eval)) {
    any = true;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(ReadFile(eval));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(eval, 0, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) throw InputError(eval, 0, "must be a JSON object");
    // goal rates in percent for the table
    auto pct = [](nlohmann::json e) {
      if (e.contains("goal_rate") && e["goal_rate"].is_number())
        e["goal_rate"] = 100 * e["goal_rate"].get<double>();
      return e;
    };
    html +=
        "<p>Percentage of kickoffs that score (the thesis's Table 3 analogue); times in "
        "seconds.</p>\n";
    html +=
        "<table><tr><th>opponents</th><th>trials</th><th>goals %</th><th>kick-off to goal</th>"
        "<th>first touch to goal</th><th>mean ball x (m)</th><th>failures</th></tr>\n";
    html += Row(pct(j));
    if (j.contains("formations") && j["formations"].is_array()) {
      for (const auto& e : j["formations"]) html += Row(pct(e));
    }
    html += "</table>\n";
    if (j.contains("ball_x") && j["ball_x"].is_array() && !j["ball_x"].empty()) {
      std::vector<double> idx, xs;
      for (size_t i = 0; i < j["ball_x"].size(); ++i) {
        idx.push_back(static_cast<double>(i));
        xs.push_back(j["ball_x"][i].is_number() ? j["ball_x"][i].get<double>() : kNaN);
      }
      Plot p(640, 260, "Final ball x per successful trial (no opponents)", "trial", "ball x (m)");
      p.Scatter(idx, xs, PaletteColor(0), "");
      p.HLine(15.0, "goal line");
      html += p.Svg() + "\n";
    }
  }
  if (!any) html += "<p>No kickoff results in " + XmlEscape(dir) + ".</p>\n";
  html += "</section>\n";
  return html;
}

}  // namespace ksobi::report
