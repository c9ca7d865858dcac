#pragma once
/// What a robot's camera reports (simspark-domain.md 5.3, the See perceptor): polar
/// coordinates relative to the head, in its frame (x right, y forward, z up), of the
/// landmarks, the ball, other robots' parts and field-line segments. Plain data shared by the
/// protocol codecs (net, which spells them on the wire) and the worlds (sim, which make them).

#include <optional>
#include <string>
#include <vector>

namespace ksobi {

/// (pol D THETA PHI): polar coordinates relative to the head, in its frame.
struct Polar {
  double distance = 0;       ///< m
  double azimuth_deg = 0;    ///< deg, 0 straight ahead, positive to the left
  double elevation_deg = 0;  ///< deg, positive up

  bool operator==(const Polar&) const = default;
};

/// (NAME (pol D THETA PHI)): a landmark (F1L.., G1L..) or the ball (B).
struct SeenObject {
  std::string name;
  Polar pol;

  bool operator==(const SeenObject&) const = default;
};

/// (PART (pol D THETA PHI)) of a seen robot: head, rlowerarm, llowerarm, rfoot, lfoot.
struct SeenBodyPart {
  std::string name;
  Polar pol;

  bool operator==(const SeenBodyPart&) const = default;
};

/// (P (team NAME) (id UNUM) (PART (pol ...)) ...).
struct SeenPlayer {
  std::string team;
  int id = 0;
  std::vector<SeenBodyPart> parts;

  bool operator==(const SeenPlayer&) const = default;
};

/// (L (pol ...) (pol ...)): a visible field-line segment.
struct SeenLine {
  Polar begin;
  Polar end;

  bool operator==(const SeenLine&) const = default;
};

}  // namespace ksobi
