#pragma once
/// The server's side of the See perceptor that needs the protocol's structs: rcssserver3d's
/// ground-truth options. The geometry and noise of what a camera sees are sim/vision.h's.

#include "ksobi/net/messages.h"
#include "ksobi/sim/vision.h"

namespace ksobi::server {

/// rcssserver3d's ground-truth options of the vision perceptor (setSenseMyPos,
/// setSenseMyOrien, setSenseBallPos; measured on 0.7.3, docs/server.md): sets v's mypos to
/// the camera's (head centre's) position, myorien to the heading of the head's forward axis
/// (0 = towards the opponent goal, counter-clockwise, (-180, 180]) and ballpos to the ball
/// centre, exact, in the team's view (the right team's turned by 180 deg about z).
void SenseGroundTruth(const sim::Camera& cam, const Vec3& ball, bool right_team,
                      net::VisionPerception* v);

}  // namespace ksobi::server
