#include "ksobi/server/vision.h"

#include <cmath>

namespace ksobi::server {

namespace {

// a world point in a team's view
net::Vec3d TeamView(const Vec3& p, bool right_team) {
  if (right_team) return {-p.x(), -p.y(), p.z()};
  return {p.x(), p.y(), p.z()};
}

}  // namespace

void SenseGroundTruth(const sim::Camera& cam, const Vec3& ball, bool right_team,
                      net::VisionPerception* v) {
  v->my_pos = TeamView(cam.pos, right_team);
  const Vec3 forward = cam.rot * Vec3(0, 1, 0);  // the head frame's +y
  const double heading = RadToDeg(std::atan2(forward.y(), forward.x()));
  v->my_orien = WrapDeg(right_team ? heading + 180.0 : heading);
  v->ball_pos = TeamView(ball, right_team);
}

}  // namespace ksobi::server
