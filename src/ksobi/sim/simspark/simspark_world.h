#pragma once
/// The network world: a `sim::Simulator` that drives a SimSpark-compatible server
/// (rcssserver3d, or `ksobi serve`) over its two protocols (simspark-domain.md 5-6):
///
///   - the agent connection (port 3100): (scene ...)(syn), (init ...), then each cycle the
///     hinge velocity effectors (+ (syn) in sync mode); the perceptor messages (time, GS, GYR,
///     ACC, HJ, FRP, See) fill sim::Perception;
///   - the trainer connection (monitor port 3200): playMode, kickOff, ball, agent move,
///     reqfullstate; its monitor state stream gives the ground truth (ball position, torso
///     pose; the ball velocity is estimated from consecutive ball positions).
///
/// Network outcomes are never exceptions: a server that closes, stops answering for
/// `timeout_ms`, or sends what does not parse sets fault() ("simspark 127.0.0.1:3100:
/// connection closed"), drops both connections and turns Step() into a no-op, so that a
/// task records a failed trial (task::Failure::kWorldFault). The next Reset() reconnects.
/// Only a bad configuration (an address that does not parse) throws InputError.
///
/// One world per server: a server hosts one episode at a time (docs/simspark-client.md).
///
///   SimsparkConfig c;
///   c.address = ParseSimsparkAddress("simspark://127.0.0.1:3100,3200", "--sim");
///   SimsparkWorld world(c);   // connects (or records a fault)
///   world.Reset();            // reconnects if needed; trainer: BeforeKickOff, ball, robot
///   world.SetJointVelocity(0, robot::kHe1, 0.5);
///   world.Step();             // effectors + syn out, the next perceptor message in

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/robot/nao.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::sim {

/// Where a SimSpark server listens.
struct SimsparkAddress {
  std::string host = "127.0.0.1";
  int agent_port = 3100;
  int monitor_port = 3200;

  /// "simspark://HOST:PORT,MONITOR_PORT".
  std::string ToString() const;
  bool operator==(const SimsparkAddress&) const = default;
};

/// True when `text` starts with "simspark://" (the value names a network world).
bool IsSimsparkAddress(std::string_view text);

/// Parses "simspark://HOST:PORT[,MONITOR_PORT]", "simspark://HOST", "simspark://:PORT" or
/// "simspark://" (defaults: host 127.0.0.1, ports 3100 and 3200). Ports 1..65535, host
/// without spaces. Throws InputError naming `option` (e.g. "--sim") on anything else.
SimsparkAddress ParseSimsparkAddress(std::string_view text, std::string_view option = "--sim");

/// The values of a repeatable `--sim` option: empty or "embedded" alone -> {} (the embedded
/// world); otherwise every value must be a simspark:// address (ParseSimsparkAddress), none
/// twice (one server hosts one episode at a time). Throws InputError naming `option`.
std::vector<SimsparkAddress> ParseSimOption(const std::vector<std::string>& values,
                                            std::string_view option = "--sim");

/// The default budgets of SimsparkConfig (ms).
inline constexpr int kDefaultCycleTimeoutMs = 5000;
inline constexpr int kDefaultConnectTimeoutMs = 30000;

/// One agent of a network world: robot index i of the world is agents[i].
struct SimsparkAgent {
  int robot_type = 0;               ///< heterogeneous NAO type 0-4, sent with the scene
  int unum = 1;                     ///< uniform number asked for in init (1-11; 0 = any free)
  std::string team_name = "KSOBI";  ///< an atom; the first team to join is Left
};

/// How the network world talks to its server.
struct SimsparkConfig {
  SimsparkAddress address;
  int robot_type = 0;  ///< the one agent's type when `agents` is empty
  std::string scene = "rsg/agent/nao/nao_hetero.rsg";
  int unum = 1;                     ///< the one agent's number when `agents` is empty
  std::string team_name = "KSOBI";  ///< the one agent's team when `agents` is empty
  /// Several agents, one connection each (robot i = agents[i]); empty: one agent from
  /// robot_type, unum and team_name.
  std::vector<SimsparkAgent> agents;
  /// Send (syn) every cycle (the server's $agentSyncMode; required for repeatable results).
  /// Without it (a real-time server) Step reads every percept that has come since the last
  /// one and keeps the newest (with the newest vision among them), so a slow cycle does not
  /// leave the agent behind the server.
  bool sync_mode = true;
  /// Open the trainer (monitor) connection: its state stream is the ground truth, its
  /// commands place robots and ball and set the play mode. A league agent has none (false):
  /// Reset only (re)connects and zeroes the commands, PlaceRobot always beams (the server
  /// honours a beam in BeforeKickOff and Goal_* only), PlaceBall, SetPlayMode and KickOff do
  /// nothing, no touches are inferred, and the ground-truth fields of the perception stay as
  /// the See's ground-truth options give them (none on a league server).
  bool trainer = true;
  /// ms every blocking wait of a running episode (send, the next perceptor message) may take
  /// before the server counts as gone. rcssserver3d answers a sync-mode cycle in well under
  /// a millisecond; the default leaves room for a loaded 2-core machine.
  int timeout_ms = kDefaultCycleTimeoutMs;
  /// ms the connection may take from the TCP connect to the confirmed init of every agent:
  /// rcssserver3d builds the robot's scene before its first percept, which takes 2-3 s on
  /// an idle 2-core machine and longer on a loaded one. A connection given up inside this
  /// budget would leave a half-created agent on the server, so the budget is generous.
  int connect_timeout_ms = kDefaultConnectTimeoutMs;
  /// Cycles to wait after init for the server to confirm the uniform number (GS unum).
  int join_cycles = 100;
  /// Before trainer commands are sent, the monitor stream is read until it has been quiet
  /// this long (ms), so that no update from before the commands is taken as ground truth.
  int monitor_quiet_ms = 3;
  /// Write one line to stderr per connect / fault.
  bool log = false;

  /// The agents: `agents`, or the one from robot_type, unum and team_name.
  std::vector<SimsparkAgent> Agents() const;
  /// "" when valid, else what is wrong (field named).
  std::string Validate() const;
};

/// Touches a network world infers (the protocol reports none but the kick-off's first):
/// a touch is given to the robot whose torso is nearest the ball horizontally when the play
/// mode goes from a kick-off to PlayOn, or when the ball, below kTouchMaxHeight and within
/// kTouchReach of that robot, changes its velocity by more than kTouchVelocityJump between
/// two monitor samples (a kick; a graze that moves the ball a few cm is not seen). A
/// heuristic: on rcssserver3d the ball is held at the centre until the kick-off's first
/// touch, and two robots next to the ball are told apart only by distance.
inline constexpr double kTouchReach = 0.45;        ///< m
inline constexpr double kTouchMaxHeight = 0.25;    ///< m, ball centre
inline constexpr double kTouchVelocityJump = 0.5;  ///< m/s

/// A Simulator over a SimSpark server: one agent connection per robot, one trainer.
class SimsparkWorld final : public Simulator {
 public:
  /// Validates the configuration (InputError), builds the robot descriptions and connects;
  /// a connection failure is recorded in fault(), not thrown.
  explicit SimsparkWorld(SimsparkConfig config);
  ~SimsparkWorld() override;
  SimsparkWorld(const SimsparkWorld&) = delete;
  SimsparkWorld& operator=(const SimsparkWorld&) = delete;

  int num_robots() const override { return static_cast<int>(agents_.size()); }
  int num_joints(int robot) const override;
  const robot::NaoDescription& description(int robot) const override;
  /// Reconnects when disconnected (clearing the fault first), then through the trainer:
  /// (playMode BeforeKickOff), ball at the centre at rest, every robot moved to its init
  /// slot, game time 0, score 0:0. Joint commands are zeroed. Applied by the server in the
  /// next cycle (with the next Step).
  void Reset() override;
  void SetJointVelocity(int robot, int joint, double rad_per_s) override;
  /// Sends the queued trainer commands, every agent's hinge effectors (and (syn)), then
  /// waits for every agent's next perceptor message and reads the monitor updates that came
  /// with them. A no-op while fault() is active.
  void Step() override;
  const Perception& perception(int robot) const override;
  const Fault& fault() const override { return fault_; }
  double time() const override;

  /// (agent (unum N)(team SIDE)(move X Y Z ROT)) with ROT = heading - 90 (noise = false);
  /// with noise, or without a trainer, a (beam ...) effector instead, with the server's own
  /// beam noise (honoured only in BeforeKickOff and Goal_*).
  void PlaceRobot(int robot, double x, double y, double heading_deg, bool noise = false) override;
  /// (ball (pos X Y Z)(vel VX VY VZ)).
  void PlaceBall(const Vec3& pos, const Vec3& vel = Vec3::Zero()) override;
  /// A real server cannot set joint angles: returns false, does nothing.
  bool SetJointAngles(int robot, const robot::JointArray<double>& deg) override;
  /// (playMode NAME).
  void SetPlayMode(PlayMode mode) override;
  /// (kickOff Left|Right|None).
  void KickOff(Team team) override;
  void SetRefereeConfig(const RefereeConfig& config) override { referee_.set_config(config); }
  /// A mirror of the server's referee: play mode, game time and score as last perceived
  /// (the rules themselves run on the server).
  const Referee& referee() const override { return referee_; }

  /// True while every connection is up.
  bool connected() const;
  /// Robot `robot`'s side as the server assigned it (kNone before the init was confirmed).
  Team team(int robot = 0) const;
  /// Robot `robot`'s uniform number (the server's, once confirmed).
  int unum(int robot = 0) const;
  /// Perceptor messages received since construction (all connections).
  long long messages() const { return messages_; }
  /// Monitor messages parsed since construction.
  long long monitor_messages() const { return monitor_messages_; }
  const SimsparkConfig& config() const { return config_; }

 private:
  struct Link;  // the sockets and their codecs
  struct Agent {
    SimsparkAgent spec;
    robot::NaoDescription nao;
    Perception perception;
    Team team = Team::kNone;
    int unum = 0;
    robot::JointArray<double> command{};
    std::string beam_pending;  // a (beam ...) effector for the next Step
    PlayMode server_play_mode = PlayMode::kBeforeKickOff;  // as its last percept said
  };

  using Clock = std::chrono::steady_clock;

  bool Connect();
  // the steps of Connect, each false after a Fail: the monitor's and the agents' TCP
  // connections, the scenes, the inits until every agent has joined, and the agents brought
  // to the same cycle with one unanswered percept each
  bool OpenSockets(Clock::time_point deadline);
  bool SendScenes(Clock::time_point deadline);
  bool JoinAgents(Clock::time_point deadline);
  bool CatchUp(Clock::time_point deadline);
  void Disconnect();
  void Fail(const std::string& what);
  bool Send(int agent, const std::string& text, int timeout_ms);
  // waits for agent's next perceptor message and applies it; a timeout is a fault unless
  // `timed_out` is given (then *timed_out is set and false returned, no fault)
  bool Receive(int agent, int timeout_ms, bool* timed_out = nullptr);
  // applies every perceptor message of `agent` already received or waiting (real-time mode)
  bool CatchUpAgent(int agent);
  // the fault of a missing percept: the connect budget while joining, else the cycle's
  void FailNoPercept(int timeout_ms);
  bool ApplyPerceptorMessage(int agent, std::string_view payload);
  // reads what the monitor sent; wait_quiet: until quiet for monitor_quiet_ms (bounded)
  bool DrainMonitor(bool wait_quiet, bool* got);
  void TakeGroundTruth();
  void QueueTrainer(const std::string& text);
  // Perception::touching_ball from what the protocol shows: the kick-off's first touch and
  // later velocity jumps of a low ball, each given to the nearest robot within reach
  void InferTouches(bool fresh_ground_truth, const Vec3& ball_vel_before);
  // a play mode set through the trainer shows in the percepts only some cycles later (on
  // rcssserver3d's single-threaded loop the trainer is read sporadically): until the server
  // confirms it (at most kPendingPlayModeCycles), older percepts do not undo it in
  // perception() and referee()
  void ExpectPlayMode(PlayMode mode);
  static constexpr int kPendingPlayModeCycles = 50;
  std::optional<PlayMode> pending_mode_;
  bool pending_confirmed_ = false;
  int pending_cycles_ = 0;

  SimsparkConfig config_;
  std::string label_;  // "simspark HOST:PORT"
  std::vector<Agent> agents_;
  std::unique_ptr<Link> link_;
  Fault fault_;
  Referee referee_;
  std::string trainer_pending_;  // trainer commands for the next Step
  bool joining_ = false;         // between the TCP connect and the confirmed inits
  bool truth_valid_ = false;     // a ground-truth sample since the last placement
  // rcssserver3d sends a monitor transform only when it changed by more than 0.005: a ball
  // placed within 5 mm of where the monitor last showed it keeps the old value there. Until
  // the monitor's ball changes after a placement, the placement is the ground truth.
  bool ball_placed_ = false;
  Vec3 placed_ball_ = Vec3::Zero();            // the commanded placement
  Vec3 monitor_ball_at_place_ = Vec3::Zero();  // the monitor's ball when it was commanded
  Vec3 last_ball_ = Vec3::Zero();
  double last_ball_time_ = 0;
  long long messages_ = 0;
  long long monitor_messages_ = 0;
};

/// One network world per call, taking `servers` in turn (one worker per server): each world
/// has `base`'s settings with the next address. `servers` must not be empty.
std::function<std::unique_ptr<Simulator>()> MakeSimsparkFactory(
    std::vector<SimsparkAddress> servers, SimsparkConfig base);

}  // namespace ksobi::sim
