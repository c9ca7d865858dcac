#include "ksobi/behavior/team/model_view.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "ksobi/common/check.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

std::vector<ModelledRobot> TeamModels(const TeamConfig& team, const std::vector<int>& robots,
                                      const std::string& vision_team) {
  KSOBI_CHECK(robots.size() == team.players.size());
  std::vector<ModelledRobot> m;
  for (size_t i = 0; i < robots.size(); ++i) {
    if (robots[i] < 0) continue;
    WorldModelConfig wc;
    wc.team = vision_team;
    wc.unum = team.players[i].unum;
    m.push_back({robots[i], wc});
  }
  return m;
}

FieldView ModelView(const ModelledWorld& world, const std::vector<int>& robots,
                    const TeamConfig& team, const ModelViewConfig& c) {
  KSOBI_CHECK(robots.size() == team.players.size());
  FieldView v;
  v.own.resize(team.players.size());
  double ball_seen = kNever;
  std::map<int, std::pair<double, Vec2>> mates, opponents;  // unum -> (seen at, where)
  for (size_t i = 0; i < robots.size(); ++i) {
    if (robots[i] < 0) continue;
    const WorldModel& m = world.model(robots[i]);
    v.own[i] = Vec2(m.self().pose.x, m.self().pose.y);
    if (m.ball().known && m.ball().last_seen_time > ball_seen) {
      ball_seen = m.ball().last_seen_time;
      v.ball = m.ball().pos;
    }
    for (const PlayerEstimate& pe : m.players()) {
      auto& seen = pe.teammate ? mates : opponents;
      const double age_limit = pe.teammate ? c.teammate_age_s : c.opponent_age_s;
      if (m.time() - pe.last_seen_time > age_limit) continue;
      auto it = seen.find(pe.unum);
      if (it == seen.end() || it->second.first < pe.last_seen_time)
        seen[pe.unum] = {pe.last_seen_time, pe.pos};
    }
  }
  for (size_t i = 0; i < robots.size(); ++i) {
    if (robots[i] >= 0) continue;
    if (auto it = mates.find(team.players[i].unum); it != mates.end()) v.own[i] = it->second.second;
  }
  for (const auto& [unum, seen] : opponents) v.opponents.push_back(seen.second);
  return v;
}

void MoveHead(sim::Simulator& world, int robot, const WorldModel& model, TeamPlay::Mode mode,
              const HeadConfig& c) {
  if (mode != TeamPlay::Mode::kFormation && mode != TeamPlay::Mode::kApproach &&
      mode != TeamPlay::Mode::kDribble)
    return;
  double want = 0;
  const Pose2 me = model.self().pose;
  if (mode != TeamPlay::Mode::kFormation && model.ball().known) {
    const Vec2 d = model.ball().pos - Vec2(me.x, me.y);
    want = std::clamp(RadToDeg(WrapRad(std::atan2(d.y(), d.x()) - me.heading)), -60.0, 60.0);
  } else if (c.pan_deg > 0) {
    want = HeadPanDeg(model.time(), c.pan_deg, c.pan_s);
  }
  TurnHead(world, robot, want);
}

}  // namespace ksobi::behavior
