#pragma once
// What the server's tests share: a test configuration, a loopback client, joining a game.

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "ksobi/server/server.h"

namespace ksobi::server::test_util {

constexpr int kWaitMs = 3000;  // upper bound of every wait (loopback answers at once)

inline ServerConfig TestConfig() {
  ServerConfig c;
  c.agent_port = 0;
  c.monitor_port = 0;
  c.sync_mode = true;
  c.real_time = false;
  c.seed = 11;
  c.max_agents = 4;
  c.monitor_interval = 1;
  c.log_connections = false;
  return c;
}

// a client on one of the server's ports
class Client {
 public:
  explicit Client(int port) {
    const net::IoResult r = net::Connect("127.0.0.1", port, kWaitMs, &socket_);
    EXPECT_TRUE(r.ok()) << r.Message();
  }
  void Send(std::string_view payload) {
    const net::IoResult r = net::SendFrame(socket_, payload, kWaitMs, &scratch_);
    ASSERT_TRUE(r.ok()) << r.Message();
  }
  void SendRaw(std::string_view bytes) {
    const net::IoResult r = net::SendAll(socket_, bytes, kWaitMs);
    ASSERT_TRUE(r.ok()) << r.Message();
  }
  /// The next frame's payload ("" and false when none arrives).
  bool Receive(std::string* payload, int timeout_ms = kWaitMs) {
    std::string_view p;
    const net::IoResult r = net::ReceiveFrame(socket_, &decoder_, timeout_ms, &p);
    if (!r.ok()) return false;
    payload->assign(p);
    return true;
  }
  bool ReceivePercept(net::PerceptorMessage* m, std::string* raw = nullptr) {
    std::string payload;
    if (!Receive(&payload)) return false;
    const net::ParseStatus st = net::ParsePerceptorMessage(payload, &parser_, m);
    EXPECT_TRUE(st.ok()) << st.ToString() << " in " << payload;
    if (raw) *raw = payload;
    return st.ok();
  }
  /// True when the server closed the connection (within the wait).
  bool Closed() {
    std::string payload;
    for (;;) {
      std::string_view p;
      const net::IoResult r = net::ReceiveFrame(socket_, &decoder_, kWaitMs, &p);
      if (r.status == net::IoStatus::kClosed) return true;
      if (!r.ok()) return false;
    }
  }
  void Close() { socket_.Close(); }

 private:
  net::Socket socket_;
  net::FrameDecoder decoder_;
  net::SexpParser parser_;
  std::string scratch_;
};

inline const net::HingeJointPerception* FindJoint(const net::PerceptorMessage& m,
                                                  std::string_view name) {
  for (const auto& j : m.joints)
    if (j.name == name) return &j;
  return nullptr;
}

// steps one cycle (the agents must have sent their syn) and checks it ran
inline void Cycle(Server& s) { ASSERT_EQ(s.RunCycle(kWaitMs), CycleStatus::kStepped); }

// an agent that has joined: scene, init, and its first percepts read
inline void Join(Server& s, Client& a, const std::string& team, int unum = 0) {
  a.Send("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  Cycle(s);
  net::PerceptorMessage m;
  ASSERT_TRUE(a.ReceivePercept(&m));
  a.Send("(init (unum " + std::to_string(unum) + ")(teamname " + team + "))(syn)");
  Cycle(s);
  ASSERT_TRUE(a.ReceivePercept(&m));
}

}  // namespace ksobi::server::test_util
