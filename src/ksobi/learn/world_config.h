#pragma once
/// Where a run's episodes run: the embedded world with its physics settings, or servers
/// speaking SimSpark's protocols (rcssserver3d, `ksobi serve`), with their timeouts. Recorded
/// in a run's config.json; the factories make the run's worlds.

#include <initializer_list>
#include <string>
#include <vector>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::learn {

struct WorldConfig {
  std::vector<std::string> sims;     ///< simspark://HOST:PORT[,MONITOR_PORT]; none: embedded
  std::vector<std::string> physics;  ///< KEY=VALUE overrides of sim::PhysicsConfig, as given
  /// Every physics setting in effect when the run was recorded (RecordPhysics); a resumed
  /// run uses these, so that it keeps its physics when the defaults change.
  std::vector<std::string> physics_in_effect;
  int connect_timeout_ms = sim::kDefaultConnectTimeoutMs;
  int cycle_timeout_ms = sim::kDefaultCycleTimeoutMs;

  /// Its keys in the flat records before record 2.
  static constexpr std::initializer_list<const char*> kRecordKeys = {
      "sim", "physics", "physics_in_effect", "connect_timeout_ms", "cycle_timeout_ms"};
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("sim", s.sims);
    v("physics", s.physics);
    v("physics_in_effect", s.physics_in_effect);
    v("connect_timeout_ms", s.connect_timeout_ms);
    v("cycle_timeout_ms", s.cycle_timeout_ms);
  }

  /// The servers (empty: the embedded world); InputError naming --sim.
  std::vector<sim::SimsparkAddress> Servers() const;
  /// `scene` with the physics applied (physics_in_effect if recorded, else the overrides);
  /// InputError naming --physics.
  sim::SceneConfig Scene(sim::SceneConfig scene) const;
  /// The servers with the timeouts (no servers: the embedded world).
  sim::NetworkOptions Network() const;
  /// One world per call (sim::MakeWorldFactory): the embedded world of Scene(scene) without
  /// servers, else network worlds with the scene's robots.
  sim::WorldFactory Factory(sim::SceneConfig scene) const;
  /// The same for one robot of `type`.
  sim::WorldFactory Factory(int type) const;
  /// Network worlds of one robot of `type`; InputError naming --sim without servers.
  sim::WorldFactory NetworkFactory(int type) const;
  /// One worker per server on servers (a server hosts one episode at a time), else `threads`.
  int Workers(int threads) const;
  /// Fills physics_in_effect with every setting the overrides give over today's defaults.
  void RecordPhysics();
};

/// `threads` as every verb takes it: 0 = all cores, else that many (at least 1).
int ResolveThreads(int threads);

}  // namespace ksobi::learn
