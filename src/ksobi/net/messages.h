#pragma once
/// Typed codecs of SimSpark's agent protocol (simspark-domain.md 5): the effector messages
/// an agent sends and the perceptor messages the server sends, as plain structs. No
/// simulator or robot types: names are the protocol's strings, angles are in degrees and
/// joint velocities in rad/s, as on the wire. (The monitor / trainer protocol is in
/// monitor.h.)
///
/// Formatting appends to a std::string; parsing takes a reused SexpParser and a reused
/// message struct, whose vectors keep their capacity, so the per-cycle codec does not
/// allocate once warmed up (names up to 15 bytes fit the strings' small buffer).
///
/// Server side:  ParseAgentMessage(payload, &parser, &effectors);
///               AppendPerceptorMessage(percept, &out);          // 2 decimals, server order
/// Client side:  AppendAgentMessage(effectors, &out);
///               ParsePerceptorMessage(payload, &parser, &percept);
/// Unknown effectors / perceptors are skipped and counted, not errors; a known one whose
/// arguments are missing or not numbers makes the parse fail with its byte offset.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/common/seen.h"
#include "ksobi/net/sexp.h"

namespace ksobi::net {

/// A team's side. The agent protocol spells it "left"/"right" (GS), the trainer protocol
/// "Left"/"Right".
enum class Side : uint8_t { kNone = 0, kLeft = 1, kRight = 2 };

/// "left", "right" or "none".
std::string_view SideName(Side side);
/// "left"/"Left" -> kLeft, "right"/"Right" -> kRight; nullopt otherwise.
std::optional<Side> SideFromName(std::string_view name);

/// Three values on the wire ("(a X Y Z)").
using Vec3d = std::array<double, 3>;

// ---- agent -> server: effectors (simspark-domain.md 5.2) ----

/// (scene PATH [TYPE]): the first message of a connection.
struct SceneEffector {
  std::string path = "rsg/agent/nao/nao_hetero.rsg";  ///< scene file on the server
  int robot_type = 0;  ///< heterogeneous type (0-4); -1 = not sent (e.g. rsg/agent/nao/nao.rsg)

  bool operator==(const SceneEffector&) const = default;
};

/// (init (unum N)(teamname NAME)).
struct InitEffector {
  int unum = 0;           ///< 1-11, 0 = first free number
  std::string team_name;  ///< an atom (no space or parenthesis)

  bool operator==(const InitEffector&) const = default;
};

/// (beam X Y ROT): place the robot before kick-off.
struct BeamEffector {
  double x = 0;        ///< m, own-team view
  double y = 0;        ///< m, own-team view
  double rot_deg = 0;  ///< deg, counter-clockwise, 0 = facing the opponent goal

  bool operator==(const BeamEffector&) const = default;
};

/// (NAME V): a hinge joint velocity effector, e.g. (he1 0.5), (lle3 -1.2).
struct HingeEffector {
  std::string name;     ///< effector name: he1 he2 lae1..4 rae1..4 lle1..7 rle1..7
  double velocity = 0;  ///< rad/s

  bool operator==(const HingeEffector&) const = default;
};

/// One agent message: the effectors it carries. Formatted in the order of the fields.
struct AgentMessage {
  std::optional<SceneEffector> scene;
  std::optional<InitEffector> init;
  std::optional<BeamEffector> beam;
  std::vector<HingeEffector> hinges;  ///< in message order
  std::optional<std::string> say;     ///< (say MSG): see IsValidSayMessage
  bool pass = false;                  ///< (pass)
  bool syn = false;                   ///< (syn), last
  int unknown = 0;                    ///< parse: effectors skipped for an unknown name

  bool operator==(const AgentMessage&) const = default;
  /// Empties every part, keeping the vector's capacity.
  void Clear();
};

/// The server's rule for say: 1-20 characters of 0x20-0x7E, no space, '(' or ')'.
bool IsValidSayMessage(std::string_view message);

/// Appends the effectors; numbers with `decimals` digits after the point (0-17). The team
/// name and say message must be atoms (IsAtomText; a bug otherwise: validate them where
/// they enter, e.g. the CLI).
void AppendAgentMessage(const AgentMessage& message, std::string* out, int decimals = 4);

/// Parses an agent message (server side) into *out (cleared first). Hinge effectors are
/// recognised by their names' form: letters followed by "e" and a digit (he1, lae3,
/// rle7), with exactly one numeric argument.
ParseStatus ParseAgentMessage(std::string_view text, SexpParser* parser, AgentMessage* out);

// ---- server -> agent: perceptors (simspark-domain.md 5.3) ----

/// The See's parts (common/seen.h), by their protocol names.
using Polar = ksobi::Polar;
using SeenObject = ksobi::SeenObject;
using SeenBodyPart = ksobi::SeenBodyPart;
using SeenPlayer = ksobi::SeenPlayer;
using SeenLine = ksobi::SeenLine;

/// (GS (unum N) (team left|right) (sl A) (sr B) (t T) (pm MODE)).
struct GameStatePerception {
  double time = 0;                 ///< t: game time, s
  std::string play_mode;           ///< pm: a play-mode name (simspark-domain.md 7.1)
  std::optional<int> unum;         ///< only in the first GS after the init
  Side team = Side::kNone;         ///< with unum; kNone = absent
  std::optional<int> score_left;   ///< sl
  std::optional<int> score_right;  ///< sr

  bool operator==(const GameStatePerception&) const = default;
};

/// (hear [TEAM] T self MSG) or (hear [TEAM] T DIR MSG).
struct HearPerception {
  std::string team;          ///< the speaker's team ("" = not labelled)
  double time = 0;           ///< game time, s
  bool self = false;         ///< the agent's own message
  double direction_deg = 0;  ///< horizontal direction, team view (when !self)
  std::string message;

  bool operator==(const HearPerception&) const = default;
};

/// (GYR (n torso) (rt X Y Z)).
struct GyroPerception {
  std::string name = "torso";
  Vec3d rate_deg_s{};  ///< angular velocity, deg/s, torso frame (x right, y forward, z up)

  bool operator==(const GyroPerception&) const = default;
};

/// (ACC (n torso) (a X Y Z)).
struct AccelerometerPerception {
  std::string name = "torso";
  Vec3d acceleration{};  ///< m/s^2, torso frame; about (0, 0, 9.81) standing

  bool operator==(const AccelerometerPerception&) const = default;
};

/// (HJ (n NAME) (ax DEG)).
struct HingeJointPerception {
  std::string name;  ///< hj1 hj2 raj1..4 laj1..4 rlj1..7 llj1..7
  double angle_deg = 0;

  bool operator==(const HingeJointPerception&) const = default;
};

/// (FRP (n lf|rf|lf1|rf1) (c X Y Z) (f FX FY FZ)): only while the foot has contact.
struct ForceResistancePerception {
  std::string name;
  Vec3d contact{};  ///< m, foot frame
  Vec3d force{};    ///< N, foot frame

  bool operator==(const ForceResistancePerception&) const = default;
};

/// (See ...). Formatted as landmarks, B, players, lines, then mypos, myorien, ballpos (or
/// the ground truth before the lines, see GroundTruthOrder); parsed in any order.
struct VisionPerception {
  std::vector<SeenObject> landmarks;  ///< flags and goal posts, in message order
  std::optional<Polar> ball;          ///< B
  std::vector<SeenPlayer> players;
  std::vector<SeenLine> lines;
  int skipped_lines = 0;           ///< lines with a nan or inf end, dropped as league agents do
  std::optional<Vec3d> my_pos;     ///< (mypos X Y Z), m (self-position sensor option)
  std::optional<double> my_orien;  ///< (myorien DEG)
  std::optional<Vec3d> ball_pos;   ///< (ballpos X Y Z), m

  bool operator==(const VisionPerception&) const = default;
  /// Empties every part, keeping the vectors' capacity.
  void Clear();
};

/// One perceptor message (one cycle). The optional parts that own buffers use a has_ flag
/// instead of std::optional, so that a reused message keeps them: when has_vision is false,
/// `vision` may still hold an earlier message's contents (kept for their buffers); read it
/// only when has_vision is true. After a failed parse the contents are unspecified.
struct PerceptorMessage {
  std::optional<double> time;  ///< (time (now T)): simulation time, s

  bool has_game_state = false;
  GameStatePerception game_state;

  std::vector<HearPerception> hear;
  std::optional<GyroPerception> gyro;
  std::optional<AccelerometerPerception> accelerometer;
  /// In the order to send; the server's is hj1 hj2 raj1-4 laj1-4 rlj1-6 llj1-6 (rlj7, llj7
  /// after rlj6 / llj6 for type 4).
  std::vector<HingeJointPerception> joints;
  std::vector<ForceResistancePerception> force_resistance;

  bool has_vision = false;
  VisionPerception vision;

  int unknown = 0;  ///< parse: top-level perceptors skipped for an unknown name

  /// Equal parts; game_state and vision compared only where present.
  bool operator==(const PerceptorMessage& o) const;
  /// Empties every part, keeping the buffers.
  void Clear();
};

/// Where the See's ground-truth items (mypos, myorien, ballpos) are written.
enum class GroundTruthOrder : uint8_t {
  kAfterLines,   ///< after the field lines, last in the See
  kBeforeLines,  ///< rcssserver3d 0.7.3 (measured): after B and the players, before the lines
};

/// Appends the message in the server's order: time, GS, hear, GYR, ACC, then the joints in
/// vector order, with See right after hj2, FRP rf after rlj5, rf1 after rlj6, lf after
/// llj5, lf1 after llj6 (those missing at the end); every number fixed with `decimals`
/// (the server: 2), integers as integers. Names must be atoms.
void AppendPerceptorMessage(const PerceptorMessage& message, std::string* out, int decimals = 2,
                            GroundTruthOrder ground_truth_order = GroundTruthOrder::kAfterLines);

/// Parses a perceptor message (client side) into *out (cleared first).
ParseStatus ParsePerceptorMessage(std::string_view text, SexpParser* parser, PerceptorMessage* out);

}  // namespace ksobi::net
