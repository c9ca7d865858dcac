#include "ksobi/skill/episode.h"

#include "ksobi/common/check.h"
#include "ksobi/sim/field.h"

namespace ksobi::skill {

robot::JointArray<double> FirstPose(const Skill& s, const robot::NaoDescription& nao) {
  robot::JointArray<double> pose = nao.StandingPose();
  if (!s.keyframes.empty()) {
    for (int j = 0; j < nao.num_joints(); ++j) {
      if (s.keyframes[0].joints[j].mode == TargetMode::kAbsolute)
        pose[j] = s.keyframes[0].joints[j].angle;
    }
  }
  return pose;
}

int PlaceInPose(sim::Simulator& w, int robot, const robot::JointArray<double>& pose, double x,
                double y, double yaw_deg) {
  if (w.SetJointAngles(robot, pose)) {
    w.PlaceRobot(robot, x, y, yaw_deg);
    return 0;
  }
  // the real server: take the pose away from the ball, then be moved to the start
  const robot::NaoDescription& nao = w.description(robot);
  w.PlaceRobot(robot, x - kPoseDistance, y, yaw_deg);
  KeyframeExecutor hold(nao);
  hold.SetTargets(pose);
  robot::JointArray<double> cmd{};
  const int n = sim::CyclesIn(kPoseTime);
  for (int i = 0; i < n && !w.fault().active; ++i) {
    hold.Cycle(w.perception(robot).joint_deg, &cmd);
    for (int j = 0; j < nao.num_joints(); ++j) w.SetJointVelocity(robot, j, cmd[j]);
    w.Step();
  }
  w.PlaceRobot(robot, x, y, yaw_deg);
  return n;
}

SkillEpisode::SkillEpisode(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
                           const Skill* skill, ExecutorKind kind, Handover handover)
    : world_(&world),
      robot_(robot),
      nao_(&nao),
      skill_(skill),
      kind_(kind),
      handover_(handover),
      hold_(MakeExecutor(ExecutorKind::kKeyframe, nao)),
      active_(hold_.get()) {}

int SkillEpisode::Place(double x, double y, double yaw_deg) {
  const robot::JointArray<double> pose = skill_ ? FirstPose(*skill_, *nao_) : nao_->StandingPose();
  const int stepped = PlaceInPose(*world_, robot_, pose, x, y, yaw_deg);
  Hold(pose);
  return stepped;
}

void SkillEpisode::Hold(const robot::JointArray<double>& pose) {
  KSOBI_CHECK(!started_);
  hold_->SetTargets(pose);
}

void SkillEpisode::Drive() {
  active_->Cycle(world_->perception(robot_).joint_deg, &command_);
  for (int j = 0; j < nao_->num_joints(); ++j) world_->SetJointVelocity(robot_, j, command_[j]);
}

void SkillEpisode::Cycle() {
  Drive();
  world_->Step();
}

bool SkillEpisode::Settle(double seconds, const std::function<bool()>& carry_on) {
  for (int i = 0, n = sim::CyclesIn(seconds); i < n; ++i) {
    Cycle();
    if (carry_on && !carry_on()) return false;
  }
  return true;
}

void SkillEpisode::Start() {
  KSOBI_CHECK(skill_ != nullptr && !started_);
  // a keyframe skill may go on on the holding executor; else a new one takes the targets over
  if (kind_ != ExecutorKind::kKeyframe || handover_ == Handover::kFresh) {
    runner_ = MakeExecutor(kind_, *nao_);
    runner_->SetTargets(hold_->targets());
    active_ = runner_.get();
  }
  active_->Start(*skill_, world_->perception(robot_).joint_deg);
  started_ = true;
}

void BeginAtCentreSpot(sim::Simulator& world, SkillEpisode& episode, double dx, double dy,
                       double yaw_deg, double settle) {
  episode.Place(dx, dy, yaw_deg);
  world.PlaceBall(Vec3(0, 0, sim::kBallRadius));
  episode.Settle(settle);
  world.SetPlayMode(sim::PlayMode::kPlayOn);
  episode.Start();
}

}  // namespace ksobi::skill
