#include "ksobi/behavior/team/agent.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ksobi/behavior/team/game.h"
#include "ksobi/behavior/worldmodel/modelled_world.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

namespace {

// which team kicks off after `m` (a BeforeKickOff at game time t, or a goal pause)
sim::Team KicksOff(sim::PlayMode m, double game_time, double half_time) {
  if (m == sim::PlayMode::kGoalLeft) return sim::Team::kRight;
  if (m == sim::PlayMode::kGoalRight) return sim::Team::kLeft;
  return game_time < half_time ? sim::Team::kLeft : sim::Team::kRight;
}

}  // namespace

std::string AgentConfig::Validate() const {
  if (team_name.empty()) return "team_name must not be empty";
  if (unum < 1 || unum > 11) return "unum must be in 1..11";
  if (!(half_time_s > 0)) return "half_time_s must be above 0";
  if (!(max_time_s >= 0)) return "max_time_s must be >= 0";
  if (game_over_cycles < 0) return "game_over_cycles must be >= 0";
  if (!(head.pan_deg >= 0 && head.pan_deg <= 119)) return "head.pan_deg must be in [0, 119]";
  if (!(head.pan_s > 0)) return "head.pan_s must be above 0";
  if (!(view.teammate_age_s >= 0) || !(view.opponent_age_s >= 0)) return "ages must be >= 0";
  return "";
}

nlohmann::json AgentResultToJson(const AgentResult& r) {
  return {{"team", r.team_name},
          {"unum", r.unum},
          {"side", sim::SideName(r.side)},
          {"cycles", r.cycles},
          {"game_time_s", r.game_time_s},
          {"score_own", r.score_own},
          {"score_opponent", r.score_opponent},
          {"beams", r.beams},
          {"stats", TeamStatsToJson(r.stats)},
          {"falls", r.stats.falls},
          {"localized_fraction", r.localized_fraction},
          {"ball_seen_fraction", r.ball_seen_fraction},
          {"ended", r.ended},
          {"fault", r.fault},
          {"fault_what", r.fault_what}};
}

AgentResult RunAgent(sim::Simulator& world, sim::Team side, const TeamAssets& assets,
                     const AgentConfig& c) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError("agent: " + e);
  const TeamConfig& team = assets.config;
  int index = -1;
  for (size_t i = 0; i < team.players.size(); ++i)
    if (team.players[i].unum == c.unum) index = static_cast<int>(i);
  if (index < 0)
    throw InputError("agent: team " + team.name + " has no player " + std::to_string(c.unum));
  if (world.num_robots() != 1)
    throw InputError("agent: the world has " + std::to_string(world.num_robots()) +
                     " robots, an agent plays one");
  if (world.description(0).type != team.players[index].type)
    throw InputError("agent: player " + std::to_string(c.unum) + " of team " + team.name +
                     " is type " + std::to_string(team.players[index].type) + ", the robot " +
                     std::to_string(world.description(0).type));
  if (side != sim::Team::kLeft && side != sim::Team::kRight)
    throw InputError("agent: no side (the server has not confirmed the agent)");

  AgentResult r;
  r.team_name = c.team_name;
  r.unum = c.unum;
  r.side = side;
  std::vector<int> robots(team.players.size(), -1);
  robots[index] = 0;
  ModelledWorld mw(world, TeamModels(team, robots, c.team_name));
  const WorldModel& wm = mw.model(0);
  TeamPlay play(mw, side, robots, assets);
  play.SetViewSource([&] { return ModelView(mw, robots, team, c.view); });

  sim::PlayMode last = sim::PlayMode::kGameOver;  // anything but the first cycle's mode
  int over = 0, localized = 0, ball_seen = 0;
  const double t0 = mw.time();
  for (;;) {
    const sim::Perception& p = mw.perception(0);
    const sim::PlayMode m = mw.referee().play_mode();
    if (m != last && sim::BeamAllowed(m)) {
      play.Beam(KicksOff(m, p.game_time, c.half_time_s) == side);
      ++r.beams;
    }
    last = m;
    play.Command();
    MoveHead(mw, 0, wm, play.mode(index), c.head);
    mw.Step();
    if (mw.fault().active) {
      r.fault = true;
      r.fault_what = mw.fault().what;
      r.ended = "fault";
      break;
    }
    ++r.cycles;
    play.Observe();
    localized += wm.SelfAge() < 1.0;
    ball_seen += wm.BallAge() < 1.0;
    if (mw.referee().play_mode() == sim::PlayMode::kGameOver && ++over > c.game_over_cycles) {
      r.ended = "game_over";
      break;
    }
    if (c.max_time_s > 0 && mw.time() - t0 >= c.max_time_s - 1e-9) {
      r.ended = "max_time";
      break;
    }
    if (c.stop && c.stop->load()) {
      r.ended = "stopped";
      break;
    }
  }
  const sim::Perception& p = mw.perception(0);
  r.game_time_s = p.game_time;
  r.score_own = side == sim::Team::kLeft ? p.score_left : p.score_right;
  r.score_opponent = side == sim::Team::kLeft ? p.score_right : p.score_left;
  r.stats = play.stats();
  r.localized_fraction = r.cycles > 0 ? static_cast<double>(localized) / r.cycles : 0;
  r.ball_seen_fraction = r.cycles > 0 ? static_cast<double>(ball_seen) / r.cycles : 0;
  return r;
}

}  // namespace ksobi::behavior
