#pragma once
/// One robot's part of an episode: placed in its skill's first pose, holding that pose while
/// it settles, then running the skill on an Executor. The one sequence behind `skill run`
/// (RunSkill), the live teacher (sampling::LiveTeacher) and the kick and kick-off tasks.
/// The episode sets the robot's joint velocities; the caller places the ball, sets the play
/// mode, steps the world (Cycle and Settle step it for a one-robot episode) and judges.

#include <functional>
#include <memory>

#include "ksobi/robot/nao.h"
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

/// Which executor runs the skill once it starts.
enum class Handover {
  /// a keyframe skill runs on the executor that held the pose while settling, its controller's
  /// memory (the last errors of the D term) carried over (the kick and kick-off tasks); a slot
  /// skill runs on a new slot executor
  kContinue,
  /// a new executor of the episode's kind takes over the held targets, its controller's memory
  /// empty (skill run, the live teacher)
  kFresh,
};

/// One robot of a world running one skill. The world, description and skill are kept by
/// reference and must outlive the episode.
class SkillEpisode {
 public:
  /// Robot `robot` of `world` to run `skill` with an executor of `kind` (nullptr: the robot
  /// only holds a pose, e.g. an opponent). Nothing happens in the world until Place.
  SkillEpisode(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
               const Skill* skill, ExecutorKind kind = ExecutorKind::kKeyframe,
               Handover handover = Handover::kContinue);

  /// Puts the robot at torso (x, y) m facing `yaw_deg` in the skill's first absolute pose
  /// (FirstPose; the standing pose without a skill) with PlaceInPose, and holds that pose.
  /// Returns the cycles PlaceInPose stepped (0 where the world sets joint angles).
  int Place(double x, double y, double yaw_deg);
  /// Holds `pose` (deg, clamped to the joint ranges) until the skill starts.
  void Hold(const robot::JointArray<double>& pose);
  /// This cycle's commands from the perceived angles (the held pose before Start, then the
  /// skill), sent as joint velocities; does not step the world.
  void Drive();
  /// Drive, then step the world (a one-robot episode).
  void Cycle();
  /// Stands sim::CyclesIn(seconds) cycles (Cycle each). After each step `carry_on`, if given,
  /// says whether to go on. Returns false if it stopped early.
  bool Settle(double seconds, const std::function<bool()>& carry_on = nullptr);
  /// Starts the skill from the perceived angles (once; the episode must have a skill).
  void Start();

  /// True once Start was called.
  bool started() const { return started_; }
  /// True once the skill started and is over.
  bool done() const { return started_ && active_->done(); }
  /// The skill's active keyframe (slot), -1 before Start and after the end.
  int keyframe() const { return active_->keyframe(); }
  /// deg, the targets of the executor now driving the robot.
  const robot::JointArray<double>& targets() const { return active_->targets(); }
  /// rad/s, the commands of the last Drive.
  const robot::JointArray<double>& command() const { return command_; }
  ExecutorKind kind() const { return kind_; }
  /// The executor now driving the robot: the holding keyframe executor before Start, then
  /// the skill's.
  const Executor& executor() const { return *active_; }
  int robot() const { return robot_; }

 private:
  sim::Simulator* world_;
  int robot_;
  const robot::NaoDescription* nao_;
  const Skill* skill_;
  ExecutorKind kind_;
  Handover handover_;
  std::unique_ptr<Executor> hold_;    // keyframe executor holding the pose
  std::unique_ptr<Executor> runner_;  // the skill's, unless the hold runs it
  Executor* active_;                  // hold_ or runner_ (heap objects: moves keep it valid)
  bool started_ = false;
  robot::JointArray<double> command_{};
};

/// The set-up of `skill run` and the live teacher: the robot placed at (dx, dy, yaw_deg)
/// from the ball (Place), the ball at rest on the centre spot, `settle` s standing (Settle),
/// PlayOn, the skill started.
void BeginAtCentreSpot(sim::Simulator& world, SkillEpisode& episode, double dx, double dy,
                       double yaw_deg, double settle);

}  // namespace ksobi::skill
