#include "ksobi/learn/demo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "ksobi/behavior/approach/approach_eval.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/common/record.h"
#include "ksobi/learn/choice.h"
#include "ksobi/learn/kick_objective.h"
#include "ksobi/learn/kickoff_run.h"
#include "ksobi/learn/observe.h"
#include "ksobi/results/sample.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/formation.h"
#include "ksobi/task/start_search.h"

namespace ksobi::learn {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

using results::Mean;

// the configuration, the budget's sizes and the threads in effect
json Record(DemoConfig c, const Budget& b, int threads) {
  c.threads = threads;
  json j = ToRecord(c);
  j.update(ToRecord(b));
  j["cores"] = std::thread::hardware_concurrency();
  return j;
}

// the demo's state while it runs
struct Demo {
  DemoConfig config;
  Budget budget;
  std::string dir;
  const RunControl& control;
  int threads = 1;
  sim::WorldFactory worlds;
  robot::NaoDescription nao;
  std::vector<results::KickSummary> rows;

  reduce::ReductionConfig ReductionFor(const skill::Skill& s) const {
    reduce::ReductionConfig rc;
    rc.last_keyframe = reduce::LastKeyframeAfterKick(s, budget.keyframes_after_kick);
    return rc;
  }

  bool Has(const std::string& key) const {
    for (const auto& r : rows)
      if (r.key == key) return true;
    return false;
  }

  // an evaluation over the noisy trials, cached in eval/<row>.json and summary.json
  void Evaluate(const std::string& row, const skill::Skill& s, bool slot,
                const std::string& fitness) {
    if (Has(row)) return;
    task::KickTaskConfig tc;
    tc.slot_executor = slot;
    task::FitnessConfig f;
    f.name = fitness;
    const task::Evaluation e = task::EvaluateSkill(
        worlds, task::KickTask(tc), f, s, task::SkillStartPose(s), budget.eval_trials,
        task::TrialSeed(config.seed, 1000 + static_cast<int>(rows.size())), threads, true);
    rows.push_back(SummarizeKicks(row, s.name, e));
    WriteFileAtomic(dir + "/eval/" + row + ".json",
                    results::KickEvalJson(KickEvalOf(row, s.name, e)));
    WriteFileAtomic(dir + "/summary.json", results::SummaryJson(rows));
    const auto& k = rows.back();
    control.Log(Format("%-8s %6.2f m +- %.2f, fall rate %.1f %% (%d trials)", row.c_str(),
                       k.mean_distance, k.stderr_m, 100 * k.fall_rate, e.trials));
  }

  skill::Skill Observe() {
    if (fs::exists(dir + "/seed.json")) return skill::LoadSkill(dir + "/seed.json");
    ObserveConfig oc;
    oc.teacher = config.teacher;
    oc.skill_params = config.teacher_params;
    oc.sampler.every = budget.sampling_every;
    oc.seed_name = "seed";
    oc.world_seed = config.seed;  // the observation's world has the demo's seed
    oc.trim = "if found";
    Observed o = learn::Observe(oc);
    const sampling::SampleResult& res = o.sampled;
    skill::SaveSkills(dir + "/seed_full.json", {o.full});
    control.Log(
        Format("observed the teacher %s: %zu keyframes every %d cycles, plant keyframe "
               "%d, kick keyframe %d (%d targets clamped to the joint ranges)",
               o.teacher.name.c_str(), o.full.keyframes.size(), budget.sampling_every,
               res.plant_keyframe, res.kick_keyframe, o.clamped));
    // the keyframes before the plant foot removed (the thesis): the seed starts where the
    // teacher stood at its plant keyframe, in that pose
    if (o.trimmed) {
      control.Log(
          Format("seed: the %zu keyframes from the plant on, starting at the teacher's "
                 "plant pose dx %.3f dy %.3f yaw %.1f",
                 o.seed.keyframes.size(), res.plant_dx, res.plant_dy, res.plant_yaw));
    }
    o.seed.name = "seed";
    skill::SaveSkills(dir + "/seed.json", {o.seed});
    return o.seed;
  }

  // the seed's start pose: a grid search around the teacher's (the sampled steps do not land
  // exactly where the teacher's do); CMA-ES starts from the best point
  skill::Skill Align(const skill::Skill& seed) {
    const task::StartPose seed_start = task::SkillStartPose(seed);
    task::StartSearchResult sr;
    if (fs::exists(dir + "/start_search.json")) {
      const std::string p = dir + "/start_search.json";
      const json j = ParseJson(ReadFile(p), p);
      sr.best = {j.at("best").at("dx"), j.at("best").at("dy"), j.at("best").at("yaw")};
      sr.best_fitness = j.at("best_fitness");
    } else {
      task::StartSearchConfig sc;
      sc.trials = budget.start_search_trials;
      sr = task::SearchStartPose(worlds, task::KickTask({}), {}, seed, seed_start, sc,
                                 task::TrialSeed(config.seed, 3000), threads);
      WriteFileAtomic(dir + "/start_search.json", sr.ToJson());
    }
    skill::Skill aligned = seed;
    skill::SetStartPose(&aligned, sr.best.dx, sr.best.dy, sr.best.yaw);
    control.Log(
        Format("start pose of the seed: dx %.3f dy %.3f yaw %.1f (the teacher's at the "
               "plant: dx %.3f dy %.3f): mean fitness %.2f",
               sr.best.dx, sr.best.dy, sr.best.yaw, seed_start.dx, seed_start.dy, sr.best_fitness));
    return aligned;
  }

  // one optimization in opt_<name>, resumed if it has a checkpoint; the choice among its best,
  // its final mean and its start; false if it was interrupted
  bool Optimize(const std::string& name, const skill::Skill& from, const std::string& fitness,
                int generations, uint64_t seed_offset, skill::Skill* chosen) {
    const std::string run = dir + "/opt_" + name;
    auto p = std::make_shared<const reduce::Parametrization>(
        reduce::Parametrization::Build(from, nao, ReductionFor(from)));
    KickObjectiveConfig kc;
    kc.fitness.name = fitness;
    kc.trials = fitness == "initial" ? budget.trials_initial : budget.trials_variant;
    const KickObjective objective(p, kc);
    auto backend = eval::MakeThreadBackend(objective.Factory(worlds), threads);
    eval::OptimizeConfig oc;
    oc.population = budget.population;
    oc.generations = generations;
    oc.seed = config.seed + seed_offset;
    oc.sigma0 = fitness == "initial" ? budget.sigma0 : budget.sigma0_variant;
    const bool resume = fs::exists(run + "/checkpoint.json");
    if (!resume) {
      json rc = {{"fitness", fitness},         {"population", budget.population},
                 {"generations", generations}, {"seed", oc.seed},
                 {"parameters", p->size()},    {"from", from.name}};
      WriteRunRecord(run, "demo optimization", rc);
    }
    control.Log(Format("optimizing %s (fitness %s): %d parameters, population %d, %d generations",
                       name.c_str(), fitness.c_str(), p->size(), budget.population, generations));
    const eval::RunSummary s = RunGenerations(objective, *backend, oc, run, resume, name, control);
    if (s.interrupted) return false;
    // with few noisy trials per candidate the best single evaluation is often a lucky one:
    // pick among it, the final mean and the skill the run started from (an optimization that
    // only found lucky candidates must not make the kick worse than its start)
    std::vector<eval::ValidationOption> options = FinishedRunOptions(run, objective, s, oc.seed);
    options.push_back({"start", from});
    ChoiceConfig cc;
    cc.trials = budget.validation_trials;
    cc.seed = task::TrialSeed(config.seed, 5000 + static_cast<int>(seed_offset));
    cc.threads = threads;
    cc.max_fall_rate = budget.max_fall_rate;
    *chosen = ChooseAndSave(run, worlds, objective, options, cc, control)->skill;
    return true;
  }

  std::string Table1() const {
    std::string t =
        Format("Table 1 (%s budget, seed %llu, %d trials each)\n", config.budget.c_str(),
               static_cast<unsigned long long>(config.seed), budget.eval_trials);
    t += Format("%-9s %10s %8s %17s %9s  %s\n", "kick", "avg dist", "stderr", "95% CI", "fall rate",
                "notes");
    for (const char* key : results::kRows) {
      for (const auto& r : rows) {
        if (r.key != key) continue;
        std::string notes;
        if (r.key == "accuracy")
          notes = Format("angle error %.1f +- %.1f deg", r.angle_error_deg, r.angle_error_sd_deg);
        if (r.key == "air")
          notes = Format("air distance %.2f +- %.2f m", r.air_distance, r.air_distance_sd);
        t += Format("%-9s %9.2fm %7.2fm  [%6.2f, %6.2f] %8.1f%%  %s\n", key, r.mean_distance,
                    r.stderr_m, r.ci_lo, r.ci_hi, 100 * r.fall_rate, notes.c_str());
      }
    }
    return t;
  }

  // the shipped toucher + kicker pair's kick-offs, without opponents and against every
  // shipped formation, and the learning curve of the optimization that made the pair
  std::string Kickoffs() {
    const std::string kdir = dir + "/kickoff";
    json k;
    if (fs::exists(kdir + "/kickoff_eval.json")) {
      const std::string p = kdir + "/kickoff_eval.json";
      k = ParseJson(ReadFile(p), p);
    } else {
      control.Log(
          Format("kick-offs of the shipped toucher + kicker: %d trials without opponents "
                 "and per formation",
                 budget.kickoff_trials));
      KickoffEvalConfig ko;
      ko.toucher = config.data_dir + "/skills/kickoff_toucher.json";
      ko.kicker = config.data_dir + "/skills/kickoff_kicker.json";
      ko.formations = task::FormationFiles(config.data_dir + "/formations");
      ko.trials = budget.kickoff_trials;
      ko.seed = config.seed;
      ko.threads = threads;
      ko.out = kdir;
      k = EvaluateKickoffTable(ko, control);
    }
    const std::string curve = config.data_dir + "/skills/kickoff_optimization.csv";
    if (fs::exists(curve) && !fs::exists(kdir + "/stats.csv"))
      fs::copy_file(curve, kdir + "/stats.csv");
    std::string t = Format(
        "Kick-offs (the Table 3 analogue; %d trials each, toucher + kicker shipped in "
        "data/skills)\n",
        k.at("trials").get<int>());
    t += Format("%-16s %8s %9s %15s %17s\n", "opponents", "goals", "failures", "kick-off->goal",
                "1st touch->goal");
    std::vector<json> table = {k};
    if (k.contains("formations"))
      for (const auto& f : k["formations"]) table.push_back(f);
    auto secs = [](const json& v) {
      return v.is_null() ? std::string("-") : Format("%.2f s", v.get<double>());
    };
    for (const json& r : table) {
      t += Format("%-16s %7.1f%% %9d %15s %17s\n", r.at("formation").get<std::string>().c_str(),
                  100 * r.at("goal_rate").get<double>(), r.at("failures").get<int>(),
                  secs(r.at("mean_time_to_goal_s")).c_str(),
                  secs(r.at("mean_time_touch_to_goal_s")).c_str());
    }
    return t;
  }

  // the approach (thesis section 6) with the shipped learned kick and its approach parameters:
  // the fixed box with each stabilization, the third-size box, and from anywhere
  std::string Approaches() {
    const std::string adir = dir + "/approach";
    fs::create_directories(adir);
    const skill::Skill kick = skill::LoadSkill(config.data_dir + "/skills/learned_kick.json");
    const std::string pfile = config.data_dir + "/approach/learned_kick.json";
    behavior::ApproachParams params =
        fs::exists(pfile) ? behavior::LoadApproachParams(pfile) : behavior::ApproachParams{};
    const behavior::WalkParams walk =
        behavior::LoadWalkParams(config.data_dir + "/walk/" + params.walk_set + ".json", 0);
    struct Exp {
      const char* file;
      const char* mode;
      double box;
      bool anywhere;
    };
    const Exp exps[] = {{"box_keyframe", "keyframe", 0.1, false},
                        {"box_dynamic", "dynamic", 0.1, false},
                        {"box_momentum", "momentum", 0.1, false},
                        {"box_third_momentum", "momentum", 0.1 / 3, false},
                        {"anywhere", "", 0, true}};
    std::string t =
        Format("Approach and kick (learned_kick, %d trials each)\n", budget.approach_trials);
    t += Format("%-22s %-9s %9s %15s %7s %9s\n", "experiment", "stabilize", "success", "95% CI",
                "falls", "distance");
    for (const Exp& x : exps) {
      const std::string file = adir + "/" + x.file + ".json";
      json j;
      if (fs::exists(file)) {
        j = ParseJson(ReadFile(file), file);
      } else {
        behavior::ApproachParams p = params;
        if (*x.mode) p.mode = behavior::StabilizeModeFromName(x.mode);
        behavior::ApproachRunConfig rc;
        rc.trials = x.anywhere ? std::max(2, budget.approach_trials / 2) : budget.approach_trials;
        rc.seed = config.seed;
        rc.threads = threads;
        rc.box_m = x.box;
        rc.reference_trials = std::max(2, std::min(20, budget.approach_trials));
        control.Log(Format("approach: %s, %d trials", x.file, rc.trials));
        const behavior::ApproachEvaluation e =
            x.anywhere ? behavior::RunAnywhere(worlds, kick, p, walk, rc)
                       : behavior::RunBoxExperiment(worlds, kick, p, walk, rc);
        j = behavior::ApproachEvaluationToJson(e, true);
        WriteFileAtomic(file, j.dump() + "\n");
      }
      t +=
          Format("%-22s %-9s %8.1f%% %6.1f-%5.1f%% %6.1f%% %8.2f m\n", x.file,
                 j.at("stabilize").get<std::string>().c_str(),
                 100 * j.at("success_rate").get<double>(), 100 * j.at("ci95")[0].get<double>(),
                 100 * j.at("ci95")[1].get<double>(), 100 * j.at("fall_rate").get<double>(),
                 j.at("mean_distance_m").is_number() ? j.at("mean_distance_m").get<double>() : 0.0);
    }
    return t;
  }
};

}  // namespace

Budget BudgetFor(const std::string& name) {
  Budget b;
  if (name == "full") {
    b.population = 200;
    b.generations_initial = 400;
    b.generations_variant = 400;
    b.approach_trials = 1000;
  } else if (name == "tiny") {
    b.population = 6;
    b.generations_initial = 3;
    b.generations_variant = 2;
    b.trials_initial = b.trials_variant = 1;
    b.start_search_trials = 1;
    b.eval_trials = 4;
    b.validation_trials = 2;
    b.kickoff_trials = 2;
    b.approach_trials = 4;
  } else if (name != "quick") {
    throw InputError("--budget", 0, "expected quick, full or tiny, got '" + name + "'");
  }
  return b;
}

results::KickSummary SummarizeKicks(const std::string& key, const std::string& name,
                                    const task::Evaluation& e) {
  const int n = e.trials;
  std::vector<double> d, a_ok, air_ok;
  int falls = 0;
  double h = 0;
  for (const auto& t : e.per_trial) {
    d.push_back(t.result.ball_final.x());
    falls += t.result.failure == task::Failure::kFell;
    h += t.result.max_height;
    // angle and air distance of the kicks that did not fail (a failed trial has no direction)
    if (t.result.failure != task::Failure::kNone) continue;
    a_ok.push_back(t.result.angle_offset_deg);
    air_ok.push_back(t.result.air_distance);
  }
  results::KickSummary k;
  k.key = key;
  k.name = name;
  k.mean_distance = Mean(d);
  k.stderr_m = results::StandardError(d);
  k.ci_lo = k.mean_distance - 1.96 * k.stderr_m;
  k.ci_hi = k.mean_distance + 1.96 * k.stderr_m;
  k.fall_rate = n ? static_cast<double>(falls) / n : 0.0;
  k.failure_rate = n ? static_cast<double>(e.failures) / n : 0.0;
  k.trials = n;
  k.fitness = e.fitness;
  k.angle_error_deg = Mean(a_ok);
  k.angle_error_sd_deg = results::SampleSd(a_ok);
  k.air_distance = Mean(air_ok);
  k.air_distance_sd = results::SampleSd(air_ok);
  k.kicks_without_failure = static_cast<int64_t>(a_ok.size());
  k.max_height = n ? h / n : 0.0;
  return k;
}

results::KickEval KickEvalOf(const std::string& key, const std::string& name,
                             const task::Evaluation& e) {
  results::KickEval out;
  out.key = key;
  out.name = name;
  for (const auto& t : e.per_trial) {
    const auto& r = t.result;
    results::Trial tr;
    tr.x = r.ball_final.x();
    tr.y = r.ball_final.y();
    tr.angle_offset_deg = r.angle_offset_deg;
    tr.air_distance = r.air_distance;
    tr.max_height = r.max_height;
    tr.seed = t.seed;
    if (r.failure != task::Failure::kNone) tr.failure = task::FailureName(r.failure);
    out.trials.push_back(std::move(tr));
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
    const Vec3& b = rep->result.ball_start;
    out.trajectory.push_back({b.x(), b.y(), b.z()});
    for (const auto& p : rep->result.trajectory) out.trajectory.push_back({p.x(), p.y(), p.z()});
  }
  return out;
}

DemoResult RunDemo(DemoConfig config, const std::string& dir, const RunControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool resume = fs::exists(dir + "/config.json");
  if (resume) {
    // the budget, seed and teacher of the record; the threads as given now
    const int threads = config.threads;
    FromRecord(ReadRunRecord(dir), dir + "/config.json", &config);
    config.threads = threads;
  }
  fs::create_directories(dir + "/eval");
  Demo d{config,
         BudgetFor(config.budget),
         dir,
         control,
         ResolveThreads(config.threads),
         sim::MakeWorldFactory(sim::MakeScene(1, 0)),
         robot::MakeNao(0),
         {}};
  WriteRunRecord(dir, "demo", Record(config, d.budget, d.threads));
  if (fs::exists(dir + "/summary.json"))
    d.rows = results::ParseSummary(ReadFile(dir + "/summary.json"), dir + "/summary.json");

  DemoResult out;
  // 1. keyframe sampling: observe the teacher
  const skill::Skill teacher = skill::LoadSkill(config.teacher, "", config.teacher_params);
  const bool teacher_slot = skill::UsesSlotExecutor(config.teacher, teacher);
  const skill::Skill seed = d.Observe();
  // 2. parameter reduction: the thesis's heuristics, and the recovery after the kick frozen
  const reduce::Parametrization params =
      reduce::Parametrization::Build(seed, d.nao, d.ReductionFor(seed));
  WriteFileAtomic(dir + "/reduction.json", params.ToJson());
  WriteFileAtomic(dir + "/reduction.txt", params.summary().Report() + "\n");
  control.Log(
      Format("reduced: %d keyframes x %d joints = %d angles -> %d parameters (+%d start "
             "pose)",
             params.summary().keyframes, params.summary().joints, params.summary().total_angles,
             params.summary().angle_params, params.summary().start_params));
  d.Evaluate("teacher", teacher, teacher_slot, "initial");
  d.Evaluate("seed", seed, false, "initial");
  // 3. optimizations: initial from the aligned seed, accuracy from it, air from accuracy
  skill::Skill from = d.Align(seed);
  struct Step {
    const char* name;
    int generations;
  };
  const Step steps[] = {{"initial", d.budget.generations_initial},
                        {"accuracy", d.budget.generations_variant},
                        {"air", d.budget.generations_variant}};
  uint64_t offset = 0;
  for (const Step& s : steps) {
    skill::Skill chosen;
    if (!d.Optimize(s.name, from, s.name, s.generations, offset++, &chosen)) {
      out.interrupted = true;
      out.rows = d.rows;
      return out;
    }
    chosen.name = std::string(s.name) == "initial" ? "learned" : s.name;
    d.Evaluate(chosen.name, chosen, false, s.name);
    from = chosen;
  }
  out.rows = d.rows;
  out.table1 = d.Table1();
  // 4. behaviour integration: the kick-off pair against the formations
  out.kickoff_table = d.Kickoffs();
  // 5. the approach: walking to the ball, the IK plant, stabilization, the kick
  out.approach_table = d.Approaches();
  json record = Record(config, d.budget, d.threads);
  record["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WriteRunRecord(dir, "demo", record);
  return out;
}

}  // namespace ksobi::learn
