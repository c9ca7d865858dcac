#pragma once
/// Runs one skill on one robot of a world: start pose relative to the ball, settle while
/// standing, run the skill with its executor, simulate until the ball stops. (The kick
/// episode with fitness and failure reasons builds on this in the task layer.)

#include <ostream>

#include "ksobi/sim/simulator.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::skill {

/// s a placed robot stands before its skill starts, by default everywhere (runs, kick and
/// kickoff episodes, observation). A robot placed by the trainer rocks on its feet for
/// about 2 s; a skill started sooner depends on the rocking phase (a kick optimized after
/// a 1 s settle fell in every trial when started 0.2 s later). 3 s is also the league's
/// kick optimizers' value. See docs/physics.md.
inline constexpr double kDefaultSettle = 3.0;

struct RunOptions {
  double settle = kDefaultSettle;  ///< s standing in the start pose before the skill
  bool slot = false;               ///< FC Portugal slot executor instead of the keyframe executor
  double max_time = 15.0;          ///< s after the skill starts
  bool use_metadata_start = true;  ///< start pose from the skill's "start_pose" metadata
  double dx = -0.2, dy = 0,
         yaw = 0;  ///< else: torso offset from the ball (m, m, deg; 0 = facing +x)
  std::ostream* record =
      nullptr;  ///< CSV: time, measured angles (perceptor names), targets, commands
};

struct RunResult {
  bool fell = false;
  double fell_at = -1;         ///< s after the skill started
  Vec3 ball = Vec3::Zero();    ///< final ball position
  double ball_max_height = 0;  ///< m above resting height
  double duration = 0;         ///< s simulated after the skill started
  bool fault = false;
  std::string fault_what;
};

/// The skill's first absolute pose: its first keyframe's absolute targets, the standing pose
/// for the joints it leaves relative.
robot::JointArray<double> FirstPose(const Skill& s, const robot::NaoDescription& nao);

/// s a world that cannot set joint angles (rcssserver3d) drives a robot into its start pose,
/// away from its start, before it is moved there (PlaceInPose).
inline constexpr double kPoseTime = 1.0;
/// m behind its start (along -x) where such a robot takes its pose, away from the ball.
inline constexpr double kPoseDistance = 1.5;

/// Puts `robot` in `pose` at (x, y) facing `yaw_deg`, velocities zeroed. A world that sets
/// joint angles does so (SetJointAngles, then PlaceRobot; no cycle passes). On one that
/// cannot (the real server), the robot is moved kPoseDistance behind its start, drives its
/// joints to `pose` there for kPoseTime (its other robots get no commands), and is then
/// moved to its start in that pose: a robot driving into, say, a plant pose next to the ball
/// would otherwise push the ball. Returns the cycles it stepped (0 or sim::CyclesIn(kPoseTime)).
int PlaceInPose(sim::Simulator& w, int robot, const robot::JointArray<double>& pose, double x,
                double y, double yaw_deg);

/// Runs `s` on robot `robot` of `world` with the ball at the centre spot. The robot starts
/// in the skill's first absolute pose (standing pose elsewhere). Throws InputError if the
/// skill does not validate for the robot.
RunResult RunSkill(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
                   const Skill& s, const RunOptions& options = {});

}  // namespace ksobi::skill
