#include "ksobi/net/messages.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ksobi::net {
namespace {

// A perceptor message as the server sends it (simspark-domain.md 5.3): the first GS after
// the init (unum, team), two heard messages, vision after hj2, FRP rf after rlj5 and lf
// after llj5, 2 decimals everywhere, single spaces inside a perceptor, none between them.
const char* const kGoldenPercept =
    "(time (now 7.18))"
    "(GS (unum 7) (team left) (sl 0) (sr 1) (t 0.00) (pm BeforeKickOff))"
    "(hear KSOBIlab3 0.00 self hello_KSOBI)"
    "(hear 12.50 -30.25 pass)"
    "(GYR (n torso) (rt -0.04 -0.00 0.00))"
    "(ACC (n torso) (a -0.00 -0.06 46.37))"
    "(HJ (n hj1) (ax -0.00))"
    "(HJ (n hj2) (ax 12.30))"
    "(See (G1L (pol 14.61 -21.83 1.45)) (F1L (pol 19.11 -40.88 -1.38)) (B (pol 8.51 -0.21 "
    "-0.17)) (P (team Opp) (id 2) (head (pol 3.20 10.00 5.00)) (rlowerarm (pol 3.10 11.00 "
    "-2.00))) (L (pol 12.04 -42.87 -2.83) (pol 12.04 42.85 -2.83)) (mypos -14.20 9.20 0.40) "
    "(myorien 90.00) (ballpos 0.00 0.00 0.04))"
    "(HJ (n raj1) (ax -90.00))(HJ (n raj2) (ax 0.00))(HJ (n raj3) (ax 0.00))"
    "(HJ (n raj4) (ax 0.00))(HJ (n laj1) (ax -90.00))(HJ (n laj2) (ax 0.00))"
    "(HJ (n laj3) (ax 0.00))(HJ (n laj4) (ax 0.00))(HJ (n rlj1) (ax 0.00))"
    "(HJ (n rlj2) (ax 0.00))(HJ (n rlj3) (ax 25.00))(HJ (n rlj4) (ax -50.00))"
    "(HJ (n rlj5) (ax 25.00))"
    "(FRP (n rf) (c 0.00 -0.01 -0.01) (f 0.00 0.11 16.49))"
    "(HJ (n rlj6) (ax 0.00))(HJ (n llj1) (ax 0.00))(HJ (n llj2) (ax 0.00))"
    "(HJ (n llj3) (ax 25.00))(HJ (n llj4) (ax -50.00))(HJ (n llj5) (ax 25.00))"
    "(FRP (n lf) (c 0.01 0.02 -0.01) (f -0.10 0.20 20.00))"
    "(HJ (n llj6) (ax 0.00))";

TEST(Perceptors, GoldenMessageParses) {
  SexpParser parser;
  PerceptorMessage m;
  const ParseStatus st = ParsePerceptorMessage(kGoldenPercept, &parser, &m);
  ASSERT_TRUE(st.ok()) << st.ToString();
  ASSERT_TRUE(m.time);
  EXPECT_DOUBLE_EQ(*m.time, 7.18);
  ASSERT_TRUE(m.has_game_state);
  EXPECT_EQ(m.game_state.unum, 7);
  EXPECT_EQ(m.game_state.team, Side::kLeft);
  EXPECT_EQ(m.game_state.score_left, 0);
  EXPECT_EQ(m.game_state.score_right, 1);
  EXPECT_EQ(m.game_state.time, 0.0);
  EXPECT_EQ(m.game_state.play_mode, "BeforeKickOff");

  ASSERT_EQ(m.hear.size(), 2u);
  EXPECT_EQ(m.hear[0].team, "KSOBIlab3");
  EXPECT_TRUE(m.hear[0].self);
  EXPECT_EQ(m.hear[0].message, "hello_KSOBI");
  EXPECT_EQ(m.hear[1].team, "");
  EXPECT_FALSE(m.hear[1].self);
  EXPECT_DOUBLE_EQ(m.hear[1].time, 12.5);
  EXPECT_DOUBLE_EQ(m.hear[1].direction_deg, -30.25);
  EXPECT_EQ(m.hear[1].message, "pass");

  ASSERT_TRUE(m.gyro);
  EXPECT_EQ(m.gyro->name, "torso");
  EXPECT_DOUBLE_EQ(m.gyro->rate_deg_s[0], -0.04);
  ASSERT_TRUE(m.accelerometer);
  EXPECT_DOUBLE_EQ(m.accelerometer->acceleration[2], 46.37);

  ASSERT_EQ(m.joints.size(), 22u);
  EXPECT_EQ(m.joints[0].name, "hj1");
  EXPECT_EQ(m.joints[1].name, "hj2");
  EXPECT_DOUBLE_EQ(m.joints[1].angle_deg, 12.3);
  EXPECT_EQ(m.joints[2].name, "raj1");
  EXPECT_DOUBLE_EQ(m.joints[2].angle_deg, -90);
  EXPECT_EQ(m.joints[21].name, "llj6");

  ASSERT_EQ(m.force_resistance.size(), 2u);
  EXPECT_EQ(m.force_resistance[0].name, "rf");
  EXPECT_DOUBLE_EQ(m.force_resistance[0].force[2], 16.49);
  EXPECT_EQ(m.force_resistance[1].name, "lf");
  EXPECT_DOUBLE_EQ(m.force_resistance[1].contact[1], 0.02);

  ASSERT_TRUE(m.has_vision);
  const VisionPerception& v = m.vision;
  ASSERT_EQ(v.landmarks.size(), 2u);
  EXPECT_EQ(v.landmarks[0].name, "G1L");
  EXPECT_DOUBLE_EQ(v.landmarks[0].pol.distance, 14.61);
  EXPECT_EQ(v.landmarks[1].name, "F1L");
  EXPECT_DOUBLE_EQ(v.landmarks[1].pol.azimuth_deg, -40.88);
  ASSERT_TRUE(v.ball);
  EXPECT_DOUBLE_EQ(v.ball->elevation_deg, -0.17);
  ASSERT_EQ(v.players.size(), 1u);
  EXPECT_EQ(v.players[0].team, "Opp");
  EXPECT_EQ(v.players[0].id, 2);
  ASSERT_EQ(v.players[0].parts.size(), 2u);
  EXPECT_EQ(v.players[0].parts[1].name, "rlowerarm");
  EXPECT_DOUBLE_EQ(v.players[0].parts[1].pol.elevation_deg, -2.0);
  ASSERT_EQ(v.lines.size(), 1u);
  EXPECT_DOUBLE_EQ(v.lines[0].end.azimuth_deg, 42.85);
  ASSERT_TRUE(v.my_pos);
  EXPECT_DOUBLE_EQ((*v.my_pos)[0], -14.2);
  ASSERT_TRUE(v.my_orien);
  EXPECT_DOUBLE_EQ(*v.my_orien, 90);
  ASSERT_TRUE(v.ball_pos);
  EXPECT_DOUBLE_EQ((*v.ball_pos)[2], 0.04);
  EXPECT_EQ(m.unknown, 0);
}

TEST(Perceptors, FormatReproducesTheGoldenMessageByteForByte) {
  SexpParser parser;
  PerceptorMessage m;
  ASSERT_TRUE(ParsePerceptorMessage(kGoldenPercept, &parser, &m).ok());
  std::string out;
  AppendPerceptorMessage(m, &out);
  EXPECT_EQ(out, kGoldenPercept);
}

TEST(Perceptors, FormatPlacesSeeAndFrpByTheirAnchorsWhateverTheVectorOrder) {
  PerceptorMessage m;
  m.time = 1.0;
  m.joints = {{"hj1", 0}, {"hj2", 0}, {"rlj5", 1}, {"rlj6", 2}, {"llj5", 3}, {"llj6", 4}};
  // FRPs listed in another order; a toe FRP (type 4) and one without an anchor
  m.force_resistance = {{"xx", {}, {}}, {"lf1", {}, {}}, {"lf", {}, {}}, {"rf", {}, {}}};
  m.has_vision = true;
  std::string out;
  AppendPerceptorMessage(m, &out, 1);
  EXPECT_EQ(out,
            "(time (now 1.0))(HJ (n hj1) (ax 0.0))(HJ (n hj2) (ax 0.0))(See)"
            "(HJ (n rlj5) (ax 1.0))(FRP (n rf) (c 0.0 0.0 0.0) (f 0.0 0.0 0.0))"
            "(HJ (n rlj6) (ax 2.0))(HJ (n llj5) (ax 3.0))(FRP (n lf) (c 0.0 0.0 0.0) (f 0.0 0.0 "
            "0.0))(HJ (n llj6) (ax 4.0))(FRP (n lf1) (c 0.0 0.0 0.0) (f 0.0 0.0 0.0))"
            "(FRP (n xx) (c 0.0 0.0 0.0) (f 0.0 0.0 0.0))");
  // no joints at all: See and FRPs still come out
  PerceptorMessage bare;
  bare.has_vision = true;
  bare.vision.ball = Polar{1, 2, 3};
  bare.force_resistance = {{"rf", {}, {1, 2, 3}}};
  out.clear();
  AppendPerceptorMessage(bare, &out);
  EXPECT_EQ(out,
            "(See (B (pol 1.00 2.00 3.00)))(FRP (n rf) (c 0.00 0.00 0.00) (f 1.00 2.00 3.00))");
}

TEST(Perceptors, RoundTripThroughFormatAndParse) {
  PerceptorMessage m;
  m.time = 123.46;
  m.has_game_state = true;
  m.game_state.time = 42.5;
  m.game_state.play_mode = "direct_free_kick_right";  // longer than the small-string buffer
  m.gyro = GyroPerception{"torso", {1.25, -2.5, 3.75}};
  for (int i = 0; i < 22; ++i) {
    std::string name = "j";
    name += std::to_string(i);
    m.joints.push_back({name, i * 1.5 - 10});
  }
  m.has_vision = true;
  m.vision.landmarks = {{"F2R", {10, 20, -5}}};
  m.vision.players = {{"TeamWithAVeryLongName", 11, {{"lfoot", {1, 2, 3}}}}, {"B", 3, {}}};
  std::string out;
  AppendPerceptorMessage(m, &out);
  SexpParser parser;
  PerceptorMessage back;
  ASSERT_TRUE(ParsePerceptorMessage(out, &parser, &back).ok()) << out;
  EXPECT_EQ(back, m);
  // parsing a message without See into the same struct: has_vision off, the rest equal
  PerceptorMessage no_vision = m;
  no_vision.has_vision = false;
  out.clear();
  AppendPerceptorMessage(no_vision, &out);
  ASSERT_TRUE(ParsePerceptorMessage(out, &parser, &back).ok());
  EXPECT_FALSE(back.has_vision);
  EXPECT_EQ(back, no_vision);
}

TEST(Perceptors, UnknownPerceptorsAndFieldsAreSkipped) {
  SexpParser parser;
  PerceptorMessage m;
  const ParseStatus st = ParsePerceptorMessage(
      "(time (now 1.00))(TCH (n bumper) (val 0))(foo)(GS (t 1.00) (pm PlayOn) (new 3))"
      "(HJ (n hj1) (ax 1.00) (rt 5.00))(See (X1 7) (B (pol 1 2 3)) (weird (stuff)))",
      &parser, &m);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(m.unknown, 2);
  EXPECT_EQ(m.game_state.play_mode, "PlayOn");
  ASSERT_EQ(m.joints.size(), 1u);
  EXPECT_EQ(m.joints[0].angle_deg, 1.0);
  ASSERT_TRUE(m.vision.ball);
  EXPECT_TRUE(m.vision.landmarks.empty());
}

// rcssserver3d sent a line end of nan in CI (the kickoff kicker's trial failed as a world
// fault): such a line is dropped and counted, the message stands
TEST(Perceptors, ALineWithANanEndIsDroppedNotAFault) {
  SexpParser parser;
  PerceptorMessage m;
  ASSERT_TRUE(
      ParsePerceptorMessage("(See (L (pol 1 2 3) (pol nan -nan 4)) (L (pol 5 6 7) (pol 8 9 10)))",
                            &parser, &m)
          .ok());
  EXPECT_EQ(m.vision.lines.size(), 1u);
  EXPECT_EQ(m.vision.skipped_lines, 1);
  EXPECT_FALSE(ParsePerceptorMessage("(See (L (pol 1 2 3) (pol nan x 4)))", &parser, &m).ok());
  EXPECT_FALSE(ParsePerceptorMessage("(See (L (pol nan 2 3)))", &parser, &m).ok());
}

TEST(Perceptors, MalformedKnownPerceptorsFailWithTheirOffset) {
  const std::vector<std::string> bad = {
      "(HJ (n hj1))",
      "(HJ (n hj1) (ax))",
      "(HJ (n hj1) (ax abc))",
      "(HJ (n) (ax 1))",
      "(HJ (n hj1) (ax 1 2))",
      "(GS (t x))",
      "(GS (team middle))",
      "(GS (unum 1.5))",
      "(time (now))",
      "(time 1)",
      "(GYR (n torso) (rt 1 2))",
      "(ACC (a 1 2 3))",
      "(FRP (n lf) (c 1 2 3))",
      "(See (B (pol 1 2)))",
      "(See (B (pol 1 2 nan)))",
      "(See (P (team A) (id x)))",
      "(See (P (team A) (head (pol 1 2))))",
      "(See (L (pol 1 2 3)))",
      "(See (mypos 1 2))",
      "(hear 1.0)",
      "(hear 1.0 self (x))",
      "(hear A B C D)",
      "()",
      "((HJ) 1)",
  };
  SexpParser parser;
  PerceptorMessage m;
  for (const std::string& b : bad) {
    const std::string text = "(time (now 1.00))" + b;
    const ParseStatus st = ParsePerceptorMessage(text, &parser, &m);
    EXPECT_EQ(st.code, ParseError::kMalformed) << b << " -> " << st.ToString();
    EXPECT_GE(st.offset, 17u) << b;  // points into the bad perceptor
    EXPECT_LT(st.offset, text.size()) << b;
    EXPECT_NE(st.detail, nullptr) << b;
  }
  // syntax errors come through unchanged
  EXPECT_EQ(ParsePerceptorMessage("(HJ (n hj1) (ax 1)", &parser, &m).code,
            ParseError::kUnclosedList);
}

// ---- effectors ----

AgentMessage FullAgentMessage() {
  AgentMessage m;
  m.scene = SceneEffector{"rsg/agent/nao/nao_hetero.rsg", 4};
  m.init = InitEffector{7, "KSOBI"};
  m.beam = BeamEffector{-10.5, 2.25, -90};
  for (const char* n : {"he1", "he2", "lae1", "rae4", "lle1", "lle7", "rle6"})
    m.hinges.push_back({n, -0.123});
  m.hinges[0].velocity = 5.5;
  m.say = "hello_KSOBI";
  m.pass = true;
  m.syn = true;
  return m;
}

TEST(Effectors, FormatIsTheProtocolsSpelling) {
  AgentMessage m;
  m.scene = SceneEffector{};
  m.syn = true;
  std::string out;
  AppendAgentMessage(m, &out);
  EXPECT_EQ(out, "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");

  out.clear();
  AppendAgentMessage(FullAgentMessage(), &out, 2);
  EXPECT_EQ(out,
            "(scene rsg/agent/nao/nao_hetero.rsg 4)(init (unum 7)(teamname KSOBI))"
            "(beam -10.50 2.25 -90.00)(he1 5.50)(he2 -0.12)(lae1 -0.12)(rae4 -0.12)"
            "(lle1 -0.12)(lle7 -0.12)(rle6 -0.12)(say hello_KSOBI)(pass)(syn)");

  AgentMessage legacy;
  legacy.scene = SceneEffector{"rsg/agent/nao/nao.rsg", -1};
  out.clear();
  AppendAgentMessage(legacy, &out);
  EXPECT_EQ(out, "(scene rsg/agent/nao/nao.rsg)");
}

TEST(Effectors, RoundTrip) {
  const AgentMessage m = FullAgentMessage();
  std::string out;
  AppendAgentMessage(m, &out);
  SexpParser parser;
  AgentMessage back;
  ASSERT_TRUE(ParseAgentMessage(out, &parser, &back).ok()) << out;
  EXPECT_EQ(back, m);
  // a second parse into the same struct starts from scratch
  ASSERT_TRUE(ParseAgentMessage("(he1 1)", &parser, &back).ok());
  AgentMessage only;
  only.hinges = {{"he1", 1}};
  EXPECT_EQ(back, only);
}

TEST(Effectors, ParsesOtherAgentsSpellings) {
  SexpParser parser;
  AgentMessage m;
  const ParseStatus st = ParseAgentMessage(
      "(scene rsg/agent/nao/nao.rsg) (init (teamname Other) (unum 0))\n(he1 1)(he2 -3.5e-1)"
      "(lle3 +2)(foo 1)(beam 1 2 3)(syn)",
      &parser, &m);
  ASSERT_TRUE(st.ok()) << st.ToString();
  ASSERT_TRUE(m.scene);
  EXPECT_EQ(m.scene->path, "rsg/agent/nao/nao.rsg");
  EXPECT_EQ(m.scene->robot_type, -1);
  ASSERT_TRUE(m.init);
  EXPECT_EQ(m.init->team_name, "Other");
  EXPECT_EQ(m.init->unum, 0);
  ASSERT_EQ(m.hinges.size(), 3u);
  EXPECT_EQ(m.hinges[1].velocity, -0.35);
  EXPECT_EQ(m.hinges[2].name, "lle3");
  EXPECT_EQ(m.hinges[2].velocity, 2);
  EXPECT_EQ(m.unknown, 1);
  ASSERT_TRUE(m.beam);
  EXPECT_EQ(m.beam->rot_deg, 3);
  EXPECT_TRUE(m.syn);
  EXPECT_FALSE(m.pass);
  EXPECT_FALSE(m.say);
}

TEST(Effectors, MalformedKnownEffectorsFail) {
  const std::vector<std::string> bad = {
      "(he1)",
      "(he1 x)",
      "(he1 1 2)",
      "(he1 (1))",
      "(beam 1 2)",
      "(beam 1 2 x)",
      "(beam 1 2 3 4)",
      "(init (unum 1))",
      "(init (unum x)(teamname A))",
      "(init (teamname))",
      "(say)",
      "(say a b)",
      "(say (a))",
      "(scene)",
      "(scene a b c)",
      "(scene a 1.5)",
      "()",
      "((syn))",
  };
  SexpParser parser;
  AgentMessage m;
  for (const std::string& b : bad) {
    const std::string text = "(syn)" + b;
    const ParseStatus st = ParseAgentMessage(text, &parser, &m);
    EXPECT_EQ(st.code, ParseError::kMalformed) << b << " -> " << st.ToString();
    EXPECT_GE(st.offset, 5u) << b;
  }
  // names that only look like hinge effectors are unknown, not malformed
  ASSERT_TRUE(ParseAgentMessage("(e1 1)(he 1)(hex1 1)(HE1 1)(he1x 2)", &parser, &m).ok());
  EXPECT_EQ(m.unknown, 5);
  EXPECT_TRUE(m.hinges.empty());
}

TEST(Effectors, SayRule) {
  EXPECT_TRUE(IsValidSayMessage("hello_KSOBI"));
  EXPECT_TRUE(IsValidSayMessage(std::string(20, 'a')));
  EXPECT_FALSE(IsValidSayMessage(std::string(21, 'a')));
  EXPECT_FALSE(IsValidSayMessage(""));
  EXPECT_FALSE(IsValidSayMessage("a b"));
  EXPECT_FALSE(IsValidSayMessage("a(b"));
  EXPECT_FALSE(IsValidSayMessage("a\x7f"));
  EXPECT_FALSE(IsValidSayMessage("\xc3\xa9"));
}

TEST(Sides, Names) {
  EXPECT_EQ(SideName(Side::kLeft), "left");
  EXPECT_EQ(SideName(Side::kRight), "right");
  EXPECT_EQ(SideFromName("Left"), Side::kLeft);
  EXPECT_EQ(SideFromName("right"), Side::kRight);
  EXPECT_FALSE(SideFromName("LEFT"));
}

}  // namespace
}  // namespace ksobi::net
