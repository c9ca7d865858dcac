#pragma once
/// Keyframe skills as the thesis defines them (section 2): a keyframe holds, per joint, a
/// target angle (degrees) and a scale (the share of the joint's drive allowed to reach the
/// target), absolute or relative; a skill is a list of (keyframe, hold time) pairs.
/// A joint may be left out of a keyframe (it keeps its current target). To hold the
/// league's formats losslessly a keyframe may mix absolute and relative joints (UT's
/// settar / inctar in one state); the thesis's keyframes are the special cases "all
/// absolute" and "all relative".

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/field.h"

namespace ksobi::skill {

/// What a keyframe does to one joint's target.
enum class TargetMode { kNone, kAbsolute, kRelative };

struct JointTarget {
  TargetMode mode = TargetMode::kNone;
  double angle = 0;             ///< degrees: the target (absolute) or its increment (relative)
  std::optional<double> scale;  ///< share of the drive, persists until set again; unset = keep
  bool operator==(const JointTarget&) const = default;
};

struct Keyframe {
  robot::JointArray<JointTarget> joints{};
  double hold = sim::kCycle;  ///< s this keyframe stays the target (rounded up to whole cycles)

  /// Sets an absolute / relative target (and optionally the scale) of one joint.
  void Set(int joint, double deg, std::optional<double> scale = std::nullopt);
  void Increment(int joint, double deg, std::optional<double> scale = std::nullopt);
  /// True if every set joint is relative (the thesis's relative keyframe); false if none is.
  bool IsRelative() const;
  bool IsAbsolute() const;
  /// Number of joints with a target.
  int NumTargets() const;
  bool operator==(const Keyframe&) const = default;
};

/// A named skill with free metadata (string values; known keys below).
struct Skill {
  std::string name;
  std::vector<Keyframe> keyframes;
  std::map<std::string, std::string> metadata;

  double Duration() const;
  bool operator==(const Skill&) const = default;
};

/// Metadata keys used by ksobi.
inline constexpr const char* kMetaKickKeyframe =
    "kick_keyframe";  ///< index of the keyframe that kicks
inline constexpr const char* kMetaPlantKeyframe =
    "plant_keyframe";  ///< index where the plant foot is set
inline constexpr const char* kMetaStartPose =
    "start_pose";  ///< "dx,dy,yaw": torso offset from the ball, m, m, deg
inline constexpr const char* kMetaKickingLeg =
    "kicking_leg";  ///< "left" or "right": the foot that kicks
inline constexpr const char* kMetaRobotType = "robot_type";
inline constexpr const char* kMetaExecutor =
    "executor";  ///< "slot": run with the FC Portugal slot executor

/// Mirrors left and right (robot::MirrorJoint / MirrorSign; the league's REFLECTSKILL rule).
/// Mirroring twice gives the original skill. The start pose's lateral offset dy and yaw flip too,
/// and a kicking_leg of left or right becomes the other.
Skill Mirror(const Skill& s, const std::string& new_name = "");

/// The start pose of metadata "start_pose" ("dx,dy,yaw": torso offset from the ball, m, m,
/// deg): false if absent; throws InputError naming the skill if it is not three finite
/// comma-separated numbers.
bool StartPoseOf(const Skill& s, double* dx, double* dy, double* yaw);
/// Writes metadata "start_pose" (shortest round-trip decimals).
void SetStartPose(Skill* s, double dx, double dy, double yaw);
Keyframe Mirror(const Keyframe& k);

/// Checks a skill against a robot: hold times > 0 and finite, angles and scales finite,
/// absolute targets and accumulated targets (starting from `start` for joints never set
/// absolutely) inside the joint ranges, no toe joints for types 0-3. Returns an empty string
/// if valid, else "keyframe K, joint NAME: what is wrong".
std::string Validate(const Skill& s, const robot::NaoDescription& robot);

/// True if `deg` lies outside the joint's range by more than 1e-9 deg (the tolerance of
/// every range check on skills).
bool OutsideRange(const robot::JointSpec& spec, double deg);
/// `deg` held inside the joint's range: what the league's agents do with a target past a
/// stop (UT's executor when it sets a target, FC Portugal's per-step joint limits). The one
/// clamp of targets that readers, executors and ClampToRanges share.
double ClampToRange(const robot::JointSpec& spec, double deg);

/// What the readers of the league's files (.skl, FC Portugal slot XML) do with a finite
/// target outside its joint's range (docs/skill-format.md, "League files: out-of-range
/// targets"). NaN, infinities and non-numbers are errors either way.
struct RangePolicy {
  /// true: refuse it (InputError "file:line: angle V of JOINT outside the range LO .. HI");
  /// false: clamp it as the league's agents do and report it.
  bool strict = false;
  /// Where clamps are reported, one "file:line: warning: ... clamped to C" line each; nullptr
  /// drops them (skill_io's loader writes them to stderr instead).
  std::vector<std::string>* warnings = nullptr;

  /// For a reader that met a target outside its range: throws InputError(source, line,
  /// outside) if strict, else appends "source:line: warning: OUTSIDE, clamped to USED".
  void Clamped(const std::string& source, int line, const std::string& outside,
               const std::string& used) const;
};

/// Keeps every accumulated target inside the robot's joint ranges: absolute targets are
/// clamped, relative ones shortened (a sampled seed can hold measured angles a little past
/// a hard stop). Returns the number of targets changed.
int ClampToRanges(Skill* s, const robot::NaoDescription& robot);

/// The targets after each keyframe, accumulating relative ones from `start` (degrees).
std::vector<robot::JointArray<double>> AccumulatedTargets(const Skill& s,
                                                          const robot::JointArray<double>& start);

/// The skill from keyframe `first` on (the thesis's "keyframes before the plant foot
/// removed"): keyframe `first` becomes absolute for every joint of `robot`, with the targets
/// and scales accumulated up to it (relative targets from `start`), so the trimmed skill
/// drives the same targets from there. The kick and plant keyframe metadata move with it
/// (the plant to 0 if it was earlier), "trimmed_before" counts the keyframes removed, and
/// the start pose metadata is removed (the robot is elsewhere at `first`). Throws
/// std::invalid_argument if `first` is not a keyframe.
Skill TrimBefore(const Skill& s, int first, const robot::NaoDescription& robot,
                 const robot::JointArray<double>& start);

/// The default pose the league's `reset` puts a body part into (UT's defaults): arms
/// -50/30/0/-50 (sign-mirrored on the right), legs 0/6/18/-30/18/-6 (mirrored), head 0.
robot::JointArray<double> DefaultResetPose();

}  // namespace ksobi::skill
