#pragma once
/// One camera's See of a scene (the landmarks, the ball, the robots, the lines), in the real
/// server's order of noise draws: the one loop behind the embedded world's cameras
/// (Perception::vision) and ksobi serve's See perceptor.

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "ksobi/sim/vision.h"

namespace ksobi::sim {

/// A robot as cameras see it: its team's name, its number and the world places of its parts
/// (kSeenParts order; `has` false for a part the robot lacks).
struct VisibleRobot {
  std::string_view team;
  int unum = 0;
  std::array<Vec3, 5> parts{};
  std::array<bool, 5> has{};
};

/// Appends what `cam` sees: the landmarks in view, the ball (if in view), each robot with a
/// part in view (its parts in view; the seer's own robot too, as the server sends it) and the
/// lines' parts in view, drawing the noise in that order.
void SeeScene(const Camera& cam, const Vec3& ball, std::span<const VisibleRobot> robots, Rng& rng,
              std::vector<SeenObject>* landmarks, std::optional<Polar>* seen_ball,
              std::vector<SeenPlayer>* players, std::vector<SeenLine>* lines);

}  // namespace ksobi::sim
