#include "ksobi/sim/worlds/worlds.h"

#include <memory>

#include "ksobi/sim/mujoco/mujoco_world.h"

namespace ksobi::sim {

std::vector<SimsparkAgent> SceneAgents(const SceneConfig& scene) {
  std::vector<SimsparkAgent> agents;
  for (const RobotSpec& r : scene.robots) {
    agents.push_back({r.type, r.unum, r.team == Team::kRight ? "OPPONENT" : "KSOBI"});
  }
  return agents;
}

WorldFactory MakeWorldFactory(const SceneConfig& scene, const NetworkOptions& network,
                              uint64_t seed) {
  if (network.servers.empty()) {
    const auto model = WorldModel::Create(scene);
    return [model, seed] { return std::make_unique<MujocoWorld>(model, seed); };
  }
  SimsparkConfig base;
  base.agents = SceneAgents(scene);
  base.connect_timeout_ms = network.connect_timeout_ms;
  base.timeout_ms = network.cycle_timeout_ms;
  return MakeSimsparkFactory(network.servers, base);
}

std::string EmbeddedEngineVersion() { return MujocoVersion(); }

}  // namespace ksobi::sim
