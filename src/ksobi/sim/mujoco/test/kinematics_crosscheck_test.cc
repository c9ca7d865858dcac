// kinematics/ against MuJoCo: the forward kinematics and the whole-body centre of mass of the
// description agree with the generated MuJoCo model's body frames and the torso's subtree
// centre of mass, for random poses of every robot type; the leg IK's solutions put MuJoCo's
// feet on their targets. Here, above sim, because kinematics ranks below it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "ksobi/common/rng.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/leg_ik.h"
#include "ksobi/sim/mujoco/mjcf_builder.h"
#include "ksobi/sim/mujoco/mujoco_world.h"

namespace ksobi::sim {
namespace {

using kinematics::BodyPoses;
using kinematics::FootPoint;
using kinematics::KinematicModel;
using kinematics::Mat3;
using kinematics::Side;
using robot::JointArray;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// one robot of `type` in its own MuJoCo data, posed by hand: the torso anywhere, turned
// anyhow, the joints at angles (deg); positions and rotations read back in the torso frame
class Posed {
 public:
  explicit Posed(int type)
      : model_(WorldModel::Create(MakeScene(1, type))), d_(mj_makeData(model_->mj())) {
    const robot::NaoDescription& desc = model_->description(0);
    for (const auto& b : desc.bodies) {
      body_.push_back(mj_name2id(model_->mj(), mjOBJ_BODY, (RobotPrefix(0) + b.name).c_str()));
      EXPECT_GE(body_.back(), 0) << b.name;
    }
  }
  const robot::NaoDescription& description() const { return model_->description(0); }

  void Set(const Vec3& torso_pos, const Quat& torso_rot, const JointArray<double>& q_deg) {
    const RobotIndex& ix = model_->index(0);
    mjtNum* root = d_->qpos + ix.root_qpos;
    for (int i = 0; i < 3; ++i) root[i] = torso_pos[i];
    root[3] = torso_rot.w();
    root[4] = torso_rot.x();
    root[5] = torso_rot.y();
    root[6] = torso_rot.z();
    for (int j = 0; j < description().num_joints(); ++j) d_->qpos[ix.qpos[j]] = DegToRad(q_deg[j]);
    mj_forward(model_->mj(), d_.get());
  }
  Vec3 Position(int body) const { return ToTorso(Vec3(d_->xpos + 3 * body_[body])); }
  Mat3 Rotation(int body) const { return TorsoRotation().transpose() * Xmat(body_[body]); }
  Vec3 SubtreeCom() const {
    return ToTorso(Vec3(d_->subtree_com + 3 * model_->index(0).torso_body));
  }
  double SubtreeMass() const { return model_->mj()->body_subtreemass[model_->index(0).torso_body]; }

 private:
  Mat3 Xmat(int id) const {
    // row-major
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * id);
  }
  Mat3 TorsoRotation() const { return Xmat(model_->index(0).torso_body); }
  Vec3 ToTorso(const Vec3& world) const {
    return TorsoRotation().transpose() * (world - Vec3(d_->xpos + 3 * model_->index(0).torso_body));
  }

  std::shared_ptr<const WorldModel> model_;
  std::unique_ptr<mjData, DataDeleter> d_;
  std::vector<int> body_;
};

JointArray<double> RandomAngles(const robot::NaoDescription& robot, Rng& rng) {
  JointArray<double> q{};
  for (const auto& j : robot.joints) q[j.id] = rng.Uniform(j.min_deg, j.max_deg);
  return q;
}

Quat RandomRotation(Rng& rng) {
  Quat r(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
  return r.normalized();
}

TEST(KinematicsCrossCheck, CentreOfMassIsMujocosSubtreeCentreOfMass) {
  Rng rng(2024);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    Posed posed(t);
    const KinematicModel model(posed.description());
    EXPECT_NEAR(posed.SubtreeMass(), model.total_mass(), 1e-9);
    double worst = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const JointArray<double> q = RandomAngles(posed.description(), rng);
      posed.Set(Vec3(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(0.2, 1.0)),
                RandomRotation(rng), q);
      const double err = (kinematics::CenterOfMass(model, q) - posed.SubtreeCom()).norm();
      EXPECT_LT(err, 1e-3) << "type " << t << " trial " << trial;  // the requirement: 1 mm
      worst = std::max(worst, err);
    }
    // in fact the two agree to rounding
    EXPECT_LT(worst, 1e-9) << "type " << t;
  }
}

TEST(KinematicsCrossCheck, BodyFramesAndFeetAreMujocos) {
  Rng rng(2025);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    Posed posed(t);
    const robot::NaoDescription& desc = posed.description();
    const KinematicModel model(desc);
    BodyPoses poses;
    for (int trial = 0; trial < 300; ++trial) {
      const JointArray<double> q = RandomAngles(desc, rng);
      posed.Set(Vec3(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(0.2, 1.0)),
                RandomRotation(rng), q);
      kinematics::ForwardKinematics(model, q, &poses);
      for (int b = 0; b < model.num_bodies(); ++b) {
        EXPECT_LT((poses.body[b].position - posed.Position(b)).norm(), 1e-9)
            << "type " << t << " " << desc.bodies[b].name;
        EXPECT_LT(kinematics::RotationAngle(poses.body[b].rotation, posed.Rotation(b)), 1e-9)
            << "type " << t << " " << desc.bodies[b].name;
      }
      // the soles: the foot box's bottom face centre in MuJoCo's foot frame
      for (Side side : {Side::kLeft, Side::kRight}) {
        const int foot = model.foot(side);
        const Vec3 sole = posed.Position(foot) +
                          posed.Rotation(foot) * Vec3(0, 0, -desc.bodies[foot].size.z() / 2);
        EXPECT_LT((kinematics::FootPose(model, poses, side).position - sole).norm(), 1e-9);
      }
    }
  }
}

TEST(KinematicsCrossCheck, LegIkPutsMujocosFeetOnTheTargets) {
  Rng rng(2026);
  for (int t = 0; t < robot::kNumTypes; ++t) {
    Posed posed(t);
    const robot::NaoDescription& desc = posed.description();
    const KinematicModel model(desc);
    const kinematics::LegIk ik(desc);
    BodyPoses poses;
    for (int trial = 0; trial < 100; ++trial) {
      // targets from other random angles; solved, posed in MuJoCo, compared there
      ForwardKinematics(model, RandomAngles(desc, rng), &poses);
      JointArray<double> q = desc.StandingPose();
      std::array<kinematics::Pose, 2> target;
      for (Side side : {Side::kLeft, Side::kRight}) {
        target[static_cast<int>(side)] = FootPose(model, poses, side, FootPoint::kAnkle);
        const kinematics::LegIkResult r =
            ik.Solve(side, target[static_cast<int>(side)], FootPoint::kAnkle);
        ASSERT_EQ(r.status, kinematics::IkStatus::kOk);
        kinematics::SetLegAngles(side, r.angles_deg, &q);
      }
      posed.Set(Vec3(0, 0, 0.5), Quat::Identity(), q);
      for (Side side : {Side::kLeft, Side::kRight}) {
        const int foot = model.foot(side);
        const kinematics::Pose& want = target[static_cast<int>(side)];
        const Vec3 ankle =
            posed.Position(foot) + posed.Rotation(foot) * model.foot_point(side, FootPoint::kAnkle);
        EXPECT_LT((ankle - want.position).norm(), 1e-6) << "type " << t;
        EXPECT_LT(kinematics::RotationAngle(posed.Rotation(foot), want.rotation), 1e-6);
      }
    }
  }
}

}  // namespace
}  // namespace ksobi::sim
