#include "ksobi/sim/vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace ksobi::sim {
namespace {

TEST(VisionTest, PolarOfPointsAheadLeftAndAbove) {
  // camera frame: x right, y forward, z up
  Polar p = ToPolar(Vec3(0, 2, 0));
  EXPECT_NEAR(p.distance, 2.0, 1e-12);
  EXPECT_NEAR(p.azimuth_deg, 0.0, 1e-12);
  EXPECT_NEAR(p.elevation_deg, 0.0, 1e-12);
  p = ToPolar(Vec3(-1, 1, 0));  // ahead to the left: positive azimuth
  EXPECT_NEAR(p.azimuth_deg, 45.0, 1e-9);
  p = ToPolar(Vec3(0, 1, -1));  // ahead and below
  EXPECT_NEAR(p.elevation_deg, -45.0, 1e-9);
  EXPECT_NEAR(p.distance, std::sqrt(2.0), 1e-12);
}

TEST(VisionTest, ViewConeAndMinimumDistance) {
  EXPECT_TRUE(Visible(ToPolar(Vec3(0, 5, 0))));
  EXPECT_FALSE(Visible(ToPolar(Vec3(0, -5, 0))));    // behind
  EXPECT_FALSE(Visible(ToPolar(Vec3(-5, 1, 0))));    // 79 deg to the left
  EXPECT_TRUE(Visible(ToPolar(Vec3(-1, 1, 0))));     // 45 deg
  EXPECT_FALSE(Visible(ToPolar(Vec3(0, 0.05, 0))));  // closer than 0.1 m
  EXPECT_FALSE(Visible(ToPolar(Vec3(0, 1, 3))));     // 71 deg up
}

TEST(VisionTest, ClipsSegmentsToTheFrustum) {
  // a line from far left to far right, 2 m ahead: cut at x = +/- 2 tan 60
  Vec3 a(-10, 2, 0), b(10, 2, 0);
  ASSERT_TRUE(ClipToView(&a, &b));
  const double edge = 2 * std::tan(DegToRad(60));
  EXPECT_NEAR(a.x(), -edge, 1e-9);
  EXPECT_NEAR(b.x(), edge, 1e-9);
  EXPECT_NEAR(std::abs(ToPolar(a).azimuth_deg), 60.0, 1e-6);
  // entirely behind
  Vec3 c(-1, -2, 0), d(1, -2, 0);
  EXPECT_FALSE(ClipToView(&c, &d));
  // entirely inside: unchanged
  Vec3 e(0, 2, 0), f(0.5, 3, 0);
  ASSERT_TRUE(ClipToView(&e, &f));
  EXPECT_EQ(e, Vec3(0, 2, 0));
  EXPECT_EQ(f, Vec3(0.5, 3, 0));
}

TEST(VisionTest, FieldHasItsLandmarksAndLines) {
  EXPECT_EQ(Landmarks()[0].name, "F1L");
  EXPECT_EQ(Landmarks()[7].pos, Vec3(15, -1.05, 0.8));
  int circle = 0;
  for (const FieldLine& l : FieldLines()) {
    EXPECT_EQ(l.a.z(), 0);
    if (std::abs(l.a.norm() - 2.0) < 1e-9 && std::abs(l.b.norm() - 2.0) < 1e-9) ++circle;
  }
  EXPECT_EQ(circle, 10);
}

TEST(VisionTest, NoiseIsSmallAndSeeded) {
  Rng r1(7), r2(7);
  Polar a = ToPolar(Vec3(0, 10, 0)), b = a;
  AddNoise(&a, r1);
  AddNoise(&b, r2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.azimuth_deg, 0.0);
  EXPECT_NEAR(a.distance, 10.0, 0.1);
  EXPECT_NEAR(a.azimuth_deg, 0.0, 1.0);
  const Vec3 c = DrawCalibration(r1);
  EXPECT_LE(c.cwiseAbs().maxCoeff(), kCalibrationError);
}

TEST(VisionTest, FromPolarInvertsToPolar) {
  for (const Vec3& c : {Vec3(0, 2, 0), Vec3(-1, 1, 0.5), Vec3(3, 4, -1), Vec3(0.2, -5, 2)}) {
    const Vec3 back = FromPolar(ToPolar(c));
    EXPECT_NEAR((back - c).norm(), 0.0, 1e-12) << c.transpose();
  }
}

TEST(VisionTest, SeesLandmarksAheadAndNotBehind) {
  // at the centre facing +x (head frame y forward = world +x): the right goal's posts and
  // flags ahead, the left side's behind
  Camera cam;
  cam.pos = Vec3(0, 0, 0.5);
  cam.rot = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitZ()));
  Rng rng(3);
  Polar p;
  EXPECT_TRUE(SeePoint(cam, FindLandmark("G1R")->pos, rng, &p));
  EXPECT_NEAR(p.distance, (FindLandmark("G1R")->pos - cam.pos).norm(), 0.05);
  EXPECT_FALSE(SeePoint(cam, FindLandmark("G1L")->pos, rng, &p));
  EXPECT_EQ(FindLandmark("X1"), nullptr);
  std::vector<SeenLine> lines;
  SeeLines(cam, rng, &lines);
  EXPECT_FALSE(lines.empty());
}

}  // namespace
}  // namespace ksobi::sim
