#include "ksobi/skill/runner.h"

#include <algorithm>

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"

namespace ksobi::skill {

namespace {

void RecordHeader(std::ostream& os, const robot::NaoDescription& nao) {
  os << "time";
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << robot::PerceptorName(j);
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << robot::EffectorName(j) << "_target";
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << robot::EffectorName(j) << "_command";
  os << '\n';
  os.precision(10);
}

void RecordRow(std::ostream& os, const robot::NaoDescription& nao, double t,
               const sim::Perception& p, const SkillEpisode& ep) {
  os << t;
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << p.joint_deg[j];
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << ep.targets()[j];
  for (int j = 0; j < nao.num_joints(); ++j) os << ',' << ep.command()[j];
  os << '\n';
}

}  // namespace

RunResult RunSkill(sim::Simulator& w, int r, const robot::NaoDescription& nao, const Skill& s,
                   const RunOptions& opt) {
  if (const std::string e = Validate(s, nao); !e.empty()) throw InputError("skill " + s.name, 0, e);
  double dx = opt.dx, dy = opt.dy, yaw = opt.yaw;
  if (opt.use_metadata_start) StartPoseOf(s, &dx, &dy, &yaw);
  SkillEpisode ep(w, r, nao, &s, opt.executor, Handover::kFresh);
  BeginAtCentreSpot(w, ep, dx, dy, yaw, opt.settle);
  if (opt.record) RecordHeader(*opt.record, nao);
  RunResult res;
  const double t0 = w.time();
  Vec3 last_ball = w.perception(r).ball_pos;
  double still_since = t0;
  const int max_cycles = sim::CyclesIn(opt.max_time);
  for (int i = 0; i < max_cycles; ++i) {
    const sim::Perception& p = w.perception(r);
    const bool running = !ep.done();
    ep.Drive();
    if (opt.record && running) RecordRow(*opt.record, nao, p.time - t0, p, ep);
    w.Step();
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
    if (ep.done() && q.time - still_since >= 0.5) break;
  }
  res.ball = w.perception(r).ball_pos;
  res.duration = w.time() - t0;
  return res;
}

}  // namespace ksobi::skill
