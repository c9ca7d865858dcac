#include "ksobi/learn/world_config.h"

#include <algorithm>
#include <thread>

#include "ksobi/common/error.h"

namespace ksobi::learn {

std::vector<sim::SimsparkAddress> WorldConfig::Servers() const {
  return sim::ParseSimOption(sims, "--sim");
}

sim::SceneConfig WorldConfig::Scene(sim::SceneConfig scene) const {
  const auto& settings = physics_in_effect.empty() ? physics : physics_in_effect;
  if (const std::string e = sim::ApplyPhysicsSettings(&scene.physics, settings); !e.empty())
    throw InputError("--physics", 0, e);
  return scene;
}

sim::NetworkOptions WorldConfig::Network() const {
  sim::NetworkOptions n;
  n.servers = Servers();
  n.connect_timeout_ms = connect_timeout_ms;
  n.cycle_timeout_ms = cycle_timeout_ms;
  return n;
}

sim::WorldFactory WorldConfig::Factory(sim::SceneConfig scene) const {
  return sim::MakeWorldFactory(Scene(std::move(scene)), Network());
}

sim::WorldFactory WorldConfig::Factory(int type) const { return Factory(sim::MakeScene(1, type)); }

sim::WorldFactory WorldConfig::NetworkFactory(int type) const {
  const sim::NetworkOptions n = Network();
  if (n.servers.empty()) throw InputError("--sim", 0, "no simspark:// server given");
  return sim::MakeWorldFactory(sim::MakeScene(1, type), n);
}

int WorldConfig::Workers(int threads) const {
  const size_t servers = Servers().size();
  return servers > 0 ? static_cast<int>(servers) : ResolveThreads(threads);
}

void WorldConfig::RecordPhysics() {
  physics_in_effect.clear();
  physics_in_effect = sim::PhysicsSettings(Scene(sim::MakeScene(1)).physics);
}

int ResolveThreads(int threads) {
  if (threads < 0) throw InputError("--threads", 0, "must be 0 (all cores) or more");
  return threads > 0 ? threads
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace ksobi::learn
