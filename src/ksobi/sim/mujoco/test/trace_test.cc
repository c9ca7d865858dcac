// Traces on the embedded world: recording, replay, comparison and the text format.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/trace.h"

namespace ksobi::sim {
namespace {

// a short episode: reset, place, swing the right knee and hip, then a ball placement
Trace RecordSwing(MujocoWorld& w, double amplitude = 2.0) {
  TracingWorld rec(w, "embedded");
  rec.Reset();
  rec.SetJointAngles(0, w.description(0).StandingPose());
  rec.PlaceRobot(0, -1.0, 0.5, 10.0);
  rec.PlaceBall(Vec3(0, 0, 0.042));
  for (int k = 0; k < 60; ++k) {
    rec.SetJointVelocity(0, robot::kRle4, amplitude * std::sin(0.2 * k));
    rec.SetJointVelocity(0, robot::kLae1, -0.5 * amplitude * std::sin(0.2 * k));
    if (k == 30) rec.PlaceBall(Vec3(0.5, 0, 0.3), Vec3(1, 0, 0));
    rec.Step();
  }
  return rec.TakeTrace();
}

TEST(Trace, RecordsCallsAndCycles) {
  const auto model = WorldModel::Create(MakeScene(1));
  MujocoWorld w(model, 1);
  const Trace t = RecordSwing(w);
  ASSERT_EQ(t.cycles.size(), 60u);
  ASSERT_EQ(t.events.size(), 5u);
  EXPECT_EQ(t.events[0].kind, TraceEvent::Kind::kReset);
  EXPECT_EQ(t.events[2].kind, TraceEvent::Kind::kPlaceRobot);
  EXPECT_DOUBLE_EQ(t.events[2].heading_deg, 10.0);
  EXPECT_EQ(t.events[4].kind, TraceEvent::Kind::kPlaceBall);
  EXPECT_EQ(t.events[4].cycle, 30);
  EXPECT_DOUBLE_EQ(t.cycles[5].command[robot::kRle4], 2.0 * std::sin(1.0));
  EXPECT_DOUBLE_EQ(t.cycles[5].command[robot::kHe1], 0.0);
  // the knee moved: the perceived angle is recorded per cycle
  EXPECT_GT(std::abs(t.cycles[20].perception.joint_deg[robot::kRle4] -
                     t.cycles[0].perception.joint_deg[robot::kRle4]),
            1.0);
}

TEST(Trace, ReplayOnTheSameWorldReproducesTheTrace) {
  const auto model = WorldModel::Create(MakeScene(1));
  MujocoWorld a(model, 1), b(model, 1);
  const Trace t = RecordSwing(a);
  const Trace r = ReplayTrace(t, b);
  ASSERT_EQ(r.cycles.size(), t.cycles.size());
  const TraceComparison c = CompareTraces(t, r);
  EXPECT_EQ(c.cycles, 60);
  EXPECT_LT(c.joint_deg.worst, 1e-6);
  EXPECT_LT(c.torso_height.worst, 1e-9);
  EXPECT_LT(c.ball.worst, 1e-9);
  EXPECT_DOUBLE_EQ(c.foot_contact_agreement, 1.0);
}

TEST(Trace, ComparisonSeesADifferentMotion) {
  const auto model = WorldModel::Create(MakeScene(1));
  MujocoWorld a(model, 1), b(model, 1);
  const Trace t = RecordSwing(a, 2.0);
  const Trace u = RecordSwing(b, 3.0);
  const TraceComparison c = CompareTraces(t, u);
  EXPECT_GT(c.joint_deg.rms, 0.5);
  EXPECT_GT(c.joint_rms_deg[robot::kRle4], c.joint_rms_deg[robot::kHe1]);
  EXPECT_GE(c.joint_deg.worst, c.joint_deg.rms);
  EXPECT_GE(c.joint_deg.worst_cycle, 0);
}

TEST(Trace, TextRoundTrip) {
  const auto model = WorldModel::Create(MakeScene(1));
  MujocoWorld w(model, 1);
  Trace t = RecordSwing(w);
  t.note = "swing\nwith a newline";
  std::stringstream ss;
  WriteTrace(t, ss);
  const Trace back = ReadTrace(ss, "mem");
  EXPECT_EQ(back.world, "embedded");
  EXPECT_EQ(back.note, "swing with a newline");
  ASSERT_EQ(back.events.size(), t.events.size());
  ASSERT_EQ(back.cycles.size(), t.cycles.size());
  EXPECT_EQ(back.events[4].cycle, 30);
  EXPECT_NEAR(back.events[4].vel.x(), 1.0, 1e-12);
  const TraceComparison c = CompareTraces(t, back);
  EXPECT_LT(c.joint_deg.worst, 1e-4);  // 7 significant digits
  EXPECT_LT(c.torso_height.worst, 1e-6);
  EXPECT_NEAR(back.cycles[7].command[robot::kRle4], t.cycles[7].command[robot::kRle4], 1e-6);
}

std::string MessageOf(const std::string& text) {
  std::istringstream in(text);
  try {
    ReadTrace(in, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Trace, BadFilesNameFileAndLine) {
  const auto model = WorldModel::Create(MakeScene(1));
  MujocoWorld w(model, 1);
  std::stringstream ss;
  WriteTrace(RecordSwing(w), ss);
  const std::string good = ss.str();
  EXPECT_NE(MessageOf("hello\n").find("t.csv:1: not a ksobi trace"), std::string::npos);
  // a truncated row
  const std::string cut = good.substr(0, good.size() - 40);
  EXPECT_NE(MessageOf(cut).find("values, expected"), std::string::npos) << MessageOf(cut);
  // a NaN in a row
  std::string nan = good;
  const size_t row = nan.find("\n", nan.find("time,")) + 1;
  nan.replace(row, nan.find(',', row) - row, "nan");
  EXPECT_NE(MessageOf(nan).find("not finite"), std::string::npos) << MessageOf(nan);
  // an unknown event
  std::string ev = good;
  ev.replace(ev.find("place_ball"), 10, "teleport_x");
  EXPECT_NE(MessageOf(ev).find("unknown event 'teleport_x'"), std::string::npos);
  // no header row
  EXPECT_NE(MessageOf(good.substr(0, good.find("time,"))).find("truncated"), std::string::npos);
}

}  // namespace
}  // namespace ksobi::sim

namespace ksobi::sim {
namespace {

// rcssserver3d (data/traces/crouch.csv): an arm at rest commanded 4.8 rad/s turns by exactly
// 4.8 x 0.02 rad = 5.50 deg in the cycle the command acts. With motor_cycle_impulse the
// embedded motor does too; per sub-step impulses reach the speed only after a few sub-steps.
// a robot standing in its standing pose for `cycles`, on the default physics changed by `physics`
std::unique_ptr<MujocoWorld> StandingWorld(const std::vector<std::string>& physics, int cycles) {
  SceneConfig scene = MakeScene(1);
  EXPECT_EQ(ApplyPhysicsSettings(&scene.physics, physics), "");
  auto w = std::make_unique<MujocoWorld>(WorldModel::Create(scene), 1);
  w->SetJointAngles(0, w->description(0).StandingPose());
  w->PlaceRobot(0, -2, 1, 0);
  for (int i = 0; i < cycles; ++i) w->Step();
  return w;
}

// the left shoulder at rest commanded 4.8 rad/s: its turn in the cycle the command acts
double FirstCycleTurnDeg(MujocoWorld& w) {
  const double before = w.perception(0).joint_deg[robot::kLae1];
  w.SetJointVelocity(0, robot::kLae1, 4.8);
  w.Step();  // the command acts in the next cycle (latency)
  const double mid = w.perception(0).joint_deg[robot::kLae1];
  w.Step();
  EXPECT_NEAR(mid, before, 0.05);
  return w.perception(0).joint_deg[robot::kLae1] - mid;
}
double FirstCycleTurnDeg(const std::vector<std::string>& physics) {
  return FirstCycleTurnDeg(*StandingWorld(physics, 100));
}

TEST(Motor, CycleImpulseReachesTheCommandedSpeedInTheFirstCycleAsOde) {
  const double expected = 4.8 * kCycle * 180.0 / M_PI;  // 5.50 deg
  std::vector<std::string> servo = PreCalibrationPhysicsSettings();
  EXPECT_LT(FirstCycleTurnDeg(servo), expected - 0.5);  // the velocity servo lags
  servo.push_back("motor_cycle_impulse=1");
  EXPECT_NEAR(FirstCycleTurnDeg(servo), expected, 0.15);
  EXPECT_NEAR(FirstCycleTurnDeg({}), expected, 0.15);  // the default motor
}

// The ODE-like motor (motor_constraint): a dof-friction constraint solved with the contacts,
// the default since the calibration.
TEST(Motor, ConstraintMotorIsTheDefault) {
  const PhysicsConfig p = MakeScene(1).physics;
  EXPECT_EQ(p.motor_constraint, 1.0);
  EXPECT_EQ(p.motor_cycle_impulse, 1.0);
}

TEST(Motor, ConstraintMotorReachesTheCommandedSpeedInTheFirstCycleAsOde) {
  const auto w = StandingWorld({}, 100);
  EXPECT_NEAR(FirstCycleTurnDeg(*w), 4.8 * kCycle * 180.0 / M_PI, 0.1);
  // 1 rad/s shows as 1.146 deg per cycle
  w->SetJointVelocity(0, robot::kLae1, 1.0);
  w->Step();
  w->Step();
  const double a = w->perception(0).joint_deg[robot::kLae1];
  w->Step();
  EXPECT_NEAR(w->perception(0).joint_deg[robot::kLae1] - a, 1.146, 0.02);
}

TEST(Motor, ConstraintMotorHoldsAStandingRobotWithoutCreep) {
  // the velocity servo lets a loaded knee creep 0.0015 deg per cycle (docs/calibration.md);
  // the constraint motor holds it as ODE's motor does (the real knee holds to 0.01 deg)
  const auto w = StandingWorld({}, 150);
  const double knee = w->perception(0).joint_deg[robot::kLle4];
  for (int i = 0; i < 200; ++i) w->Step();
  EXPECT_NEAR(w->perception(0).joint_deg[robot::kLle4], knee, 0.02);
  EXPECT_FALSE(w->fault().active);
}

TEST(Physics, PreCalibrationSettingsGiveBackTheOldModel) {
  SceneConfig old = MakeScene(1);
  ASSERT_EQ(ApplyPhysicsSettings(&old.physics, PreCalibrationPhysicsSettings()), "");
  const std::string mjcf = WorldModel::Create(old)->mjcf();
  EXPECT_EQ(mjcf.find("frictionloss"), std::string::npos);
  EXPECT_EQ(mjcf.find("<pair"), std::string::npos);
  EXPECT_EQ(mjcf.find("margin"), std::string::npos);
  EXPECT_NE(mjcf.find("damping=\"100\""), std::string::npos);  // the servo's implicit damping
  EXPECT_EQ(old.physics.joint_drift, 0.0);
  EXPECT_EQ(old.physics.ball_robot_ode, 0.0);
  // the calibrated default: the constraint motor's friction rows and the negative margin
  const std::string def = WorldModel::Create(MakeScene(1))->mjcf();
  EXPECT_NE(def.find("frictionloss"), std::string::npos);
  EXPECT_NE(def.find("margin=\"-0.002\""), std::string::npos);
  SceneConfig s = MakeScene(1);
  EXPECT_EQ(SetPhysicsParameter(&s.physics, "ball_robot_friction", "0.2"), "");
  EXPECT_EQ(SetPhysicsParameter(&s.physics, "ball_robot_ode", "0"), "");
  const std::string pairs = WorldModel::Create(s)->mjcf();
  EXPECT_NE(pairs.find("<pair geom1=\"ball\""), std::string::npos);
}

TEST(Physics, SettingsOfAPhysicsGiveItBackOverTheDefaults) {
  PhysicsConfig p;
  ASSERT_EQ(ApplyPhysicsSettings(
                &p, {"joint_drift=0", "armature=0.0123456789", "solver=CG", "cone=pyramidal",
                     "solver_iterations=20", "jacobian=dense", "solver_tolerance=1e-6"}),
            "");
  const std::vector<std::string> all = PhysicsSettings(p);
  PhysicsConfig q;  // the defaults
  ASSERT_EQ(ApplyPhysicsSettings(&q, all), "");
  EXPECT_EQ(PhysicsSettings(q), all);
  EXPECT_EQ(q.armature, 0.0123456789);
  EXPECT_EQ(q.joint_drift, 0.0);
  EXPECT_EQ(q.solver, "CG");
  EXPECT_EQ(q.solver_iterations, 20);
  EXPECT_EQ(q.jacobian, "dense");
  EXPECT_EQ(q.solver_tolerance, 1e-6);
  EXPECT_NE(PhysicsSettings(PhysicsConfig{}), all);
}

TEST(Physics, JacobianAndToleranceReachTheModel) {
  SceneConfig s = MakeScene(1);
  EXPECT_EQ(s.physics.jacobian, "auto");
  EXPECT_EQ(s.physics.solver_tolerance, 1e-8);
  ASSERT_EQ(ApplyPhysicsSettings(&s.physics, {"jacobian=sparse", "solver_tolerance=1e-6"}), "");
  const auto model = WorldModel::Create(s);
  EXPECT_EQ(model->mj()->opt.jacobian, mjJAC_SPARSE);
  EXPECT_DOUBLE_EQ(model->mj()->opt.tolerance, 1e-6);
  EXPECT_EQ(WorldModel::Create(MakeScene(1))->mj()->opt.tolerance, 1e-8);
  EXPECT_EQ(WorldModel::Create(MakeScene(1))->mj()->opt.jacobian, mjJAC_AUTO);
  PhysicsConfig p;
  EXPECT_NE(ApplyPhysicsSettings(&p, {"jacobian=banded"}).find("physics.jacobian"),
            std::string::npos);
  PhysicsConfig q;
  EXPECT_NE(ApplyPhysicsSettings(&q, {"solver_tolerance=-1"}).find("physics.solver_tolerance"),
            std::string::npos);
}

// rcssserver3d's resting ball sits 1.7 mm in the ground (centre z 0.04028); the embedded one
// at touch (0.042) unless the ball's margin says otherwise
double RestingBallZ(const std::vector<std::string>& physics) {
  SceneConfig scene = MakeScene(1);
  EXPECT_EQ(ApplyPhysicsSettings(&scene.physics, physics), "");
  MujocoWorld w(WorldModel::Create(scene), 1);
  w.PlaceRobot(0, -3, 2, 0);
  w.SetPlayMode(PlayMode::kPlayOn);  // BeforeKickOff holds the ball
  w.PlaceBall(Vec3(1, 1, kBallRadius));
  for (int i = 0; i < 100; ++i) w.Step();
  return w.perception(0).ball_pos.z();
}

TEST(Physics, BallMarginLetsTheBallRestInTheGroundAsOnTheServer) {
  EXPECT_NEAR(RestingBallZ({}), 0.042, 0.0003);
  EXPECT_NEAR(RestingBallZ({"ball_margin=-0.0017"}), 0.04028, 0.0003);
}

TEST(Physics, ApplyPhysicsSettingsNamesTheBadSetting) {
  PhysicsConfig p;
  EXPECT_EQ(ApplyPhysicsSettings(&p, {"motor_kv=250", "solver=CG"}), "");
  EXPECT_DOUBLE_EQ(p.motor_kv, 250);
  EXPECT_EQ(p.solver, "CG");
  EXPECT_NE(ApplyPhysicsSettings(&p, {"motor_kv"}).find("expected KEY=VALUE, got 'motor_kv'"),
            std::string::npos);
  EXPECT_NE(ApplyPhysicsSettings(&p, {"armature=x"}).find("physics.armature"), std::string::npos);
  EXPECT_NE(ApplyPhysicsSettings(&p, {"solver=Euler"}).find("physics.solver"), std::string::npos);
}

TEST(Physics, SetPhysicsParameterNamesWhatIsWrong) {
  PhysicsConfig p;
  EXPECT_EQ(SetPhysicsParameter(&p, "motor_kv", "250"), "");
  EXPECT_DOUBLE_EQ(p.motor_kv, 250);
  EXPECT_EQ(SetPhysicsParameter(&p, "solver_iterations", "20"), "");
  EXPECT_EQ(p.solver_iterations, 20);
  EXPECT_NE(SetPhysicsParameter(&p, "motor_kv", "nan").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(SetPhysicsParameter(&p, "motor_kv", "12x").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(SetPhysicsParameter(&p, "gravity", "1").find("unknown physics parameter 'gravity'"),
            std::string::npos);
}

}  // namespace
}  // namespace ksobi::sim
