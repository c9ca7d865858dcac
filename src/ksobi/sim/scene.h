#pragma once
/// A scene: which robots (type, team, number), and the physics parameters with which the
/// embedded world calibrates MuJoCo to SimSpark's ODE world (docs/physics.md explains each
/// choice). Backend-free: a network world takes its agents from the same robots.

#include <string>
#include <vector>

#include "ksobi/sim/play_mode.h"

namespace ksobi::sim {

/// One robot of the scene.
struct RobotSpec {
  int type = 0;  ///< NAO type 0..4
  Team team = Team::kLeft;
  int unum = 1;  ///< uniform number 1..11
};

/// Physics parameters. Defaults are calibrated against the real server (domain spec 10).
struct PhysicsConfig {
  double timestep = 0.005;         ///< s per MuJoCo sub-step; the 0.02 s cycle must be a multiple
  double motor_kv = 100.0;         ///< N m s / rad, velocity-servo gain (implicit joint damping)
  double motor_max_torque = 10.0;  ///< N m, SimSpark's dParamFMax
  /// 0: the torque limit bounds each sub-step's velocity change (h x 10 N m of impulse).
  /// 1: as ODE's single 0.02 s step, a joint may spend its whole cycle's impulse (0.02 s x
  /// 10 N m) in the cycle's first sub-step, so a reachable target velocity is reached at once
  /// (rcssserver3d moves a joint commanded v by exactly v x 0.02 in the first cycle; see
  /// docs/calibration.md). On by default since the per-cycle calibration (session 8).
  double motor_cycle_impulse = 1.0;
  /// 0: the motor is the velocity servo above (ctrl plus implicit joint damping motor_kv).
  /// 1: an ODE-like velocity motor: a MuJoCo dof-friction constraint whose reference is the
  /// target velocity, bounded by motor_max_torque and solved together with the contacts
  /// (as ODE's dParamVel / dParamFMax in one LCP). motor_kv is then unused (no damping).
  /// Combined with motor_cycle_impulse the bound is the cycle's impulse left / h. On by
  /// default: it follows rcssserver3d's joints per cycle (docs/calibration.md).
  double motor_constraint = 1.0;
  double motor_constraint_solimp =
      0.9999;  ///< impedance of that constraint (hard as ODE's CFM 1e-8)
  /// kg m^2 rotor inertia per joint; 0.003 lets a hip swing a leg at 6 rad/s within one cycle's
  /// motor impulse as on rcssserver3d (0.03 before the calibration ate it all)
  double armature = 0.003;
  double robot_friction =
      1.2;  ///< Coulomb friction of robot parts (ODE: infinite; docs/physics.md)
  double robot_solref_timeconst = 0.02;  ///< s, robot contact stiffness
  double robot_solref_dampratio = 1.0;
  /// m, MuJoCo geom margin of robot parts; negative: a contact acts only past that depth, as
  /// ODE's contact surface layer (0.001 m on the real server). 0: contacts act at touch.
  double robot_margin = -0.002;
  double ball_solref_timeconst = 0.04;  ///< s, ball contact stiffness (soft, as ODE CFM 0.05)
  double ball_solref_dampratio = 0.15;  ///< < 1 gives the ball its bounce (apex 0.39 m from 1 m)
  double ball_friction = 1.0;
  /// m, MuJoCo geom margin of the ball (the larger margin of a pair wins, so with the robot
  /// margin below it this is the ball-ground and ball-robot margin); negative: the ball rests
  /// that far in the ground, as rcssserver3d's does (centre at 0.04028, 1.7 mm in). 0: at touch.
  double ball_margin = 0.0;
  /// Robot-ball contacts with their own parameters (MuJoCo contact pairs); <= 0: as the ball's
  /// (ball_solref_*, ball_friction). ODE: soft ERP 0.55, soft CFM 0.025, slip 0.3025.
  double ball_robot_solref_timeconst = 0.0;
  double ball_robot_solref_dampratio = 0.0;
  double ball_robot_friction = 0.0;
  /// 1: the ball's contacts with the robots as rcssserver3d's ODE makes them (sim/mujoco/
  /// ode_contact.h): tested once per 0.02 s cycle, at its start, and resolved in one impulse
  /// (push-out at ERP 0.55, bounce 0.8 above 0.8 m/s, unbounded friction softened by slip
  /// 0.3025); the robot part is held on its course (its motors) and takes the reaction as a
  /// force over the cycle. 0: MuJoCo's contacts every sub-step (ball_robot_* above).
  double ball_robot_ode = 1.0;
  double ball_rolling_damping =
      0.004;  ///< N per m/s, horizontal force while on the ground (rolls 0.677 m per m/s)
  double joint_limit_timeconst = 0.01;  ///< s, hard stops
  /// 1: a joint at or beyond a stop takes a new motor velocity that points back inside, as
  /// rcssserver3d's joints do (measured, docs/physics.md "Motor model": an ankle held at its
  /// 75 deg stop and commanded back reads 68.0 deg one cycle later on the server and in this
  /// world); 0: it ignores every command there, the old motor velocity stays, and a joint the
  /// motor has driven into a stop stays there until something else moves it
  double stop_takes_command_inside = 1.0;
  /// 1: emulates how rcssserver3d's joints give (docs/calibration.md, "ODE's joint drift"):
  /// ODE solves each 0.02 s step's velocities with the joint constraints of the step's start
  /// and then moves every body on a straight line, so a fast-swinging limb drifts outward
  /// from its joints (measured on the real server: a kicking foot 10 mm below where its joint
  /// angles put it), and the joint error relaxes by joint_erp per step. The embedded robot's
  /// collision shapes are displaced by that drift, relative to the torso. 0: rigid joints.
  double joint_drift = 1.0;
  double joint_erp = 0.2;  ///< ODE's global ERP on rcssserver3d (the drift's decay per cycle)
  /// 1: GYR and ACC from the torso's motion over the cycle, as rcssserver3d's single ODE step
  /// gives them (the gyro times 0.02 s is the cycle's turn, docs/calibration.md; the ACC the
  /// change of the cycle's mean velocity). 0: the rates at the cycle's last sub-step, which
  /// miss the short slips and jolts at foot strikes between sub-steps.
  double imu_cycle_mean = 1.0;
  int solver_iterations = 50;
  /// MuJoCo's solver tolerance: a solve stops once its relative cost improvement (or its
  /// gradient) falls below it, else at solver_iterations
  double solver_tolerance = 1e-8;
  std::string solver = "Newton";  ///< MuJoCo constraint solver: Newton, CG or PGS
  /// MuJoCo's constraint Jacobian: auto (sparse from 60 dofs, so dense for one robot and
  /// sparse for a crowd), dense or sparse
  std::string jacobian = "auto";
  std::string cone = "elliptic";  ///< friction cone: elliptic (isotropic) or pyramidal
  bool latency = true;            ///< SimSpark's one-cycle action delay
  double beam_noise_xy = 0.05;    ///< m, half-width of the uniform beam noise (when requested)
  double beam_noise_deg = 10.0;   ///< degrees
};

struct SceneConfig {
  std::vector<RobotSpec> robots = {RobotSpec{}};
  PhysicsConfig physics;
  bool goals = true;  ///< the goal frames and border walls as solid boxes
  /// The robots' cameras: the embedded world fills Perception::vision every 3rd cycle as
  /// rcssserver3d's RestrictedVisionPerceptor (noise and calibration error seeded from the
  /// world's seed, drawn from a generator of their own). Off: no vision (no time spent).
  bool vision = false;
  /// Returns an empty string if valid, else what is wrong.
  std::string Validate() const;
};

/// Sets one numeric PhysicsConfig field by name ("motor_kv", "robot_friction", ...; the
/// field names above) from text, for calibration sweeps (`ksobi calibrate --physics K=V`).
/// Returns "" on success, else what is wrong (unknown name, not a finite number).
std::string SetPhysicsParameter(PhysicsConfig* physics, const std::string& name,
                                const std::string& value);
/// Applies "KEY=VALUE" settings in order (SetPhysicsParameter each), then validates the
/// physics. Returns "" on success, else what is wrong, naming the setting.
std::string ApplyPhysicsSettings(PhysicsConfig* physics, const std::vector<std::string>& settings);
/// The settings that give back the embedded physics before the per-cycle calibration against
/// rcssserver3d (the velocity-servo motor; every skill shipped before session 8 was optimized on
/// it): motor_constraint=0, motor_cycle_impulse=0, armature=0.03, robot_margin=0, and those of
/// RigidStepPhysicsSettings.
std::vector<std::string> PreCalibrationPhysicsSettings();
/// Every setting of `physics` that SetPhysicsParameter knows, as KEY=VALUE (numbers exact):
/// applied to the defaults they give `physics` back, whatever the defaults become. Runs
/// record them, so that a resumed run keeps the physics it started on.
std::vector<std::string> PhysicsSettings(const PhysicsConfig& physics);
/// The settings that give back session 8's physics, before the emulation of ODE's single step
/// (the skills shipped in session 8 were optimized on it): joint_drift=0, ball_robot_ode=0.
std::vector<std::string> RigidStepPhysicsSettings();

/// A scene of `n` robots of `type`, split between the two teams (first half Left).
SceneConfig MakeScene(int num_robots, int type = 0);

}  // namespace ksobi::sim
