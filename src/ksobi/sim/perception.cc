#include "ksobi/sim/perception.h"

#include <algorithm>
#include <cmath>

namespace ksobi::sim {

double Heading(const Quat& torso_rot) {
  // the robot's forward axis is its model +y
  const Vec3 fwd = torso_rot * Vec3::UnitY();
  return RadToDeg(std::atan2(fwd.y(), fwd.x()));
}

double TiltDeg(const Quat& torso_rot) {
  const Vec3 up = torso_rot * Vec3::UnitZ();
  return RadToDeg(std::acos(std::clamp(up.z(), -1.0, 1.0)));
}

bool Fallen(const Perception& p, double tilt_deg, double height) {
  return TiltDeg(p.torso_rot) > tilt_deg || p.torso_pos.z() < height;
}

}  // namespace ksobi::sim
