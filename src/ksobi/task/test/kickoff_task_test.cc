#include "ksobi/task/kickoff_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/referee.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::task {
namespace {

skill::Skill Shipped(const std::string& file) {
  return skill::LoadSkill(std::string(KSOBI_DATA_DIR) + "/skills/" + file);
}

// the two players' world, no opponents
struct PlayersWorld {
  std::shared_ptr<const sim::WorldModel> model = sim::WorldModel::Create(KickoffScene(nullptr));
  sim::MujocoWorld world{model, 1};
  skill::Skill stand = Shipped("stand.json");  ///< never touches the ball
};

Vec3 Ground(double x, double y) { return Vec3(x, y, sim::kBallRadius); }

// drives a two-agent referee (the task's rules) and the judge with scripted cycles
struct Script {
  explicit Script(KickoffTaskConfig c = {}, int kick_keyframe = 5)
      : config(c), judge(config, kick_keyframe, Ground(0, 0)) {
    sim::RefereeConfig rc;
    rc.kickoff_rules_min_agents = 2;
    rc.second_touch_allows_goal = !c.server_rule;
    ref = sim::Referee(rc);
    ref.KickOff(sim::Team::kLeft);
  }
  // one cycle: the ball moves to `next`; touches by toucher / kicker
  bool Step(const Vec3& next, bool toucher = false, bool kicker = false, int kicker_keyframe = 10) {
    std::vector<sim::Touch> touches;
    if (toucher) touches.push_back({kToucher, sim::Team::kLeft});
    if (kicker) touches.push_back({kKicker, sim::Team::kLeft});
    const sim::RefereeOutput out = ref.Update(sim::kCycle, ball, next, touches, 2);
    ball = out.place_ball ? *out.place_ball : next;
    KickoffCycle c;
    c.touch[kToucher] = toucher;
    c.touch[kKicker] = kicker;
    c.kicker_keyframe = kicker_keyframe;
    c.skills_done = true;
    c.ball = ball;
    c.mode = ref.play_mode();
    return judge.Observe(c);
  }
  // a kick from the ball's position to (x, 0): up over 0.5 m for the first 60 % of the way
  void Fly(double x, int cycles) {
    const Vec3 from = ball;
    for (int i = 1; i <= cycles; ++i) {
      const double f = static_cast<double>(i) / cycles;
      const double h = f < 0.6 ? 1.6 * std::sin(M_PI * f / 0.6) : 0.0;
      if (Step(Vec3(from.x() + f * (x - from.x()), 0, sim::kBallRadius + h))) return;
    }
  }
  KickoffTaskConfig config;
  KickoffJudge judge;
  sim::Referee ref;
  Vec3 ball = Ground(0, 0);
};

TEST(KickoffJudge, KickerFirstScoresNoGoalAndFails) {
  KickoffTaskConfig c;
  c.stop_on_failure = false;  // follow the ball to the goal line
  Script s(c);
  s.Step(Ground(0.01, 0), false, true);  // the kicker takes the kick-off alone
  s.Fly(15.3, 60);
  const KickoffResult r = s.judge.Finish(false);
  EXPECT_EQ(r.failure, KickoffFailure::kWrongOrder);
  EXPECT_EQ(r.first_touch_robot, kKicker);
  EXPECT_FALSE(r.goal);
  EXPECT_TRUE(r.goal_disallowed);
  EXPECT_EQ(KickoffFitness({}, r), -1.0);
}

TEST(KickoffJudge, ToucherTouchingTwiceFails) {
  Script s;
  s.Step(Ground(0.005, 0), true);
  s.Step(Ground(0.01, 0));
  s.Step(Ground(0.015, 0));
  const bool over = s.Step(Ground(0.02, 0), true);  // a second, separate contact
  EXPECT_TRUE(over);
  const KickoffResult r = s.judge.Finish(false);
  EXPECT_EQ(r.failure, KickoffFailure::kTouchedTwice);
  EXPECT_EQ(r.failed_robot, kToucher);
  EXPECT_EQ(KickoffFitness({}, r), -1.0);
}

TEST(KickoffJudge, OneLongContactIsOneTouch) {
  Script s;
  for (int i = 0; i < 4; ++i) s.Step(Ground(0.005 * i, 0), true);
  EXPECT_EQ(s.judge.result().toucher_touches, 1);
  EXPECT_EQ(s.judge.result().failure, KickoffFailure::kNone);
}

TEST(KickoffJudge, MissedTouchesFail) {
  Script none;
  for (int i = 0; i < 10; ++i) none.Step(Ground(0, 0));
  EXPECT_EQ(none.judge.Finish(false).failure, KickoffFailure::kToucherMissed);

  Script only_toucher;
  only_toucher.Step(Ground(0.01, 0), true);
  for (int i = 0; i < 10; ++i) only_toucher.Step(Ground(0.01, 0));
  const KickoffResult r = only_toucher.judge.Finish(false);
  EXPECT_EQ(r.failure, KickoffFailure::kKickerMissed);
  EXPECT_EQ(KickoffFitness({}, r), -1.0);
}

// toucher_min_move: a graze that moves the ball 5 mm counts only without the margin
TEST(KickoffJudge, AGrazeUnderTheToucherMinMoveIsAMiss) {
  auto run = [](double min_move) {
    KickoffTaskConfig c;
    c.toucher_min_move = min_move;
    Script s(c);
    s.Step(Ground(0.005, 0), true);  // the graze
    for (int i = 0; i < 5; ++i) s.Step(Ground(0.005, 0));
    s.Step(Ground(0.05, 0), false, true);  // the kick
    return s.judge.result();
  };
  EXPECT_EQ(run(0).failure, KickoffFailure::kNone);
  const KickoffResult r = run(0.03);
  EXPECT_EQ(r.failure, KickoffFailure::kToucherMissed);
  EXPECT_EQ(r.failed_robot, kToucher);
  EXPECT_NE(r.detail.find("toucher_min_move"), std::string::npos) << r.detail;
  EXPECT_EQ(run(0.004).failure, KickoffFailure::kNone);
  KickoffTaskConfig bad;
  bad.toucher_min_move = -0.1;
  EXPECT_NE(bad.Validate().find("toucher_min_move"), std::string::npos);
}

TEST(KickoffJudge, KickerTouchBeforeKickKeyframeRanIntoBall) {
  Script s(KickoffTaskConfig{}, 5);
  s.Step(Ground(0.01, 0), true);
  s.Step(Ground(0.02, 0));
  s.Step(Ground(0.03, 0), false, true, 3);
  EXPECT_EQ(s.judge.Finish(false).failure, KickoffFailure::kRanIntoBall);
}

TEST(KickoffJudge, CorrectSequenceGetsTheFormula) {
  Script s;
  s.Step(Ground(0.01, 0), true);
  for (int i = 0; i < 20; ++i) s.Step(Ground(0.02, 0));
  s.Step(Ground(0.03, 0), false, true);
  s.Fly(8.0, 100);
  for (int i = 0; i < 40; ++i) s.Step(Ground(8.0, 0));  // at rest
  const KickoffResult r = s.judge.Finish(true);
  ASSERT_EQ(r.failure, KickoffFailure::kNone) << r.detail;
  EXPECT_EQ(r.end, "ball_stopped");
  EXPECT_FALSE(r.goal);
  EXPECT_NEAR(r.ball_final.x(), 8.0, 1e-9);
  // the ball is above 0.5 m over most of the first 60 % of the flight
  EXPECT_GT(r.air_distance, 3.0);
  EXPECT_LT(r.air_distance, 4.9);
  EXPECT_NEAR(r.air_distance, AirDistance(r.trajectory, 0.5), 1e-12);
  EXPECT_NEAR(KickoffFitness({}, r), 100.0 + 8.0 + 2.0 * r.air_distance, 1e-9);
  KickoffFitnessConfig bonus;
  bonus.goal_bonus = 50;
  EXPECT_EQ(KickoffFitness(bonus, r), KickoffFitness({}, r));  // no goal, no bonus
  EXPECT_LT(r.toucher_touch_time, r.kicker_touch_time);
}

TEST(KickoffJudge, LegalGoalIsTimed) {
  Script s;
  for (int i = 0; i < 10; ++i) s.Step(Ground(0, 0));
  s.Step(Ground(0.01, 0), true);  // first touch at 0.22 s
  for (int i = 0; i < 9; ++i) s.Step(Ground(0.02, 0));
  s.Step(Ground(0.03, 0), false, true);  // kick at 0.42 s
  s.Fly(15.3, 75);
  const KickoffResult r = s.judge.Finish(false);
  ASSERT_EQ(r.failure, KickoffFailure::kNone) << r.detail;
  EXPECT_TRUE(r.goal);
  EXPECT_EQ(r.end, "goal");
  EXPECT_GT(r.ball_final.x(), sim::kHalfLength);
  EXPECT_NEAR(r.time_touch_to_goal, r.time_to_goal - 0.22, 1e-9);
  EXPECT_GT(r.time_to_goal, 1.5);
  EXPECT_EQ(s.ref.score_left(), 1);
  KickoffFitnessConfig bonus;
  bonus.goal_bonus = 50;
  EXPECT_NEAR(KickoffFitness(bonus, r), KickoffFitness({}, r) + 50, 1e-9);
  // the time weight charges each second from the first touch to the goal
  bonus.goal_time_weight = 4;
  EXPECT_NEAR(KickoffFitness(bonus, r), KickoffFitness({}, r) + 50 - 4 * r.time_touch_to_goal,
              1e-9);
  KickoffResult failed = r;
  failed.failure = KickoffFailure::kFell;
  EXPECT_EQ(KickoffFitness(bonus, failed), -1.0);
}

TEST(KickoffJudge, ServerRuleDisallowsTheTwoTouchGoal) {
  KickoffTaskConfig c;
  c.server_rule = true;
  Script s(c);
  s.Step(Ground(0.01, 0), true);
  s.Step(Ground(0.02, 0));
  s.Step(Ground(0.03, 0), false, true);
  s.Fly(15.3, 60);
  const KickoffResult r = s.judge.Finish(false);
  EXPECT_FALSE(r.goal);
  EXPECT_TRUE(r.goal_disallowed);
}

TEST(KickoffTask, RealEpisodeWithTheShippedSkills) {
  PlayersWorld pw;
  sim::MujocoWorld& world = pw.world;
  const skill::Skill toucher = Shipped("kickoff_toucher.json");
  const skill::Skill kicker = Shipped("kickoff_kicker.json");
  KickoffPlayers p;
  p.toucher = &toucher;
  p.toucher_start = SkillStartPose(toucher);
  p.kicker = &kicker;
  p.kicker_start = SkillStartPose(kicker);
  const KickoffTask task({});
  const KickoffResult a = task.RunTrial(world, p, nullptr, 7);
  const KickoffResult b = task.RunTrial(world, p, nullptr, 7);
  EXPECT_EQ(a.failure, b.failure);  // deterministic in the seed
  EXPECT_EQ(a.ball_final, b.ball_final);
  EXPECT_GT(a.duration, 0.0);
  if (a.failure == KickoffFailure::kNone) {
    EXPECT_LT(a.toucher_touch_time, a.kicker_touch_time);
    EXPECT_GE(KickoffFitness({}, a), 100.0);
  }
}

TEST(KickoffTask, ANegativeDelayStartsAPlayerBeforeTheKickOff) {
  PlayersWorld pw;
  sim::MujocoWorld& world = pw.world;
  const skill::Skill& stand = pw.stand;
  const skill::Skill kick = Shipped("kick_short_left.json");
  const KickoffTask task({});
  // the short kick as one player, the stand (which never touches) as the other, far away;
  // returns the kick's touch time from the kick-off, its delay 0 and -0.5 s
  auto touch_times = [&](bool kick_is_kicker, KickoffResult* early) {
    KickoffPlayers p;
    p.toucher = kick_is_kicker ? &stand : &kick;
    p.kicker = kick_is_kicker ? &kick : &stand;
    p.toucher_start = kick_is_kicker ? StartPose{-0.3, 0.8, 0} : SkillStartPose(kick);
    p.kicker_start = kick_is_kicker ? SkillStartPose(kick) : StartPose{-0.3, -0.8, 0};
    double& delay = kick_is_kicker ? p.kicker_delay : p.toucher_delay;
    const KickoffResult a = task.RunTrial(world, p, nullptr, 3);
    delay = -0.5;
    *early = task.RunTrial(world, p, nullptr, 3);
    const double ta = kick_is_kicker ? a.kicker_touch_time : a.toucher_touch_time;
    const double tb = kick_is_kicker ? early->kicker_touch_time : early->toucher_touch_time;
    EXPECT_GT(ta, 0.5) << a.detail;
    EXPECT_GT(tb, 0) << early->detail;
    return ta - tb;
  };
  // times count from the kick-off: the early player reaches the ball half a second sooner
  KickoffResult early;
  EXPECT_NEAR(touch_times(true, &early), 0.5, 0.1);
  EXPECT_EQ(early.failure, KickoffFailure::kWrongOrder);  // the kicker touched first
  EXPECT_NEAR(touch_times(false, &early), 0.5, 0.1);
  // so early that the kick reaches the ball in BeforeKickOff: the ball is not in play yet
  KickoffPlayers p;
  p.toucher = &stand;
  p.toucher_start = {-0.3, 0.8, 0};
  p.kicker = &kick;
  p.kicker_start = SkillStartPose(kick);
  p.kicker_delay = -3;
  EXPECT_EQ(task.RunTrial(world, p, nullptr, 3).failure, KickoffFailure::kRanIntoBall);
}

// The server pushes a kick-off-team player out of the opponent half in BeforeKickOff
// (domain notes 7.3), so a start with the torso at x >= 0 fails before the kick-off.
TEST(KickoffTask, APlayerInTheOpponentHalfBeforeTheKickOffFails) {
  PlayersWorld pw;
  KickoffPlayers p;
  p.toucher = &pw.stand;
  p.kicker = &pw.stand;
  p.kicker_start = {-0.5, -0.8, 0};
  KickoffTaskConfig c;
  c.noise = {0, 0, 0};  // exact start poses
  const KickoffTask task(c);
  p.toucher_start = {0.05, 0.5, 0};
  KickoffResult r = task.RunTrial(pw.world, p, nullptr, 3);
  EXPECT_EQ(r.failure, KickoffFailure::kOpponentHalf) << r.detail;
  EXPECT_EQ(r.failed_robot, kToucher);
  EXPECT_NE(r.detail.find("opponent half"), std::string::npos) << r.detail;
  EXPECT_EQ(KickoffFitness({}, r), -1.0);
  // just behind the halfway line the same player only fails for never touching the ball
  p.toucher_start = {-0.05, 0.5, 0};
  r = task.RunTrial(pw.world, p, nullptr, 3);
  EXPECT_NE(r.failure, KickoffFailure::kOpponentHalf) << r.detail;
  // with a margin the same start is already too close to the line
  KickoffTaskConfig m = c;
  m.halfway_margin = 0.1;
  EXPECT_EQ(KickoffTask(m).RunTrial(pw.world, p, nullptr, 3).failure,
            KickoffFailure::kOpponentHalf);
  p.toucher_start = {-0.5, 0.5, 0};
  p.kicker_start = {0.3, -0.8, 0};
  r = task.RunTrial(pw.world, p, nullptr, 3);
  EXPECT_EQ(r.failure, KickoffFailure::kOpponentHalf) << r.detail;
  EXPECT_EQ(r.failed_robot, kKicker);
}

// A placed robot drops onto its feet and rocks; after the task's settle it stands still,
// so when a player starts no longer changes what its skill does (it does with a short settle:
// 1 s with the velocity-servo motor before the calibration).
TEST(KickoffTask, AfterTheSettleAPlayerStartsFromRest) {
  PlayersWorld pw;
  const skill::Skill toucher = Shipped("toucher.json");
  KickoffPlayers p;
  p.toucher = &toucher;
  p.toucher_start = SkillStartPose(toucher);
  p.kicker = &pw.stand;
  p.kicker_start = {-1.0, -0.8, 0};
  const KickoffTask task({});
  ASSERT_GE(task.config().settle, 2.5);
  auto run = [&](double delay) {
    p.toucher_delay = delay;
    return task.RunTrial(pw.world, p, nullptr, 5);
  };
  const KickoffResult a = run(0), later = run(0.4), early = run(-0.3);
  ASSERT_GT(a.toucher_touch_time, 0) << a.detail;
  EXPECT_NEAR(later.toucher_touch_time - a.toucher_touch_time, 0.4, 0.021);
  EXPECT_NEAR(a.toucher_touch_time - early.toucher_touch_time, 0.3, 0.021);
  EXPECT_NEAR((later.ball_final - a.ball_final).norm(), 0.0, 0.005);
  EXPECT_NEAR((early.ball_final - a.ball_final).norm(), 0.0, 0.005);
  // the same start with a 1 s settle catches the robot mid-rock on the velocity-servo motor of
  // before the calibration (the constraint motor is at rest within 0.1 s): a different touch
  sim::SceneConfig servo = KickoffScene(nullptr);
  ASSERT_EQ(sim::ApplyPhysicsSettings(&servo.physics, sim::PreCalibrationPhysicsSettings()), "");
  sim::MujocoWorld rocking_world(sim::WorldModel::Create(servo), 1);
  KickoffTaskConfig short_settle;
  short_settle.settle = 1.0;
  const KickoffTask rocking(short_settle);
  p.toucher_delay = 0;
  const KickoffResult r1 = rocking.RunTrial(rocking_world, p, nullptr, 5);
  p.toucher_delay = 0.4;
  const KickoffResult r2 = rocking.RunTrial(rocking_world, p, nullptr, 5);
  EXPECT_TRUE(r1.failure != r2.failure || (r1.ball_final - r2.ball_final).norm() > 0.005 ||
              std::abs(r2.toucher_touch_time - r1.toucher_touch_time - 0.4) > 0.021);
}

TEST(KickoffTask, InvalidSkillIsRejectedWithoutSimulating) {
  PlayersWorld pw;
  sim::MujocoWorld& world = pw.world;
  skill::Skill bad;
  bad.keyframes.resize(1);
  bad.keyframes[0].Set(robot::kLle4, 500.0);  // beyond the knee's range
  KickoffPlayers p;
  p.toucher = &bad;
  p.kicker = &bad;
  const KickoffResult r = KickoffTask({}).RunTrial(world, p, nullptr, 1);
  EXPECT_EQ(r.failure, KickoffFailure::kInvalid);
  EXPECT_NE(r.detail.find("toucher"), std::string::npos);
}

}  // namespace
}  // namespace ksobi::task
