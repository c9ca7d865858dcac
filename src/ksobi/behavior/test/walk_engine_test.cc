#include "ksobi/behavior/walk/walk_engine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/robot/nao.h"

namespace ksobi::behavior {
namespace {

WalkSensors Upright(const robot::JointArray<double>& q) {
  WalkSensors s;
  s.acc_mps2 = Vec3(0, 0, 9.81);
  s.joint_deg = q;
  return s;
}

TEST(WalkEngine, StandsWithoutARequest) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  WalkEngine e(nao, WalkParams{});
  robot::JointArray<double> q{};
  for (int i = 0; i < 100; ++i) {
    e.Cycle(WalkRequest{}, Upright(e.standing_pose()), &q);
    EXPECT_FALSE(e.status().walking);
  }
  for (int j = 0; j < nao.num_joints(); ++j) EXPECT_NEAR(q[j], e.standing_pose()[j], 1e-9) << j;
  // the standing pose: soles level, symmetric, knees bent
  EXPECT_NEAR(q[robot::kLle3], q[robot::kRle3], 1e-9);
  EXPECT_LT(q[robot::kLle4], -10);
  EXPECT_EQ(e.status().ik_not_ok, 0);
}

TEST(WalkEngine, TheTiltFilterFollowsGravityAndLeavesOutFootStrikeSpikes) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  WalkParams p;
  p.imu_acc_weight = 0.1;
  WalkEngine e(nao, p);
  robot::JointArray<double> q = e.standing_pose();
  // tilted 10 deg forward, as the accelerometer feels gravity: y = -g sin, z = g cos
  const double a = DegToRad(10.0);
  WalkSensors s = Upright(q);
  s.acc_mps2 = Vec3(0, -9.81 * std::sin(a), 9.81 * std::cos(a));
  for (int i = 0; i < 200; ++i) e.Cycle(WalkRequest{}, s, &q);
  EXPECT_NEAR(e.status().pitch_deg, 10.0, 0.05);
  EXPECT_NEAR(e.status().roll_deg, 0.0, 0.05);
  // rcssserver3d's readings at foot strikes: 26 m/s^2 up, or pointing down; neither moves it
  for (const Vec3 spike : {Vec3(-1.3, -8.9, 25.9), Vec3(0.4, 0.6, -3.6), Vec3(0, 0, 14)}) {
    s.acc_mps2 = spike;
    e.Cycle(WalkRequest{}, s, &q);
    EXPECT_NEAR(e.status().pitch_deg, 10.0, 0.05) << spike.transpose();
    EXPECT_NEAR(e.status().roll_deg, 0.0, 0.05) << spike.transpose();
  }
  // a tolerance that takes everything takes the spike too (the filter is what leaves it out)
  p.imu_acc_tolerance_mps2 = 100;
  WalkEngine loose(nao, p);
  s.acc_mps2 = Vec3(0, -9.81 * std::sin(a), 9.81 * std::cos(a));
  for (int i = 0; i < 200; ++i) loose.Cycle(WalkRequest{}, s, &q);
  s.acc_mps2 = Vec3(-1.3, -8.9, 25.9);
  loose.Cycle(WalkRequest{}, s, &q);
  EXPECT_GT(std::abs(loose.status().pitch_deg - 10.0), 0.5);
  p.imu_acc_tolerance_mps2 = 0;
  EXPECT_NE(p.Validate(), "");
}

TEST(WalkEngine, StepsAlternateAndReachTheRequest) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  WalkParams p;
  WalkEngine e(nao, p);
  robot::JointArray<double> q = e.standing_pose();
  const WalkRequest r{0.1, 0, 0};
  bool left = true;
  int switches = 0;
  kinematics::KinematicModel model(nao);
  kinematics::BodyPoses poses;
  double top = -1;
  for (int i = 0; i < 300; ++i) {
    e.Cycle(r, Upright(q), &q);
    ASSERT_TRUE(e.status().walking);
    if (e.status().left_support != left) ++switches, left = e.status().left_support;
    kinematics::ForwardKinematics(model, q, &poses);
    const double lz = kinematics::FootPose(model, poses, kinematics::Side::kLeft).position.z();
    const double rz = kinematics::FootPose(model, poses, kinematics::Side::kRight).position.z();
    top = std::max(top, std::abs(lz - rz));
  }
  EXPECT_NEAR(switches, 300 * 0.02 / p.phase_s, 2);
  EXPECT_NEAR(e.status().step.forward_m, 0.1 * p.phase_s, 1e-6);
  EXPECT_NEAR(top, p.step_height_m, 0.003);
  EXPECT_EQ(e.status().ik_not_ok, 0);
}

TEST(WalkEngine, StepsStayWithinTheLimits) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  WalkParams p;
  WalkEngine e(nao, p);
  robot::JointArray<double> q = e.standing_pose();
  for (int i = 0; i < 300; ++i) {
    e.Cycle(WalkRequest{5, 0, 0}, Upright(q), &q);
    EXPECT_LE(e.status().step.forward_m, p.max_step_forward_m + 1e-12);
  }
  EXPECT_NEAR(e.status().step.forward_m, p.max_step_forward_m, 1e-5);
  for (int i = 0; i < 300; ++i) {
    e.Cycle(WalkRequest{0, -5, 5}, Upright(q), &q);
    const FootPlace& s = e.status().step;
    EXPECT_LE(std::hypot(s.forward_m / p.max_step_forward_m, s.left_m / p.max_step_sideways_m,
                         s.yaw_rad / DegToRad(p.max_step_turn_deg)),
              1 + 1e-9);
  }
  EXPECT_LT(e.status().step.left_m, 0);
  EXPECT_GT(e.status().step.yaw_rad, 0);
}

TEST(WalkEngine, StopsAfterAZeroRequest) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  WalkEngine e(nao, WalkParams{});
  robot::JointArray<double> q = e.standing_pose();
  for (int i = 0; i < 100; ++i) e.Cycle(WalkRequest{0.2, 0, 0}, Upright(q), &q);
  ASSERT_TRUE(e.status().walking);
  for (int i = 0; i < 200; ++i) e.Cycle(WalkRequest{}, Upright(q), &q);
  EXPECT_FALSE(e.status().walking);
}

TEST(WalkEngine, EveryTypeWalksWithinItsIk) {
  for (int type = 0; type < 5; ++type) {
    const robot::NaoDescription nao = robot::MakeNao(type);
    WalkEngine e(nao, WalkParams{});
    robot::JointArray<double> q = e.standing_pose();
    for (int i = 0; i < 200; ++i) e.Cycle(WalkRequest{0.15, 0.05, 0.3}, Upright(q), &q);
    EXPECT_EQ(e.status().ik_not_ok, 0) << type;
    for (int j = 0; j < nao.num_joints(); ++j) EXPECT_TRUE(std::isfinite(q[j]));
  }
}

}  // namespace
}  // namespace ksobi::behavior
