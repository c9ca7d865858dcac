#include "ksobi/skill/runner.h"

#include <cmath>
#include <sstream>

#include "ksobi/common/error.h"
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

RunResult RunSkill(sim::Simulator& w, int r, const robot::NaoDescription& nao, const Skill& s,
                   const RunOptions& opt) {
  if (const std::string e = Validate(s, nao); !e.empty()) throw InputError("skill " + s.name, 0, e);
  double dx = opt.dx, dy = opt.dy, yaw = opt.yaw;
  if (opt.use_metadata_start) StartPoseOf(s, &dx, &dy, &yaw);
  const robot::JointArray<double> pose = FirstPose(s, nao);
  PlaceInPose(w, r, pose, dx, dy, yaw);
  w.PlaceBall(Vec3(0, 0, sim::kBallRadius));
  KeyframeExecutor hold(nao);
  hold.SetTargets(pose);
  robot::JointArray<double> cmd{};
  auto send = [&] {
    for (int j = 0; j < nao.num_joints(); ++j) w.SetJointVelocity(r, j, cmd[j]);
    w.Step();
  };
  for (int i = 0, n = sim::CyclesIn(opt.settle); i < n; ++i) {
    hold.Cycle(w.perception(r).joint_deg, &cmd);
    send();
  }
  w.SetPlayMode(sim::PlayMode::kPlayOn);
  KeyframeExecutor kex(nao);
  SlotExecutor sex(nao);
  kex.SetTargets(hold.targets());
  if (opt.slot)
    sex.Start(s, w.perception(r).joint_deg);
  else
    kex.Start(s, w.perception(r).joint_deg);
  if (opt.record) {
    *opt.record << "time";
    for (int j = 0; j < nao.num_joints(); ++j) *opt.record << ',' << robot::PerceptorName(j);
    for (int j = 0; j < nao.num_joints(); ++j)
      *opt.record << ',' << robot::EffectorName(j) << "_target";
    for (int j = 0; j < nao.num_joints(); ++j)
      *opt.record << ',' << robot::EffectorName(j) << "_command";
    *opt.record << '\n';
    opt.record->precision(10);
  }
  RunResult res;
  const double t0 = w.time();
  Vec3 last_ball = w.perception(r).ball_pos;
  double still_since = t0;
  const int max_cycles = sim::CyclesIn(opt.max_time);
  for (int i = 0; i < max_cycles; ++i) {
    const sim::Perception& p = w.perception(r);
    const bool running = opt.slot ? !sex.done() : !kex.done();
    if (opt.slot)
      sex.Cycle(p.joint_deg, &cmd);
    else
      kex.Cycle(p.joint_deg, &cmd);
    if (opt.record && running) {
      const auto& tg = opt.slot ? sex.targets() : kex.targets();
      *opt.record << p.time - t0;
      for (int j = 0; j < nao.num_joints(); ++j) *opt.record << ',' << p.joint_deg[j];
      for (int j = 0; j < nao.num_joints(); ++j) *opt.record << ',' << tg[j];
      for (int j = 0; j < nao.num_joints(); ++j) *opt.record << ',' << cmd[j];
      *opt.record << '\n';
    }
    send();
    if (w.fault().active) {
      res.fault = true;
      res.fault_what = w.fault().what;
      break;
    }
    const sim::Perception& q = w.perception(r);
    res.ball_max_height = std::max(res.ball_max_height, q.ball_pos.z() - sim::kBallRadius);
    if (!res.fell && sim::Fallen(q)) {
      res.fell = true;
      res.fell_at = q.time - t0;
    }
    // the run ends once the skill is over and the ball moved less than 1 cm in 0.5 s
    if ((q.ball_pos - last_ball).norm() > 0.01) {
      last_ball = q.ball_pos;
      still_since = q.time;
    }
    const bool over = opt.slot ? sex.done() : kex.done();
    if (over && q.time - still_since >= 0.5) break;
  }
  res.ball = w.perception(r).ball_pos;
  res.duration = w.time() - t0;
  return res;
}

}  // namespace ksobi::skill
