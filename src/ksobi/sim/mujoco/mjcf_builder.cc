#include "ksobi/sim/mujoco/mjcf_builder.h"

#include <cstdint>
#include <cstdio>
#include <sstream>

#include "ksobi/sim/field.h"

namespace ksobi::sim {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string V3(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

void Box(std::ostringstream& os, const std::string& name, const Vec3& pos, const Vec3& half,
         const char* cls) {
  os << "    <geom name=\"" << name << "\" class=\"" << cls << "\" type=\"box\" pos=\"" << V3(pos)
     << "\" size=\"" << V3(half) << "\"/>\n";
}

// collision bits: robot i owns bit i, static geoms bit 30, the ball bit 31; a robot's geoms
// accept every bit but their own, so nothing inside one robot collides (no exclude lists,
// whose linear search dominated 22-robot scenes)
constexpr uint32_t kStaticBit = 1u << 30;
constexpr uint32_t kBallBit = 1u << 31;
uint32_t RobotBit(int r) { return 1u << r; }

void Geom(std::ostringstream& os, const std::string& name, const robot::BodySpec& b, int robot,
          int num_robots, bool ball_contacts) {
  os << "<geom name=\"" << name << "\" class=\"" << (b.collider ? "robot" : "massonly") << "\" ";
  if (b.collider) {
    uint32_t accept = kStaticBit | (ball_contacts ? kBallBit : 0u);
    for (int o = 0; o < num_robots; ++o) {
      if (o != robot) accept |= RobotBit(o);
    }
    os << "contype=\"" << RobotBit(robot) << "\" conaffinity=\"" << accept << "\" ";
  }
  switch (b.shape) {
    case robot::Shape::kBox:
      os << "type=\"box\" size=\"" << V3(b.size / 2) << "\"";
      break;
    case robot::Shape::kSphere:
      os << "type=\"sphere\" size=\"" << Num(b.size.x()) << "\"";
      break;
    case robot::Shape::kCapsule:
      os << "type=\"capsule\" size=\"" << Num(b.size.x()) << " " << Num(b.size.y() / 2) << "\"";
      break;
  }
  os << " mass=\"" << Num(b.mass) << "\"/>";
}

}  // namespace

std::string RobotPrefix(int robot) {
  // appended to a string that owns its text: GCC 12 warns (-Wrestrict) about the insert in
  // front of a temporary that `"r" + std::to_string(robot)` would make
  std::string prefix = "r";
  prefix += std::to_string(robot);
  prefix += '_';
  return prefix;
}

std::string BuildMjcf(const SceneConfig& scene, const std::vector<robot::NaoDescription>& robots) {
  const PhysicsConfig& p = scene.physics;
  const int n = static_cast<int>(robots.size());
  const bool constraint_motor = p.motor_constraint > 0.5;
  // ball_robot_ode: the world resolves ball-robot contacts itself, MuJoCo never sees them
  const bool ball_ode = p.ball_robot_ode > 0.5;
  const bool ball_pairs =
      !ball_ode && (p.ball_robot_solref_timeconst > 0 || p.ball_robot_solref_dampratio > 0 ||
                    p.ball_robot_friction > 0);
  std::ostringstream os;
  os << "<mujoco model=\"ksobi\">\n"
     << "  <compiler angle=\"radian\" inertiafromgeom=\"true\" boundmass=\"0\" "
        "boundinertia=\"0\"/>\n"
     << "  <option timestep=\"" << Num(p.timestep) << "\" gravity=\"0 0 " << Num(-kGravity)
     << "\" integrator=\"Euler\" cone=\"" << p.cone << "\" solver=\"" << p.solver
     << "\" iterations=\"" << p.solver_iterations << "\" tolerance=\"" << Num(p.solver_tolerance)
     << "\" jacobian=\"" << p.jacobian << "\"/>\n"
     << "  <size njmax=\"" << 300 + 120 * n << "\" nconmax=\"" << 60 + 40 * n << "\"/>\n"
     << "  <default>\n"
     << "    <joint limited=\"true\" damping=\"" << Num(constraint_motor ? 0.0 : p.motor_kv)
     << "\" armature=\"" << Num(p.armature) << "\" solreflimit=\"" << Num(p.joint_limit_timeconst)
     << " 1\"/>\n"
     << "    <motor ctrllimited=\"false\" gear=\"1\"/>\n"
     << "    <default class=\"robot\"><geom contype=\"1\" conaffinity=\"1\" condim=\"3\" "
        "friction=\""
     << Num(p.robot_friction) << " 0.005 0.0001\" solref=\"" << Num(p.robot_solref_timeconst) << " "
     << Num(p.robot_solref_dampratio) << "\""
     << (p.robot_margin != 0 ? " margin=\"" + Num(p.robot_margin) + "\"" : std::string())
     << "/></default>\n"
     << "    <default class=\"massonly\"><geom contype=\"0\" conaffinity=\"0\" "
        "group=\"3\"/></default>\n"
     << "    <default class=\"static\"><geom contype=\"" << kStaticBit << "\" conaffinity=\""
     << kBallBit << "\" condim=\"3\" friction=\"1 0.005 0.0001\" solref=\""
     << Num(p.robot_solref_timeconst) << " 1\""
     << (p.robot_margin != 0 ? " margin=\"" + Num(p.robot_margin) + "\"" : std::string())
     << "/></default>\n"
     << "  </default>\n"
     << "  <worldbody>\n"
     << "    <geom name=\"ground\" class=\"static\" type=\"plane\" size=\"0 0 1\"/>\n";

  if (scene.goals) {
    const double t = kGoalWallThickness;
    for (int side = -1; side <= 1; side += 2) {
      const std::string g = side > 0 ? "goalR_" : "goalL_";
      const double cx = side * (kHalfLength + kGoalDepth / 2);
      const double hz = kGoalHeight / 2;
      Box(os, g + "side1", {cx, kGoalWidth / 2 + t / 2, hz}, {kGoalDepth / 2, t / 2, hz}, "static");
      Box(os, g + "side2", {cx, -(kGoalWidth / 2 + t / 2), hz}, {kGoalDepth / 2, t / 2, hz},
          "static");
      Box(os, g + "back", {side * (kHalfLength + 0.58 + t / 2), 0, hz}, {t / 2, kGoalWidth / 2, hz},
          "static");
      Box(os, g + "roof", {cx, 0, kGoalHeight + t / 2}, {kGoalDepth / 2, kGoalWidth / 2 + t, t / 2},
          "static");
    }
    // border walls, 1 m x 1 m in section, 10 m behind the goal lines and 15 m beyond the sides
    Box(os, "wall_xp", {24.99 + 0.5, 0, 0.5}, {0.5, 25.5, 0.5}, "static");
    Box(os, "wall_xn", {-24.99 - 0.5, 0, 0.5}, {0.5, 25.5, 0.5}, "static");
    Box(os, "wall_yp", {0, 25 + 0.5, 0.5}, {25.5, 0.5, 0.5}, "static");
    Box(os, "wall_yn", {0, -25 - 0.5, 0.5}, {25.5, 0.5, 0.5}, "static");
  }

  // the ball: its contact parameters win over the other geom's (priority)
  os << "    <body name=\"ball\" pos=\"0 0 " << Num(kBallRadius) << "\">\n"
     << "      <freejoint name=\"ball\"/>\n"
     << "      <geom name=\"ball\" type=\"sphere\" size=\"" << Num(kBallRadius) << "\" mass=\""
     << Num(kBallMass) << "\" priority=\"1\" contype=\"" << kBallBit << "\" conaffinity=\""
     << (kStaticBit | kBallBit | (ball_ode ? 0u : 0x3fffffffu)) << "\" condim=\"3\" friction=\""
     << Num(p.ball_friction) << " 0.005 0.0001\" solref=\"" << Num(p.ball_solref_timeconst) << " "
     << Num(p.ball_solref_dampratio) << "\""
     << (p.ball_margin != 0 ? " margin=\"" + Num(p.ball_margin) + "\"" : std::string()) << "/>\n"
     << "    </body>\n";

  for (int r = 0; r < n; ++r) {
    const auto& d = robots[r];
    const std::string pre = RobotPrefix(r);
    // parking spot: a row behind the left goal, far from everything
    const Vec3 park(-20.0, -12.0 + 1.2 * r, d.SoleDepth() + 0.02);
    // children of each body, and the joint that moves each body
    std::vector<std::vector<int>> children(d.bodies.size());
    std::vector<int> joint_of(d.bodies.size(), -1);
    for (size_t b = 1; b < d.bodies.size(); ++b)
      children[d.bodies[b].parent].push_back(static_cast<int>(b));
    for (const auto& j : d.joints) joint_of[j.child] = j.id;
    auto emit = [&](auto&& self, int b, int depth) -> void {
      const auto& body = d.bodies[b];
      const std::string ind(4 + 2 * depth, ' ');
      const Vec3 rel = b == 0 ? park : Vec3(body.pos - d.bodies[body.parent].pos);
      os << ind << "<body name=\"" << pre << body.name << "\" pos=\"" << V3(rel) << "\">";
      if (b == 0) {
        os << "<freejoint name=\"" << pre << "root\"/>";
      } else if (joint_of[b] >= 0) {
        const auto& j = d.joints[joint_of[b]];
        os << "<joint name=\"" << pre << robot::EffectorName(j.id) << "\" type=\"hinge\" pos=\""
           << V3(j.anchor - body.pos) << "\" axis=\"" << V3(j.axis) << "\" range=\""
           << Num(DegToRad(j.min_deg)) << " " << Num(DegToRad(j.max_deg)) << "\"";
        if (constraint_motor) {
          // the ODE-like motor: a dof-friction row whose reference the world sets each sub-step
          os << " frictionloss=\"" << Num(p.motor_max_torque) << "\" solimpfriction=\""
             << Num(p.motor_constraint_solimp) << " " << Num(p.motor_constraint_solimp)
             << " 0.001 0.5 2\"";
        }
        os << "/>";
      }
      Geom(os, pre + body.name, body, r, n, !ball_ode);
      os << "\n";
      for (int c : children[b]) self(self, c, depth + 1);
      os << ind << "</body>\n";
    };
    emit(emit, 0, 0);
  }
  os << "  </worldbody>\n";
  if (ball_pairs) {
    // robot-ball contacts with their own parameters: explicit pairs, the dynamic ones excluded
    const double tc =
        p.ball_robot_solref_timeconst > 0 ? p.ball_robot_solref_timeconst : p.ball_solref_timeconst;
    const double dr =
        p.ball_robot_solref_dampratio > 0 ? p.ball_robot_solref_dampratio : p.ball_solref_dampratio;
    const double mu = p.ball_robot_friction > 0 ? p.ball_robot_friction : p.ball_friction;
    os << "  <contact>\n";
    for (int r = 0; r < n; ++r) {
      const std::string pre = RobotPrefix(r);
      for (const auto& b : robots[r].bodies) {
        if (!b.collider) continue;
        os << "    <exclude body1=\"ball\" body2=\"" << pre << b.name << "\"/>\n"
           << "    <pair geom1=\"ball\" geom2=\"" << pre << b.name << "\" condim=\"3\" friction=\""
           << Num(mu) << " " << Num(mu) << " 0.005 0.0001 0.0001\" solref=\"" << Num(tc) << " "
           << Num(dr) << "\"/>\n";
      }
    }
    os << "  </contact>\n";
  }
  os << "  <actuator>\n";
  for (int r = 0; r < n; ++r) {
    for (const auto& j : robots[r].joints) {
      const std::string name = RobotPrefix(r) + std::string(robot::EffectorName(j.id));
      os << "    <motor name=\"" << name << "\" joint=\"" << name << "\"/>\n";
    }
  }
  os << "  </actuator>\n</mujoco>\n";
  return os.str();
}

}  // namespace ksobi::sim
