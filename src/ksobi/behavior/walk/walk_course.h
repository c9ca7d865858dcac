#pragma once
/// A go-to-target course, as the league optimized its walks on: a fixed series of targets
/// (a place and a heading, each given from the previous target) reached one after the other
/// with forward, sideways, backward and turning legs, stops and starts. A go-to controller
/// turns the robot's pose and the current target into a walk request each cycle; the walk
/// engine still sees only the perceptors. The pose the controller reads is the world's
/// ground truth of the torso (the course's referee, as the league's optimization agents got
/// it from the server). The fitness rewards each target reached and the time left of its
/// limit, and penalises a fall (which ends the course). See docs/walk.md.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

/// One target of a course, from the previous target's place and heading (the first: from the
/// robot's pose after the settle).
struct CourseLeg {
  std::string name;
  double forward_m = 0, left_m = 0;  ///< m, in the previous target's frame
  double turn_deg = 0;               ///< deg, the target heading from the previous one
  /// walk facing the target (turn toward it, then forward) until near it; else omnidirectional
  bool face_target = false;
  double hold_s = 0;         ///< s standing still at the target (a stop) before the next leg
  double time_limit_s = 10;  ///< s to reach the target; the course ends when it passes
  /// s a walk at the goal speeds (0.8 m/s, 90 deg/s) takes: the time the fitness rewards fully
  double par_time_s = 1;
};

struct WalkCourse {
  std::string name;
  std::vector<CourseLeg> legs;
};

/// s a course may last at most: every leg's time limit and hold.
double CourseSeconds(const WalkCourse& course);

/// The course names CourseByName knows.
inline constexpr const char* kWalkCourses[] = {"gototarget", "sprint", "short"};
/// "gototarget": 8 legs, 2 m forward and a stop, 0.6 m left, 0.6 m back, 90 deg left in
/// place, 1.2 m forward turning 90 deg right, 0.5 m right, a turn-around and 1.5 m back, a
/// diagonal and a stop. "sprint": 8 m straight ahead from standing (the sprint set's).
/// "short": 0.5 m forward and a stop, 0.25 m left, 45 deg left (quick checks and tests).
/// InputError for an unknown name.
WalkCourse CourseByName(const std::string& name);

/// A pose on the field: m, m, rad (heading counter-clockwise from +x).
struct Pose2 {
  double x = 0, y = 0, heading = 0;
};

/// The torso's field pose from the world's ground truth (the referee's view of the robot).
Pose2 FieldPoseOf(const sim::Perception& p);
/// The go-to controller's settings.
struct GoToConfig {
  double reach_m = 0.08;       ///< m: the target is reached this near
  double reach_deg = 8;        ///< deg: and within this of its heading
  double turn_gain = 2.0;      ///< rad/s of turn per rad of heading error
  double decel_mps2 = 0.5;     ///< m/s^2: the speed near a target is at most sqrt(2 a d)
  double face_dist_m = 0.3;    ///< m: a facing leg faces the target until this near
  double turn_first_deg = 30;  ///< deg: a facing leg turns in place while off by more
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("reach_m", s.reach_m);
    v("reach_deg", s.reach_deg);
    v("turn_gain", s.turn_gain);
    v("decel_mps2", s.decel_mps2);
    v("face_dist_m", s.face_dist_m);
    v("turn_first_deg", s.turn_first_deg);
  }
};

/// The request that takes a robot at `pose` to `target` (the same frame): the heading error
/// turned away at turn_gain, the distance walked at the largest speed the walk's limits give
/// in that direction, slowed near the target; a facing leg turns first. Zero at the target.
WalkRequest GoToRequest(const Pose2& pose, const Pose2& target, bool face_target,
                        const WalkParams& params, const GoToConfig& config);
/// True if `pose` has reached `target` within config's reach.
bool Reached(const Pose2& pose, const Pose2& target, const GoToConfig& config);

/// What varies between a course's trials, and how it is scored.
struct CourseConfig {
  WalkStart start;
  GoToConfig go_to;
  double target_noise_m = 0.05;  ///< m, each target moved by up to this (uniform, x and y)
  double target_noise_deg = 5;   ///< deg, each target heading turned by up to this
  double settle_noise_s = 0.5;   ///< s, the settle lengthened by up to this
  double start_noise_deg = 10;   ///< deg, the start heading turned by up to this
  double fall_penalty = 2;       ///< subtracted from the fitness of a course that fell
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("settle_s", s.start.settle);
    v("x_m", s.start.x);
    v("y_m", s.start.y);
    v("heading_deg", s.start.heading_deg);
    v("go_to", s.go_to);
    v("target_noise_m", s.target_noise_m);
    v("target_noise_deg", s.target_noise_deg);
    v("settle_noise_s", s.settle_noise_s);
    v("start_noise_deg", s.start_noise_deg);
    v("fall_penalty", s.fall_penalty);
  }
  std::string Validate() const;
};

struct CourseLegResult {
  bool reached = false;
  double time_s = -1;   ///< s from the leg's start to its target, -1 if not reached
  double progress = 0;  ///< 0..1 of the way (distance and turn) covered when the course ended
};

struct CourseResult {
  uint64_t seed = 0;
  std::vector<CourseLegResult> legs;  ///< the legs started (the course ends at a failure)
  int reached = 0;                    ///< targets reached (their holds kept standing)
  int total = 0;                      ///< the course's targets
  bool finished = false;              ///< every target reached
  double time_s = 0;                  ///< s from the first leg's start to the course's end
  bool fell = false;
  double fell_at_s = -1;   ///< s into the course, -1 if it did not fall
  bool timed_out = false;  ///< a leg's time limit passed
  bool fault = false;
  std::string fault_what;
  double fitness = 0;                  ///< see CourseFitness
  std::vector<WalkSample> trajectory;  ///< with `record`
};

/// The fitness of a course: per target reached 1 + min(1, par time / its time) (a walk twice
/// as fast earns twice as much, up to the goal speeds), plus the progress (0..1) of the leg it
/// ended in, minus fall_penalty if it fell. At most 2 x legs.
double CourseFitness(const CourseResult& r, const WalkCourse& course, const CourseConfig& config);

/// One trial of `course` by robot `robot` of `world` with `params`: the robot placed and
/// settled (WalkDriver), then driven from target to target. `seed` is the trial's noise. A
/// fall, a time limit or a world fault ends the course (an outcome, not an exception).
CourseResult RunWalkCourse(sim::Simulator& world, int robot, const WalkParams& params,
                           const WalkCourse& course, const CourseConfig& config, uint64_t seed,
                           bool record = false);

/// A course's trials together (`ksobi walk evaluate`).
struct CourseEvaluation {
  std::string course;
  int trials = 0;
  int targets_reached = 0, targets_total = 0;  ///< over all trials
  int finished = 0, falls = 0, faults = 0, timeouts = 0;
  double fall_rate = 0;           ///< falls / trials
  double mean_course_time_s = 0;  ///< over the finished trials; NaN if none finished
  double mean_fitness = 0;
  uint64_t seed = 0;
  std::vector<CourseResult> per_trial;
};
/// The evaluation of these trials of `course`: the totals and means over `per_trial`.
CourseEvaluation SummarizeCourse(const std::string& course, uint64_t seed,
                                 std::vector<CourseResult> per_trial);
/// `trials` trials (seeds task-style from `seed`: TrialSeed(seed, i)) on `threads` worlds.
CourseEvaluation EvaluateCourse(const sim::WorldFactory& make_world, const WalkParams& params,
                                const WalkCourse& course, const CourseConfig& config, int trials,
                                uint64_t seed, int threads);
/// Keys targets_reached, targets_total, mean_course_time_s, fall_rate, trials, finished,
/// falls, faults, timeouts, mean_fitness, seed, per_trial (seed, reached, time_s, fell,
/// fitness, leg_times_s).
nlohmann::json CourseEvaluationToJson(const CourseEvaluation& e);

}  // namespace ksobi::behavior
