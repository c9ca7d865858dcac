#pragma once
/// `skill run`: one skill on one robot of a world, set up by the episode helper (episode.h:
/// start pose relative to the ball, settle while standing, start the skill on its executor),
/// simulated until the ball stops. (The kick episode with fitness and failure reasons is
/// task::KickTask, on the same helper.)

#include <ostream>
#include <string>

#include "ksobi/sim/simulator.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::skill {

struct RunOptions {
  double settle = kDefaultSettle;  ///< s standing in the start pose before the skill
  ExecutorKind executor = ExecutorKind::kKeyframe;  ///< the executor that runs the skill
  double max_time = 15.0;                           ///< s after the skill starts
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

/// Runs `s` on robot `robot` of `world` with the ball at the centre spot. The robot starts
/// in the skill's first absolute pose (standing pose elsewhere). Throws InputError if the
/// skill does not validate for the robot.
RunResult RunSkill(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
                   const Skill& s, const RunOptions& options = {});

}  // namespace ksobi::skill
