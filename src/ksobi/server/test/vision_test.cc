#include "ksobi/server/vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace ksobi::server {
namespace {

using sim::Camera;

// A whole percept of rcssserver3d 0.7.3 with the ground-truth options on (the first percept
// after a scene, before the init; measured, docs/server.md): mypos, myorien, ballpos come
// after B (and the players) and before the lines.
const char* const kRealGroundTruthPercept =
    "(time (now 2440.18))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))(GYR (n torso) "
    "(rt 0.00 -0.00 0.00))(ACC (n torso) (a 0.00 0.00 0.00))(HJ (n hj1) (ax -0.00))"
    "(HJ (n hj2) (ax -0.00))(See (F1L (pol 18.67 53.81 -4.87)) "
    "(F1R (pol 18.70 -53.89 -5.22)) (B (pol 1.89 -0.07 -58.12)) (mypos -0.00 -1.00 1.64) "
    "(myorien 90.00) (ballpos 0.00 0.00 0.04) (L (pol 1.90 0.03 -60.03) "
    "(pol 11.11 -0.04 -8.59)) (L (pol 17.38 -59.89 -5.46) (pol 18.72 -53.80 -4.94)) "
    "(L (pol 17.38 60.00 -5.23) (pol 18.67 53.67 -5.05)) (L (pol 18.67 -53.94 -4.98) "
    "(pol 18.68 53.61 -4.94)) (L (pol 2.80 -60.26 -35.91) (pol 3.17 -36.80 -31.21)) "
    "(L (pol 3.17 -36.79 -31.18) (pol 3.39 -12.15 -28.99)) (L (pol 3.38 -11.96 -28.98) "
    "(pol 3.38 11.74 -28.78)) (L (pol 3.39 12.12 -29.14) (pol 3.17 36.75 -31.26)) "
    "(L (pol 3.16 36.68 -31.17) (pol 2.79 60.04 -36.13)))(HJ (n raj1) (ax 0.00))(HJ (n raj2) "
    "(ax 0.00))(HJ (n raj3) (ax 0.00))(HJ (n raj4) (ax 0.00))(HJ (n laj1) (ax 0.00))"
    "(HJ (n laj2) (ax -0.00))(HJ (n laj3) (ax -0.00))(HJ (n laj4) (ax 0.00))(HJ (n rlj1) "
    "(ax 0.00))(HJ (n rlj2) (ax 0.00))(HJ (n rlj3) (ax -0.00))(HJ (n rlj4) (ax -0.00))"
    "(HJ (n rlj5) (ax -0.00))(HJ (n rlj6) (ax -0.00))(HJ (n llj1) (ax 0.00))(HJ (n llj2) "
    "(ax 0.00))(HJ (n llj3) (ax -0.00))(HJ (n llj4) (ax -0.00))(HJ (n llj5) (ax -0.00))"
    "(HJ (n llj6) (ax -0.00))";

TEST(GroundTruthTest, EncoderReproducesARealServerPerceptByteForByte) {
  net::SexpParser parser;
  net::PerceptorMessage m;
  ASSERT_TRUE(net::ParsePerceptorMessage(kRealGroundTruthPercept, &parser, &m).ok());
  ASSERT_TRUE(m.has_vision);
  ASSERT_TRUE(m.vision.my_pos && m.vision.my_orien && m.vision.ball_pos);
  EXPECT_DOUBLE_EQ((*m.vision.my_pos)[1], -1.0);
  EXPECT_DOUBLE_EQ(*m.vision.my_orien, 90.0);
  EXPECT_DOUBLE_EQ((*m.vision.ball_pos)[2], 0.04);
  std::string out;
  net::AppendPerceptorMessage(m, &out, 2, net::GroundTruthOrder::kBeforeLines);
  EXPECT_EQ(out, kRealGroundTruthPercept);
  // the encoder's default order puts them last, which is not what the server sends
  std::string after;
  net::AppendPerceptorMessage(m, &after, 2);
  EXPECT_NE(after, kRealGroundTruthPercept);
  EXPECT_LT(after.find("(L (pol"), after.find("(mypos"));
}

TEST(GroundTruthTest, EncoderPutsTheItemsAfterThePlayersAndBeforeTheLines) {
  net::PerceptorMessage m;
  m.joints = {{"hj1", 0}, {"hj2", 0}};
  m.has_vision = true;
  net::VisionPerception& v = m.vision;
  v.landmarks.push_back({"G2R", {15.24, -14.19, 0.97}});
  v.ball = net::Polar{1.89, -0.07, -58.12};
  v.players.push_back({"A", 1, {{"rlowerarm", {0.19, -37.34, -23.51}}}});
  v.lines.push_back({{18.2, -43.24, -1.63}, {18.16, 23.14, -1.86}});
  v.my_pos = net::Vec3d{-0.2, 0.05, 0.5412};
  v.my_orien = 10.004;
  v.ball_pos = net::Vec3d{-0.0, -0.0, 0.042};  // the right team's view of the centre spot
  std::string out;
  net::AppendPerceptorMessage(m, &out, 2, net::GroundTruthOrder::kBeforeLines);
  EXPECT_EQ(out,
            "(HJ (n hj1) (ax 0.00))(HJ (n hj2) (ax 0.00))(See (G2R (pol 15.24 -14.19 0.97)) (B "
            "(pol 1.89 -0.07 -58.12)) (P (team A) (id 1) (rlowerarm (pol 0.19 -37.34 -23.51))) "
            "(mypos -0.20 0.05 0.54) (myorien 10.00) (ballpos -0.00 -0.00 0.04) (L (pol 18.20 "
            "-43.24 -1.63) (pol 18.16 23.14 -1.86)))");
  // without them the See is as before
  v.my_pos.reset();
  v.my_orien.reset();
  v.ball_pos.reset();
  out.clear();
  net::AppendPerceptorMessage(m, &out, 2, net::GroundTruthOrder::kBeforeLines);
  EXPECT_EQ(out.find("mypos"), std::string::npos);
  EXPECT_NE(out.find("(id 1) (rlowerarm (pol 0.19 -37.34 -23.51))) (L (pol"), std::string::npos);
}

// a camera of a robot standing upright at (x, y) facing `heading` (0 = +x), head turned
// by yaw and pitched by pitch (degrees), as the world's head body: x right, y forward
Camera HeadCamera(double x, double y, double heading, double yaw = 0, double pitch = 0) {
  Camera c;
  c.pos = Vec3(x, y, 0.54);
  c.rot = Quat(Eigen::AngleAxisd(DegToRad(heading + yaw - 90), Vec3::UnitZ())) *
          Quat(Eigen::AngleAxisd(DegToRad(pitch), Vec3::UnitX()));
  return c;
}

TEST(GroundTruthTest, SensesTheHeadAndTheBallInTheTeamsView) {
  const Vec3 ball(1, 2, 0.042);
  net::VisionPerception v;
  SenseGroundTruth(HeadCamera(-0.2, 0.05, 10), ball, /*right_team=*/false, &v);
  ASSERT_TRUE(v.my_pos && v.my_orien && v.ball_pos);
  EXPECT_NEAR((*v.my_pos)[0], -0.2, 1e-12);
  EXPECT_NEAR((*v.my_pos)[1], 0.05, 1e-12);
  EXPECT_NEAR((*v.my_pos)[2], 0.54, 1e-12);
  EXPECT_NEAR(*v.my_orien, 10.0, 1e-9);
  EXPECT_NEAR((*v.ball_pos)[0], 1.0, 1e-12);
  EXPECT_NEAR((*v.ball_pos)[1], 2.0, 1e-12);
  EXPECT_NEAR((*v.ball_pos)[2], 0.042, 1e-12);
  // the right team: its robot at world (0.2, -0.05) facing -x is at its own (-0.2, 0.05)
  // facing 0; the ball mirrored; z kept
  SenseGroundTruth(HeadCamera(0.2, -0.05, 180), ball, /*right_team=*/true, &v);
  EXPECT_NEAR((*v.my_pos)[0], -0.2, 1e-12);
  EXPECT_NEAR((*v.my_pos)[1], 0.05, 1e-12);
  EXPECT_NEAR(*v.my_orien, 0.0, 1e-9);
  EXPECT_NEAR((*v.ball_pos)[0], -1.0, 1e-12);
  EXPECT_NEAR((*v.ball_pos)[1], -2.0, 1e-12);
  EXPECT_NEAR((*v.ball_pos)[2], 0.042, 1e-12);
  SenseGroundTruth(HeadCamera(0, 0, -170), ball, /*right_team=*/true, &v);
  EXPECT_NEAR(*v.my_orien, 10.0, 1e-9);
}

TEST(GroundTruthTest, OrientationIsTheHeadsAndIgnoresItsPitch) {
  // as on rcssserver3d: beam 10 deg, hj1 11.46 deg -> myorien 21.45; hj2 does not count
  net::VisionPerception v;
  SenseGroundTruth(HeadCamera(0, 0, 10, 11.46, 30), Vec3::Zero(), false, &v);
  EXPECT_NEAR(*v.my_orien, 21.46, 1e-9);
  // wrapped to (-180, 180]
  SenseGroundTruth(HeadCamera(0, 0, 170, 20), Vec3::Zero(), false, &v);
  EXPECT_NEAR(*v.my_orien, -170.0, 1e-9);
}

}  // namespace
}  // namespace ksobi::server
