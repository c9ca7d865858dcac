// `ksobi bench soak`: `ksobi serve --sync` (a child process) for a long time with N scripted
// agents, M monitors and a misbehaving client that connects every few seconds (flood,
// drip, idle, garbage, a 4,000-character team name, absurd trainer values, a message cut by
// a disconnect, a burst of connect-close). Reports the server's memory (start, end, peak),
// its cycle rate, and whether a good agent was ever dropped. Run by hand (an hour):
//   ksobi bench soak --seconds 3600 --json

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/net/framing.h"
#include "ksobi/net/socket.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

using Clock = std::chrono::steady_clock;

// `ksobi serve --sync` as a child, its stderr drained by a thread
class ServeProcess {
 public:
  ServeProcess() {
    int fds[2];
    if (::pipe(fds) != 0) throw InputError("bench soak", 0, "pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], 2);
      ::close(fds[0]);
      ::execl("/proc/self/exe", "ksobi", "serve", "--sync", "--agent-port", "0", "--monitor-port",
              "0", "--seed", "7", "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    err_ = fds[0];
    // the first line names the ports
    std::string line;
    char c;
    while (line.find('\n') == std::string::npos && ::read(err_, &c, 1) == 1) line += c;
    std::smatch m;
    if (!std::regex_search(line, m,
                           std::regex(R"(agents on [^:]+:(\d+), monitors on [^:]+:(\d+))")))
      throw InputError("bench soak", 0, "ksobi serve did not start: " + line);
    agent_port_ = std::stoi(m[1]);
    monitor_port_ = std::stoi(m[2]);
    drain_ = std::thread([this] {
      char buf[4096];
      for (ssize_t n; (n = ::read(err_, buf, sizeof buf)) > 0;) log_bytes_ += n;
    });
  }
  ~ServeProcess() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    drain_.join();
    ::close(err_);
  }
  long RssKb() const { return ResidentKb(pid_); }
  bool alive() const { return ::kill(pid_, 0) == 0; }
  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }
  int64_t log_bytes() const { return log_bytes_; }

 private:
  pid_t pid_ = -1;
  int err_ = -1;
  int agent_port_ = 0, monitor_port_ = 0;
  std::atomic<int64_t> log_bytes_{0};
  std::thread drain_;
};

struct Peer {
  net::Socket socket;
  net::FrameDecoder decoder;
  std::string scratch;
  bool agent = true;
  bool lost = false;
};

void Send(const net::Socket& s, std::string_view payload, int timeout_ms = 200) {
  std::string f;
  net::AppendFrame(&f, payload);
  net::SendAll(s, f, timeout_ms);
}

// one misbehaviour, on a fresh connection, for about a second
void Misbehave(int kind, int agent_port, int monitor_port) {
  const bool monitor = kind == 0 || kind == 5;
  net::Socket s;
  if (!net::Connect("127.0.0.1", monitor ? monitor_port : agent_port, 1000, &s).ok()) return;
  const auto until = Clock::now() + std::chrono::seconds(1);
  switch (kind) {
    case 0: {  // a trainer flood
      std::string payload;
      while (payload.size() < 60 * 1024) payload += "(dropBall)";
      while (Clock::now() < until) Send(s, payload);
      break;
    }
    case 1:  // drip a header and a byte now and then
      net::SendAll(s, std::string("\0\0\0\x64(", 5), 200);
      while (Clock::now() < until && net::SendAll(s, "x", 200).ok())
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
      break;
    case 2:  // idle
      std::this_thread::sleep_for(std::chrono::seconds(1));
      break;
    case 3:  // garbage
      net::SendAll(s, "\x01\x02 garbage (((", 200);
      break;
    case 4:  // a 4,000-character team name
      Send(s, "(scene rsg/agent/nao/nao.rsg)(init (unum 0)(teamname " + std::string(4000, 'j') +
                  "))(syn)");
      break;
    case 5:  // absurd trainer values
      Send(s, "(ball (pos 1e308 0 0))(time -1)(agent (unum 1)(team Left)(move 1e300 0 0.4 0))");
      break;
    case 6:  // a message cut by a disconnect
      net::SendAll(s, std::string("\0\0\1\0(scene rsg", 14), 200);
      break;
    default:  // a burst of connect-close
      for (int i = 0; i < 100; ++i) {
        net::Socket b;
        net::Connect("127.0.0.1", agent_port, 500, &b);
      }
  }
}

struct SoakOptions {
  double seconds = 3600;
  int agents = 22;
  int monitors = 3;
  double misbehave_every = 3;
  double report_every = 60;
  bool json = false;
};

nlohmann::json Soak(const SoakOptions& o) {
  ServeProcess serve;
  std::vector<std::unique_ptr<Peer>> peers;
  for (int i = 0; i < o.agents + o.monitors; ++i) {
    auto p = std::make_unique<Peer>();
    p->agent = i < o.agents;
    const int port = p->agent ? serve.agent_port() : serve.monitor_port();
    if (const net::IoResult r = net::Connect("127.0.0.1", port, 2000, &p->socket); !r.ok())
      throw InputError("bench soak", 0, "cannot connect: " + r.Message());
    if (p->agent)
      Send(p->socket, "(scene rsg/agent/nao/nao_hetero.rsg 0)(init (unum 0)(teamname " +
                          std::string(i % 2 ? "SoakR" : "SoakL") + "))(syn)");
    peers.push_back(std::move(p));
  }
  std::atomic<bool> stop{false};
  std::atomic<int> misbehaved{0};
  std::thread bad([&] {
    for (int k = 0; !stop; ++k) {
      Misbehave(k % 8, serve.agent_port(), serve.monitor_port());
      ++misbehaved;
      for (double t = 0; t < o.misbehave_every && !stop; t += 0.1)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  int64_t percepts = 0, last_percepts = 0;
  long rss_start = -1, rss_peak = 0;
  double next_report = std::min(10.0, o.seconds / 2), last_report = 0;
  net::Poller poller;
  while (elapsed() < o.seconds && serve.alive()) {
    poller.Clear();
    for (const auto& p : peers) poller.Add(p->socket.fd());
    poller.Wait(100);
    for (size_t i = 0; i < peers.size(); ++i) {
      Peer& p = *peers[i];
      if (p.lost || !(poller.readable(static_cast<int>(i)) || poller.failed(static_cast<int>(i))))
        continue;
      const net::IoResult r = net::Receive(p.socket, &p.decoder);
      if (r.status == net::IoStatus::kClosed || r.status == net::IoStatus::kError) p.lost = true;
      std::string_view msg;
      while (p.decoder.Next(&msg) == net::FrameDecoder::Status::kFrame) {
        if (!p.agent) continue;
        ++percepts;
        Send(p.socket, "(he1 " + std::to_string(std::sin(0.01 * percepts)) + ")(syn)", 1000);
      }
    }
    if (elapsed() >= next_report) {
      const long rss = serve.RssKb();
      if (rss_start < 0) rss_start = rss;  // after the warm-up: every robot built
      rss_peak = std::max(rss_peak, rss);
      const double rate = static_cast<double>(percepts - last_percepts) /
                          std::max(1e-9, elapsed() - last_report) / std::max(1, o.agents);
      last_percepts = percepts;
      last_report = elapsed();
      std::fprintf(stderr, "soak: %6.0f s  server %ld kB  %.0f cycles/s  %d misbehaving clients\n",
                   elapsed(), rss, rate, misbehaved.load());
      next_report += o.report_every;
    }
  }
  const bool server_alive = serve.alive();
  const long rss_end = serve.RssKb();
  stop = true;
  bad.join();
  int lost = 0;
  for (const auto& p : peers) lost += p->lost;
  return {{"seconds", elapsed()},
          {"agents", o.agents},
          {"monitors", o.monitors},
          {"server_alive", server_alive},
          {"rss_start_kb", rss_start},
          {"rss_end_kb", rss_end},
          {"rss_peak_kb", std::max(rss_peak, rss_end)},
          {"cycles_per_s", static_cast<double>(percepts) / std::max(1, o.agents) / elapsed()},
          {"good_clients_dropped", lost},
          {"misbehaving_clients", misbehaved.load()},
          {"server_log_bytes", serve.log_bytes()}};
}

}  // namespace

void RegisterBenchSoak(CLI::App& bench) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "soak",
      "ksobi serve --sync for a long time with good agents, monitors and a misbehaving "
      "client: memory, cycle rate, dropped good clients");
  cmd->add_option("--seconds", o->seconds, "how long")->check(kPositive)->capture_default_str();
  cmd->add_option("--agents", o->agents, "good agents, 1..22")
      ->check(CLI::Range(1, 22))
      ->capture_default_str();
  cmd->add_option("--monitors", o->monitors, "monitors that only read")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  cmd->add_option("--misbehave-every", o->misbehave_every, "s between misbehaving clients")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--report-every", o->report_every, "s between progress lines")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] {
    const nlohmann::json j = Soak(*o);
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf("ksobi bench soak: %s\n", j.dump(1).c_str());
    if (j["good_clients_dropped"].get<int>() > 0 || !j["server_alive"].get<bool>())
      throw InputError("bench soak", 0, "a good client was dropped or the server died");
  });
}

}  // namespace ksobi::app
