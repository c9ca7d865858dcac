#include "ksobi/behavior/team/rules_check.h"

#include <cmath>
#include <deque>

#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

nlohmann::json ChargeTrialResultToJson(const ChargeTrialResult& r) {
  return {{"charged", r.charged},
          {"time_s", r.time_s},
          {"contact_s", r.contact_s},
          {"speed_mps", r.speed_mps},
          {"walker_end", {r.walker_end.x(), r.walker_end.y()}},
          {"walker_fell", r.walker_fell},
          {"fault", r.fault},
          {"fault_what", r.fault_what}};
}

namespace {
const Vec2 kSpot(-6, 3);  // robot 1's
}  // namespace

ChargeTrialResult RunChargeTrial(sim::Simulator& world, const WalkParams& walker,
                                 const WalkParams& stander, const ChargeTrialConfig& c) {
  if (world.num_robots() != 2) throw InputError("charge trial: the world needs 2 robots");
  ChargeTrialResult r;
  WalkStart a, b;
  a.settle = b.settle = 0;
  a.beam_noise = b.beam_noise = false;
  // in the left half, clear of the centre circle (a player of the team without the kick-off
  // placed in it while the play mode is still BeforeKickOff is taken off for that) and of
  // the penalty areas
  a.x = kSpot.x() - c.gap_m;
  b.x = kSpot.x();
  a.y = b.y = kSpot.y();
  a.heading_deg = 0;
  b.heading_deg = 180;
  world.SetPlayMode(sim::PlayMode::kPlayOn);
  world.PlaceBall(Vec3(5, 5, sim::kBallRadius));
  // half a second in PlayOn before the robots are placed (rcssserver3d applies a batch of
  // trainer commands over several cycles)
  for (int k = 0; k < 25 && !world.fault().active; ++k) world.Step();
  WalkDriver wa(world, 0, walker, a), wb(world, 1, stander, b);
  const int stand = sim::CyclesIn(c.stand_s), walk = sim::CyclesIn(c.seconds);
  std::deque<Vec2> trail;  // the walker's last 0.5 s
  for (int k = 0; k < stand + walk; ++k) {
    WalkRequest go;
    if (k >= stand) go.forward_mps = c.forward_mps;
    wa.Command(go);
    wb.Command(WalkRequest{});
    world.Step();
    if (world.fault().active) {
      r.fault = true;
      r.fault_what = world.fault().what;
      return r;
    }
    const Vec2 pa = world.perception(0).torso_pos.head<2>();
    const Vec2 pb = world.perception(1).torso_pos.head<2>();
    r.walker_end = pa;
    r.walker_fell = r.walker_fell || sim::Fallen(world.perception(0));
    if (k < stand) {
      if (std::abs(pa.y() - kSpot.y()) > 6) {  // taken off before it walked: no trial
        r.fault = true;
        r.fault_what = "robot 0 was taken off before it walked";
        return r;
      }
      continue;
    }
    const double t = (k - stand + 1) * sim::kCycle;
    r.time_s = t;
    if (std::abs(pa.y() - kSpot.y()) > 6) {
      r.charged = true;
      return r;
    }
    if (r.contact_s < 0) {
      trail.push_back(pa);
      if (trail.size() > 26) trail.pop_front();
      if ((pa - pb).norm() < 0.45) {
        r.contact_s = t;
        r.speed_mps = (trail.back() - trail.front()).norm() / ((trail.size() - 1) * sim::kCycle);
      }
    }
  }
  return r;
}

}  // namespace ksobi::behavior
