#pragma once
/// Opponent kick-off formations: where the robots of team Right stand while team Left kicks
/// off (domain notes 7.4: in their own half x > 0, outside the centre circle), read from
/// data/formations/*.json. A formation is plain data; the kickoff task places its robots.

#include <string>
#include <vector>

namespace ksobi::task {

/// One opponent robot of a formation.
struct FormationRobot {
  double x = 0;             ///< m, world frame (Right defends the goal at x = +15)
  double y = 0;             ///< m
  double yaw = 180;         ///< deg, heading (0 = facing +x; 180 faces the kick-off team)
  bool goalkeeper = false;  ///< role "goalkeeper" (at most one per formation)
};

/// A named set of opponent positions.
struct Formation {
  std::string name;
  std::string description;
  /// The goalkeeper moves along its goal line toward the ball's y (a scripted motion, see
  /// KickoffTaskConfig::keeper_speed); false: it stands still.
  bool keeper_tracks_ball = false;
  std::vector<FormationRobot> robots;
};

/// Parses a formation file's JSON text. Throws InputError naming `source` and the field
/// ("robots[2].x: ...") on malformed JSON, unknown or missing fields, wrong types, robots
/// outside their half (x <= 0), in the centre circle (|xy| < 2 m), off the field, closer
/// than 0.3 m to each other, more than 11 robots or more than one goalkeeper.
Formation ParseFormation(const std::string& text, const std::string& source);
/// Reads and parses a formation file (InputError if it cannot be read).
Formation LoadFormation(const std::string& path);
/// The formation files (*.json) of a directory, sorted by name.
std::vector<std::string> FormationFiles(const std::string& dir);

}  // namespace ksobi::task
