#include "ksobi/task/kick_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/evaluate.h"

namespace ksobi::task {
namespace {

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

struct Fixture : ::testing::Test {
  std::shared_ptr<const sim::WorldModel> model = sim::WorldModel::Create(sim::MakeScene(1));
  sim::MujocoWorld world{model, 1};
  KickTaskConfig config;
  FitnessConfig initial;
  WorldFactory factory = [m = model] { return std::make_unique<sim::MujocoWorld>(m, 1); };
  KickResult Run(const skill::Skill& s, const StartPose& p, uint64_t seed = 1) {
    return KickTask(config).RunTrial(world, s, p, seed);
  }
};

TEST_F(Fixture, StandingStillDoesNotFail) {
  const skill::Skill s = skill::LoadSkill(Data("stand.json"));
  const KickResult r = Run(s, {-0.3, 0, 0});
  EXPECT_EQ(r.failure, Failure::kNone) << r.detail;
  EXPECT_NEAR(Fitness(initial, r), r.ball_final.x(), 1e-12);
  EXPECT_NEAR(r.ball_final.x(), r.ball_start.x(), 0.01);
  EXPECT_FALSE(r.touched);
}

TEST_F(Fixture, AKickGetsItsFinalX) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  const KickResult r = Run(s, SkillStartPose(s));
  EXPECT_EQ(r.failure, Failure::kNone) << r.detail;
  EXPECT_GT(r.ball_final.x(), 1.5);
  EXPECT_DOUBLE_EQ(Fitness(initial, r), r.ball_final.x());
  EXPECT_TRUE(r.touched);
  EXPECT_EQ(r.first_touch_keyframe, 3);  // the swing
  EXPECT_LT(r.angle_offset_deg, 15);
  EXPECT_DOUBLE_EQ(r.air_distance, 0);  // a ground kick
  EXPECT_FALSE(r.trajectory.empty());
}

TEST_F(Fixture, AKickFromAnotherSpotIsMeasuredFromThatSpot) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  const KickResult centre = Run(s, SkillStartPose(s));
  ASSERT_EQ(centre.failure, Failure::kNone) << centre.detail;
  config.ball_x = -10;
  const KickResult r = Run(s, SkillStartPose(s));
  ASSERT_EQ(r.failure, Failure::kNone) << r.detail;
  EXPECT_NEAR(r.ball_start.x(), -10, config.noise.ball_xy + 1e-12);
  EXPECT_DOUBLE_EQ(r.spot_x, -10);
  EXPECT_DOUBLE_EQ(Fitness(initial, r), r.ball_final.x() + 10);
  // the same kick, 10 m further back: the same distance (the same noise, the same physics)
  EXPECT_NEAR(Fitness(initial, r), Fitness(initial, centre), 0.05 * Fitness(initial, centre));
  const Evaluation e =
      EvaluateSkill(factory, KickTask(config), initial, s, SkillStartPose(s), 2, 3, 1);
  EXPECT_NEAR(e.distance, e.ball_x + 10, 1e-9);
  config.ball_x = 14.5;
  EXPECT_NE(config.Validate(), "");
  config.ball_x = std::nan("");
  EXPECT_NE(config.Validate(), "");
}

// A kick that scores ends as the game stops, the ball measured at the goal line (the world puts
// it back on the centre spot after a goal, as rcssserver3d does).
TEST_F(Fixture, AKickThatScoresEndsWhereTheGameStops) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  config.ball_x = 14;
  const KickResult r = Run(s, SkillStartPose(s));
  EXPECT_EQ(r.failure, Failure::kNone) << r.detail;
  EXPECT_TRUE(r.play_stopped);
  EXPECT_TRUE(r.goal);
  EXPECT_GT(r.ball_final.x(), sim::kFieldLength / 2);
  EXPECT_LT(r.ball_final.x(), sim::kFieldLength / 2 + 0.5);
  EXPECT_TRUE(r.goal_path);
  // from the centre the same kick stops on the field: play goes on
  config.ball_x = 0;
  const KickResult c = Run(s, SkillStartPose(s));
  EXPECT_FALSE(c.play_stopped);
  EXPECT_FALSE(c.goal);
}

// The judge on hand-made cycles: a kick-off goes on, the ball out ends the trial without a goal.
TEST(KickJudge, EndsAtAStopOfPlayAndCountsOnlyAGoalForTheAttacker) {
  skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  KickTaskConfig c;
  const Vec3 ball(0, 0, sim::kBallRadius);
  for (const auto& [mode, goal] :
       {std::pair{sim::PlayMode::kKickInRight, false}, std::pair{sim::PlayMode::kGoalLeft, true},
        std::pair{sim::PlayMode::kGoalRight, false}}) {
    KickResult r;
    KickJudge judge(c, s, ball, true, &r);
    sim::Perception p;
    p.torso_pos = Vec3(-0.2, 0, 0.35);
    p.ball_pos = ball;
    p.play_mode = sim::PlayMode::kKickOffLeft;
    EXPECT_FALSE(judge.Observe(p, 0, 0, false));
    p.play_mode = sim::PlayMode::kPlayOn;
    p.ball_pos.x() = 1;
    EXPECT_FALSE(judge.Observe(p, 1, 0, false));
    EXPECT_FALSE(r.play_stopped);
    p.play_mode = mode;
    EXPECT_TRUE(judge.Observe(p, 2, 0, false));
    EXPECT_TRUE(r.play_stopped);
    EXPECT_EQ(r.goal, goal) << sim::PlayModeName(mode);
    EXPECT_EQ(r.failure, Failure::kNone) << r.detail;
  }
}

TEST_F(Fixture, WalkingIntoTheBallIsARanIntoBallFailure) {
  skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  // the swing (keyframe 3) hits the ball, but the kick is declared to be keyframe 5
  s.metadata[skill::kMetaKickKeyframe] = "5";
  const KickResult r = Run(s, SkillStartPose(s));
  EXPECT_EQ(r.failure, Failure::kRanIntoBall) << r.detail;
  EXPECT_DOUBLE_EQ(Fitness(initial, r), -1);
  // placed on top of the ball: touched while settling
  const KickResult close = Run(skill::LoadSkill(Data("stand.json")), {-0.12, -0.055, 0});
  EXPECT_EQ(close.failure, Failure::kRanIntoBall) << close.detail;
}

TEST_F(Fixture, KickingBackwardFails) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  // facing -x behind the ball: the same kick sends it backward
  const KickResult r = Run(s, {0.17, 0.055, 180});
  EXPECT_EQ(r.failure, Failure::kKickedBackward) << r.detail;
  EXPECT_DOUBLE_EQ(Fitness(initial, r), -1);
}

// The world has no preferred horizontal direction (MuJoCo's elliptic friction cones; the
// pyramidal ones made a kick fall or change direction when the whole scene was turned).
TEST_F(Fixture, TurningTheWholeSceneTurnsTheKick) {
  const skill::Skill s = skill::LoadSkill(Data("teacher_kick.xml"));
  config.noise = NoiseConfig{0, 0, 0};
  config.slot_executor = true;
  const StartPose p = SkillStartPose(s);
  const KickResult r0 = Run(s, p);
  ASSERT_EQ(r0.failure, Failure::kNone) << r0.detail;
  const double dist0 = (r0.ball_final - r0.ball_start).head<2>().norm();
  ASSERT_GT(dist0, 4.0);
  for (double turn : {30.0, 90.0}) {
    const double t = turn * M_PI / 180;
    // the target turns with the scene, so the kick is judged in the turned frame
    config.target_x = 15 * std::cos(t);
    config.target_y = 15 * std::sin(t);
    const StartPose q{p.dx * std::cos(t) - p.dy * std::sin(t),
                      p.dx * std::sin(t) + p.dy * std::cos(t), p.yaw + turn};
    const KickResult r = Run(s, q);
    ASSERT_EQ(r.failure, Failure::kNone) << turn << ": " << r.detail;
    EXPECT_NEAR((r.ball_final - r.ball_start).head<2>().norm(), dist0, 0.05 * dist0) << turn;
    EXPECT_NEAR(r.angle_offset_deg, r0.angle_offset_deg, 0.5) << turn;
  }
}

TEST_F(Fixture, ASkillThatFallsFails) {
  skill::Skill s = skill::LoadSkill(Data("stand.json"));
  // leaning far forward on the ankles topples the robot
  skill::Keyframe lean;
  lean.Set(robot::kLle5, -40);
  lean.Set(robot::kRle5, -40);
  lean.Set(robot::kLle3, 40);
  lean.Set(robot::kRle3, 40);
  lean.hold = 0.5;
  s.keyframes.push_back(lean);
  const KickResult r = Run(s, {-0.5, 0, 0});
  EXPECT_EQ(r.failure, Failure::kFell) << r.detail;
  EXPECT_DOUBLE_EQ(Fitness(initial, r), -1);
}

TEST_F(Fixture, SameSeedSameScoreDifferentSeedsDifferentStarts) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  const KickResult a = Run(s, SkillStartPose(s), 7), b = Run(s, SkillStartPose(s), 7),
                   c = Run(s, SkillStartPose(s), 8);
  EXPECT_EQ(a.ball_final, b.ball_final);
  EXPECT_EQ(a.start.dx, b.start.dx);
  EXPECT_NE(a.start.dx, c.start.dx);
  EXPECT_NE(a.ball_start.x(), c.ball_start.x());
  EXPECT_LE(std::abs(a.start.dx - SkillStartPose(s).dx), config.noise.start_xy);
}

TEST_F(Fixture, InvalidCandidatesAreNotSimulated) {
  skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  s.keyframes[2].joints[robot::kLle3].angle = std::nan("");
  const KickResult r = Run(s, SkillStartPose(s));
  EXPECT_EQ(r.failure, Failure::kInvalid);
  EXPECT_EQ(r.detail, "keyframe 2, joint lle3: angle is not a number");
}

TEST_F(Fixture, TrialsAreIndependentOfTheThreadCount) {
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  const KickTask task(config);
  const Evaluation one = EvaluateSkill(factory, task, initial, s, SkillStartPose(s), 4, 3, 1);
  const Evaluation two = EvaluateSkill(factory, task, initial, s, SkillStartPose(s), 4, 3, 2);
  ASSERT_EQ(one.trials, 4);
  EXPECT_EQ(one.fitness, two.fitness);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(one.per_trial[i].fitness, two.per_trial[i].fitness);
  EXPECT_NE(one.per_trial[0].fitness, one.per_trial[1].fitness);  // noise differs per trial
  EXPECT_GT(one.fitness, 1.0);
}

}  // namespace
}  // namespace ksobi::task
