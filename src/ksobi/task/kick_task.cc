#include "ksobi/task/kick_task.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ksobi/sim/field.h"
#include "ksobi/skill/episode.h"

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

StartPose WithNoise(const StartPose& start, const NoiseConfig& noise, Rng& rng) {
  StartPose p = start;
  p.dx += rng.Uniform(-1, 1) * noise.start_xy;
  p.dy += rng.Uniform(-1, 1) * noise.start_xy;
  p.yaw += rng.Uniform(-1, 1) * noise.start_yaw;
  return p;
}

int KickKeyframeOf(const skill::Skill& s) {
  const auto it = s.metadata.find(skill::kMetaKickKeyframe);
  return it == s.metadata.end() ? -1 : std::atoi(it->second.c_str());
}

namespace {

// the failures and measurements of one kick trial, cycle by cycle, written into its result
class KickJudge {
 public:
  KickJudge(const KickTaskConfig& c, const skill::Skill& s, const Vec3& ball, bool record,
            KickResult* r)
      : c_(c),
        r_(*r),
        ball_(ball),
        record_(record),
        num_keyframes_(static_cast<int>(s.keyframes.size())),
        kick_keyframe_(KickKeyframeOf(s)),
        still_cycles_(std::max(1, sim::CyclesIn(c.still_time))),
        after_cycles_(sim::CyclesIn(c.after_skill)),
        recent_(still_cycles_ + 1, ball) {
    // "backward" is measured along the direction from the ball's start to the target
    const Eigen::Vector2d d(c.target_x - ball.x(), c.target_y - ball.y());
    toward_target_ = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0);
    if (record) r_.trajectory.reserve(sim::CyclesIn(c.time_limit) + 1);
  }

  // the first failure counts
  void Fail(Failure f, const std::string& why) {
    if (r_.failure == Failure::kNone) {
      r_.failure = f;
      r_.detail = why;
    }
  }

  // after a settle cycle; false ends the trial
  bool Settling(const sim::Simulator& w) {
    if (w.fault().active) {
      Fail(Failure::kWorldFault, w.fault().what);
      return false;
    }
    const sim::Perception& p = w.perception(0);
    if (p.touching_ball) Fail(Failure::kRanIntoBall, "touched the ball while settling");
    if (Fallen(p)) Fail(Failure::kFell, "fell while settling");
    return r_.failure == Failure::kNone || !c_.stop_on_failure;
  }

  // after skill cycle `cycle` (from 0), in which `keyframe` was active; true ends the trial
  bool Observe(const sim::Perception& p, int cycle, int keyframe, bool skill_over) {
    if (record_) r_.trajectory.push_back(p.ball_pos);
    recent_[cycle % recent_.size()] = p.ball_pos;
    r_.max_height = std::max(r_.max_height, p.ball_pos.z() - sim::kBallRadius);
    if (p.touching_ball && !prev_touch_) Touch(cycle, keyframe);
    prev_touch_ = p.touching_ball;
    if ((p.ball_pos - ball_).head<2>().dot(toward_target_) < c_.backward_x)
      Fail(Failure::kKickedBackward,
           "ball " + std::to_string(-c_.backward_x) + " m behind its start (away from the target)");
    if (Fallen(p))
      Fail(Failure::kFell,
           "fell " + std::to_string((cycle + 1) * sim::kCycle) + " s after the start");
    if (r_.failure != Failure::kNone && c_.stop_on_failure) return true;
    // the ball has stopped: moved less than still_distance over still_time, skill over
    if (skill_over && skill_end_ < 0) skill_end_ = cycle;
    return skill_over && cycle >= still_cycles_ && cycle - skill_end_ >= after_cycles_ &&
           (p.ball_pos - recent_[(cycle + 1) % recent_.size()]).norm() < c_.still_distance;
  }

  // the measurements after `cycles` skill cycles, the ball at `ball_final`
  void Finish(const Vec3& ball_final, int cycles) {
    r_.duration = cycles * sim::kCycle;
    r_.ball_final = ball_final;
    if (c_.require_touch && !r_.touched) Fail(Failure::kMissedBall, "never touched the ball");
    const Vec3 d = r_.ball_final - r_.ball_start;
    const Vec3 target(c_.target_x - r_.ball_start.x(), c_.target_y - r_.ball_start.y(), 0);
    if (d.head<2>().norm() < 1e-6) {
      r_.angle_offset_deg = 180.0;
    } else {
      const double a = std::atan2(d.y(), d.x()) - std::atan2(target.y(), target.x());
      r_.angle_offset_deg = std::abs(WrapDeg(RadToDeg(a)));
    }
    std::vector<Vec3> path;
    if (!r_.trajectory.empty()) {
      path.reserve(r_.trajectory.size() + 1);
      path.push_back(r_.ball_start);
      path.insert(path.end(), r_.trajectory.begin(), r_.trajectory.end());
      r_.air_distance = AirDistance(path, c_.air_height);
    }
    r_.goal_path = CrossesGoal(path, r_.ball_start, r_.ball_final, c_.target_x, sim::kGoalWidth / 2,
                               sim::kGoalHeight);
  }

 private:
  bool Fallen(const sim::Perception& p) const {
    return sim::Fallen(p, c_.fall_tilt_deg, c_.fall_height);
  }

  // a fresh contact in skill cycle `cycle`
  void Touch(int cycle, int keyframe) {
    ++r_.touches;
    if (!r_.touched) {
      r_.touched = true;
      r_.first_touch_time = (cycle + 1) * sim::kCycle;
      r_.first_touch_keyframe = keyframe < 0 ? num_keyframes_ : keyframe;
      if (kick_keyframe_ >= 0 && r_.first_touch_keyframe < kick_keyframe_) {
        Fail(Failure::kRanIntoBall,
             "touched the ball in keyframe " + std::to_string(r_.first_touch_keyframe) +
                 ", before the kick keyframe " + std::to_string(kick_keyframe_));
      }
    }
    if (c_.single_touch && r_.touches > 1)
      Fail(Failure::kTouchedTwice, "touched the ball a second time");
  }

  const KickTaskConfig& c_;
  KickResult& r_;
  Vec3 ball_;
  bool record_;
  int num_keyframes_, kick_keyframe_, still_cycles_, after_cycles_;
  std::vector<Vec3> recent_;  // ring of the last ball positions
  Eigen::Vector2d toward_target_;
  bool prev_touch_ = false;
  int skill_end_ = -1;  // cycle at which the skill was over
};

}  // namespace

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
  // this trial's noise
  Rng rng(seed);
  r.start = WithNoise(start, c.noise, rng);
  const Vec3 ball(c.ball_x + rng.Uniform(-1, 1) * c.noise.ball_xy,
                  rng.Uniform(-1, 1) * c.noise.ball_xy, sim::kBallRadius);
  r.spot_x = c.ball_x;
  r.ball_start = ball;

  // stand in the skill's first absolute pose beside the ball, play on, settle
  skill::SkillEpisode ep(w, 0, nao, &s, c.executor());
  ep.Place(ball.x() + r.start.dx, ball.y() + r.start.dy, r.start.yaw);
  w.PlaceBall(ball);
  w.SetPlayMode(sim::PlayMode::kPlayOn);
  KickJudge judge(c, s, ball, record_trajectory, &r);
  if (!ep.Settle(c.settle, [&] { return judge.Settling(w); })) return r;

  // kick-off, then the skill until the ball has stopped
  w.KickOff(sim::Team::kLeft);
  ep.Start();
  int cycles = 0;
  for (const int max_cycles = sim::CyclesIn(c.time_limit); cycles < max_cycles;) {
    ep.Drive();
    const int keyframe = ep.keyframe();
    w.Step();
    if (w.fault().active) {
      judge.Fail(Failure::kWorldFault, w.fault().what);
      break;
    }
    if (judge.Observe(w.perception(0), cycles++, keyframe, ep.done())) break;
  }
  judge.Finish(w.perception(0).ball_pos, cycles);
  return r;
}

}  // namespace ksobi::task
