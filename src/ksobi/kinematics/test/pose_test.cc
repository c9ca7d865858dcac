#include "ksobi/kinematics/pose.h"

#include <gtest/gtest.h>

#include "ksobi/common/rng.h"
#include "test_util.h"

namespace ksobi::kinematics {
namespace {

TEST(Pose, AxisRotationIsEigensAngleAxis) {
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 axis = Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    const double angle = rng.Uniform(-4, 4);
    EXPECT_TRUE(AxisRotation(axis, angle).isApprox(Eigen::AngleAxisd(angle, axis).matrix(), 1e-14));
  }
  // right-hand rule: a quarter turn about z takes x to y
  EXPECT_LT((AxisRotation(Vec3::UnitZ(), kPi / 2) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(Pose, RotationAngleIsAccurateNearZeroAndHalfATurn) {
  Rng rng(2);
  const Mat3 r = testing::RandomRotation(rng);
  for (double a : {1e-12, 1e-9, 1e-6, 0.5, 3.0, kPi}) {
    const Mat3 turned = r * AxisRotation(Vec3(0.6, 0, 0.8), a);
    EXPECT_NEAR(RotationAngle(r, turned), a, 1e-15 + 1e-12 * a) << a;
    EXPECT_NEAR(RotationAngle(turned, r), a, 1e-15 + 1e-12 * a) << a;
  }
  EXPECT_EQ(RotationAngle(r, r), 0);
}

TEST(Pose, ComposesAndInverts) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const Pose a{Vec3(rng.Normal(), rng.Normal(), rng.Normal()), testing::RandomRotation(rng)};
    const Pose b{Vec3(rng.Normal(), rng.Normal(), rng.Normal()), testing::RandomRotation(rng)};
    const Vec3 x(rng.Normal(), rng.Normal(), rng.Normal());
    EXPECT_LT(((a * b) * x - a * (b * x)).norm(), 1e-12);
    EXPECT_LT((a.Inverse() * (a * x) - x).norm(), 1e-12);
    const Pose id = a * a.Inverse();
    EXPECT_LT(id.position.norm(), 1e-12);
    EXPECT_TRUE(id.rotation.isIdentity(1e-12));
  }
}

}  // namespace
}  // namespace ksobi::kinematics
