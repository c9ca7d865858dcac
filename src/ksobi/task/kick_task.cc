#include "ksobi/task/kick_task.h"

#include <cmath>
#include <sstream>

#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/executor.h"

namespace ksobi::task {

std::string_view FailureName(Failure f) {
  switch (f) {
    case Failure::kNone:
      return "none";
    case Failure::kFell:
      return "fell";
    case Failure::kKickedBackward:
      return "kicked_backward";
    case Failure::kRanIntoBall:
      return "ran_into_ball";
    case Failure::kMissedBall:
      return "missed_ball";
    case Failure::kTouchedTwice:
      return "touched_twice";
    case Failure::kWorldFault:
      return "world_fault";
    case Failure::kInvalid:
      return "invalid_candidate";
  }
  return "unknown";
}

std::string KickTaskConfig::Validate() const {
  if (!(settle >= 0)) return "settle must be >= 0 s";
  if (!(time_limit > 0)) return "time_limit must be > 0 s";
  if (!(fall_tilt_deg > 0 && fall_tilt_deg <= 180)) return "fall_tilt_deg must be in (0, 180]";
  if (!(after_skill >= 0)) return "after_skill must be >= 0 s";
  if (!(still_time > 0) || !(still_distance > 0))
    return "still_time and still_distance must be > 0";
  if (!(noise.start_xy >= 0 && noise.start_yaw >= 0 && noise.ball_xy >= 0))
    return "noise half-widths must be >= 0";
  if (!std::isfinite(target_x) || !std::isfinite(target_y)) return "target must be finite";
  if (!(std::abs(ball_x) <= sim::kFieldLength / 2 - 1))
    return "ball_x must be within 1 m of the field's ends (|x| <= 14 m)";
  return "";
}

StartPose SkillStartPose(const skill::Skill& s) {
  StartPose p;
  skill::StartPoseOf(s, &p.dx, &p.dy, &p.yaw);
  return p;
}

uint64_t TrialSeed(uint64_t seed, int trial) {
  // splitmix64 of the pair: independent streams per trial
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<uint64_t>(trial) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double AirDistance(const std::vector<Vec3>& t, double height) {
  size_t i = 0;
  while (i < t.size() && t[i].z() <= height) ++i;
  if (i == t.size() || t.empty()) return 0.0;
  for (size_t k = i + 1; k < t.size(); ++k) {
    if (t[k].z() < height) {
      // interpolate the crossing between k-1 (above) and k (below)
      const double f = (t[k - 1].z() - height) / (t[k - 1].z() - t[k].z());
      const double x = t[k - 1].x() + f * (t[k].x() - t[k - 1].x());
      return x - t.front().x();
    }
  }
  return t.back().x() - t.front().x();  // still in the air at the end
}

bool CrossesGoal(const std::vector<Vec3>& t, const Vec3& start, const Vec3& final_pos,
                 double goal_x, double half_width, double height) {
  for (size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1].x() < goal_x && t[k].x() >= goal_x) {
      const double f = (goal_x - t[k - 1].x()) / (t[k].x() - t[k - 1].x());
      const Vec3 c = t[k - 1] + f * (t[k] - t[k - 1]);
      return std::abs(c.y()) < half_width && c.z() < height;
    }
  }
  // stopped short: extend the straight line from the start through the final position
  const double dx = final_pos.x() - start.x();
  if (dx <= 1e-6) return false;
  const double y = start.y() + (goal_x - start.x()) * (final_pos.y() - start.y()) / dx;
  return std::abs(y) < half_width;
}

KickResult KickTask::RunTrial(sim::Simulator& w, const skill::Skill& s, const StartPose& start,
                              uint64_t seed, bool record_trajectory) const {
  const KickTaskConfig& c = config_;
  KickResult r;
  w.Reset();
  const robot::NaoDescription& nao = w.description(0);
  if (const std::string e = skill::Validate(s, nao); !e.empty()) {
    r.failure = Failure::kInvalid;
    r.detail = e;
    return r;
  }
  Rng rng(seed);
  r.start = start;
  r.start.dx += rng.Uniform(-1, 1) * c.noise.start_xy;
  r.start.dy += rng.Uniform(-1, 1) * c.noise.start_xy;
  r.start.yaw += rng.Uniform(-1, 1) * c.noise.start_yaw;
  const Vec3 ball(c.ball_x + rng.Uniform(-1, 1) * c.noise.ball_xy,
                  rng.Uniform(-1, 1) * c.noise.ball_xy, sim::kBallRadius);
  r.spot_x = c.ball_x;
  r.ball_start = ball;

  // stand in the skill's first absolute pose
  const robot::JointArray<double> pose = skill::FirstPose(s, nao);
  skill::PlaceInPose(w, 0, pose, ball.x() + r.start.dx, ball.y() + r.start.dy, r.start.yaw);
  w.PlaceBall(ball);
  w.SetPlayMode(sim::PlayMode::kPlayOn);
  // "backward" is measured along the direction from the ball's start to the target
  Eigen::Vector2d toward_target(c.target_x - ball.x(), c.target_y - ball.y());
  toward_target = toward_target.norm() > 1e-9 ? Eigen::Vector2d(toward_target.normalized())
                                              : Eigen::Vector2d(1, 0);

  auto fallen = [&](const sim::Perception& p) {
    return sim::Fallen(p, c.fall_tilt_deg, c.fall_height);
  };
  auto fail = [&](Failure f, const std::string& why) {
    if (r.failure == Failure::kNone) {
      r.failure = f;
      r.detail = why;
    }
  };

  skill::KeyframeExecutor kex(nao);
  skill::SlotExecutor sex(nao);
  kex.SetTargets(pose);
  robot::JointArray<double> cmd{};
  const int settle_cycles = sim::CyclesIn(c.settle);
  for (int i = 0; i < settle_cycles; ++i) {
    kex.Cycle(w.perception(0).joint_deg, &cmd);
    for (int j = 0; j < nao.num_joints(); ++j) w.SetJointVelocity(0, j, cmd[j]);
    w.Step();
    if (w.fault().active) {
      fail(Failure::kWorldFault, w.fault().what);
      return r;
    }
    if (w.perception(0).touching_ball)
      fail(Failure::kRanIntoBall, "touched the ball while settling");
    if (fallen(w.perception(0))) fail(Failure::kFell, "fell while settling");
    if (r.failure != Failure::kNone && c.stop_on_failure) return r;
  }

  // kick-off, then the skill
  w.KickOff(sim::Team::kLeft);
  if (c.slot_executor)
    sex.Start(s, w.perception(0).joint_deg);
  else
    kex.Start(s, w.perception(0).joint_deg);
  int kick_keyframe = -1;
  if (auto it = s.metadata.find(skill::kMetaKickKeyframe); it != s.metadata.end()) {
    kick_keyframe = std::atoi(it->second.c_str());
  }
  const int max_cycles = sim::CyclesIn(c.time_limit);
  const int still_cycles = std::max(1, sim::CyclesIn(c.still_time));
  if (record_trajectory) r.trajectory.reserve(max_cycles + 1);
  std::vector<Vec3> recent(still_cycles + 1, ball);  // ring of the last ball positions
  bool prev_touch = false;
  int skill_end = -1;  // cycle at which the skill was over
  const int after_cycles = sim::CyclesIn(c.after_skill);
  r.max_height = 0;
  int cycles = 0;
  for (; cycles < max_cycles; ++cycles) {
    const int active = c.slot_executor ? sex.keyframe() : kex.keyframe();
    if (c.slot_executor)
      sex.Cycle(w.perception(0).joint_deg, &cmd);
    else
      kex.Cycle(w.perception(0).joint_deg, &cmd);
    const int keyframe = c.slot_executor ? sex.keyframe() : kex.keyframe();
    (void)active;
    for (int j = 0; j < nao.num_joints(); ++j) w.SetJointVelocity(0, j, cmd[j]);
    w.Step();
    if (w.fault().active) {
      fail(Failure::kWorldFault, w.fault().what);
      break;
    }
    const sim::Perception& p = w.perception(0);
    if (record_trajectory) r.trajectory.push_back(p.ball_pos);
    recent[cycles % recent.size()] = p.ball_pos;
    r.max_height = std::max(r.max_height, p.ball_pos.z() - sim::kBallRadius);
    if (p.touching_ball && !prev_touch) {
      ++r.touches;
      if (!r.touched) {
        r.touched = true;
        r.first_touch_time = (cycles + 1) * sim::kCycle;
        r.first_touch_keyframe = keyframe < 0 ? static_cast<int>(s.keyframes.size()) : keyframe;
        if (kick_keyframe >= 0 && r.first_touch_keyframe < kick_keyframe) {
          fail(Failure::kRanIntoBall,
               "touched the ball in keyframe " + std::to_string(r.first_touch_keyframe) +
                   ", before the kick keyframe " + std::to_string(kick_keyframe));
        }
      }
      if (c.single_touch && r.touches > 1)
        fail(Failure::kTouchedTwice, "touched the ball a second time");
    }
    prev_touch = p.touching_ball;
    if ((p.ball_pos - ball).head<2>().dot(toward_target) < c.backward_x)
      fail(Failure::kKickedBackward,
           "ball " + std::to_string(-c.backward_x) + " m behind its start (away from the target)");
    if (fallen(p))
      fail(Failure::kFell,
           "fell " + std::to_string((cycles + 1) * sim::kCycle) + " s after the start");
    if (r.failure != Failure::kNone && c.stop_on_failure) {
      ++cycles;
      break;
    }
    // the ball has stopped: moved less than still_distance over still_time, skill over
    const bool over = c.slot_executor ? sex.done() : kex.done();
    if (over && skill_end < 0) skill_end = cycles;
    if (over && cycles >= still_cycles && cycles - skill_end >= after_cycles &&
        (p.ball_pos - recent[(cycles + 1) % recent.size()]).norm() < c.still_distance) {
      ++cycles;
      break;
    }
  }
  r.duration = cycles * sim::kCycle;
  r.ball_final = w.perception(0).ball_pos;
  if (c.require_touch && !r.touched) fail(Failure::kMissedBall, "never touched the ball");
  const Vec3 d = r.ball_final - r.ball_start;
  const Vec3 target(c.target_x - r.ball_start.x(), c.target_y - r.ball_start.y(), 0);
  if (d.head<2>().norm() < 1e-6) {
    r.angle_offset_deg = 180.0;
  } else {
    const double a = std::atan2(d.y(), d.x()) - std::atan2(target.y(), target.x());
    r.angle_offset_deg = std::abs(WrapDeg(RadToDeg(a)));
  }
  if (!r.trajectory.empty()) {
    std::vector<Vec3> path;
    path.reserve(r.trajectory.size() + 1);
    path.push_back(r.ball_start);
    path.insert(path.end(), r.trajectory.begin(), r.trajectory.end());
    r.air_distance = AirDistance(path, c.air_height);
    r.goal_path = CrossesGoal(path, r.ball_start, r.ball_final, c.target_x, sim::kGoalWidth / 2,
                              sim::kGoalHeight);
  } else {
    r.goal_path = CrossesGoal({}, r.ball_start, r.ball_final, c.target_x, sim::kGoalWidth / 2,
                              sim::kGoalHeight);
  }
  return r;
}

}  // namespace ksobi::task
