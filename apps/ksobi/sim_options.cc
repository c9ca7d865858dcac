// the --sim, --physics, --connect-timeout and --cycle-timeout options of every verb that runs
// episodes

#include "ksobi/common/error.h"
#include "verbs.h"

namespace ksobi::app {

void AddPhysicsOption(CLI::App* cmd, std::vector<std::string>* physics, const char* scope) {
  cmd->add_option("--physics", *physics,
                  std::string(scope) +
                      "the embedded world's physics changed, KEY=VALUE (a sim::PhysicsConfig "
                      "field: motor_constraint, armature, robot_margin, ...); repeatable. The "
                      "physics before the calibration: motor_constraint=0 motor_cycle_impulse=0 "
                      "armature=0.03 robot_margin=0 joint_drift=0 ball_robot_ode=0; before the "
                      "ODE step (session 8): joint_drift=0 ball_robot_ode=0");
}

sim::SceneConfig WithPhysics(sim::SceneConfig scene, const std::vector<std::string>& physics) {
  if (const std::string e = sim::ApplyPhysicsSettings(&scene.physics, physics); !e.empty())
    throw InputError("--physics", 0, e);
  return scene;
}

void AddSimOptions(CLI::App* cmd, SimOptions* o, const char* what) {
  cmd->add_option(
      "--sim", o->sims,
      std::string(
          "world: embedded (default) or simspark://HOST:PORT[,MONITOR_PORT] (rcssserver3d or "
          "`ksobi serve` in sync mode); repeat for several servers: one ") +
          what + " per server");
  AddPhysicsOption(cmd, &o->physics);
  cmd->add_option("--connect-timeout", o->connect_timeout_ms,
                  "ms a network world may take from the connect to the confirmed init "
                  "(rcssserver3d builds the "
                  "scene first: 2-3 s idle) (default " +
                      std::to_string(sim::kDefaultConnectTimeoutMs) + ")")
      ->check(kPositive);
  cmd->add_option("--cycle-timeout", o->cycle_timeout_ms,
                  "ms a network world waits for each cycle's percept before the trial is a world "
                  "fault (default " +
                      std::to_string(sim::kDefaultCycleTimeoutMs) + ")")
      ->check(kPositive);
}

std::vector<sim::SimsparkAddress> SimOptions::Servers() const {
  return sim::ParseSimOption(sims, "--sim");
}

sim::SceneConfig SimOptions::Scene(sim::SceneConfig scene) const {
  return WithPhysics(std::move(scene), physics);
}

sim::NetworkOptions SimOptions::Network() const {
  sim::NetworkOptions n;
  n.servers = Servers();
  n.connect_timeout_ms = connect_timeout_ms;
  n.cycle_timeout_ms = cycle_timeout_ms;
  return n;
}

sim::WorldFactory SimOptions::Factory(sim::SceneConfig scene) const {
  return sim::MakeWorldFactory(Scene(std::move(scene)), Network());
}

sim::WorldFactory SimOptions::Factory(int type) const { return Factory(sim::MakeScene(1, type)); }

sim::WorldFactory SimOptions::NetworkFactory(int type) const {
  const sim::NetworkOptions n = Network();
  if (n.servers.empty()) throw InputError("--sim", 0, "no simspark:// server given");
  return sim::MakeWorldFactory(sim::MakeScene(1, type), n);
}

nlohmann::json SimOptions::ToJson() const {
  return {{"sim", sims},
          {"physics", physics},
          // every setting in effect: a resumed run keeps its physics when the defaults change
          {"physics_in_effect", sim::PhysicsSettings(Scene(sim::MakeScene(1)).physics)},
          {"connect_timeout_ms", connect_timeout_ms},
          {"cycle_timeout_ms", cycle_timeout_ms}};
}

void SimOptions::FromJson(const nlohmann::json& j, bool keep_servers) {
  if (!keep_servers) sims = j.value("sim", std::vector<std::string>{});
  // a record of every setting wins over the overrides (which meant: over the defaults then)
  physics = j.contains("physics_in_effect") ? j["physics_in_effect"].get<std::vector<std::string>>()
                                            : j.value("physics", std::vector<std::string>{});
  connect_timeout_ms = j.value("connect_timeout_ms", connect_timeout_ms);
  cycle_timeout_ms = j.value("cycle_timeout_ms", cycle_timeout_ms);
}

}  // namespace ksobi::app
