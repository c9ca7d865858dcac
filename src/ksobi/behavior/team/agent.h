#pragma once
/// One player of a team as a league agent (issue 21): the team's behaviour for the one robot
/// of a world that has nothing but its own perceptors (a league server's agent connection, no
/// trainer, no ground truth). The player decides as a TeamPlay whose other players it knows
/// only from what it sees: its world model (ModelledWorld) gives its own pose and the ball,
/// the teammates and opponents it has seen lately make the team's FieldView. It beams to its
/// formation spot when the game enters BeforeKickOff or a goal pause (the server honours a
/// beam only then), pans its head to keep the landmarks and the ball in view, and plays until
/// the game is over, the world faults (the server went away) or its time is up.
///
///   sim::SimsparkWorld net(one agent, trainer off);  net.Reset();
///   AgentResult r = RunAgent(net, net.team(0), assets, {.team_name = "ksobi", .unum = 7});

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/team/model_view.h"
#include "ksobi/behavior/team/team.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct AgentConfig {
  std::string team_name = "ksobi";  ///< the team's name on the server (as vision names it)
  int unum = 1;                     ///< the player's number (one of the team file's)
  /// s: a BeforeKickOff before this game time is the first half's (the left team kicks off),
  /// after it the second's (the right team); rcssserver3d's HalfTime
  double half_time_s = 300;
  double max_time_s = 0;      ///< s of the world's time to play (0: until the game ends)
  int game_over_cycles = 25;  ///< cycles it stays after GameOver
  HeadConfig head;
  ModelViewConfig view;
  const std::atomic<bool>* stop = nullptr;  ///< set: leave after this cycle
  std::string Validate() const;
};

struct AgentResult {
  std::string team_name;
  int unum = 0;
  sim::Team side = sim::Team::kNone;
  int cycles = 0;
  double game_time_s = 0;  ///< the server's game time at the end
  int score_own = 0, score_opponent = 0;
  int beams = 0;
  TeamStats stats;  ///< this player's
  /// of the cycles played, the share with a landmark fix in the last second
  double localized_fraction = 0;
  double ball_seen_fraction = 0;  ///< the share with the ball seen in the last second
  std::string ended;              ///< "game_over", "max_time", "stopped" or "fault"
  bool fault = false;
  std::string fault_what;
};
nlohmann::json AgentResultToJson(const AgentResult& r);

/// Plays the team's player `config.unum` on `world` (one robot, connected, of the player's
/// type; Reset already called) for team `side`. InputError for a number not in the team, a
/// world of another robot count or type. Never throws for what happens in the game.
AgentResult RunAgent(sim::Simulator& world, sim::Team side, const TeamAssets& assets,
                     const AgentConfig& config);

}  // namespace ksobi::behavior
