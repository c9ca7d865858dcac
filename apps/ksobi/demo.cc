// `ksobi demo`: the whole KS + O pipeline of the thesis on the embedded simulation:
// observe the teacher into a seed (from its plant keyframe on), reduce it, optimize it with CMA-ES
// (initial, then the accuracy variant from the learned kick, the air-distance variant from the
// accuracy kick), evaluate every kick over 200 noisy trials, print Table 1, evaluate the shipped
// kick-off pair against the formations (the Table 3 analogue) and write the report. Every step
// leaves its files in the run directory; a resumed demo skips what is done and continues
// interrupted optimizations.

#include <mujoco/mujoco.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/format.h"
#include "ksobi/eval/kick_objective.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/eval/validation.h"
#include "ksobi/report/report.h"
#include "ksobi/sampling/observation.h"
#include "ksobi/sampling/sampler.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/start_search.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::atomic<bool> g_demo_stop{false};
void OnDemoSignal(int) { g_demo_stop = true; }

struct Budget {
  int population = 20, generations_initial = 100, generations_variant = 50, eval_trials = 200;
  int trials_initial = 3, trials_variant = 3;  ///< noisy trials per candidate (mean fitness)
  int keyframes_after_kick =
      10;  ///< keyframes after the kick keyframe still optimized (the rest: recovery, frozen)
  int start_search_trials = 6;  ///< trials per point of the start-pose grid search
  double sigma0 = 1.0;  ///< initial CMA-ES step (deg for angles and yaw, cm for the start x/y)
  double sigma0_variant = 1.0;  ///< the variants refine the learned kick: a smaller step
  int validation_trials =
      40;  ///< trials deciding among the best candidate, the final mean and the run's start
  double max_fall_rate =
      0.05;                  ///< a validated option above this fall rate is chosen only if all are
  int kickoff_trials = 200;  ///< kickoffs of the shipped pair per formation (the Table 3 analogue)
};

Budget BudgetFor(const std::string& name) {
  Budget b;
  if (name == "full") {
    b.population = 200;
    b.generations_initial = 400;
    b.generations_variant = 400;
  } else if (name == "tiny") {  // tests
    b.population = 6;
    b.generations_initial = 3;
    b.generations_variant = 2;
    b.trials_initial = b.trials_variant = 1;
    b.start_search_trials = 1;
    b.eval_trials = 4;
    b.validation_trials = 2;
    b.kickoff_trials = 2;
  }
  return b;
}

void WriteText(const std::string& path, const std::string& text) { WriteFileAtomic(path, text); }

json RowJson(const std::string& name, const task::Evaluation& e) {
  const int n = e.trials;
  std::vector<double> d;
  int falls = 0;
  for (const auto& t : e.per_trial) {
    d.push_back(t.result.ball_final.x());
    falls += t.result.failure == task::Failure::kFell;
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  auto sd = [&](const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1));
  };
  // angle and air distance of the kicks that did not fail (a failed trial has no direction)
  std::vector<double> a_ok, air_ok;
  for (const auto& t : e.per_trial) {
    if (t.result.failure != task::Failure::kNone) continue;
    a_ok.push_back(t.result.angle_offset_deg);
    air_ok.push_back(t.result.air_distance);
  }
  const double md = mean(d), se = n > 0 ? sd(d) / std::sqrt(static_cast<double>(n)) : 0.0;
  return {{"name", name},
          {"mean_distance", md},
          {"stderr", se},
          {"ci95", {md - 1.96 * se, md + 1.96 * se}},
          {"fall_rate", n ? static_cast<double>(falls) / n : 0.0},
          {"failure_rate", n ? static_cast<double>(e.failures) / n : 0.0},
          {"trials", n},
          {"fitness", e.fitness},
          {"angle_error_deg", mean(a_ok)},
          {"angle_error_sd_deg", sd(a_ok)},
          {"air_distance", mean(air_ok)},
          {"air_distance_sd", sd(air_ok)},
          {"kicks_without_failure", static_cast<int>(a_ok.size())},
          {"max_height", [&] {
             double h = 0;
             for (const auto& t : e.per_trial) h += t.result.max_height;
             return n ? h / n : 0.0;
           }()}};
}

json TrialsJson(const std::string& name, const task::Evaluation& e) {
  json trials = json::array(), traj = json::array();
  for (const auto& t : e.per_trial) {
    const auto& r = t.result;
    trials.push_back(
        {{"ball_final", {r.ball_final.x(), r.ball_final.y()}},
         {"angle_offset_deg", r.angle_offset_deg},
         {"air_distance", r.air_distance},
         {"max_height", r.max_height},
         {"seed", t.seed},
         {"failure",
          r.failure == task::Failure::kNone ? json() : json(task::FailureName(r.failure))}});
  }
  // one representative flight: the first trial without failure (else the first)
  const task::TrialOutcome* rep = e.per_trial.empty() ? nullptr : &e.per_trial.front();
  for (const auto& t : e.per_trial) {
    if (t.result.failure == task::Failure::kNone) {
      rep = &t;
      break;
    }
  }
  if (rep) {
    traj.push_back(
        {rep->result.ball_start.x(), rep->result.ball_start.y(), rep->result.ball_start.z()});
    for (const auto& p : rep->result.trajectory) traj.push_back({p.x(), p.y(), p.z()});
  }
  return {{"name", name}, {"trials", trials}, {"trajectory", traj}};
}

}  // namespace

void RegisterDemo(CLI::App& app) {
  struct Opts {
    std::string out, budget = "quick", resume,
                     teacher = std::string(KSOBI_DATA_DIR) + "/skills/teacher_kick.xml";
    int threads = 0;
    uint64_t seed = 1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "the thesis's KS + O pipeline end to end: Table 1 and an HTML report");
  cmd->add_option("--out", o->out, "run directory (default runs/demo-<timestamp>)");
  cmd->add_option("--budget", o->budget,
                  "quick (minutes) | full (the thesis: 200 x 400 per optimization)")
      ->check(CLI::IsMember({"quick", "full", "tiny"}));
  cmd->add_option("--threads", o->threads, "worker threads (0: all cores)");
  cmd->add_option("--seed", o->seed, "seed of everything random");
  cmd->add_option("--resume", o->resume, "continue the demo in this directory");
  cmd->add_option("--teacher", o->teacher, "teacher skill to observe");
  cmd->callback([o] {
    using Clock = std::chrono::steady_clock;
    const auto t_start = Clock::now();
    Opts opt = *o;
    std::string dir = opt.resume.empty() ? opt.out : opt.resume;
    if (dir.empty()) {
      char stamp[32];
      const std::time_t now = std::time(nullptr);
      std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
      dir = std::string("runs/demo-") + stamp;
    }
    if (!opt.resume.empty()) {
      const json c = json::parse(ReadFile(dir + "/config.json"));
      opt.budget = c.at("budget");
      opt.seed = c.at("seed");
      opt.teacher = c.at("teacher");
    }
    fs::create_directories(dir + "/eval");
    const Budget b = BudgetFor(opt.budget);
    const int threads = opt.threads > 0
                            ? opt.threads
                            : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::signal(SIGINT, OnDemoSignal);
    std::signal(SIGTERM, OnDemoSignal);
    auto say = [&](const char* fmt, auto... args) {
      const double t = std::chrono::duration<double>(Clock::now() - t_start).count();
      std::fprintf(stderr, "[%6.1fs] ", t);
      std::fprintf(stderr, fmt, args...);
      std::fprintf(stderr, "\n");
    };
    json config = {{"budget", opt.budget},
                   {"seed", opt.seed},
                   {"teacher", opt.teacher},
                   {"threads", threads},
                   {"population", b.population},
                   {"generations_initial", b.generations_initial},
                   {"generations_variants", b.generations_variant},
                   {"trials_per_candidate_initial", b.trials_initial},
                   {"trials_per_candidate_variants", b.trials_variant},
                   {"max_fall_rate_of_chosen", b.max_fall_rate},
                   {"keyframes_after_kick_optimized", b.keyframes_after_kick},
                   {"start_search_trials", b.start_search_trials},
                   {"sigma0", b.sigma0},
                   {"sigma0_variants", b.sigma0_variant},
                   {"evaluation_trials", b.eval_trials},
                   {"kickoff_trials", b.kickoff_trials},
                   {"validation_trials", b.validation_trials},
                   {"sampling_every_cycles", 3},
                   {"mujoco_version", mj_versionString()},
                   {"ksobi_version", KSOBI_VERSION},
                   {"cores", std::thread::hardware_concurrency()}};
    WriteText(dir + "/config.json", config.dump(1) + "\n");

    const auto model = sim::WorldModel::Create(sim::MakeScene(1, 0));
    const auto& nao = model->description(0);
    task::WorldFactory wf = [model] { return std::make_unique<sim::MujocoWorld>(model, 1); };

    // 1. keyframe sampling: observe the teacher every 3 cycles
    const skill::Skill teacher = skill::LoadSkill(opt.teacher);
    const bool teacher_slot = skill::UsesSlotExecutor(opt.teacher, teacher);
    const task::StartPose start = task::SkillStartPose(teacher);
    skill::Skill seed;
    if (fs::exists(dir + "/seed.json")) {
      seed = skill::LoadSkill(dir + "/seed.json");
    } else {
      sim::MujocoWorld w(model, opt.seed);
      sampling::LiveTeacher source(w, 0, nao, teacher, start.dx, start.dy, start.yaw,
                                   skill::kDefaultSettle, teacher_slot);
      sampling::SamplerConfig sc;
      sc.every = 3;
      sc.name = "seed";
      sampling::SampleResult res = sampling::SampleSkill(source, sc);
      skill::Skill full = res.skill;
      const int clamped = skill::ClampToRanges(&full, nao);
      skill::SetStartPose(&full, start.dx, start.dy, start.yaw);
      skill::SaveSkills(dir + "/seed_full.json", {full});
      say("observed the teacher %s: %zu keyframes every 3 cycles, plant keyframe %d, kick keyframe "
          "%d (%d targets clamped to the joint ranges)",
          teacher.name.c_str(), full.keyframes.size(), res.plant_keyframe, res.kick_keyframe,
          clamped);
      // the keyframes before the plant foot removed (the thesis): the seed starts where the
      // teacher stood at its plant keyframe, in that pose
      seed = full;
      if (res.plant_keyframe > 0 && res.has_plant_pose) {
        seed = skill::TrimBefore(full, res.plant_keyframe, nao, nao.StandingPose());
        skill::SetStartPose(&seed, res.plant_dx, res.plant_dy, res.plant_yaw);
        say("seed: the %zu keyframes from the plant on, starting at the teacher's plant pose dx "
            "%.3f dy %.3f yaw %.1f",
            seed.keyframes.size(), res.plant_dx, res.plant_dy, res.plant_yaw);
      }
      seed.name = "seed";
      skill::SaveSkills(dir + "/seed.json", {seed});
    }
    // 2. parameter reduction: the thesis's heuristics, and the recovery after the kick frozen
    auto reduction_for = [&](const skill::Skill& s) {
      reduce::ReductionConfig rc;
      rc.last_keyframe = reduce::LastKeyframeAfterKick(s, b.keyframes_after_kick);
      return rc;
    };
    const auto params = std::make_shared<const reduce::Parametrization>(
        reduce::Parametrization::Build(seed, nao, reduction_for(seed)));
    WriteText(dir + "/reduction.json", params->ToJson());
    WriteText(dir + "/reduction.txt", params->summary().Report() + "\n");
    say("reduced: %d keyframes x %d joints = %d angles -> %d parameters (+%d start pose)",
        params->summary().keyframes, params->summary().joints, params->summary().total_angles,
        params->summary().angle_params, params->summary().start_params);

    // evaluations over the noisy trials (cached in eval/<row>.json and summary rows)
    json summary = fs::exists(dir + "/summary.json") ? json::parse(ReadFile(dir + "/summary.json"))
                                                     : json::object();
    auto evaluate = [&](const std::string& row, const skill::Skill& s, const task::StartPose& st,
                        bool slot, const std::string& fitness) {
      if (summary.contains(row)) return;
      task::KickTaskConfig tc;
      tc.slot_executor = slot;
      task::FitnessConfig f;
      f.name = fitness;
      const task::Evaluation e = task::EvaluateSkill(
          wf, task::KickTask(tc), f, s, st, b.eval_trials,
          task::TrialSeed(opt.seed, 1000 + static_cast<int>(summary.size())), threads, true);
      summary[row] = RowJson(s.name, e);
      WriteText(dir + "/eval/" + row + ".json", TrialsJson(s.name, e).dump() + "\n");
      WriteText(dir + "/summary.json", summary.dump(1) + "\n");
      say("%-8s %6.2f m +- %.2f, fall rate %.1f %% (%d trials)", row.c_str(),
          summary[row]["mean_distance"].get<double>(), summary[row]["stderr"].get<double>(),
          100 * summary[row]["fall_rate"].get<double>(), e.trials);
    };
    evaluate("teacher", teacher, start, teacher_slot, "initial");
    const task::StartPose seed_start = task::SkillStartPose(seed);
    evaluate("seed", seed, seed_start, false, "initial");

    // 3. optimizations
    auto optimize = [&](const std::string& name, const skill::Skill& from,
                        const std::string& fitness, int generations,
                        uint64_t seed_offset) -> std::pair<skill::Skill, bool> {
      const std::string run = dir + "/opt_" + name;
      auto p = std::make_shared<const reduce::Parametrization>(
          reduce::Parametrization::Build(from, nao, reduction_for(from)));
      eval::KickObjectiveConfig kc;
      kc.fitness.name = fitness;
      kc.trials = fitness == "initial" ? b.trials_initial : b.trials_variant;
      const eval::KickObjective objective(p, kc);
      auto backend = eval::MakeThreadBackend(objective.Factory(wf), threads);
      eval::OptimizeConfig oc;
      oc.population = b.population;
      oc.generations = generations;
      oc.seed = opt.seed + seed_offset;
      oc.sigma0 = fitness == "initial" ? b.sigma0 : b.sigma0_variant;
      std::unique_ptr<eval::OptimizationRun> r;
      if (fs::exists(run + "/checkpoint.json")) {
        r = eval::OptimizationRun::Resume(objective, *backend, oc, run);
      } else {
        json rc = {{"fitness", fitness}, {"population", b.population}, {"generations", generations},
                   {"seed", oc.seed},    {"parameters", p->size()},    {"from", from.name}};
        r = std::make_unique<eval::OptimizationRun>(objective, *backend, oc, run,
                                                    rc.dump(1) + "\n");
      }
      say("optimizing %s (fitness %s): %d parameters, population %d, %d generations", name.c_str(),
          fitness.c_str(), p->size(), b.population, generations);
      const auto t0 = Clock::now();
      const eval::RunSummary s = r->Run(
          [&](const eval::GenerationStats& st, int total) {
            if (st.generation % 5 && st.generation != total) return;
            const double el = std::chrono::duration<double>(Clock::now() - t0).count();
            say("  %s gen %lld/%d best %.2f so far %.2f mean %.2f fail %d/%d %.0f evals/s ETA "
                "%.0fs",
                name.c_str(), static_cast<long long>(st.generation), total, st.best,
                std::isfinite(st.best_so_far) ? st.best_so_far : -1.0, st.mean, st.failures,
                b.population, st.evals_per_s,
                el / std::max<int64_t>(1, st.generation) * (total - st.generation));
          },
          &g_demo_stop);
      if (s.interrupted) return {from, false};
      // with one noisy trial per candidate the best single evaluation is often a lucky one:
      // pick between it and the final mean of the distribution on validation trials
      std::vector<eval::ValidationOption> options;
      if (fs::exists(run + "/best.json"))
        options.push_back({"best", skill::LoadSkill(run + "/best.json")});
      {
        skill::Skill ms;
        task::StartPose mp;
        std::string error;
        if (objective.Decode(s.mean_x, &ms, &mp, &error)) {
          skill::SetStartPose(&ms, mp.dx, mp.dy, mp.yaw);
          eval::MarkAsFinalMean(fitness, s.generations, oc.seed, &ms);
          options.push_back({"mean", ms});
        }
      }
      // and the skill the run started from: an optimization that only found lucky candidates
      // (fitness on 2-3 noisy trials) must not make the kick worse than its start
      options.push_back({"start", from});
      task::FitnessConfig f;
      f.name = fitness;
      task::KickTaskConfig tc;
      task::AdaptTaskToFitness(f, &tc);
      const uint64_t vseed = task::TrialSeed(opt.seed, 5000 + static_cast<int>(seed_offset));
      const eval::ValidationChoice choice = eval::ChooseByValidation(
          wf, task::KickTask(tc), f, options, b.validation_trials, vseed, threads, b.max_fall_rate);
      for (const auto& v : choice.results) {
        say("  %s: validation of the %s over %d trials: fitness %.2f, fall rate %.1f %%",
            name.c_str(), v.label.c_str(), v.trials, v.fitness, 100 * v.fall_rate);
      }
      WriteText(run + "/validation.json", choice.ToJson(b.max_fall_rate, vseed));
      skill::Skill chosen = options[choice.chosen].skill;
      const std::string which = options[choice.chosen].label;
      chosen.metadata["chosen_from"] = which;
      skill::SaveSkills(run + "/chosen.json", {chosen});
      return {chosen, true};
    };
    // the seed's start pose: a grid search around the teacher's (the sampled steps do not
    // land exactly where the teacher's do); CMA-ES starts from the best point
    skill::Skill aligned = seed;
    {
      task::StartSearchResult sr;
      if (fs::exists(dir + "/start_search.json")) {
        const json j = json::parse(ReadFile(dir + "/start_search.json"));
        sr.best = {j.at("best").at("dx"), j.at("best").at("dy"), j.at("best").at("yaw")};
        sr.best_fitness = j.at("best_fitness");
      } else {
        task::StartSearchConfig sc;
        sc.trials = b.start_search_trials;
        sr = task::SearchStartPose(wf, task::KickTask({}), {}, seed, seed_start, sc,
                                   task::TrialSeed(opt.seed, 3000), threads);
        WriteText(dir + "/start_search.json", sr.ToJson());
      }
      skill::SetStartPose(&aligned, sr.best.dx, sr.best.dy, sr.best.yaw);
      say("start pose of the seed: dx %.3f dy %.3f yaw %.1f (the teacher's at the plant: dx %.3f "
          "dy %.3f): mean fitness %.2f",
          sr.best.dx, sr.best.dy, sr.best.yaw, seed_start.dx, seed_start.dy, sr.best_fitness);
    }
    auto [learned, ok1] = optimize("initial", aligned, "initial", b.generations_initial, 0);
    if (!ok1) {
      say("interrupted: resume with  ksobi demo --resume %s", dir.c_str());
      return;
    }
    learned.name = "learned";
    evaluate("learned", learned, task::SkillStartPose(learned), false, "initial");
    auto [accuracy, ok2] = optimize("accuracy", learned, "accuracy", b.generations_variant, 1);
    if (!ok2) {
      say("interrupted: resume with  ksobi demo --resume %s", dir.c_str());
      return;
    }
    accuracy.name = "accuracy";
    evaluate("accuracy", accuracy, task::SkillStartPose(accuracy), false, "accuracy");
    auto [air, ok3] = optimize("air", accuracy, "air", b.generations_variant, 2);
    if (!ok3) {
      say("interrupted: resume with  ksobi demo --resume %s", dir.c_str());
      return;
    }
    air.name = "air";
    evaluate("air", air, task::SkillStartPose(air), false, "air");
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);

    // 4. Table 1
    std::printf("\nTable 1 (%s budget, seed %llu, %d trials each)\n", opt.budget.c_str(),
                static_cast<unsigned long long>(opt.seed), b.eval_trials);
    std::printf("%-9s %10s %8s %17s %9s  %s\n", "kick", "avg dist", "stderr", "95% CI", "fall rate",
                "notes");
    for (const char* row : {"teacher", "seed", "learned", "accuracy", "air"}) {
      if (!summary.contains(row)) continue;
      const json& r = summary[row];
      std::string notes;
      char buf[128];
      if (std::string(row) == "accuracy") {
        std::snprintf(buf, sizeof buf, "angle error %.1f +- %.1f deg",
                      r["angle_error_deg"].get<double>(), r["angle_error_sd_deg"].get<double>());
        notes = buf;
      }
      if (std::string(row) == "air") {
        std::snprintf(buf, sizeof buf, "air distance %.2f +- %.2f m",
                      r["air_distance"].get<double>(), r["air_distance_sd"].get<double>());
        notes = buf;
      }
      std::printf("%-9s %9.2fm %7.2fm  [%6.2f, %6.2f] %8.1f%%  %s\n", row,
                  r["mean_distance"].get<double>(), r["stderr"].get<double>(),
                  r["ci95"][0].get<double>(), r["ci95"][1].get<double>(),
                  100 * r["fall_rate"].get<double>(), notes.c_str());
    }

    // 5. behaviour integration: the shipped toucher + kicker pair's kick-offs, without
    // opponents and against every shipped formation (the Table 3 analogue), and the learning
    // curve of the joint optimization that made the pair, for the report's kickoff section
    const std::string kdir = dir + "/kickoff";
    json kick_off;
    if (fs::exists(kdir + "/kickoff_eval.json")) {
      kick_off = json::parse(ReadFile(kdir + "/kickoff_eval.json"));
    } else {
      say("kick-offs of the shipped toucher + kicker: %d trials without opponents and per "
          "formation",
          b.kickoff_trials);
      KickoffEvalOptions ko;
      ko.formation = "all";
      ko.trials = b.kickoff_trials;
      ko.seed = opt.seed;
      ko.threads = threads;
      ko.json = true;
      ko.out = kdir;
      kick_off = EvaluateKickoffTable(ko);
    }
    const std::string curve = std::string(KSOBI_DATA_DIR) + "/skills/kickoff_optimization.csv";
    if (fs::exists(curve) && !fs::exists(kdir + "/stats.csv"))
      fs::copy_file(curve, kdir + "/stats.csv");
    std::printf(
        "\nKick-offs (the Table 3 analogue; %d trials each, toucher + kicker shipped in "
        "data/skills)\n",
        kick_off.at("trials").get<int>());
    std::printf("%-16s %8s %9s %15s %17s\n", "opponents", "goals", "failures", "kick-off->goal",
                "1st touch->goal");
    std::vector<json> rows = {kick_off};
    if (kick_off.contains("formations"))
      for (const auto& f : kick_off["formations"]) rows.push_back(f);
    for (const json& r : rows) {
      auto secs = [](const json& v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f s", v.is_null() ? 0.0 : v.get<double>());
        return v.is_null() ? std::string("-") : std::string(buf);
      };
      std::printf("%-16s %7.1f%% %9d %15s %17s\n", r.at("formation").get<std::string>().c_str(),
                  100 * r.at("goal_rate").get<double>(), r.at("failures").get<int>(),
                  secs(r.at("mean_time_to_goal_s")).c_str(),
                  secs(r.at("mean_time_touch_to_goal_s")).c_str());
    }
    config["wall_seconds"] = std::chrono::duration<double>(Clock::now() - t_start).count();
    WriteText(dir + "/config.json", config.dump(1) + "\n");
    const std::string html = report::WriteReport(dir, dir + "/report.html");
    std::printf("\nwrote %s (%.0f s)\n", html.c_str(), config["wall_seconds"].get<double>());
  });
}

}  // namespace ksobi::app
