#include "ksobi/net/monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace ksobi::net {
namespace {

// ---- trainer commands ----

std::vector<TrainerCommand> AllCommands() {
  AgentCommand move;
  move.unum = 7;
  move.team = Side::kRight;
  move.move = AgentMove{1.5, -2.25, 0.35, -90};
  AgentCommand pos;
  pos.unum = 1;
  pos.team = Side::kLeft;
  pos.pos = Vec3d{-14.2, 9.2, 0.4};
  pos.battery = 100;
  pos.temperature = 23.5;
  return {
      PlayModeCommand{"KickOff_Left"},
      KickOffCommand{Side::kLeft},
      KickOffCommand{Side::kNone},
      DropBallCommand{},
      BallCommand{Vec3d{1, 2, 0.042}, Vec3d{3.5, 0, 0}},
      BallCommand{std::nullopt, Vec3d{0, -1, 0}},
      move,
      pos,
      SelectCommand{AgentRef{3, Side::kLeft}},
      SelectCommand{},
      SelectCommand{AgentRef{-1, Side::kNone}},
      KillCommand{AgentRef{2, Side::kRight}},
      KillCommand{},
      ReposCommand{AgentRef{5, Side::kLeft}},
      TimeCommand{120.25},
      ScoreCommand{1, 2},
      ScoreCommand{std::nullopt, 3},
      ReqFullStateCommand{},
      GetAckCommand{},
      KillSimCommand{},
  };
}

TEST(TrainerCommands, FormatIsTheProtocolsSpelling) {
  std::string out;
  for (const TrainerCommand& c : AllCommands()) AppendTrainerCommand(c, &out, 2);
  EXPECT_EQ(out,
            "(playMode KickOff_Left)(kickOff Left)(kickOff None)(dropBall)"
            "(ball (pos 1.00 2.00 0.04)(vel 3.50 0.00 0.00))(ball (vel 0.00 -1.00 0.00))"
            "(agent (unum 7)(team Right)(move 1.50 -2.25 0.35 -90.00))"
            "(agent (unum 1)(team Left)(pos -14.20 9.20 0.40)(battery 100.00)"
            "(temperature 23.50))"
            "(select (unum 3)(team Left))(select)(select (unum -1))(kill (unum 2)(team Right))"
            "(kill)(repos (unum 5)(team Left))(time 120.25)(score (left 1)(right 2))"
            "(score (right 3))(reqfullstate)(getAck)(killsim)");
}

TEST(TrainerCommands, RoundTrip) {
  const std::vector<TrainerCommand> commands = AllCommands();
  std::string out;
  for (const TrainerCommand& c : commands) AppendTrainerCommand(c, &out);
  SexpParser parser;
  std::vector<TrainerCommand> back;
  int unknown = -1;
  const ParseStatus st = ParseTrainerCommands(out, &parser, &back, &unknown);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(unknown, 0);
  ASSERT_EQ(back.size(), commands.size());
  for (size_t i = 0; i < commands.size(); ++i) EXPECT_EQ(back[i], commands[i]) << i;
}

TEST(TrainerCommands, ParsesRoboVizStyleAndSkipsUnknown) {
  SexpParser parser;
  std::vector<TrainerCommand> cmds;
  int unknown = 0;
  ASSERT_TRUE(ParseTrainerCommands(
                  "(agent (team left) (unum 2) (pos 1 2 3)) (dropBall) (foo 1) (kickOff right)",
                  &parser, &cmds, &unknown)
                  .ok());
  EXPECT_EQ(unknown, 1);
  ASSERT_EQ(cmds.size(), 3u);
  const auto* a = std::get_if<AgentCommand>(&cmds[0]);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->team, Side::kLeft);
  EXPECT_EQ(a->unum, 2);
  EXPECT_EQ(a->pos, (Vec3d{1, 2, 3}));
  EXPECT_EQ(std::get<KickOffCommand>(cmds[2]).side, Side::kRight);
}

TEST(TrainerCommands, MalformedCommandsFail) {
  const std::vector<std::string> bad = {
      "(playMode)",
      "(playMode a b)",
      "(kickOff Middle)",
      "(ball)",
      "(ball (pos 1 2))",
      "(ball (vel x 0 0))",
      "(agent (unum 1))",
      "(agent (team Left))",
      "(agent (unum 1)(team Up))",
      "(agent (unum 1)(team Left)(move 1 2 3))",
      "(agent (unum x)(team Left))",
      "(select (unum a))",
      "(kill (team X))",
      "(time)",
      "(time now)",
      "(score (left x))",
      "()",
  };
  SexpParser parser;
  std::vector<TrainerCommand> cmds;
  for (const std::string& b : bad) {
    const ParseStatus st = ParseTrainerCommands("(dropBall)" + b, &parser, &cmds);
    EXPECT_EQ(st.code, ParseError::kMalformed) << b << " -> " << st.ToString();
    EXPECT_GE(st.offset, 10u) << b;
  }
}

TEST(PlayModes, Names) {
  EXPECT_EQ(kPlayModeNames.size(), 21u);
  EXPECT_EQ(PlayModeIndex("BeforeKickOff"), 0);
  EXPECT_EQ(PlayModeIndex("PlayOn"), 3);
  EXPECT_EQ(PlayModeIndex("GameOver"), 12);
  EXPECT_EQ(PlayModeIndex("Goal_Right"), 14);
  EXPECT_EQ(PlayModeIndex("pass_right"), 20);
  EXPECT_EQ(PlayModeIndex("playon"), -1);
}

TEST(Matrices, PoseAndMultiply) {
  // 90 deg about z, then a translation
  const Matrix4 m = PoseMatrix({1, 2, 3}, {0, -1, 0, 1, 0, 0, 0, 0, 1});
  EXPECT_EQ(m[1], 1);   // column 0 = (0, 1, 0)
  EXPECT_EQ(m[4], -1);  // column 1 = (-1, 0, 0)
  EXPECT_EQ(m[12], 1);
  EXPECT_EQ(m[14], 3);
  EXPECT_EQ(Multiply(kIdentityMatrix, m), m);
  EXPECT_EQ(Multiply(m, kIdentityMatrix), m);
  const Matrix4 t = PoseMatrix({10, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  // m * t: translate 10 along the rotated x axis (= world +y), then by (1, 2, 3)
  const Matrix4 mt = Multiply(m, t);
  EXPECT_DOUBLE_EQ(mt[12], 1);
  EXPECT_DOUBLE_EQ(mt[13], 12);
  EXPECT_DOUBLE_EQ(mt[14], 3);
  // the same rotation as a quaternion: 90 deg about z
  const double h = std::sqrt(0.5);
  const Matrix4 q = PoseMatrixFromQuaternion({1, 2, 3}, {h, 0, 0, h});
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(q[i], m[i], 1e-12) << i;
}

// ---- the state stream ----

MonitorState SampleState() {
  MonitorState s;
  s.time = 12.34;
  s.play_mode = 3;
  s.team_left = "KSOBI";
  s.team_right = "Opp";
  s.half = 1;
  s.score_left = 2;
  s.score_right = 1;
  s.ball = {1.5, -2.25, 0.042};
  MonitorRobot a;
  a.team = Side::kLeft;
  a.unum = 7;
  a.torso = PoseMatrix({-3, 1, 0.35}, {0, -1, 0, 1, 0, 0, 0, 0, 1});
  MonitorRobot b;
  b.team = Side::kRight;
  b.unum = 11;
  b.torso = PoseMatrix({4, -1, 0.3}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  s.robots = {a, b};
  return s;
}

// A full state and a delta as the monitor protocol spells them (simspark-domain.md 6).
const char* const kGoldenFull =
    "((FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)"
    "(GoalHeight 0.8)(BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)"
    "(BallRadius 0.042)(BallMass 0.026)(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)"
    "(RuleHalfTime 300)(PassModeMinOppBallDist 1)(PassModeDuration 4)"
    "(play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn KickIn_Left KickIn_Right "
    "corner_kick_left corner_kick_right goal_kick_left goal_kick_right offside_left "
    "offside_right GameOver Goal_Left Goal_Right free_kick_left free_kick_right "
    "direct_free_kick_left direct_free_kick_right pass_left pass_right)"
    "(time 12.34)(team_left KSOBI)(team_right Opp)(half 1)(score_left 2)(score_right 1)"
    "(play_mode 3))"
    "(RSG 0 1)"
    "((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 1.5 -2.25 0.042 1) (nd SMN (setVisible 1) "
    "(load models/soccerball.obj) (sSc 0.042 0.042 0.042))) "
    "(nd TRF (SLT 0 1 0 0 -1 0 0 0 0 0 1 0 -3 1 0.35 1) (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 "
    "0 0 0 1) (nd StaticMesh (setVisible 1) (load models/naobody0.obj) (sSc 0.1 0.1 0.1) "
    "(resetMaterials matNum7 matLeft matType0 naowhite)))) "
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 4 -1 0.3 1) (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 "
    "0 0 1) (nd StaticMesh (setVisible 1) (load models/naobody0.obj) (sSc 0.1 0.1 0.1) "
    "(resetMaterials matNum11 matRight matType0 naowhite)))))";

TEST(MonitorEncoder, FullStateGolden) {
  MonitorEncoder enc;
  std::string out;
  EXPECT_TRUE(enc.AppendUpdate(SampleState(), &out));
  EXPECT_EQ(out, kGoldenFull);
}

TEST(MonitorEncoder, DeltasCarryOnlyWhatChanged) {
  MonitorEncoder enc;
  MonitorState s = SampleState();
  std::string out;
  ASSERT_TRUE(enc.AppendUpdate(s, &out));

  // first delta: nothing moved; meshes repeat setVisible
  s.time = 12.38;
  out.clear();
  EXPECT_FALSE(enc.AppendUpdate(s, &out));
  EXPECT_EQ(out,
            "((time 12.38))(RDS 0 1)((nd (nd SMN (setVisible 1))) "
            "(nd (nd (nd StaticMesh (setVisible 1)))) (nd (nd (nd StaticMesh (setVisible 1)))))");

  // the ball moves, a goal: play mode and score change; robot b moves by less than 0.005
  s.time = 12.42;
  s.ball = {1.6, -2.25, 0.042};
  s.play_mode = 14;
  s.score_right = 2;
  s.robots[1].torso[12] += 0.004;
  out.clear();
  EXPECT_FALSE(enc.AppendUpdate(s, &out));
  EXPECT_EQ(out,
            "((time 12.42)(score_right 2)(play_mode 14))(RDS 0 1)"
            "((nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 1.6 -2.25 0.042 1) (nd SMN)) "
            "(nd (nd (nd StaticMesh))) (nd (nd (nd StaticMesh))))");

  // robot b has now moved 0.008 from what was sent: resent
  s.robots[1].torso[12] += 0.004;
  out.clear();
  enc.AppendUpdate(s, &out);
  EXPECT_NE(out.find("(nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 4.008 -1 0.3 1)"), std::string::npos) << out;
  EXPECT_EQ(out.find("(score_right"), std::string::npos);

  // a robot joins: full state; a request: full state
  MonitorRobot c;
  c.team = Side::kLeft;
  c.unum = 1;
  s.robots.push_back(c);
  out.clear();
  EXPECT_TRUE(enc.AppendUpdate(s, &out));
  EXPECT_NE(out.find("(RSG 0 1)"), std::string::npos);
  out.clear();
  EXPECT_FALSE(enc.AppendUpdate(s, &out));
  enc.RequestFullState();
  out.clear();
  EXPECT_TRUE(enc.AppendUpdate(s, &out));
}

TEST(MonitorDecoder, ReadsTheGoldenFullState) {
  MonitorDecoder dec;
  const ParseStatus st = dec.Parse(kGoldenFull);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_TRUE(dec.has_full_state());
  EXPECT_TRUE(dec.last_was_full());
  EXPECT_EQ(dec.state(), SampleState());
  EXPECT_EQ(dec.play_mode_name(), "PlayOn");
  EXPECT_EQ(dec.environment(), MonitorEnvironment{});
}

TEST(MonitorDecoder, FollowsTheEncodersStream) {
  MonitorEncoder enc;
  MonitorDecoder dec;
  MonitorState s = SampleState();
  std::string out;
  for (int cycle = 0; cycle < 200; ++cycle) {
    s.time = 12.34 + 0.04 * cycle;
    s.ball = {1.5 + 0.01 * cycle, -2.25 + 0.003 * cycle, 0.042};
    s.score_left = cycle / 50;
    s.play_mode = cycle % 21;
    s.robots[0].torso[13] = 1 + 0.02 * cycle;
    if (cycle == 100) s.robots.pop_back();  // an agent leaves: full state
    out.clear();
    const bool full = enc.AppendUpdate(s, &out);
    EXPECT_EQ(full, cycle == 0 || cycle == 100) << cycle;
    const ParseStatus st = dec.Parse(out);
    ASSERT_TRUE(st.ok()) << cycle << ": " << st.ToString();
    EXPECT_EQ(dec.last_was_full(), full);
    EXPECT_NEAR(dec.state().time, s.time, 1e-3);
    EXPECT_EQ(dec.state().play_mode, s.play_mode);
    EXPECT_EQ(dec.play_mode_name(), kPlayModeNames[s.play_mode]);
    EXPECT_EQ(dec.state().score_left, s.score_left);
    EXPECT_EQ(dec.state().score_right, s.score_right);
    // within the delta threshold of the truth
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(dec.state().ball[k], s.ball[k], 0.0051) << cycle;
    ASSERT_EQ(dec.state().robots.size(), s.robots.size());
    EXPECT_NEAR(dec.state().robots[0].torso[13], s.robots[0].torso[13], 0.0051);
    EXPECT_EQ(dec.state().robots[0].unum, 7);
  }
}

TEST(MonitorDecoder, ComposesNestedTransformsAndSkipsOtherNodes) {
  // SimSpark-like: a light, the ball under a field transform, a robot torso under an agent
  // transform with an inner rotation node, foul and pass-mode predicates
  const std::string full =
      "((time 0)(play_mode 0)(foul 1 2 1 7)(pass_mode_score_wait_time 0)(half 2))(RSG 0 1)"
      "((nd Light (setDiffuse 1 1 1 1))"
      " (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 10 0 0 1)"
      "  (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 1 2 0.042 1)"
      "   (nd SMN (load models/soccerball.obj) (sMat soccerball))))"
      " (nd TRF (SLT 0 1 0 0 -1 0 0 0 0 0 1 0 0 0 0 1)"
      "  (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 5 0 0.4 1)"
      "   (nd TRF (SLT 1 0 0 0 0 0 1 0 0 -1 0 0 0 0 0 1)"
      "    (nd StaticMesh (load models/naobodyT.obj) (resetMaterials matNum3 matRight naoWhite))))"
      "  (nd SMN (load models/naohead.obj))))";
  MonitorDecoder dec;
  ParseStatus st = dec.Parse(full);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(dec.state().half, 2);
  EXPECT_DOUBLE_EQ(dec.state().ball[0], 11);
  EXPECT_DOUBLE_EQ(dec.state().ball[1], 2);
  ASSERT_EQ(dec.state().robots.size(), 1u);
  const MonitorRobot& r = dec.state().robots[0];
  EXPECT_EQ(r.team, Side::kRight);
  EXPECT_EQ(r.unum, 3);
  // the agent transform turns (5, 0, 0.4) by 90 deg about z: (0, 5, 0.4)
  EXPECT_NEAR(r.torso[12], 0, 1e-12);
  EXPECT_NEAR(r.torso[13], 5, 1e-12);
  EXPECT_NEAR(r.torso[14], 0.4, 1e-12);

  // a delta moving the field transform moves the ball with it
  const std::string delta =
      "((time 0.04)(score_left 1))(RDS 0 1)"
      "((nd) (nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -10 0 0 1) (nd (nd SMN))) (nd (nd (nd (nd "
      "StaticMesh))) (nd SMN)))";
  st = dec.Parse(delta);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_FALSE(dec.last_was_full());
  EXPECT_EQ(dec.state().score_left, 1);
  EXPECT_DOUBLE_EQ(dec.state().ball[0], -9);
  EXPECT_NEAR(dec.state().robots[0].torso[13], 5, 1e-12);

  // a delta with a different tree is rejected and asks for a full state
  st = dec.Parse("((time 0.08))(RDS 0 1)((nd) (nd (nd (nd SMN))))");
  EXPECT_EQ(st.code, ParseError::kMalformed);
  EXPECT_FALSE(dec.has_full_state());
  st = dec.Parse("((time 0.12)(play_mode 3))(RDS 0 1)((nd))");  // predicates still apply
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(dec.state().play_mode, 3);
  EXPECT_NEAR(dec.state().time, 0.12, 1e-12);
}

// a robot as rcssserver3d 0.7.3 sends it (type 3 here): an identity node around the torso
// transform, the mesh models/naobody<type>.obj, the materials matNumN matSIDE matTypeN
TEST(MonitorDecoder, ReadsRcssserver3dRobots) {
  const std::string msg =
      "((FieldLength 30)(time 0)(team_left KSOBI)(half 1)(score_left 0)(score_right 0)"
      "(play_mode 0))(RSG 0 1)("
      "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0.0417605 1)(nd StaticMesh (setVisible 1) "
      "(load models/soccerball.obj) (sSc 0.042 0.042 0.042)(resetMaterials "
      "soccerball_rcs-soccerball.png)))"
      "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd TRF (SLT -3.37596e-08 -1 6.35012e-09 0 1 "
      "-3.37596e-08 9.93346e-08 0 -9.93346e-08 6.35013e-09 1 0 -14.2 9.2 0.388233 1)(nd TRF (SLT "
      "-1 3.82137e-15 8.74228e-08 -0 8.74228e-08 4.37114e-08 1 0 0 1 -4.37114e-08 0 0 0 0 1)(nd "
      "StaticMesh (setVisible 1) (load models/naobody3.obj) (sSc 0.1 0.1 0.1)(resetMaterials "
      "matNum1 matLeft matType3 naowhite)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd SMN "
      "(setVisible 0) (setTransparent) (load StdUnitCylinder 1 1) (sSc 0.2 0.2 0.02) (sMat "
      "matSelect))))))";
  MonitorDecoder dec;
  const ParseStatus st = dec.Parse(msg);
  ASSERT_TRUE(st.ok()) << st.ToString();
  ASSERT_EQ(dec.state().robots.size(), 1u);
  const MonitorRobot& r = dec.state().robots[0];
  EXPECT_EQ(r.team, Side::kLeft);
  EXPECT_EQ(r.unum, 1);
  EXPECT_EQ(r.type, 3);
  EXPECT_NEAR(r.torso[12], -14.2, 1e-9);
  EXPECT_NEAR(r.torso[13], 9.2, 1e-9);
  EXPECT_NEAR(r.torso[14], 0.388233, 1e-9);
  EXPECT_NEAR(dec.state().ball[2], 0.0417605, 1e-9);
}

TEST(MonitorDecoder, MalformedMessagesFail) {
  const std::vector<std::string> bad = {
      "",
      "(RSG 0 1)",
      "((time 1))(RSG 0 1)",
      "((time 1))(XYZ 0 1)()",
      "((time x))(RSG 0 1)()",
      "((play_mode))(RSG 0 1)()",
      "((team_left (a)))(RSG 0 1)()",
      "(time 1)(RSG 0 1)()",
      "((time 1))(RSG 0 1)(nd)",
      "((time 1))(RSG 0 1)((foo))",
      "((time 1))(RSG 0 1)((nd TRF (SLT 1 2 3)))",
      "((time 1))(RSG 0 1)()(extra)",
      "((play_modes A (B)))(RSG 0 1)()",
      "((time 1))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1",
  };
  MonitorDecoder dec;
  for (const std::string& b : bad) {
    const ParseStatus st = dec.Parse(b);
    EXPECT_FALSE(st.ok()) << "'" << b << "'";
  }
  // an SLT on a node that is not a transform, in a delta
  ASSERT_TRUE(dec.Parse("((time 1))(RSG 0 1)((nd SMN (load x)))").ok());
  EXPECT_FALSE(dec.Parse("((time 1))(RDS 0 1)((nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)))").ok());
}

}  // namespace
}  // namespace ksobi::net
