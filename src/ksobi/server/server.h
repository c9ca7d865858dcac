#pragma once
/// `ksobi serve`: the embedded MuJoCo world behind SimSpark's protocols (simspark-domain.md
/// 4-6), so that league agents (port 3100), monitors and trainers (port 3200) can connect.
///
/// One thread runs everything (sockets are non-blocking, one poll() per wait). A cycle, in
/// SimSpark's order: read every agent's messages and record their effectors; apply the
/// world changes (robots of new agents, init placement, beams, trainer commands); set the
/// joint velocities (the world delays them one cycle, as SimSpark); step 0.02 s; send each
/// agent its perceptor message and each monitor its update.
///
/// The world holds exactly the robots of the connected agents: it is rebuilt (a few ms for
/// one robot, ~0.2 s for 22) when an agent sends its scene, joins the right team or leaves,
/// and the robots already there carry their full state over (docs/server.md).
///
/// Driving it from a test, step by step:
///   Server server(config);            // binds the ports (port 0 = ephemeral)
///   ... clients connect to server.agent_port() and send ...
///   server.RunCycle(1000);            // waits for the cycle to be due, then steps
/// or as a process: server.Run(stop_flag).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/net/messages.h"
#include "ksobi/net/monitor.h"
#include "ksobi/net/sexp.h"
#include "ksobi/net/socket.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/scene.h"

namespace ksobi::server {

/// How the server is set up. Plain values with SimSpark's defaults where it has one.
struct ServerConfig {
  std::string host = "127.0.0.1";  ///< interface to bind ("0.0.0.0" = all, as SimSpark)
  int agent_port = 3100;           ///< 0 = an ephemeral port (see Server::agent_port)
  int monitor_port = 3200;         ///< 0 = an ephemeral port (see Server::monitor_port)
  /// A cycle waits until every agent with a robot has sent (syn) since the last cycle.
  bool sync_mode = false;
  /// Cycles paced to 20 ms of wall clock (missing time dropped, as SimSpark).
  bool real_time = true;
  int max_agents = 22;  ///< robots in the world at most (1..22); more agents are refused
  /// Every See also carries (mypos X Y Z)(myorien DEG)(ballpos X Y Z), as rcssserver3d's
  /// setSenseMyPos / setSenseMyOrien / setSenseBallPos (naoneckhead.rsg): the head centre,
  /// the head's heading and the ball centre, without noise, in the agent's team view.
  bool ground_truth = false;
  /// Beams land within +/-0.05 m and +/-10 deg (rcssserver3d's BeamNoiseXY, BeamNoiseAngle,
  /// taken from `physics`); false = exactly (the league's kick-optimization set-ups).
  bool beam_noise = true;
  /// Seeds vision noise, beam noise and the coin toss; 0 = a random seed (see Server::seed).
  uint64_t seed = 0;
  std::vector<int> nao_types = {0, 1, 2, 3, 4};  ///< robot types a scene may ask for
  /// Sync mode: ms a cycle waits for missing (syn)s before it runs anyway (SimSpark's 1 s
  /// select timeout), so an agent that forgot its first (syn) still gets its percepts.
  int sync_wait_ms = 1000;
  /// s an agent connection may go without a complete message (before and after its scene),
  /// in sync mode also without (syn), and any connection may leave a message incomplete
  /// (a client that drips a byte a second), before it is dropped. Monitors that only read
  /// are never silent. Checked every cycle, in both modes. 0 = never.
  double silent_timeout_s = 10.0;
  int monitor_interval = 2;            ///< cycles between monitor updates (SimSpark: 0.04 s)
  size_t max_frame_bytes = 64 * 1024;  ///< longer incoming frames drop the client
  /// Unsent bytes a client may accumulate (it does not read) before it is dropped.
  size_t max_pending_bytes = 8 * 1024 * 1024;
  /// Fairness: bytes read from one connection per pass over all of them.
  size_t max_read_bytes = 64 * 1024;
  /// Bytes one connection may send within a cycle (or 20 ms while no cycle runs); more
  /// drops it (a league agent sends ~1 kB a cycle).
  size_t max_input_bytes_per_cycle = 256 * 1024;
  /// Trainer commands one connection may send within a cycle (or 20 ms); more drops it.
  int max_trainer_commands_per_cycle = 256;
  /// Connections open at once; more are accepted and closed at once (logged once a second
  /// at most). Lowered to fit the process's descriptor limit (RLIMIT_NOFILE).
  int max_agent_connections = 64;
  int max_monitor_connections = 16;
  /// A side whose last player left gives its team name up, so another team may take it.
  /// false = names fixed for the whole run, as SimSpark; a trainer's (releaseTeam Left|Right)
  /// frees an empty side either way.
  bool free_empty_sides = false;
  bool log_connections = true;  ///< stderr line per connect / scene / init / leave
  sim::PhysicsConfig physics;   ///< the embedded world's physics

  /// "" when valid, else what is wrong (field named).
  std::string Validate() const;
};

/// What Run() did.
struct ServeSummary {
  int64_t cycles = 0;         ///< cycles stepped
  int64_t forced_cycles = 0;  ///< sync mode: cycles run after sync_wait_ms without every syn
  int agents_served = 0;      ///< agent connections accepted
  int monitors_served = 0;    ///< monitor connections accepted
  int dropped = 0;            ///< connections dropped for bad input, overflow or silence
  int refused = 0;            ///< connections closed at once: over the cap or no descriptor
  int world_faults = 0;       ///< physics faults (see restored)
  int restored = 0;           ///< faults recovered by going back to the last good state
  std::string reason;         ///< "stop requested", "killsim"
};

enum class CycleStatus {
  kStepped,   ///< one cycle ran
  kNotReady,  ///< the timeout passed before the cycle was due (sync: a syn is missing)
  kStopped,   ///< a trainer sent (killsim)
};

class Server {
 public:
  /// Validates the configuration, builds the (empty) world and binds both ports. Throws
  /// InputError for a bad configuration or a port that cannot be bound.
  explicit Server(ServerConfig config);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The bound ports (the chosen ones for port 0).
  int agent_port() const;
  int monitor_port() const;
  /// The seed in use (drawn at construction when the configuration's is 0).
  uint64_t seed() const { return seed_; }

  /// Serves the network for at most timeout_ms (< 0 = until something arrives): accepts,
  /// reads and records messages, sends what is pending. Does not step.
  void Poll(int timeout_ms);
  /// True when a cycle may run now: sync mode: at least one agent has a robot (or, with
  /// real time, always) and every agent with a robot has sent (syn); real time: the 20 ms
  /// tick has come.
  bool ReadyToStep() const;
  /// Runs one cycle now, due or not.
  void StepCycle();
  /// Polls until the cycle is due (at most timeout_ms, < 0 = no limit), then steps.
  CycleStatus RunCycle(int timeout_ms);
  /// Serves until `stop` becomes true or a trainer sends (killsim). In sync mode a cycle
  /// whose syns are missing after sync_wait_ms runs anyway; silent connections are dropped
  /// after silent_timeout_s.
  ServeSummary Run(const std::atomic<bool>& stop);

  /// Agent connections (with or without robot).
  int num_agents() const { return static_cast<int>(agents_.size()); }
  /// Monitor / trainer connections.
  int num_monitors() const { return static_cast<int>(monitors_.size()); }
  /// The connection caps in effect (the configuration's, lowered to the descriptor limit).
  int agent_connection_cap() const { return agent_cap_; }
  int monitor_connection_cap() const { return monitor_cap_; }
  /// The team names by side ("" = the side is free).
  const std::string& team_name(net::Side side) const;
  /// Robots in the world.
  int num_robots() const { return world_->num_robots(); }
  int64_t cycles() const { return summary_.cycles; }
  bool stopped() const { return stopped_; }
  /// The embedded world (for tests and tools; it is replaced when the robots change).
  const sim::MujocoWorld& world() const { return *world_; }
  /// The same, writable: for tests that inject a physics fault.
  sim::MujocoWorld& world_for_testing() { return *world_; }
  const ServeSummary& summary() const { return summary_; }

  struct Agent;
  struct Monitor;

 private:
  using Clock = std::chrono::steady_clock;

  // at most `burst` log lines a second; the first line of the next second tells how many
  // were held back (a client that reconnects in a loop cannot flood the log)
  struct RateLimit {
    Clock::time_point window{};
    int lines = 0;
    int suppressed = 0;
  };
  void LogLimited(RateLimit& limit, const std::string& line, int burst = 1);

  void Accept();
  template <typename Client>
  void AcceptFrom(net::TcpListener& listener, const char* kind,
                  std::vector<std::unique_ptr<Client>>& clients, int cap);
  void StartMonitor(Monitor& m);
  void ResetInputWindows(Clock::time_point now);
  void ReleaseTeam(sim::Team team, Monitor* trainer);
  void FreeEmptySides();
  void TakeSnapshot();
  void RecoverFromFault();
  void ReadAgent(Agent& a);
  void ReadMonitor(Monitor& m);
  void HandleAgentMessage(Agent& a, std::string_view payload);
  void HandleTrainerMessage(Monitor& m, std::string_view payload);
  void Drop(Agent& a, const std::string& why);
  void Drop(Monitor& m, const std::string& why);
  void RemoveDropped();
  void CheckSilence(Clock::time_point now);
  void RebuildWorld();
  void ApplyAgentActions();
  void ApplyTrainerCommands();
  void SendPercepts();
  // an agent's hear perceptor: the says of this cycle that reach it
  void Hear(Agent& a, const sim::Perception& p);
  // an agent's vision perceptor: what its camera sees, with noise
  void See(Agent& a);
  void SendMonitorUpdates();
  void UpdateMonitorState();
  void Flush();
  Agent* FindAgent(net::Side side, int unum);
  bool AllSynced(int* with_robot) const;

  ServerConfig config_;
  uint64_t seed_ = 0;
  Rng rng_;  // vision noise and calibration errors
  net::TcpListener agent_listener_, monitor_listener_;
  net::Poller poller_;
  net::SexpParser parser_;
  net::AgentMessage agent_message_;
  std::vector<net::TrainerCommand> trainer_commands_;
  std::vector<net::TrainerCommand> pending_trainer_;  // applied at the next cycle
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<std::unique_ptr<Monitor>> monitors_;
  std::unique_ptr<sim::MujocoWorld> world_;
  std::unique_ptr<sim::MujocoWorld> good_;  // the last good state of world_ (same robots)
  int64_t good_cycle_ = -1;                 // its cycle, -1 = none taken since the rebuild
  int faults_in_a_row_ = 0;
  int agent_cap_ = 0, monitor_cap_ = 0;
  int spare_fd_ = -1;  // given up to accept-and-close a client at the descriptor limit
  Clock::time_point accept_paused_until_{};
  Clock::time_point window_start_{};  // of the input bounds (a cycle or 20 ms)
  Clock::time_point last_silence_check_{};
  RateLimit accept_log_, refuse_log_, client_log_;
  bool roster_dirty_ = false;  // the world must be rebuilt before the next step
  std::string team_names_[3];  // by sim::Team: the first name seen is Left
  int next_id_ = 1;
  int selected_agent_ = -1;  // trainer (select): an agent id
  bool stopped_ = false;
  Clock::time_point next_tick_;
  Clock::time_point wait_start_;  // sync: when the current cycle started waiting
  ServeSummary summary_;
  net::MonitorState monitor_state_;
  struct Say {
    int speaker = 0;  // agent id
    std::string message;
  };
  std::vector<Say> says_;
};

}  // namespace ksobi::server
