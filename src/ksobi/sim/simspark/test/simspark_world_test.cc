// SimsparkWorld against a small fake SimSpark server built on the net layer (loopback,
// ephemeral ports): connection, effectors, perceptions, ground truth, trainer commands,
// and servers that close or never answer.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "ksobi/net/messages.h"
#include "ksobi/net/monitor.h"
#include "ksobi/net/sexp.h"
#include "ksobi/net/socket.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/simspark/simspark_world.h"

namespace ksobi::sim {
namespace {

/// Answers each agent message with one perceptor message and one monitor update.
class FakeServer {
 public:
  /// kRealTime: a perceptor message every 20 ms of wall clock from the scene on, whatever
  /// the agent sends (a real-time server; the others answer each agent message)
  enum class Mode { kNormal, kSilent, kRealTime };

  /// scene_delay_ms: the first percept of a connection comes that late (rcssserver3d builds
  /// the robot's scene first: 2-3 s).
  explicit FakeServer(Mode mode = Mode::kNormal, int close_after = -1, int scene_delay_ms = 0)
      : mode_(mode), close_after_(close_after), scene_delay_ms_(scene_delay_ms) {
    EXPECT_TRUE(agent_listener_.Listen("127.0.0.1", 0).ok());
    EXPECT_TRUE(monitor_listener_.Listen("127.0.0.1", 0).ok());
    thread_ = std::thread([this] { Loop(); });
  }
  ~FakeServer() {
    stop_ = true;
    thread_.join();
  }

  SimsparkConfig Config(int timeout_ms = 2000, int connect_timeout_ms = 3000) const {
    SimsparkConfig c;
    c.address.agent_port = agent_listener_.port();
    c.address.monitor_port = monitor_listener_.port();
    c.timeout_ms = timeout_ms;
    c.connect_timeout_ms = connect_timeout_ms;
    return c;
  }

  // recorded, under the lock
  struct Record {
    std::vector<net::AgentMessage> agent;  // every agent message
    std::vector<net::TrainerCommand> trainer;
    std::string trainer_text;
    int connections = 0;
    int monitor_connections = 0;
  };
  Record record() {
    std::lock_guard<std::mutex> lock(mu_);
    return record_;
  }
  void set_play_mode(const std::string& m) {
    std::lock_guard<std::mutex> lock(mu_);
    mode_name_ = m;
  }
  static double BallX(int cycle) { return 0.01 * cycle; }

 private:
  void Loop() {
    net::Poller poller;
    while (!stop_) {
      poller.Clear();
      poller.Add(agent_listener_.fd());
      poller.Add(monitor_listener_.fd());
      const int ia = agent_.valid() ? poller.Add(agent_.fd()) : -1;
      poller.Wait(10);
      net::Socket s;
      if (agent_listener_.Accept(&s).ok()) {
        agent_ = std::move(s);
        agent_decoder_.Reset();
        std::lock_guard<std::mutex> lock(mu_);
        ++record_.connections;
        init_seen_ = sent_unum_ = false;
        answered_ = 0;
      }
      if (monitor_listener_.Accept(&s).ok()) {
        monitor_ = std::move(s);
        monitor_decoder_.Reset();
        encoder_ = net::MonitorEncoder();
        std::lock_guard<std::mutex> lock(mu_);
        ++record_.monitor_connections;
      }
      ReadMonitor();
      if (ia >= 0 && agent_.valid()) ReadAgent();
      const auto now = std::chrono::steady_clock::now();
      if (mode_ == Mode::kRealTime && agent_.valid() && answered_ > 0 &&
          now - last_push_ >= std::chrono::milliseconds(20)) {
        last_push_ = now;
        ++cycle_;
        SendPercept();
      }
    }
  }

  void ReadMonitor() {
    if (!monitor_.valid()) return;
    const net::IoResult r = net::Receive(monitor_, &monitor_decoder_);
    std::string_view payload;
    while (monitor_decoder_.Next(&payload) == net::FrameDecoder::Status::kFrame) {
      std::vector<net::TrainerCommand> cmds;
      EXPECT_TRUE(net::ParseTrainerCommands(payload, &parser_, &cmds).ok()) << payload;
      std::lock_guard<std::mutex> lock(mu_);
      record_.trainer_text += std::string(payload);
      for (auto& c : cmds) {
        if (auto* pm = std::get_if<net::PlayModeCommand>(&c)) mode_name_ = pm->mode;
        if (auto* ko = std::get_if<net::KickOffCommand>(&c)) {
          mode_name_ = ko->side == net::Side::kRight ? "KickOff_Right" : "KickOff_Left";
        }
        record_.trainer.push_back(c);
      }
    }
    if (r.status == net::IoStatus::kClosed) monitor_.Close();
  }

  void ReadAgent() {
    const net::IoResult r = net::Receive(agent_, &agent_decoder_);
    std::string_view payload;
    while (agent_.valid() && agent_decoder_.Next(&payload) == net::FrameDecoder::Status::kFrame) {
      net::AgentMessage m;
      EXPECT_TRUE(net::ParseAgentMessage(payload, &parser_, &m).ok()) << payload;
      ReadMonitor();  // the client sends trainer commands before its agent message
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (m.init) init_seen_ = true;
        record_.agent.push_back(m);
      }
      if (mode_ == Mode::kSilent) continue;
      if (mode_ == Mode::kRealTime) {  // pushed by the loop
        answered_ = 1;
        continue;
      }
      if (answered_++ == 0 && scene_delay_ms_ > 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(scene_delay_ms_));
      }
      ++cycle_;
      if (close_after_ >= 0 && cycle_ > close_after_) {
        close_after_ = -1;  // once
        agent_.Close();
        monitor_.Close();
        return;
      }
      SendPercept();
      SendMonitor();
    }
    if (r.status == net::IoStatus::kClosed) agent_.Close();
  }

  // `count` cycles' perceptor messages in one send
  void SendPercept(int count = 1) {
    std::string out;
    for (int k = 0; k < count; ++k) {
      if (k > 0) ++cycle_;
      AppendPercept(&out);
    }
    net::SendAll(agent_, out, 1000);
  }

  void AppendPercept(std::string* out_text) {
    net::PerceptorMessage p;
    p.time = 10.0 + 0.02 * cycle_;
    p.has_game_state = true;
    {
      std::lock_guard<std::mutex> lock(mu_);
      p.game_state.play_mode = mode_name_;
      if (init_seen_ && !sent_unum_) {
        p.game_state.unum = 1;
        p.game_state.team = net::Side::kLeft;
        sent_unum_ = true;
      }
    }
    p.game_state.time = 0.02 * cycle_;
    p.game_state.score_left = 0;
    p.game_state.score_right = 1;
    p.gyro = net::GyroPerception{"torso", {1.5, -2.25, 3}};
    p.accelerometer = net::AccelerometerPerception{"torso", {0, 0.5, 9.81}};
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      p.joints.push_back({std::string(robot::PerceptorName(j)), j + 0.25});
    }
    p.force_resistance.push_back({"lf", {0.01, 0.02, -0.01}, {0, 0.5, 20}});
    const size_t b = net::BeginFrame(out_text);
    net::AppendPerceptorMessage(p, out_text);
    net::EndFrame(out_text, b);
  }

  void SendMonitor() {
    if (!monitor_.valid()) return;
    net::MonitorState s;
    s.team_left = "KSOBI";
    s.time = 0.02 * cycle_;
    s.ball = {BallX(cycle_), 0.5, 0.042};
    net::MonitorRobot r;
    r.team = net::Side::kLeft;
    r.unum = 1;
    // facing +x: the model's +y axis turned by -90 deg about z
    r.torso = net::PoseMatrix({1, 2, 0.35}, {0, 1, 0, -1, 0, 0, 0, 0, 1});
    s.robots.push_back(r);
    std::string out;
    const size_t b = net::BeginFrame(&out);
    encoder_.AppendUpdate(s, &out);
    net::EndFrame(&out, b);
    net::SendAll(monitor_, out, 1000);
  }

  Mode mode_;
  int close_after_;
  int scene_delay_ms_;
  int answered_ = 0;  // agent messages answered on this connection
  net::TcpListener agent_listener_, monitor_listener_;
  net::Socket agent_, monitor_;
  net::FrameDecoder agent_decoder_, monitor_decoder_;
  net::SexpParser parser_;
  net::MonitorEncoder encoder_;
  int cycle_ = 0;
  bool init_seen_ = false, sent_unum_ = false;
  std::atomic<bool> stop_{false};
  std::chrono::steady_clock::time_point last_push_;
  std::mutex mu_;
  Record record_;
  std::string mode_name_ = "BeforeKickOff";
  std::thread thread_;
};

TEST(SimsparkWorld, ConnectsAndBuildsTheRobot) {
  FakeServer fake;
  SimsparkWorld w(fake.Config());
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_TRUE(w.connected());
  EXPECT_EQ(w.team(), Team::kLeft);
  EXPECT_EQ(w.unum(), 1);
  EXPECT_EQ(w.num_robots(), 1);
  EXPECT_EQ(w.num_joints(0), 22);
  const auto rec = fake.record();
  ASSERT_GE(rec.agent.size(), 2u);  // scene, init (the first GS after it confirms)
  ASSERT_TRUE(rec.agent[0].scene);
  EXPECT_EQ(rec.agent[0].scene->path, "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(rec.agent[0].scene->robot_type, 0);
  EXPECT_TRUE(rec.agent[0].syn);
  ASSERT_TRUE(rec.agent[1].init);
  EXPECT_EQ(rec.agent[1].init->unum, 1);
  EXPECT_EQ(rec.agent[1].init->team_name, "KSOBI");
  EXPECT_FALSE(w.SetJointAngles(0, robot::JointArray<double>{}));
}

TEST(SimsparkWorld, SendsHingeEffectorsAndReadsPerceptions) {
  FakeServer fake;
  SimsparkWorld w(fake.Config());
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  w.SetJointVelocity(0, robot::kHe1, 0.5);
  w.SetJointVelocity(0, robot::kRle4, -1.25);
  w.Step();
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  const auto rec = fake.record();
  const net::AgentMessage& m = rec.agent.back();
  EXPECT_TRUE(m.syn);
  ASSERT_EQ(m.hinges.size(), 22u);
  EXPECT_EQ(m.hinges[robot::kHe1].name, "he1");
  EXPECT_DOUBLE_EQ(m.hinges[robot::kHe1].velocity, 0.5);
  EXPECT_EQ(m.hinges[robot::kRle4].name, "rle4");
  EXPECT_DOUBLE_EQ(m.hinges[robot::kRle4].velocity, -1.25);
  EXPECT_DOUBLE_EQ(m.hinges[robot::kLae1].velocity, 0.0);

  const Perception& p = w.perception(0);
  for (int j = 0; j < 22; ++j) EXPECT_DOUBLE_EQ(p.joint_deg[j], j + 0.25) << j;
  EXPECT_DOUBLE_EQ(p.gyro.x(), 1.5);
  EXPECT_DOUBLE_EQ(p.gyro.y(), -2.25);
  EXPECT_DOUBLE_EQ(p.acc.z(), 9.81);
  EXPECT_TRUE(p.frp[kLeftFoot].contact);
  EXPECT_FALSE(p.frp[kRightFoot].contact);
  EXPECT_DOUBLE_EQ(p.frp[kLeftFoot].force.z(), 20.0);
  EXPECT_EQ(p.score_right, 1);
  EXPECT_GT(p.time, 10.0);
  EXPECT_EQ(w.time(), p.time);
  EXPECT_EQ(p.play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(w.referee().score_right(), 1);
}

TEST(SimsparkWorld, TracksTheBallAndTorsoFromTheMonitorStream) {
  FakeServer fake;
  SimsparkWorld w(fake.Config());
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  // the monitor update of a cycle may arrive after its perceptor message: step until one
  // was taken
  for (int i = 0; i < 50 && !(w.perception(0).ball_pos.y() > 0.4); ++i) w.Step();
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  const Perception& p = w.perception(0);
  EXPECT_NEAR(p.ball_pos.y(), 0.5, 1e-9);
  EXPECT_GT(p.ball_pos.x(), 0.0);
  // a multiple of the fake's 0.01 m per cycle
  EXPECT_NEAR(p.ball_pos.x() * 100, std::round(p.ball_pos.x() * 100), 1e-6);
  EXPECT_NEAR(p.torso_pos.x(), 1.0, 1e-9);
  EXPECT_NEAR(p.torso_pos.y(), 2.0, 1e-9);
  EXPECT_NEAR(p.torso_pos.z(), 0.35, 1e-9);
  EXPECT_NEAR(Heading(p.torso_rot), 0.0, 1e-6);
  EXPECT_LT(TiltDeg(p.torso_rot), 1e-6);
  // two more samples: the velocity estimate is the fake's 0.5 m/s (0.01 m per 0.02 s)
  const long long n = w.monitor_messages();
  for (int i = 0; i < 50 && w.monitor_messages() < n + 3; ++i) w.Step();
  EXPECT_GT(w.perception(0).ball_vel.x(), 0.0);
}

TEST(SimsparkWorld, WithoutATrainerItIsALeagueAgentThatBeamsAndSendsNoTrainerCommand) {
  FakeServer fake;
  SimsparkConfig c = fake.Config();
  c.trainer = false;
  SimsparkWorld w(c);
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_TRUE(w.connected());
  w.Reset();
  w.PlaceBall(Vec3(1, 2, 0.042));
  w.SetPlayMode(PlayMode::kPlayOn);
  w.KickOff(Team::kLeft);
  w.PlaceRobot(0, -3.5, 1.25, 30.0);  // no trainer: a beam
  for (int i = 0; i < 5; ++i) w.Step();
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  const auto rec = fake.record();
  EXPECT_EQ(rec.monitor_connections, 0);
  EXPECT_TRUE(rec.trainer.empty());
  int beams = 0;
  for (const net::AgentMessage& m : rec.agent) {
    if (!m.beam) continue;
    ++beams;
    EXPECT_DOUBLE_EQ(m.beam->x, -3.5);
    EXPECT_DOUBLE_EQ(m.beam->y, 1.25);
    EXPECT_DOUBLE_EQ(m.beam->rot_deg, 30.0);
  }
  EXPECT_EQ(beams, 1);
  // the game is the server's: its play mode, not the one asked for
  EXPECT_EQ(w.perception(0).play_mode, PlayMode::kBeforeKickOff);
}

TEST(SimsparkWorld, InRealTimeModeAStepTakesEveryPerceptThatCameAndKeepsTheNewest) {
  for (const bool sync : {true, false}) {
    FakeServer fake(FakeServer::Mode::kRealTime);
    SimsparkConfig c = fake.Config();
    c.sync_mode = sync;
    SimsparkWorld w(c);
    ASSERT_FALSE(w.fault().active) << w.fault().what;
    for (int i = 0; i < 3; ++i) w.Step();
    // a slow cycle: the server goes on (a percept every 20 ms)
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double t0 = w.time();
    w.Step();
    ASSERT_FALSE(w.fault().active) << w.fault().what;
    const double caught_up = w.time() - t0;
    w.Step();
    const double next = w.time() - t0 - caught_up;
    if (sync) {  // one percept a step: behind by the cycles it missed
      EXPECT_NEAR(caught_up, 0.02, 1e-9);
      EXPECT_NEAR(next, 0.02, 1e-9);
    } else {  // the newest, then the one after it
      EXPECT_GT(caught_up, 0.1);
      EXPECT_LT(next, 0.07);
    }
    const auto rec = fake.record();
    EXPECT_EQ(rec.agent.back().syn, sync);
  }
}

template <typename T>
const T* Find(const std::vector<net::TrainerCommand>& cmds, int nth = 0) {
  for (const auto& c : cmds) {
    if (const T* t = std::get_if<T>(&c); t && nth-- == 0) return t;
  }
  return nullptr;
}

TEST(SimsparkWorld, SendsTrainerCommands) {
  FakeServer fake;
  SimsparkWorld w(fake.Config());
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  w.Reset();
  w.PlaceRobot(0, -0.2, 0.1, 10.0);
  w.PlaceBall(Vec3(0.01, -0.02, 0.042), Vec3(0.5, 0, 0));
  w.SetPlayMode(PlayMode::kPlayOn);
  w.KickOff(Team::kLeft);
  w.Step();
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  const auto rec = fake.record();
  const auto& t = rec.trainer;
  const auto* pm = Find<net::PlayModeCommand>(t);
  ASSERT_TRUE(pm);
  EXPECT_EQ(pm->mode, "BeforeKickOff");
  ASSERT_TRUE(Find<net::TimeCommand>(t));
  ASSERT_TRUE(Find<net::ScoreCommand>(t));
  const auto* slot = Find<net::AgentCommand>(t, 0);
  ASSERT_TRUE(slot);
  EXPECT_EQ(slot->unum, 1);
  EXPECT_EQ(slot->team, net::Side::kLeft);
  ASSERT_TRUE(slot->move);
  EXPECT_NEAR(slot->move->x, -14.2, 1e-9);
  EXPECT_NEAR(slot->move->y, 9.2, 1e-9);
  EXPECT_NEAR(slot->move->rot_deg, -90.0, 1e-9);
  const auto* place = Find<net::AgentCommand>(t, 1);
  ASSERT_TRUE(place && place->move);
  EXPECT_NEAR(place->move->x, -0.2, 1e-9);
  EXPECT_NEAR(place->move->y, 0.1, 1e-9);
  EXPECT_NEAR(place->move->rot_deg, -80.0, 1e-9);
  EXPECT_GT(place->move->z, 0.3);
  const auto* centre = Find<net::BallCommand>(t, 0);
  ASSERT_TRUE(centre && centre->pos);
  EXPECT_NEAR((*centre->pos)[2], 0.042, 1e-9);
  const auto* ball = Find<net::BallCommand>(t, 1);
  ASSERT_TRUE(ball && ball->pos && ball->vel);
  EXPECT_NEAR((*ball->pos)[0], 0.01, 1e-9);
  EXPECT_NEAR((*ball->vel)[0], 0.5, 1e-9);
  const auto* on = Find<net::PlayModeCommand>(t, 1);
  ASSERT_TRUE(on);
  EXPECT_EQ(on->mode, "PlayOn");
  const auto* ko = Find<net::KickOffCommand>(t);
  ASSERT_TRUE(ko);
  EXPECT_EQ(ko->side, net::Side::kLeft);
  // the wire format
  EXPECT_NE(rec.trainer_text.find("(playMode BeforeKickOff)"), std::string::npos)
      << rec.trainer_text;
  EXPECT_NE(rec.trainer_text.find("(kickOff Left)"), std::string::npos) << rec.trainer_text;
  EXPECT_NE(rec.trainer_text.find("(agent (unum 1)(team Left)(move "), std::string::npos)
      << rec.trainer_text;
  // the server echoes the kick-off; a switch to PlayOn is the first touch
  EXPECT_EQ(w.perception(0).play_mode, PlayMode::kKickOffLeft);
  EXPECT_FALSE(w.perception(0).touching_ball);
  fake.set_play_mode("PlayOn");
  w.Step();
  EXPECT_EQ(w.perception(0).play_mode, PlayMode::kPlayOn);
  EXPECT_TRUE(w.perception(0).touching_ball);
  w.Step();
  EXPECT_FALSE(w.perception(0).touching_ball);
}

TEST(SimsparkWorld, ServerClosingMidEpisodeIsAFaultAndResetReconnects) {
  FakeServer fake(FakeServer::Mode::kNormal, /*close_after=*/8);
  SimsparkWorld w(fake.Config());
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  w.Reset();
  int steps = 0;
  for (; steps < 20 && !w.fault().active; ++steps) w.Step();
  ASSERT_TRUE(w.fault().active);
  EXPECT_LT(steps, 20);
  EXPECT_NE(w.fault().what.find("connection closed"), std::string::npos) << w.fault().what;
  EXPECT_NE(w.fault().what.find("simspark 127.0.0.1:"), std::string::npos) << w.fault().what;
  EXPECT_FALSE(w.connected());
  w.Step();  // a no-op
  EXPECT_TRUE(w.fault().active);
  w.Reset();
  EXPECT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_TRUE(w.connected());
  w.Step();
  EXPECT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_EQ(fake.record().connections, 2);
}

TEST(SimsparkWorld, ASlowSceneCreationFitsTheConnectBudgetNotTheCycleTimeout) {
  // the first percept takes 600 ms (the scene), each later one much less than the 200 ms
  // cycle timeout: the connect budget covers the first
  FakeServer fake(FakeServer::Mode::kNormal, -1, /*scene_delay_ms=*/600);
  SimsparkWorld w(fake.Config(/*timeout_ms=*/200, /*connect_timeout_ms=*/3000));
  ASSERT_FALSE(w.fault().active) << w.fault().what;
  w.Reset();
  for (int i = 0; i < 10; ++i) w.Step();
  EXPECT_FALSE(w.fault().active) << w.fault().what;
  EXPECT_EQ(fake.record().connections, 1);  // nothing abandoned, nothing reconnected
}

TEST(SimsparkWorld, ASceneSlowerThanTheConnectBudgetIsAFaultNamingIt) {
  FakeServer fake(FakeServer::Mode::kNormal, -1, /*scene_delay_ms=*/800);
  const auto t0 = std::chrono::steady_clock::now();
  SimsparkWorld w(fake.Config(/*timeout_ms=*/5000, /*connect_timeout_ms=*/300));
  const double waited_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(w.fault().active);
  EXPECT_NE(w.fault().what.find("of connecting"), std::string::npos) << w.fault().what;
  EXPECT_NE(w.fault().what.find("connect timeout"), std::string::npos) << w.fault().what;
  EXPECT_LT(waited_ms, 3000);  // the connect budget, not the 5 s cycle timeout
}

TEST(SimsparkWorld, ServerThatNeverAnswersTimesOut) {
  FakeServer fake(FakeServer::Mode::kSilent);
  SimsparkWorld w(fake.Config(/*timeout_ms=*/200, /*connect_timeout_ms=*/200));
  ASSERT_TRUE(w.fault().active);
  EXPECT_NE(w.fault().what.find("no perceptor message within"), std::string::npos)
      << w.fault().what;
  w.Step();
  EXPECT_TRUE(w.fault().active);
  w.Reset();  // tries again, and times out again
  EXPECT_TRUE(w.fault().active);
}

TEST(SimsparkWorld, NoServerIsAFault) {
  int port = 0;
  {
    net::TcpListener l;
    ASSERT_TRUE(l.Listen("127.0.0.1", 0).ok());
    port = l.port();
  }  // closed: nothing listens there now
  SimsparkConfig c;
  c.address.agent_port = port;
  c.address.monitor_port = port;
  c.timeout_ms = 500;
  SimsparkWorld w(c);
  EXPECT_TRUE(w.fault().active);
  EXPECT_NE(w.fault().what.find("simspark 127.0.0.1:"), std::string::npos) << w.fault().what;
}

}  // namespace
}  // namespace ksobi::sim
