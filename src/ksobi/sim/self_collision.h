#pragma once
/// rcssserver3d's self-collision rule (simspark-domain.md 7.6; naosoccersim.rb
/// FoulOnSelfCollisions, SelfCollisionsTolerance 0.04 m, SelfCollisionJointFrozenTime 1 s,
/// SelfCollisionJointThawTime 2 s; the NAO's rsg files): the server checks the box colliders of
/// each robot against each other (without the physics engine) except the pairs its rsg files
/// exclude (thigh-torso, shank-thigh, foot-shank, toe-foot); when two overlap by more than the
/// tolerance, the joints listed for those boxes (every joint of the arm or leg the box is in;
/// the torso's none) are frozen, their motors held at velocity 0, for 1 s, and are not frozen
/// again for the 2 s after. Pure geometry and bookkeeping: the world gives the boxes' poses.

#include <utility>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"

namespace ksobi::sim {

inline constexpr double kSelfCollisionTolerance = 0.04;  ///< m
inline constexpr int kSelfCollisionFrozenCycles = 50;    ///< 1 s
inline constexpr int kSelfCollisionThawCycles = 100;     ///< 2 s

/// An oriented box: its centre, its axes (the columns of `axes`) and half lengths.
struct Box {
  Vec3 center = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Vec3 half = Vec3::Zero();
};

/// How deep two boxes overlap (m): the least overlap of their projections over the 15
/// separating axes of the separating-axis test (ODE's box-box depth); <= 0 when they are apart.
double BoxOverlap(const Box& a, const Box& b);

/// The box colliders of one NAO the rule checks, the joints each freezes and the pairs.
struct SelfColliders {
  std::vector<int> bodies;                 ///< indices into NaoDescription::bodies
  std::vector<std::vector<int>> freeze;    ///< per box: the JointIds it freezes
  std::vector<std::pair<int, int>> pairs;  ///< indices into `bodies`, each pair once
};
SelfColliders MakeSelfColliders(const robot::NaoDescription& nao);

/// One robot's frozen joints.
class SelfCollisionState {
 public:
  /// The boxes (in colliders.bodies order) at `cycle`: freezes the joints of every pair that
  /// overlaps by more than `tolerance` and is not in its thaw time. Returns whether a joint
  /// was newly frozen (a self-collision foul).
  bool Update(const SelfColliders& colliders, const std::vector<Box>& boxes, long cycle,
              double tolerance = kSelfCollisionTolerance);
  /// Whether `joint`'s motor is held at 0 in `cycle`.
  bool frozen(int joint, long cycle) const { return cycle < frozen_until_[joint]; }
  void Reset() { *this = SelfCollisionState(); }

 private:
  robot::JointArray<long> frozen_until_{}, immune_until_{};
};

}  // namespace ksobi::sim
