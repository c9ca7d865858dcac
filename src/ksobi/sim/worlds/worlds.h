#pragma once
/// The one place above the backends that knows both: a scene becomes worlds, embedded
/// (MuJoCo, one shared immutable model) or network (rcssserver3d or `ksobi serve`, one
/// connection per robot of the scene). Everything above takes a sim::WorldFactory.
///
///   sim::WorldFactory make = sim::MakeWorldFactory(scene);             // embedded
///   sim::WorldFactory on_server = sim::MakeWorldFactory(scene, {servers}); // network
///   std::unique_ptr<sim::Simulator> w = make();

#include <cstdint>
#include <string>
#include <vector>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/simspark/simspark_world.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::sim {

/// Where and how network worlds connect; no servers: the embedded world.
struct NetworkOptions {
  std::vector<SimsparkAddress> servers;  ///< one episode at a time per server, in turn
  int connect_timeout_ms = kDefaultConnectTimeoutMs;
  int cycle_timeout_ms = kDefaultCycleTimeoutMs;
};

/// Robot i of `scene` as network agent i: its type and uniform number, team "KSOBI" on the
/// left and "OPPONENT" on the right.
std::vector<SimsparkAgent> SceneAgents(const SceneConfig& scene);

/// One new world per call. Without servers: an embedded world of `scene` (its robots and
/// physics; the model is built once and shared). With servers: a network world per call,
/// the servers in turn, with the scene's robots as agents (the scene's physics is then not
/// used: the server has its own). `seed`: the embedded worlds' (beam noise, the kick-off's
/// coin). Throws InputError for an invalid scene.
WorldFactory MakeWorldFactory(const SceneConfig& scene, const NetworkOptions& network = {},
                              uint64_t seed = 1);

/// The embedded world's physics engine and its version ("2.2.2": MuJoCo's), for records.
std::string EmbeddedEngineVersion();

}  // namespace ksobi::sim
