#include "ksobi/kinematics/forward_kinematics.h"

#include <gtest/gtest.h>

#include <string>

#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"
#include "test_util.h"

namespace ksobi::kinematics {
namespace {

using robot::JointArray;
using testing::RandomAngles;

// the reflection x -> -x: left <-> right
const Mat3 kMirror = Vec3(-1, 1, 1).asDiagonal();

TEST(KinematicModel, ReadsTheDescription) {
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    EXPECT_EQ(m.num_bodies(), static_cast<int>(d.bodies.size()));
    EXPECT_EQ(m.num_bodies(), t == 4 ? 25 : 23);
    EXPECT_EQ(m.num_joints(), d.num_joints());
    EXPECT_NEAR(m.total_mass(), d.TotalMass(), 1e-12);
    EXPECT_EQ(m.body_name(m.foot(Side::kLeft)), "lfoot");
    EXPECT_EQ(m.body_name(m.foot(Side::kRight)), "rfoot");
    EXPECT_EQ(m.FindBody("rshank"), d.FindBody("rshank"));
    EXPECT_EQ(m.FindBody("nothing"), -1);
    EXPECT_EQ(m.link(0).parent, -1);
    EXPECT_EQ(m.link(m.FindBody("lthigh")).joint, robot::kLle3);
  }
}

TEST(KinematicModel, RefusesWhatIsNotATree) {
  auto d = robot::MakeNao(0);
  d.bodies[1].parent = 5;  // the neck after its parent
  EXPECT_THROW(KinematicModel{d}, InputError);
  d = robot::MakeNao(0);
  d.joints[robot::kHe2].child = d.joints[robot::kHe1].child;  // two joints on the neck
  EXPECT_THROW(KinematicModel{d}, InputError);
  d = robot::MakeNao(0);
  d.joints[robot::kHe1].child = 0;  // the torso moved by a joint
  EXPECT_THROW(KinematicModel{d}, InputError);
}

TEST(ForwardKinematics, ConstructionPoseIsTheDescription) {
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    BodyPoses poses;
    ForwardKinematics(m, JointArray<double>{}, &poses);
    for (int b = 0; b < m.num_bodies(); ++b) {
      EXPECT_LT((poses.body[b].position - d.bodies[b].pos).norm(), 1e-15) << d.bodies[b].name;
      EXPECT_TRUE(poses.body[b].rotation.isIdentity(0)) << d.bodies[b].name;
    }
    // the soles lie SoleDepth below the torso centre; the ankle point is the roll anchor
    for (Side side : {Side::kLeft, Side::kRight}) {
      EXPECT_NEAR(FootPose(m, poses, side).position.z(), -d.SoleDepth(), 1e-15);
      const int roll = side == Side::kLeft ? robot::kLle6 : robot::kRle6;
      EXPECT_LT(
          (FootPose(m, poses, side, FootPoint::kAnkle).position - d.joints[roll].anchor).norm(),
          1e-15);
      EXPECT_LT((FootPose(m, poses, side, FootPoint::kCentre).position - d.bodies[m.foot(side)].pos)
                    .norm(),
                1e-15);
    }
  }
}

TEST(ForwardKinematics, KneeBendByHand) {
  const auto d = robot::MakeNao(0);
  const KinematicModel m(d);
  JointArray<double> q{};
  q[robot::kLle4] = -90;  // the shank swings back, horizontal
  BodyPoses poses;
  ForwardKinematics(m, q, &poses);
  // knee anchor (-0.055, -0.005, -0.235); the ankle was 0.1 below it, now 0.1 behind it
  EXPECT_LT((poses.body[d.FindBody("lankle")].position - Vec3(-0.055, -0.105, -0.235)).norm(),
            1e-12);
  // the foot (0.03 forward, 0.04 below the ankle) turns with it: 0.03 down, 0.04 back
  EXPECT_LT((poses.body[d.FindBody("lfoot")].position - Vec3(-0.055, -0.145, -0.265)).norm(),
            1e-12);
  EXPECT_TRUE(poses.body[d.FindBody("lfoot")].rotation.isApprox(
      AxisRotation(Vec3::UnitX(), DegToRad(-90)), 1e-12));
  // the other leg has not moved
  EXPECT_LT((poses.body[d.FindBody("rfoot")].position - d.bodies[d.FindBody("rfoot")].pos).norm(),
            1e-15);
}

TEST(ForwardKinematics, HipYawPitchTurnsAboutTheTiltedAxis) {
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    JointArray<double> q{};
    q[robot::kRle1] = -60;
    BodyPoses poses;
    ForwardKinematics(m, q, &poses);
    const Vec3 hip = d.joints[robot::kRle1].anchor;
    const Mat3 r = AxisRotation(Vec3(-1, 0, 1).normalized(), DegToRad(-60));
    for (const char* name : {"rthigh", "rshank", "rfoot"}) {
      const int b = d.FindBody(name);
      EXPECT_LT((poses.body[b].position - (hip + r * (d.bodies[b].pos - hip))).norm(), 1e-12)
          << name;
      EXPECT_TRUE(poses.body[b].rotation.isApprox(r, 1e-12)) << name;
    }
  }
}

TEST(ForwardKinematics, MirroredAnglesGiveTheMirroredPose) {
  Rng rng(7);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    for (int trial = 0; trial < 200; ++trial) {
      JointArray<double> q = RandomAngles(d, rng);
      q[robot::kHe1] = 0;  // the league's rule keeps head yaw's sign; the reflection flips it
      JointArray<double> mq{};
      for (int j = 0; j < d.num_joints(); ++j)
        mq[robot::MirrorJoint(j)] = robot::MirrorSign(j) * q[j];
      BodyPoses a, b;
      ForwardKinematics(m, q, &a);
      ForwardKinematics(m, mq, &b);
      for (int i = 0; i < m.num_bodies(); ++i) {
        std::string twin = m.body_name(i);
        if (twin[0] == 'l' || twin[0] == 'r') twin[0] = twin[0] == 'l' ? 'r' : 'l';
        const int k = m.FindBody(twin);
        ASSERT_GE(k, 0) << twin;
        EXPECT_LT((kMirror * a.body[i].position - b.body[k].position).norm(), 1e-12) << twin;
        EXPECT_TRUE((kMirror * a.body[i].rotation * kMirror).isApprox(b.body[k].rotation, 1e-12))
            << twin;
      }
    }
  }
}

TEST(ForwardKinematics, RigidLinksKeepTheirLengths) {
  Rng rng(11);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    BodyPoses poses;
    for (int trial = 0; trial < 200; ++trial) {
      ForwardKinematics(m, RandomAngles(d, rng), &poses);
      for (int b = 1; b < m.num_bodies(); ++b) {
        const Mat3& r = poses.body[b].rotation;
        EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
        EXPECT_NEAR(r.determinant(), 1, 1e-12);
        const int p = d.bodies[b].parent;
        // the joint's anchor is the same point seen from the parent and from the child
        const int j = m.link(b).joint;
        if (j < 0) continue;
        const Vec3 from_parent = poses.body[p] * (d.joints[j].anchor - d.bodies[p].pos);
        const Vec3 from_child = poses.body[b] * (d.joints[j].anchor - d.bodies[b].pos);
        EXPECT_LT((from_parent - from_child).norm(), 1e-12);
        // and so is its axis
        EXPECT_LT((poses.body[p].rotation * d.joints[j].axis - r * d.joints[j].axis).norm(), 1e-12);
      }
    }
  }
}

TEST(ForwardKinematics, TheToeMovesOnlyItself) {
  const auto d = robot::MakeNao(4);
  const KinematicModel m(d);
  JointArray<double> q{};
  q[robot::kLle4] = -40;
  q[robot::kLle5] = 20;
  BodyPoses flat, bent;
  ForwardKinematics(m, q, &flat);
  q[robot::kLle7] = 60;
  ForwardKinematics(m, q, &bent);
  const int toe = d.FindBody("ltoe");
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (b == toe) continue;
    EXPECT_LT((flat.body[b].position - bent.body[b].position).norm(), 1e-15) << d.bodies[b].name;
  }
  // the toe turns 60 degrees about the foot's x axis through its anchor
  const Pose& foot = bent.body[m.foot(Side::kLeft)];
  const Vec3 anchor = foot * (d.joints[robot::kLle7].anchor - d.bodies[m.foot(Side::kLeft)].pos);
  const Mat3 turn = AxisRotation(Vec3::UnitX(), DegToRad(60));
  const Vec3 expect =
      anchor + foot.rotation * turn * (d.bodies[toe].pos - d.joints[robot::kLle7].anchor);
  EXPECT_LT((bent.body[toe].position - expect).norm(), 1e-12);
  EXPECT_GT((bent.body[toe].position - flat.body[toe].position).norm(), 0.01);
  EXPECT_TRUE(bent.body[toe].rotation.isApprox(foot.rotation * turn, 1e-12));
}

TEST(CenterOfMass, IsTheMassWeightedMeanOfTheBodies) {
  Rng rng(3);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto d = robot::MakeNao(t);
    const KinematicModel m(d);
    // construction pose: from the description directly
    Vec3 sum = Vec3::Zero();
    for (const auto& b : d.bodies) sum += b.mass * b.pos;
    EXPECT_LT((CenterOfMass(m, JointArray<double>{}) - sum / d.TotalMass()).norm(), 1e-15);
    // the symmetric construction pose has its centre of mass on the plane x = 0
    EXPECT_NEAR(CenterOfMass(m, JointArray<double>{}).x(), 0, 1e-15);
    for (int trial = 0; trial < 50; ++trial) {
      const JointArray<double> q = RandomAngles(d, rng);
      BodyPoses poses;
      ForwardKinematics(m, q, &poses);
      Vec3 s = Vec3::Zero();
      for (int b = 0; b < m.num_bodies(); ++b) s += d.bodies[b].mass * poses.body[b].position;
      EXPECT_LT((CenterOfMass(m, poses) - s / d.TotalMass()).norm(), 1e-15);
      EXPECT_LT((CenterOfMass(m, q) - CenterOfMass(m, poses)).norm(), 1e-15);
    }
  }
}

TEST(CenterOfMass, MovesWithTheArms) {
  const auto d = robot::MakeNao(0);
  const KinematicModel m(d);
  const Vec3 straight = CenterOfMass(m, JointArray<double>{});
  // arms hanging down (shoulder pitch -90): the centre of mass drops and moves back
  const Vec3 hanging = CenterOfMass(m, d.StandingPose());
  EXPECT_LT(hanging.z(), straight.z() - 0.005);
  EXPECT_LT(hanging.y(), straight.y() - 0.005);
  EXPECT_NEAR(hanging.x(), 0, 1e-15);
}

}  // namespace
}  // namespace ksobi::kinematics
