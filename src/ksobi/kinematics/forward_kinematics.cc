#include "ksobi/kinematics/forward_kinematics.h"

#include <cmath>

#include "ksobi/common/check.h"

namespace ksobi::kinematics {

void ForwardKinematics(const KinematicModel& model, const robot::JointArray<double>& q_deg,
                       BodyPoses* poses) {
  poses->body[0] = Pose{};
  const int n = model.num_bodies();
  for (int b = 1; b < n; ++b) {
    const KinematicModel::Link& l = model.link(b);
    const Pose& parent = poses->body[l.parent];
    Pose& out = poses->body[b];
    // the anchor is fixed in the parent; the body turns about it
    const Vec3 anchor = parent.position + parent.rotation * l.parent_to_anchor;
    const Mat3& pr = parent.rotation;
    Mat3& r = out.rotation;
    if (l.joint < 0) {
      r = pr;
    } else if (l.axis_kind == 0) {
      r = pr * AxisRotation(l.axis, DegToRad(q_deg[l.joint]));
    } else {
      // parent * Rx, Ry or Rz: two columns mix
      const double t = l.axis_sign * DegToRad(q_deg[l.joint]);
      const double c = std::cos(t), s = std::sin(t);
      const int i = l.axis_kind % 3, k = (l.axis_kind + 1) % 3;  // x: 1, 2; y: 2, 0; z: 0, 1
      r.col(l.axis_kind - 1) = pr.col(l.axis_kind - 1);
      r.col(i) = c * pr.col(i) + s * pr.col(k);
      r.col(k) = c * pr.col(k) - s * pr.col(i);
    }
    out.position = anchor + out.rotation * l.anchor_to_origin;
  }
}

Vec3 CenterOfMass(const KinematicModel& model, const BodyPoses& poses) {
  Vec3 sum = Vec3::Zero();
  for (int b = 0; b < model.num_bodies(); ++b) sum += model.link(b).mass * poses.body[b].position;
  return sum / model.total_mass();
}

Vec3 CenterOfMass(const KinematicModel& model, const robot::JointArray<double>& q_deg) {
  BodyPoses poses;
  ForwardKinematics(model, q_deg, &poses);
  return CenterOfMass(model, poses);
}

Pose FootPose(const KinematicModel& model, const BodyPoses& poses, Side side, FootPoint point) {
  const int foot = model.foot(side);
  KSOBI_CHECK(foot >= 0);
  const Pose& f = poses.body[foot];
  return {f * model.foot_point(side, point), f.rotation};
}

}  // namespace ksobi::kinematics
