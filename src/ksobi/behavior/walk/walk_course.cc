#include "ksobi/behavior/walk/walk_course.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/common/json.h"
#include "ksobi/common/rng.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/trials.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::behavior {

namespace {

// the leg's time limit: a slow walk's time for its distance and turn, and a start; its par
// time: the goals (0.8 m/s, 90 deg/s; a second more for facing the target)
CourseLeg Leg(const char* name, double forward, double left, double turn, bool face, double hold) {
  CourseLeg l;
  l.name = name;
  l.forward_m = forward;
  l.left_m = left;
  l.turn_deg = turn;
  l.face_target = face;
  l.hold_s = hold;
  l.time_limit_s = 4 + std::hypot(forward, left) / 0.1 + std::abs(turn) / 30 + (face ? 4 : 0);
  l.par_time_s = std::hypot(forward, left) / 0.8 + std::abs(turn) / 90 + (face ? 1 : 0);
  return l;
}

Pose2 Compose(const Pose2& a, double forward, double left, double turn_rad) {
  const double c = std::cos(a.heading), s = std::sin(a.heading);
  return {a.x + c * forward - s * left, a.y + s * forward + c * left,
          WrapRad(a.heading + turn_rad)};
}

// 0..1 of the way from `from` to `to` that `at` has covered (distance and turn averaged over
// what the leg asks)
double Progress(const Pose2& from, const Pose2& to, const Pose2& at) {
  double sum = 0;
  int n = 0;
  const double d0 = std::hypot(to.x - from.x, to.y - from.y);
  if (d0 > 1e-6) {
    sum += 1 - std::hypot(to.x - at.x, to.y - at.y) / d0;
    ++n;
  }
  const double h0 = std::abs(WrapRad(to.heading - from.heading));
  if (h0 > 1e-6) {
    sum += 1 - std::abs(WrapRad(to.heading - at.heading)) / h0;
    ++n;
  }
  return n ? std::clamp(sum / n, 0.0, 1.0) : 0.0;
}

}  // namespace

WalkCourse CourseByName(const std::string& name) {
  if (name == "gototarget") {
    WalkCourse c;
    c.name = name;
    c.legs = {
        Leg("forward", 2.0, 0, 0, true, 1.0),        Leg("left", 0, 0.6, 0, false, 0),
        Leg("backward", -0.6, 0, 0, false, 0.5),     Leg("turn_left", 0, 0, 90, false, 0),
        Leg("curve_right", 1.2, 0, -90, false, 0),   Leg("right", 0, -0.5, 0, false, 0),
        Leg("turn_around", -1.5, 0, 180, true, 0.5), Leg("diagonal", 0.6, 0.4, 0, false, 1.0)};
    return c;
  }
  if (name == "sprint") {
    WalkCourse c;
    c.name = name;
    c.legs = {Leg("sprint", 8.0, 0, 0, false, 0)};
    return c;
  }
  if (name == "short") {
    WalkCourse c;
    c.name = name;
    c.legs = {Leg("forward", 0.5, 0, 0, true, 0.5), Leg("left", 0, 0.25, 0, false, 0),
              Leg("turn_left", 0, 0, 45, false, 0)};
    return c;
  }
  std::string known;
  for (const char* k : kWalkCourses) known += std::string(known.empty() ? "" : ", ") + k;
  throw InputError("unknown walk course '" + name + "' (known: " + known + ")");
}

double CourseSeconds(const WalkCourse& course) {
  double s = 0;
  for (const CourseLeg& l : course.legs) s += l.time_limit_s + l.hold_s;
  return s;
}

Pose2 FieldPoseOf(const sim::Perception& p) {
  return {p.torso_pos.x(), p.torso_pos.y(), DegToRad(sim::Heading(p.torso_rot))};
}

WalkRequest GoToRequest(const Pose2& pose, const Pose2& target, bool face_target,
                        const WalkParams& p, const GoToConfig& c) {
  WalkRequest r;
  const double ex = target.x - pose.x, ey = target.y - pose.y;
  const double d = std::hypot(ex, ey);
  const bool facing = face_target && d > c.face_dist_m;
  const double want = facing ? std::atan2(ey, ex) : target.heading;
  const double dh = WrapRad(want - pose.heading);
  if (d < c.reach_m && std::abs(WrapRad(target.heading - pose.heading)) < DegToRad(c.reach_deg))
    return r;  // there: stand
  r.turn_radps = std::clamp(c.turn_gain * dh, -p.max_turn_radps(), p.max_turn_radps());
  if (d < 0.5 * c.reach_m || (facing && std::abs(dh) > DegToRad(c.turn_first_deg))) return r;
  // the direction in the robot's frame, at the largest speed the limits allow along it
  const double ch = std::cos(pose.heading), sh = std::sin(pose.heading);
  const double uf = (ch * ex + sh * ey) / d, ul = (-sh * ex + ch * ey) / d;
  const double fmax = uf >= 0 ? p.max_forward_mps() : p.max_backward_mps();
  const double q = std::hypot(fmax > 0 ? uf / fmax : 0,
                              p.max_sideways_mps() > 0 ? ul / p.max_sideways_mps() : 0);
  const double vmax = q > 0 ? 1 / q : 0;
  const double v = std::min(vmax, std::sqrt(2 * c.decel_mps2 * d));
  r.forward_mps = v * uf;
  r.sideways_mps = v * ul;
  return r;
}

bool Reached(const Pose2& pose, const Pose2& target, const GoToConfig& c) {
  return std::hypot(target.x - pose.x, target.y - pose.y) < c.reach_m &&
         std::abs(WrapRad(target.heading - pose.heading)) < DegToRad(c.reach_deg);
}

std::string CourseConfig::Validate() const {
  if (!(go_to.reach_m > 0)) return "go_to.reach_m must be above 0";
  if (!(go_to.reach_deg > 0)) return "go_to.reach_deg must be above 0";
  if (!(go_to.turn_gain > 0)) return "go_to.turn_gain must be above 0";
  if (!(go_to.decel_mps2 > 0)) return "go_to.decel_mps2 must be above 0";
  if (!(target_noise_m >= 0) || !(target_noise_deg >= 0) || !(settle_noise_s >= 0) ||
      !(start_noise_deg >= 0))
    return "the noise must be 0 or more";
  if (!(start.settle >= 0)) return "settle_s must be 0 or more";
  if (!std::isfinite(fall_penalty)) return "fall_penalty must be finite";
  return "";
}

double CourseFitness(const CourseResult& r, const WalkCourse& course, const CourseConfig& config) {
  double f = 0;
  for (size_t i = 0; i < r.legs.size() && i < course.legs.size(); ++i) {
    const CourseLegResult& l = r.legs[i];
    if (l.reached)
      f += 1 + std::min(1.0, course.legs[i].par_time_s / std::max(l.time_s, 1e-9));
    else
      f += l.progress;
  }
  if (r.fell) f -= config.fall_penalty;
  return f;
}

CourseResult RunWalkCourse(sim::Simulator& world, int robot, const WalkParams& params,
                           const WalkCourse& course, const CourseConfig& config, uint64_t seed,
                           bool record) {
  if (const std::string e = config.Validate(); !e.empty())
    throw InputError("walk course '" + course.name + "': " + e);
  CourseResult out;
  out.seed = seed;
  out.total = static_cast<int>(course.legs.size());
  Rng rng(seed);
  WalkStart start = config.start;
  start.settle += rng.Uniform(0, config.settle_noise_s);
  start.heading_deg += rng.Uniform(-1, 1) * config.start_noise_deg;
  start.beam_noise = false;  // the noise is the trial's, so a trial depends on its seed only
  world.Reset();
  WalkDriver walk(world, robot, params, start);

  // the targets, one from the other, each moved by the trial's noise
  Pose2 target = FieldPoseOf(walk.perception());
  const int cycles_max = sim::CyclesIn(CourseSeconds(course)) + 1;
  int cycle = 0;
  auto step = [&](const WalkRequest& r) {
    walk.Cycle(r);
    ++cycle;
    const sim::Perception& p = walk.perception();
    const bool fallen = sim::Fallen(p);
    if (record) out.trajectory.push_back(walk.Sample(cycle * sim::kCycle));
    if (fallen && !out.fell) {
      out.fell = true;
      out.fell_at_s = cycle * sim::kCycle;
    }
    return !fallen && !world.fault().active && cycle < cycles_max;
  };
  for (const CourseLeg& leg : course.legs) {
    target = Compose(target, leg.forward_m + rng.Uniform(-1, 1) * config.target_noise_m,
                     leg.left_m + rng.Uniform(-1, 1) * config.target_noise_m,
                     DegToRad(leg.turn_deg + rng.Uniform(-1, 1) * config.target_noise_deg));
    out.legs.emplace_back();
    CourseLegResult& lr = out.legs.back();
    const Pose2 leg_start = FieldPoseOf(walk.perception());
    bool going = true;
    int leg_cycles = 0;
    const int limit = sim::CyclesIn(leg.time_limit_s);
    while (going && !Reached(FieldPoseOf(walk.perception()), target, config.go_to)) {
      if (leg_cycles >= limit) {
        out.timed_out = true;
        going = false;
        break;
      }
      going = step(GoToRequest(FieldPoseOf(walk.perception()), target, leg.face_target, params,
                               config.go_to));
      ++leg_cycles;
    }
    if (going) {
      lr.time_s = leg_cycles * sim::kCycle;
      for (int i = 0, n = sim::CyclesIn(leg.hold_s); i < n && going; ++i) going = step({});
    }
    if (!going) {
      lr.time_s = -1;
      lr.progress = Progress(leg_start, target, FieldPoseOf(walk.perception()));
      break;
    }
    lr.reached = true;
    lr.progress = 1;
    ++out.reached;
  }
  out.finished = out.reached == out.total;
  out.time_s = cycle * sim::kCycle;
  out.fault = world.fault().active;
  out.fault_what = world.fault().what;
  out.fitness = CourseFitness(out, course, config);
  return out;
}

CourseEvaluation SummarizeCourse(const std::string& course, uint64_t seed,
                                 std::vector<CourseResult> per_trial) {
  CourseEvaluation e;
  e.course = course;
  e.seed = seed;
  e.per_trial = std::move(per_trial);
  e.trials = static_cast<int>(e.per_trial.size());
  double time = 0, fitness = 0;
  for (const CourseResult& r : e.per_trial) {
    e.targets_reached += r.reached;
    e.targets_total += r.total;
    e.finished += r.finished;
    e.falls += r.fell;
    e.faults += r.fault;
    e.timeouts += r.timed_out;
    if (r.finished) time += r.time_s;
    fitness += r.fitness;
  }
  e.fall_rate = e.trials ? static_cast<double>(e.falls) / e.trials : 0;
  e.mean_course_time_s = e.finished ? time / e.finished : std::numeric_limits<double>::quiet_NaN();
  e.mean_fitness = e.trials ? fitness / e.trials : 0;
  return e;
}

CourseEvaluation EvaluateCourse(const sim::WorldFactory& make_world, const WalkParams& params,
                                const WalkCourse& course, const CourseConfig& config, int trials,
                                uint64_t seed, int threads) {
  std::vector<CourseResult> per_trial(std::max(0, trials));
  sim::RunTrials(
      make_world, static_cast<int>(per_trial.size()), threads, [&](sim::Simulator& world, int i) {
        per_trial[i] =
            RunWalkCourse(world, 0, params, course, config, task::TrialSeed(seed, i), false);
      });
  return SummarizeCourse(course.name, seed, std::move(per_trial));
}

nlohmann::json CourseEvaluationToJson(const CourseEvaluation& e) {
  nlohmann::json per = nlohmann::json::array();
  for (const CourseResult& r : e.per_trial) {
    nlohmann::json legs = nlohmann::json::array();
    for (const CourseLegResult& l : r.legs) legs.push_back(JsonOrNull(l.reached ? l.time_s : NAN));
    per.push_back({{"seed", r.seed},
                   {"reached", r.reached},
                   {"finished", r.finished},
                   {"time_s", r.time_s},
                   {"fell", r.fell},
                   {"fell_at_s", JsonOrNull(r.fell ? r.fell_at_s : NAN)},
                   {"timed_out", r.timed_out},
                   {"fault", r.fault ? nlohmann::json(r.fault_what) : nlohmann::json(nullptr)},
                   {"fitness", r.fitness},
                   {"leg_times_s", legs}});
  }
  return {{"course", e.course},
          {"trials", e.trials},
          {"targets_reached", e.targets_reached},
          {"targets_total", e.targets_total},
          {"mean_course_time_s", JsonOrNull(e.mean_course_time_s)},
          {"fall_rate", e.fall_rate},
          {"finished", e.finished},
          {"falls", e.falls},
          {"faults", e.faults},
          {"timeouts", e.timeouts},
          {"mean_fitness", e.mean_fitness},
          {"seed", e.seed},
          {"per_trial", per}};
}

}  // namespace ksobi::behavior
