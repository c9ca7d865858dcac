// `ksobi serve`: the embedded world behind SimSpark's agent (3100) and monitor (3200)
// protocols, until Ctrl-C or a trainer's (killsim).

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "ksobi/server/server.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

std::atomic<bool> g_serve_stop{false};

void OnServeSignal(int) { g_serve_stop.store(true); }

struct ServeOpts {
  server::ServerConfig config;
  bool real_time = false;
  double timeout = 10.0;
  std::string beam_noise = "on";
};

// what a client may do: silence, connections, team sides
void AddClientLimits(CLI::App* cmd, ServeOpts* o) {
  cmd->add_option("--silent-timeout", o->timeout,
                  "s an agent may go without a message (in sync mode also without (syn)) and a "
                  "client may leave a message incomplete before it is dropped (0 = never; see "
                  "docs/server.md)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--max-connections", o->config.max_agent_connections,
                  "agent connections open at once (more are closed at once)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--max-monitors", o->config.max_monitor_connections,
                  "monitor / trainer connections open at once")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_flag("--free-empty-sides", o->config.free_empty_sides,
                "a side whose last player left gives up its team name (default: names fixed "
                "for the run, as rcssserver3d; a trainer's (releaseTeam Left|Right) frees one)");
}

void PrintSummary(const server::ServeSummary& sum) {
  std::fprintf(stderr,
               "ksobi serve: stopped (%s) after %lld cycles (%lld forced), %d agent and %d "
               "monitor connections, %d dropped, %d refused, %d world faults (%d recovered)\n",
               sum.reason.c_str(), static_cast<long long>(sum.cycles),
               static_cast<long long>(sum.forced_cycles), sum.agents_served, sum.monitors_served,
               sum.dropped, sum.refused, sum.world_faults, sum.restored);
}

}  // namespace

void RegisterServe(CLI::App& app) {
  auto o = std::make_shared<ServeOpts>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "run the embedded world as a SimSpark-compatible server (agents, monitors)");
  cmd->add_option("--host", o->config.host, "interface to bind (0.0.0.0 = all)")
      ->capture_default_str();
  cmd->add_option("--agent-port", o->config.agent_port, "agent port (0 = any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--monitor-port", o->config.monitor_port,
                  "monitor / trainer port (0 = any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_flag("--sync", o->config.sync_mode,
                "sync mode: a cycle waits for (syn) from every agent; no real-time pacing "
                "unless --real-time");
  cmd->add_flag("--real-time", o->real_time,
                "pace cycles to 20 ms of wall clock (the default without --sync)");
  cmd->add_flag("--ground-truth", o->config.ground_truth,
                "every See also carries (mypos X Y Z)(myorien DEG)(ballpos X Y Z), as "
                "rcssserver3d with setSenseMyPos/MyOrien/BallPos (kick optimizers need them)");
  cmd->add_option("--beam-noise", o->beam_noise,
                  "on: beams land within +/-0.05 m, +/-10 deg (rcssserver3d's default); off: "
                  "exactly (rcssserver3d's kick-optimization set-up, BeamNoiseXY = "
                  "BeamNoiseAngle = 0)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--max-agents", o->config.max_agents, "robots in the world at most")
      ->check(CLI::Range(1, 22))
      ->capture_default_str();
  cmd->add_option("--seed", o->config.seed, "random seed (0 = a random one, printed)")
      ->capture_default_str();
  AddClientLimits(cmd, o.get());
  cmd->add_option("--sync-wait-ms", o->config.sync_wait_ms,
                  "sync mode: ms a cycle waits for missing syns before it runs anyway")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_flag(
      "--quiet", [o](int64_t) { o->config.log_connections = false; },
      "log only dropped connections");
  cmd->callback([o] {
    server::ServerConfig c = o->config;
    c.real_time = !c.sync_mode || o->real_time;
    c.silent_timeout_s = o->timeout;
    c.beam_noise = o->beam_noise == "on";
    server::Server s(c);
    std::fprintf(stderr,
                 "ksobi serve: agents on %s:%d, monitors on %s:%d, %s, %s, %s, %s, seed %llu, up "
                 "to %d robots (Ctrl-C stops)\n",
                 c.host.c_str(), s.agent_port(), c.host.c_str(), s.monitor_port(),
                 c.sync_mode ? "sync mode" : "no sync",
                 c.real_time ? "real time" : "as fast as possible",
                 c.ground_truth ? "ground truth in See" : "no ground truth",
                 c.beam_noise ? "beam noise on" : "beam noise off",
                 static_cast<unsigned long long>(s.seed()), c.max_agents);
    g_serve_stop.store(false);
    std::signal(SIGINT, OnServeSignal);
    std::signal(SIGTERM, OnServeSignal);
    const server::ServeSummary sum = s.Run(g_serve_stop);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    PrintSummary(sum);
  });
}

}  // namespace ksobi::app
