#pragma once
/// SimSpark's RestrictedVisionPerceptor (simspark-domain.md 5.3): what a robot's camera
/// sees, as polar coordinates in the head frame (x right, y forward, z up), restricted to
/// the 120 x 120 degree view cone, with the seeded noise of the real server. Pure geometry:
/// the caller gives poses, the functions fill the See's parts (common/seen.h). The embedded
/// world (Perception::vision) and ksobi serve (its See perceptor) both see through these.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/common/rng.h"
#include "ksobi/common/seen.h"

namespace ksobi::sim {

inline constexpr double kViewHalfAngleDeg = 60.0;  ///< cone 120 x 120 deg
inline constexpr double kMinSeenDistance = 0.1;    ///< m, closer objects are dropped
inline constexpr double kDistanceNoise = 0.0965;   ///< sigma, percent of the distance
inline constexpr double kAzimuthNoiseDeg = 0.1480;
inline constexpr double kElevationNoiseDeg = 0.1225;
inline constexpr double kCalibrationError = 0.005;  ///< m, half-width per axis

/// What the camera saw in one cycle (the See perceptor without the ground-truth options).
struct Vision {
  std::vector<SeenObject> landmarks;  ///< flags and goal posts
  std::optional<Polar> ball;          ///< B
  std::vector<SeenPlayer> players;    ///< every robot with a part in view, the seer's own too
  std::vector<SeenLine> lines;
  /// Empties every part, keeping the vectors' capacity.
  void Clear() {
    landmarks.clear();
    ball.reset();
    players.clear();
    lines.clear();
  }
};

/// The parts of a robot that others see, by their See names (and the robot bodies' names).
inline constexpr std::string_view kSeenParts[5] = {"head", "rlowerarm", "llowerarm", "rfoot",
                                                   "lfoot"};
/// The team names under which the embedded world's robots see each other, by sim::Team
/// (none, left, right).
inline constexpr std::string_view kEmbeddedTeamNames[3] = {"", "left", "right"};
/// SimSpark sends vision every 3rd cycle.
inline constexpr int kVisionEveryCycles = 3;

/// A landmark: corner flag or goal-post top, world frame.
struct Landmark {
  std::string_view name;
  Vec3 pos;
};
/// F1L F2L F1R F2R G1L G2L G1R G2R.
const std::array<Landmark, 8>& Landmarks();
/// The landmark of that name, nullptr if none.
const Landmark* FindLandmark(std::string_view name);

/// A field-line segment on z = 0, world frame.
struct FieldLine {
  Vec3 a, b;
};
/// The 21 lines: halfway, goal lines, side lines, penalty areas, centre circle (10 sides).
const std::array<FieldLine, 21>& FieldLines();

/// The camera: the head's pose and the robot's fixed calibration error.
struct Camera {
  Vec3 pos = Vec3::Zero();          ///< head centre, world
  Quat rot = Quat::Identity();      ///< head frame in the world
  Vec3 calibration = Vec3::Zero();  ///< m, added to every relative position
  /// A point in the camera frame (calibration error included).
  Vec3 ToCamera(const Vec3& world) const { return rot.conjugate() * (world - pos) + calibration; }
};

/// Draws a robot's calibration error (uniform in +/-kCalibrationError per axis).
Vec3 DrawCalibration(Rng& rng);

/// Polar coordinates of a camera-frame point, without noise.
Polar ToPolar(const Vec3& cam);
/// Inside the view cone (|azimuth|, |elevation| <= 60 deg) and not closer than 0.1 m.
bool Visible(const Polar& p);
/// Adds the per-observation noise.
void AddNoise(Polar* p, Rng& rng);
/// Clips a camera-frame segment to the view frustum (planes |x| <= y tan 60, |z| <= y tan 60).
/// False when nothing of it is inside.
bool ClipToView(Vec3* a, Vec3* b);

/// A world point as the camera sees it, with the per-observation noise; false (and nothing
/// drawn) when it is out of view.
bool SeePoint(const Camera& cam, const Vec3& world_pos, Rng& rng, Polar* out);
/// The field lines' parts in view (clipped, then noise at both ends), appended to *out.
void SeeLines(const Camera& cam, Rng& rng, std::vector<SeenLine>* out);
/// A polar observation as a camera-frame point (the inverse of ToPolar).
Vec3 FromPolar(const Polar& p);

}  // namespace ksobi::sim
