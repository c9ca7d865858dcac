#include "ksobi/sim/vision.h"

#include <cmath>
#include <string>
#include <utility>

#include "ksobi/sim/field.h"
#include "ksobi/sim/see.h"

namespace ksobi::sim {

const std::array<Landmark, 8>& Landmarks() {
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

Polar ToPolar(const Vec3& c) {
  Polar p;
  p.distance = c.norm();
  p.azimuth_deg = WrapDeg(RadToDeg(std::atan2(c.y(), c.x())) - 90.0);
  p.elevation_deg = RadToDeg(std::atan2(c.z(), std::hypot(c.x(), c.y())));
  return p;
}

bool Visible(const Polar& p) {
  return p.distance >= kMinSeenDistance && std::abs(p.azimuth_deg) <= kViewHalfAngleDeg &&
         std::abs(p.elevation_deg) <= kViewHalfAngleDeg;
}

void AddNoise(Polar* p, Rng& rng) {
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

const Landmark* FindLandmark(std::string_view name) {
  for (const Landmark& l : Landmarks())
    if (l.name == name) return &l;
  return nullptr;
}

bool SeePoint(const Camera& cam, const Vec3& world_pos, Rng& rng, Polar* out) {
  *out = ToPolar(cam.ToCamera(world_pos));
  if (!Visible(*out)) return false;
  AddNoise(out, rng);
  return true;
}

void SeeLines(const Camera& cam, Rng& rng, std::vector<SeenLine>* out) {
  for (const FieldLine& l : FieldLines()) {
    Vec3 c0 = cam.ToCamera(l.a), c1 = cam.ToCamera(l.b);
    if (!ClipToView(&c0, &c1)) continue;
    SeenLine seen{ToPolar(c0), ToPolar(c1)};
    AddNoise(&seen.begin, rng);
    AddNoise(&seen.end, rng);
    out->push_back(seen);
  }
}

Vec3 FromPolar(const Polar& p) {
  // azimuth 0 is the camera's +y; positive to the left (towards -x)
  const double az = DegToRad(p.azimuth_deg + 90.0), el = DegToRad(p.elevation_deg);
  const double h = p.distance * std::cos(el);
  return Vec3(h * std::cos(az), h * std::sin(az), p.distance * std::sin(el));
}

void SeeScene(const Camera& cam, const Vec3& ball, std::span<const VisibleRobot> robots, Rng& rng,
              std::vector<SeenObject>* landmarks, std::optional<Polar>* seen_ball,
              std::vector<SeenPlayer>* players, std::vector<SeenLine>* lines) {
  Polar pol;
  for (const Landmark& l : Landmarks())
    if (SeePoint(cam, l.pos, rng, &pol)) landmarks->push_back({std::string(l.name), pol});
  if (SeePoint(cam, ball, rng, &pol)) *seen_ball = pol;
  for (const VisibleRobot& r : robots) {
    SeenPlayer player;
    for (int k = 0; k < 5; ++k) {
      if (r.has[k] && SeePoint(cam, r.parts[k], rng, &pol))
        player.parts.push_back({std::string(kSeenParts[k]), pol});
    }
    if (player.parts.empty()) continue;
    player.team = r.team;
    player.id = r.unum;
    players->push_back(std::move(player));
  }
  SeeLines(cam, rng, lines);
}

}  // namespace ksobi::sim
