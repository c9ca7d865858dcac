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
                      "armature=0.03 robot_margin=0 joint_drift=0 ball_robot_ode=0 "
                      "stop_takes_command_inside=0; before the ODE step (session 8): "
                      "joint_drift=0 ball_robot_ode=0 stop_takes_command_inside=0; before the "
                      "stops' fix (session 15): stop_takes_command_inside=0");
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

}  // namespace ksobi::app
