#include "ksobi/sim/mujoco/mujoco_world.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mjcf_builder.h"
#include "world_test_util.h"

namespace ksobi::sim {
namespace {

using robot::JointArray;

std::shared_ptr<const WorldModel> OneRobot(int type = 0) {
  return WorldModel::Create(MakeScene(1, type));
}

// The drag's and the ball contacts' joint forces: the same as MuJoCo's own mj_applyFT (which
// the world used through xfrc_applied, at O(nv) a body) for bodies of every robot and the ball.
TEST(AddWrench, AddsWhatMjApplyFTAdds) {
  const auto model = WorldModel::Create(MakeScene(3));
  MujocoWorld w(model, 1);
  for (int r = 0; r < w.num_robots(); ++r) {
    w.PlaceRobot(r, -2.0 + 1.5 * r, 0.5 * r, 30.0 * r);
    JointArray<double> q = model->description(r).StandingPose();
    q[3] += 10 * r;  // not a symmetric pose
    w.SetJointAngles(r, q);
  }
  for (int i = 0; i < 5; ++i) w.Step();
  const mjModel* m = model->mj();
  mjData* d = w.raw_data();
  mj_forward(m, d);
  Rng rng(7);
  std::vector<mjtNum> ours(m->nv), theirs(m->nv);
  for (int b = 1; b < m->nbody; ++b) {
    mjtNum f[3], t[3], p[3];
    for (int k = 0; k < 3; ++k) {
      f[k] = rng.Uniform(-5, 5);
      t[k] = rng.Uniform(-1, 1);
      p[k] = d->xipos[3 * b + k] + rng.Uniform(-0.05, 0.05);
    }
    std::fill(ours.begin(), ours.end(), 1.0);  // it adds
    std::fill(theirs.begin(), theirs.end(), 1.0);
    AddWrench(m, d, b, f, t, p, ours.data());
    mj_applyFT(m, d, f, t, p, b, theirs.data());
    for (int i = 0; i < m->nv; ++i)
      ASSERT_NEAR(ours[i], theirs[i], 1e-12) << "body " << b << " dof " << i;
  }
}

// The referee's player rules act on the embedded world's robots: a kick-off clears a defender
// out of the centre circle, and a robot lying too long goes to its touch line.
TEST(MujocoWorld, TheRefereeMovesPlayers) {
  const auto model = WorldModel::Create(MakeScene(2));  // robot 0 Left, robot 1 Right
  MujocoWorld w(model, 1);
  w.SetJointAngles(0, model->description(0).StandingPose());
  w.SetJointAngles(1, model->description(1).StandingPose());
  w.PlaceRobot(0, -3, 0, 0);
  w.PlaceRobot(1, 1.0, 0.5, 180);
  w.SetPlayMode(PlayMode::kPlayOn);
  w.KickOff(Team::kLeft);
  w.Step();
  EXPECT_NEAR(w.perception(1).torso_pos.x(), 2.5, 1e-6);
  EXPECT_NEAR(w.perception(1).torso_pos.y(), 0.5, 1e-6);
  EXPECT_NEAR(w.perception(0).torso_pos.x(), -3, 0.05);  // the kicking team at home stays
  // robot 0 lying on its back in play: moved after ground_max_s
  RefereeConfig rc = w.referee().config();
  rc.ground_max_s = rc.goalie_ground_max_s = 1.0;  // robot 0 is Left's number 1, the goalie
  w.mutable_referee().set_config(rc);
  w.SetPlayMode(PlayMode::kPlayOn);
  mjData* d = w.raw_data();
  mjtNum* q = d->qpos + model->index(0).root_qpos;
  q[2] = 0.1;
  q[3] = std::cos(kPi / 4);  // the torso turned 90 degrees about its x axis
  q[4] = std::sin(kPi / 4);
  q[5] = q[6] = 0;
  bool moved = false;
  for (int i = 0; i < 75 && !moved; ++i) {
    w.Step();
    moved = w.perception(0).torso_pos.y() > 9;
  }
  EXPECT_TRUE(moved) << "torso at " << w.perception(0).torso_pos.transpose();
  EXPECT_NEAR(w.perception(0).torso_pos.x(), -kHalfLength / 2, 0.1);
}

// the self-collision rule: the left leg rolled into the right freezes both legs' joints for
// 1 s (their motors held), an arm moves; with the rule off the leg moves at once
TEST(MujocoWorld, ASelfCollisionFreezesTheLegs) {
  const auto model = WorldModel::Create(MakeScene(1));
  for (const bool rule : {true, false}) {
    MujocoWorld w(model, 1);
    RefereeConfig rc = w.referee().config();
    rc.self_collision_fouls = rule;
    w.mutable_referee().set_config(rc);
    robot::JointArray<double> q = model->description(0).StandingPose();
    q[robot::kLle2] = -25;  // the left hip rolled inward as far as it goes: the shanks and
                            // the feet overlap (rolled outward, +25, nothing does)
    w.SetJointAngles(0, q);
    w.SetPlayMode(PlayMode::kPlayOn);
    w.Step();
    const bool foul =
        std::count(w.events().begin(), w.events().end(), RefereeEvent::kSelfCollisionFoul) == 1;
    EXPECT_EQ(foul, rule);
    const double l0 = w.perception(0).joint_deg[robot::kLle3];
    const double r0 = w.perception(0).joint_deg[robot::kRae1];
    for (int i = 0; i < 20; ++i) {  // 0.4 s: the hip, and an arm up
      w.SetJointVelocity(0, robot::kLle3, 1.0);
      w.SetJointVelocity(0, robot::kRae1, 1.0);
      w.Step();
    }
    const double dl = w.perception(0).joint_deg[robot::kLle3] - l0;
    const double dr = w.perception(0).joint_deg[robot::kRae1] - r0;
    EXPECT_GT(dr, 15.0) << rule;
    if (rule)
      EXPECT_LT(std::abs(dl), 2.0);
    else
      EXPECT_GT(dl, 15.0);
  }
}

TEST(MujocoWorld, ARobotMovedIntoAnOpponentIsTakenOffForCharging) {
  SceneConfig scene = MakeScene(1);
  scene.robots = {{0, Team::kLeft, 4}, {0, Team::kRight, 3}};
  const auto model = WorldModel::Create(scene);
  for (const bool rule : {true, false}) {
    MujocoWorld w(model, 1);
    RefereeConfig rc = w.referee().config();
    rc.charging = rule;
    w.mutable_referee().set_config(rc);
    w.SetPlayMode(PlayMode::kPlayOn);
    w.PlaceBall(Vec3(-5, 5, kBallRadius));
    w.PlaceRobot(1, 0.6, 0, 180);
    double x = -0.6;
    const char* why = nullptr;
    // robot 0 carried toward robot 1 at 0.6 m/s (by placements of 12 mm a cycle: no jump)
    for (int c = 0; c < 100 && !why; ++c) {
      w.PlaceRobot(0, x, 0, 0);
      x += 0.012;
      w.Step();
      for (const Reposition& mv : w.repositions())
        if (mv.robot == 0) why = mv.why;
    }
    if (rule) {
      ASSERT_NE(why, nullptr);
      EXPECT_STREQ(why, "charging");
      EXPECT_NEAR(w.perception(0).torso_pos.y(), -10.5, 0.7);  // the touch line, off the ball
    } else {
      EXPECT_EQ(why, nullptr);
    }
  }
}

TEST(WorldModel, GeneratedModelHasTheSpecifiedMassAndJoints) {
  for (int t = 0; t < robot::kNumTypes; ++t) {
    const auto model = OneRobot(t);
    const mjModel* m = model->mj();
    const RobotIndex& ix = model->index(0);
    double mass = 0;
    for (int b = ix.first_body; b < ix.first_body + ix.num_bodies; ++b) mass += m->body_mass[b];
    EXPECT_NEAR(mass, 4.6071, 1e-9) << "type " << t;
    EXPECT_EQ(m->nu, t == 4 ? 24 : 22);
    // the joint ranges are the description's
    for (int j = 0; j < model->description(0).num_joints(); ++j) {
      const int jid = mj_name2id(m, mjOBJ_JOINT,
                                 (RobotPrefix(0) + std::string(robot::EffectorName(j))).c_str());
      ASSERT_GE(jid, 0);
      EXPECT_NEAR(m->jnt_range[2 * jid], DegToRad(model->description(0).joints[j].min_deg), 1e-9);
    }
  }
}

TEST(WorldModel, InvalidSceneIsAnInputError) {
  SceneConfig s = MakeScene(1);
  s.physics.timestep = 0.003;
  EXPECT_THROW(WorldModel::Create(s), InputError);
  EXPECT_THROW(WorldModel::Create(MakeScene(23)), InputError);
  SceneConfig c = MakeScene(1);
  c.physics.cone = "square";
  EXPECT_THROW(WorldModel::Create(c), InputError);
  c.physics.cone = "pyramidal";
  EXPECT_NO_THROW(WorldModel::Create(c));
}

class StandTest : public ::testing::TestWithParam<int> {};

TEST_P(StandTest, DefaultPoseStaysUprightFor10Seconds) {
  const auto model = OneRobot(GetParam());
  MujocoWorld w(model, 1);
  const auto pose = model->description(0).StandingPose();
  testing::StandAndSettle(w, 0, -2, 1, 0, pose, 0.3);
  const double z0 = w.perception(0).torso_pos.z();
  double max_dev = 0, max_tilt = 0;
  for (int i = 0; i < 500; ++i) {
    testing::HoldPose(w, 0, pose);
    w.Step();
    max_dev = std::max(max_dev, std::abs(w.perception(0).torso_pos.z() - z0));
    max_tilt = std::max(max_tilt, TiltDeg(w.perception(0).torso_rot));
  }
  EXPECT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_LT(max_dev, 0.01);
  EXPECT_LT(max_tilt, 5.0);
  EXPECT_NEAR(z0, model->description(0).SoleDepth(), 0.006);
}
INSTANTIATE_TEST_SUITE_P(AllTypes, StandTest, ::testing::Values(0, 1, 2, 3, 4));

TEST(World, StandingHeightFootForcesAndAccelerometerMatchTheRealServer) {
  const auto model = OneRobot(0);
  MujocoWorld w(model, 1);
  testing::StandAndSettle(w, 0, -2, 1, 0, model->description(0).StandingPose(), 2.0);
  const Perception& p = w.perception(0);
  EXPECT_GE(p.torso_pos.z(), 0.381);
  EXPECT_LE(p.torso_pos.z(), 0.3855);
  for (int f : {kLeftFoot, kRightFoot}) {
    EXPECT_TRUE(p.frp[f].contact);
    EXPECT_NEAR(p.frp[f].force.z(), 22.6, 2.0);
    // contact point near the sole, in the foot frame
    EXPECT_NEAR(p.frp[f].point.z(), -0.01, 0.005);
  }
  EXPECT_FALSE(p.frp[kLeftToe].contact);
  EXPECT_NEAR(p.frp[kLeftFoot].force.z() + p.frp[kRightFoot].force.z(), 4.6071 * kGravity, 1.0);
  EXPECT_NEAR(p.acc.z(), 9.81, 0.05);
  EXPECT_NEAR(p.acc.x(), 0.0, 0.05);
  EXPECT_NEAR(p.gyro.norm(), 0.0, 0.5);
  EXPECT_NEAR(Heading(p.torso_rot), 0.0, 1.0);
}

// GYR times the cycle is the torso's turn over the cycle and ACC the change of its mean velocity,
// as rcssserver3d's single ODE step reports them (physics imu_cycle_mean, the default)
void ImuOverAFall(double cycle_mean, double* worst_gyro_dps, double* worst_acc) {
  SceneConfig scene = MakeScene(1, 0);
  scene.physics.imu_cycle_mean = cycle_mean;
  const auto model = WorldModel::Create(scene);
  MujocoWorld w(model, 1);
  testing::StandAndSettle(w, 0, -2, 1, 0, model->description(0).StandingPose(), 1.0);
  *worst_gyro_dps = *worst_acc = 0;
  Perception prev = w.perception(0);
  Vec3 prev_v = Vec3::Zero();
  for (int c = 0; c < 60; ++c) {
    // hips forward and knees straight: the robot tips over and lands
    w.SetJointVelocity(0, robot::kLle3, 4);
    w.SetJointVelocity(0, robot::kRle3, 4);
    w.Step();
    const Perception& p = w.perception(0);
    const Eigen::AngleAxisd turn(prev.torso_rot.conjugate() * p.torso_rot);
    const Vec3 omega = turn.axis() * RadToDeg(turn.angle()) / kCycle;
    const Vec3 v = (p.torso_pos - prev.torso_pos) / kCycle;
    const Vec3 acc = p.torso_rot.conjugate() * ((v - prev_v) / kCycle + Vec3(0, 0, kGravity));
    if (c > 0) {
      *worst_gyro_dps = std::max(*worst_gyro_dps, (p.gyro - omega).norm());
      *worst_acc = std::max(*worst_acc, (p.acc - acc).norm());
    }
    prev = p;
    prev_v = v;
  }
}

TEST(World, TheImuReportsTheCyclesMotionAsOdesStep) {
  double gyro = 0, acc = 0;
  ImuOverAFall(1, &gyro, &acc);
  EXPECT_LT(gyro, 1e-6);
  EXPECT_LT(acc, 1e-6);
  // the last sub-step's rates miss what happened in the cycle
  ImuOverAFall(0, &gyro, &acc);
  EXPECT_GT(gyro, 1.0);
  EXPECT_GT(acc, 0.5);
}

TEST(World, ClampedJointSpeedAndRangeLimit) {
  const auto model = OneRobot(0);
  MujocoWorld w(model, 1);
  testing::StandAndSettle(w, 0, 0, 5, 0, model->description(0).StandingPose(), 0.2);
  w.SetJointVelocity(0, robot::kHe1, 100.0);
  std::vector<double> a;
  for (int i = 0; i < 40; ++i) {
    w.Step();
    a.push_back(w.perception(0).joint_deg[robot::kHe1]);
  }
  // 6.1395 rad/s = 7.035 deg per cycle once the motor has accelerated
  const double per_cycle = RadToDeg(robot::kJointMaxSpeed) * 0.02;
  for (int i = 4; i < 14; ++i)
    EXPECT_NEAR(a[i] - a[i - 1], per_cycle, 0.02 * per_cycle) << "cycle " << i;
  // it stops at the 120 degree stop and stays there
  EXPECT_NEAR(a.back(), 120.0, 1.0);
  EXPECT_NEAR(a[a.size() - 2], a.back(), 0.1);
}

TEST(World, OneRadianPerSecondShowsAsOnePointFifteenDegreesPerCycle) {
  const auto model = OneRobot(0);
  MujocoWorld w(model, 1);
  testing::StandAndSettle(w, 0, 0, 5, 0, model->description(0).StandingPose(), 0.2);
  w.SetJointVelocity(0, robot::kHe1, 1.0);
  std::vector<double> a = {w.perception(0).joint_deg[robot::kHe1]};
  for (int i = 0; i < 12; ++i) {
    w.Step();
    a.push_back(w.perception(0).joint_deg[robot::kHe1]);
  }
  for (int i = 6; i < 12; ++i) EXPECT_NEAR(a[i] - a[i - 1], 1.146, 0.03);
}

TEST(World, CommandsAnswerWithOneCycleLatency) {
  const auto model = OneRobot(0);
  for (bool latency : {true, false}) {
    MujocoWorld w(model, 1);
    w.set_latency(latency);
    testing::StandAndSettle(w, 0, 0, 5, 0, model->description(0).StandingPose(), 0.2);
    for (int j = 0; j < w.num_joints(0); ++j) w.SetJointVelocity(0, j, 0.0);
    w.Step();
    w.Step();
    const double a0 = w.perception(0).joint_deg[robot::kLae2];
    // the command answers percept n; SimSpark applies it in the step of cycle n + 2
    w.SetJointVelocity(0, robot::kLae2, 3.0);
    w.Step();
    const double a1 = w.perception(0).joint_deg[robot::kLae2];
    w.Step();
    const double a2 = w.perception(0).joint_deg[robot::kLae2];
    if (latency) {
      EXPECT_NEAR(a1, a0, 0.05);
      EXPECT_GT(a2 - a1, 1.0);
    } else {
      EXPECT_GT(a1 - a0, 1.0);
    }
  }
}

TEST(World, CommandsPersistUntilReplaced) {
  const auto model = OneRobot(0);
  MujocoWorld w(model, 1);
  testing::StandAndSettle(w, 0, 0, 5, 0, model->description(0).StandingPose(), 0.2);
  w.SetJointVelocity(0, robot::kHe2, -1.0);
  for (int i = 0; i < 10; ++i) w.Step();
  const double a = w.perception(0).joint_deg[robot::kHe2];
  for (int i = 0; i < 5; ++i) w.Step();
  EXPECT_NEAR(w.perception(0).joint_deg[robot::kHe2] - a, -5 * 1.146, 0.2);
}

TEST(World, TwoWorldsFromOneModelStayBitIdentical) {
  const auto model = WorldModel::Create(MakeScene(2));
  MujocoWorld a(model, 5), b(model, 5);
  for (MujocoWorld* w : {&a, &b}) {
    w->PlaceRobot(0, -1, 0, 0, true);
    w->PlaceRobot(1, 1, 0.3, 180, true);
    w->PlaceBall(Vec3(0, 0, 0.3), Vec3(0.5, 0.2, 0));
  }
  for (int i = 0; i < 1000; ++i) {
    for (MujocoWorld* w : {&a, &b}) {
      for (int r = 0; r < 2; ++r) {
        for (int j = 0; j < w->num_joints(r); ++j) {
          w->SetJointVelocity(r, j, 2.0 * std::sin(0.01 * i + j + r));
        }
      }
      w->Step();
    }
  }
  const mjModel* m = model->mj();
  EXPECT_EQ(std::memcmp(a.raw_data()->qpos, b.raw_data()->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(a.raw_data()->qvel, b.raw_data()->qvel, sizeof(mjtNum) * m->nv), 0);
  EXPECT_EQ(a.perception(1).joint_deg, b.perception(1).joint_deg);
  EXPECT_FALSE(a.fault().active);
}

TEST(World, WorldsInThreadsShareOneModelAndMatchSerial) {
  const auto model = OneRobot(0);
  auto run = [&](uint64_t seed, std::vector<double>* out) {
    MujocoWorld w(model, seed);
    w.PlaceRobot(0, -1, 0, 0, true);
    for (int i = 0; i < 300; ++i) {
      for (int j = 0; j < w.num_joints(0); ++j) w.SetJointVelocity(0, j, std::sin(0.02 * i + j));
      w.Step();
    }
    const Perception& p = w.perception(0);
    *out = {p.torso_pos.x(), p.torso_pos.y(), p.torso_pos.z(), p.joint_deg[robot::kLle3]};
  };
  std::vector<double> serial1, serial2, par1, par2;
  run(1, &serial1);
  run(2, &serial2);
  std::thread t1(run, 1, &par1), t2(run, 2, &par2);
  t1.join();
  t2.join();
  EXPECT_EQ(serial1, par1);
  EXPECT_EQ(serial2, par2);
  EXPECT_NE(serial1, serial2);
}

// How far a geom of the world is from where its body's pose and the shared model put it: the
// joint drift's displacement (zero for a rigid robot).
double GeomDrift(MujocoWorld& w, const std::string& geom) {
  const mjModel* base = w.model().mj();
  const mjModel* own = w.raw_model();
  mjData* d = w.raw_data();
  mj_kinematics(own, d);
  const int g = mj_name2id(base, mjOBJ_GEOM, geom.c_str());
  KSOBI_CHECK(g >= 0);
  const int b = base->geom_bodyid[g];
  double dist2 = 0;
  for (int i = 0; i < 3; ++i) {
    double rigid = d->xpos[3 * b + i];
    for (int k = 0; k < 3; ++k) rigid += d->xmat[9 * b + 3 * i + k] * base->geom_pos[3 * g + k];
    dist2 += (d->geom_xpos[3 * g + i] - rigid) * (d->geom_xpos[3 * g + i] - rigid);
  }
  return std::sqrt(dist2);
}

// A standing robot swings its left leg forward at the joints' top speed for 6 cycles, then
// holds it; returns the left foot's largest drift and its drift 12 cycles later.
std::pair<double, double> SwingDrift(const SceneConfig& scene) {
  MujocoWorld w(WorldModel::Create(scene), 1);
  w.PlaceRobot(0, 0, 0, 0);
  for (int i = 0; i < 50; ++i) w.Step();
  const double still = GeomDrift(w, "r0_lfoot");
  EXPECT_LT(still, 2e-4) << "a standing robot barely drifts";
  double peak = 0;
  for (int i = 0; i < 6; ++i) {
    w.SetJointVelocity(0, robot::kLle3, 6.0);   // hip pitch forward
    w.SetJointVelocity(0, robot::kLle4, -6.0);  // knee bends
    w.Step();
    peak = std::max(peak, GeomDrift(w, "r0_lfoot"));
  }
  w.SetJointVelocity(0, robot::kLle3, 0);
  w.SetJointVelocity(0, robot::kLle4, 0);
  for (int i = 0; i < 12; ++i) w.Step();
  EXPECT_FALSE(w.fault().active);
  return {peak, GeomDrift(w, "r0_lfoot")};
}

TEST(World, ASwingingFootDriftsFromItsJointsAsOnTheServerAndSettles) {
  // rcssserver3d's single 0.02 s ODE step moves a fast foot millimetres off its joint
  // angles' place (docs/calibration.md, "ODE's joint drift"); the embedded world emulates it
  SceneConfig scene = MakeScene(1);
  ASSERT_EQ(scene.physics.joint_drift, 1.0) << "on by default";
  const auto [peak, after] = SwingDrift(scene);
  EXPECT_GT(peak, 0.003) << "a leg swung at 6 rad/s drifts by millimetres";
  EXPECT_LT(peak, 0.03);
  // by (1 - 0.2)^12 = 0.07 if nothing moved; the robot, off balance, tips and sways (0.2 measured)
  EXPECT_LT(after, 0.3 * peak) << "the drift relaxes by the joint ERP once the leg stops";
}

TEST(World, WithoutJointDriftTheGeomsStayRigidAndTheModelIsShared) {
  SceneConfig scene = MakeScene(1);
  scene.physics.joint_drift = 0;
  MujocoWorld w(WorldModel::Create(scene), 1);
  EXPECT_EQ(w.raw_model(), w.model().mj());
  const auto [peak, after] = SwingDrift(scene);
  EXPECT_EQ(peak, 0.0);
  EXPECT_EQ(after, 0.0);
}

TEST(World, APlacementForgetsTheDrift) {
  MujocoWorld w(OneRobot(0), 1);
  w.PlaceRobot(0, 0, 0, 0);
  for (int i = 0; i < 50; ++i) w.Step();
  for (int i = 0; i < 4; ++i) {
    w.SetJointVelocity(0, robot::kLle3, 6.0);
    w.Step();
  }
  ASSERT_GT(GeomDrift(w, "r0_lfoot"), 1e-3);
  w.PlaceRobot(0, 1, 0, 0);
  EXPECT_EQ(GeomDrift(w, "r0_lfoot"), 0.0);
  SceneConfig bad = MakeScene(1);
  bad.physics.joint_erp = 0;
  EXPECT_THROW(WorldModel::Create(bad), InputError);
}

TEST(World, TheBallMeetsTheRobotsAsOnTheServerOncePerCycle) {
  // ball_robot_ode (the default): MuJoCo never sees a ball-robot contact; the world resolves
  // it once per cycle with ODE's NAO-ball surface, so a ball thrown at a standing robot's
  // shin rebounds (0.65 m/s from 2 m/s: the bounce's 0.8 less what the unbounded friction
  // turns into spin) and the robot perceives the touch
  SceneConfig scene = MakeScene(1);
  ASSERT_EQ(scene.physics.ball_robot_ode, 1.0);
  const auto model = WorldModel::Create(scene);
  MujocoWorld w(model, 1);
  w.SetPlayMode(PlayMode::kPlayOn);
  w.PlaceRobot(0, 0, 0, 0);
  for (int i = 0; i < 30; ++i) w.Step();
  const Vec3 torso = w.perception(0).torso_pos;
  w.PlaceBall(Vec3(torso.x() + 0.5, torso.y() + 0.055, 0.12), Vec3(-2.0, 0, 0));
  bool touched = false;
  double vx_after = 0;
  for (int i = 0; i < 25; ++i) {
    w.Step();
    const mjData* d = w.raw_data();
    for (int c = 0; c < d->ncon; ++c) {
      const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      const bool ball = g1 == model->ball_geom() || g2 == model->ball_geom();
      EXPECT_FALSE(ball && (model->geom_robot(g1) >= 0 || model->geom_robot(g2) >= 0))
          << "a MuJoCo ball-robot contact in cycle " << i;
    }
    touched = touched || w.perception(0).touching_ball;
    if (touched && vx_after == 0 && w.perception(0).ball_vel.x() > 0) {
      vx_after = w.perception(0).ball_vel.x();
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(vx_after, 0.3) << "the ball rebounds";
  EXPECT_LT(vx_after, 2.0) << "at most 0.8 of 2 m/s plus the shin's give";
  EXPECT_FALSE(w.fault().active);
}

TEST(World, BeamNoiseDependsOnTheSeed) {
  const auto model = OneRobot(0);
  MujocoWorld a(model, 1), b(model, 1), c(model, 2);
  for (MujocoWorld* w : {&a, &b, &c}) {
    w->PlaceRobot(0, -3, -4, 0, true);
    w->Step();
  }
  const Vec3 pa = a.perception(0).torso_pos, pb = b.perception(0).torso_pos,
             pc = c.perception(0).torso_pos;
  EXPECT_EQ(pa, pb);
  EXPECT_NE(pa.x(), pc.x());
  EXPECT_LE(std::abs(pa.x() + 3), 0.05 + 1e-3);
  EXPECT_LE(std::abs(pc.y() + 4), 0.05 + 1e-3);
  // without noise the beam is exact
  a.PlaceRobot(0, -3, -4, 90, false);
  a.Step();
  EXPECT_NEAR(a.perception(0).torso_pos.x(), -3, 1e-3);
  EXPECT_NEAR(Heading(a.perception(0).torso_rot), 90, 0.5);
}

TEST(World, BlowUpIsAFaultAndResetRecovers) {
  const auto model = OneRobot(0);
  MujocoWorld w(model, 1);
  w.PlaceBall(Vec3(0, 0, 0.5), Vec3(1e9, 0, 0));
  w.Step();
  ASSERT_TRUE(w.fault().active);
  EXPECT_FALSE(w.fault().what.empty());
  const double t = w.time();
  w.Step();  // a faulted world does not advance
  EXPECT_EQ(w.time(), t);
  w.Reset();
  EXPECT_FALSE(w.fault().active);
  for (int i = 0; i < 10; ++i) w.Step();
  EXPECT_FALSE(w.fault().active);
  // NaN joint angles: reported, never simulated silently
  JointArray<double> bad{};
  bad[robot::kLle3] = std::nan("");
  w.SetJointAngles(0, bad);
  w.Step();
  EXPECT_TRUE(w.fault().active);
  for (double v : w.perception(0).joint_deg) EXPECT_FALSE(std::isnan(v));
  // a NaN command is dropped
  w.Reset();
  w.SetJointVelocity(0, robot::kHe1, std::nan(""));
  w.Step();
  w.Step();
  EXPECT_FALSE(w.fault().active);
}

TEST(World, NoSelfCollisionButRobotsCollideWithEachOther) {
  const auto model = WorldModel::Create(MakeScene(2));
  MujocoWorld w(model, 1);
  // arms swung into the torso and the legs: no contact inside one robot
  JointArray<double> pose = model->description(0).StandingPose();
  pose[robot::kLae1] = -30;
  pose[robot::kLae2] = 90;
  pose[robot::kRae1] = -30;
  pose[robot::kRae2] = -90;
  w.SetJointAngles(0, pose);
  w.PlaceRobot(0, 0, 3, 0);
  w.PlaceRobot(1, 0.12, 3, 180);  // overlapping the first robot
  double separation0 = 0.12;
  for (int i = 0; i < 20; ++i) {
    testing::HoldPose(w, 0, pose);
    w.Step();
    const mjData* d = w.raw_data();
    for (int c = 0; c < d->ncon; ++c) {
      const int r1 = model->geom_robot(d->contact[c].geom1),
                r2 = model->geom_robot(d->contact[c].geom2);
      if (r1 >= 0 && r2 >= 0) {
        EXPECT_NE(r1, r2) << "self-collision in robot " << r1;
      }
    }
  }
  const double separation =
      (w.perception(0).torso_pos - w.perception(1).torso_pos).head<2>().norm();
  EXPECT_GT(separation, separation0 + 0.01);  // they pushed each other apart
}

TEST(World, TwentyTwoRobotsStepTogether) {
  const auto model = WorldModel::Create(MakeScene(22));
  MujocoWorld w(model, 3);
  EXPECT_EQ(w.num_robots(), 22);
  for (int i = 0; i < 25; ++i) {
    for (int r = 0; r < 22; ++r) testing::HoldPose(w, r, model->description(r).StandingPose());
    w.Step();
  }
  EXPECT_FALSE(w.fault().active) << w.fault().what;
  for (int r = 0; r < 22; ++r) EXPECT_GT(w.perception(r).torso_pos.z(), 0.3);
  // right-team robots start on their side, facing -x
  EXPECT_GT(w.perception(21).torso_pos.x(), 0);
  EXPECT_NEAR(std::abs(Heading(w.perception(21).torso_rot)), 180, 2);
}

}  // namespace
}  // namespace ksobi::sim
