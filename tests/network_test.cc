// the kick episode through SimSpark's protocols against `ksobi serve` (in-process, loopback)
// and directly on the embedded world (issue 8)
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "ksobi/server/server.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/simspark/simspark_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/kick_task.h"

namespace ksobi {
namespace {

const std::string kSkill = std::string(KSOBI_DATA_DIR) + "/skills/kick_short_left.json";
// the short kick in the slot format: from rest (3 s settle) its outcome is stable to the
// 2-decimal angles of the wire; the long teacher kick is not (4.2-6.8 m for settles of 1-4 s)
const std::string kSlotKick = std::string(KSOBI_DATA_DIR) + "/skills/kick_short_left.xml";

/// The embedded world as a real server sees it: joint angles cannot be set by a trainer.
class NoJointSetting final : public sim::Simulator {
 public:
  explicit NoJointSetting(sim::Simulator& w) : w_(w) {}
  int num_robots() const override { return w_.num_robots(); }
  int num_joints(int r) const override { return w_.num_joints(r); }
  const robot::NaoDescription& description(int r) const override { return w_.description(r); }
  void Reset() override { w_.Reset(); }
  void SetJointVelocity(int r, int j, double v) override { w_.SetJointVelocity(r, j, v); }
  void Step() override { w_.Step(); }
  const sim::Perception& perception(int r) const override { return w_.perception(r); }
  const sim::Fault& fault() const override { return w_.fault(); }
  double time() const override { return w_.time(); }
  void PlaceRobot(int r, double x, double y, double h, bool noise) override {
    w_.PlaceRobot(r, x, y, h, noise);
  }
  void PlaceBall(const Vec3& p, const Vec3& v) override { w_.PlaceBall(p, v); }
  bool SetJointAngles(int, const robot::JointArray<double>&) override { return false; }
  void SetPlayMode(sim::PlayMode m) override { w_.SetPlayMode(m); }
  void KickOff(sim::Team t) override { w_.KickOff(t); }
  void SetRefereeConfig(const sim::RefereeConfig& c) override { w_.SetRefereeConfig(c); }
  const sim::Referee& referee() const override { return w_.referee(); }

 private:
  sim::Simulator& w_;
};

struct ServerThread {
  explicit ServerThread(server::ServerConfig c) : server(c), thread([this] { server.Run(stop); }) {}
  ~ServerThread() {
    stop = true;
    thread.join();
  }
  std::atomic<bool> stop{false};
  server::Server server;
  std::thread thread;
};

server::ServerConfig SyncLoopback() {
  server::ServerConfig c;
  c.agent_port = c.monitor_port = 0;
  c.sync_mode = true;
  c.real_time = false;
  c.max_agents = 1;
  c.seed = 7;
  c.log_connections = false;
  return c;
}

TEST(Network, KickEpisodeThroughServeMatchesTheEmbeddedWorld) {
  const skill::Skill s = skill::LoadSkill(kSlotKick);
  task::KickTaskConfig tc;
  tc.slot_executor = true;
  tc.noise = {};  // the same start in both worlds
  tc.noise.start_xy = tc.noise.start_yaw = tc.noise.ball_xy = 0;
  const task::KickTask task(tc);
  const task::StartPose start = task::SkillStartPose(s);

  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  sim::MujocoWorld embedded(model, 1);
  NoJointSetting direct(embedded);
  const task::KickResult a = task.RunTrial(direct, s, start, 3);
  ASSERT_EQ(a.failure, task::Failure::kNone) << a.detail;
  ASSERT_GT(a.ball_final.x(), 0.5);  // the skill kicks

  ServerThread srv(SyncLoopback());
  sim::SimsparkConfig cc;
  cc.address.host = "127.0.0.1";
  cc.address.agent_port = srv.server.agent_port();
  cc.address.monitor_port = srv.server.monitor_port();
  sim::SimsparkWorld net(cc);
  const task::KickResult b = task.RunTrial(net, s, start, 3);
  ASSERT_FALSE(net.fault().active) << net.fault().what;
  EXPECT_EQ(b.failure, task::Failure::kNone) << b.detail;
  std::printf("embedded ball %.3f %.3f, network ball %.3f %.3f\n", a.ball_final.x(),
              a.ball_final.y(), b.ball_final.x(), b.ball_final.y());
  // 2-decimal joint angles over the wire and the monitor's ground truth: close, not exact
  EXPECT_NEAR(b.ball_final.x(), a.ball_final.x(), 0.25)
      << "network " << b.ball_final.transpose() << " embedded " << a.ball_final.transpose();
  EXPECT_NEAR(b.ball_final.y(), a.ball_final.y(), 0.25);
}

TEST(Network, AServerThatStopsMakesTheTrialAWorldFaultNotAHang) {
  const skill::Skill s = skill::LoadSkill(kSkill);
  const task::KickTask task{task::KickTaskConfig{}};
  sim::SimsparkConfig cc;
  {
    ServerThread srv(SyncLoopback());
    cc.address.agent_port = srv.server.agent_port();
    cc.address.monitor_port = srv.server.monitor_port();
  }  // the server is gone before the episode
  cc.timeout_ms = 300;
  sim::SimsparkWorld net(cc);
  const task::KickResult r = task.RunTrial(net, s, task::SkillStartPose(s), 1);
  EXPECT_EQ(r.failure, task::Failure::kWorldFault);
  EXPECT_FALSE(r.detail.empty());
}

// the monitor sends a transform only when it moved more than 5 mm (as rcssserver3d does): a
// ball placed 3 mm from where it lay stays at the placement in the ground truth, and a real
// move afterwards shows again
TEST(Network, ABallPlacedWithinTheMonitorStepStaysWhereItWasPlaced) {
  ServerThread srv(SyncLoopback());
  sim::SimsparkConfig cc;
  cc.address.agent_port = srv.server.agent_port();
  cc.address.monitor_port = srv.server.monitor_port();
  sim::SimsparkWorld net(cc);
  ASSERT_FALSE(net.fault().active) << net.fault().what;
  net.Reset();
  net.PlaceRobot(0, -3.0, 0.0, 0);
  for (int i = 0; i < 10; ++i) net.Step();
  ASSERT_NEAR(net.perception(0).ball_pos.x(), 0.0, 1e-3);  // the centre spot
  const Vec3 near_spot(0.003, -0.002, sim::kBallRadius);
  net.PlaceBall(near_spot);
  net.SetPlayMode(sim::PlayMode::kPlayOn);
  for (int i = 0; i < 25; ++i) net.Step();
  ASSERT_FALSE(net.fault().active) << net.fault().what;
  EXPECT_NEAR(net.perception(0).ball_pos.x(), 0.003, 2e-4);
  EXPECT_NEAR(net.perception(0).ball_pos.y(), -0.002, 2e-4);
  net.PlaceBall(Vec3(1.0, 0.5, sim::kBallRadius));
  for (int i = 0; i < 25; ++i) net.Step();
  EXPECT_NEAR(net.perception(0).ball_pos.x(), 1.0, 5e-3);
  EXPECT_NEAR(net.perception(0).ball_pos.y(), 0.5, 5e-3);
  net.PlaceBall(Vec3(1.002, 0.503, sim::kBallRadius));
  for (int i = 0; i < 25; ++i) net.Step();
  EXPECT_NEAR(net.perception(0).ball_pos.x(), 1.002, 2e-4);
  EXPECT_NEAR(net.perception(0).ball_pos.y(), 0.503, 2e-4);
}

// two agents on one server, each with its own connection, in lockstep
TEST(Network, TwoAgentsJoinAndAreTrackedApart) {
  server::ServerConfig sc = SyncLoopback();
  sc.max_agents = 2;
  ServerThread srv(sc);
  sim::SimsparkConfig cc;
  cc.address.agent_port = srv.server.agent_port();
  cc.address.monitor_port = srv.server.monitor_port();
  cc.agents = {{0, 1, "KSOBI"}, {0, 2, "KSOBI"}};
  sim::SimsparkWorld net(cc);
  ASSERT_FALSE(net.fault().active) << net.fault().what;
  ASSERT_EQ(net.num_robots(), 2);
  EXPECT_EQ(net.team(0), sim::Team::kLeft);
  EXPECT_EQ(net.team(1), sim::Team::kLeft);
  EXPECT_EQ(net.unum(0), 1);
  EXPECT_EQ(net.unum(1), 2);
  net.Reset();
  net.PlaceRobot(0, -1.0, 0.5, 0);
  net.PlaceRobot(1, -3.0, -2.0, 90);
  net.KickOff(sim::Team::kLeft);
  // set through the trainer, seen at once, and not undone by the percepts from before it
  EXPECT_EQ(net.perception(1).play_mode, sim::PlayMode::kKickOffLeft);
  const double t0 = net.time();
  for (int i = 0; i < 50; ++i) {
    net.Step();
    ASSERT_FALSE(net.fault().active) << net.fault().what;
    EXPECT_EQ(net.perception(0).play_mode, sim::PlayMode::kKickOffLeft) << "cycle " << i;
  }
  EXPECT_NEAR(net.time() - t0, 50 * 0.02, 1e-3);  // one cycle per Step, both agents in lockstep
  EXPECT_NEAR(net.perception(0).torso_pos.x(), -1.0, 0.1);
  EXPECT_NEAR(net.perception(0).torso_pos.y(), 0.5, 0.1);
  EXPECT_NEAR(net.perception(1).torso_pos.x(), -3.0, 0.1);
  EXPECT_NEAR(net.perception(1).torso_pos.y(), -2.0, 0.1);
  EXPECT_NEAR(net.perception(0).time, net.perception(1).time, 1e-9);
}

}  // namespace
}  // namespace ksobi
