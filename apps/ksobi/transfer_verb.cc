// `ksobi transfer --sim simspark://...`: every shipped kick on the embedded world and on a
// SimSpark server (rcssserver3d), over the same seeded trials, side by side

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/skill/formats/skill_io.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

/// The shipped kicks, as `ksobi transfer` compares them by default.
const std::vector<std::pair<std::string, std::string>>& ShippedKicks() {
  static const std::vector<std::pair<std::string, std::string>> k = {
      {"teacher", "teacher_kick.xml"},
      {"seed", "seed_kick.json"},
      {"learned", "learned_kick.json"},
      {"accuracy", "accuracy_kick.json"},
      {"air", "air_kick.json"},
      {"short", "kick_short_left.json"},
      {"kickoff_kicker_alone", "kickoff_kicker.json"},
      {"kickoff_corner_kicker_alone", "kickoff_corner_kicker.json"},
      {"stand", "stand.json"},
  };
  return k;
}

nlohmann::json Summary(const task::Evaluation& e, double seconds) {
  int falls = 0, faults = 0;
  for (const auto& t : e.per_trial) {
    if (t.result.failure == task::Failure::kFell) ++falls;
    if (t.result.failure == task::Failure::kWorldFault) ++faults;
  }
  return {{"distance", e.distance},
          {"ball_final", {e.ball_x, e.ball_y}},
          {"angle_offset_deg", e.angle_offset_deg},
          {"air_distance", e.air_distance},
          {"fall_rate", e.trials ? static_cast<double>(falls) / e.trials : 0.0},
          {"failure_rate", e.trials ? static_cast<double>(e.failures) / e.trials : 0.0},
          {"failure",
           e.failures ? nlohmann::json(task::FailureName(e.first_failure)) : nlohmann::json()},
          {"world_faults", faults},
          {"wall_s_per_trial", e.trials ? seconds / e.trials : 0.0}};
}

}  // namespace

namespace {

struct TransferOpts {
  std::vector<std::string> skills, params;
  SimOptions sim;
  int trials = 10, threads = 2, type = 0;
  uint64_t seed = 1;
  double settle = skill::kDefaultSettle;
  bool json = false;
};
// the Markdown table of the kicks on both worlds
void PrintTransferTable(const nlohmann::json& rows) {
  std::printf(
      "| kick | embedded distance (m) | server distance (m) | ratio | embedded falls | server "
      "falls | "
      "angle error emb/srv (deg) | air emb/srv (m) | wall s/trial emb/srv |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    const auto& e = r["embedded"];
    const auto& v = r["server"];
    // no kick (no ratio): no direction and no flight either
    const bool kick = !r["distance_ratio"].is_null();
    auto both = [&](const char* fmt, const char* key) {
      char b[64];
      std::snprintf(b, sizeof b, fmt, e[key].get<double>(), v[key].get<double>());
      return kick ? std::string(b) : std::string("-");
    };
    const std::string ratio =
        kick ? std::to_string(r["distance_ratio"].get<double>()).substr(0, 5) : "-";
    std::printf("| %s | %.2f | %.2f | %s | %.0f %% | %.0f %% | %s | %s | %.2f / %.2f |\n",
                r["kick"].get<std::string>().c_str(), e["distance"].get<double>(),
                v["distance"].get<double>(), ratio.c_str(), 100 * e["fall_rate"].get<double>(),
                100 * v["fall_rate"].get<double>(), both("%.1f / %.1f", "angle_offset_deg").c_str(),
                both("%.2f / %.2f", "air_distance").c_str(), e["wall_s_per_trial"].get<double>(),
                v["wall_s_per_trial"].get<double>());
  }
}

void RunTransfer(const TransferOpts& o) {
  const auto servers = o.sim.Servers();
  if (servers.empty())
    throw InputError("--sim", 0,
                     "give the server to compare with: --sim simspark://HOST:PORT,MPORT");
  std::vector<std::pair<std::string, std::string>> kicks;
  if (o.skills.empty()) {
    for (const auto& [name, file] : ShippedKicks())
      kicks.push_back({name, std::string(KSOBI_DATA_DIR) + "/skills/" + file});
  } else {
    for (const auto& f : o.skills) kicks.push_back({f, f});
  }
  const task::WorldFactory embedded = sim::MakeWorldFactory(o.sim.Scene(sim::MakeScene(1, o.type)));
  const task::WorldFactory network = o.sim.NetworkFactory(o.type);
  task::FitnessConfig f;
  nlohmann::json rows = nlohmann::json::array();
  // every trial of every kick on one world a world fault: that world measured nothing
  struct Faults {
    int trials = 0, faults = 0;
    std::string first;  // the first fault's detail
  } embedded_faults, server_faults;
  for (const auto& [name, file] : kicks) {
    const skill::Skill s = skill::LoadSkill(file, "", o.params);
    task::KickTaskConfig tc;
    tc.settle = o.settle;
    tc.set_executor(skill::ChooseExecutor(file, s));
    const task::KickTask task(tc);
    const task::StartPose start = task::SkillStartPose(s);
    auto run = [&](const task::WorldFactory& wf, int threads, Faults* faults) {
      const auto t0 = std::chrono::steady_clock::now();
      const task::Evaluation e =
          task::EvaluateSkill(wf, task, f, s, start, o.trials, o.seed, threads);
      for (const auto& t : e.per_trial) {
        ++faults->trials;
        if (t.result.failure != task::Failure::kWorldFault) continue;
        if (faults->faults++ == 0) faults->first = t.result.detail;
      }
      return Summary(e,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
    nlohmann::json row = {{"kick", name}, {"file", file}};
    row["embedded"] = run(embedded, o.threads, &embedded_faults);
    row["server"] = run(network, static_cast<int>(servers.size()), &server_faults);
    const double de = row["embedded"]["distance"], ds = row["server"]["distance"];
    // a "kick" that moves the ball less than this (standing) has no ratio
    constexpr double kMinKick = 0.1;
    const bool kick = de >= kMinKick;
    row["distance_ratio"] = kick ? nlohmann::json(ds / de) : nlohmann::json();
    row["within_15_percent"] =
        kick ? nlohmann::json(std::abs(ds / de - 1) <= 0.15) : nlohmann::json();
    row["same_failures"] = (row["embedded"]["fall_rate"].get<double>() > 0.5) ==
                           (row["server"]["fall_rate"].get<double>() > 0.5);
    if (!o.json) {
      std::fprintf(stderr, "transfer: %s done (embedded %.2f m, server %.2f m)\n", name.c_str(), de,
                   ds);
    }
    rows.push_back(row);
  }
  nlohmann::json j = {{"kicks", rows},     {"trials", o.trials},       {"seed", o.seed},
                      {"sim", o.sim.sims}, {"physics", o.sim.physics}, {"robot_type", o.type}};
  auto fail_if_all_faults = [&] {
    for (const auto& [world, faults] : {std::pair{"on " + servers[0].ToString(), server_faults},
                                        std::pair{std::string("embedded"), embedded_faults}}) {
      if (faults.trials > 0 && faults.faults == faults.trials) {
        throw WorldFaultRun("every trial (" + std::to_string(faults.trials) + ") " + world +
                            " hit a world fault (" + faults.first +
                            "): that world measured no kick");
      }
    }
  };
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    fail_if_all_faults();
    return;
  }
  PrintTransferTable(rows);
  std::printf("(%d trials per kick and world, seed %llu; the server: %s)\n", o.trials,
              static_cast<unsigned long long>(o.seed), servers[0].ToString().c_str());
  fail_if_all_faults();
}

}  // namespace

void RegisterTransfer(CLI::App& app) {
  auto o = std::make_shared<TransferOpts>();

  CLI::App* cmd = app.add_subcommand(
      "transfer",
      "every shipped kick on the embedded world and on a SimSpark server, the same seeded trials");
  cmd->add_option("skills", o->skills, "skill files (default: the shipped kicks)");
  cmd->add_option("--params", o->params, "parameter files for .skl skills");
  cmd->add_option("--trials", o->trials, "trials per kick and world")->check(kPositive);
  cmd->add_option("--seed", o->seed, "seed of the trial noise (the same trials on both worlds)");
  cmd->add_option("--threads", o->threads, "embedded worker threads")->check(kPositive);
  cmd->add_option("--settle", o->settle, "seconds standing before the skill")->check(kNonNegative);
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddSimOptions(cmd, &o->sim);
  cmd->callback([o] { RunTransfer(*o); });
}

}  // namespace ksobi::app
