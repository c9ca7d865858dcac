#pragma once
/// Rigid transforms for the kinematics: a frame's origin and axes in a parent frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "ksobi/common/geometry.h"

namespace ksobi::kinematics {

using Mat3 = Eigen::Matrix3d;

/// A frame in a parent frame: a point x of the frame is `rotation * x + position` in the
/// parent. Metres; `rotation` is orthonormal, its columns are the frame's axes.
struct Pose {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();

  /// A point of this frame, in the parent frame.
  Vec3 operator*(const Vec3& x) const { return rotation * x + position; }
  /// This frame's child `child`, in the parent frame.
  Pose operator*(const Pose& child) const {
    return {rotation * child.position + position, rotation * child.rotation};
  }
  /// The parent frame in this frame.
  Pose Inverse() const {
    const Mat3 rt = rotation.transpose();
    return {-(rt * position), rt};
  }
};

/// Rotation by `angle` (rad, right-hand rule) about the unit vector `axis` (Rodrigues).
inline Mat3 AxisRotation(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3 r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

/// Angle (rad, [0, pi]) of the rotation that takes `a` to `b` (of a^T b), accurate near 0.
inline double RotationAngle(const Mat3& a, const Mat3& b) {
  const Mat3 d = a.transpose() * b;
  const Vec3 v(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (d.trace() - 1));
}

}  // namespace ksobi::kinematics
