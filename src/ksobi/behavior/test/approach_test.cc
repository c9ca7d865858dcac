// The approach: the IK plant step (no jump, the foot where asked, a plant out of reach refused
// by name), the bounding box, the parameter file, and whole approaches in the embedded world
// (inside the box the robot plants, outside it walks; the same seed gives the same result).

#include "ksobi/behavior/approach/approach.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/behavior/approach/approach_eval.h"
#include "ksobi/behavior/approach/plant_step.h"
#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/geometry.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::behavior {
namespace {

using kinematics::Pose;
using kinematics::Side;

WalkParams Normal() { return LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/normal.json", 0); }
skill::Skill Kick() {
  return skill::LoadSkill(std::string(KSOBI_DATA_DIR) + "/skills/learned_kick.json");
}

TEST(PlantStep, StartsWhereTheRobotIsAndSetsTheFootWhereAsked) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const kinematics::KinematicModel km(nao);
  const WalkEngine engine(nao, Normal());
  const robot::JointArray<double> q = engine.standing_pose();
  PlantStep step(nao, Side::kRight, PlantStepConfig{});
  // the right foot 8 cm forward and 3 cm out of its standing place, turned 10 deg out
  kinematics::BodyPoses poses;
  kinematics::ForwardKinematics(km, q, &poses);
  const Pose g = kinematics::FootPose(km, poses, Side::kLeft).Inverse();  // torso in G
  const Pose right = Flat(g * kinematics::FootPose(km, poses, Side::kRight));
  const Pose target = right * YawPose(0.03, 0.08, DegToRad(-10));
  Pose torso_end = target * YawPose(-0.05, -0.03, 0);
  torso_end.position.z() = g.position.z() + 0.02;
  const PlantCheck check = step.Begin(q, target, torso_end, q);
  ASSERT_TRUE(check.ok) << check.why;
  ASSERT_GT(step.cycles(), 20);
  robot::JointArray<double> t{};
  ASSERT_TRUE(step.Cycle(&t));
  // the first cycle's legs are (nearly) the pose it started from: no jump
  for (int j = robot::kLle1; j <= robot::kRle6; ++j) EXPECT_NEAR(t[j], q[j], 1.0) << j;
  for (int k = 1; step.Cycle(&t); ++k) {
    // the standing foot stays at G's origin all along (the torso's planned pose times the
    // standing sole the targets give)
    kinematics::ForwardKinematics(km, t, &poses);
    const Pose sole = step.torso_at(k) * kinematics::FootPose(km, poses, Side::kLeft);
    EXPECT_LT(sole.position.norm(), 0.01) << k;
  }
  // the last targets put the plant foot on its target, seen from the standing foot
  kinematics::ForwardKinematics(km, t, &poses);
  const Pose stand = kinematics::FootPose(km, poses, Side::kLeft);
  const Pose plant = stand.Inverse() * kinematics::FootPose(km, poses, Side::kRight);
  EXPECT_LT((plant.position - target.position).norm(), 0.01);
  EXPECT_LT(kinematics::RotationAngle(plant.rotation, target.rotation), DegToRad(5));
}

TEST(PlantStep, RefusesAPlantOutOfReachByName) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  const WalkEngine engine(nao, Normal());
  const robot::JointArray<double> q = engine.standing_pose();
  PlantStep step(nao, Side::kRight, PlantStepConfig{});
  const Pose far = YawPose(0.1, 0.45, 0);  // 45 cm ahead of the standing foot
  Pose torso_end = far;
  torso_end.position.z() = 0.3;
  const PlantCheck check = step.Begin(q, far, torso_end, q);
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.why.find("out of reach"), std::string::npos) << check.why;
  // it holds the pose it was given
  robot::JointArray<double> t{};
  step.Cycle(&t);
  for (int j = 0; j < robot::kNumBaseJoints; ++j) EXPECT_EQ(t[j], q[j]);
}

TEST(PlantStep, ConfigIsValidated) {
  PlantStepConfig c;
  c.swing_s = 0;
  EXPECT_THROW(PlantStep(robot::MakeNao(0), Side::kLeft, c), InputError);
  c = PlantStepConfig{};
  c.transfer_fraction = 1.5;
  EXPECT_NE(c.Validate(), "");
}

TEST(BoundingBox, SixValues) {
  BoundingBox b;
  b.left_m = 0.02;
  b.right_m = 0.01;
  b.front_m = 0.03;
  b.back_m = 0.04;
  b.ccw_deg = 5;
  b.cw_deg = 2;
  EXPECT_TRUE(InBox({0, 0, 0}, b));
  EXPECT_TRUE(InBox({0.009, 0.029, 4.9}, b));
  EXPECT_TRUE(InBox({-0.019, -0.039, -1.9}, b));
  EXPECT_FALSE(InBox({0.011, 0, 0}, b));   // too far right
  EXPECT_FALSE(InBox({-0.021, 0, 0}, b));  // left
  EXPECT_FALSE(InBox({0, 0.031, 0}, b));   // in front
  EXPECT_FALSE(InBox({0, -0.041, 0}, b));  // behind
  EXPECT_FALSE(InBox({0, 0, 5.1}, b));     // turned counter-clockwise
  EXPECT_FALSE(InBox({0, 0, -2.1}, b));    // clockwise
}

TEST(ApproachParams, FileErrorsNameTheField) {
  const std::string dir = testing::TempDir() + "/approach_params";
  std::filesystem::create_directories(dir);
  auto load = [&](const std::string& text) {
    WriteFileAtomic(dir + "/p.json", text);
    return LoadApproachParams(dir + "/p.json");
  };
  const ApproachParams p = load(R"({"mode": "dynamic", "plant": {"swing_s": 0.5}, "about": {}})");
  EXPECT_EQ(p.mode, StabilizeMode::kDynamic);
  EXPECT_EQ(p.plant.swing_s, 0.5);
  auto message = [&](const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(R"({"plant": {"swing": 0.5}})").find("plant.swing"), std::string::npos);
  EXPECT_NE(message(R"({"box": {"left_m": "wide"}})").find("box.left_m"), std::string::npos);
  EXPECT_NE(message(R"({"mode": "magic"})").find("mode"), std::string::npos);
  EXPECT_NE(message(R"({"plant_follow": 3})").find("plant_follow"), std::string::npos);
  EXPECT_NE(message(R"({"stabilize_s": null})").find("stabilize_s"), std::string::npos);
  EXPECT_NE(message("{\"box\": "), "");  // truncated
  // a written set reads back the same
  WriteFileAtomic(dir + "/q.json", ApproachParamsToJson(p).dump());
  EXPECT_EQ(ApproachParamsToJson(LoadApproachParams(dir + "/q.json")), ApproachParamsToJson(p));
}

TEST(KickGeometry, FromTheKickAndMeasuredOnTheWorld) {
  const skill::Skill kick = Kick();
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  const WalkParams walk = Normal();
  const WalkEngine engine(world->description(0), walk);
  KickGeometry g = MakeKickGeometry(kick, world->description(0), engine.standing_pose());
  EXPECT_EQ(g.kick_leg, Side::kLeft);
  EXPECT_EQ(g.plant, Side::kRight);
  EXPECT_GT(g.lift_keyframe, 0);
  EXPECT_LE(g.lift_keyframe, g.kick_keyframe);
  const KickGeometry kinematic = g;
  CalibrateKickGeometry(*world, kick, walk, &g);
  // the plant foot beside and behind the ball, to its right; measured within a few cm of the
  // kinematic guess (the robot settles onto its feet)
  EXPECT_LT(g.plant_in_kick.position.y(), 0);
  EXPECT_GT(g.plant_in_kick.position.x(), 0.05);
  EXPECT_LT((g.plant_in_kick.position - kinematic.plant_in_kick.position).norm(), 0.05);
  // a mirrored kick is the other foot's, its geometry the mirror image
  skill::Skill mirror;
  const ApproachKicks both =
      MakeApproachKicks(kick, world->description(0), walk, true, &mirror, world.get());
  ASSERT_EQ(both.kicks.size(), 2u);
  EXPECT_EQ(both.kicks[1].geometry.kick_leg, Side::kRight);
  EXPECT_NEAR(both.kicks[1].geometry.plant_in_kick.position.x(),
              -both.kicks[0].geometry.plant_in_kick.position.x(), 0.02);
  EXPECT_NEAR(both.kicks[1].geometry.plant_in_kick.position.y(),
              both.kicks[0].geometry.plant_in_kick.position.y(), 0.02);
}

// an embedded world with the learned kick's geometry measured on it (the kick's own foot)
struct KickOnWorld {
  skill::Skill kick = Kick();
  std::unique_ptr<sim::Simulator> world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  WalkParams walk = Normal();
  skill::Skill mirror;
  ApproachKicks kicks =
      MakeApproachKicks(kick, world->description(0), walk, false, &mirror, world.get());
};

TEST(Approach, AtTheIdealStartItPlantsAndKicksAsOnTheFixedSpot) {
  KickOnWorld k;
  sim::Simulator& world = *k.world;
  const WalkParams& walk = k.walk;
  const ApproachKicks& kicks = k.kicks;
  ApproachParams ap;
  ap.mode = StabilizeMode::kKeyframe;
  ApproachStart s;  // at the ideal start, no offset
  const ApproachResult r = RunApproach(world, kicks, ap, walk, s, 4.0);
  EXPECT_TRUE(r.success) << r.failure << ": " << r.detail;
  EXPECT_EQ(r.walk_s, 0);
  EXPECT_GT(r.distance_m, 4.0);
  EXPECT_GT(r.time_to_kick_s, 0);
}

// The behaviour cycle by cycle on another robot of a crowded world: robot 1 of three (the
// others standing by, each commanded before one shared step) walks to the ball, plants,
// stabilizes and kicks it toward the goal.
TEST(ApproachBehavior, ARobotOfACrowdWalksPlantsAndKicks) {
  KickOnWorld k;  // the geometry measured on a one-robot world
  const auto world = sim::MakeWorldFactory(sim::MakeScene(3, 0), {}, 1)();
  world->Reset();
  const ApproachParams ap =
      LoadApproachParams(std::string(KSOBI_DATA_DIR) + "/approach/learned_kick.json");
  std::vector<std::unique_ptr<WalkDriver>> drivers;
  for (int r = 0; r < 3; ++r) {
    WalkStart s;
    s.settle = 0;
    s.x = r == 1 ? -3.0 : -6.0;
    s.y = r == 1 ? -0.8 : (r == 0 ? 3 : -3);
    s.heading_deg = r == 2 ? 180 : 20;  // robot 2 is Right's
    if (r == 2) s.x = 6;
    drivers.push_back(std::make_unique<WalkDriver>(*world, r, k.walk, s));
  }
  const Vec3 ball(-1.5, 0, sim::kBallRadius);
  world->PlaceBall(ball);
  for (int i = 0; i < 50; ++i) {
    for (auto& d : drivers) d->Command(WalkRequest{});
    world->Step();
  }
  world->PlaceBall(ball);
  ApproachBehavior b(*world, 1, *drivers[1], k.kicks, ap, k.walk, ball, Vec2(15, 0), true);
  ApproachBehavior::Phase ph = ApproachBehavior::Phase::kWalk;
  bool planted = false, kicked = false;
  for (int i = 0; i < 2000 && ph != ApproachBehavior::Phase::kFailed; ++i) {
    ph = b.Command();
    drivers[0]->Command(WalkRequest{});
    drivers[2]->Command(WalkRequest{});
    world->Step();
    planted |= ph == ApproachBehavior::Phase::kPlant;
    if (ph == ApproachBehavior::Phase::kKick && b.kick_done()) {
      kicked = true;
      break;
    }
    ASSERT_FALSE(sim::Fallen(world->perception(1))) << "cycle " << i;
  }
  EXPECT_NE(ph, ApproachBehavior::Phase::kFailed) << b.failure() << ": " << b.detail();
  EXPECT_TRUE(planted);
  EXPECT_TRUE(kicked);
  for (int i = 0; i < 150; ++i) world->Step();  // the ball rolls on
  EXPECT_GT(world->perception(1).ball_pos.x() - ball.x(), 3.0);
  EXPECT_LT(std::abs(world->perception(1).ball_pos.y()), 2.0);
  EXPECT_LT((world->perception(0).torso_pos - Vec3(-6, 3, 0)).head<2>().norm(), 0.2);
}

TEST(Approach, TheOtherFootsKickIsTheMirrorImage) {
  // the approach's parameters are the left-footed kick's: the right-footed mirror the
  // approach offers uses them reflected, and its trial is the left one's mirror image
  const skill::Skill kick = Kick();
  const std::unique_ptr<sim::Simulator> world =
      sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  const WalkParams walk = Normal();
  skill::Skill mirror;
  const ApproachKicks both =
      MakeApproachKicks(kick, world->description(0), walk, true, &mirror, world.get());
  ASSERT_EQ(mirror.metadata.at("kicking_leg"), "right");
  ApproachParams ap;  // momentum, with sideways values that must be reflected
  ap.plant_right_m = 0.01;
  ap.plant_ccw_deg = 3;
  ap.com_left_m = 0.004;
  ap.box.left_m = 0.02;
  ap.box.ccw_deg = 4;
  const ApproachParams m = ForKickingLeg(ap, Side::kRight);
  EXPECT_EQ(m.plant_right_m, -0.01);
  EXPECT_EQ(m.plant_ccw_deg, -3);
  EXPECT_EQ(m.com_left_m, -0.004);
  EXPECT_EQ(m.box.right_m, 0.02);
  EXPECT_EQ(m.box.cw_deg, 4);
  EXPECT_EQ(ForKickingLeg(ap, Side::kLeft).plant_right_m, 0.01);
  ApproachResult r[2];
  ApproachStart s;
  s.offset.forward_m = -0.01;
  for (int k = 0; k < 2; ++k) {
    ApproachKicks one;
    one.kicks.push_back(both.kicks[k]);
    s.offset.right_m = k == 0 ? 0.005 : -0.005;  // the same start, reflected
    r[k] = RunApproach(*world, one, ap, walk, s, 3.0);
    EXPECT_TRUE(r[k].success) << k << " " << r[k].failure << ": " << r[k].detail;
  }
  EXPECT_EQ(r[1].kick_leg, Side::kRight);
  EXPECT_NEAR(r[1].distance_m, r[0].distance_m, 0.05 * r[0].distance_m);
  EXPECT_NEAR(r[1].ball_final.y(), -r[0].ball_final.y(), 0.1);
}

TEST(Approach, AKickThatScoresEndsAtTheGoalAndSucceeds) {
  // the ball 4 m before the goal line: the kick goes in, the game stops there (the server puts
  // the ball back on the centre spot), and the trial ends measured where the play stopped
  KickOnWorld k;
  ApproachParams ap;
  ap.mode = StabilizeMode::kKeyframe;
  ApproachStart s;
  s.ball = Vec3(sim::kFieldLength / 2 - 4, 0, sim::kBallRadius);
  const ApproachResult r = RunApproach(*k.world, k.kicks, ap, k.walk, s, 6.0);
  EXPECT_TRUE(r.goal) << r.failure << ": " << r.detail;
  EXPECT_TRUE(r.success) << r.failure << ": " << r.detail;  // though short of 6 m
  EXPECT_GT(r.distance_m, 3.5);
  EXPECT_LT(r.distance_m, 6.0);
  EXPECT_GT(r.ball_final.x(), sim::kFieldLength / 2 - 0.5);  // not the centre spot
}

TEST(Approach, InsideTheBoxItPlantsOutsideItWalks) {
  KickOnWorld k;
  sim::Simulator& world = *k.world;
  const WalkParams& walk = k.walk;
  const ApproachKicks& kicks = k.kicks;
  ApproachParams ap;
  ap.mode = StabilizeMode::kKeyframe;
  const Pose kick_world = KickFrame(Vec3(0, 0, sim::kBallRadius), 0);
  const Pose2 ideal = FieldPose(kick_world * IdealStart(kicks.kicks[0].geometry, ap, false));
  const Pose2 place = FieldPose(kick_world * IdealStart(kicks.kicks[0].geometry, ap, true));
  // placed where it settles at the ideal start, walking allowed: inside the box, it plants
  ApproachStart s;
  s.at_ideal = false;
  s.x = place.x;
  s.y = place.y;
  s.heading_deg = RadToDeg(place.heading);
  ApproachResult r = RunApproach(world, kicks, ap, walk, s, 0);
  EXPECT_EQ(r.walk_s, 0) << r.failure << " " << r.detail;
  EXPECT_NE(r.phase, "walk");
  // 0.4 m behind it: it walks, and plants only once inside the box
  s.x = ideal.x - 0.4;
  s.y = ideal.y + 0.1;
  r = RunApproach(world, kicks, ap, walk, s, 0);
  EXPECT_GT(r.walk_s, 0.5) << r.failure << " " << r.detail;
  EXPECT_NE(r.phase, "walk") << r.failure << " " << r.detail;
  EXPECT_TRUE(InBox(r.planted_from, ap.box))
      << r.planted_from.right_m << " " << r.planted_from.forward_m << " " << r.planted_from.ccw_deg;
}

TEST(Approach, APlantOutOfReachFailsByName) {
  KickOnWorld k;
  sim::Simulator& world = *k.world;
  const WalkParams& walk = k.walk;
  const ApproachKicks& kicks = k.kicks;
  ApproachParams ap;
  ApproachStart s;
  s.offset.right_m = -0.25;  // the kicking foot 25 cm left of its place: the plant cannot reach
  const ApproachResult r = RunApproach(world, kicks, ap, walk, s, 0);
  EXPECT_EQ(r.failure, "plant_unreachable") << r.detail;
  EXPECT_NE(r.detail.find("out of reach"), std::string::npos) << r.detail;
  EXPECT_FALSE(r.success);
}

TEST(ApproachExperiment, TheSameSeedGivesTheSameResultOnAnyThreads) {
  const skill::Skill kick = Kick();
  const auto make = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1);
  ApproachParams ap;
  ap.mode = StabilizeMode::kMomentum;
  ApproachRunConfig c;
  c.trials = 4;
  c.reference_trials = 2;
  c.seed = 7;
  c.threads = 1;
  const ApproachEvaluation a = RunBoxExperiment(make, kick, ap, Normal(), c);
  c.threads = 2;
  const ApproachEvaluation b = RunBoxExperiment(make, kick, ap, Normal(), c);
  EXPECT_EQ(ApproachEvaluationToJson(a, true).dump(), ApproachEvaluationToJson(b, true).dump());
  EXPECT_EQ(a.trials, 4);
  EXPECT_GT(a.reference_distance_m, 3);
  // the starts lie in the box
  for (const ApproachTrial& t : a.per_trial) {
    EXPECT_LE(std::abs(t.start.offset.right_m), c.box_m / 2);
    EXPECT_LE(std::abs(t.start.offset.forward_m), c.box_m / 2);
  }
  // another seed, other starts
  c.seed = 8;
  const ApproachEvaluation d = RunBoxExperiment(make, kick, ap, Normal(), c);
  EXPECT_NE(d.per_trial[0].start.offset.right_m, a.per_trial[0].start.offset.right_m);
}

TEST(ApproachExperiment, FromAnywhereTheShippedSetWalksRoundAndKicks) {
  // the shipped parameters from random places 0.5-5 m from a ball: most approaches end in a
  // kick of 80 % of the fixed-spot distance (or a goal), with either foot, and none beats
  // the time floor
  const skill::Skill kick = Kick();
  const auto make = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1);
  const ApproachParams ap =
      LoadApproachParams(std::string(KSOBI_DATA_DIR) + "/approach/learned_kick.json");
  ApproachRunConfig c;
  c.trials = 8;
  c.reference_trials = 3;
  c.seed = 5;
  c.threads = 2;
  const ApproachEvaluation e = RunAnywhere(make, kick, ap, Normal(), c);
  EXPECT_GE(e.successes, 6) << ApproachEvaluationToJson(e).dump();
  int right = 0;
  for (const ApproachTrial& t : e.per_trial) {
    EXPECT_FALSE(t.start.at_ideal);
    if (t.result.kick_leg == Side::kRight) ++right;
    if (t.result.success) {
      EXPECT_GT(t.result.walk_s, 0);
      EXPECT_GT(t.result.time_to_kick_s, t.result.time_floor_s);
      EXPECT_GT(t.result.time_floor_s, 0);
    }
  }
  EXPECT_GT(right, 0);  // the mirror is chosen where it is nearer
  EXPECT_LT(right, 8);
}

TEST(ApproachExperiment, SummaryCountsAndIntervals) {
  ApproachRunConfig c;
  std::vector<ApproachTrial> trials(4);
  trials[0].result.success = true;
  trials[0].result.distance_m = 6;
  trials[0].result.time_to_kick_s = 4;
  trials[0].result.time_floor_s = 2.5;
  trials[0].result.goal = true;
  trials[0].result.angle_error_deg = 2;
  trials[1].result.failure = "fell";
  trials[2].result.failure = "short_kick";
  trials[2].result.distance_m = 2;
  trials[2].result.angle_error_deg = 4;
  trials[3].result.failure = "plant_unreachable";
  const ApproachEvaluation e = Summarize("box", ApproachParams{}, c, 7.0, trials);
  EXPECT_EQ(e.successes, 1);
  EXPECT_DOUBLE_EQ(e.success.rate, 0.25);
  EXPECT_LT(e.success.lo, 0.25);
  EXPECT_GT(e.success.hi, 0.25);
  EXPECT_EQ(e.failures.at("fell"), 1);
  EXPECT_EQ(e.failures.at("short_kick"), 1);
  EXPECT_EQ(e.failures.at("plant_unreachable"), 1);
  EXPECT_DOUBLE_EQ(e.mean_distance_m, 4);  // the two that kicked
  EXPECT_DOUBLE_EQ(e.mean_angle_error_deg, 3);
  EXPECT_DOUBLE_EQ(e.mean_time_to_kick_s, 4);
  EXPECT_DOUBLE_EQ(e.mean_time_floor_s, 2.5);
  EXPECT_EQ(e.goals, 1);
  EXPECT_DOUBLE_EQ(e.fall_rate, 0.25);
  EXPECT_DOUBLE_EQ(e.min_distance_m, 0.8 * 7.0);
  const nlohmann::json j = ApproachEvaluationToJson(e);
  for (const char* k :
       {"success_rate", "ci95", "trials", "failures", "mean_distance_m", "mean_time_to_kick_s",
        "mean_angle_error_deg", "fall_rate", "goals", "time_floor_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  // the fitness: a success beats a short kick beats a failure
  EXPECT_GT(ApproachFitness(trials[0].result, 7, false), 1);
  EXPECT_GT(ApproachFitness(trials[2].result, 7, false), 0);
  EXPECT_LT(ApproachFitness(trials[2].result, 7, false), 0.5);
  EXPECT_EQ(ApproachFitness(trials[1].result, 7, false), 0);
}

}  // namespace
}  // namespace ksobi::behavior
