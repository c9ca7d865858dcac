#include "ksobi/kinematics/kinematic_model.h"

#include <cmath>
#include <string>

#include "ksobi/common/error.h"

namespace ksobi::kinematics {

namespace {

int AnkleRollJoint(Side side) { return side == Side::kLeft ? robot::kLle6 : robot::kRle6; }

void Fail(const std::string& what) { throw InputError("kinematic model", 0, what); }

}  // namespace

Vec3 FootPointOffset(const robot::NaoDescription& robot, Side side, FootPoint point) {
  const int j = AnkleRollJoint(side);
  if (j >= robot.num_joints()) Fail("the robot has no ankle roll joint " + std::to_string(j));
  const robot::JointSpec& roll = robot.joints[j];
  const robot::BodySpec& foot = robot.bodies[roll.child];
  switch (point) {
    case FootPoint::kSole:
      return Vec3(0, 0, -foot.size.z() / 2);
    case FootPoint::kAnkle:
      return roll.anchor - foot.pos;
    case FootPoint::kCentre:
      break;
  }
  return Vec3::Zero();
}

KinematicModel::KinematicModel(const robot::NaoDescription& robot)
    : type_(robot.type), num_joints_(robot.num_joints()) {
  const int n = static_cast<int>(robot.bodies.size());
  if (n < 1 || n > kMaxBodies)
    Fail(std::to_string(n) + " bodies (1.." + std::to_string(kMaxBodies) + " supported)");
  if (num_joints_ > robot::kMaxJoints) Fail("more than kMaxJoints joints");
  links_.resize(n);
  names_.resize(n);
  for (int b = 0; b < n; ++b) {
    const robot::BodySpec& body = robot.bodies[b];
    const int parent = body.parent;
    if (b == 0 ? parent != -1 : (parent < 0 || parent >= b))
      Fail("body " + body.name + ": its parent must come before it (the torso first)");
    Link& l = links_[b];
    l.parent = parent;
    l.mass = body.mass;
    // welded until a joint says otherwise
    if (b > 0) l.parent_to_anchor = body.pos - robot.bodies[parent].pos;
    names_[b] = body.name;
    total_mass_ += body.mass;
  }
  for (int j = 0; j < num_joints_; ++j) {
    const robot::JointSpec& spec = robot.joints[j];
    if (spec.id != j) Fail("joint " + std::to_string(j) + " is not in JointId order");
    if (spec.child <= 0 || spec.child >= n)
      Fail("joint " + std::to_string(j) + ": its child must be a body other than the torso");
    Link& l = links_[spec.child];
    if (l.joint >= 0) Fail("body " + names_[spec.child] + " is moved by two joints");
    l.joint = j;
    l.axis = spec.axis.normalized();
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(l.axis[k]) - 1) < 1e-15) {
        l.axis_kind = k + 1;
        l.axis_sign = l.axis[k] > 0 ? 1.0 : -1.0;
      }
    }
    l.parent_to_anchor = spec.anchor - robot.bodies[l.parent].pos;
    l.anchor_to_origin = robot.bodies[spec.child].pos - spec.anchor;
  }
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    if (AnkleRollJoint(side) >= num_joints_) continue;
    foot_[s] = robot.joints[AnkleRollJoint(side)].child;
    for (int p = 0; p < kNumFootPoints; ++p)
      foot_point_[s][p] = FootPointOffset(robot, side, static_cast<FootPoint>(p));
  }
}

int KinematicModel::FindBody(std::string_view name) const {
  for (int b = 0; b < num_bodies(); ++b) {
    if (names_[b] == name) return b;
  }
  return -1;
}

}  // namespace ksobi::kinematics
