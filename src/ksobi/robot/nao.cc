#include "ksobi/robot/nao.h"

#include "ksobi/common/error.h"

namespace ksobi::robot {

int NaoDescription::FindBody(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

double NaoDescription::TotalMass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

double NaoDescription::SoleDepth() const {
  const auto& foot = bodies[FindBody("lfoot")];
  return -(foot.pos.z() - foot.size.z() / 2);
}

JointArray<double> NaoDescription::StandingPose() const {
  JointArray<double> q{};
  q[kLae1] = -90.0;
  q[kRae1] = -90.0;
  return q;
}

NaoTypeParams NaoTypeParamsFor(int type) {
  NaoTypeParams p;
  switch (type) {
    case 0:
      break;
    case 1:
      p.thigh_rel_hip2_z = -0.05832;
      p.ankle_rel_shank_z = -0.07332;
      p.elbow_rel_upper_arm_y = 0.10664;
      break;
    case 2:
      p.ankle_pitch_speed = 8.80667;
      p.ankle_roll_speed = 3.47234;
      break;
    case 3:
      p.hip1_rel_torso_x = 0.072954143;
      p.thigh_rel_hip2_z = -0.067868424;
      p.ankle_rel_shank_z = -0.082868424;
      p.elbow_rel_upper_arm_y = 0.125736848;
      break;
    case 4:
      p.toes = true;
      break;
    default:
      throw InputError("robot type", 0,
                       "unknown NAO type " + std::to_string(type) + " (expected 0..4)");
  }
  return p;
}

NaoDescription MakeNao(int type) {
  NaoDescription d;
  d.type = type;
  d.params = NaoTypeParamsFor(type);
  const NaoTypeParams& p = d.params;

  auto add = [&](const std::string& name, int parent, Shape shape, Vec3 size, double mass, Vec3 rel,
                 bool collider) {
    const Vec3 base = parent < 0 ? Vec3::Zero() : d.bodies[parent].pos;
    d.bodies.push_back({name, parent, shape, size, mass, base + rel, collider});
    return static_cast<int>(d.bodies.size()) - 1;
  };
  auto joint = [&](int id, int child, Vec3 anchor, Vec3 axis, double lo, double hi,
                   double speed = kJointMaxSpeed) {
    d.joints.push_back({id, child, anchor, axis.normalized(), lo, hi, speed});
  };

  // torso, neck and head
  const int torso = add("torso", -1, Shape::kBox, {0.1, 0.1, 0.18}, 1.2171, Vec3::Zero(), true);
  const int neck = add("neck", torso, Shape::kCapsule, {0.015, 0.08, 0}, 0.05, {0, 0, 0.09}, true);
  const int head = add("head", neck, Shape::kSphere, {0.065, 0, 0}, 0.35, {0, 0, 0.065}, true);
  joint(kHe1, neck, {0, 0, 0.09}, {0, 0, 1}, -120, 120);
  joint(kHe2, head, {0, 0, 0.15}, {1, 0, 0}, -45, 45);

  // arms: left first (s = -1), then right (s = +1), joints in JointId order
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1.0 : 1.0;
    const std::string n = side == 0 ? "l" : "r";
    const int base = side == 0 ? kLae1 : kRae1;
    const int sh = add(n + "shoulder", torso, Shape::kSphere, {0.01, 0, 0}, 0.07,
                       {0.098 * s, 0, 0.075}, false);
    const int ua =
        add(n + "upperarm", sh, Shape::kBox, {0.07, 0.08, 0.06}, 0.15, {0.01 * s, 0.02, 0}, true);
    const int el = add(n + "elbow", ua, Shape::kSphere, {0.01, 0, 0}, 0.035,
                       {-0.01 * s, p.elbow_rel_upper_arm_y, 0.009}, false);
    const int la =
        add(n + "lowerarm", el, Shape::kBox, {0.05, 0.11, 0.05}, 0.2, {0, 0.05, 0}, true);
    const Vec3 shoulder_c = d.bodies[sh].pos;
    const Vec3 elbow_c = d.bodies[el].pos;
    joint(base + 0, sh, shoulder_c, {1, 0, 0}, -120, 120);
    if (side == 0)
      joint(base + 1, ua, shoulder_c, {0, 0, 1}, -1, 95);
    else
      joint(base + 1, ua, shoulder_c, {0, 0, 1}, -95, 1);
    joint(base + 2, el, elbow_c, {0, 1, 0}, -120, 120);
    if (side == 0)
      joint(base + 3, la, elbow_c, {0, 0, 1}, -90, 1);
    else
      joint(base + 3, la, elbow_c, {0, 0, 1}, -1, 90);
  }

  // legs
  std::vector<int> feet;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1.0 : 1.0;
    const bool left = side == 0;
    const std::string n = left ? "l" : "r";
    const int base = left ? kLle1 : kRle1;
    const int hip1 = add(n + "hip1", torso, Shape::kSphere, {0.01, 0, 0}, 0.09,
                         {p.hip1_rel_torso_x * s, -0.01, -0.115}, false);
    const int hip2 =
        add(n + "hip2", hip1, Shape::kSphere, {0.01, 0, 0}, 0.125, Vec3::Zero(), false);
    const int thigh = add(n + "thigh", hip2, Shape::kBox, {0.07, 0.07, 0.14}, 0.275,
                          {0, 0.01, p.thigh_rel_hip2_z}, true);
    const int shank =
        add(n + "shank", thigh, Shape::kBox, {0.08, 0.07, 0.11}, 0.225, {0, 0.005, -0.125}, true);
    const int ankle = add(n + "ankle", shank, Shape::kSphere, {0.01, 0, 0}, 0.125,
                          {0, -0.01, p.ankle_rel_shank_z}, false);
    int foot;
    if (!p.toes) {
      foot = add(n + "foot", ankle, Shape::kBox, {0.08, 0.16, 0.02}, 0.2, {0, 0.03, -0.04}, true);
    } else {
      const double len = 0.16 - kToeLength;
      foot = add(n + "foot", ankle, Shape::kBox, {0.08, len, 0.02},
                 0.2 * (1 - kToeLength / 0.16 / 2), {0, len / 2 - 0.05, -0.04}, true);
    }
    feet.push_back(foot);
    const Vec3 hip_c = d.bodies[hip1].pos;
    const Vec3 knee = d.bodies[shank].pos + Vec3(0, -0.01, 0.045);
    const Vec3 ankle_c = d.bodies[ankle].pos;
    const Vec3 roll_anchor = d.bodies[foot].pos + Vec3(0, -0.03, 0.035);
    if (left)
      joint(base + 0, hip1, hip_c, {-0.7071, 0, -0.7071}, -90, 1);
    else
      joint(base + 0, hip1, hip_c, {-0.7071, 0, 0.7071}, -90, 1);
    if (left)
      joint(base + 1, hip2, hip_c, {0, 1, 0}, -25, 45);
    else
      joint(base + 1, hip2, hip_c, {0, 1, 0}, -45, 25);
    joint(base + 2, thigh, hip_c, {1, 0, 0}, -25, 100);
    joint(base + 3, shank, knee, {1, 0, 0}, -130, 1);
    joint(base + 4, ankle, ankle_c, {1, 0, 0}, -45, 75, p.ankle_pitch_speed);
    if (left)
      joint(base + 5, foot, roll_anchor, {0, 1, 0}, -45, 25, p.ankle_roll_speed);
    else
      joint(base + 5, foot, roll_anchor, {0, 1, 0}, -25, 45, p.ankle_roll_speed);
  }

  if (p.toes) {
    for (int side = 0; side < 2; ++side) {
      const std::string n = side == 0 ? "l" : "r";
      const int foot = feet[side];
      const int toe = add(n + "toe", foot, Shape::kBox, {0.08, kToeLength, 0.01},
                          0.2 - d.bodies[foot].mass, {0, 0.08, -0.005}, true);
      const Vec3 anchor = d.bodies[toe].pos + Vec3(0, -kToeLength / 2, -0.005);
      joint(side == 0 ? kLle7 : kRle7, toe, anchor, {1, 0, 0}, -1, 70);
    }
  }
  return d;
}

}  // namespace ksobi::robot
