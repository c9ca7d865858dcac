#include "ksobi/kinematics/leg_ik.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "test_util.h"

namespace ksobi::kinematics {
namespace {

using robot::JointArray;
using testing::RandomAngles;
using testing::RandomRotation;

constexpr Side kSides[] = {Side::kLeft, Side::kRight};
constexpr FootPoint kPoints[] = {FootPoint::kSole, FootPoint::kAnkle, FootPoint::kCentre};

const char* Name(Side side) { return side == Side::kLeft ? "left" : "right"; }

// the foot pose of the whole-body forward kinematics
Pose FkFoot(const KinematicModel& m, const JointArray<double>& q, Side side, FootPoint point) {
  BodyPoses poses;
  ForwardKinematics(m, q, &poses);
  return FootPose(m, poses, side, point);
}

LegAngles LegOf(const JointArray<double>& q, Side side) {
  LegAngles a{};
  for (int i = 0; i < 6; ++i) a[i] = q[FirstLegJoint(side) + i];
  return a;
}

void ExpectWithinLimits(const LegIk& ik, Side side, const LegIkResult& r) {
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(std::isfinite(r.angles_deg[i])) << Name(side) << " joint " << i;
    EXPECT_GE(r.angles_deg[i], ik.min_deg(side, i)) << Name(side) << " joint " << i;
    EXPECT_LE(r.angles_deg[i], ik.max_deg(side, i)) << Name(side) << " joint " << i;
  }
}

TEST(LegIk, ReadsTheLimitsOfTheDescription) {
  const auto d = robot::MakeNao(0);
  const LegIk ik(d);
  for (Side side : kSides) {
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(ik.min_deg(side, i), d.joints[FirstLegJoint(side) + i].min_deg);
      EXPECT_EQ(ik.max_deg(side, i), d.joints[FirstLegJoint(side) + i].max_deg);
    }
  }
  EXPECT_EQ(ik.min_deg(Side::kLeft, 1), -25);
  EXPECT_EQ(ik.min_deg(Side::kRight, 1), -45);
}

TEST(LegIk, RefusesALegOfAnotherShape) {
  auto d = robot::MakeNao(0);
  d.joints[robot::kLle4].axis = Vec3::UnitZ();  // a knee about the vertical
  EXPECT_THROW(LegIk{d}, InputError);
  d = robot::MakeNao(0);
  d.joints[robot::kRle2].anchor += Vec3(0, 0, 0.01);  // hip hinges not through one point
  EXPECT_THROW(LegIk{d}, InputError);
  d = robot::MakeNao(0);
  d.joints[robot::kRle1].axis = Vec3(0, 0.5, 1).normalized();  // yaw-pitch axis leaves xz
  EXPECT_THROW(LegIk{d}, InputError);
  d = robot::MakeNao(0);
  d.joints.resize(10);  // no legs
  EXPECT_THROW(LegIk{d}, InputError);
}

TEST(LegIk, LegForwardKinematicsIsTheWholeBodyOnes) {
  Rng rng(5);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    const LegIk ik(d);
    for (int trial = 0; trial < 100; ++trial) {
      const JointArray<double> q = RandomAngles(d, rng);
      for (Side side : kSides) {
        for (FootPoint point : kPoints) {
          const Pose a = FkFoot(m, q, side, point);
          const Pose b = ik.FootPose(side, LegOf(q, side), point);
          EXPECT_LT((a.position - b.position).norm(), 1e-12);
          EXPECT_LT(RotationAngle(a.rotation, b.rotation), 1e-12);
        }
      }
    }
  }
}

TEST(LegIk, StraightLegsPerType) {
  // the construction pose's foot, for every type's leg lengths: all angles 0
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    const LegIk ik(d);
    for (Side side : kSides) {
      const LegIkResult r = ik.Solve(side, FkFoot(m, JointArray<double>{}, side, FootPoint::kSole));
      EXPECT_EQ(r.status, IkStatus::kOk) << "type " << t << " " << Name(side);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.angles_deg[i], 0, 1e-9) << "type " << t << " " << i;
    }
  }
  // a longer leg reaches the sole SoleDepth below the torso; the shorter one cannot
  const auto d0 = robot::MakeNao(0), d3 = robot::MakeNao(3);
  Pose deep;
  deep.position = Vec3(0.055, 0.015, -d3.SoleDepth());
  EXPECT_EQ(LegIk(d0).Solve(Side::kRight, deep).status, IkStatus::kUnreachable);
  deep.position.x() = d3.joints[robot::kRle1].anchor.x();
  deep.position.y() = d3.bodies[d3.FindBody("rfoot")].pos.y();
  const LegIkResult r3 = LegIk(d3).Solve(Side::kRight, deep);
  EXPECT_EQ(r3.status, IkStatus::kOk);
  EXPECT_LT(r3.position_error, 1e-9);
}

// FK(IK(FK(q))) = FK(q) for random angles within the limits, every type, both legs, every
// foot point: 2,000 poses per type, leg and point (60,000 in all)
TEST(LegIk, RoundTripOfRandomReachablePoses) {
  Rng rng(19);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    const LegIk ik(d);
    int failures = 0;  // a few reported, then the test stops
    for (Side side : kSides) {
      for (FootPoint point : kPoints) {
        for (int trial = 0; trial < 2000; ++trial) {
          JointArray<double> q = RandomAngles(d, rng);
          const Pose target = FkFoot(m, q, side, point);
          const LegIkResult r = ik.Solve(side, target, point);
          ExpectWithinLimits(ik, side, r);
          JointArray<double> got = q;
          SetLegAngles(side, r.angles_deg, &got);
          got[side == Side::kLeft ? robot::kLle7 : robot::kRle7] =
              q[side == Side::kLeft ? robot::kLle7 : robot::kRle7];
          const Pose reached = FkFoot(m, got, side, point);
          const double dp = (reached.position - target.position).norm();
          const double dr = RotationAngle(reached.rotation, target.rotation);
          const bool ok = r.status == IkStatus::kOk && dp < 1e-6 && dr < 1e-6 &&
                          r.position_error < 1e-6 && r.orientation_error < 1e-6;
          EXPECT_TRUE(ok) << "type " << t << " " << Name(side) << " trial " << trial << ": "
                          << IkStatusName(r.status) << " dp " << dp << " dr " << dr;
          // the solution within the limits is unique: the angles come back
          for (int i = 0; i < 6; ++i) {
            EXPECT_NEAR(r.angles_deg[i], q[FirstLegJoint(side) + i], 1e-6)
                << "type " << t << " " << Name(side) << " joint " << i;
          }
          if (!ok && ++failures > 5) return;
        }
      }
    }
  }
}

// far targets: unreachable, finite angles within the limits, the error reported
TEST(LegIk, UnreachablePosesGiveTheNearestStretchedLeg) {
  Rng rng(23);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const LegIk ik(d);
    const double reach = d.SoleDepth();  // more than the hip-sole distance
    for (Side side : kSides) {
      const Vec3 hip = d.joints[FirstLegJoint(side)].anchor;
      for (int trial = 0; trial < 1000; ++trial) {
        // a direction in the lower half-space, 1.2 to 3 leg lengths away
        Vec3 dir(rng.Normal(), rng.Normal(), -std::abs(rng.Normal()));
        dir.normalize();
        Pose target;
        target.position = hip + rng.Uniform(1.2, 3.0) * reach * dir;
        target.rotation = trial % 2 == 0 ? Mat3::Identity() : RandomRotation(rng);
        const LegIkResult r = ik.Solve(side, target);
        EXPECT_EQ(r.status, IkStatus::kUnreachable) << "type " << t << " trial " << trial;
        ExpectWithinLimits(ik, side, r);
        EXPECT_GT(r.position_error, 0.1 * reach);
        EXPECT_TRUE(std::isfinite(r.position_error) && std::isfinite(r.orientation_error));
        const LegIkResult f = ik.SolveWithYawPitch(side, target, rng.Uniform(-90, 1));
        EXPECT_EQ(f.status, IkStatus::kUnreachable) << "type " << t << " trial " << trial;
        ExpectWithinLimits(ik, side, f);
      }
      // straight below, too far, foot flat: the leg hangs straight
      Pose below;
      below.position = Vec3(hip.x(), 0.02, -2.0);
      const LegIkResult r = ik.Solve(side, below);
      EXPECT_EQ(r.status, IkStatus::kUnreachable);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.angles_deg[i], 0, 2.0) << i;
      EXPECT_NEAR(r.position_error, 2.0 - reach, 0.02);
      EXPECT_LT(r.orientation_error, 1e-9);
      // the ankle at the hip: too near even for a knee folded past its range
      Pose inside;
      inside.position = hip;
      EXPECT_EQ(ik.Solve(side, inside, FootPoint::kAnkle).status, IkStatus::kUnreachable);
      ExpectWithinLimits(ik, side, ik.Solve(side, inside, FootPoint::kAnkle));
      // the sole at the hip: reachable only with the knee folded past its range
      EXPECT_EQ(ik.Solve(side, inside).status, IkStatus::kClamped);
      ExpectWithinLimits(ik, side, ik.Solve(side, inside));
    }
  }
}

TEST(LegIk, NotFiniteTargetsAreUnreachableNotNan) {
  const auto d = robot::MakeNao(0);
  const LegIk ik(d);
  Pose bad;
  bad.position = Vec3(0, NAN, -0.3);
  for (Side side : kSides) {
    const LegIkResult r = ik.Solve(side, bad);
    EXPECT_EQ(r.status, IkStatus::kUnreachable);
    ExpectWithinLimits(ik, side, r);
    EXPECT_EQ(ik.SolveWithYawPitch(side, bad, 0).status, IkStatus::kUnreachable);
    Pose ok;
    ok.position = Vec3(0.055, 0.02, -0.3);
    const LegIkResult y = ik.SolveWithYawPitch(side, ok, INFINITY);
    EXPECT_EQ(y.status, IkStatus::kUnreachable);
    ExpectWithinLimits(ik, side, y);
  }
}

// any target at all: the angles are finite and within the limits, and "ok" means met
TEST(LegIk, JointLimitsAlwaysHold) {
  Rng rng(29);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const LegIk ik(d);
    int counts[3] = {0, 0, 0};
    for (Side side : kSides) {
      for (int trial = 0; trial < 3000; ++trial) {
        Pose target;
        target.position =
            Vec3(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), rng.Uniform(-0.5, 0.1));
        target.rotation = RandomRotation(rng);
        for (const LegIkResult& r :
             {ik.Solve(side, target), ik.SolveWithYawPitch(side, target, rng.Uniform(-90, 1))}) {
          ExpectWithinLimits(ik, side, r);
          ASSERT_TRUE(std::isfinite(r.position_error) && std::isfinite(r.orientation_error));
          ++counts[static_cast<int>(r.status)];
          if (r.status == IkStatus::kOk) {
            EXPECT_LT(r.position_error, 1e-6);
          }
        }
        // the full solve: ok exactly when the pose is met
        const LegIkResult r = ik.Solve(side, target);
        if (r.status == IkStatus::kOk) {
          EXPECT_LT(r.orientation_error, 1e-6);
        }
        if (r.position_error > 1e-6 || r.orientation_error > 1e-6) {
          EXPECT_NE(r.status, IkStatus::kOk);
        }
      }
    }
    // random poses are mostly out of reach or past a limit
    EXPECT_GT(counts[1] + counts[2], counts[0]) << "type " << t;
    EXPECT_GT(counts[1], 0) << "type " << t;
    EXPECT_GT(counts[2], 0) << "type " << t;
  }
}

TEST(LegIk, APosePastALimitIsClamped) {
  const auto d = robot::MakeNao(0);
  const KinematicModel m(d);
  const LegIk ik(d);
  JointArray<double> q{};
  q[robot::kLle2] = -40;  // left hip roll, range -25..45
  q[robot::kLle4] = -50;
  q[robot::kLle3] = 30;
  const Pose target = FkFoot(m, q, Side::kLeft, FootPoint::kSole);
  const LegIkResult r = ik.Solve(Side::kLeft, target);
  EXPECT_EQ(r.status, IkStatus::kClamped);
  ExpectWithinLimits(ik, Side::kLeft, r);
  EXPECT_NEAR(r.angles_deg[1], -25, 1e-12);
  EXPECT_GT(r.position_error, 0.01);
  // and the lower joints past theirs: the hip still turns the foot to the target orientation
  q = JointArray<double>{};
  q[robot::kRle6] = 60;  // right ankle roll, range -25..45
  const Pose tilted = FkFoot(m, q, Side::kRight, FootPoint::kSole);
  const LegIkResult s = ik.Solve(Side::kRight, tilted);
  EXPECT_EQ(s.status, IkStatus::kClamped);
  EXPECT_NEAR(s.angles_deg[5], 45, 1e-12);
  EXPECT_LT(s.orientation_error, 1e-9);
}

// the hip yaw-pitch given: with the full solution's it is the full solution; with another
// the target point and the sole normal are met and the turn about the normal is reported
TEST(LegIk, FixedYawPitchReproducesTheFullSolutionAndReportsTheResidual) {
  Rng rng(31);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    const LegIk ik(d);
    int with_residual = 0, large_residual = 0;
    for (Side side : kSides) {
      for (FootPoint point : kPoints) {
        for (int trial = 0; trial < 500; ++trial) {
          const JointArray<double> q = RandomAngles(d, rng);
          const Pose target = FkFoot(m, q, side, point);
          const LegIkResult full = ik.Solve(side, target, point);
          ASSERT_EQ(full.status, IkStatus::kOk);
          const LegIkResult same = ik.SolveWithYawPitch(side, target, full.angles_deg[0], point);
          EXPECT_EQ(same.status, IkStatus::kOk);
          for (int i = 0; i < 6; ++i) EXPECT_NEAR(same.angles_deg[i], full.angles_deg[i], 1e-6);
          EXPECT_LT(same.position_error, 1e-6);
          EXPECT_LT(same.orientation_error, 1e-6);

          // another yaw-pitch, 2 to 15 degrees off, within the range
          const double off = (rng.Uniform() < 0.5 ? -1 : 1) * rng.Uniform(2, 15);
          const double yp = std::clamp(full.angles_deg[0] + off, -90.0, 1.0);
          if (std::abs(yp - full.angles_deg[0]) < 2) continue;
          const LegIkResult other = ik.SolveWithYawPitch(side, target, yp, point);
          ExpectWithinLimits(ik, side, other);
          EXPECT_EQ(other.angles_deg[0], yp);
          // the reported residual is the reached pose's
          JointArray<double> got = q;
          SetLegAngles(side, other.angles_deg, &got);
          const Pose reached = FkFoot(m, got, side, point);
          EXPECT_NEAR(other.orientation_error, RotationAngle(reached.rotation, target.rotation),
                      1e-9);
          EXPECT_NEAR(other.position_error, (reached.position - target.position).norm(), 1e-9);
          if (other.status != IkStatus::kOk) continue;
          ++with_residual;
          EXPECT_LT(other.position_error, 1e-6);
          // the sole's normal is met; what is left is a turn about it
          EXPECT_LT((reached.rotation.col(2) - target.rotation.col(2)).norm(), 1e-6);
          // some poses turn the foot little with the yaw-pitch, most turn it clearly
          EXPECT_GT(other.orientation_error, 1e-8);
          large_residual += other.orientation_error > 1e-3;
          const Eigen::AngleAxisd left_over(reached.rotation.transpose() * target.rotation);
          EXPECT_GT(std::abs(left_over.axis().z()), 1 - 1e-6);
        }
      }
    }
    EXPECT_GT(with_residual, 1000) << "type " << t;
    EXPECT_GT(large_residual, 0.9 * with_residual) << "type " << t;
  }
}

TEST(LegIk, CoupledLegsShareTheYawPitch) {
  Rng rng(37);
  const auto d = robot::MakeNao(0);
  const KinematicModel m(d);
  const LegIk ik(d);
  for (int trial = 0; trial < 200; ++trial) {
    JointArray<double> q = RandomAngles(d, rng);
    q[robot::kRle1] = q[robot::kLle1];  // reachable with one yaw-pitch
    const Pose l = FkFoot(m, q, Side::kLeft, FootPoint::kSole);
    const Pose r = FkFoot(m, q, Side::kRight, FootPoint::kSole);
    const LegPairResult both = ik.SolveCoupled(l, r);
    EXPECT_NEAR(both.yaw_pitch_deg, q[robot::kLle1], 1e-6);
    EXPECT_EQ(both.left.angles_deg[0], both.right.angles_deg[0]);
    EXPECT_EQ(both.left.status, IkStatus::kOk);
    EXPECT_EQ(both.right.status, IkStatus::kOk);
    EXPECT_LT(both.left.position_error + both.right.position_error, 1e-6);
    EXPECT_LT(both.left.orientation_error + both.right.orientation_error, 1e-6);
    // different yaw-pitches: the weighted mean
    q[robot::kRle1] = q[robot::kLle1] * 0.5;
    const LegPairResult mixed =
        ik.SolveCoupled(l, FkFoot(m, q, Side::kRight, FootPoint::kSole), FootPoint::kSole, 0.25);
    EXPECT_NEAR(mixed.yaw_pitch_deg, 0.25 * q[robot::kLle1] + 0.75 * q[robot::kRle1], 1e-6);
    EXPECT_EQ(mixed.left.angles_deg[0], mixed.yaw_pitch_deg);
    EXPECT_EQ(mixed.right.angles_deg[0], mixed.yaw_pitch_deg);
  }
}

TEST(LegIk, SetLegAnglesWritesTheLegAndZeroesTheToe) {
  JointArray<double> q{};
  q.fill(7);
  SetLegAngles(Side::kRight, {1, 2, 3, 4, 5, 6}, &q);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(q[robot::kRle1 + i], i + 1);
  EXPECT_EQ(q[robot::kRle7], 0);
  EXPECT_EQ(q[robot::kLle7], 7);
  EXPECT_EQ(q[robot::kLle1], 7);
  EXPECT_STREQ(IkStatusName(IkStatus::kClamped), "clamped");
}

}  // namespace
}  // namespace ksobi::kinematics
