// End to end over loopback: the server in-process, driven cycle by cycle from the test
// thread; clients are plain net sockets. No timing assertions: every wait is a bound.

#include "ksobi/server/server.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/server/test/server_test_util.h"

namespace ksobi::server {
namespace {

using namespace test_util;  // NOLINT

TEST(ServerTest, BindsEphemeralPorts) {
  Server s(TestConfig());
  EXPECT_GT(s.agent_port(), 0);
  EXPECT_GT(s.monitor_port(), 0);
  EXPECT_NE(s.agent_port(), s.monitor_port());
  EXPECT_EQ(s.num_robots(), 0);
}

TEST(ServerTest, RejectsBadConfig) {
  ServerConfig c = TestConfig();
  c.max_agents = 0;
  EXPECT_THROW(Server{c}, InputError);
  c = TestConfig();
  c.nao_types = {7};
  EXPECT_THROW(Server{c}, InputError);
}

TEST(ServerTest, AgentJoinsBeamsAndMovesAJoint) {
  Server s(TestConfig());
  Client a(s.agent_port());
  a.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  Cycle(s);
  EXPECT_EQ(s.num_robots(), 1);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  ASSERT_TRUE(m.time.has_value());
  EXPECT_EQ(m.game_state.play_mode, "BeforeKickOff");
  EXPECT_FALSE(m.game_state.unum.has_value());
  EXPECT_EQ(m.joints.size(), 22u);
  EXPECT_TRUE(m.has_vision);  // the first percept has a See

  a.Send("(init (unum 7)(teamname ksobi))(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  ASSERT_TRUE(m.game_state.unum.has_value());
  EXPECT_EQ(*m.game_state.unum, 7);
  EXPECT_EQ(m.game_state.team, net::Side::kLeft);
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  EXPECT_FALSE(m.game_state.unum.has_value());  // only in the first GS after the init

  a.Send("(beam -3 1 0)(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  const Vec3 torso = s.world().perception(0).torso_pos;
  EXPECT_NEAR(torso.x(), -3.0, 0.1);  // beam noise is 0.05 m at most
  EXPECT_NEAR(torso.y(), 1.0, 0.1);

  // he1 at 1 rad/s: not applied in the next step (one cycle latency), then the head turns
  a.Send("(he1 1.0)(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  ASSERT_NE(FindJoint(m, "hj1"), nullptr);
  EXPECT_NEAR(FindJoint(m, "hj1")->angle_deg, 0.0, 0.3);
  double last = 0;
  for (int i = 0; i < 10; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m));
    last = FindJoint(m, "hj1")->angle_deg;
  }
  // ten cycles at 1 rad/s = 11.5 deg, minus the motor's spin-up
  EXPECT_GT(last, 8.0);
  EXPECT_LT(last, 13.0);
  EXPECT_NEAR(FindJoint(m, "hj2")->angle_deg, 0.0, 1.0);
}

TEST(ServerTest, TrainerPlacesBallAndChangesPlayMode) {
  Server s(TestConfig());
  Client a(s.agent_port());
  Join(s, a, "ksobi");
  Client t(s.monitor_port());
  s.Poll(kWaitMs);  // accepted: a full state now, then an update every cycle
  // the robot at (-1, 0) facing +x, the ball 2 m in front of it
  a.Send("(beam -1 0 0)(syn)");
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  t.Send("(playMode PlayOn)(ball (pos 1 0 0.042)(vel 0 0 0))");
  s.Poll(kWaitMs);  // the trainer's message arrives; applied with the next cycle
  bool saw_ball = false, play_on = false;
  for (int i = 0; i < 4; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m));
    play_on = play_on || m.game_state.play_mode == "PlayOn";
    if (m.has_vision && m.vision.ball) {
      saw_ball = true;
      EXPECT_NEAR(m.vision.ball->distance, 2.05, 0.2);
      EXPECT_NEAR(m.vision.ball->azimuth_deg, 0.0, 12.0);  // beam noise: +/-10 deg
      EXPECT_LT(m.vision.ball->elevation_deg, -5.0);       // the ball is below the head
    }
  }
  EXPECT_TRUE(play_on);
  EXPECT_TRUE(saw_ball);
  // the monitor stream: a full state first, which shows the robot and the ball
  net::MonitorDecoder dec;
  std::string payload;
  ASSERT_TRUE(t.Receive(&payload));
  ASSERT_TRUE(dec.Parse(payload).ok());
  EXPECT_TRUE(dec.last_was_full());
  ASSERT_EQ(dec.state().robots.size(), 1u);
  EXPECT_EQ(dec.state().team_left, "ksobi");
  // the following deltas, one per cycle (the beam's and four more), up to the last cycle
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(t.Receive(&payload));
    ASSERT_TRUE(dec.Parse(payload).ok());
  }
  EXPECT_FALSE(dec.last_was_full());
  EXPECT_EQ(dec.play_mode_name(), "PlayOn");
  EXPECT_NEAR(dec.state().ball[0], 1.0, 0.05);
  EXPECT_NEAR(dec.state().robots[0].torso[12], -1.0, 0.15);
  // reqfullstate: the next update is a full state
  t.Send("(reqfullstate)");
  s.Poll(kWaitMs);
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(t.Receive(&payload));
  ASSERT_TRUE(dec.Parse(payload).ok());
  EXPECT_TRUE(dec.last_was_full());
}

TEST(ServerTest, SyncModeWaitsForSyn) {
  Server s(TestConfig());
  Client a(s.agent_port());
  a.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  EXPECT_EQ(s.cycles(), 1);
  // an effector without syn does not finish the agent's cycle
  a.Send("(he1 0.5)");
  EXPECT_EQ(s.RunCycle(100), CycleStatus::kNotReady);
  EXPECT_EQ(s.cycles(), 1);
  EXPECT_FALSE(s.ReadyToStep());
  a.Send("(syn)");
  Cycle(s);
  EXPECT_EQ(s.cycles(), 2);
  ASSERT_TRUE(a.ReceivePercept(&m));
  // a second agent joins: now both syns are needed
  Client b(s.agent_port());
  b.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  EXPECT_EQ(s.RunCycle(100), CycleStatus::kNotReady);
  a.Send("(syn)");
  Cycle(s);
  EXPECT_EQ(s.num_robots(), 2);
}

TEST(ServerTest, PerceptorMessageHasTheServersPartsInOrder) {
  Server s(TestConfig());
  Client a(s.agent_port());
  Join(s, a, "golden");
  // stand for a while so that the feet touch the ground
  net::PerceptorMessage m;
  std::string raw;
  for (int i = 0; i < 19; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m, &raw));
  }
  // the 22nd percept: (22 - 1) % 3 == 0, so it has a See
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m, &raw));
  ASSERT_TRUE(m.has_vision) << raw;
  ASSERT_EQ(raw.rfind("(time (now ", 0), 0u) << raw;
  // the parts in the server's order
  const std::vector<std::string> order = {
      "(time ",       "(GS ",         "(GYR (n torso)", "(ACC (n torso)", "(HJ (n hj1)",
      "(HJ (n hj2)",  "(See ",        "(HJ (n raj1)",   "(HJ (n raj4)",   "(HJ (n laj1)",
      "(HJ (n rlj1)", "(HJ (n rlj5)", "(FRP (n rf)",    "(HJ (n rlj6)",   "(HJ (n llj1)",
      "(HJ (n llj5)", "(FRP (n lf)",  "(HJ (n llj6)"};
  size_t pos = 0;
  for (const std::string& part : order) {
    const size_t at = raw.find(part, pos);
    ASSERT_NE(at, std::string::npos) << part << " missing or out of order in " << raw;
    pos = at + part.size();
  }
  // 2-decimal numbers, scores and play mode
  EXPECT_NE(raw.find("(sl 0) (sr 0)"), std::string::npos) << raw;
  EXPECT_NE(raw.find("(pm BeforeKickOff)"), std::string::npos) << raw;
  EXPECT_NE(raw.find("(now 0.44)"), std::string::npos) << raw;  // 22 cycles
  // parsed: every joint, standing on both feet, the landmarks in view
  ASSERT_EQ(m.joints.size(), 22u);
  EXPECT_EQ(m.joints[2].name, "raj1");
  EXPECT_EQ(m.joints[10].name, "rlj1");
  EXPECT_EQ(m.joints[16].name, "llj1");
  ASSERT_EQ(m.force_resistance.size(), 2u);
  EXPECT_GT(m.force_resistance[0].force[2] + m.force_resistance[1].force[2], 30.0);
  ASSERT_TRUE(m.accelerometer.has_value());
  EXPECT_NEAR(m.accelerometer->acceleration[2], 9.81, 1.5);
  // the robot at its start slot (-14.2, 9.2) looks along +x: F1R and F2R ahead, lines
  bool f1r = false;
  for (const auto& l : m.vision.landmarks) f1r = f1r || l.name == "F1R";
  EXPECT_TRUE(f1r);
  EXPECT_FALSE(m.vision.lines.empty());
  for (const auto& l : m.vision.landmarks) {
    EXPECT_LE(std::abs(l.pol.azimuth_deg), 61.0);
    EXPECT_NE(l.name, "F1L");  // behind it
  }
  // the agent sees its own arms or feet
  ASSERT_FALSE(m.vision.players.empty());
  EXPECT_EQ(m.vision.players[0].team, "golden");
}

TEST(ServerTest, TeamsUniformsAndAThirdTeam) {
  Server s(TestConfig());
  Client a(s.agent_port()), b(s.agent_port()), c(s.agent_port());
  a.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 0)(teamname A))(syn)");
  b.Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname B))(syn)");
  c.Send("(scene rsg/agent/nao/nao_hetero.rsg 4)(init (unum 0)(teamname C))(syn)");
  s.Poll(kWaitMs);
  s.Poll(100);
  // the third team is refused
  EXPECT_TRUE(c.Closed());
  for (int i = 0; i < 3 && s.num_agents() > 2; ++i) s.Poll(100);
  EXPECT_EQ(s.num_agents(), 2);
  Cycle(s);
  net::PerceptorMessage ma, mb;
  ASSERT_TRUE(a.ReceivePercept(&ma));
  ASSERT_TRUE(b.ReceivePercept(&mb));
  EXPECT_EQ(ma.game_state.team, net::Side::kLeft);
  EXPECT_EQ(mb.game_state.team, net::Side::kRight);
  EXPECT_EQ(*ma.game_state.unum, 1);
  EXPECT_EQ(*mb.game_state.unum, 1);
  // the right team's start slot is mirrored
  EXPECT_GT(s.world().perception(1).torso_pos.x(), 10.0);
  EXPECT_LT(s.world().perception(0).torso_pos.x(), -10.0);
  // the right team beams in its own view: (-2, 1) is world (2, -1)
  b.Send("(beam -2 1 0)(say hi_there)(syn)");
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&ma));
  ASSERT_TRUE(b.ReceivePercept(&mb));
  EXPECT_NEAR(s.world().perception(1).torso_pos.x(), 2.0, 0.1);
  EXPECT_NEAR(s.world().perception(1).torso_pos.y(), -1.0, 0.1);
  // both hear the say: the speaker as self, the other with a direction
  ASSERT_EQ(mb.hear.size(), 1u);
  EXPECT_TRUE(mb.hear[0].self);
  EXPECT_EQ(mb.hear[0].message, "hi_there");
  ASSERT_EQ(ma.hear.size(), 1u);
  EXPECT_FALSE(ma.hear[0].self);
  EXPECT_EQ(ma.hear[0].team, "B");
  // a leaves: the world keeps b where it was
  a.Close();
  for (int i = 0; i < 5 && s.num_agents() > 1; ++i) s.Poll(100);
  ASSERT_EQ(s.num_agents(), 1);
  b.Send("(syn)");
  Cycle(s);
  EXPECT_EQ(s.num_robots(), 1);
  EXPECT_NEAR(s.world().perception(0).torso_pos.x(), 2.0, 0.1);
}

// ---- malformed input: the bad client is dropped, a good one is served ----

struct BadInput {
  const char* name;
  std::string bytes;  // what the bad client sends (then it closes, unless `stay`)
  bool stay = false;  // keep the connection open (silent client)
  bool dropped = true;
  friend void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }
};

std::string Frame(std::string_view payload) {
  std::string out;
  net::AppendFrame(&out, payload);
  return out;
}

std::vector<BadInput> BadInputs() {
  std::string garbage = Frame(std::string("\x01\x02\xff\xfe\x00\x7f(syn)", 11));
  std::string too_long("\x7f\xff\xff\xff", 4);
  too_long += "(syn)";
  return {
      {"truncated_length_then_disconnect", std::string("\x00\x00", 2)},
      {"payload_cut_then_disconnect", Frame("(scene rsg/agent/nao/nao.rsg)").substr(0, 12)},
      {"length_over_limit", too_long, true},
      {"unbalanced_open", Frame("(scene rsg/agent/nao/nao.rsg)(syn"), true},
      {"unbalanced_close", Frame("(syn))"), true},
      {"binary_garbage", garbage, true},
      {"unframed_text", "(scene rsg/agent/nao/nao.rsg)(syn)", true},
      {"silent", "", true, false},
  };
}

class MalformedTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(MalformedTest, AgentPortKeepsServingAGoodClient) {
  const BadInput& bad = GetParam();
  Server s(TestConfig());
  Client evil(s.agent_port());
  if (!bad.bytes.empty()) evil.SendRaw(bad.bytes);
  if (!bad.stay) evil.Close();
  s.Poll(kWaitMs);
  for (int i = 0; i < 5 && s.summary().dropped == 0 && bad.dropped; ++i) s.Poll(100);
  EXPECT_EQ(s.summary().dropped, bad.dropped ? 1 : 0);
  Client good(s.agent_port());
  good.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  for (int i = 0; i < 3; ++i) {
    Cycle(s);
    net::PerceptorMessage m;
    ASSERT_TRUE(good.ReceivePercept(&m));
    EXPECT_EQ(m.joints.size(), 22u);
    good.Send("(he1 0.1)(syn)");
  }
  EXPECT_EQ(s.cycles(), 3);
  EXPECT_EQ(s.num_robots(), 1);
  EXPECT_EQ(s.num_agents(), bad.dropped ? 1 : 2);
  if (bad.dropped && bad.stay) {
    EXPECT_TRUE(evil.Closed());
  }
}

TEST_P(MalformedTest, MonitorPortKeepsServingAGoodClient) {
  const BadInput& bad = GetParam();
  Server s(TestConfig());
  Client evil(s.monitor_port());
  if (!bad.bytes.empty()) evil.SendRaw(bad.bytes);
  if (!bad.stay) evil.Close();
  s.Poll(kWaitMs);
  for (int i = 0; i < 5 && s.summary().dropped == 0 && bad.dropped; ++i) s.Poll(100);
  EXPECT_EQ(s.summary().dropped, bad.dropped ? 1 : 0);
  Client agent(s.agent_port());
  Client trainer(s.monitor_port());
  agent.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 3)(teamname T))(syn)");
  trainer.Send("(playMode PlayOn)");
  s.Poll(kWaitMs);
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(agent.ReceivePercept(&m));
  agent.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(agent.ReceivePercept(&m));
  EXPECT_EQ(m.game_state.play_mode, "PlayOn");
  std::string payload;
  ASSERT_TRUE(trainer.Receive(&payload));
  net::MonitorDecoder dec;
  EXPECT_TRUE(dec.Parse(payload).ok());
}

INSTANTIATE_TEST_SUITE_P(BadClients, MalformedTest, ::testing::ValuesIn(BadInputs()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ServerTest, MonitorGetsAFullStateOnConnectAndMovesAnAgent) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  s.Poll(kWaitMs);
  std::string payload;
  ASSERT_TRUE(t.Receive(&payload));  // before any cycle: the server waits for agents
  net::MonitorDecoder dec;
  ASSERT_TRUE(dec.Parse(payload).ok());
  EXPECT_TRUE(dec.last_was_full());
  EXPECT_EQ(dec.play_mode_name(), "BeforeKickOff");
  EXPECT_TRUE(dec.state().robots.empty());
  Client a(s.agent_port());
  Join(s, a, "movers", 5);
  // the trainer's move: an absolute yaw of the model frame, -90 faces +x
  t.Send("(agent (unum 5)(team Left)(move -3 2 0.4 -90))(time 42)(score (left 2))");
  s.Poll(kWaitMs);
  a.Send("(syn)");
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  const sim::Perception& p = s.world().perception(0);
  EXPECT_NEAR(p.torso_pos.x(), -3.0, 0.05);
  EXPECT_NEAR(p.torso_pos.y(), 2.0, 0.05);
  EXPECT_NEAR(sim::Heading(p.torso_rot), 0.0, 2.0);
  EXPECT_NEAR(m.game_state.time, 42.0, 0.05);
  EXPECT_EQ(m.game_state.score_left.value_or(-1), 2);
  EXPECT_EQ(m.game_state.score_right.value_or(-1), 0);
  // moved into the opponent half before the kick-off: the referee pushes it out, as
  // rcssserver3d's does (2.5 m from the halfway line)
  t.Send("(agent (unum 5)(team Left)(move 3 2 0.4 -90))");
  s.Poll(kWaitMs);
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  EXPECT_NEAR(s.world().perception(0).torso_pos.x(), -2.5, 0.05);
  EXPECT_NEAR(s.world().perception(0).torso_pos.y(), 2.0, 0.05);
}

TEST(ServerTest, AbsurdTrainerValuesAreRefusedAndTheGameGoesOn) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  Client a(s.agent_port());
  Join(s, a, "steady", 5);
  t.Send(
      "(playMode PlayOn)(time 100)(score (left 2)(right 1))(agent (unum 5)(team Left)(move -3 1 "
      "0.4 -90))");
  s.Poll(kWaitMs);
  a.Send("(syn)");
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  // each of these faulted the physics and reset the match to 0:0 at 0 s, BeforeKickOff
  t.Send(
      "(ball (pos 1e308 0 0))(ball (vel 1e308 0 0))(ball (pos 0 0 -1e6))"
      "(agent (unum 5)(team Left)(move 1e300 0 0.4 0))(agent (unum 5)(team Left)(move 0 0 0.4 "
      "1e308))(agent (unum 5)(team Left)(pos 0 -1e9 0.4))(time 1e308)(time -1)"
      "(score (left -5))");
  s.Poll(kWaitMs);
  for (int i = 0; i < 5; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m));
  }
  EXPECT_EQ(m.game_state.play_mode, "PlayOn");
  EXPECT_NEAR(m.game_state.time, 100.12, 0.05);  // six cycles after (time 100)
  EXPECT_EQ(m.game_state.score_left.value_or(-1), 2);
  EXPECT_EQ(m.game_state.score_right.value_or(-1), 1);
  const sim::Perception& p = s.world().perception(0);
  EXPECT_NEAR(p.torso_pos.x(), -3.0, 0.1);  // where the sane move put it
  EXPECT_NEAR(p.ball_pos.x(), 0.0, 0.05);   // the ball still on its spot
  EXPECT_FALSE(s.world().fault().active);
  // a sane value after them is applied
  t.Send("(time 200)");
  s.Poll(kWaitMs);
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  EXPECT_NEAR(m.game_state.time, 200.0, 0.05);
}

TEST(ServerTest, KillSimStops) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  t.Send("(killsim)");
  std::atomic<bool> stop{false};
  const ServeSummary sum = s.Run(stop);
  EXPECT_TRUE(s.stopped());
  EXPECT_EQ(sum.reason, "killsim");
}

TEST(ServerTest, ServerFullRefusesAgents) {
  ServerConfig c = TestConfig();
  c.max_agents = 1;
  Server s(c);
  Client a(s.agent_port()), b(s.agent_port());
  a.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  s.Poll(kWaitMs);
  b.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  EXPECT_TRUE([&] {
    for (int i = 0; i < 10 && s.num_agents() > 1; ++i) s.Poll(100);
    return s.num_agents() == 1;
  }());
  EXPECT_TRUE(b.Closed());
  Cycle(s);
  EXPECT_EQ(s.num_robots(), 1);
}

// ---- the league's kick-optimization set-up (rcssserver3d's kickopt configuration with the
// ground-truth perceptors; UT Austin Villa's fixedKickAgent, skill-formats.md 2) ----

ServerConfig KickOptConfig() {
  ServerConfig c = TestConfig();
  c.ground_truth = true;
  c.beam_noise = false;
  return c;
}

// what the agent last read from a See's ground-truth items
struct Truth {
  Vec3 me = Vec3::Zero();
  double orien = 0;
  Vec3 ball = Vec3::Zero();
  int sees = 0;  // See percepts read
};

// records the ground truth of a percept with a See (every See must carry it)
void RecordTruth(const net::PerceptorMessage& m, Truth* truth) {
  if (!m.has_vision) return;
  const net::VisionPerception& v = m.vision;
  ASSERT_TRUE(v.my_pos && v.my_orien && v.ball_pos);
  truth->me = Vec3((*v.my_pos)[0], (*v.my_pos)[1], (*v.my_pos)[2]);
  truth->orien = *v.my_orien;
  truth->ball = Vec3((*v.ball_pos)[0], (*v.ball_pos)[1], (*v.ball_pos)[2]);
  ++truth->sees;
}

// one cycle of a scripted agent: sends `actions` and (syn), steps, reads the percept and
// records its ground truth; *raw is the payload
void AgentCycle(Server& s, Client& a, const std::string& actions, Truth* truth,
                net::PerceptorMessage* m, std::string* raw = nullptr) {
  a.Send(actions + "(syn)");
  Cycle(s);
  std::string payload;
  ASSERT_TRUE(a.ReceivePercept(m, &payload));
  if (raw) *raw = payload;
  RecordTruth(*m, truth);
}

// hinge velocities that bring every joint of the last percept back to 0 (a crude stand)
std::string StandCommand(const net::PerceptorMessage& m) {
  std::string out;
  for (const auto& j : m.joints) {
    std::string effector = j.name;
    effector[effector.find('j')] = 'e';  // hj1 -> he1, rlj3 -> rle3
    out += "(" + effector + " " + std::to_string(-10.0 * DegToRad(j.angle_deg)) + ")";
  }
  return out;
}

// UT's beam check after the 3 s wait: own position within 0.1 m of the beam point, heading
// within 3 deg, the ball within 0.1 m of the centre
bool UtBeamCheckPasses(const Truth& t, double x, double y, double deg) {
  return std::hypot(t.me.x() - x, t.me.y() - y) < 0.1 && std::abs(WrapDeg(t.orien - deg)) < 3 &&
         t.ball.head<2>().norm() < 0.1;
}

TEST(KickOptTest, GroundTruthExactBeamsAKickAndTheTrialReset) {
  Server s(KickOptConfig());
  Client a(s.agent_port());
  Join(s, a, "UTAustinVilla", 2);
  Client t(s.monitor_port());
  s.Poll(kWaitMs);
  net::PerceptorMessage m;
  Truth truth;
  std::string raw;

  // trial 1: beam to the kick's offset from the ball, stand 3 s (UT's INIT_WAIT_TIME)
  AgentCycle(s, a, "(beam -0.2 0.05 10)", &truth, &m);
  for (int i = 0; i < 150; ++i) AgentCycle(s, a, "", &truth, &m, &raw);
  ASSERT_GT(truth.sees, 45);
  EXPECT_TRUE(UtBeamCheckPasses(truth, -0.2, 0.05, 10))
      << truth.me.transpose() << " " << truth.orien << " " << truth.ball.transpose();
  // no beam noise: far inside UT's tolerances
  // (the embedded robot, standing with every joint at 0, leans and creeps ~2 cm in 3 s;
  // rcssserver3d's stays at the beam point to the printed centimetre)
  EXPECT_NEAR(truth.me.x(), -0.2, 0.03);
  EXPECT_NEAR(truth.me.y(), 0.05, 0.03);
  EXPECT_NEAR(truth.orien, 10.0, 1.0);
  // mypos is the head centre (0.155 m above the standing torso's), ballpos the ball centre
  const Vec3 torso = s.world().perception(0).torso_pos;
  EXPECT_NEAR(truth.me.x(), torso.x(), 0.02);
  EXPECT_NEAR(truth.me.z() - torso.z(), 0.155, 0.01);
  EXPECT_NEAR(truth.ball.z(), 0.042, 0.006);
  // the items as rcssserver3d 0.7.3 writes them: after the players, before the lines
  // (the See of the last percept: 151 percepts since the init, 151 % 3 != 0, so find one)
  while (!m.has_vision) AgentCycle(s, a, "", &truth, &m, &raw);
  const std::regex items(
      R"(\) \(mypos -?\d+\.\d\d -?\d+\.\d\d \d+\.\d\d\) \(myorien -?\d+\.\d\d\) )"
      R"(\(ballpos -?\d+\.\d\d -?\d+\.\d\d \d+\.\d\d\) \(L \(pol )");
  EXPECT_TRUE(std::regex_search(raw, items)) << raw;
  EXPECT_LT(raw.find("(P (team UTAustinVilla) (id 2)"), raw.find("(mypos "));

  // the kick-off, then the right leg swings through the ball (hip pitch forward)
  t.Send("(playMode KickOff_Left)");
  s.Poll(kWaitMs);
  AgentCycle(s, a, "", &truth, &m);
  EXPECT_EQ(m.game_state.play_mode, "KickOff_Left");
  const double ball_x0 = truth.ball.x();
  for (int i = 0; i < 10; ++i) AgentCycle(s, a, "(rle3 7)(rle4 -2)", &truth, &m);
  for (int i = 0; i < 60; ++i) AgentCycle(s, a, "(rle3 0)(rle4 0)", &truth, &m);
  EXPECT_GT(truth.ball.x() - ball_x0, 0.2) << truth.ball.transpose();
  EXPECT_EQ(m.game_state.play_mode, "PlayOn");  // the kick-off was taken
  Vec3 ball;
  Quat rot;
  s.world().BodyPose(s.world().model().ball_body(), &ball, &rot);
  EXPECT_NEAR(truth.ball.x(), ball.x(), 0.05);  // the last See is up to 2 cycles old

  // trial 2: BeforeKickOff puts the ball back at the centre and the beam re-places the robot
  t.Send("(playMode BeforeKickOff)");
  s.Poll(kWaitMs);
  for (int i = 0; i < 4; ++i) AgentCycle(s, a, StandCommand(m), &truth, &m);
  EXPECT_EQ(m.game_state.play_mode, "BeforeKickOff");
  EXPECT_LT(truth.ball.head<2>().norm(), 0.01) << truth.ball.transpose();
  for (int i = 0; i < 50; ++i) AgentCycle(s, a, StandCommand(m), &truth, &m);
  AgentCycle(s, a, "(beam -0.3 -0.1 -20)", &truth, &m);
  for (int i = 0; i < 150; ++i) AgentCycle(s, a, StandCommand(m), &truth, &m);
  EXPECT_TRUE(UtBeamCheckPasses(truth, -0.3, -0.1, -20))
      << truth.me.transpose() << " " << truth.orien << " " << truth.ball.transpose();
}

TEST(KickOptTest, GroundTruthIsInEachTeamsView) {
  Server s(KickOptConfig());
  Client l(s.agent_port()), r(s.agent_port());
  l.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 1)(teamname left))(syn)");
  s.Poll(kWaitMs);  // the first team name is Left
  r.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 1)(teamname right))(syn)");
  s.Poll(kWaitMs);
  Client t(s.monitor_port());
  s.Poll(kWaitMs);
  net::PerceptorMessage ml, mr;
  Cycle(s);
  ASSERT_TRUE(l.ReceivePercept(&ml));
  ASSERT_TRUE(r.ReceivePercept(&mr));
  ASSERT_EQ(mr.game_state.team, net::Side::kRight);
  Truth tl, tr;
  auto both = [&](const std::string& al, const std::string& ar) {
    l.Send(al + "(syn)");
    r.Send(ar + "(syn)");
    Cycle(s);
    for (auto [c, m, tt] : {std::tuple{&l, &ml, &tl}, std::tuple{&r, &mr, &tr}}) {
      ASSERT_TRUE(c->ReceivePercept(m));
      RecordTruth(*m, tt);
    }
  };
  // the same beam for both: each at its own (-1, 2) facing 30 deg from its attack direction
  both("(beam -1 2 30)", "(beam -1 2 30)");
  t.Send("(playMode PlayOn)(ball (pos 1 2 0.042))");
  s.Poll(kWaitMs);
  for (int i = 0; i < 6; ++i) both("", "");
  ASSERT_GT(tl.sees, 0);
  ASSERT_GT(tr.sees, 0);
  for (const Truth* tt : {&tl, &tr}) {
    EXPECT_NEAR(tt->me.x(), -1.0, 0.02);
    EXPECT_NEAR(tt->me.y(), 2.0, 0.02);
    EXPECT_NEAR(tt->orien, 30.0, 0.5);
  }
  EXPECT_NEAR(tl.ball.x(), 1.0, 0.01);
  EXPECT_NEAR(tl.ball.y(), 2.0, 0.01);
  EXPECT_NEAR(tr.ball.x(), -1.0, 0.01);
  EXPECT_NEAR(tr.ball.y(), -2.0, 0.01);
  EXPECT_NEAR(tr.ball.z(), tl.ball.z(), 1e-9);
  // in the world the right robot stands at (1, -2)
  EXPECT_NEAR(s.world().perception(1).torso_pos.x(), 1.0, 0.02);
  EXPECT_NEAR(s.world().perception(1).torso_pos.y(), -2.0, 0.02);
}

TEST(KickOptTest, BeamNoiseIsOnByDefaultAndOffOnRequest) {
  EXPECT_TRUE(ServerConfig{}.beam_noise);
  EXPECT_FALSE(ServerConfig{}.ground_truth);
  EXPECT_EQ(TestConfig().beam_noise, ServerConfig{}.beam_noise);
  // the largest miss of five beams to (-2, 0, 0), read from the ground truth right after
  auto worst_miss = [](bool noise, double* worst_m, double* worst_deg) {
    ServerConfig c = KickOptConfig();
    c.beam_noise = noise;
    Server s(c);
    Client a(s.agent_port());
    Join(s, a, "ksobi");
    net::PerceptorMessage m;
    Truth truth;
    *worst_m = *worst_deg = 0;
    for (int k = 0; k < 5; ++k) {
      AgentCycle(s, a, "(beam -2 0 0)", &truth, &m);
      const int sees = truth.sees;
      while (truth.sees == sees) AgentCycle(s, a, "", &truth, &m);
      *worst_m = std::max(*worst_m, std::hypot(truth.me.x() + 2, truth.me.y()));
      *worst_deg = std::max(*worst_deg, std::abs(truth.orien));
    }
  };
  double m_on, deg_on, m_off, deg_off;
  worst_miss(true, &m_on, &deg_on);
  worst_miss(false, &m_off, &deg_off);
  EXPECT_LT(m_off, 0.005);
  EXPECT_LT(deg_off, 0.1);
  EXPECT_GT(m_on, 0.01);   // U(-1, 1) x 0.05 m per axis, five times
  EXPECT_GT(deg_on, 2.0);  // U(-1, 1) x 10 deg
  EXPECT_LT(m_on, 0.05 * std::sqrt(2.0) + 0.005);
  EXPECT_LT(deg_on, 10.5);
}

}  // namespace
}  // namespace ksobi::server
