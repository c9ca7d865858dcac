#include "ksobi/server/vision.h"

#include <cmath>

#include "ksobi/sim/field.h"

namespace ksobi::server {

const std::array<Landmark, 8>& Landmarks() {
  using namespace sim;
  const double gy = kGoalWidth / 2, gz = kGoalHeight;
  static const std::array<Landmark, 8> kLandmarks = {{
      {"F1L", Vec3(-kHalfLength, kHalfWidth, 0)},
      {"F2L", Vec3(-kHalfLength, -kHalfWidth, 0)},
      {"F1R", Vec3(kHalfLength, kHalfWidth, 0)},
      {"F2R", Vec3(kHalfLength, -kHalfWidth, 0)},
      {"G1L", Vec3(-kHalfLength, gy, gz)},
      {"G2L", Vec3(-kHalfLength, -gy, gz)},
      {"G1R", Vec3(kHalfLength, gy, gz)},
      {"G2R", Vec3(kHalfLength, -gy, gz)},
  }};
  return kLandmarks;
}

const std::array<FieldLine, 21>& FieldLines() {
  static const std::array<FieldLine, 21> kLines = [] {
    using namespace sim;
    std::array<FieldLine, 21> l;
    const double L = kHalfLength, W = kHalfWidth, px = L - kPenaltyLength, py = kPenaltyHalfWidth;
    int i = 0;
    l[i++] = {Vec3(0, -W, 0), Vec3(0, W, 0)};    // halfway
    l[i++] = {Vec3(-L, -W, 0), Vec3(-L, W, 0)};  // goal lines
    l[i++] = {Vec3(L, -W, 0), Vec3(L, W, 0)};
    l[i++] = {Vec3(-L, W, 0), Vec3(L, W, 0)};  // side lines
    l[i++] = {Vec3(-L, -W, 0), Vec3(L, -W, 0)};
    for (double s : {-1.0, 1.0}) {  // penalty areas
      l[i++] = {Vec3(s * px, -py, 0), Vec3(s * px, py, 0)};
      l[i++] = {Vec3(s * px, py, 0), Vec3(s * L, py, 0)};
      l[i++] = {Vec3(s * px, -py, 0), Vec3(s * L, -py, 0)};
    }
    for (int k = 0; k < 10; ++k) {  // centre circle as a 10-sided polygon
      const double a0 = 2 * kPi * k / 10, a1 = 2 * kPi * (k + 1) / 10;
      const double r = kCentreCircleRadius;
      l[i++] = {Vec3(r * std::cos(a0), r * std::sin(a0), 0),
                Vec3(r * std::cos(a1), r * std::sin(a1), 0)};
    }
    return l;
  }();
  return kLines;
}

Vec3 DrawCalibration(Rng& rng) {
  const double e = kCalibrationError;
  const double x = rng.Uniform(-e, e), y = rng.Uniform(-e, e), z = rng.Uniform(-e, e);
  return Vec3(x, y, z);
}

net::Polar ToPolar(const Vec3& c) {
  net::Polar p;
  p.distance = c.norm();
  p.azimuth_deg = WrapDeg(RadToDeg(std::atan2(c.y(), c.x())) - 90.0);
  p.elevation_deg = RadToDeg(std::atan2(c.z(), std::hypot(c.x(), c.y())));
  return p;
}

bool Visible(const net::Polar& p) {
  return p.distance >= kMinSeenDistance && std::abs(p.azimuth_deg) <= kViewHalfAngleDeg &&
         std::abs(p.elevation_deg) <= kViewHalfAngleDeg;
}

void AddNoise(net::Polar* p, Rng& rng) {
  p->distance += rng.Normal() * kDistanceNoise * p->distance / 100.0;
  p->azimuth_deg += rng.Normal() * kAzimuthNoiseDeg;
  p->elevation_deg += rng.Normal() * kElevationNoiseDeg;
}

bool ClipToView(Vec3* a, Vec3* b) {
  // inside when n . p >= 0 for the four planes through the camera centre
  const double t = std::tan(DegToRad(kViewHalfAngleDeg));
  const Vec3 normals[4] = {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(0, t, -1), Vec3(0, t, 1)};
  for (const Vec3& n : normals) {
    const double da = n.dot(*a), db = n.dot(*b);
    if (da < 0 && db < 0) return false;
    if (da >= 0 && db >= 0) continue;
    const Vec3 cut = *a + (*b - *a) * (da / (da - db));
    if (da < 0)
      *a = cut;
    else
      *b = cut;
  }
  return true;
}

namespace {

// a world point in a team's view
net::Vec3d TeamView(const Vec3& p, bool right_team) {
  if (right_team) return {-p.x(), -p.y(), p.z()};
  return {p.x(), p.y(), p.z()};
}

}  // namespace

void SenseGroundTruth(const Camera& cam, const Vec3& ball, bool right_team,
                      net::VisionPerception* v) {
  v->my_pos = TeamView(cam.pos, right_team);
  const Vec3 forward = cam.rot * Vec3(0, 1, 0);  // the head frame's +y
  const double heading = RadToDeg(std::atan2(forward.y(), forward.x()));
  v->my_orien = WrapDeg(right_team ? heading + 180.0 : heading);
  v->ball_pos = TeamView(ball, right_team);
}

}  // namespace ksobi::server
