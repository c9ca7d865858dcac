// `ksobi agent --host H --port P --team NAME --unum N --type T [--team-file TEAM.json] [--sync]
// [--max-time S] [--json]`: one player of a team as a league agent (learn::RunLeagueAgent).

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/learn/agent_run.h"
#include "ksobi/learn/run.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterAgent(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "agent", "one player of a team file as a league agent on rcssserver3d or ksobi serve");
  struct Opts {
    learn::AgentRunConfig c;
    std::string host = "127.0.0.1";
    int port = 3100;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  o->c.team_file = std::string(KSOBI_DATA_DIR) + "/teams/ksobi.json";
  cmd->add_option("--host", o->host, "the server's host")->capture_default_str();
  cmd->add_option("--port", o->port, "its agent port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--team", o->c.team_name, "the team name sent (default: the team file's)");
  cmd->add_option("--unum", o->c.unum, "the player's uniform number (one of the team file's)")
      ->check(CLI::Range(1, 11))
      ->required();
  cmd->add_option("--type", o->c.type, "its robot type (default and must be: the team file's)")
      ->check(CLI::Range(0, 4));
  cmd->add_option("--team-file", o->c.team_file, "the team file")->capture_default_str();
  cmd->add_flag("--sync", o->c.sync_mode, "send (syn) each cycle (a server in agent sync mode)");
  cmd->add_option("--max-time", o->c.agent.max_time_s, "s to play (0: until GameOver)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--half-time", o->c.agent.half_time_s, "the server's half time, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--connect-timeout", o->c.connect_timeout_ms,
                  "ms from the connect to the confirmed init")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--cycle-timeout", o->c.cycle_timeout_ms, "ms a percept may take")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object at the end");
  cmd->callback([o] {
    learn::AgentRunConfig c = o->c;
    c.address.host = o->host;
    c.address.agent_port = o->port;
    c.data_dir = KSOBI_DATA_DIR;
    c.log = !o->json;
    learn::StopOnSignals signals;
    c.agent.stop = signals.stop();
    const behavior::AgentResult r = learn::RunLeagueAgent(c);
    if (o->json) {
      std::printf("%s\n", behavior::AgentResultToJson(r).dump().c_str());
    } else {
      std::printf(
          "%s %d (%s): %d cycles, game time %.1f s, score %d:%d, falls %d, kicks %d, "
          "localized %.0f %%, ended %s%s\n",
          r.team_name.c_str(), r.unum, sim::SideName(r.side), r.cycles, r.game_time_s, r.score_own,
          r.score_opponent, r.stats.falls, r.stats.kicks, 100 * r.localized_fraction,
          r.ended.c_str(), r.fault ? (": " + r.fault_what).c_str() : "");
    }
    if (r.fault && r.cycles == 0) throw ExitStatus{kExitWorldFaults, ""};
  });
}

}  // namespace ksobi::app
