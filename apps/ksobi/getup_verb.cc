// `ksobi getup evaluate --from front|back|side --trials N [--type T] [--seed S] [--json]`:
// N get-ups (behavior::RunGetupEpisode) from a topple onto that side, world seeds S, S+1, ...;
// "side" alternates left and right

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/behavior/fall/getup_episode.h"
#include "ksobi/common/json.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

struct GetupOpts {
  std::string from = "back";
  int trials = 10;
  int type = 0;
  uint64_t seed = 1;
  bool json = false;
  std::string skills;  // directory of getup_front.json, getup_back.json
  std::string trace;   // CSV of every cycle
};

void RunGetup(const GetupOpts& o) {
  const behavior::GetupSkills skills = behavior::LoadGetupSkills(
      o.skills.empty() ? std::string(KSOBI_DATA_DIR) + "/skills" : o.skills);
  FILE* trace = o.trace.empty() ? nullptr : std::fopen(o.trace.c_str(), "w");
  if (trace) {
    std::fprintf(trace, "trial,t,detected,attempt,keyframe,torso_z,tilt_deg,standing");
    for (int j = 0; j < 22; ++j)
      std::fprintf(trace, ",%s", std::string(robot::PerceptorName(j)).c_str());
    for (int j = 0; j < 22; ++j)
      std::fprintf(trace, ",T%s", std::string(robot::EffectorName(j)).c_str());
    std::fprintf(trace, "\n");
  }
  int successes = 0, faults = 0, lying_as_asked = 0;
  double time_sum = 0;
  nlohmann::json trials = nlohmann::json::array();
  for (int i = 0; i < o.trials; ++i) {
    behavior::GetupEpisodeConfig c;
    c.from = o.from == "side"
                 ? (i % 2 == 0 ? behavior::FallState::kLeft : behavior::FallState::kRight)
                 : behavior::FallStateFromName(o.from);
    if (trace)
      c.trace = [&](const behavior::GetupTraceRow& r) {
        std::fprintf(trace, "%d,%.2f,%s,%d,%d,%.4f,%.2f,%d", i, r.t,
                     std::string(behavior::FallStateName(r.detected)).c_str(), r.attempt,
                     r.keyframe, r.torso_z, r.tilt_deg, r.standing);
        for (int j = 0; j < 22; ++j) std::fprintf(trace, ",%.1f", (*r.measured)[j]);
        for (int j = 0; j < 22; ++j) std::fprintf(trace, ",%.1f", (*r.target)[j]);
        std::fprintf(trace, "\n");
      };
    const auto world = sim::MakeWorldFactory(sim::MakeScene(1, o.type), {}, o.seed + i)();
    const behavior::GetupResult r = behavior::RunGetupEpisode(*world, 0, skills, c);
    successes += r.success;
    faults += r.fault;
    lying_as_asked += r.lying == c.from;
    if (r.success) time_sum += r.time_to_stand_s;
    trials.push_back({{"seed", o.seed + i},
                      {"from", behavior::FallStateName(c.from)},
                      {"lying", behavior::FallStateName(r.lying)},
                      {"success", r.success},
                      {"time_to_stand_s", JsonOrNull(r.success ? r.time_to_stand_s : NAN)},
                      {"standing_at_end", r.standing_at_end},
                      {"attempts", r.attempts}});
  }
  if (trace) std::fclose(trace);
  const double rate = o.trials > 0 ? static_cast<double>(successes) / o.trials : 0;
  const double mean = successes > 0 ? time_sum / successes : NAN;
  if (o.json) {
    const nlohmann::json j = {{"success_rate", rate},
                              {"mean_time_s", JsonOrNull(mean)},
                              {"from", o.from},
                              {"trials", o.trials},
                              {"robot_type", o.type},
                              {"seed", o.seed},
                              {"lying_as_asked", lying_as_asked},
                              {"faults", faults},
                              {"runs", trials}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("get-up from %s, type %d, %d trials (seeds %llu..): success %.0f%%", o.from.c_str(),
                o.type, o.trials, static_cast<unsigned long long>(o.seed), 100 * rate);
    if (successes > 0)
      std::printf(", mean time to stand %.2f s\n", mean);
    else
      std::printf(", none stood within 5 s\n");
    std::printf("  lying on the side asked: %d of %d; world faults: %d\n", lying_as_asked, o.trials,
                faults);
  }
}

}  // namespace

void RegisterGetup(CLI::App& app) {
  CLI::App* getup = app.add_subcommand("getup", "fall detection and get-up");
  getup->require_subcommand(1);
  auto o = std::make_shared<GetupOpts>();
  CLI::App* cmd = getup->add_subcommand(
      "evaluate", "topple a robot onto a side N times, get it up, measure (success, time)");
  cmd->add_option("--from", o->from, "the side it lies on")
      ->check(CLI::IsMember({"front", "back", "side", "left", "right"}))
      ->required();
  cmd->add_option("--trials", o->trials, "get-ups (world seeds seed, seed+1, ...)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--seed", o->seed, "the first world's seed (placement noise)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--skills", o->skills, "directory of getup_front.json and getup_back.json");
  cmd->add_option("--trace", o->trace, "CSV file of every cycle");
  cmd->callback([o] { RunGetup(*o); });
}

}  // namespace ksobi::app
