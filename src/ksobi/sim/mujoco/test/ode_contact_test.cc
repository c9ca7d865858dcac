#include "ksobi/sim/mujoco/ode_contact.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace ksobi::sim {
namespace {

constexpr double kR = 0.042, kM = 0.026, kH = 0.02;
const double kI = 0.4 * kM * kR * kR;  // a solid ball

TEST(OdeContact, SphereAgainstABoxFaceEdgeAndInside) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 half(0.04, 0.08, 0.01), box(1, 2, 0.3);
  // 3 cm above the top face: 1.2 cm deep, normal up, the point on the face
  SphereHit h = CollideSphereBox(box + Vec3(0, 0, 0.04), kR, box, rot, half);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, 0.012, 1e-12);
  EXPECT_NEAR((h.normal - Vec3::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR(h.pos.z(), 0.31, 1e-12);
  // clear of the box
  EXPECT_FALSE(CollideSphereBox(box + Vec3(0, 0, 0.06), kR, box, rot, half).hit);
  // beyond an edge: the normal points from the edge to the centre
  const Vec3 edge = box + rot * Vec3(0.04, 0, 0.01);
  const Vec3 dir = (rot * Vec3(1, 0, 1)).normalized();
  h = CollideSphereBox(edge + 0.03 * dir, kR, box, rot, half);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, 0.012, 1e-12);
  EXPECT_NEAR((h.normal - dir).norm(), 0, 1e-12);
  // the centre inside, nearer the top face: out through it, deeper than the radius
  h = CollideSphereBox(box + Vec3(0, 0, 0.006), kR, box, rot, half);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, kR + 0.004, 1e-12);
  EXPECT_NEAR((h.normal - Vec3::UnitZ()).norm(), 0, 1e-12);
}

TEST(OdeContact, SphereAgainstASphereAndACapsule) {
  SphereHit h = CollideSphereSphere(Vec3(0.1, 0, 0), kR, Vec3::Zero(), 0.065);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, 0.007, 1e-12);
  EXPECT_NEAR((h.normal - Vec3::UnitX()).norm(), 0, 1e-12);
  EXPECT_FALSE(CollideSphereSphere(Vec3(0.2, 0, 0), kR, Vec3::Zero(), 0.065).hit);
  // a capsule along world x (its local z turned): beyond its end cap
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();
  h = CollideSphereCapsule(Vec3(0.13, 0, 0), kR, Vec3::Zero(), rot, 0.02, 0.08);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, 0.012, 1e-12);
  EXPECT_NEAR(h.normal.x(), 1, 1e-12);
  // beside its segment
  h = CollideSphereCapsule(Vec3(0.05, 0, 0.05), kR, Vec3::Zero(), rot, 0.02, 0.08);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.depth, 0.012, 1e-12);
  EXPECT_NEAR(h.normal.z(), 1, 1e-12);
}

TEST(OdeContact, AFastHeadOnStrikeBouncesTheBallOffAtEightTenths) {
  // a foot at 3 m/s into a resting ball, through its centre: the ball leaves at 3 x 1.8 less
  // what the normal row's CFM lets slip (3 %), without spin
  const OdeSurface s;
  const Vec3 n = -Vec3::UnitX();  // from the foot (at +x) to the ball
  const Vec3 r = -n * kR;         // the contact point from the ball's centre
  const Eigen::Matrix3d A = SphereInverseMassAt(r, kM, kI);
  const Vec3 v_rel = Vec3(3, 0, 0);  // the ball point relative to the foot: the foot comes at -x
  const Vec3 J = OdeContactImpulse(s, kH, n, 0.002, v_rel, A);
  const Vec3 dv = J / kM;
  const double expected = 0.8 * 3 + 3;  // separating at 0.8 x the approach, in the foot's frame
  const double soft = (1 / kM) / (1 / kM + s.cfm / kH);
  EXPECT_NEAR(-dv.x(), expected * soft, 1e-9);
  EXPECT_NEAR(dv.y(), 0, 1e-12);
  EXPECT_NEAR(dv.z(), 0, 1e-12);
}

TEST(OdeContact, ASlowContactPushesOutTheDepthAndFrictionGripsTheBall) {
  const OdeSurface s;
  const Vec3 n = Vec3::UnitZ();  // the ball on top of a foot
  const Vec3 r = -n * kR;
  const Eigen::Matrix3d A = SphereInverseMassAt(r, kM, kI);
  // slow (under the bounce velocity): the separating velocity goes to ERP x depth / h
  Vec3 J = OdeContactImpulse(s, kH, n, 0.005, Vec3(0, 0, -0.1), A);
  Vec3 after = Vec3(0, 0, -0.1) + A * J;
  const double k = (1 / kM) / (1 / kM + s.cfm / kH);
  EXPECT_NEAR(after.z(), -0.1 + k * (s.erp / kH * 0.004 + 0.1), 1e-9);
  // a foot sliding under the ball drags its contact point along (infinite friction, softened
  // by the slip): the tangential relative velocity shrinks, it does not vanish
  J = OdeContactImpulse(s, kH, n, 0.002, Vec3(1, 0, 0), A);
  after = Vec3(1, 0, 0) + A * J;
  EXPECT_GT(after.x(), 0);
  EXPECT_LT(after.x(), 0.2);
  // separating and clear of the surface layer: no push, the friction rows still hold
  J = OdeContactImpulse(s, kH, n, 0.0005, Vec3(0, 0, 0.5), A);
  EXPECT_NEAR(J.z(), 0, 1e-12);
}

}  // namespace
}  // namespace ksobi::sim
