#pragma once
/// The simulated NAO of SimSpark (nao_hetero.rsg), types 0-4, as plain data.
/// Frame: the torso's model frame, x = robot's right, y = forward, z = up, origin at the
/// torso centre; every body has identity orientation in the construction pose (all joint
/// angles 0: legs straight, arms straight forward). Metres, kilograms, degrees.

#include <string>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/robot/joints.h"

namespace ksobi::robot {

enum class Shape { kBox, kSphere, kCapsule };

/// One rigid body: a uniform-density solid of its shape with the given total mass.
struct BodySpec {
  std::string name;  ///< e.g. "torso", "lthigh"
  int parent = -1;   ///< index into NaoDescription::bodies, -1 for the torso
  Shape shape = Shape::kBox;
  Vec3 size = Vec3::Zero();  ///< box: full lengths x y z; sphere: (r, 0, 0); capsule along z: (r,
                             ///< cylinder length, 0)
  double mass = 0;           ///< kg
  Vec3 pos = Vec3::Zero();   ///< centre relative to the torso centre in the construction pose, m
  bool collider = false;     ///< false: mass only, no geometry (SimSpark's joint "spheres")
};

/// One hinge between a child body and its parent.
struct JointSpec {
  int id = 0;                  ///< JointId
  int child = 0;               ///< index into bodies
  Vec3 anchor = Vec3::Zero();  ///< relative to the torso centre in the construction pose, m
  Vec3 axis =
      Vec3::UnitX();  ///< unit axis in the robot frame; positive angle by the right-hand rule
  double min_deg = 0, max_deg = 0;  ///< hard stops
  double max_speed = 0;             ///< rad/s, the motor's velocity clamp
};

/// Per-type offsets of naorobottypes.rb.
struct NaoTypeParams {
  double hip1_rel_torso_x = 0.055;
  double thigh_rel_hip2_z = -0.04;
  double ankle_rel_shank_z = -0.055;
  double elbow_rel_upper_arm_y = 0.07;
  double ankle_pitch_speed = 6.1395;  ///< rad/s
  double ankle_roll_speed = 6.1395;   ///< rad/s
  bool toes = false;
};

inline constexpr double kJointMaxSpeed = 6.1395;   ///< rad/s (351.77 deg/s)
inline constexpr double kJointMaxTorque = 10.0;    ///< N m, ODE dParamFMax
inline constexpr double kBodyLinearDrag = 0.01;    ///< N per m/s, every NAO body
inline constexpr double kBodyAngularDrag = 0.01;   ///< N m per rad/s
inline constexpr double kToeLength = 0.035517656;  ///< m, type 4
inline constexpr int kNumTypes = 5;

struct NaoDescription {
  int type = 0;
  NaoTypeParams params;
  std::vector<BodySpec> bodies;   ///< bodies[0] is the torso; parents come before children
  std::vector<JointSpec> joints;  ///< 22 (types 0-3) or 24 (type 4), in JointId order

  int num_joints() const { return static_cast<int>(joints.size()); }
  /// Index of a body by name, -1 if absent.
  int FindBody(const std::string& name) const;
  double TotalMass() const;
  /// Depth of the soles below the torso centre in the construction pose (m, positive).
  double SoleDepth() const;
  /// Default standing pose used by tests and the stand: all joints 0 (legs straight),
  /// but arms hanging down (shoulder pitch -90) so they do not unbalance the robot.
  JointArray<double> StandingPose() const;
};

NaoTypeParams NaoTypeParamsFor(int type);
/// Builds the description of robot type 0..4. Throws InputError for another type.
NaoDescription MakeNao(int type);

}  // namespace ksobi::robot
