#pragma once
/// Making a robot fall to a chosen side in any world, by commands only (no trainer pose of the
/// torso): the robot is placed upright in a pose whose feet are off to the other side of its
/// centre of mass (FallOverPose), holds it and topples. The get-up episode and the tests
/// start from there.

#include "ksobi/behavior/fall/fall.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/executor.h"

namespace ksobi::behavior {

/// deg: the hip pitch, ankle pitch, hip roll and ankle roll of FallOverPose (the ankle roll
/// topples every varied side fall; with the hip roll alone about one in eight stayed up).
inline constexpr double kFallHipPitchDeg = 40;
inline constexpr double kFallAnklePitchDeg = 40;
inline constexpr double kFallHipRollDeg = 25;
inline constexpr double kFallAnkleRollDeg = 20;
/// cycles the detector must say "fallen and still" before FallOver returns.
inline constexpr int kStillCycles = 10;

/// deg: a pose that, placed upright and held, topples the robot onto `side` (not kStanding).
robot::JointArray<double> FallOverPose(const robot::NaoDescription& nao, FallState side);

/// Places robot `robot` at (x, y) facing heading_deg in FallOverPose(side) (with the world's
/// beam noise if `noise`), play mode PlayOn, and holds the pose through `exec` while `detector`
/// (updated every cycle from the perceptors) waits for it to lie still, at most `timeout` s.
/// Returns the cycles stepped. The side it lies on is detector->state() (a fall may roll).
/// `offset_deg` (may be null) is added to the pose (then clamped to the joint ranges): seeded
/// variations of the fall.
int FallOver(sim::Simulator& world, int robot, FallState side, double x, double y,
             double heading_deg, bool noise, skill::Executor* exec, FallDetector* detector,
             double timeout = 3.0, const robot::JointArray<double>* offset_deg = nullptr);

}  // namespace ksobi::behavior
