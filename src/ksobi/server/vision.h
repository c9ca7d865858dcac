#pragma once
/// SimSpark's RestrictedVisionPerceptor (simspark-domain.md 5.3): what a robot's camera
/// sees, as polar coordinates in the head frame (x right, y forward, z up), restricted to
/// the 120 x 120 degree view cone, with the seeded noise of the real server. Pure geometry:
/// the caller gives poses, the functions fill net's See structs.

#include <array>
#include <string_view>

#include "ksobi/common/geometry.h"
#include "ksobi/common/rng.h"
#include "ksobi/net/messages.h"

namespace ksobi::server {

inline constexpr double kViewHalfAngleDeg = 60.0;  ///< cone 120 x 120 deg
inline constexpr double kMinSeenDistance = 0.1;    ///< m, closer objects are dropped
inline constexpr double kDistanceNoise = 0.0965;   ///< sigma, percent of the distance
inline constexpr double kAzimuthNoiseDeg = 0.1480;
inline constexpr double kElevationNoiseDeg = 0.1225;
inline constexpr double kCalibrationError = 0.005;  ///< m, half-width per axis

/// A landmark: corner flag or goal-post top, world frame.
struct Landmark {
  std::string_view name;
  Vec3 pos;
};
/// F1L F2L F1R F2R G1L G2L G1R G2R.
const std::array<Landmark, 8>& Landmarks();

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
net::Polar ToPolar(const Vec3& cam);
/// Inside the view cone (|azimuth|, |elevation| <= 60 deg) and not closer than 0.1 m.
bool Visible(const net::Polar& p);
/// Adds the per-observation noise.
void AddNoise(net::Polar* p, Rng& rng);
/// Clips a camera-frame segment to the view frustum (planes |x| <= y tan 60, |z| <= y tan 60).
/// False when nothing of it is inside.
bool ClipToView(Vec3* a, Vec3* b);

/// rcssserver3d's ground-truth options of the vision perceptor (setSenseMyPos,
/// setSenseMyOrien, setSenseBallPos; measured on 0.7.3, docs/server.md): sets v's mypos to
/// the camera's (head centre's) position, myorien to the heading of the head's forward axis
/// (0 = towards the opponent goal, counter-clockwise, (-180, 180]) and ballpos to the ball
/// centre, exact, in the team's view (the right team's turned by 180 deg about z).
void SenseGroundTruth(const Camera& cam, const Vec3& ball, bool right_team,
                      net::VisionPerception* v);

}  // namespace ksobi::server
