#pragma once
/// The ranges a trainer command's values must lie in before `ksobi serve` applies them.
/// NaN and inf are refused by the parser; values that are finite but absurd (a ball at
/// 1e308 m, a time of -1 s, a rotation of 1e308 deg) would make the physics fault and reset
/// the match, or send agents a 310-digit game time. They are refused the same way: the
/// command is dropped with a reason, the game goes on.

#include <string>

#include "ksobi/net/monitor.h"

namespace ksobi::server {

/// The world box a trainer may put the ball or a robot in: the field with a margin.
inline constexpr double kTrainerMaxAbsX = 20.0;         ///< m (the field's half length is 15)
inline constexpr double kTrainerMaxAbsY = 15.0;         ///< m (the half width is 10)
inline constexpr double kTrainerMinZ = -0.1;            ///< m
inline constexpr double kTrainerMaxZ = 10.0;            ///< m
inline constexpr double kTrainerMaxSpeed = 50.0;        ///< m/s of a ball given a velocity
inline constexpr double kTrainerMaxAbsRotDeg = 3600.0;  ///< deg of a move's yaw
inline constexpr double kTrainerMaxTime = 86400.0;      ///< s of (time T): one day
inline constexpr int kTrainerMaxScore = 1000;

/// "" if `c` may be applied, else why not ("ball: pos x 1e+308 outside [-20, 20] m").
std::string CheckTrainerCommand(const net::TrainerCommand& c);

}  // namespace ksobi::server
