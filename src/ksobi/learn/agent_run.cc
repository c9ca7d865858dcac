#include "ksobi/learn/agent_run.h"

#include <memory>

#include "ksobi/behavior/team/team_config.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::learn {

behavior::AgentResult RunLeagueAgent(const AgentRunConfig& c) {
  const behavior::TeamConfig team = behavior::LoadTeamConfig(c.team_file);
  const behavior::PlayerConfig* player = nullptr;
  for (const behavior::PlayerConfig& p : team.players)
    if (p.unum == c.unum) player = &p;
  if (!player)
    throw InputError(c.team_file, 0, "no player with uniform number " + std::to_string(c.unum));
  if (c.type >= 0 && c.type != player->type)
    throw InputError(c.team_file, 0,
                     "player " + std::to_string(c.unum) + " is type " +
                         std::to_string(player->type) + ", not " + std::to_string(c.type));
  const behavior::TypeWorld one = [](int type) {
    return sim::MakeWorldFactory(sim::MakeScene(1, type))();
  };
  const std::unique_ptr<const behavior::TeamAssets> assets =
      behavior::LoadTeamAssets(team, c.data_dir, one);

  sim::SimsparkConfig sc;
  sc.address = c.address;
  sc.agents = {{player->type, c.unum, c.team_name.empty() ? team.name : c.team_name}};
  sc.sync_mode = c.sync_mode;
  sc.trainer = false;
  sc.connect_timeout_ms = c.connect_timeout_ms;
  sc.timeout_ms = c.cycle_timeout_ms;
  sc.log = c.log;
  sim::SimsparkWorld world(sc);  // connects (a failure is its fault)
  behavior::AgentConfig ac = c.agent;
  ac.team_name = sc.agents[0].team_name;
  ac.unum = c.unum;
  if (world.fault().active) {
    behavior::AgentResult r;
    r.team_name = ac.team_name;
    r.unum = c.unum;
    r.fault = true;
    r.fault_what = world.fault().what;
    r.ended = "fault";
    return r;
  }
  return behavior::RunAgent(world, world.team(0), *assets, ac);
}

}  // namespace ksobi::learn
