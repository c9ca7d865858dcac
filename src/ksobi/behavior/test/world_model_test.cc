// the world model from the perceptors: the pose from exact and from noisy landmarks, the
// gyro between vision cycles, a rolling ball, seen players, garbled vision, and in the
// embedded world with its cameras on

#include "ksobi/behavior/worldmodel/world_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "ksobi/behavior/worldmodel/world_model_eval.h"
#include "ksobi/common/rng.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/vision.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Quat TorsoRot(double heading_rad) {
  // the torso's forward axis (+y) toward `heading`
  return Quat(Eigen::AngleAxisd(heading_rad - kPi / 2, Vec3::UnitZ()));
}

// A robot standing upright at (x, y) facing `heading` with its joints at `joints`: the
// perception a server would send, vision made by sim/vision.h (with the server's noise and
// `calibration` when `rng` is given, exact otherwise).
struct Scene {
  robot::NaoDescription nao = robot::MakeNao(0);
  kinematics::KinematicModel km{nao};
  Vec3 calibration = Vec3::Zero();

  sim::Camera CameraAt(const Vec3& torso, double heading, const robot::JointArray<double>& q) {
    kinematics::BodyPoses poses;
    kinematics::ForwardKinematics(km, q, &poses);
    const kinematics::Pose& h = poses.body[km.FindBody("head")];
    sim::Camera cam;
    const Quat r = TorsoRot(heading);
    cam.pos = torso + r * h.position;
    cam.rot = r * Quat(h.rotation);
    cam.calibration = calibration;
    return cam;
  }

  sim::Perception Percept(double t, const Vec3& torso, double heading, const Vec3& ball, Rng* rng,
                          bool vision = true, robot::JointArray<double> q = {}) {
    sim::Perception p;
    p.time = t;
    p.joint_deg = q;
    p.acc = Vec3(0, 0, 9.81);
    p.torso_pos = torso;
    p.torso_rot = TorsoRot(heading);
    p.ball_pos = ball;
    p.has_vision = vision;
    if (!vision) return p;
    const sim::Camera cam = CameraAt(torso, heading, q);
    auto see = [&](const Vec3& w, Polar* out) {
      if (rng) return sim::SeePoint(cam, w, *rng, out);
      *out = sim::ToPolar(cam.ToCamera(w));
      return sim::Visible(*out);
    };
    Polar pol;
    for (const sim::Landmark& l : sim::Landmarks())
      if (see(l.pos, &pol)) p.vision.landmarks.push_back({std::string(l.name), pol});
    if (see(ball, &pol)) p.vision.ball = pol;
    return p;
  }
};

TEST(WorldModel, ExactLandmarksRecoverTheTruePose) {
  Scene s;
  const struct {
    double x, y, heading_deg;
  } kPoses[] = {{-5, 2, 30}, {8, -3, 170}, {0, 0, 0}, {-12, -7, -45}, {3, 6, 150}, {10, 1, -120}};
  for (const auto& pose : kPoses) {
    const Vec3 torso(pose.x, pose.y, 0.35);
    const double h = DegToRad(pose.heading_deg);
    const sim::Perception p = s.Percept(0, torso, h, Vec3(0, 0, 0.04), nullptr);
    ASSERT_GE(p.vision.landmarks.size(), 2u) << pose.x << " " << pose.y;
    WorldModel wm(s.nao);
    EXPECT_FALSE(wm.self().localized);
    wm.Update(p);
    ASSERT_TRUE(wm.self().localized);
    EXPECT_NEAR(wm.self().pose.x, pose.x, 1e-6);
    EXPECT_NEAR(wm.self().pose.y, pose.y, 1e-6);
    EXPECT_NEAR(WrapRad(wm.self().pose.heading - h), 0, 1e-6);
    EXPECT_NEAR(wm.self().torso_pos.z(), 0.35, 1e-6);
    EXPECT_EQ(wm.SelfAge(), 0);
  }
}

TEST(WorldModel, TheHeadsJointsAreTakenIntoAccount) {
  // the head turned 40 deg left and pitched: the landmarks move in the picture, the pose not
  Scene s;
  robot::JointArray<double> q{};
  q[robot::kHe1] = 40;
  q[robot::kHe2] = -15;
  const Vec3 torso(-4, -2, 0.35);
  const sim::Perception p = s.Percept(0, torso, DegToRad(20), Vec3::Zero(), nullptr, true, q);
  ASSERT_GE(p.vision.landmarks.size(), 2u);
  WorldModel wm(s.nao);
  wm.Update(p);
  ASSERT_TRUE(wm.self().localized);
  EXPECT_NEAR(wm.self().pose.x, -4, 1e-6);
  EXPECT_NEAR(wm.self().pose.y, -2, 1e-6);
  EXPECT_NEAR(wm.self().pose.heading, DegToRad(20), 1e-6);
}

TEST(WorldModel, WithTheServersNoiseTheErrorIsSmall) {
  Scene s;
  Rng rng(11), place(5);
  double sum = 0, worst = 0, sum_h = 0;
  int n = 0;
  for (int i = 0; i < 200 && n < 60; ++i) {
    s.calibration = sim::DrawCalibration(rng);
    const Vec3 torso(place.Uniform(-13, 13), place.Uniform(-8, 8), 0.35);
    const double h = place.Uniform(-kPi, kPi);
    WorldModel wm(s.nao);
    int fixes = 0;
    for (int k = 0; k < 10; ++k) {  // 10 vision cycles standing still
      const sim::Perception p = s.Percept(0.06 * k, torso, h, Vec3::Zero(), &rng);
      if (p.vision.landmarks.size() >= 2) ++fixes;
      wm.Update(p);
    }
    if (fixes < 10) continue;
    ++n;
    const double e = std::hypot(wm.self().pose.x - torso.x(), wm.self().pose.y - torso.y());
    sum += e;
    worst = std::max(worst, e);
    sum_h += std::abs(RadToDeg(WrapRad(wm.self().pose.heading - h)));
  }
  ASSERT_GE(n, 20);
  EXPECT_LT(sum / n, 0.03);
  EXPECT_LT(worst, 0.15);
  EXPECT_LT(sum_h / n, 0.5);
  EXPECT_GT(sum / n, 0);  // the noise is there
}

TEST(WorldModel, TheGyroCarriesTheHeadingBetweenFixes) {
  Scene s;
  WorldModel wm(s.nao);
  const Vec3 torso(-6, 0, 0.35);
  wm.Update(s.Percept(0, torso, 0, Vec3::Zero(), nullptr));
  ASSERT_TRUE(wm.self().localized);
  // turning at 45 deg/s for 1 s with no vision: the heading follows the gyro
  double h = 0;
  for (int k = 1; k <= 50; ++k) {
    h += DegToRad(45) * 0.02;
    sim::Perception p = s.Percept(0.02 * k, torso, h, Vec3::Zero(), nullptr, false);
    p.gyro = Vec3(0, 0, 45);
    wm.Update(p);
  }
  EXPECT_NEAR(RadToDeg(wm.self().pose.heading), 45, 0.01);
  EXPECT_NEAR(wm.SelfAge(), 1.0, 1e-9);
  EXPECT_GT(wm.self().sigma_m, 0.1);  // no fix for a second
}

TEST(WorldModel, TheBallEstimateFollowsARollingBall) {
  Scene s;
  Rng rng(3);
  WorldModel wm(s.nao);
  const Vec3 torso(-3, 0, 0.35);
  Vec2 ball(0, 1), vel(0.6, -0.4);
  const double tau = 0.677;
  for (int k = 0; k <= 150; ++k) {  // 3 s
    const double t = 0.02 * k;
    wm.Update(s.Percept(t, torso, 0, Vec3(ball.x(), ball.y(), 0.04), &rng, k % 3 == 0));
    if (k == 30) {
      // 0.6 s in: already on it
      EXPECT_LT((wm.ball().pos - ball).norm(), 0.1);
    }
    ball += vel * 0.02;
    vel *= std::exp(-0.02 / tau);
  }
  ball -= vel * 0.02 / std::exp(-0.02 / tau);  // where it was at the last update
  ASSERT_TRUE(wm.ball().known);
  EXPECT_LT((wm.ball().pos - ball).norm(), 0.05);
  EXPECT_LT((wm.ball().vel - vel / std::exp(-0.02 / tau)).norm(), 0.15);
  EXPECT_LE(wm.BallAge(), 0.06);
  // a ball out of view: its estimate rolls on and grows less sure
  const double sigma = wm.ball().sigma_m;
  const Vec2 before = wm.ball().pos;
  for (int k = 151; k <= 200; ++k)
    wm.Update(s.Percept(0.02 * k, torso, kPi, Vec3(ball.x(), ball.y(), 0.04), &rng, k % 3 == 0));
  EXPECT_GT(wm.ball().sigma_m, sigma);
  EXPECT_GT(wm.BallAge(), 0.9);
  EXPECT_GT((wm.ball().pos - before).norm(), 0.0);
}

TEST(WorldModel, SeenPlayersAreKeptByTeamAndNumberButNotItself) {
  Scene s;
  WorldModel wm(s.nao, {.team = "left", .unum = 3});
  const Vec3 torso(-6, 0, 0.35);
  sim::Perception p = s.Percept(0, torso, 0, Vec3::Zero(), nullptr);
  const sim::Camera cam = s.CameraAt(torso, 0, {});
  auto part = [&](const char* name, const Vec3& w) {
    return SeenBodyPart{name, sim::ToPolar(cam.ToCamera(w))};
  };
  p.vision.players.push_back(
      {"right", 3, {part("head", Vec3(-2, 1, 0.5)), part("lfoot", Vec3(-2, 1.05, 0.02))}});
  p.vision.players.push_back({"left", 7, {part("head", Vec3(-4, -1, 0.5))}});
  p.vision.players.push_back({"left", 3, {part("rfoot", Vec3(-5.9, -0.05, 0.02))}});  // itself
  wm.Update(p);
  ASSERT_EQ(wm.players().size(), 2u);
  EXPECT_EQ(wm.players()[0].team, "right");
  EXPECT_FALSE(wm.players()[0].teammate);
  EXPECT_NEAR((wm.players()[0].pos - Vec2(-2, 1.025)).norm(), 0, 1e-6);
  EXPECT_TRUE(wm.players()[1].teammate);
  EXPECT_EQ(wm.players()[1].unum, 7);
  EXPECT_NEAR((wm.players()[1].pos - Vec2(-4, -1)).norm(), 0, 1e-6);
}

TEST(WorldModel, GarbledOrEmptyVisionKeepsTheEstimateAndRaisesItsUncertainty) {
  Scene s;
  WorldModel wm(s.nao);
  const Vec3 torso(5, -2, 0.35);
  const Vec3 ball(7, -2, 0.04);
  wm.Update(s.Percept(0, torso, 0, ball, nullptr));
  ASSERT_TRUE(wm.self().localized);
  ASSERT_TRUE(wm.ball().known);
  const Pose2 pose = wm.self().pose;
  const Vec2 ball_est = wm.ball().pos;
  double sigma = wm.self().sigma_m;
  const int missed = wm.fixes_missed();
  for (int k = 1; k <= 30; ++k) {
    sim::Perception p = s.Percept(0.02 * k, torso, 0, ball, nullptr, k % 3 == 0);
    if (k % 6 == 0) {
      p.vision.landmarks.clear();  // nothing in view
    } else {
      for (SeenObject& o : p.vision.landmarks) o.pol.distance = kNaN;
      p.vision.landmarks.push_back({"XYZ", Polar{3, 0, 0}});  // not a landmark
      p.vision.landmarks.push_back({"F1R", Polar{-1, 0, 0}});
      p.vision.landmarks.push_back({"G1R", Polar{2, std::numeric_limits<double>::infinity(), 0}});
    }
    if (p.vision.ball) p.vision.ball->azimuth_deg = kNaN;
    wm.Update(p);
    EXPECT_GE(wm.self().sigma_m, sigma);
    sigma = wm.self().sigma_m;
  }
  EXPECT_GT(wm.fixes_missed(), missed);
  EXPECT_NEAR(wm.self().pose.x, pose.x, 1e-9);
  EXPECT_NEAR(wm.self().pose.y, pose.y, 1e-9);
  EXPECT_NEAR(wm.self().pose.heading, pose.heading, 1e-9);
  EXPECT_TRUE(std::isfinite(wm.self().pose.x));
  EXPECT_NEAR((wm.ball().pos - ball_est).norm(), 0, 1e-9);
  EXPECT_NEAR(wm.SelfAge(), 0.6, 1e-9);
  EXPECT_NEAR(wm.BallAge(), 0.6, 1e-9);
  // vision back: a fix again, the uncertainty down
  wm.Update(s.Percept(0.62, torso, 0, ball, nullptr));
  EXPECT_LT(wm.self().sigma_m, sigma);
  EXPECT_EQ(wm.SelfAge(), 0);
}

TEST(WorldModel, AKnownPoseIsKeptUntilVisionCorrectsIt) {
  // a beam: the pose set without vision, then a fix pulls a wrong one to the truth
  Scene s;
  WorldModel wm(s.nao);
  wm.Update(s.Percept(0, Vec3(-6, 0, 0.35), 0, Vec3::Zero(), nullptr, false));
  EXPECT_FALSE(wm.self().localized);
  wm.SetPose({-6.2, 0.1, DegToRad(3)}, 0.3);
  ASSERT_TRUE(wm.self().localized);
  wm.Update(s.Percept(0.02, Vec3(-6, 0, 0.35), 0, Vec3::Zero(), nullptr, false));
  EXPECT_NEAR(wm.self().pose.x, -6.2, 1e-9);
  EXPECT_NEAR(wm.self().pose.heading, DegToRad(3), 1e-9);
  for (int k = 2; k <= 20; ++k)
    wm.Update(s.Percept(0.02 * k, Vec3(-6, 0, 0.35), 0, Vec3::Zero(), nullptr, k % 3 == 0));
  EXPECT_NEAR(wm.self().pose.x, -6, 0.01);
  EXPECT_NEAR(wm.self().pose.y, 0, 0.01);
  EXPECT_NEAR(RadToDeg(wm.self().pose.heading), 0, 0.1);
}

TEST(WorldModel, NoHeadingFromASingleLandmarkBeforeAFix) {
  Scene s;
  WorldModel wm(s.nao);
  sim::Perception p = s.Percept(0, Vec3(-6, 0, 0.35), 0, Vec3::Zero(), nullptr);
  ASSERT_GE(p.vision.landmarks.size(), 2u);
  p.vision.landmarks.resize(1);
  wm.Update(p);
  EXPECT_FALSE(wm.self().localized);
  EXPECT_EQ(wm.fixes_missed(), 1);
}

TEST(WorldModel, IsDeterministic) {
  Scene s;
  Rng r1(9), r2(9);
  WorldModel a(s.nao), b(s.nao);
  for (int k = 0; k < 30; ++k) {
    const Vec3 torso(-5 + 0.01 * k, 1, 0.35);
    a.Update(s.Percept(0.02 * k, torso, 0.3, Vec3(-3, 1, 0.04), &r1, k % 3 == 0));
    b.Update(s.Percept(0.02 * k, torso, 0.3, Vec3(-3, 1, 0.04), &r2, k % 3 == 0));
  }
  EXPECT_EQ(a.self().pose.x, b.self().pose.x);
  EXPECT_EQ(a.self().pose.heading, b.self().pose.heading);
  EXPECT_EQ(a.ball().pos, b.ball().pos);
}

TEST(WorldModel, LocalizesAStandingRobotInTheEmbeddedWorld) {
  sim::SceneConfig scene = WorldModelEvalScene(1);
  const sim::WorldFactory make = sim::MakeWorldFactory(scene, {}, 4);
  const std::unique_ptr<sim::Simulator> w = make();
  w->PlaceRobot(0, -6, 1, 15);
  w->PlaceRobot(1, -3, 2, 180);
  WorldModel wm(w->description(0));
  int visions = 0;
  for (int k = 0; k < 30; ++k) {
    w->Step();
    const sim::Perception& p = w->perception(0);
    visions += p.has_vision;
    wm.Update(p);
  }
  EXPECT_EQ(visions, 10);
  ASSERT_TRUE(wm.self().localized);
  const sim::Perception& p = w->perception(0);
  EXPECT_LT(std::hypot(wm.self().pose.x - p.torso_pos.x(), wm.self().pose.y - p.torso_pos.y()),
            0.05);
  EXPECT_LT(
      std::abs(RadToDeg(WrapRad(wm.self().pose.heading - DegToRad(sim::Heading(p.torso_rot))))),
      1.0);
  EXPECT_LT((wm.ball().pos - p.ball_pos.head<2>()).norm(), 0.1);
  // the robot ahead (right team, number 1) is seen where it stands
  ASSERT_EQ(wm.players().size(), 1u);
  EXPECT_EQ(wm.players()[0].team, "right");
  EXPECT_LT((wm.players()[0].pos - w->perception(1).torso_pos.head<2>()).norm(), 0.2);
}

}  // namespace
}  // namespace ksobi::behavior
