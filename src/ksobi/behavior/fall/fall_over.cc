#include "ksobi/behavior/fall/fall_over.h"

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

robot::JointArray<double> FallOverPose(const robot::NaoDescription& nao, FallState side) {
  using namespace robot;
  JointArray<double> q = nao.StandingPose();
  switch (side) {
    case FallState::kFront:  // ankles pitched (+): the legs lean forward once the feet land flat
      q[kLle5] = q[kRle5] = kFallAnklePitchDeg;
      break;
    case FallState::kBack:  // legs swung forward (+ hip pitch): the mass behind the feet
      q[kLle3] = q[kRle3] = kFallHipPitchDeg;
      break;
    case FallState::kLeft:  // legs out to the right (- hip roll), the ankles rolled with them
      q[kLle2] = q[kRle2] = -kFallHipRollDeg;
      q[kLle6] = q[kRle6] = -kFallAnkleRollDeg;
      break;
    case FallState::kRight:
      q[kLle2] = q[kRle2] = kFallHipRollDeg;
      q[kLle6] = q[kRle6] = kFallAnkleRollDeg;
      break;
    case FallState::kStanding:
      throw InputError("FallOverPose: a side to fall on (front, back, left, right)");
  }
  return q;
}

int FallOver(sim::Simulator& world, int robot, FallState side, double x, double y,
             double heading_deg, bool noise, skill::Executor* exec, FallDetector* detector,
             double timeout, const robot::JointArray<double>* offset_deg) {
  const robot::NaoDescription& nao = world.description(robot);
  robot::JointArray<double> pose = FallOverPose(nao, side);
  if (offset_deg) {
    for (int j = 0; j < nao.num_joints(); ++j)
      pose[j] = skill::ClampToRange(nao.joints[j], pose[j] + (*offset_deg)[j]);
  }
  int cycles = skill::PlaceInPose(world, robot, pose, x, y, heading_deg);
  if (noise) world.PlaceRobot(robot, x, y, heading_deg, true);
  world.SetPlayMode(sim::PlayMode::kPlayOn);
  exec->SetTargets(pose);
  detector->Reset();
  robot::JointArray<double> command{};
  const int n = nao.num_joints();
  int still = 0;
  for (int i = 0, end = sim::CyclesIn(timeout); i < end && !world.fault().active; ++i) {
    exec->Cycle(world.perception(robot).joint_deg, &command);
    for (int j = 0; j < n; ++j) world.SetJointVelocity(robot, j, command[j]);
    world.Step();
    ++cycles;
    const sim::Perception& p = world.perception(robot);
    detector->Update(p.acc, p.gyro);
    still = detector->fallen() && detector->still() ? still + 1 : 0;
    if (still >= kStillCycles) break;
  }
  return cycles;
}

}  // namespace ksobi::behavior
