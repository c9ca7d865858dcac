#include "ksobi/robot/nao.h"

#include <gtest/gtest.h>

#include "ksobi/common/error.h"

namespace ksobi::robot {
namespace {

TEST(Nao, TotalMassIsSpecifiedForEveryType) {
  for (int t = 0; t < kNumTypes; ++t) {
    EXPECT_NEAR(MakeNao(t).TotalMass(), 4.6071, 1e-9) << "type " << t;
  }
}

TEST(Nao, SoleDepthPerType) {
  EXPECT_NEAR(MakeNao(0).SoleDepth(), 0.385, 1e-9);
  EXPECT_NEAR(MakeNao(1).SoleDepth(), 0.42164, 1e-9);
  EXPECT_NEAR(MakeNao(2).SoleDepth(), 0.385, 1e-9);
  EXPECT_NEAR(MakeNao(3).SoleDepth(), 0.440736848, 1e-6);
  EXPECT_NEAR(MakeNao(4).SoleDepth(), 0.385, 1e-9);
}

TEST(Nao, JointCountsAndOrder) {
  for (int t = 0; t < 4; ++t) EXPECT_EQ(MakeNao(t).num_joints(), kNumBaseJoints);
  const auto d4 = MakeNao(4);
  ASSERT_EQ(d4.num_joints(), kMaxJoints);
  for (int j = 0; j < d4.num_joints(); ++j) EXPECT_EQ(d4.joints[j].id, j);
  EXPECT_EQ(d4.bodies[d4.joints[kLle7].child].name, "ltoe");
}

TEST(Nao, Type0BodyCentresMatchTheTable) {
  const auto d = MakeNao(0);
  auto pos = [&](const char* n) { return d.bodies[d.FindBody(n)].pos; };
  EXPECT_TRUE(pos("head").isApprox(Vec3(0, 0, 0.155)));
  EXPECT_TRUE(pos("rupperarm").isApprox(Vec3(0.108, 0.02, 0.075)));
  EXPECT_TRUE(pos("lelbow").isApprox(Vec3(-0.098, 0.09, 0.084)));
  EXPECT_TRUE(pos("llowerarm").isApprox(Vec3(-0.098, 0.14, 0.084)));
  EXPECT_TRUE(pos("rthigh").isApprox(Vec3(0.055, 0.0, -0.155)));
  EXPECT_TRUE(pos("rshank").isApprox(Vec3(0.055, 0.005, -0.28)));
  EXPECT_TRUE(pos("lankle").isApprox(Vec3(-0.055, -0.005, -0.335)));
  EXPECT_TRUE(pos("lfoot").isApprox(Vec3(-0.055, 0.025, -0.375)));
  // knee and ankle-roll anchors
  EXPECT_TRUE(d.joints[kRle4].anchor.isApprox(Vec3(0.055, -0.005, -0.235)));
  EXPECT_TRUE(d.joints[kLle6].anchor.isApprox(Vec3(-0.055, -0.005, -0.34)));
}

TEST(Nao, TypeDifferences) {
  EXPECT_NEAR(MakeNao(3).bodies[MakeNao(3).FindBody("rhip1")].pos.x(), 0.072954143, 1e-12);
  const auto d2 = MakeNao(2);
  EXPECT_NEAR(d2.joints[kLle5].max_speed, 8.80667, 1e-12);
  EXPECT_NEAR(d2.joints[kRle6].max_speed, 3.47234, 1e-12);
  EXPECT_NEAR(d2.joints[kLle3].max_speed, kJointMaxSpeed, 1e-12);
  const auto d1 = MakeNao(1);
  EXPECT_NEAR(
      d1.bodies[d1.FindBody("lelbow")].pos.y() - d1.bodies[d1.FindBody("lupperarm")].pos.y(),
      0.10664, 1e-12);
  const auto d4 = MakeNao(4);
  const auto& foot = d4.bodies[d4.FindBody("rfoot")];
  EXPECT_NEAR(foot.size.y(), 0.16 - kToeLength, 1e-12);
  EXPECT_NEAR(foot.mass, 0.177801, 1e-6);
  EXPECT_NEAR(d4.joints[kRle6].anchor.y() - d4.bodies[d4.FindBody("rankle")].pos.y(), -0.0178,
              1e-3);
}

TEST(Nao, RangesMirrorAcrossSides) {
  const auto d = MakeNao(0);
  for (int j = 0; j < d.num_joints(); ++j) {
    const int m = MirrorJoint(j);
    const double s = MirrorSign(j);
    const double lo = s > 0 ? d.joints[m].min_deg : -d.joints[m].max_deg;
    const double hi = s > 0 ? d.joints[m].max_deg : -d.joints[m].min_deg;
    EXPECT_DOUBLE_EQ(d.joints[j].min_deg, lo) << EffectorName(j);
    EXPECT_DOUBLE_EQ(d.joints[j].max_deg, hi) << EffectorName(j);
    EXPECT_EQ(MirrorJoint(m), j);
  }
}

TEST(Joints, NamesRoundTrip) {
  for (int j = 0; j < kMaxJoints; ++j) {
    EXPECT_EQ(JointFromName(EffectorName(j)), j);
    EXPECT_EQ(JointFromName(PerceptorName(j)), j);
  }
  EXPECT_EQ(JointFromName("lle3"), kLle3);
  EXPECT_FALSE(JointFromName("xyz").has_value());
}

TEST(Nao, UnknownTypeIsAnInputError) { EXPECT_THROW(MakeNao(5), InputError); }

}  // namespace
}  // namespace ksobi::robot
