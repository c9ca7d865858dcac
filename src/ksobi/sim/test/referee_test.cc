#include "ksobi/sim/referee.h"
#include "ksobi/sim/perception.h"

#include <gtest/gtest.h>

#include <optional>

#include <algorithm>
#include <array>
#include <string_view>

#include "ksobi/sim/field.h"

namespace ksobi::sim {
namespace {

constexpr double kDt = kCycle;

Vec3 Ground(double x, double y) { return Vec3(x, y, kBallRadius); }

bool Has(const RefereeOutput& out, RefereeEvent e) {
  return std::find(out.events.begin(), out.events.end(), e) != out.events.end();
}

// drives a referee with a ball the test moves by hand; applies place_ball like a world
struct Game {
  explicit Game(int num_agents = 1, RefereeConfig config = {}) : ref(config), agents(num_agents) {}

  RefereeOutput Step(const Vec3& next, const std::vector<Touch>& touches = {}) {
    const Vec3 prev = ball;
    ball = next;
    RefereeOutput out = ref.Update(kDt, prev, ball, touches, agents);
    if (out.place_ball) ball = *out.place_ball;
    return out;
  }
  RefereeOutput Stay(const std::vector<Touch>& touches = {}) { return Step(ball, touches); }

  Referee ref;
  int agents;
  Vec3 ball = Ground(0, 0);
};

const Touch kLeft0{0, Team::kLeft};
const Touch kLeft1{1, Team::kLeft};
const Touch kRight2{2, Team::kRight};

TEST(PlayModeNames, RoundTripAll21) {
  constexpr std::array<std::string_view, kNumPlayModes> kExpected = {
      "BeforeKickOff",
      "KickOff_Left",
      "KickOff_Right",
      "PlayOn",
      "KickIn_Left",
      "KickIn_Right",
      "corner_kick_left",
      "corner_kick_right",
      "goal_kick_left",
      "goal_kick_right",
      "offside_left",
      "offside_right",
      "GameOver",
      "Goal_Left",
      "Goal_Right",
      "free_kick_left",
      "free_kick_right",
      "direct_free_kick_left",
      "direct_free_kick_right",
      "pass_left",
      "pass_right",
  };
  for (int i = 0; i < kNumPlayModes; ++i) {
    const PlayMode m = static_cast<PlayMode>(i);
    EXPECT_EQ(PlayModeName(m), kExpected[i]) << i;
    const auto back = PlayModeFromName(kExpected[i]);
    ASSERT_TRUE(back.has_value()) << kExpected[i];
    EXPECT_EQ(*back, m);
  }
  EXPECT_EQ(PlayModeName(PlayMode::kCornerKickRight), "corner_kick_right");
  EXPECT_FALSE(PlayModeFromName("playon").has_value());
  EXPECT_FALSE(PlayModeFromName("").has_value());
  EXPECT_FALSE(PlayModeFromName("KickOff_left").has_value());
}

TEST(Referee, InitialStateAndBallHeldBeforeKickOff) {
  Game g;
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_EQ(g.ref.half(), 1);
  EXPECT_EQ(g.ref.last_touch_robot(), -1);
  for (int i = 0; i < 100; ++i) {
    const RefereeOutput out = g.Step(Ground(1.0, 2.0), {kLeft0});
    ASSERT_TRUE(out.place_ball.has_value());
    EXPECT_TRUE(out.place_ball->isApprox(Vec3(0, 0, 0.042)));
  }
  EXPECT_EQ(g.ref.game_time(), 0.0);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_NEAR(g.ref.mode_time(), 2.0, 1e-9);
  // touches are not tracked before the kick-off
  EXPECT_EQ(g.ref.last_touch_robot(), -1);
}

TEST(Referee, GameTimeRunsInKickOffAndPlayOn) {
  Game g;
  g.ref.KickOff(Team::kLeft);
  for (int i = 0; i < 10; ++i) g.Stay();
  EXPECT_NEAR(g.ref.game_time(), 0.2, 1e-9);
  EXPECT_NEAR(g.ref.mode_time(), 0.2, 1e-9);
  g.Stay({kLeft0});
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_NEAR(g.ref.mode_time(), 0.0, 1e-12);
  for (int i = 0; i < 10; ++i) g.Stay();
  EXPECT_NEAR(g.ref.game_time(), 0.42, 1e-9);
  EXPECT_NEAR(g.ref.mode_time(), 0.2, 1e-9);
}

TEST(Referee, KickOffFirstTouchSwitchesToPlayOn) {
  Game g;
  g.ref.KickOff(Team::kRight);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
  RefereeOutput out = g.Stay();
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(out.events.empty());
  out = g.Stay({kRight2});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0], RefereeEvent::kPlayOn);
  EXPECT_EQ(g.ref.set_piece_taker(), 2);
  EXPECT_EQ(g.ref.last_touch_robot(), 2);
  EXPECT_EQ(g.ref.last_touch_team(), Team::kRight);
}

TEST(Referee, KickOffDropBallAfter15s) {
  Game g;
  g.ref.KickOff(Team::kLeft);
  for (int i = 0; i < 749; ++i) {
    const RefereeOutput out = g.Stay();
    ASSERT_FALSE(Has(out, RefereeEvent::kDropBall)) << i;
  }
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffLeft);
  const RefereeOutput out = g.Stay();  // cycle 750 = 15 s
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(Has(out, RefereeEvent::kDropBall));
  EXPECT_FALSE(out.place_ball.has_value());  // the ball stays
  EXPECT_NEAR(g.ref.game_time(), 15.0, 1e-6);
}

TEST(Referee, CoinTossAndSecondHalfKickOff) {
  Referee a;
  a.KickOff(Team::kNone, 0.3);
  EXPECT_EQ(a.play_mode(), PlayMode::kKickOffLeft);
  Referee b;
  b.KickOff(Team::kNone, 0.7);
  EXPECT_EQ(b.play_mode(), PlayMode::kKickOffRight);

  // first half kicked off by Left -> a coin-toss kick-off in half 2 goes to Right
  Game g;
  g.ref.KickOff(Team::kNone, 0.1);
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kKickOffLeft);
  g.ref.SetGameTime(299.99);
  g.Stay();
  ASSERT_EQ(g.ref.half(), 2);
  g.ref.KickOff(Team::kNone, 0.1);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
}

TEST(Referee, GoalLineBallCentre) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(14.9, 0.5));
  RefereeOutput out = g.Step(Ground(14.99, 0.5));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(out.events.empty());
  out = g.Step(Ground(15.01, 0.5));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalLeft);
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 1);
  EXPECT_EQ(g.ref.score_right(), 0);
  // no second goal while the ball sits in the goal during the pause
  g.Stay();
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, GoalAtNegativeXIsForRight) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(-14.95, -1.0));
  const RefereeOutput out = g.Step(Ground(-15.01, -1.0));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalRight);
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalRight));
  EXPECT_EQ(g.ref.score_left(), 0);
  EXPECT_EQ(g.ref.score_right(), 1);
}

TEST(Referee, BallOverTheCrossbarIsNoGoal) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Stay({kLeft0});
  g.Step(Vec3(14.9, 0, 1.0));
  g.Step(Vec3(15.1, 0, 1.0));
  EXPECT_EQ(g.ref.score_left(), 0);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalKickRight);
}

TEST(Referee, FastBallCrossingBetweenCyclesCounts) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  // beyond the sensor box after one cycle, but the path crossed inside the posts
  g.Step(Vec3(14.8, 0.0, 0.1));
  const RefereeOutput out = g.Step(Vec3(15.9, 0.5, 0.1));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, FastBallCrossingOutsideThePostsOrHighIsNoGoal) {
  Game wide;
  wide.ref.SetPlayMode(PlayMode::kPlayOn);
  wide.Step(Vec3(14.8, 1.0, 0.1));
  wide.Step(Vec3(15.9, 3.0, 0.1));  // crosses the line at y = 1.36
  EXPECT_EQ(wide.ref.score_left(), 0);
  EXPECT_EQ(wide.ref.play_mode(), PlayMode::kGoalKickRight);

  Game high;
  high.ref.SetPlayMode(PlayMode::kPlayOn);
  high.Step(Vec3(-14.8, 0.0, 0.9));
  high.Step(Vec3(-15.9, 0.0, 0.9));
  EXPECT_EQ(high.ref.score_right(), 0);
  EXPECT_EQ(high.ref.play_mode(), PlayMode::kGoalKickLeft);
}

TEST(Referee, SideLineOutGivesKickInToTheOtherTeam) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(5.0, 9.5), {kLeft0});
  RefereeOutput out = g.Step(Ground(5.2, 10.0));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);  // on the line is in
  out = g.Step(Ground(5.3, 10.05));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickInRight);
  EXPECT_TRUE(Has(out, RefereeEvent::kOut));
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_NEAR(out.place_ball->y(), 10.0, 1e-9);
  EXPECT_NEAR(out.place_ball->x(), 5.2, 0.11);
  EXPECT_NEAR(out.place_ball->z(), 0.042, 1e-9);

  Game h;
  h.ref.SetPlayMode(PlayMode::kPlayOn);
  h.Step(Ground(-3.0, -9.8), {kRight2});
  h.Step(Ground(-3.0, -10.1));
  EXPECT_EQ(h.ref.play_mode(), PlayMode::kKickInLeft);
  EXPECT_NEAR(h.ball.y(), -10.0, 1e-9);
}

TEST(Referee, GoalLineOutAfterAttackerTouchIsGoalKick) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(14.5, 2.8), {kLeft0});  // Left attacks x > 0
  const RefereeOutput out = g.Step(Ground(15.1, 3.0));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalKickRight);
  EXPECT_TRUE(Has(out, RefereeEvent::kOut));
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Vec3(14.0, 0.0, 0.042)));
  EXPECT_EQ(g.ref.score_left(), 0);
}

TEST(Referee, GoalLineOutAfterDefenderTouchIsCorner) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(14.5, 2.8), {kRight2});  // Right defends x > 0
  RefereeOutput out = g.Step(Ground(15.1, 3.0));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kCornerKickLeft);
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Vec3(15.0, 10.0, 0.042)));

  Game h;
  h.ref.SetPlayMode(PlayMode::kPlayOn);
  h.Step(Ground(-14.5, -3.0), {kLeft0});  // Left defends x < 0
  out = h.Step(Ground(-15.1, -3.0));
  EXPECT_EQ(h.ref.play_mode(), PlayMode::kCornerKickRight);
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Vec3(-15.0, -10.0, 0.042)));
}

TEST(Referee, GoalPauseThenKickOffForConcedingTeam) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(15.2, 0.0));
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kGoalLeft);
  const double t0 = g.ref.game_time();
  for (int i = 0; i < 149; ++i) {
    const RefereeOutput out = g.Stay();
    ASSERT_EQ(g.ref.play_mode(), PlayMode::kGoalLeft) << i;
    ASSERT_FALSE(out.place_ball.has_value());
  }
  const RefereeOutput out = g.Stay();  // 3 s
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(Has(out, RefereeEvent::kKickOff));
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Vec3(0, 0, 0.042)));
  EXPECT_NEAR(g.ref.game_time() - t0, 3.0, 1e-6);  // time runs during the pause
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, SetPiecePauseThenFirstTouch) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(5.0, 9.9), {kLeft0});
  g.Step(Ground(5.0, 10.1));
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kKickInRight);
  // touches in the first second are ignored and the ball is held
  for (int i = 0; i < 49; ++i) {
    const RefereeOutput out = g.Step(Ground(5.5, 9.0), {kRight2});
    ASSERT_EQ(g.ref.play_mode(), PlayMode::kKickInRight) << i;
    ASSERT_TRUE(out.place_ball.has_value());
    ASSERT_TRUE(out.place_ball->isApprox(Ground(5.0, 10.0)));
  }
  EXPECT_EQ(g.ref.last_touch_team(), Team::kLeft);
  const RefereeOutput out = g.Stay({kRight2});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(Has(out, RefereeEvent::kPlayOn));
  EXPECT_EQ(g.ref.set_piece_taker(), 2);
  EXPECT_EQ(g.ref.last_touch_team(), Team::kRight);
}

TEST(Referee, SetPieceDropBallAfter15s) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(14.0, 5.0), {kLeft0});
  g.Step(Ground(15.1, 5.0));
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kGoalKickRight);
  for (int i = 0; i < 749; ++i) g.Stay();
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalKickRight);
  const RefereeOutput out = g.Stay();
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(Has(out, RefereeEvent::kDropBall));
}

TEST(Referee, KickOffTakerDoubleTouchWithThreeAgents) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  g.Step(Ground(0.3, 0.1), {kLeft0});  // same contact continues: one touch
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  g.Step(Ground(0.8, 0.2));
  const RefereeOutput out = g.Step(Ground(1.0, 0.25), {kLeft0});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kFreeKickRight);
  EXPECT_TRUE(Has(out, RefereeEvent::kDoubleTouchFoul));
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Ground(1.0, 0.25)));
}

TEST(Referee, KickOffTakerMayTouchAgainAfterAnotherRobot) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(1.0, 0.0));
  g.Step(Ground(1.5, 0.0), {kLeft1});
  g.Step(Ground(1.8, 0.0));
  const RefereeOutput out = g.Step(Ground(1.9, 0.0), {kLeft0});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_FALSE(Has(out, RefereeEvent::kDoubleTouchFoul));
}

TEST(Referee, SetPieceTakerDoubleTouchWithThreeAgents) {
  Game g(3);
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(5.0, 9.9), {kLeft0});
  g.Step(Ground(5.0, 10.1));
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kKickInRight);
  for (int i = 0; i < 50; ++i) g.Stay();
  g.Stay({kRight2});
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  g.Step(Ground(5.0, 8.0));
  g.Step(Ground(5.0, 7.0), {kRight2});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kFreeKickLeft);
}

TEST(Referee, NoDoubleTouchFoulWithTwoAgents) {
  Game g(2);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(0.5, 0.0));
  g.Step(Ground(0.6, 0.0), {kLeft0});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
}

TEST(Referee, DirectKickOffGoalDisallowedWithThreeAgents) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});  // inside the centre circle
  EXPECT_TRUE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(8.0, 0.0));
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalDisallowed));
  EXPECT_FALSE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 0);
  EXPECT_EQ(g.ref.score_right(), 0);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalKickRight);
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Ground(14.0, 0.0)));
}

TEST(Referee, KickOffOwnGoalInRestrictedStateGivesCorner) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(-14.9, 0.5));
  const RefereeOutput out = g.Step(Ground(-15.2, 0.5));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalDisallowed));
  EXPECT_EQ(g.ref.score_right(), 0);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kCornerKickRight);
  ASSERT_TRUE(out.place_ball.has_value());
  EXPECT_TRUE(out.place_ball->isApprox(Ground(-15.0, 10.0)));
}

TEST(Referee, KickOffGoalCountsAfterTouchOutsideCircle) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(1.9, 0.0), {kLeft1});  // still inside: no change
  EXPECT_TRUE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(5.0, 0.0));
  g.Step(Ground(5.2, 0.0), {kLeft1});  // outside the circle
  EXPECT_FALSE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 1);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGoalLeft);
}

TEST(Referee, KickOffGoalCountsAfterOpponentTouch) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(0.5, 0.0), {kRight2});
  EXPECT_FALSE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(15.2, 0.0));
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, DirectKickOffGoalCountsWithTwoAgents) {
  Game g(2);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  EXPECT_FALSE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 1);
}

// two agents of one team (the kickoff training setup): the rules on from two agents
RefereeConfig TwoAgentRules(bool second_touch) {
  RefereeConfig c;
  c.kickoff_rules_min_agents = 2;
  c.second_touch_allows_goal = second_touch;
  return c;
}

TEST(Referee, TwoAgentRulesDirectKickOffGoalDisallowed) {
  Game g(2, TwoAgentRules(true));
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft1});  // the kicker takes it alone
  EXPECT_TRUE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalDisallowed));
  EXPECT_EQ(g.ref.score_left(), 0);
}

TEST(Referee, TwoAgentRulesDoubleTouchIsFoul) {
  Game g(2, TwoAgentRules(true));
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(0.05, 0.0));
  const RefereeOutput out = g.Step(Ground(0.06, 0.0), {kLeft0});
  EXPECT_TRUE(Has(out, RefereeEvent::kDoubleTouchFoul));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kFreeKickRight);
}

TEST(Referee, SecondTouchInsideCircleAllowsGoalUnder2014Rule) {
  Game g(2, TwoAgentRules(true));
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});  // the toucher
  g.Step(Ground(0.03, 0.0));
  g.Step(Ground(0.05, 0.0), {kLeft1});  // the kicker, inside the circle
  EXPECT_FALSE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalLeft));
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, SecondTouchInsideCircleIsNotEnoughUnderServerRule) {
  Game g(2, TwoAgentRules(false));
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(0.03, 0.0));
  g.Step(Ground(0.05, 0.0), {kLeft1});
  EXPECT_TRUE(g.ref.kickoff_team_cannot_score());
  g.Step(Ground(14.9, 0.0));
  const RefereeOutput out = g.Step(Ground(15.2, 0.0));
  EXPECT_TRUE(Has(out, RefereeEvent::kGoalDisallowed));
}

TEST(Referee, KickOffRulesCanBeSwitchedOff) {
  RefereeConfig config;
  config.enforce_kickoff_rules = false;
  Game g(3, config);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(0.5, 0.0));
  g.Step(Ground(0.6, 0.0), {kLeft0});  // no double-touch foul
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  g.Step(Ground(15.2, 0.0));
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, TouchAndGoalInTheKickOffCycle) {
  Game g;
  g.ref.KickOff(Team::kLeft);
  g.ball = Ground(14.9, 0.0);
  const RefereeOutput out = g.Step(Ground(15.1, 0.0), {kLeft0});
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[0], RefereeEvent::kPlayOn);
  EXPECT_EQ(out.events[1], RefereeEvent::kGoalLeft);
  EXPECT_EQ(g.ref.score_left(), 1);
}

TEST(Referee, HalfTimeAndGameOver) {
  Game g;
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});  // PlayOn
  for (int i = 1; i < 14999; ++i) {
    const RefereeOutput out = g.Stay();
    ASSERT_FALSE(Has(out, RefereeEvent::kHalfTime)) << i;
  }
  EXPECT_EQ(g.ref.half(), 1);
  RefereeOutput out = g.Stay();  // cycle 15000 = 300 s
  EXPECT_TRUE(Has(out, RefereeEvent::kHalfTime));
  EXPECT_EQ(g.ref.half(), 2);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_NEAR(g.ref.game_time(), 300.0, 1e-6);
  ASSERT_TRUE(out.place_ball.has_value());
  const double t_half = g.ref.game_time();
  for (int i = 0; i < 10; ++i) g.Stay();
  EXPECT_EQ(g.ref.game_time(), t_half);

  g.ref.KickOff(Team::kNone, 0.0);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
  g.ref.SetGameTime(599.9);
  for (int i = 0; i < 4; ++i) {
    out = g.Stay();
    ASSERT_FALSE(Has(out, RefereeEvent::kGameOver)) << i;
  }
  out = g.Stay();
  EXPECT_TRUE(Has(out, RefereeEvent::kGameOver));
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGameOver);
  const double t_end = g.ref.game_time();
  EXPECT_NEAR(t_end, 600.0, 1e-6);
  for (int i = 0; i < 10; ++i) g.Stay({kLeft0});
  EXPECT_EQ(g.ref.game_time(), t_end);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kGameOver);
}

TEST(Referee, SetPlayModeResetsModeState) {
  Game g(3);
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  for (int i = 0; i < 5; ++i) g.Stay();
  EXPECT_EQ(g.ref.set_piece_taker(), 0);
  g.ref.SetPlayMode(PlayMode::kFreeKickRight);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kFreeKickRight);
  EXPECT_EQ(g.ref.mode_time(), 0.0);
  EXPECT_EQ(g.ref.set_piece_taker(), -1);
  EXPECT_FALSE(g.ref.kickoff_team_cannot_score());
  // a trainer set piece does not hold the ball
  const RefereeOutput out = g.Step(Ground(3.0, 3.0));
  EXPECT_FALSE(out.place_ball.has_value());

  g.ref.SetPlayMode(PlayMode::kKickOffRight);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(g.ref.kickoff_team_cannot_score());
  g.Stay({kRight2});
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kPlayOn);
  EXPECT_EQ(g.ref.set_piece_taker(), 2);
}

TEST(Referee, ResetReturnsToInitialState) {
  Game g;
  g.ref.KickOff(Team::kLeft);
  g.Stay({kLeft0});
  g.Step(Ground(15.2, 0.0));
  ASSERT_EQ(g.ref.score_left(), 1);
  g.ref.Reset();
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_EQ(g.ref.game_time(), 0.0);
  EXPECT_EQ(g.ref.mode_time(), 0.0);
  EXPECT_EQ(g.ref.half(), 1);
  EXPECT_EQ(g.ref.score_left(), 0);
  EXPECT_EQ(g.ref.score_right(), 0);
  EXPECT_EQ(g.ref.last_touch_robot(), -1);
  EXPECT_EQ(g.ref.last_touch_team(), Team::kNone);
  EXPECT_EQ(g.ref.set_piece_taker(), -1);
  // the first-half kick-off is forgotten too: the coin decides again
  g.ref.KickOff(Team::kNone, 0.9);
  EXPECT_EQ(g.ref.play_mode(), PlayMode::kKickOffRight);
}

TEST(Referee, TouchTrackingInPlayOn) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  g.Step(Ground(1.0, 0.0), {kLeft0});
  EXPECT_EQ(g.ref.last_touch_robot(), 0);
  EXPECT_EQ(g.ref.last_touch_team(), Team::kLeft);
  g.Step(Ground(2.0, 0.0), {kLeft1, kRight2});
  EXPECT_EQ(g.ref.last_touch_robot(), 2);
  EXPECT_EQ(g.ref.last_touch_team(), Team::kRight);
}

// ---- the rules that move players (PlacePlayers) ----

PlayerState Player(int robot, Team team, double x, double y, bool goalie = false) {
  PlayerState p;
  p.robot = robot;
  p.team = team;
  p.pos = Vec2(x, y);
  p.goalie = goalie;
  return p;
}

const Reposition* MoveOf(const std::vector<Reposition>& moves, int robot) {
  for (const Reposition& m : moves)
    if (m.robot == robot) return &m;
  return nullptr;
}

TEST(PlacePlayers, BeforeKickOffPushesEveryPlayerOutOfTheOpponentHalf) {
  Referee ref;
  const std::vector<PlayerState> players = {
      Player(0, Team::kLeft, 3, 1), Player(1, Team::kLeft, -1, 0), Player(2, Team::kRight, -4, -2),
      Player(3, Team::kRight, 0.5, 0)};
  const auto moves = ref.PlacePlayers(kDt, players, Ground(0, 0));
  ASSERT_EQ(moves.size(), 2u);
  ASSERT_NE(MoveOf(moves, 0), nullptr);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 0)->to.x(), -2.5);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 0)->to.y(), 1);
  EXPECT_STREQ(MoveOf(moves, 0)->why, "before_kickoff");
  ASSERT_NE(MoveOf(moves, 2), nullptr);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 2)->to.x(), 2.5);
  EXPECT_EQ(MoveOf(moves, 1), nullptr);
  EXPECT_EQ(MoveOf(moves, 3), nullptr);
  // the rules switched off move nobody
  RefereeConfig off;
  off.player_rules = false;
  Referee quiet(off);
  EXPECT_TRUE(quiet.PlacePlayers(kDt, players, Ground(0, 0)).empty());
}

TEST(PlacePlayers, AKickOffClearsTheDefendersAndKeepsTheTakersCircle) {
  Referee ref;
  ref.KickOff(Team::kLeft);
  const std::vector<PlayerState> players = {
      Player(0, Team::kLeft, 0.5, 0),     // kicking team in the circle on the other side: stays
      Player(1, Team::kLeft, 4, 3),       // kicking team in the opponent half: back
      Player(2, Team::kRight, 1.0, 0.5),  // defender in the circle: out to x = 2.5
      Player(3, Team::kRight, -3, -1),    // defender in the kicking team's half: out
      Player(4, Team::kRight, 6, 0)};     // defender at home: stays
  const auto moves = ref.PlacePlayers(kDt, players, Ground(0, 0));
  EXPECT_EQ(MoveOf(moves, 0), nullptr);
  ASSERT_NE(MoveOf(moves, 1), nullptr);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 1)->to.x(), -2.5);
  ASSERT_NE(MoveOf(moves, 2), nullptr);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 2)->to.x(), 2.5);
  ASSERT_NE(MoveOf(moves, 3), nullptr);
  EXPECT_DOUBLE_EQ(MoveOf(moves, 3)->to.x(), 2.5);
  EXPECT_EQ(MoveOf(moves, 4), nullptr);
  for (const Reposition& m : moves) EXPECT_STREQ(m.why, "kickoff");
  // two cleared to the same spot are kept apart
  const std::vector<PlayerState> pair = {Player(0, Team::kRight, -1, 0),
                                         Player(1, Team::kRight, -2, 0.1)};
  const auto two = ref.PlacePlayers(kDt, pair, Ground(0, 0));
  ASSERT_EQ(two.size(), 2u);
  EXPECT_GE((two[0].to - two[1].to).norm(), ref.config().safe_distance_m);
}

TEST(PlacePlayers, ASetPieceMovesNearbyDefendersTowardTheirGoal) {
  Game g;
  g.ref.SetPlayMode(PlayMode::kPlayOn);
  // the ball out over the side line after a Right touch: kick-in Left at (5, 10)
  g.Step(Ground(5, 9.9), {{1, Team::kRight}});
  g.Step(Ground(5, 10.1));
  ASSERT_EQ(g.ref.play_mode(), PlayMode::kKickInLeft);
  const std::vector<PlayerState> players = {Player(0, Team::kLeft, 5.5, 9.5),
                                            Player(1, Team::kRight, 5.5, 9.0),
                                            Player(2, Team::kRight, 9, 5)};
  const auto moves = g.ref.PlacePlayers(kDt, players, g.ball);
  EXPECT_EQ(MoveOf(moves, 0), nullptr);  // the taker's team stays
  EXPECT_EQ(MoveOf(moves, 2), nullptr);  // far enough
  ASSERT_NE(MoveOf(moves, 1), nullptr);
  const Vec2 to = MoveOf(moves, 1)->to;
  EXPECT_NEAR((to - g.ball.head<2>()).norm(), 2.5, 1e-9);
  EXPECT_GT(to.x(), g.ball.x());  // toward Right's goal at x = +15
  EXPECT_STREQ(MoveOf(moves, 1)->why, "set_piece");
}

TEST(PlacePlayers, ARobotDownTooLongIsMovedToTheTouchLine) {
  Referee ref;
  ref.SetPlayMode(PlayMode::kPlayOn);
  PlayerState lying = Player(0, Team::kLeft, -3, 2);
  lying.standing = false;
  lying.on_ground = true;
  PlayerState keeper = Player(1, Team::kRight, 14, 0, true);
  keeper.standing = false;
  keeper.on_ground = true;
  const int limit = static_cast<int>(std::lround(ref.config().ground_max_s / kDt));
  std::vector<Reposition> moves;
  for (int i = 0; i < limit - 1; ++i) {
    moves = ref.PlacePlayers(kDt, {lying, keeper}, Ground(0, 0));
    ASSERT_TRUE(moves.empty()) << "cycle " << i;
  }
  EXPECT_NEAR(ref.ground_time(0), (limit - 1) * kDt, 1e-9);
  moves = ref.PlacePlayers(kDt, {lying, keeper}, Ground(0, 0));
  ASSERT_EQ(moves.size(), 1u);  // the goalie may lie 30 s
  EXPECT_EQ(moves[0].robot, 0);
  EXPECT_STREQ(moves[0].why, "on_ground");
  EXPECT_DOUBLE_EQ(moves[0].to.x(), -kHalfLength / 2);
  EXPECT_DOUBLE_EQ(std::abs(moves[0].to.y()), kHalfWidth);
  EXPECT_DOUBLE_EQ(ref.ground_time(0), 0);
  // standing up resets the clock; sitting (not standing, not lying) counts 30 s
  lying.on_ground = false;
  for (int i = 0; i < static_cast<int>(std::lround(29.9 / kDt)); ++i)
    ASSERT_EQ(MoveOf(ref.PlacePlayers(kDt, {lying}, Ground(0, 0)), 0), nullptr);
  lying.standing = true;
  ref.PlacePlayers(kDt, {lying}, Ground(0, 0));
  EXPECT_DOUBLE_EQ(ref.not_standing_time(0), 0);
  // the clocks stop in a paused game
  Referee paused;
  lying.standing = false;
  paused.PlacePlayers(kDt, {lying}, Ground(0, 0));
  EXPECT_DOUBLE_EQ(paused.not_standing_time(0), 0);
}

TEST(PlacePlayers, AFourthDefenderInTheOwnAreaIsMovedOut) {
  Referee ref;
  ref.SetPlayMode(PlayMode::kPlayOn);
  const Vec3 ball = Ground(-13, 0);
  const std::vector<PlayerState> players = {
      Player(0, Team::kLeft, -14.5, 0, true), Player(1, Team::kLeft, -13.5, 1),
      Player(2, Team::kLeft, -13.6, -1), Player(3, Team::kLeft, -14, 2.5),  // farthest
      Player(4, Team::kRight, -12.9, 0.3)};
  const auto moves = ref.PlacePlayers(kDt, players, ball);
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].robot, 3);
  EXPECT_STREQ(moves[0].why, "own_area");
  EXPECT_LT(std::abs(moves[0].to.x()), kHalfLength - kPenaltyLength);
  // three are allowed
  const std::vector<PlayerState> three(players.begin(), players.begin() + 3);
  EXPECT_TRUE(ref.PlacePlayers(kDt, three, ball).empty());
}

TEST(PlacePlayers, ATouchGroupOfThreeIsBrokenUp) {
  Referee ref;
  ref.SetPlayMode(PlayMode::kPlayOn);
  const Vec3 ball = Ground(2, 0);
  std::vector<PlayerState> players = {
      Player(0, Team::kLeft, 1.6, 0), Player(1, Team::kRight, 2.3, 0.1),
      Player(2, Team::kLeft, 1.5, 0.4), Player(3, Team::kRight, 6, 0)};
  players[0].touching = {1, 2};  // 0 touches 1 and 2: one group of three
  players[1].touching = {0};
  players[2].touching = {0};
  const auto moves = ref.PlacePlayers(kDt, players, ball);
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].robot, 2);  // the farthest from the ball
  EXPECT_STREQ(moves[0].why, "touch_group");
  EXPECT_LT(moves[0].to.x(), 1.5);  // toward Left's goal
  // two touching are allowed
  players[0].touching = {1};
  players[2].touching = {};
  EXPECT_TRUE(ref.PlacePlayers(kDt, players, ball).empty());
}

// robot 0 (Left, number 4) walks along +x from x = 0 into robot 1 (Right, number 3) at
// x = 1.0 (or toward it at b_speed); returns the first move of the rules, if any, and the
// cycle it came in. `touch_ball_at`: robot 0 touches the ball in that cycle (-1: never).
struct ChargeRun {
  std::optional<Reposition> move;
  int cycle = -1;
};
ChargeRun Charge(double a_speed, double b_speed, const Vec3& ball, int touch_ball_at = -1) {
  Referee ref;
  ref.SetPlayMode(PlayMode::kPlayOn);
  PlayerState a = Player(0, Team::kLeft, 0, 0), b = Player(1, Team::kRight, 1.0, 0);
  a.unum = 4;
  b.unum = 3;
  for (int c = 0; c < 150; ++c) {
    std::vector<Touch> touches;
    if (c == touch_ball_at) touches.push_back({0, Team::kLeft});
    ref.Update(kDt, ball, ball, touches, 2);
    a.touching.clear();
    b.touching.clear();
    a.touch_points.clear();
    b.touch_points.clear();
    if (b.pos.x() - a.pos.x() < 0.3) {  // in contact: they stop
      a.touching = {1};
      b.touching = {0};
      a.touch_points = b.touch_points = {Vec2(0.5 * (a.pos + b.pos))};
    } else {
      a.pos.x() += a_speed * kDt;
      b.pos.x() -= b_speed * kDt;
    }
    const auto moves = ref.PlacePlayers(kDt, {a, b}, ball);
    if (!moves.empty()) return {moves[0], c};
  }
  return {};
}

TEST(PlacePlayers, ARobotRunningIntoAnOpponentIsTakenOffForCharging) {
  const Vec3 far = Ground(-5, 5);
  const ChargeRun r = Charge(0.6, 0, far);
  ASSERT_TRUE(r.move.has_value());
  EXPECT_EQ(r.move->robot, 0);
  EXPECT_STREQ(r.move->why, "charging");
  EXPECT_NEAR(r.move->to.x(), -0.6 * (7 - 4), 1e-9);  // its team's side, by number
  EXPECT_NEAR(r.move->to.y(), -10.5, 1e-9);           // the touch line away from the ball
  // in the first cycle of contact (cycle 59: 0.708 m walked), its 3-cycle mean speed 0.6
  EXPECT_EQ(r.cycle, 59);
}

TEST(PlacePlayers, NoChargingSlowerThanTheMinimumOrBothRunningOrRightAfterABallTouch) {
  const Vec3 far = Ground(-5, 5);
  EXPECT_FALSE(Charge(0.3, 0, far).move.has_value());    // below 0.4 m/s
  EXPECT_FALSE(Charge(0.6, 0.6, far).move.has_value());  // both charging: nobody is
  // immune for 1 s after its own ball touch (contact comes about 1.17 s in)
  EXPECT_FALSE(Charge(0.6, 0, far, 40).move.has_value());
  EXPECT_TRUE(Charge(0.6, 0, far, 5).move.has_value());
}

TEST(PlacePlayers, NearTheBallAContestForItIsNoChargingButRunningIntoTheOneNearerIs) {
  // a collision at the ball (its point within 0.1 m of it): contesting the ball
  EXPECT_FALSE(Charge(0.6, 0, Ground(0.86, 0.03)).move.has_value());
  // the ball behind robot 1, 0.6 m from robot 0: it heads for the ball, through robot 1,
  // which is nearer to it
  const ChargeRun r = Charge(0.6, 0, Ground(1.3, 0.02));
  ASSERT_TRUE(r.move.has_value());
  EXPECT_EQ(r.move->robot, 0);
  EXPECT_STREQ(r.move->why, "charging");
}

TEST(FallLatch, ARobotRockingAboutTheFallLineFallsOnceUntilItIsUpright) {
  FallLatch f;
  int falls = 0;
  // falls, rocks between 45 and 55 deg trying to get up, stands, falls again
  for (const double tilt : {5.0, 60.0, 90.0, 45.0, 55.0, 45.0, 55.0, 35.0, 20.0, 5.0, 70.0})
    falls += f.Update(tilt > kFallTiltDeg, tilt);
  EXPECT_EQ(falls, 2);
  EXPECT_TRUE(f.down());
  f.Reset();
  EXPECT_FALSE(f.down());
  EXPECT_TRUE(f.Update(true, 80));  // a beamed robot that falls again
}

}  // namespace
}  // namespace ksobi::sim
