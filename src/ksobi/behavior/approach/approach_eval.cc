#include "ksobi/behavior/approach/approach_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/common/json.h"
#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/trials.h"
#include "ksobi/task/evaluate.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::behavior {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string ApproachRunConfig::Validate() const {
  if (trials < 1) return "trials must be at least 1";
  if (threads < 1) return "threads must be at least 1";
  if (!(min_fraction >= 0 && min_fraction <= 2)) return "min_fraction must be 0..2";
  if (reference_trials < 1) return "reference_trials must be at least 1";
  if (!(box_m >= 0 && box_m <= 1)) return "box must be 0..1 m";
  if (!(yaw_deg >= 0 && yaw_deg <= 90)) return "yaw must be 0..90 deg";
  if (!(min_distance_m > 0 && max_distance_m >= min_distance_m && max_distance_m <= 10))
    return "the distances must satisfy 0 < min <= max <= 10 m";
  return "";
}

double ReferenceDistance(const sim::WorldFactory& make_world, const skill::Skill& kick, int trials,
                         uint64_t seed, int threads) {
  const task::KickTask kt(task::KickTaskConfig{});
  const task::Evaluation e = task::EvaluateSkill(make_world, kt, task::FitnessConfig{}, kick,
                                                 task::SkillStartPose(kick), trials, seed, threads);
  double sum = 0;
  for (const task::TrialOutcome& t : e.per_trial)
    if (t.result.failure == task::Failure::kNone) sum += t.result.distance();
  return sum / std::max(1, static_cast<int>(e.per_trial.size()));
}

ApproachStart BoxStart(const ApproachRunConfig& c, uint64_t trial_seed) {
  Rng rng(trial_seed);
  ApproachStart s;
  s.at_ideal = true;
  s.offset.right_m = rng.Uniform(-0.5, 0.5) * c.box_m;
  s.offset.forward_m = rng.Uniform(-0.5, 0.5) * c.box_m;
  s.offset.ccw_deg = rng.Uniform(-1, 1) * c.yaw_deg;
  return s;
}

ApproachStart AnywhereStart(const ApproachRunConfig& c, uint64_t trial_seed) {
  Rng rng(trial_seed);
  ApproachStart s;
  s.at_ideal = false;
  // the ball somewhere on the field's middle, the robot around it, both 0.5 m inside the field
  for (int tries = 0; tries < 1000; ++tries) {
    const double bx = rng.Uniform(-9, 9), by = rng.Uniform(-6, 6);
    const double d = rng.Uniform(c.min_distance_m, c.max_distance_m);
    const double a = rng.Uniform(-kPi, kPi);
    const double x = bx + d * std::cos(a), y = by + d * std::sin(a);
    s.heading_deg = rng.Uniform(-180, 180);
    if (std::abs(x) > sim::kFieldLength / 2 - 0.5 || std::abs(y) > sim::kFieldWidth / 2 - 0.5)
      continue;
    s.ball = Vec3(bx, by, sim::kBallRadius);
    s.x = x;
    s.y = y;
    break;
  }
  s.target = Vec2(sim::kFieldLength / 2, 0);
  return s;
}

ApproachTrial RunApproachTrial(sim::Simulator& world, const ApproachKicks& kicks,
                               const ApproachParams& params, const WalkParams& walk,
                               const ApproachRunConfig& c, bool anywhere, double reference,
                               uint64_t trial_seed, const ApproachTrace& trace) {
  ApproachTrial t;
  t.seed = trial_seed;
  t.start = anywhere ? AnywhereStart(c, t.seed) : BoxStart(c, t.seed);
  if (!anywhere) t.start.ball = Vec3(0, 0, sim::kBallRadius);
  t.result = RunApproach(world, kicks, params, walk, t.start, c.min_fraction * reference, trace);
  return t;
}

double ApproachFitness(const ApproachResult& r, double reference, bool anywhere) {
  const double f = reference > 0 ? r.distance_m / reference : 0;
  if (r.success) {
    double v = 1 + 0.25 * std::min(1.5, f);
    if (anywhere && r.time_to_kick_s > 0) v -= 0.02 * r.time_to_kick_s;
    return v;
  }
  if (r.failure == "short_kick") return 0.5 * std::clamp(f, 0.0, 1.0);
  return 0;
}

namespace {

ApproachEvaluation Run(const char* experiment, const sim::WorldFactory& make_world,
                       const skill::Skill& kick, const ApproachParams& params,
                       const WalkParams& walk, const ApproachRunConfig& c, bool anywhere,
                       const ApproachTrialTrace& trace) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError(e);
  if (const std::string e = params.Validate(); !e.empty()) throw InputError(e);
  const double reference =
      ReferenceDistance(make_world, kick, c.reference_trials, c.seed, c.threads);
  // the kicks' geometry, measured once on a world of the factory (5 s of simulation: every
  // trial would otherwise repeat it), shared by the trials
  skill::Skill mirror;
  ApproachKicks kicks;
  {
    const std::unique_ptr<sim::Simulator> world = make_world();
    kicks = MakeApproachKicks(kick, world->description(0), walk, anywhere && c.both_feet, &mirror,
                              world.get());
  }
  std::vector<ApproachTrial> trials(c.trials);
  std::vector<std::vector<ApproachTraceRow>> rows(trace ? c.trials : 0);
  sim::RunTrials(make_world, c.trials, c.threads, [&](sim::Simulator& world, int i) {
    ApproachTrace keep;
    if (trace) keep = [&rows, i](const ApproachTraceRow& r) { rows[i].push_back(r); };
    trials[i] = RunApproachTrial(world, kicks, params, walk, c, anywhere, reference,
                                 task::TrialSeed(c.seed, i), keep);
  });
  for (int i = 0; i < static_cast<int>(rows.size()); ++i)
    for (const ApproachTraceRow& r : rows[i]) trace(i, r);
  return Summarize(experiment, params, c, reference, std::move(trials));
}

}  // namespace

ApproachEvaluation RunBoxExperiment(const sim::WorldFactory& make_world, const skill::Skill& kick,
                                    const ApproachParams& params, const WalkParams& walk,
                                    const ApproachRunConfig& config,
                                    const ApproachTrialTrace& trace) {
  return Run("box", make_world, kick, params, walk, config, false, trace);
}

ApproachEvaluation RunAnywhere(const sim::WorldFactory& make_world, const skill::Skill& kick,
                               const ApproachParams& params, const WalkParams& walk,
                               const ApproachRunConfig& config, const ApproachTrialTrace& trace) {
  return Run("anywhere", make_world, kick, params, walk, config, true, trace);
}

ApproachEvaluation Summarize(std::string experiment, const ApproachParams& params,
                             const ApproachRunConfig& c, double reference,
                             std::vector<ApproachTrial> trials) {
  ApproachEvaluation e;
  e.experiment = std::move(experiment);
  e.mode = std::string(StabilizeModeName(params.mode));
  e.box_m = c.box_m;
  e.seed = c.seed;
  e.reference_distance_m = reference;
  e.min_distance_m = c.min_fraction * reference;
  e.trials = static_cast<int>(trials.size());
  int kicked = 0, falls = 0;
  double dist = 0, angle = 0, time = 0, floor = 0;
  for (const ApproachTrial& t : trials) {
    const ApproachResult& r = t.result;
    if (r.success) {
      ++e.successes;
      time += r.time_to_kick_s;
      floor += r.time_floor_s;
    } else {
      ++e.failures[r.failure];
    }
    if (r.failure == "fell") ++falls;
    if (r.goal) ++e.goals;
    if (r.failure == "plant_unreachable") ++e.plant_refusals;
    if (r.success || r.failure == "short_kick") {
      ++kicked;
      dist += r.distance_m;
      angle += r.angle_error_deg;
    }
  }
  e.success = results::WilsonInterval(e.successes, e.trials);
  e.mean_distance_m = kicked ? dist / kicked : kNaN;
  e.mean_angle_error_deg = kicked ? angle / kicked : kNaN;
  e.mean_time_to_kick_s = e.successes ? time / e.successes : kNaN;
  e.mean_time_floor_s = e.successes ? floor / e.successes : kNaN;
  e.fall_rate = e.trials ? static_cast<double>(falls) / e.trials : 0;
  e.per_trial = std::move(trials);
  return e;
}

nlohmann::json ApproachEvaluationToJson(const ApproachEvaluation& e, bool per_trial) {
  nlohmann::json j;
  j["experiment"] = e.experiment;
  j["stabilize"] = e.mode;
  j["box_m"] = e.box_m;
  j["trials"] = e.trials;
  j["successes"] = e.successes;
  j["goals"] = e.goals;
  j["success_rate"] = e.success.rate;
  j["ci95"] = {e.success.lo, e.success.hi};
  nlohmann::json f = nlohmann::json::object();
  for (const auto& [k, v] : e.failures) f[k] = v;
  j["failures"] = f;
  j["mean_distance_m"] = JsonOrNull(e.mean_distance_m);
  j["mean_time_to_kick_s"] = JsonOrNull(e.mean_time_to_kick_s);
  j["time_floor_s"] = JsonOrNull(e.mean_time_floor_s);
  j["mean_angle_error_deg"] = JsonOrNull(e.mean_angle_error_deg);
  j["fall_rate"] = e.fall_rate;
  j["reference_distance_m"] = e.reference_distance_m;
  j["min_distance_m"] = e.min_distance_m;
  j["seed"] = e.seed;
  if (per_trial) {
    nlohmann::json a = nlohmann::json::array();
    for (const ApproachTrial& t : e.per_trial) {
      const ApproachResult& r = t.result;
      nlohmann::json o;
      o["seed"] = t.seed;
      if (t.start.at_ideal) {
        o["start_right_m"] = t.start.offset.right_m;
        o["start_forward_m"] = t.start.offset.forward_m;
        o["start_ccw_deg"] = t.start.offset.ccw_deg;
      } else {
        o["start"] = {t.start.x, t.start.y, t.start.heading_deg};
        o["ball"] = {t.start.ball.x(), t.start.ball.y()};
      }
      o["success"] = r.success;
      o["goal"] = r.goal;
      o["failure"] = r.failure;
      o["detail"] = r.detail;
      o["phase"] = r.phase;
      o["kick_leg"] = r.kick_leg == kinematics::Side::kLeft ? "left" : "right";
      o["distance_m"] = r.distance_m;
      o["angle_error_deg"] = r.angle_error_deg;
      o["time_to_kick_s"] = JsonOrNull(r.time_to_kick_s >= 0 ? r.time_to_kick_s : kNaN);
      o["walk_s"] = r.walk_s;
      o["time_floor_s"] = JsonOrNull(r.time_floor_s >= 0 ? r.time_floor_s : kNaN);
      o["planted_from"] = {r.planted_from.right_m, r.planted_from.forward_m,
                           r.planted_from.ccw_deg};
      o["stabilizer_refusals"] = r.stabilizer_refusals;
      a.push_back(o);
    }
    j["per_trial"] = a;
  }
  return j;
}

}  // namespace ksobi::behavior
