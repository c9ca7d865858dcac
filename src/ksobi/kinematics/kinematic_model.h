#pragma once
/// The kinematic tree of a robot description, computed once and shared (constant, like
/// MuJoCo's mjModel); the per-call buffers are the caller's (BodyPoses, forward_kinematics.h).
///
/// Frames: the torso frame is the description's (x = robot's right, y = forward, z = up,
/// origin at the torso centre). Every body's frame has its origin at the body's centre (its
/// centre of mass: the bodies are uniform symmetric solids) and the torso's axes when all
/// joint angles are 0 (the construction pose). Metres, kilograms; joint angles in degrees at
/// the interface, as everywhere in ksobi (skills, commands, perceptions).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/robot/nao.h"

namespace ksobi::kinematics {

/// Bodies a model can hold (the NAO has 23, type 4 25).
inline constexpr int kMaxBodies = 32;

enum class Side : int { kLeft = 0, kRight = 1 };

/// The point of a foot that a foot pose's position is about; the pose's rotation is always
/// that of the foot body's frame.
enum class FootPoint : int {
  kSole = 0,  ///< centre of the foot box's bottom face (type 4: of the heel part, toe excluded)
  kAnkle,     ///< the ankle roll joint's anchor: on the roll axis, fixed in the foot
  kCentre,    ///< the foot body's centre, its frame's origin
};
inline constexpr int kNumFootPoints = 3;

/// Offset of `point` from the foot body's centre, in the foot frame (m). Throws InputError if
/// the description has no such leg (ankle roll joint lle6 / rle6).
Vec3 FootPointOffset(const robot::NaoDescription& robot, Side side, FootPoint point);

class KinematicModel {
 public:
  /// One body and the hinge that moves it relative to its parent.
  struct Link {
    int parent = -1;            ///< body index, -1 for the torso (the root)
    int joint = -1;             ///< JointId of the hinge, -1: welded to the parent
    Vec3 axis = Vec3::UnitX();  ///< unit hinge axis, the same in the parent's and this frame
    /// 0: a general axis; 1, 2, 3: axis = axis_sign * x, y or z (the fast path of the FK)
    int axis_kind = 0;
    double axis_sign = 1;
    Vec3 parent_to_anchor = Vec3::Zero();  ///< the anchor from the parent's origin, parent frame
    Vec3 anchor_to_origin = Vec3::Zero();  ///< this body's origin from the anchor, this frame
    double mass = 0;                       ///< kg
  };

  /// Throws InputError if the description is not a tree of at most kMaxBodies bodies whose
  /// parents come before their children, each moved by at most one joint.
  explicit KinematicModel(const robot::NaoDescription& robot);

  int type() const { return type_; }
  int num_bodies() const { return static_cast<int>(links_.size()); }
  int num_joints() const { return num_joints_; }
  const Link& link(int body) const { return links_[body]; }
  const std::string& body_name(int body) const { return names_[body]; }
  /// Index of a body by name ("torso", "lfoot", ...), -1 if absent.
  int FindBody(std::string_view name) const;
  double total_mass() const { return total_mass_; }
  /// Body index of the foot (the ankle roll joint's child), -1 if the robot has no such leg.
  int foot(Side side) const { return foot_[static_cast<int>(side)]; }
  /// FootPointOffset of the description, kept.
  const Vec3& foot_point(Side side, FootPoint point) const {
    return foot_point_[static_cast<int>(side)][static_cast<int>(point)];
  }

 private:
  int type_ = 0;
  int num_joints_ = 0;
  double total_mass_ = 0;
  std::vector<Link> links_;
  std::vector<std::string> names_;
  std::array<int, 2> foot_{-1, -1};
  std::array<std::array<Vec3, kNumFootPoints>, 2> foot_point_{};
};

}  // namespace ksobi::kinematics
