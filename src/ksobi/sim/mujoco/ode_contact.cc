#include "ksobi/sim/mujoco/ode_contact.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ksobi::sim {

SphereHit CollideSphereBox(const Vec3& center, double radius, const Vec3& box_pos,
                           const Eigen::Matrix3d& box_rot, const Vec3& half) {
  SphereHit out;
  const Vec3 p = box_rot.transpose() * (center - box_pos);  // the centre in the box frame
  const Vec3 q = p.cwiseMax(-half).cwiseMin(half);          // the box's closest point
  const Vec3 d = p - q;
  const double dist = d.norm();
  if (dist > 0) {
    // the centre outside the box: the closest point's direction
    if (dist >= radius) return out;
    out.hit = true;
    out.depth = radius - dist;
    out.normal = box_rot * (d / dist);
    out.pos = box_pos + box_rot * q;
    return out;
  }
  // the centre inside: out through the nearest face
  int axis = 0;
  double least = half.x() - std::abs(p.x());
  for (int i = 1; i < 3; ++i) {
    const double face = half[i] - std::abs(p[i]);
    if (face < least) {
      least = face;
      axis = i;
    }
  }
  Vec3 n = Vec3::Zero();
  n[axis] = p[axis] >= 0 ? 1.0 : -1.0;
  out.hit = true;
  out.depth = radius + least;
  out.normal = box_rot * n;
  out.pos = center;
  return out;
}

SphereHit CollideSphereSphere(const Vec3& center, double radius, const Vec3& pos, double r) {
  SphereHit out;
  const Vec3 d = center - pos;
  const double dist = d.norm();
  if (dist >= radius + r) return out;
  out.hit = true;
  out.depth = radius + r - dist;
  out.normal = dist > 1e-12 ? Vec3(d / dist) : Vec3(Vec3::UnitZ());
  out.pos = pos + out.normal * (r - 0.5 * out.depth);
  return out;
}

SphereHit CollideSphereCapsule(const Vec3& center, double radius, const Vec3& pos,
                               const Eigen::Matrix3d& rot, double r, double half_length) {
  const Vec3 axis = rot.col(2);
  const double t = std::clamp((center - pos).dot(axis), -half_length, half_length);
  return CollideSphereSphere(center, radius, pos + t * axis, r);
}

Eigen::Matrix3d SphereInverseMassAt(const Vec3& r, double mass, double inertia) {
  // dv = J / m + (I^-1 (r x J)) x r = J / m + (|r|^2 J - (r.J) r) / i
  return Eigen::Matrix3d::Identity() / mass +
         (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()) / inertia;
}

Vec3 OdeContactImpulse(const OdeSurface& surface, double h, const Vec3& normal, double depth,
                       const Vec3& v_rel, const Eigen::Matrix3d& inverse_mass) {
  // the contact frame: the normal, then two tangents
  const Vec3 n = normal.normalized();
  const Vec3 t1 =
      (std::abs(n.z()) < 0.9 ? n.cross(Vec3::UnitZ()) : n.cross(Vec3::UnitX())).normalized();
  const Vec3 t2 = n.cross(t1);
  Eigen::Matrix3d J;
  J.row(0) = n.transpose();
  J.row(1) = t1.transpose();
  J.row(2) = t2.transpose();
  // the normal row's target: push out the depth past the surface layer, or bounce
  double target = surface.erp / h * std::max(0.0, depth - surface.min_depth);
  const double outgoing = n.dot(v_rel);
  if (surface.bounce_vel >= 0 && -outgoing > surface.bounce_vel) {
    target = std::max(target, -surface.bounce * outgoing);
  }
  // (J A J' + CFM / h) lambda = target - J v, lambda_n >= 0, the friction rows free
  Eigen::Matrix3d K = J * inverse_mass * J.transpose();
  K(0, 0) += surface.cfm / h;
  K(1, 1) += surface.slip / h;
  K(2, 2) += surface.slip / h;
  const Vec3 rhs = Vec3(target, 0, 0) - J * v_rel;
  Vec3 lambda = K.ldlt().solve(rhs);
  if (lambda.x() < 0) {
    // the normal row inactive: only the friction rows act
    lambda.x() = 0;
    lambda.tail<2>() = K.bottomRightCorner<2, 2>().ldlt().solve(rhs.tail<2>());
  }
  return J.transpose() * lambda;
}

}  // namespace ksobi::sim
