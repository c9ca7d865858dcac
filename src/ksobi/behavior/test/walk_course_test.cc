// the go-to-target course: the go-to controller's requests, the fitness, and whole courses in
// the embedded world (reached, deterministic per seed, a fall penalised)

#include "ksobi/behavior/walk/walk_course.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ksobi/common/error.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

WalkParams Normal(int type = 0) {
  return LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/normal.json", type);
}

TEST(GoToRequest, WalksTowardTheTargetInTheRobotFrameAndStopsThere) {
  const WalkParams p = Normal();
  const GoToConfig c;
  // a target 1 m ahead of a robot facing +y: forward, no sideways, no turn
  const Pose2 pose{0, 0, M_PI / 2};
  WalkRequest r = GoToRequest(pose, {0, 1, M_PI / 2}, false, p, c);
  EXPECT_GT(r.forward_mps, 0.5 * p.max_forward_mps());
  EXPECT_LE(r.forward_mps, p.max_forward_mps() + 1e-12);
  EXPECT_NEAR(r.sideways_mps, 0, 1e-12);
  EXPECT_NEAR(r.turn_radps, 0, 1e-12);
  // to its left (-x for a robot facing +y): sideways, positive
  r = GoToRequest(pose, {-1, 0, M_PI / 2}, false, p, c);
  EXPECT_GT(r.sideways_mps, 0);
  EXPECT_NEAR(r.forward_mps, 0, 1e-12);
  // behind, facing it: turn in place first
  r = GoToRequest(pose, {0, -2, M_PI / 2}, true, p, c);
  EXPECT_EQ(r.forward_mps, 0);
  EXPECT_NE(r.turn_radps, 0);
  // a heading error alone: turn toward it, bounded
  r = GoToRequest(pose, {0, 0, M_PI / 2 + 1.0}, false, p, c);
  EXPECT_GT(r.turn_radps, 0);
  EXPECT_LE(r.turn_radps, p.max_turn_radps() + 1e-12);
  // near the target: slower than far from it
  GoToConfig slow = c;
  slow.decel_mps2 = 0.1;  // sqrt(2 a d) = 0.14 m/s at 0.1 m
  const WalkRequest near = GoToRequest(pose, {0, 0.1, M_PI / 2}, false, p, slow);
  EXPECT_NEAR(near.forward_mps, std::sqrt(2 * 0.1 * 0.1), 1e-9);
  EXPECT_LT(near.forward_mps, GoToRequest(pose, {0, 1, M_PI / 2}, false, p, slow).forward_mps);
  // there: stand
  r = GoToRequest(pose, {0.01, 0.01, M_PI / 2 + 0.01}, false, p, c);
  EXPECT_EQ(r.forward_mps, 0);
  EXPECT_EQ(r.sideways_mps, 0);
  EXPECT_EQ(r.turn_radps, 0);
  EXPECT_TRUE(Reached(pose, {0.01, 0.01, M_PI / 2 + 0.01}, c));
  EXPECT_FALSE(Reached(pose, {0.2, 0, M_PI / 2}, c));
  EXPECT_FALSE(Reached(pose, {0, 0, M_PI / 2 + 0.5}, c));
}

TEST(WalkCourse, CoursesAreNamedAndTheFitnessCountsTargetsTimeAndFalls) {
  const WalkCourse g = CourseByName("gototarget");
  EXPECT_EQ(g.legs.size(), 8u);
  bool forward = false, sideways = false, backward = false, turn = false, stop = false;
  for (const CourseLeg& l : g.legs) {
    forward |= l.forward_m > 0;
    backward |= l.forward_m < 0;
    sideways |= l.left_m != 0;
    turn |= l.turn_deg != 0 && l.forward_m == 0 && l.left_m == 0;
    stop |= l.hold_s > 0;
    EXPECT_GT(l.time_limit_s, 0) << l.name;
  }
  EXPECT_TRUE(forward && sideways && backward && turn && stop);
  EXPECT_THROW(CourseByName("marathon"), InputError);

  const WalkCourse s = CourseByName("short");
  CourseConfig c;
  CourseResult r;
  r.total = 3;
  r.legs = {{true, 2 * s.legs[0].par_time_s, 1}, {false, -1, 0.5}};
  r.reached = 1;
  EXPECT_NEAR(CourseFitness(r, s, c), 1.5 + 0.5, 1e-12);
  r.fell = true;
  EXPECT_NEAR(CourseFitness(r, s, c), 2.0 - c.fall_penalty, 1e-12);
  r.fell = false;
  r.legs[0].time_s = 0.5 * s.legs[0].par_time_s;  // faster than par: no more than 2
  EXPECT_NEAR(CourseFitness(r, s, c), 2.0 + 0.5, 1e-12);
  c.fall_penalty = std::nan("");
  EXPECT_NE(c.Validate(), "");
}

TEST(WalkCourse, TheShortCourseIsWalkedAndASeedGivesItsTrajectory) {
  const auto make = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1);
  const auto world = make();
  const WalkParams p = Normal();
  const WalkCourse s = CourseByName("short");
  const CourseConfig c;
  const CourseResult a = RunWalkCourse(*world, 0, p, s, c, 11, true);
  EXPECT_TRUE(a.finished) << a.reached << " fell " << a.fell << " timed out " << a.timed_out;
  EXPECT_FALSE(a.fell);
  EXPECT_EQ(a.reached, 3);
  EXPECT_GT(a.fitness, 3.0);
  EXPECT_LE(a.fitness, 6.0);
  ASSERT_FALSE(a.trajectory.empty());
  // the same world (reset by the course) and seed: the same course; another seed differs
  const CourseResult b = RunWalkCourse(*world, 0, p, s, c, 11, true);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i)
    ASSERT_EQ(a.trajectory[i].torso, b.trajectory[i].torso) << i;
  EXPECT_EQ(a.fitness, b.fitness);
  const CourseResult other = RunWalkCourse(*world, 0, p, s, c, 12, false);
  EXPECT_NE(other.fitness, a.fitness);
  // the evaluation of several trials sums them, on threads as alone
  const CourseEvaluation e1 = EvaluateCourse(make, p, s, c, 2, 5, 1);
  const CourseEvaluation e2 = EvaluateCourse(make, p, s, c, 2, 5, 2);
  EXPECT_EQ(e1.mean_fitness, e2.mean_fitness);
  EXPECT_EQ(e1.targets_total, 6);
  const nlohmann::json j = CourseEvaluationToJson(e1);
  for (const char* k : {"targets_reached", "targets_total", "mean_course_time_s", "fall_rate",
                        "trials", "per_trial"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(WalkCourse, AWalkThatFallsEndsTheCourseWithThePenalty) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  WalkParams p = Normal();
  // far too long steps at too short a phase: the robot falls
  ASSERT_TRUE(SetWalkParam(&p, "max_step_forward_m", 0.14));
  ASSERT_TRUE(SetWalkParam(&p, "phase_s", 0.12));
  ASSERT_TRUE(SetWalkParam(&p, "torso_lean_deg", -5));
  const CourseResult r = RunWalkCourse(*world, 0, p, CourseByName("gototarget"), {}, 3);
  ASSERT_TRUE(r.fell);
  EXPECT_FALSE(r.finished);
  EXPECT_LT(r.reached, r.total);
  EXPECT_GT(r.fell_at_s, 0);
  EXPECT_LT(r.fitness, 2.0 * r.reached + 1.0);
}

}  // namespace
}  // namespace ksobi::behavior
