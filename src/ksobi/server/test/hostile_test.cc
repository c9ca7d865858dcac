// ksobi serve against hostile and heavy clients on loopback (issue 18): a trainer flood,
// idle and dripping connections, descriptor exhaustion, absurd trainer values, long team
// names, a physics fault mid-game. The server runs in its own thread; every loop and wait
// is bounded. Rates are compared with a baseline measured in the same test, with a wide
// margin: the figures themselves come from bench/serve_soak.sh.

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "ksobi/common/file_io.h"
#include "ksobi/net/monitor.h"
#include "ksobi/server/test/server_test_util.h"

namespace ksobi::server {
namespace {

using namespace test_util;  // NOLINT
using Clock = std::chrono::steady_clock;
using std::chrono::duration;
using std::chrono::milliseconds;

// the server's Run loop in a thread, stopped and joined at scope end
class ServerThread {
 public:
  explicit ServerThread(Server& s) : thread_([this, &s] { summary_ = s.Run(stop_); }) {}
  ~ServerThread() { Stop(); }
  const ServeSummary& Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return summary_;
  }

 private:
  std::atomic<bool> stop_{false};
  ServeSummary summary_;
  std::thread thread_;
};

// a well-behaved agent in its own thread: joins, then answers every percept with (syn)
class GoodAgent {
 public:
  GoodAgent(int port, const std::string& team) : client_(port) {
    client_.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 0)(teamname " + team +
                 "))(syn)");
    thread_ = std::thread([this] {
      std::string payload;
      while (!stop_ && client_.Receive(&payload, 3000)) {
        ++cycles_;
        client_.Send("(he1 0.1)(syn)");
      }
      closed_ = !stop_;
    });
  }
  ~GoodAgent() {
    stop_ = true;
    thread_.join();
  }
  int64_t cycles() const { return cycles_; }
  bool lost() const { return closed_; }  // the server stopped answering
  // cycles this agent took part in during `seconds`
  int64_t CyclesIn(double seconds) const {
    const int64_t c0 = cycles_;
    std::this_thread::sleep_for(duration<double>(seconds));
    return cycles_ - c0;
  }
  // waits (at most 5 s) until it has seen n percepts
  bool WaitForCycles(int64_t n) const {
    for (int i = 0; i < 500 && cycles_ < n; ++i) std::this_thread::sleep_for(milliseconds(10));
    return cycles_ >= n;
  }

 private:
  Client client_;
  std::atomic<bool> stop_{false}, closed_{false};
  std::atomic<int64_t> cycles_{0};
  std::thread thread_;
};

// a raw loopback connection (no gtest assertions: also used in a forked child)
int RawConnect(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  timeval tv{0, 300 * 1000};
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// ---- a trainer flood ----

// connects to the monitor port and sends 64 KB frames of (dropBall) until dropped, again
// and again while `on`
void Flood(int port, const std::atomic<bool>& on, std::atomic<int>* connections) {
  std::string frame;
  std::string payload;
  while (payload.size() + 10 < 60 * 1024) payload += "(dropBall)";
  net::AppendFrame(&frame, payload);
  while (on) {
    net::Socket s;
    if (!net::Connect("127.0.0.1", port, 500, &s).ok()) continue;
    ++*connections;
    while (on && net::SendAll(s, frame, 200).ok()) {
    }
  }
}

class FloodTest : public ::testing::TestWithParam<bool> {};  // real time?

TEST_P(FloodTest, FloodersAreDroppedAndTheAgentKeepsItsCycleRate) {
  ServerConfig c = TestConfig();
  c.real_time = GetParam();
  c.sync_mode = !GetParam();
  Server s(c);
  ServerThread run(s);
  GoodAgent agent(s.agent_port(), "steady");
  ASSERT_TRUE(agent.WaitForCycles(20));
  const int64_t base = agent.CyclesIn(1.0);
  const long rss0 = ResidentKb();
  std::atomic<bool> on{true};
  std::atomic<int> connections{0};
  std::thread f1(Flood, s.monitor_port(), std::cref(on), &connections);
  std::thread f2(Flood, s.monitor_port(), std::cref(on), &connections);
  const auto during = static_cast<int64_t>(static_cast<double>(agent.CyclesIn(1.5)) / 1.5);
  on = false;
  f1.join();
  f2.join();
  const long rss1 = ResidentKb();
  const ServeSummary sum = run.Stop();
  RecordProperty("cycles_per_s_before", static_cast<int>(base));
  RecordProperty("cycles_per_s_during", static_cast<int>(during));
  // before: 50.5 -> 0 cycles/s in real time, 3,730 -> 0.2 in sync mode, 1.6 GB more
  EXPECT_GE(during, base / 4) << "before " << base << " cycles/s, during the flood " << during;
  EXPECT_LT(rss1 - rss0, 50 * 1024) << "the server grew from " << rss0 << " to " << rss1 << " kB";
  EXPECT_GE(connections.load(), 2);
  EXPECT_GE(sum.dropped, 2);
  EXPECT_FALSE(agent.lost());
}

INSTANTIATE_TEST_SUITE_P(Modes, FloodTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "real_time" : "sync"; });

// ---- idle, dripping and syn-less connections ----

// every 100 ms: act(tick), then read what came; the seconds until the server closed the
// connection (99 if it did not within 6 s)
double SecondsUntilClosed(int port, const std::function<void(net::Socket&, int)>& act) {
  net::Socket s;
  if (!net::Connect("127.0.0.1", port, 1000, &s).ok()) return -1;
  const auto start = Clock::now();
  for (int tick = 0; Clock::now() - start < std::chrono::seconds(6); ++tick) {
    act(s, tick);
    net::WaitReadable(s, 100);
    std::string sink;
    const net::IoResult r = net::Receive(s, &sink);
    if (r.status == net::IoStatus::kClosed || r.status == net::IoStatus::kError)
      return duration<double>(Clock::now() - start).count();
  }
  return 99;
}

class SilenceTest : public ::testing::TestWithParam<bool> {};  // sync mode?

TEST_P(SilenceTest, IdleAndDrippingConnectionsAreDroppedWithinTheTimeoutPlusOneSecond) {
  const bool sync = GetParam();
  ServerConfig c = TestConfig();
  c.sync_mode = sync;
  c.real_time = !sync;
  c.silent_timeout_s = 1.0;
  c.sync_wait_ms = 50;  // the syn-less agent below holds each cycle this long
  Server s(c);
  ServerThread run(s);
  GoodAgent agent(s.agent_port(), "steady");
  ASSERT_TRUE(agent.WaitForCycles(5));
  auto nothing = [](net::Socket&, int) {};
  // a frame header for 100 bytes, then one byte each 300 ms
  auto drip = [](net::Socket& so, int tick) {
    if (tick == 0) net::SendAll(so, std::string("\0\0\0\x64(", 5), 100);
    if (tick > 0 && tick % 3 == 0) net::SendAll(so, "x", 100);
  };
  // a robot that moves its head every 300 ms and never sends (syn)
  auto no_syn = [](net::Socket& so, int tick) {
    std::string f;
    net::AppendFrame(&f, tick == 0 ? "(scene rsg/agent/nao/nao.rsg)" : "(he1 0.5)");
    if (tick % 3 == 0) net::SendAll(so, f, 100);
  };
  auto idle = std::async(std::launch::async, SecondsUntilClosed, s.agent_port(), nothing);
  auto dripper = std::async(std::launch::async, SecondsUntilClosed, s.agent_port(), drip);
  auto monitor_drip = std::async(std::launch::async, SecondsUntilClosed, s.monitor_port(), drip);
  std::future<double> syn_less;
  if (sync) syn_less = std::async(std::launch::async, SecondsUntilClosed, s.agent_port(), no_syn);
  const double limit = c.silent_timeout_s + 1.0;
  EXPECT_LE(idle.get(), limit);
  EXPECT_LE(dripper.get(), limit);
  EXPECT_LE(monitor_drip.get(), limit);
  if (sync) {
    EXPECT_LE(syn_less.get(), limit);
  }
  // the good agent was never dropped and still cycles
  const int64_t after = agent.cycles();
  EXPECT_TRUE(agent.WaitForCycles(after + 5));
  EXPECT_FALSE(agent.lost());
  EXPECT_GE(run.Stop().dropped, sync ? 4 : 3);
}

INSTANTIATE_TEST_SUITE_P(Modes, SilenceTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "sync" : "real_time"; });

// ---- descriptor exhaustion ----

// a child process that opens n connections to port, holds them `hold_ms`, exits
pid_t OpenIdleConnections(int port, int n, int hold_ms) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  rlimit lim{};
  ::getrlimit(RLIMIT_NOFILE, &lim);
  lim.rlim_cur = std::min<rlim_t>(lim.rlim_max, 4096);
  ::setrlimit(RLIMIT_NOFILE, &lim);
  int opened = 0;
  for (int i = 0; i < n; ++i) opened += RawConnect(port) >= 0;
  ::usleep(static_cast<useconds_t>(hold_ms) * 1000);
  ::_exit(opened > 0 ? 0 : 1);
}

class LowDescriptorLimit {
 public:
  explicit LowDescriptorLimit(rlim_t soft) {
    ::getrlimit(RLIMIT_NOFILE, &old_);
    rlimit low = old_;
    low.rlim_cur = soft;
    ::setrlimit(RLIMIT_NOFILE, &low);
  }
  ~LowDescriptorLimit() { ::setrlimit(RLIMIT_NOFILE, &old_); }

 private:
  rlimit old_{};
};

TEST(HostileTest, AThousandIdleConnectionsAgainstALimitOf256LeaveTheAgentsServed) {
  const LowDescriptorLimit limit(256);
  ServerConfig c = TestConfig();
  c.silent_timeout_s = 1.0;
  Server s(c);
  EXPECT_LE(s.agent_connection_cap() + s.monitor_connection_cap(), 256 - 32);
  ServerThread run(s);
  GoodAgent agent(s.agent_port(), "steady");
  ASSERT_TRUE(agent.WaitForCycles(5));
  const pid_t child = OpenIdleConnections(s.agent_port(), 1000, 1500);
  ASSERT_GT(child, 0);
  const int64_t during = agent.CyclesIn(1.0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_GT(during, 20);
  // a new agent joins afterwards
  GoodAgent late(s.agent_port(), "late");
  EXPECT_TRUE(late.WaitForCycles(5));
  const ServeSummary sum = run.Stop();
  EXPECT_GT(sum.refused, 500);
  EXPECT_FALSE(agent.lost());
}

TEST(HostileTest, OutOfDescriptorsTheServerShedsClientsInsteadOfSpinning) {
  ServerConfig c = TestConfig();
  c.max_agent_connections = 5000;  // no cap before the descriptors run out
  Server s(c);
  ServerThread run(s);
  GoodAgent agent(s.agent_port(), "steady");
  ASSERT_TRUE(agent.WaitForCycles(5));
  int64_t during = 0;
  {
    const LowDescriptorLimit limit(128);  // now, after the caps were chosen
    const pid_t child = OpenIdleConnections(s.agent_port(), 400, 1500);
    ASSERT_GT(child, 0);
    during = agent.CyclesIn(1.0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
  }
  EXPECT_GT(during, 20);
  const ServeSummary sum = run.Stop();
  EXPECT_GT(sum.refused, 0);  // shed at EMFILE through the spare descriptor
  EXPECT_FALSE(agent.lost());
}

// ---- the trainer: refusals and team sides ----

// the refusals a monitor client reads in the updates of the next few cycles
std::vector<std::string> Refusals(Server& s, Client& agent, Client& monitor) {
  net::MonitorDecoder decoder;
  std::vector<std::string> out;
  std::string payload;
  while (monitor.Receive(&payload, 50)) decoder.Parse(payload);  // what was there
  for (int i = 0; i < 3; ++i) {
    agent.Send("(syn)");
    Cycle(s);
    net::PerceptorMessage m;
    EXPECT_TRUE(agent.ReceivePercept(&m));
    while (monitor.Receive(&payload, 200)) {
      EXPECT_TRUE(decoder.Parse(payload).ok());
      for (const auto& r : decoder.refusals()) out.push_back(r);
    }
  }
  return out;
}

TEST(HostileTest, TheTrainerIsToldWhyACommandWasRefused) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  Client a(s.agent_port());
  Join(s, a, "steady", 5);
  t.Send("(playMode PlayOn)(ball (pos 1e308 0 0))(time -1)(ball (pos 1 2 0.1))");
  s.Poll(kWaitMs);
  const std::vector<std::string> r = Refusals(s, a, t);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NE(r[0].find("ball: pos x 1e+308 outside"), std::string::npos) << r[0];
  EXPECT_NE(r[1].find("time: -1 outside"), std::string::npos) << r[1];
  EXPECT_NEAR(s.world().perception(0).ball_pos.x(), 1.0, 0.05);  // the sane one applied
}

TEST(HostileTest, TeamNamesAreBoundedAndAnEmptySideCanBeReleased) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  // a 4,000-character name no longer takes a side
  Client junk(s.agent_port());
  junk.Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname " + std::string(4000, 'j') +
            "))(syn)");
  s.Poll(kWaitMs);
  for (int i = 0; i < 5 && s.num_agents() > 0; ++i) s.Poll(100);
  EXPECT_TRUE(junk.Closed());
  EXPECT_EQ(s.team_name(net::Side::kLeft), "");
  auto a = std::make_unique<Client>(s.agent_port());
  Client b(s.agent_port());
  a->Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname A))(syn)");
  b.Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname B))(syn)");
  for (int i = 0; i < 5 && s.team_name(net::Side::kRight).empty(); ++i) s.Poll(100);
  EXPECT_EQ(s.team_name(net::Side::kLeft), "A");
  EXPECT_EQ(s.team_name(net::Side::kRight), "B");
  // A leaves; its name stays (as rcssserver3d) until a trainer releases the side
  a.reset();
  for (int i = 0; i < 5 && s.num_agents() > 1; ++i) s.Poll(100);
  EXPECT_EQ(s.team_name(net::Side::kLeft), "A");
  t.Send("(releaseTeam Right)(releaseTeam Left)");
  s.Poll(kWaitMs);
  EXPECT_EQ(s.team_name(net::Side::kRight), "B");  // B still has a player: refused
  EXPECT_EQ(s.team_name(net::Side::kLeft), "");
  const std::vector<std::string> r = Refusals(s, b, t);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("team B has 1 player"), std::string::npos) << r[0];
  Client c(s.agent_port());
  c.Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname C))(syn)");
  for (int i = 0; i < 5 && s.team_name(net::Side::kLeft).empty(); ++i) s.Poll(100);
  EXPECT_EQ(s.team_name(net::Side::kLeft), "C");
}

TEST(HostileTest, WithFreeEmptySidesTheLastPlayerLeavingFreesTheName) {
  ServerConfig cfg = TestConfig();
  cfg.free_empty_sides = true;
  Server s(cfg);
  auto a = std::make_unique<Client>(s.agent_port());
  a->Send("(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname test_client))(syn)");
  for (int i = 0; i < 5 && s.team_name(net::Side::kLeft).empty(); ++i) s.Poll(100);
  EXPECT_EQ(s.team_name(net::Side::kLeft), "test_client");
  a.reset();
  for (int i = 0; i < 5 && s.num_agents() > 0; ++i) s.Poll(100);
  EXPECT_EQ(s.team_name(net::Side::kLeft), "");
}

// ---- a physics fault mid-game ----

TEST(HostileTest, AWorldFaultGoesBackToTheLastGoodStateAndTheGameGoesOn) {
  Server s(TestConfig());
  Client t(s.monitor_port());
  Client a(s.agent_port());
  Join(s, a, "steady", 5);
  t.Send("(playMode PlayOn)(time 250)(score (left 2)(right 1))(ball (pos 3 2 0.042))");
  s.Poll(kWaitMs);
  net::PerceptorMessage m;
  for (int i = 0; i < 40; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m));
  }
  const double torso_x = s.world().perception(0).torso_pos.x();
  // a blow-up in the next step
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.world_for_testing().PlaceBall(Vec3(3, 2, 0.042), Vec3(nan, 0, 0));
  a.Send("(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
  EXPECT_EQ(s.summary().world_faults, 1);
  EXPECT_EQ(s.summary().restored, 1);
  for (int i = 0; i < 5; ++i) {
    a.Send("(syn)");
    Cycle(s);
    ASSERT_TRUE(a.ReceivePercept(&m));
  }
  EXPECT_FALSE(s.world().fault().active);
  EXPECT_EQ(m.game_state.play_mode, "PlayOn");
  EXPECT_GT(m.game_state.time, 250.5);  // not reset to 0
  EXPECT_EQ(m.game_state.score_left.value_or(-1), 2);
  EXPECT_EQ(m.game_state.score_right.value_or(-1), 1);
  EXPECT_NEAR(s.world().perception(0).torso_pos.x(), torso_x, 0.1);
  EXPECT_NEAR(s.world().perception(0).ball_pos.x(), 3.0, 0.1);
}

}  // namespace
}  // namespace ksobi::server
