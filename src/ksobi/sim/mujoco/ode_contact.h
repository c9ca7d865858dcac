#pragma once
/// rcssserver3d's ball contacts as ODE computes them (simspark-domain.md 3): one collision
/// test per 0.02 s step, and a contact joint whose normal row drives the separating velocity
/// to max(ERP x depth / h, bounce x approach) with constraint force mixing CFM, and whose two
/// friction rows (mu infinite, so unbounded) drive the sliding velocity to zero, softened by
/// the force-dependent slip (a CFM). The embedded world uses this for the ball against the
/// robots (PhysicsConfig::ball_robot_ode), where MuJoCo's soft contacts sub-stepped at 5 ms
/// strike the ball differently from ODE's single step (docs/calibration.md).

#include <Eigen/Core>

#include "ksobi/common/geometry.h"

namespace ksobi::sim {

/// ODE's surface parameters of one contact pair.
struct OdeSurface {
  double erp = 0.55;         ///< soft ERP (NAO-ball: 0.55)
  double cfm = 0.02505;      ///< soft CFM of the normal row (NAO-ball: (1e-4 + 0.05) / 2)
  double slip = 0.3025;      ///< force-dependent slip: the CFM of the friction rows
  double bounce = 0.8;       ///< restitution of the normal velocity ...
  double bounce_vel = 0.8;   ///< ... when the approach is faster than this, m/s
  double min_depth = 0.001;  ///< the world's contact surface layer, m
};

/// A sphere's contact with another shape: where, how deep, the normal from the shape to the
/// sphere. hit is false when they do not overlap.
struct SphereHit {
  bool hit = false;
  Vec3 pos = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double depth = 0;
};

/// The shapes of `rot` (columns: the shape's axes in the world).
SphereHit CollideSphereBox(const Vec3& center, double radius, const Vec3& box_pos,
                           const Eigen::Matrix3d& box_rot, const Vec3& half);
SphereHit CollideSphereSphere(const Vec3& center, double radius, const Vec3& pos, double r);
/// A capsule along its local z axis, half_length the segment's half length.
SphereHit CollideSphereCapsule(const Vec3& center, double radius, const Vec3& pos,
                               const Eigen::Matrix3d& rot, double r, double half_length);

/// The inverse effective mass at a point `r` from the centre of a body of mass m with an
/// isotropic inertia i (a solid ball): the velocity change of that point per unit impulse.
Eigen::Matrix3d SphereInverseMassAt(const Vec3& r, double mass, double inertia);

/// The impulse (N s, on the sphere, world frame) of one ODE step's contact against a body
/// that the step holds on its course (a robot part driven by its motors), given the sphere
/// point's velocity relative to that body (`v_rel`, m/s, before the step's contact) and the
/// sphere's inverse effective mass there. The normal row is a complementarity condition
/// (impulse >= 0), the friction rows are unbounded (ODE's mu = infinity).
Vec3 OdeContactImpulse(const OdeSurface& surface, double h, const Vec3& normal, double depth,
                       const Vec3& v_rel, const Eigen::Matrix3d& inverse_mass);

}  // namespace ksobi::sim
