#pragma once
/// A game (issue 21): two teams (TeamPlay each) in one world under the referee's whole rules,
/// from the first kick-off to GameOver: every cycle both teams command their players, the
/// world steps once, the referee judges. The runner plays the part of the league's human
/// referee: it kicks off a BeforeKickOff after a wait (the first half by the seed's coin,
/// the second half the other team), and lets the teams beam their players before each
/// kick-off (BeforeKickOff and after a goal, as league agents do). It measures the score,
/// the goals, possession, fouls and falls, and writes the monitor stream as a log (the format
/// of rcssserver3d's logs, one message per line).

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/team/team.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct GameConfig {
  double half_time_s = 300;     ///< s of game time per half
  double kickoff_wait_s = 1.0;  ///< s of BeforeKickOff before the runner kicks off
  /// the thesis's kick-off rule (2014: a second player's touch allows the kick-off team to
  /// score, section 5.5); false: the current server's (an opponent's touch, or a touch
  /// outside the centre circle)
  bool thesis_kickoff_rule = true;
  int log_interval = 2;  ///< cycles between two log messages (SimSpark's monitor: 2)
  uint64_t seed = 1;     ///< the coin of the first kick-off (the world has its own seed)
  std::string Validate() const;
};

struct GoalRecord {
  double time = 0;          ///< s of game time
  std::string side;         ///< left or right: the team that scored
  int scorer = 0;           ///< uniform number of the last toucher (0: unknown)
  std::string scorer_side;  ///< its team (an own goal: the other)
};

struct GameResult {
  int score_left = 0, score_right = 0;
  std::vector<GoalRecord> goals;
  /// of the cycles of play (PlayOn), the share whose last touch was the left team's
  double possession_left = 0.5;
  /// the referee's fouls and moves: double touches, and the players it moved (not standing,
  /// lying, crowding the own area, touch groups), by kind
  int fouls = 0;
  std::map<std::string, int> foul_kinds;
  /// a player's changes from standing to fallen by the world's ground truth (sim::Fallen;
  /// the teams' own counts, `left.falls`, are set to these)
  int falls_left = 0, falls_right = 0;
  TeamStats left, right;
  int kickoffs_left = 0, kickoffs_right = 0;
  double game_time_s = 0;  ///< s of game time played
  int cycles = 0;
  double wall_s = 0;            ///< s of wall time
  double real_time_factor = 0;  ///< game time / wall time
  bool fault = false;           ///< the world faulted (the game ended there)
  std::string fault_what;
  uint64_t seed = 0;
  uint64_t world_seed = 0;
};
nlohmann::json GameResultToJson(const GameResult& r);
/// A team's counts as the game JSON's "left" / "right" objects.
nlohmann::json TeamStatsToJson(const TeamStats& s);
/// Reads what GameResultToJson wrote (a batch's resume); InputError naming the field.
GameResult GameResultFromJson(const nlohmann::json& j);

/// Newton iterations of a game's world (the default physics has 50: enough for one robot, not
/// for 22 and a dribbled ball).
inline constexpr int kGameSolverIterations = 200;

/// The scene of a game: the left team's players in order, then the right's, each with its
/// type and number, the default physics but kGameSolverIterations and the motors' constraint rows
/// at solimp 0.999 (docs/physics.md, "Where a game's time goes").
sim::SceneConfig GameScene(const TeamConfig& left, const TeamConfig& right);

/// Plays one game on `world` (a world of GameScene(left, right); reset first). `log`, if
/// given, receives the monitor stream (one message per line). Never throws for what happens
/// in the game: a world fault ends it and is recorded.
GameResult RunGame(sim::Simulator& world, const TeamAssets& left, const TeamAssets& right,
                   const GameConfig& config, std::string* log = nullptr);

}  // namespace ksobi::behavior
