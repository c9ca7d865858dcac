#pragma once
/// A game on a league server (rcssserver3d, or `ksobi serve`) between two team files, each
/// player its own `ksobi agent` process (issue 21): the runner starts the left team's agents,
/// waits until the server has them all, then the right team's; it plays the part of the
/// league's referee on the trainer connection (kicks off after a wait in each BeforeKickOff:
/// the left team in the first half, the right in the second) and watches the monitor stream:
/// the score and the goals, each robot's falls (its torso tilted beyond sim::kFallTiltDeg or
/// below sim::kFallTorsoHeight), until the game time asked for or GameOver. Then it stops the
/// agents (SIGTERM: each prints its result and leaves) and collects their results; an agent
/// that ended on its own before (a crash, a lost connection) is counted.
///
/// The server keeps its own rules and clock: in agent sync mode it waits for every agent's
/// (syn), so the game's pace is the slowest agent's.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/team/game.h"
#include "ksobi/sim/simspark/simspark_world.h"

namespace ksobi::learn {

struct ServerGameConfig {
  sim::SimsparkAddress address;
  std::string left, right;  ///< team files
  /// players of each team: the first N of its file (0: all); a full game is 11
  int players = 0;
  std::string agent_program;        ///< the ksobi binary the agents run
  bool sync_mode = true;            ///< the agents send (syn) (a server in agent sync mode)
  double half_time_s = 300;         ///< the server's HalfTime
  double game_time_s = 60;          ///< s of game time to play (at most two halves)
  double kickoff_wait_s = 1;        ///< s of BeforeKickOff before the kick-off
  int connect_timeout_ms = 120000;  ///< for all agents of a team to appear on the monitor
  /// ms the monitor may stay silent once the game runs before the server counts as gone
  int stall_timeout_ms = 30000;
  std::string out_dir;  ///< each agent's output (agent_left_N.txt); must exist
  std::string Validate() const;
};

struct ServerGameResult {
  int score_left = 0, score_right = 0;
  std::vector<behavior::GoalRecord> goals;  ///< scorer unknown (0) on a league server
  int falls_left = 0, falls_right = 0;      ///< from the monitor's torsos
  int agents = 0;                           ///< started
  int agents_joined = 0;                    ///< seen on the monitor
  int agents_crashed = 0;                   ///< ended before they were stopped, or without a result
  std::vector<nlohmann::json> agent_results;  ///< each agent's JSON (in start order)
  double game_time_s = 0;
  double wall_s = 0;
  double real_time_factor = 0;
  bool fault = false;
  std::string fault_what;
};
nlohmann::json ServerGameResultToJson(const ServerGameResult& r);

/// Plays it (InputError for a bad configuration or team file; what happens on the server is
/// the result's).
ServerGameResult RunServerGame(const ServerGameConfig& config);

}  // namespace ksobi::learn
