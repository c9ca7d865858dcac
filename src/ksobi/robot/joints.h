#pragma once
/// The NAO's hinge joints, named as in SimSpark (effectors he1, lae1..rle7; perceptors hj1,
/// laj1..rlj7), and the left/right mirror rule of the league's skill files.

#include <array>
#include <optional>
#include <string_view>

namespace ksobi::robot {

/// Canonical joint order used everywhere in ksobi (arrays of angles, commands, skills).
enum JointId : int {
  kHe1 = 0,
  kHe2,  // head yaw, head pitch
  kLae1,
  kLae2,
  kLae3,
  kLae4,  // left shoulder pitch, shoulder roll, elbow yaw, elbow roll
  kRae1,
  kRae2,
  kRae3,
  kRae4,  // right arm
  kLle1,
  kLle2,
  kLle3,
  kLle4,
  kLle5,
  kLle6,  // left hip yaw-pitch, hip roll, hip pitch, knee, ankle p/r
  kRle1,
  kRle2,
  kRle3,
  kRle4,
  kRle5,
  kRle6,  // right leg
  kLle7,
  kRle7,  // toes (type 4 only)
};

/// Joints of types 0-3; type 4 adds the two toes.
inline constexpr int kNumBaseJoints = 22;
/// Size of every per-joint array.
inline constexpr int kMaxJoints = 24;

template <typename T>
using JointArray = std::array<T, kMaxJoints>;

/// "he1", "lae1", ... ("lle7" for the left toe).
std::string_view EffectorName(int joint);
/// "hj1", "laj1", ...
std::string_view PerceptorName(int joint);
/// Accepts effector or perceptor names; nullopt if unknown.
std::optional<int> JointFromName(std::string_view name);

/// The joint's left/right twin (head joints map to themselves).
int MirrorJoint(int joint);
/// Sign applied to an angle when mirroring, by the league's REFLECTSKILL rule: the
/// roll/yaw-like arm and leg joints (ae2, ae3, ae4, le2, le6) flip; pitch joints, le1
/// (hip yaw-pitch, whose axes are already mirror images) and the head keep their sign.
double MirrorSign(int joint);

/// True for the two head joints.
inline bool IsHeadJoint(int joint) { return joint == kHe1 || joint == kHe2; }

}  // namespace ksobi::robot
