#include "ksobi/report/approach_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {
namespace {

namespace fs = std::filesystem;

std::string Num(const nlohmann::json& v, const char* fmt, double scale = 1) {
  if (!v.is_number()) return "&ndash;";
  return FormatNumber(fmt, scale * v.get<double>());
}

// the heatmap of one experiment's trials over their start positions
std::string Map(const nlohmann::json& e, const std::string& source) {
  const auto trials = e.find("per_trial");
  if (trials == e.end() || !trials->is_array() || trials->empty()) return "";
  Heatmap h;
  std::vector<double> xs, ys;
  std::vector<bool> ok;
  const bool box = e.value("experiment", std::string()) == "box";
  for (const auto& t : *trials) {
    if (!t.is_object()) throw InputError(source, 0, "per_trial: expected objects");
    ok.push_back(t.value("success", false));
    if (box) {
      xs.push_back(JsonNumberAt(t, "start_right_m", source, "per_trial"));
      ys.push_back(JsonNumberAt(t, "start_forward_m", source, "per_trial"));
    } else {
      // the start relative to the ball, in the frame of the kick toward the goal centre
      const std::vector<double> s = JsonNumbers(t.at("start"), 3, source, "per_trial.start");
      const std::vector<double> b = JsonNumbers(t.at("ball"), 2, source, "per_trial.ball");
      const double dir = std::atan2(0 - b[1], 15 - b[0]);
      const double dx = s[0] - b[0], dy = s[1] - b[1];
      xs.push_back(dx * std::sin(dir) - dy * std::cos(dir));  // right of the kick direction
      ys.push_back(dx * std::cos(dir) + dy * std::sin(dir));  // along it (behind < 0)
    }
  }
  if (box) {
    const double half = std::max(0.005, 0.5 * e.value("box_m", 0.1));
    h = Heatmap{"success over the start offsets (" + std::to_string(ok.size()) + " trials)",
                "start: m right of the kick direction",
                "m along it (toward the ball)",
                -half,
                half,
                -half,
                half,
                5,
                5,
                {},
                {}};
  } else {
    h = Heatmap{
        "success over the start relative to the ball (" + std::to_string(ok.size()) + " trials)",
        "m right of the kick direction",
        "m along it (behind the ball < 0)",
        -5,
        5,
        -5,
        5,
        5,
        5,
        {},
        {}};
  }
  BinRates(xs, ys, ok, &h);
  return "<figure>" + HeatmapSvg(h, 480, 420) + "</figure>\n";
}

}  // namespace

std::string RenderApproachSection(const std::string& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& f : fs::directory_iterator(dir))
      if (f.path().extension() == ".json") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  std::string html = "<section id=\"approach\">\n<h2>Approach and kick (thesis section 6)</h2>\n";
  if (files.empty()) return html + "<p class=\"na\">no approach experiments</p>\n</section>\n";
  html +=
      "<p>The fixed box: start points uniform in a square around the ideal start, an IK "
      "plant, stabilization, the kick (thesis 6.2.3: 29.11 % keyframe, 30.68 % dynamic in "
      "0.1 m, 84.41 % in a third of it). From anywhere: walk 0.5-5 m to a ball at a random "
      "spot, plant, kick at the goal. A success kicks at least the fraction asked of the "
      "kick's fixed-spot distance without a failure, or scores. The time floor: the straight "
      "way to the stand point at the walk's top speed plus the kick's own time to the touch, "
      "which no approach with this walk and kick beats.</p>\n"
      "<table><tr><th>experiment</th><th>stabilization</th><th>trials</th><th>success %</th>"
      "<th>95 % CI</th><th>falls %</th><th>mean distance (m)</th><th>time to kick (s)</th>"
      "<th>time floor (s)</th><th>goals</th><th>failures</th></tr>\n";
  std::string maps;
  for (const fs::path& p : files) {
    const nlohmann::json e = ParseJson(ReadFile(p.string()), p.string());
    if (!e.is_object()) throw InputError(p.string(), 0, "expected a JSON object");
    std::string name = e.value("experiment", std::string("?"));
    if (name == "box") name += " " + Num(e.value("box_m", nlohmann::json()), "%.3g") + " m";
    std::string ci = "&ndash;";
    if (e.contains("ci95") && e["ci95"].is_array() && e["ci95"].size() == 2)
      ci = Num(e["ci95"][0], "%.1f", 100) + "&ndash;" + Num(e["ci95"][1], "%.1f", 100);
    std::string fails;
    if (e.contains("failures") && e["failures"].is_object())
      for (auto it = e["failures"].begin(); it != e["failures"].end(); ++it)
        fails += XmlEscape(it.key()) + " " + it->dump() + " ";
    const std::string mode = e.value("stabilize", std::string("?"));
    html += "<tr><td>" + XmlEscape(name) + "</td><td>" + XmlEscape(mode) + "</td><td>" +
            std::to_string(e.value("trials", 0)) + "</td><td>" +
            Num(e.value("success_rate", nlohmann::json()), "%.1f", 100) + "</td><td>" + ci +
            "</td><td>" + Num(e.value("fall_rate", nlohmann::json()), "%.1f", 100) + "</td><td>" +
            Num(e.value("mean_distance_m", nlohmann::json()), "%.2f") + "</td><td>" +
            Num(e.value("mean_time_to_kick_s", nlohmann::json()), "%.2f") + "</td><td>" +
            Num(e.value("time_floor_s", nlohmann::json()), "%.2f") + "</td><td>" +
            std::to_string(e.value("goals", 0)) + "</td><td>" + fails + "</td></tr>\n";
    const std::string m = Map(e, p.string());
    if (!m.empty()) maps += "<h3>" + XmlEscape(name + ", " + mode) + "</h3>\n" + m;
  }
  html += "</table>\n" + maps + "</section>\n";
  return html;
}

}  // namespace ksobi::report
