#include "ksobi/behavior/team/team_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/common/record.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

std::string TeamConfig::Validate() const {
  if (name.empty() || name.size() > 19 || name.find_first_of(" ()\t\n") != std::string::npos)
    return "name: 1-19 characters without spaces or parentheses";
  if (players.empty() || players.size() > 11) return "players: 1 to 11";
  std::array<int, 12> unums{};
  std::array<int, 5> types{};
  int keepers = 0;
  for (size_t i = 0; i < players.size(); ++i) {
    const PlayerConfig& p = players[i];
    const std::string at = "players[" + std::to_string(i) + "].";
    if (p.unum < 1 || p.unum > 11) return at + "unum: 1 to 11";
    if (unums[p.unum]++) return at + "unum: " + std::to_string(p.unum) + " twice";
    if (p.type < 0 || p.type > 4) return at + "type: 0 to 4";
    ++types[p.type];
    if (p.role != "goalkeeper" && p.role != "field") return at + "role: goalkeeper or field";
    keepers += p.role == "goalkeeper";
    if (!(std::abs(p.home_x) <= sim::kHalfLength && std::abs(p.home_y) <= sim::kHalfWidth))
      return at + "home_x, home_y: on the field (|x| <= 15, |y| <= 10)";
  }
  if (keepers > 1) return "players: at most one goalkeeper";
  std::array<int, 5> sorted = types;
  std::sort(sorted.rbegin(), sorted.rend());
  if (sorted[0] > 7) return "players: at most 7 of one type (the league's MaxRobotTypeCount)";
  if (sorted[0] + sorted[1] > 9)
    return "players: at most 9 of any two types (the league's MaxSumTwoRobotTypes)";
  const int kinds =
      static_cast<int>(std::count_if(types.begin(), types.end(), [](int c) { return c > 0; }));
  if (players.size() == 11 && kinds < 3)
    return "players: at least 3 types in a team of 11 (the league's MinRobotTypesCount)";
  if (long_kick.empty() || short_kick.empty()) return "long_kick, short_kick: a skill name";
  if (!(shoot_distance_m > 0 && shoot_distance_m <= 30)) return "shoot_distance_m: in (0, 30]";
  if (!(dribble_pressure_m >= 0 && dribble_pressure_m <= 10)) return "dribble_pressure_m: 0 to 10";
  if (!(formation_follow >= 0 && formation_follow <= 1)) return "formation_follow: 0 to 1";
  return "";
}

TeamConfig LoadTeamConfig(const std::string& path) {
  const nlohmann::json j = ParseJson(ReadFile(path), path);
  if (!j.is_object()) throw InputError(path, 0, "expected a JSON object: a team (docs/games.md)");
  nlohmann::json body = j;
  body.erase("about");  // free-form
  for (const std::string& k : UnknownRecordKeys<TeamConfig>(body))
    throw InputError(path, 0, "field '" + k + "': not a team field (docs/games.md)");
  TeamConfig t;
  FromRecord(body, path, &t);
  if (const std::string e = t.Validate(); !e.empty()) throw InputError(path, 0, e);
  return t;
}

}  // namespace ksobi::behavior
