#pragma once
/// A team's configuration (data/teams/NAME.json): its players (uniform number, robot type,
/// role, formation spot) and the switches the games compare (the kick-off set play, long
/// kicks, ground truth, the planner). Variants of a team are files, not code (issue 21).

#include <string>
#include <vector>

namespace ksobi::behavior {

/// One player of a team.
struct PlayerConfig {
  int unum = 1;                ///< uniform number 1..11 (1: the goalkeeper's)
  int type = 0;                ///< NAO type 0..4
  std::string role = "field";  ///< goalkeeper | field
  /// m, its formation spot with the ball on the centre spot, in the team's own frame (its goal
  /// at x = -15, attacking +x); the spot follows the ball by the team's formation_follow
  double home_x = -5, home_y = 0;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("unum", s.unum);
    v("type", s.type);
    v("role", s.role);
    v("home_x", s.home_x);
    v("home_y", s.home_y);
  }
};

struct TeamConfig {
  std::string name = "ksobi";  ///< the team name the agents send (up to 19 characters)
  std::vector<PlayerConfig> players;
  /// the shipped kick-off pair (data/skills/kickoff_*.json) for the team's own kick-offs
  bool kickoff_set_play = true;
  /// kick at the goal with the long kick when nearer than shoot_distance_m and the way is open,
  /// the short kick to advance otherwise; false: dribble only (the baseline of Table 2)
  bool long_kicks = true;
  std::string long_kick = "learned_kick";  ///< data/skills/NAME.json (its approach set too)
  std::string short_kick = "kick_short_left";
  double shoot_distance_m = 9;
  /// m: a long-kicking team's ball player dribbles while an opponent is this near the ball
  /// (too near for an approach and kick to finish first), and approaches again once none is
  /// within this plus 0.3 m; 0: it always approaches
  double dribble_pressure_m = 1.2;
  /// of the ball's offset from the centre spot, the share the formation spots move with it
  double formation_follow = 0.6;
  /// the world model from ground truth instead of the perceptors (experiments only)
  bool ground_truth = false;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("name", s.name);
    v("players", s.players);
    v("kickoff_set_play", s.kickoff_set_play);
    v("long_kicks", s.long_kicks);
    v("long_kick", s.long_kick);
    v("short_kick", s.short_kick);
    v("shoot_distance_m", s.shoot_distance_m);
    v("dribble_pressure_m", s.dribble_pressure_m);
    v("formation_follow", s.formation_follow);
    v("ground_truth", s.ground_truth);
  }
  /// "" or what is wrong, naming the field: 1-11 players with distinct uniform numbers 1-11,
  /// types 0-4 within the league's composition limits (at most 7 of one type, at most 9 of
  /// any two types, at least 3 types in a full team of 11; domain spec 1.5), one goalkeeper
  /// at most, spots on the field, a name of 1-19 characters without spaces or parentheses.
  std::string Validate() const;
};

/// Reads a team file (an unknown key, a wrong type or an invalid value is an InputError
/// naming the file and the field).
TeamConfig LoadTeamConfig(const std::string& path);

}  // namespace ksobi::behavior
