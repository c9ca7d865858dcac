#include "ksobi/task/formation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/sim/field.h"

namespace ksobi::task {
namespace {

using nlohmann::json;

constexpr double kMinSpacing = 0.3;  // m between two robots' torsos

double Number(const json& j, const char* key, const std::string& field, const std::string& src,
              bool required, double fallback) {
  if (!j.contains(key)) {
    if (required) throw InputError(src, 0, field + ": missing");
    return fallback;
  }
  const json& v = j.at(key);
  if (!v.is_number()) throw InputError(src, 0, field + ": must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(src, 0, field + ": must be finite");
  return d;
}

void OnlyKeys(const json& j, const std::vector<std::string>& keys, const std::string& where,
              const std::string& src) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      throw InputError(src, 0, where + it.key() + ": unknown field");
    }
  }
}

}  // namespace

Formation ParseFormation(const std::string& text, const std::string& src) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(src, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(src, 0, "must be a JSON object");
  OnlyKeys(j, {"format", "name", "description", "keeper_tracks_ball", "robots"}, "", src);
  if (j.contains("format") && j.at("format") != "ksobi-formation") {
    throw InputError(src, 0, "format: must be \"ksobi-formation\"");
  }
  Formation f;
  if (!j.contains("name") || !j.at("name").is_string()) {
    throw InputError(src, 0, "name: missing or not a string");
  }
  f.name = j.at("name").get<std::string>();
  if (j.contains("description")) {
    if (!j.at("description").is_string()) throw InputError(src, 0, "description: must be a string");
    f.description = j.at("description").get<std::string>();
  }
  if (j.contains("keeper_tracks_ball")) {
    if (!j.at("keeper_tracks_ball").is_boolean()) {
      throw InputError(src, 0, "keeper_tracks_ball: must be true or false");
    }
    f.keeper_tracks_ball = j.at("keeper_tracks_ball").get<bool>();
  }
  if (!j.contains("robots") || !j.at("robots").is_array()) {
    throw InputError(src, 0, "robots: missing or not an array");
  }
  const json& robots = j.at("robots");
  if (robots.empty() || robots.size() > 11)
    throw InputError(src, 0, "robots: must hold 1 to 11 robots");
  int keepers = 0;
  for (size_t i = 0; i < robots.size(); ++i) {
    const std::string where = "robots[" + std::to_string(i) + "].";
    const json& r = robots[i];
    if (!r.is_object())
      throw InputError(src, 0, "robots[" + std::to_string(i) + "]: must be an object");
    OnlyKeys(r, {"x", "y", "yaw", "role"}, where, src);
    FormationRobot fr;
    fr.x = Number(r, "x", where + "x", src, true, 0);
    fr.y = Number(r, "y", where + "y", src, true, 0);
    fr.yaw = Number(r, "yaw", where + "yaw", src, false, 180);
    if (r.contains("role")) {
      const json& role = r.at("role");
      if (!role.is_string() || (role != "player" && role != "goalkeeper")) {
        throw InputError(src, 0, where + "role: must be \"player\" or \"goalkeeper\"");
      }
      fr.goalkeeper = role == "goalkeeper";
    }
    keepers += fr.goalkeeper;
    if (!(fr.x > 0)) throw InputError(src, 0, where + "x: must be > 0 (the opponents' own half)");
    if (fr.x > sim::kHalfLength + sim::kGoalDepth)
      throw InputError(src, 0, where + "x: beyond the goal (> 15.6 m)");
    if (std::abs(fr.y) > sim::kHalfWidth)
      throw InputError(src, 0, where + "y: off the field (|y| > 10 m)");
    if (std::hypot(fr.x, fr.y) < sim::kCentreCircleRadius) {
      throw InputError(src, 0, where + "x, y: inside the centre circle (|xy| < 2 m)");
    }
    for (size_t k = 0; k < f.robots.size(); ++k) {
      if (std::hypot(fr.x - f.robots[k].x, fr.y - f.robots[k].y) < kMinSpacing) {
        throw InputError(src, 0,
                         where + "x, y: closer than 0.3 m to robots[" + std::to_string(k) + "]");
      }
    }
    f.robots.push_back(fr);
  }
  if (keepers > 1) throw InputError(src, 0, "robots: more than one goalkeeper");
  if (f.keeper_tracks_ball && keepers == 0) {
    throw InputError(src, 0, "keeper_tracks_ball: the formation has no goalkeeper");
  }
  return f;
}

Formation LoadFormation(const std::string& path) {
  return ParseFormation(ReadFile(path, "the formation file"), path);
}

std::vector<std::string> FormationFiles(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "not a directory of formations");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ksobi::task
