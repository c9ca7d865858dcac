#pragma once
/// The RoboCup 3D field, ball and goals (naosoccersim.rb, soccer.rsg, goal.rsg).
/// World frame: origin at the centre spot, z up, +x towards the right team's goal
/// (the left team attacks +x). Metres, kilograms.

#include <cmath>

namespace ksobi::sim {

inline constexpr double kFieldLength = 30.0;
inline constexpr double kFieldWidth = 20.0;
inline constexpr double kHalfLength = kFieldLength / 2;  ///< goal lines at x = +/-15
inline constexpr double kHalfWidth = kFieldWidth / 2;    ///< side lines at y = +/-10
inline constexpr double kGoalWidth = 2.1;                ///< posts at y = +/-1.05
inline constexpr double kGoalDepth = 0.6;
inline constexpr double kGoalHeight = 0.8;
inline constexpr double kGoalWallThickness = 0.04;
inline constexpr double kCentreCircleRadius = 2.0;  ///< = FreeKickDistance
inline constexpr double kFreeKickMoveDist = 2.5;
inline constexpr double kBallRadius = 0.042;
inline constexpr double kBallMass = 0.026;
inline constexpr double kBallLinearDrag = 0.01;      ///< N per m/s
inline constexpr double kBallAngularDrag = 0.00005;  ///< N m per rad/s
inline constexpr double kGravity = 9.81;
inline constexpr double kCycle = 0.02;  ///< s of simulated time per agent cycle
/// The number of whole agent cycles in `seconds` (rounded to the nearest).
inline int CyclesIn(double seconds) { return static_cast<int>(std::lround(seconds / kCycle)); }
inline constexpr double kPenaltyLength = 1.8;
inline constexpr double kPenaltyHalfWidth = 3.0;
/// Ball out when its centre is at |x| >= kOutX or |y| >= kOutY (1 mm margin).
inline constexpr double kOutX = 15.043;
inline constexpr double kOutY = 10.043;
/// Goal sensor: the ball centre past the goal line within |y| <= 1.05, z <= 0.842.
inline constexpr double kGoalSensorTop = 0.842;

}  // namespace ksobi::sim
