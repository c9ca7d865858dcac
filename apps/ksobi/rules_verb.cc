// `ksobi rules charging [--sim simspark://...] [--json]`: the scripted collision of the
// charging rule (behavior::RunChargeTrial) on the embedded world or a league server, so that
// the embedded referee can be held against rcssserver3d's.

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/team/rules_check.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterRules(CLI::App& app) {
  auto* rules = app.add_subcommand("rules", "scripted scenes of the referee's rules");
  rules->require_subcommand(1);
  auto* ch = rules->add_subcommand(
      "charging", "robot 0 walks at full speed into a standing opponent, the ball far away");
  struct Opts {
    behavior::ChargeTrialConfig c;
    SimOptions sim;
    uint64_t seed = 1;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  ch->add_option("--gap", o->c.gap_m, "m between the torsos at the start")->capture_default_str();
  ch->add_option("--speed", o->c.forward_mps, "m/s asked of the walk (its top speed at most)")
      ->capture_default_str();
  ch->add_option("--seed", o->seed, "the embedded world's seed")->capture_default_str();
  AddSimOptions(ch, &o->sim);
  ch->add_flag("--json", o->json, "print one JSON object");
  ch->callback([o] {
    sim::SceneConfig scene = sim::MakeScene(1, 0);
    scene.robots = {{0, sim::Team::kLeft, 4}, {0, sim::Team::kRight, 3}};
    const std::unique_ptr<sim::Simulator> world =
        sim::MakeWorldFactory(o->sim.Scene(scene), o->sim.Network(), o->seed)();
    world->Reset();
    const behavior::WalkParams walk =
        behavior::LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/normal.json", 0);
    const behavior::ChargeTrialResult r = behavior::RunChargeTrial(*world, walk, walk, o->c);
    nlohmann::json j = behavior::ChargeTrialResultToJson(r);
    j["world"] = o->sim.sims.empty() ? "embedded" : o->sim.sims[0];
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf("%s after %.2f s (contact at %.2f s, %.2f m/s), walker at (%.2f, %.2f)%s%s\n",
                r.charged ? "charged" : "not charged", r.time_s, r.contact_s, r.speed_mps,
                r.walker_end.x(), r.walker_end.y(), r.walker_fell ? ", fell" : "",
                r.fault ? (", fault: " + r.fault_what).c_str() : "");
  });
}

}  // namespace ksobi::app
