#include "ksobi/task/fitness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ksobi::task {
namespace {

KickResult Kick(double x, double y, double angle = 0) {
  KickResult r;
  r.ball_final = Vec3(x, y, 0.042);
  r.angle_offset_deg = angle;
  return r;
}

TEST(Fitness, InitialIsTheFinalBallXOrMinusOne) {
  FitnessConfig f;
  EXPECT_DOUBLE_EQ(Fitness(f, Kick(12.5, 1)), 12.5);
  KickResult fell = Kick(12.5, 1);
  fell.failure = Failure::kFell;
  EXPECT_DOUBLE_EQ(Fitness(f, fell), -1);
}

TEST(Fitness, AccuracyPenaltyMatchesTheFormula) {
  FitnessConfig f;
  f.name = "accuracy";
  EXPECT_DOUBLE_EQ(Fitness(f, Kick(10, 0, 0)), 10);
  EXPECT_NEAR(Fitness(f, Kick(10, 0, 10)), 10 * std::exp(-100.0 / 180), 1e-12);
  EXPECT_NEAR(Fitness(f, Kick(10, 0, 30)), 10 * std::exp(-900.0 / 180), 1e-12);
  EXPECT_NEAR(Fitness(f, Kick(10, 0, 30)), 0.0673794699908547, 1e-12);
}

TEST(Fitness, AirNeedsTheGoalPath) {
  FitnessConfig f;
  f.name = "air";
  KickResult r = Kick(14, 0.3);
  r.air_distance = 6;
  r.goal_path = false;
  EXPECT_DOUBLE_EQ(Fitness(f, r), 0);
  r.goal_path = true;
  EXPECT_DOUBLE_EQ(Fitness(f, r), 100 + 14 + 2 * 6);
  r.failure = Failure::kKickedBackward;
  EXPECT_DOUBLE_EQ(Fitness(f, r), -1);
}

TEST(Fitness, TouchRewardsSmallMoves) {
  FitnessConfig f;
  f.name = "touch";
  KickResult r = Kick(0.3, 0.4);
  EXPECT_NEAR(Fitness(f, r), 10 - 0.5, 1e-12);
  f.touch_weight = 10;  // a steeper penalty for the ball's move
  EXPECT_NEAR(Fitness(f, r), 10 - 5, 1e-12);
  f.touch_weight = 0;
  EXPECT_NE(f.Validate(), "");
  f.touch_weight = 10;
  KickTaskConfig t;
  AdaptTaskToFitness(f, &t);
  EXPECT_TRUE(t.require_touch);
  EXPECT_TRUE(t.single_touch);
}

TEST(Fitness, UnknownNameIsRejected) {
  FitnessConfig f;
  f.name = "longest";
  EXPECT_EQ(f.Validate(), "unknown fitness 'longest' (expected initial, accuracy, air or touch)");
  f.name = "air";
  EXPECT_EQ(f.Validate(), "");
}

TEST(Trajectory, AirDistanceOnSyntheticTrajectories) {
  std::vector<Vec3> low = {{0, 0, 0.04}, {1, 0, 0.3}, {2, 0, 0.49}, {3, 0, 0.1}};
  EXPECT_DOUBLE_EQ(AirDistance(low, 0.5), 0);
  // up and down once: crosses 0.5 downwards between x = 6 (z 0.7) and x = 7 (z 0.3): x = 6.5
  std::vector<Vec3> arc = {{0.5, 0, 0.04}, {2, 0, 0.6}, {4, 0, 1.2}, {6, 0, 0.7},
                           {7, 0, 0.3},    {8, 0, 0.9}, {9, 0, 0.1}};
  EXPECT_DOUBLE_EQ(AirDistance(arc, 0.5), 6.5 - 0.5);
}

TEST(Trajectory, GoalPathCrossingAndExtrapolation) {
  const Vec3 o(0, 0, 0.042);
  std::vector<Vec3> in = {o, {10, 0.2, 0.04}, {16, 0.5, 0.04}};
  EXPECT_TRUE(CrossesGoal(in, o, in.back(), 15, 1.05, 0.8));
  std::vector<Vec3> wide = {o, {10, 1, 0.04}, {16, 1.6, 0.04}};
  EXPECT_FALSE(CrossesGoal(wide, o, wide.back(), 15, 1.05, 0.8));
  std::vector<Vec3> over = {o, {14, 0, 1.0}, {16, 0, 1.0}};
  EXPECT_FALSE(CrossesGoal(over, o, over.back(), 15, 1.05, 0.8));
  // stops short: the straight line from the start through (10, 0.5) reaches y = 0.75 at x = 15
  std::vector<Vec3> shortp = {o, {10, 0.5, 0.04}};
  EXPECT_TRUE(CrossesGoal(shortp, o, shortp.back(), 15, 1.05, 0.8));
  std::vector<Vec3> angled = {o, {5, 0.5, 0.04}};  // y = 1.5 at x = 15
  EXPECT_FALSE(CrossesGoal(angled, o, angled.back(), 15, 1.05, 0.8));
}

}  // namespace
}  // namespace ksobi::task
