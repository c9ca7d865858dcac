#pragma once
/// Generates the MJCF text of a scene from the robot descriptions (no hand-kept MJCF).

#include <string>
#include <vector>

#include "ksobi/robot/nao.h"
#include "ksobi/sim/scene.h"

namespace ksobi::sim {

/// Name prefix of robot i's bodies, joints, geoms and actuators: "r<i>_".
std::string RobotPrefix(int robot);

/// The MJCF of the whole scene: ground, goals and border walls, ball, robots (each at a
/// parking spot off the field, in the construction pose), one motor per joint, and
/// collision bits that switch off collisions inside a robot but keep them between robots.
std::string BuildMjcf(const SceneConfig& scene, const std::vector<robot::NaoDescription>& robots);

}  // namespace ksobi::sim
