#include "ksobi/sim/scene.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ksobi/robot/nao.h"
#include "ksobi/sim/field.h"

namespace ksobi::sim {

std::string SceneConfig::Validate() const {
  if (robots.size() > 22) return "at most 22 robots in one world";
  for (const auto& r : robots) {
    if (r.type < 0 || r.type >= robot::kNumTypes) return "robot type must be 0..4";
    if (r.unum < 1 || r.unum > 11) return "uniform number must be 1..11";
    if (r.team == Team::kNone) return "every robot needs a team";
  }
  const double ratio = kCycle / physics.timestep;
  if (!(physics.timestep > 0) || std::abs(ratio - std::round(ratio)) > 1e-9) {
    return "physics.timestep must divide the 0.02 s cycle";
  }
  if (physics.solver != "Newton" && physics.solver != "CG" && physics.solver != "PGS") {
    return "physics.solver must be Newton, CG or PGS";
  }
  if (physics.jacobian != "auto" && physics.jacobian != "dense" && physics.jacobian != "sparse") {
    return "physics.jacobian must be auto, dense or sparse";
  }
  if (!(physics.solver_tolerance >= 0)) return "physics.solver_tolerance must be >= 0";
  if (physics.cone != "elliptic" && physics.cone != "pyramidal") {
    return "physics.cone must be elliptic or pyramidal";
  }
  if (!(physics.motor_kv > 0)) return "physics.motor_kv must be > 0";
  if (!(physics.motor_max_torque > 0)) return "physics.motor_max_torque must be > 0";
  if (!(physics.joint_erp > 0 && physics.joint_erp <= 1))
    return "physics.joint_erp must be in (0, 1]";
  if (physics.robot_solref_timeconst < 2 * physics.timestep ||
      physics.ball_solref_timeconst < 2 * physics.timestep) {
    return "contact time constants must be at least twice the timestep";
  }
  return "";
}

namespace {

// the numeric PhysicsConfig fields settable by name
struct PhysicsField {
  const char* name;
  double PhysicsConfig::*field;
};
constexpr PhysicsField kPhysicsFields[] = {
    {"timestep", &PhysicsConfig::timestep},
    {"motor_kv", &PhysicsConfig::motor_kv},
    {"motor_max_torque", &PhysicsConfig::motor_max_torque},
    {"motor_cycle_impulse", &PhysicsConfig::motor_cycle_impulse},
    {"motor_constraint", &PhysicsConfig::motor_constraint},
    {"motor_constraint_solimp", &PhysicsConfig::motor_constraint_solimp},
    {"ball_robot_solref_timeconst", &PhysicsConfig::ball_robot_solref_timeconst},
    {"ball_robot_solref_dampratio", &PhysicsConfig::ball_robot_solref_dampratio},
    {"ball_robot_friction", &PhysicsConfig::ball_robot_friction},
    {"armature", &PhysicsConfig::armature},
    {"robot_friction", &PhysicsConfig::robot_friction},
    {"robot_solref_timeconst", &PhysicsConfig::robot_solref_timeconst},
    {"robot_solref_dampratio", &PhysicsConfig::robot_solref_dampratio},
    {"robot_margin", &PhysicsConfig::robot_margin},
    {"ball_solref_timeconst", &PhysicsConfig::ball_solref_timeconst},
    {"ball_solref_dampratio", &PhysicsConfig::ball_solref_dampratio},
    {"ball_friction", &PhysicsConfig::ball_friction},
    {"ball_margin", &PhysicsConfig::ball_margin},
    {"ball_rolling_damping", &PhysicsConfig::ball_rolling_damping},
    {"ball_robot_ode", &PhysicsConfig::ball_robot_ode},
    {"joint_limit_timeconst", &PhysicsConfig::joint_limit_timeconst},
    {"stop_takes_command_inside", &PhysicsConfig::stop_takes_command_inside},
    {"joint_drift", &PhysicsConfig::joint_drift},
    {"joint_erp", &PhysicsConfig::joint_erp},
    {"imu_cycle_mean", &PhysicsConfig::imu_cycle_mean},
    {"solver_tolerance", &PhysicsConfig::solver_tolerance},
};

}  // namespace

std::string SetPhysicsParameter(PhysicsConfig* p, const std::string& name,
                                const std::string& value) {
  if (name == "solver") {
    p->solver = value;
    return "";
  }
  if (name == "cone") {
    p->cone = value;
    return "";
  }
  if (name == "jacobian") {
    p->jacobian = value;
    return "";
  }
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v)) {
    return "physics." + name + ": '" + value + "' is not a finite number";
  }
  if (name == "solver_iterations") {
    if (v < 1 || v != std::floor(v)) return "physics.solver_iterations must be a positive integer";
    p->solver_iterations = static_cast<int>(v);
    return "";
  }
  for (const PhysicsField& f : kPhysicsFields) {
    if (name == f.name) {
      p->*f.field = v;
      return "";
    }
  }
  return "unknown physics parameter '" + name + "'";
}

std::string ApplyPhysicsSettings(PhysicsConfig* p, const std::vector<std::string>& settings) {
  for (const std::string& kv : settings) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) return "expected KEY=VALUE, got '" + kv + "'";
    if (std::string e = SetPhysicsParameter(p, kv.substr(0, eq), kv.substr(eq + 1)); !e.empty())
      return e;
  }
  SceneConfig check;
  check.physics = *p;
  return check.Validate();
}

std::vector<std::string> PreCalibrationPhysicsSettings() {
  std::vector<std::string> s = {"motor_constraint=0", "motor_cycle_impulse=0", "armature=0.03",
                                "robot_margin=0"};
  for (std::string& r : RigidStepPhysicsSettings()) s.push_back(std::move(r));
  return s;
}

std::vector<std::string> PhysicsSettings(const PhysicsConfig& p) {
  std::vector<std::string> out;
  char buf[64];
  for (const PhysicsField& f : kPhysicsFields) {
    std::snprintf(buf, sizeof buf, "%.17g", p.*f.field);
    out.push_back(std::string(f.name) + "=" + buf);
  }
  out.push_back("solver_iterations=" + std::to_string(p.solver_iterations));
  out.push_back("solver=" + p.solver);
  out.push_back("cone=" + p.cone);
  out.push_back("jacobian=" + p.jacobian);
  return out;
}

std::vector<std::string> RigidStepPhysicsSettings() {
  return {"joint_drift=0", "ball_robot_ode=0"};
}

SceneConfig MakeScene(int num_robots, int type) {
  SceneConfig s;
  s.robots.clear();
  const int left = (num_robots + 1) / 2;
  for (int i = 0; i < num_robots; ++i) {
    const bool l = i < left;
    s.robots.push_back({type, l ? Team::kLeft : Team::kRight, l ? i + 1 : i - left + 1});
  }
  return s;
}

}  // namespace ksobi::sim
