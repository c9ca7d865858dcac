#pragma once
/// Typed codecs of SimSpark's monitor / trainer protocol (simspark-domain.md 6, TCP port
/// 3200, the same length framing as the agent protocol):
///   - trainer commands a monitor client sends (playMode, ball, agent, kickOff, ...), as a
///     std::variant of plain structs, formatted by a client and parsed by a server;
///   - the state stream the server sends: a full state (environment header, predicates and
///     the scene graph) and deltas against it. MonitorEncoder writes it from a plain
///     MonitorState (server side, one encoder per monitor connection); MonitorDecoder reads
///     it back (client side), from ksobi's server or from SimSpark's.
///
/// The scene ksobi writes is the part of SimSpark's a monitor needs to find the ball and the
/// robots (docs/protocol.md):
///   (nd TRF (SLT ball) (nd SMN (setVisible 1) (load models/soccerball.obj) (sSc r r r)))
///   per robot: (nd TRF (SLT torso) (nd TRF (SLT identity) (nd StaticMesh (setVisible 1)
///              (load models/naobodyT.obj) (sSc 1 1 1) (resetMaterials matLeft matNum7))))
/// The team and number are carried by SimSpark's team materials matLeft / matRight and the
/// number material matNumN, which is where the decoder reads them from.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ksobi/net/messages.h"
#include "ksobi/net/sexp.h"

namespace ksobi::net {

// clang-format off
/// The server's play_modes list (simspark-domain.md 7.1); index = the monitor's play_mode.
inline constexpr std::array<std::string_view, 21> kPlayModeNames = {
    "BeforeKickOff", "KickOff_Left", "KickOff_Right", "PlayOn",                       // 0-3
    "KickIn_Left", "KickIn_Right", "corner_kick_left", "corner_kick_right",           // 4-7
    "goal_kick_left", "goal_kick_right", "offside_left", "offside_right",             // 8-11
    "GameOver", "Goal_Left", "Goal_Right", "free_kick_left", "free_kick_right",       // 12-16
    "direct_free_kick_left", "direct_free_kick_right", "pass_left", "pass_right"};    // 17-20
// clang-format on

/// Index of a play-mode name in kPlayModeNames, -1 when unknown.
int PlayModeIndex(std::string_view name);

/// A 4x4 homogeneous transform, column-major as in SimSpark's SLT: rotation in m0-m2,
/// m4-m6, m8-m10 (columns), translation in m12 m13 m14, m15 = 1.
using Matrix4 = std::array<double, 16>;

/// The identity transform.
inline constexpr Matrix4 kIdentityMatrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
/// A transform from a position (m) and a rotation matrix given row by row.
Matrix4 PoseMatrix(const Vec3d& position, const std::array<double, 9>& rotation_rows);
/// A transform from a position (m) and a unit rotation quaternion (w, x, y, z).
Matrix4 PoseMatrixFromQuaternion(const Vec3d& position,
                                 const std::array<double, 4>& quaternion_wxyz);
/// a * b.
Matrix4 Multiply(const Matrix4& a, const Matrix4& b);

// ---- trainer commands (client -> server) ----

/// (playMode MODE): a name of kPlayModeNames.
struct PlayModeCommand {
  std::string mode;
  bool operator==(const PlayModeCommand&) const = default;
};
/// (kickOff Left|Right|None); kNone = coin toss.
struct KickOffCommand {
  Side side = Side::kNone;
  bool operator==(const KickOffCommand&) const = default;
};
/// (dropBall).
struct DropBallCommand {
  bool operator==(const DropBallCommand&) const = default;
};
/// (ball (pos X Y Z)(vel VX VY VZ)), either or both: m, m/s, world frame.
struct BallCommand {
  std::optional<Vec3d> pos;
  std::optional<Vec3d> vel;
  bool operator==(const BallCommand&) const = default;
};
/// (move X Y Z ROT) of an agent command.
struct AgentMove {
  double x = 0, y = 0, z = 0;  ///< torso position, m, world
  double rot_deg = 0;          ///< absolute world yaw of the model frame: 0 faces +y, -90 faces +x
  bool operator==(const AgentMove&) const = default;
};
/// (agent (unum N)(team Left|Right)(pos X Y Z)|(move X Y Z ROT)(battery B)(temperature T)).
struct AgentCommand {
  int unum = 0;
  Side team = Side::kNone;            ///< required: Left or Right
  std::optional<Vec3d> pos;           ///< translate the robot, keep its orientation
  std::optional<AgentMove> move;      ///< translate and set the yaw
  std::optional<double> battery;      ///< legacy
  std::optional<double> temperature;  ///< legacy
  bool operator==(const AgentCommand&) const = default;
};
/// (unum N)(team T) naming an agent in select / kill / repos; both optional.
struct AgentRef {
  std::optional<int> unum;
  Side team = Side::kNone;
  bool operator==(const AgentRef&) const = default;
};
/// (select ...): no agent = the next one, unum -1 = clear the selection.
struct SelectCommand {
  AgentRef agent;
  bool operator==(const SelectCommand&) const = default;
};
/// (kill ...): disconnect an agent (no agent = the selected one).
struct KillCommand {
  AgentRef agent;
  bool operator==(const KillCommand&) const = default;
};
/// (repos ...): move an agent to a safe spot near the ball.
struct ReposCommand {
  AgentRef agent;
  bool operator==(const ReposCommand&) const = default;
};
/// (time T): set the game time, s.
struct TimeCommand {
  double time = 0;
  bool operator==(const TimeCommand&) const = default;
};
/// (score (left A)(right B)), either or both.
struct ScoreCommand {
  std::optional<int> left;
  std::optional<int> right;
  bool operator==(const ScoreCommand&) const = default;
};
/// (reqfullstate): the next update is a full state.
struct ReqFullStateCommand {
  bool operator==(const ReqFullStateCommand&) const = default;
};
/// (getAck).
struct GetAckCommand {
  bool operator==(const GetAckCommand&) const = default;
};
/// (releaseTeam Left|Right): a ksobi serve extension: forgets the team name of a side that
/// has no players, so that another team may take it (team names are otherwise fixed for the
/// whole run, as in SimSpark).
struct ReleaseTeamCommand {
  Side side = Side::kNone;
  bool operator==(const ReleaseTeamCommand&) const = default;
};
/// (killsim): the server quits.
struct KillSimCommand {
  bool operator==(const KillSimCommand&) const = default;
};

using TrainerCommand =
    std::variant<PlayModeCommand, KickOffCommand, DropBallCommand, BallCommand, AgentCommand,
                 SelectCommand, KillCommand, ReposCommand, TimeCommand, ScoreCommand,
                 ReqFullStateCommand, GetAckCommand, ReleaseTeamCommand, KillSimCommand>;

/// Appends one command; numbers fixed with `decimals` digits (0-17). Names must be atoms.
void AppendTrainerCommand(const TrainerCommand& command, std::string* out, int decimals = 4);

/// Parses a trainer message (server side): its commands, in order, replace *out. Unknown
/// commands are skipped and counted in *unknown (when given); a known command with bad
/// arguments fails the parse.
ParseStatus ParseTrainerCommands(std::string_view text, SexpParser* parser,
                                 std::vector<TrainerCommand>* out, int* unknown = nullptr);

// ---- the monitor state stream (server -> client) ----

/// The full state's environment header. Defaults: naosoccersim.rb (simspark-domain.md 6).
struct MonitorEnvironment {
  double field_length = 30;                ///< m
  double field_width = 20;                 ///< m
  double field_height = 40;                ///< m
  double goal_width = 2.1;                 ///< m
  double goal_depth = 0.6;                 ///< m
  double goal_height = 0.8;                ///< m
  double border_size = 0;                  ///< m
  double free_kick_distance = 2;           ///< m
  double wait_before_kick_off = 30;        ///< s
  double agent_radius = 0.4;               ///< m
  double ball_radius = 0.042;              ///< m
  double ball_mass = 0.026;                ///< kg
  double rule_goal_pause_time = 3;         ///< s
  double rule_kick_in_pause_time = 1;      ///< s
  double rule_half_time = 300;             ///< s
  double pass_mode_min_opp_ball_dist = 1;  ///< m
  double pass_mode_duration = 4;           ///< s
  /// Play-mode names; the state's play_mode indexes this list.
  std::vector<std::string> play_modes{kPlayModeNames.begin(), kPlayModeNames.end()};

  bool operator==(const MonitorEnvironment&) const = default;
};

/// A robot as the monitor sees it.
struct MonitorRobot {
  Side team = Side::kNone;
  int unum = 0;
  Matrix4 torso = kIdentityMatrix;  ///< torso pose in the world frame
  int type = 0;  ///< heterogeneous type (material matTypeN, mesh models/naobodyN.obj)

  bool operator==(const MonitorRobot&) const = default;
};

/// What the monitor stream carries, as plain values.
struct MonitorState {
  double time = 0;         ///< game time, s
  int play_mode = 0;       ///< index into MonitorEnvironment::play_modes
  std::string team_left;   ///< "" = no team yet (not sent)
  std::string team_right;  ///< "" = no team yet (not sent)
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  Vec3d ball{0, 0, 0.042};           ///< ball centre, world, m
  std::vector<MonitorRobot> robots;  ///< in scene order

  bool operator==(const MonitorState&) const = default;
};

/// Writes the state stream of one monitor connection: remembers what it sent, so that a
/// delta carries only what changed (predicates that changed, transforms of which an entry
/// moved by more than 0.005, as SimSpark). Numbers as SimSpark's stream: 6 significant
/// digits.
class MonitorEncoder {
 public:
  explicit MonitorEncoder(MonitorEnvironment environment = {});

  /// Appends the next message: a full state first, after RequestFullState(), or when the
  /// robots (count, teams, numbers) differ from the last full state's; a delta otherwise.
  /// Returns true when it wrote a full state.
  bool AppendUpdate(const MonitorState& state, std::string* out);
  /// Appends a full state: header, every predicate, the whole scene.
  void AppendFullState(const MonitorState& state, std::string* out);
  /// The next AppendUpdate writes a full state (on a (reqfullstate) command).
  void RequestFullState() { need_full_ = true; }
  /// A ksobi serve extension: the next message carries `(refused WORDS...)` among its
  /// predicates, telling this connection's trainer why a command was refused (monitors
  /// ignore predicates they do not know). At most kMaxNotices wait; later ones are counted.
  void AddRefusal(std::string_view why);
  static constexpr size_t kMaxNotices = 16;

  const MonitorEnvironment& environment() const { return environment_; }

 private:
  void AppendDelta(const MonitorState& state, std::string* out);

  MonitorEnvironment environment_;
  bool need_full_ = true;
  bool first_delta_ = false;  // the first delta after a full state repeats setVisible
  MonitorState sent_;         // the predicates and poses as the monitor has them
  Matrix4 ball_sent_ = kIdentityMatrix;
  std::vector<std::string> refusals_;  // for the next message
  int refusals_dropped_ = 0;
  void WriteRefusals(SexpWriter& w);
};

/// Reads the state stream (client side): keeps the scene of the last full state and applies
/// deltas to it by node position, as a monitor must.
class MonitorDecoder {
 public:
  explicit MonitorDecoder(SexpLimits limits = {});

  /// Parses one message (a frame's payload) and updates state(). A delta before any full
  /// state updates the predicates only. A delta whose scene does not match the last full
  /// state fails (kMalformed) and clears has_full_state(): request a full state then. On
  /// failure state() keeps what was applied before the error.
  ParseStatus Parse(std::string_view message);

  const MonitorState& state() const { return state_; }
  const MonitorEnvironment& environment() const { return environment_; }
  /// The current play mode's name ("" when the index is outside the play_modes list).
  std::string_view play_mode_name() const;
  bool has_full_state() const { return has_full_state_; }
  /// The last successful Parse read a full state (RSG) rather than a delta (RDS).
  bool last_was_full() const { return last_was_full_; }
  /// The `(refused ...)` predicates of the last message, their words joined by spaces.
  const std::vector<std::string>& refusals() const { return refusals_; }

 private:
  struct SceneNode {
    int parent = -1;  // index of the enclosing node, -1 at the top
    bool transform = false;
    Matrix4 local = kIdentityMatrix;
  };

  ParseStatus ParsePredicates(Sexp list);
  ParseStatus ParseFullScene(Sexp list);
  ParseStatus ParseDeltaScene(Sexp list);
  ParseStatus WalkFull(Sexp nd, int parent);
  ParseStatus WalkDelta(Sexp nd, size_t* next);
  int TransformAncestor(int node) const;
  Matrix4 World(int node) const;
  void UpdatePoses();

  SexpParser parser_;
  MonitorEnvironment environment_;
  MonitorState state_;
  std::vector<SceneNode> nodes_;  // the full state's nodes, depth first
  int ball_node_ = -1;
  std::vector<int> torso_nodes_;  // per state_.robots entry
  bool has_full_state_ = false;
  bool last_was_full_ = false;
  std::vector<std::string> refusals_;
};

}  // namespace ksobi::net
