// `ksobi bench serve`: cycles per second of `ksobi serve` in sync mode with N minimal
// agents over loopback, protocol included. Server and agents share this one thread (one
// core): the server runs a cycle, then each agent reads its perceptor message and answers
// with a hinge command and (syn).

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/robot/joints.h"
#include "ksobi/server/server.h"
#include "ksobi/sim/field.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

using Clock = std::chrono::steady_clock;

struct BenchAgent {
  net::Socket socket;
  net::FrameDecoder decoder;
  std::string scratch;
  std::string reply;
};

// one cycle of the server, then every agent answers its percept (he1, or every joint, set
// to a sine of the cycle)
void Cycle(server::Server& s, std::vector<BenchAgent>& agents, bool all_joints, int k,
           double* bytes, int64_t* percepts) {
  if (s.RunCycle(5000) != server::CycleStatus::kStepped)
    throw InputError("bench serve", 0, "the server did not step within 5 s");
  for (BenchAgent& a : agents) {
    std::string_view payload;
    const net::IoResult r = net::ReceiveFrame(a.socket, &a.decoder, 5000, &payload);
    if (!r.ok()) throw InputError("bench serve", 0, "agent receive: " + r.Message());
    *bytes += static_cast<double>(payload.size());
    ++*percepts;
    a.reply.clear();
    const double v = std::sin(0.05 * k);
    char buf[48];
    const int joints = all_joints ? robot::kNumBaseJoints : 1;
    for (int j = 0; j < joints; ++j) {
      std::snprintf(buf, sizeof buf, "(%s %.3f)", std::string(robot::EffectorName(j)).c_str(),
                    1.5 * v);
      a.reply += buf;
    }
    a.reply += "(syn)";
    const net::IoResult w = net::SendFrame(a.socket, a.reply, 5000, &a.scratch);
    if (!w.ok()) throw InputError("bench serve", 0, "agent send: " + w.Message());
  }
}

// trainer connections that send 64 KB frames of (dropBall) as fast as they can, and connect
// again when dropped, until destroyed (the flood of issue 18)
class Flooders {
 public:
  Flooders(int n, int port) {
    std::string payload;
    while (payload.size() < 60 * 1024) payload += "(dropBall)";
    net::AppendFrame(&frame_, payload);
    for (int i = 0; i < n; ++i)
      threads_.emplace_back([this, port] {
        while (!stop_) {
          net::Socket s;
          if (!net::Connect("127.0.0.1", port, 500, &s).ok()) continue;
          ++connections_;
          while (!stop_ && net::SendAll(s, frame_, 200).ok()) {
          }
        }
      });
  }
  ~Flooders() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }
  int connections() const { return connections_; }

 private:
  std::string frame_;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  std::vector<std::thread> threads_;
};

}  // namespace

void RegisterBenchServe(CLI::App& bench) {
  struct Opts {
    int agents = 1;
    int cycles = 5000;
    bool all_joints = false;
    int flood = 0;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = bench.add_subcommand(
      "serve", "cycles per second of ksobi serve in sync mode with N loopback agents (one core)");
  cmd->add_option("--agents", o->agents, "agents (robots), 1..22")
      ->check(CLI::Range(1, 22))
      ->capture_default_str();
  cmd->add_option("--cycles", o->cycles, "cycles measured")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_flag("--all-joints", o->all_joints,
                "drive every joint with a sine each cycle (default: only he1)");
  cmd->add_option("--flood", o->flood,
                  "then measure again while N trainer connections flood the monitor port with "
                  "64 KB frames (reconnecting when dropped); reports the ratio")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] {
    server::ServerConfig c;
    c.agent_port = 0;
    c.monitor_port = 0;
    c.sync_mode = true;
    c.real_time = false;
    c.max_agents = o->agents;
    c.seed = 1;
    c.log_connections = false;
    server::Server s(c);
    std::vector<BenchAgent> agents(o->agents);
    for (int i = 0; i < o->agents; ++i) {
      BenchAgent& a = agents[i];
      if (const net::IoResult r = net::Connect("127.0.0.1", s.agent_port(), 2000, &a.socket);
          !r.ok())
        throw InputError("bench serve", 0, "cannot connect: " + r.Message());
      const bool left = i < (o->agents + 1) / 2;
      const std::string msg = "(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 0)(teamname " +
                              std::string(left ? "BenchL" : "BenchR") + "))(syn)";
      net::SendFrame(a.socket, msg, 2000, &a.scratch);
      s.Poll(0);  // accept as they come
    }
    double bytes = 0;
    int64_t percepts = 0;
    auto cycle = [&](int k) { Cycle(s, agents, o->all_joints, k, &bytes, &percepts); };
    // warm-up: every robot built, the robots settled
    int k = 0;
    for (int i = 0; i < 5 && s.num_robots() < o->agents; ++i) s.Poll(100);
    for (; k < 50; ++k) cycle(k);
    bytes = 0;
    percepts = 0;
    const auto t0 = Clock::now();
    for (int i = 0; i < o->cycles; ++i, ++k) cycle(k);
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    const double rate = o->cycles / secs;
    nlohmann::json j = {
        {"agents", o->agents},
        {"robots", s.num_robots()},
        {"cycles", o->cycles},
        {"seconds", secs},
        {"cycles_per_s", rate},
        {"real_time_factor", rate * sim::kCycle},
        {"all_joints", o->all_joints},
        {"mean_percept_bytes", percepts > 0 ? bytes / percepts : 0.0},
    };
    if (o->flood > 0) {
      const long rss0 = ResidentKb();
      double fsecs = 0;
      int connections = 0;
      {
        Flooders flood(o->flood, s.monitor_port());
        const auto f0 = Clock::now();
        for (int i = 0; i < o->cycles; ++i, ++k) cycle(k);
        fsecs = std::chrono::duration<double>(Clock::now() - f0).count();
        connections = flood.connections();
      }
      j["flood_connections"] = o->flood;
      j["flood_reconnects"] = connections;
      j["flood_cycles_per_s"] = o->cycles / fsecs;
      j["flood_ratio"] = secs / fsecs;
      j["flood_rss_growth_kb"] = ResidentKb() - rss0;
    }
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf(
        "ksobi bench serve: %d agent(s), %d robots, sync mode, %d cycles in %.2f s: %.0f "
        "cycles/s = %.1fx real time (percepts %.0f bytes on average; one thread)\n",
        o->agents, s.num_robots(), o->cycles, secs, rate, rate * sim::kCycle,
        percepts > 0 ? bytes / percepts : 0.0);
    if (o->flood > 0)
      std::printf(
          "  under a flood of %d trainer connections (%d connects): %.0f cycles/s = %.2f of "
          "the above, server memory %+ld kB\n",
          o->flood, j["flood_reconnects"].get<int>(), j["flood_cycles_per_s"].get<double>(),
          j["flood_ratio"].get<double>(), j["flood_rss_growth_kb"].get<long>());
  });
}

}  // namespace ksobi::app
