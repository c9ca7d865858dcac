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

  // kick-off (from the centre spot: elsewhere play goes on, as a kick-off from the
  // opponent half would have the referee clear the kicker), then the skill until the ball
  // has stopped
  if (std::abs(c.ball_x) < 1e-9) w.KickOff(sim::Team::kLeft);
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
