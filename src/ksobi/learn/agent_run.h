#pragma once
/// `ksobi agent`: one player of a team file as a league agent on a SimSpark server
/// (rcssserver3d or `ksobi serve`): the agent connection only (no trainer, no ground truth),
/// real-time or sync mode, the team's behaviour for that player on its world model
/// (behavior::RunAgent).

#include <atomic>
#include <string>

#include "ksobi/behavior/team/agent.h"
#include "ksobi/sim/simspark/simspark_world.h"

namespace ksobi::learn {

struct AgentRunConfig {
  sim::SimsparkAddress address;  ///< only the agent port is used
  std::string team_file;         ///< data/teams/NAME.json
  std::string data_dir;          ///< walk/, skills/, approach/
  std::string team_name;         ///< "" = the team file's name
  int unum = 1;
  int type = -1;           ///< -1 = the team file's type for unum (another is an InputError)
  bool sync_mode = false;  ///< send (syn) each cycle (a server in agent sync mode)
  int connect_timeout_ms = sim::kDefaultConnectTimeoutMs;
  int cycle_timeout_ms = sim::kDefaultCycleTimeoutMs;
  behavior::AgentConfig agent;  ///< its team_name and unum are set from the above
  bool log = false;             ///< a line to stderr on connect and fault
};

/// Loads the team, connects and plays (InputError for a bad team file, number or type; a
/// server that is not there or goes away is the result's fault, ended "fault").
behavior::AgentResult RunLeagueAgent(const AgentRunConfig& config);

}  // namespace ksobi::learn
