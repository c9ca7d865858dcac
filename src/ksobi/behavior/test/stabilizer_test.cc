// The stabilization equations of thesis 6.2 against hand-computed cases, their refusals, and
// the Stabilizer moving the predicted centre of mass toward its goal.

#include "ksobi/behavior/approach/stabilizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"

namespace ksobi::behavior {
namespace {

using kinematics::Side;

TEST(ArmAngles, HandComputedCases) {
  // dir (0.05, 0.05), |armCom| 0.1: A1 = atan(1) - 90 = -45, A2 = asin(0.05 / (0.1 cos 45))
  StabilizeAngles a = ArmAngles({0.05, 0.05}, 0.1);
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_NEAR(a.a, -45.0, 1e-9);
  EXPECT_NEAR(a.b, 45.0, 1e-9);
  // dir (0.1, 0.02), 0.05: A1 = atan(5) - 90 = -11.3099, A2 = asin(0.02 / (0.05 cos A1))
  a = ArmAngles({0.1, 0.02}, 0.05);
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_NEAR(a.a, -11.309932474020215, 1e-9);
  EXPECT_NEAR(a.b, 24.07433722530343, 1e-9);
  // the same move to the right: the mirror image (A1 alike, A2 negated; the thesis's
  // tan^-1(x / y) would give A1 = -168.69, the arms swung back for a move forward)
  a = ArmAngles({0.1, -0.02}, 0.05);
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_NEAR(a.a, -11.309932474020215, 1e-9);
  EXPECT_NEAR(a.b, -24.07433722530343, 1e-9);
  // straight forward: atan(+inf) = 90, so A1 = 0 and A2 = 0
  a = ArmAngles({0.1, 0.0}, 0.05);
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_NEAR(a.a, 0.0, 1e-12);
  EXPECT_NEAR(a.b, 0.0, 1e-12);
}

TEST(ArmAngles, RefusesWhatTheArmsCannotDo) {
  EXPECT_FALSE(ArmAngles({0, 0}, 0.1).ok);  // nothing to move
  // A1 = -87.1: cos A1 = 0.05, the argument 0.2 / (0.1 x 0.05) = 40
  const StabilizeAngles far = ArmAngles({0.01, 0.2}, 0.1);
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.why.find("outside [-1, 1]"), std::string::npos) << far.why;
  EXPECT_FALSE(ArmAngles({0.05, 0.05}, 0).ok);  // the arm's CoM at the shoulder
  EXPECT_FALSE(ArmAngles({std::numeric_limits<double>::quiet_NaN(), 0.1}, 0.1).ok);
}

TEST(SingleSupportAnkle, HandComputedCase) {
  // k = 4.607 / 4.407; pitch = asin(k 0.01 / 0.28 + sin 10), roll = asin(k (-0.005) / 0.27)
  const StabilizeAngles a = SingleSupportAnkle({0.01, -0.005}, 4.607, 0.2, 0.28, 0.27, 10, 0);
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_NEAR(a.a, 12.179980093379951, 1e-9);
  EXPECT_NEAR(a.b, -1.1092544117792915, 1e-9);
  // no change asked: the old angles back
  const StabilizeAngles same = SingleSupportAnkle({0, 0}, 4.607, 0.2, 0.28, 0.27, 7, -3);
  ASSERT_TRUE(same.ok);
  EXPECT_NEAR(same.a, 7, 1e-9);
  EXPECT_NEAR(same.b, -3, 1e-9);
}

TEST(SingleSupportAnkle, RefusesOutOfRange) {
  EXPECT_FALSE(SingleSupportAnkle({0.3, 0}, 4.607, 0.2, 0.28, 0.27, 0, 0).ok);   // pitch > 1
  EXPECT_FALSE(SingleSupportAnkle({0, -0.3}, 4.607, 0.2, 0.28, 0.27, 0, 0).ok);  // roll < -1
  EXPECT_FALSE(SingleSupportAnkle({0.01, 0}, 0.2, 0.2, 0.28, 0.27, 0, 0).ok);    // M = m_foot
  EXPECT_FALSE(SingleSupportAnkle({0.01, 0}, 4.607, 0.2, 0, 0.27, 0, 0).ok);     // comMagX 0
}

TEST(DoubleSupportRoll, HandComputedCase) {
  // denominator 0.3 (4.607 - 2.08) + 0.15 x 1.04 x 2 = 1.0701; theta = 2 + asin(0.01 x 4.607 / it)
  const StabilizeAngles r = DoubleSupportRoll(0.01, 4.607, 0.3, 1.04, 1.04, 0.15, 0.15, 2);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_NEAR(r.a, 4.4674634663931245, 1e-9);
}

TEST(DoubleSupportRoll, RefusesOutOfRange) {
  EXPECT_FALSE(DoubleSupportRoll(0.5, 4.607, 0.3, 1.04, 1.04, 0.15, 0.15, 0).ok);
  EXPECT_FALSE(DoubleSupportRoll(0.01, 4.607, 0, 1.04, 1.04, 0, 0, 0).ok);  // no moment
  EXPECT_FALSE(
      DoubleSupportRoll(std::numeric_limits<double>::infinity(), 4.607, 0.3, 1, 1, 0.1, 0.1, 0).ok);
}

TEST(StabilizeMode, Names) {
  for (StabilizeMode m :
       {StabilizeMode::kKeyframe, StabilizeMode::kDynamic, StabilizeMode::kMomentum})
    EXPECT_EQ(StabilizeModeFromName(std::string(StabilizeModeName(m))), m);
  EXPECT_THROW(StabilizeModeFromName("magic"), InputError);
}

// the walk's standing pose: both feet down, knees bent
robot::JointArray<double> Standing(const robot::NaoDescription& nao) {
  const WalkEngine e(nao, WalkParams{});
  return e.standing_pose();
}

TEST(Stabilizer, MovesThePredictedComTowardTheGoal) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const kinematics::KinematicModel km(nao);
  const robot::JointArray<double> q = Standing(nao);
  for (bool double_support : {false, true}) {
    for (const Vec2& shift : {Vec2(0.03, 0), Vec2(-0.03, 0), Vec2(0, 0.025), Vec2(0.02, -0.02)}) {
      StabilizeConfig c;
      c.arms = false;  // the ankles (and hips) alone: their effect is the large one
      c.ankle_threshold_m = 0;
      c.max_rate_deg = 0;  // one solve, the whole way
      Stabilizer st(nao, Side::kRight, StabilizeMode::kDynamic, c);
      const Vec2 now = ComInSole(km, q, Side::kRight).head<2>();
      robot::JointArray<double> off{};
      const StabilizeStep s =
          st.Solve(q, double_support, now + shift, Vec2::Zero(), Vec2::Zero(), &off);
      EXPECT_EQ(s.refusals, 0) << s.last_refusal;
      EXPECT_NEAR((s.error - shift).norm(), 0, 1e-12);
      EXPECT_LT(s.residual.norm(), 0.25 * shift.norm())
          << "double " << double_support << " shift " << shift.transpose();
      // the prediction it reports is the kinematics of the offset pose
      robot::JointArray<double> moved = q;
      for (int j = 0; j < robot::kMaxJoints; ++j) moved[j] += off[j];
      const Vec2 after = ComInSole(km, moved, Side::kRight).head<2>();
      EXPECT_NEAR((now + shift - after - s.residual).norm(), 0, 1e-12);
      if (double_support && shift.x() == 0) {
        EXPECT_TRUE(s.hips_used);
        // a sideways shift: both feet keep their orientation in the torso (the hips undo the
        // ankle rolls; a forward one tips the whole body over the ankles instead)
        for (Side side : {Side::kLeft, Side::kRight}) {
          kinematics::BodyPoses a, b;
          kinematics::ForwardKinematics(km, q, &a);
          kinematics::ForwardKinematics(km, moved, &b);
          EXPECT_LT(kinematics::RotationAngle(kinematics::FootPose(km, a, side).rotation,
                                              kinematics::FootPose(km, b, side).rotation),
                    1e-9);
        }
      }
    }
  }
}

TEST(Stabilizer, OffsetsChangeAtMostTheRateLimitPerSolve) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const kinematics::KinematicModel km(nao);
  const robot::JointArray<double> q = Standing(nao);
  StabilizeConfig c;
  c.arms = false;
  c.ankle_threshold_m = 0;
  c.max_rate_deg = 0.5;
  Stabilizer st(nao, Side::kRight, StabilizeMode::kDynamic, c);
  const Vec2 goal = ComInSole(km, q, Side::kRight).head<2>() + Vec2(0.03, 0);
  robot::JointArray<double> off{}, prev{};
  double residual = 1;
  for (int i = 0; i < 40; ++i) {
    residual = st.Solve(q, false, goal, Vec2::Zero(), Vec2::Zero(), &off).residual.norm();
    for (int j = 0; j < robot::kMaxJoints; ++j) EXPECT_LE(std::abs(off[j] - prev[j]), 0.5 + 1e-12);
    prev = off;
  }
  EXPECT_LT(residual, 0.01);  // it gets there, a step at a time
}

TEST(Stabilizer, KeyframeModeLeavesTheTargetsAlone) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const robot::JointArray<double> q = Standing(nao);
  Stabilizer st(nao, Side::kLeft, StabilizeMode::kKeyframe, StabilizeConfig{});
  robot::JointArray<double> off;
  off.fill(3);
  st.Solve(q, true, Vec2(0.05, 0.05), Vec2::Zero(), Vec2::Zero(), &off);
  for (double v : off) EXPECT_EQ(v, 0);
}

TEST(Stabilizer, OffsetsStayWithinTheirLimit) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const robot::JointArray<double> q = Standing(nao);
  StabilizeConfig c;
  c.max_offset_deg = 2;
  c.max_rate_deg = 0;
  Stabilizer st(nao, Side::kLeft, StabilizeMode::kDynamic, c);
  robot::JointArray<double> off{};
  st.Solve(q, false, Vec2(0.2, -0.2), Vec2::Zero(), Vec2::Zero(), &off);
  for (double v : off) EXPECT_LE(std::abs(v), 2 + 1e-12);
}

TEST(Stabilizer, MomentumLeansAgainstATopple) {
  // the robot tipping forward: the capture point is ahead, so the goal moves back and the
  // offsets pull the predicted CoM backward
  const robot::NaoDescription nao = robot::MakeNao(0);
  const kinematics::KinematicModel km(nao);
  const robot::JointArray<double> q = Standing(nao);
  StabilizeConfig c;
  c.arms = false;
  c.ankle_threshold_m = 0;
  c.measured_gain = 0;
  c.velocity_filter = 1;
  c.velocity_deadband = 0;
  c.max_rate_deg = 0;
  Stabilizer st(nao, Side::kRight, StabilizeMode::kMomentum, c);
  const Vec2 now = ComInSole(km, q, Side::kRight).head<2>();
  robot::JointArray<double> off{};
  // the torso turning nose-down at 60 deg/s: tipping forward at h x 1.05 rad/s
  const Vec2 v = st.TipVelocity(Vec3(-60, 0, 0));
  EXPECT_NEAR(v.x(), c.com_height_m * DegToRad(60), 1e-12);
  EXPECT_NEAR(v.y(), 0, 1e-12);
  EXPECT_NEAR(st.TipVelocity(Vec3(0, 30, 0)).y(), -c.com_height_m * DegToRad(30), 1e-12);
  const StabilizeStep s = st.Solve(q, false, now, Vec2::Zero(), v, &off);
  EXPECT_GT(st.com_velocity().x(), 0.1);
  EXPECT_LT(s.error.x(), -0.005);
  robot::JointArray<double> moved = q;
  for (int j = 0; j < robot::kMaxJoints; ++j) moved[j] += off[j];
  EXPECT_LT(ComInSole(km, moved, Side::kRight).x(), now.x());
  // inside the dead band the goal stays the desired point; beyond it only the excess counts
  for (double band : {0.5, 0.1}) {
    c.velocity_deadband = band;
    Stabilizer banded(nao, Side::kRight, StabilizeMode::kMomentum, c);
    const StabilizeStep b = banded.Solve(q, false, now, Vec2::Zero(), v, &off);
    const double omega = std::sqrt(9.81 / c.com_height_m);
    const double expect = -c.capture_gain * std::max(0.0, v.x() - band) / omega;
    EXPECT_NEAR(b.error.x(), expect, 1e-9) << band;
  }
}

}  // namespace
TEST(Stabilizer, TheOtherFootIsTheMirrorImage) {
  // a right-footed kick's stabilization is the left-footed one's reflected: the same pose,
  // goal, tipping and tip velocity mirrored give the mirrored offsets, in every mode
  const robot::NaoDescription nao = robot::MakeNao(0);
  const kinematics::KinematicModel km(nao);
  robot::JointArray<double> q = Standing(nao);
  q[robot::kLle2] += 4;  // not symmetric itself
  q[robot::kLle3] += 6;
  q[robot::kRae2] -= 10;
  auto mirror = [](const robot::JointArray<double>& a) {
    robot::JointArray<double> m{};
    for (int j = 0; j < robot::kMaxJoints; ++j)
      m[robot::MirrorJoint(j)] = robot::MirrorSign(j) * a[j];
    return m;
  };
  auto flip = [](const Vec2& v) { return Vec2(v.x(), -v.y()); };
  for (StabilizeMode mode : {StabilizeMode::kDynamic, StabilizeMode::kMomentum}) {
    for (bool double_support : {false, true}) {
      // (the small shifts are the arms' alone: for the larger ones their asin is refused)
      for (const Vec2& shift : {Vec2(0.002, 0.0015), Vec2(0.002, -0.0015), Vec2(0.02, 0.015),
                                Vec2(0.02, -0.015), Vec2(-0.01, 0.02)}) {
        StabilizeConfig c;
        c.ankle_threshold_m = 0;
        c.max_rate_deg = 0;
        Stabilizer right(nao, Side::kRight, mode, c), left(nao, Side::kLeft, mode, c);
        const Vec2 goal = ComInSole(km, q, Side::kRight).head<2>() + shift;
        const Vec2 tipping(0.004, -0.006), velocity(0.05, 0.08);
        robot::JointArray<double> a{}, b{};
        const StabilizeStep sa = right.Solve(q, double_support, goal, tipping, velocity, &a);
        const StabilizeStep sb =
            left.Solve(mirror(q), double_support, flip(goal), flip(tipping), flip(velocity), &b);
        EXPECT_EQ(sa.refusals, sb.refusals) << sa.last_refusal << " / " << sb.last_refusal;
        EXPECT_EQ(sa.arms_used, sb.arms_used);
        EXPECT_EQ(sa.hips_used, sb.hips_used);
        if (double_support && shift.norm() > 0.005) EXPECT_TRUE(sa.hips_used) << sa.last_refusal;
        if (mode == StabilizeMode::kDynamic && shift.norm() < 0.005)
          EXPECT_TRUE(sa.arms_used) << sa.last_refusal;
        const robot::JointArray<double> ma = mirror(a);
        for (int j = 0; j < robot::kMaxJoints; ++j)
          EXPECT_NEAR(ma[j], b[j], 1e-6) << StabilizeModeName(mode) << " double " << double_support
                                         << " shift " << shift.transpose() << " joint " << j;
        EXPECT_NEAR((flip(sa.residual) - sb.residual).norm(), 0, 1e-6);
      }
    }
  }
}

}  // namespace ksobi::behavior
