#include "ksobi/sim/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/mujoco/mjcf_builder.h"
#include "ksobi/sim/mujoco/ode_contact.h"
#include "ksobi/sim/see.h"

namespace ksobi::sim {

std::string MujocoVersion() { return mj_versionString(); }

namespace {

// mujoco's warnings are counted in mjData and turned into world faults; keep stderr quiet
void QuietWarning(const char*) {}

std::once_flag g_warning_once;

mjModel* Compile(const std::string& xml) {
  std::call_once(g_warning_once, [] { mju_user_warning = QuietWarning; });
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "ksobi_scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    throw InputError("scene", 0, "cannot create the in-memory model file");
  }
  const int idx = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (!m) throw InputError("generated MJCF", 0, std::string("MuJoCo refused the model: ") + err);
  return m;
}

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  KSOBI_CHECK(id >= 0);
  return id;
}

}  // namespace

void AddWrench(const mjModel* m, const mjData* d, int body, const mjtNum force[3],
               const mjtNum torque[3], const mjtNum point[3], mjtNum* qfrc) {
  mjtNum offset[3];
  mju_sub3(offset, point, d->subtree_com + 3 * m->body_rootid[body]);
  while (body && !m->body_dofnum[body]) body = m->body_parentid[body];
  if (!body) return;
  for (int i = m->body_dofadr[body] + m->body_dofnum[body] - 1; i >= 0; i = m->dof_parentid[i]) {
    const mjtNum* c = d->cdof + 6 * i;  // angular, then linear
    mjtNum lever[3];
    mju_cross(lever, c, offset);
    qfrc[i] += (c[3] + lever[0]) * force[0] + (c[4] + lever[1]) * force[1] +
               (c[5] + lever[2]) * force[2] + c[0] * torque[0] + c[1] * torque[1] +
               c[2] * torque[2];
  }
}

std::shared_ptr<const WorldModel> WorldModel::Create(const SceneConfig& scene) {
  if (const std::string e = scene.Validate(); !e.empty()) throw InputError("scene", 0, e);
  std::shared_ptr<WorldModel> w(new WorldModel());
  w->scene_ = scene;
  for (const auto& r : scene.robots) w->robots_.push_back(robot::MakeNao(r.type));
  w->mjcf_ = BuildMjcf(scene, w->robots_);
  w->m_ = Compile(w->mjcf_);
  const mjModel* m = w->m_;
  w->substeps_ = static_cast<int>(std::lround(kCycle / scene.physics.timestep));
  w->ball_body_ = Id(m, mjOBJ_BODY, "ball");
  w->ball_geom_ = Id(m, mjOBJ_GEOM, "ball");
  w->ground_geom_ = Id(m, mjOBJ_GEOM, "ground");
  const int ball_joint = Id(m, mjOBJ_JOINT, "ball");
  w->ball_qpos_ = m->jnt_qposadr[ball_joint];
  w->ball_dof_ = m->jnt_dofadr[ball_joint];
  w->geom_robot_.assign(m->ngeom, -1);
  for (int r = 0; r < w->num_robots(); ++r) {
    const auto& d = w->robots_[r];
    const std::string pre = RobotPrefix(r);
    RobotIndex ix;
    const int root = Id(m, mjOBJ_JOINT, pre + "root");
    ix.root_qpos = m->jnt_qposadr[root];
    ix.root_dof = m->jnt_dofadr[root];
    ix.torso_body = Id(m, mjOBJ_BODY, pre + "torso");
    ix.first_body = ix.torso_body;
    ix.num_bodies = static_cast<int>(d.bodies.size());
    ix.first_dof = ix.root_dof;
    ix.num_dofs = 6 + d.num_joints();
    for (const auto& j : d.joints) {
      const std::string name = pre + std::string(robot::EffectorName(j.id));
      const int jid = Id(m, mjOBJ_JOINT, name);
      ix.qpos[j.id] = m->jnt_qposadr[jid];
      ix.dof[j.id] = m->jnt_dofadr[jid];
      ix.actuator[j.id] = Id(m, mjOBJ_ACTUATOR, name);
      ix.lo[j.id] = DegToRad(j.min_deg);
      ix.hi[j.id] = DegToRad(j.max_deg);
      ix.max_speed[j.id] = j.max_speed;
    }
    ix.foot_body[kLeftFoot] = Id(m, mjOBJ_BODY, pre + "lfoot");
    ix.foot_body[kRightFoot] = Id(m, mjOBJ_BODY, pre + "rfoot");
    if (d.params.toes) {
      ix.foot_body[kLeftToe] = Id(m, mjOBJ_BODY, pre + "ltoe");
      ix.foot_body[kRightToe] = Id(m, mjOBJ_BODY, pre + "rtoe");
    }
    // bodies of one robot are contiguous (depth-first emission)
    for (int b = ix.first_body; b < ix.first_body + ix.num_bodies; ++b) {
      KSOBI_CHECK(m->body_rootid[b] == ix.torso_body);
    }
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_rootid[m->geom_bodyid[g]] == ix.torso_body) w->geom_robot_[g] = r;
    }
    w->index_.push_back(ix);
  }
  return w;
}

WorldModel::~WorldModel() {
  if (m_) mj_deleteModel(m_);
}

MujocoWorld::MujocoWorld(std::shared_ptr<const WorldModel> model, uint64_t seed)
    : model_(std::move(model)), seed_(seed), rng_(seed) {
  KSOBI_CHECK(model_ != nullptr);
  if (model_->scene().physics.joint_drift > 0.5) {
    // the robots' collision shapes move with the joint drift: this world's own copy
    own_ = mj_copyModel(nullptr, model_->mj());
    KSOBI_CHECK(own_ != nullptr);
    // a geom at its body's frame is placed without geom_pos: not these
    for (int g = 0; g < own_->ngeom; ++g) {
      if (model_->geom_robot(g) >= 0) own_->geom_sameframe[g] = 0;
    }
  }
  d_ = mj_makeData(mj());
  KSOBI_CHECK(d_ != nullptr);
  const int n = num_robots();
  commanded_.assign(n, {});
  delayed_.assign(n, {});
  motor_vel_.assign(n, {});
  motor_budget_.assign(n, {});
  perceptions_.assign(n, {});
  prev_torso_vel_.assign(n, Vec3::Zero());
  prev_torso_pos_.assign(n, Vec3::Zero());
  prev_torso_rot_.assign(n, Quat::Identity());
  have_prev_.assign(n, 0);
  touching_.assign(n, 0);
  touches_.reserve(n);
  frp_weight_.assign(n, {});
  drift_.assign(n, {});
  for (int r = 0; r < n; ++r) {
    const RobotIndex& ix = model_->index(r);
    drift_[r].error.assign(3 * ix.num_bodies, 0.0);
  }
  self_colliders_.resize(n);
  self_collider_geoms_.resize(n);
  self_collision_.assign(n, {});
  for (int r = 0; r < n; ++r) {
    self_colliders_[r] = MakeSelfColliders(model_->description(r));
    for (const int b : self_colliders_[r].bodies) {
      const std::string name =
          "r" + std::to_string(r) + "_" + model_->description(r).bodies[b].name;
      const int body = mj_name2id(mj(), mjOBJ_BODY, name.c_str());
      KSOBI_CHECK(body >= 0);
      int geom = -1;
      for (int g = mj()->body_geomadr[body];
           g < mj()->body_geomadr[body] + mj()->body_geomnum[body]; ++g)
        if (mj()->geom_type[g] == mjGEOM_BOX && geom < 0) geom = g;
      KSOBI_CHECK(geom >= 0);
      self_collider_geoms_[r].push_back(geom);
    }
  }
  dof_motor_.assign(mj()->nv, DofMotor{});
  for (int r = 0; r < n; ++r) {
    for (int j = 0; j < num_joints(r); ++j) dof_motor_[model_->index(r).dof[j]] = {r, j};
  }
  if (model_->scene().vision) {
    head_body_.assign(n, -1);
    part_body_.assign(n, {-1, -1, -1, -1, -1});
    for (int r = 0; r < n; ++r) {
      head_body_[r] = BodyId(r, "head");
      for (int k = 0; k < 5; ++k) part_body_[r][k] = BodyId(r, kSeenParts[k]);
    }
  }
  Reset();
}

MujocoWorld::~MujocoWorld() {
  if (d_) mj_deleteData(d_);
  if (own_) mj_deleteModel(own_);
}

void MujocoWorld::Reset() {
  const mjModel* m = mj();
  mj_resetData(m, d_);
  rng_ = Rng(seed_);
  referee_.Reset();
  for (auto& sc : self_collision_) sc.Reset();
  events_.clear();
  repositions_.clear();
  fault_ = {};
  latency_ = model_->scene().physics.latency;
  cycle_ = 0;
  ball_on_ground_ = false;
  for (int i = 0; i < mjNWARNING && i < 8; ++i) warnings_[i] = 0;
  const int n = num_robots();
  std::vector<int> slot(3, 0);
  for (int r = 0; r < n; ++r) {
    commanded_[r].fill(0);
    delayed_[r].fill(0);
    motor_vel_[r].fill(0);
    prev_torso_vel_[r].setZero();
    have_prev_[r] = 0;
    // SimSpark's automatic init slots: columns from the corner, 1.2 m apart
    const Team team = model_->scene().robots[r].team;
    const int k = slot[static_cast<int>(team)]++;
    const double x = -15 + 0.8 + 0.8 * (k / 16);
    const double y = 9.2 - 1.2 * (k % 16);
    if (team == Team::kLeft)
      PlaceRobot(r, x, y, 0);
    else
      PlaceRobot(r, -x, y, 180);
  }
  PlaceBall(Vec3(0, 0, kBallRadius));
  mj_forward(m, d_);
  UpdatePerceptions();
  ResetVision();
  See();
}

void MujocoWorld::ResetVision() {
  // a stream apart from rng_'s (the same seed would repeat its draws)
  vision_rng_ = Rng(seed_ ^ 0x76697369'6f6e0001ULL);
  calibration_.assign(num_robots(), Vec3::Zero());
  if (!model_->scene().vision) return;
  for (Vec3& c : calibration_) c = DrawCalibration(vision_rng_);
}

void MujocoWorld::See() {
  // as ksobi serve's See (SeeScene), robot after robot
  const int n = num_robots();
  const bool now = model_->scene().vision && cycle_ % kVisionEveryCycles == 0;
  for (int r = 0; r < n; ++r) perceptions_[r].has_vision = now;
  if (!now) return;
  Vec3 ball;
  Quat rot;
  BodyPose(model_->ball_body(), &ball, &rot);
  std::vector<VisibleRobot> visible;
  visible.reserve(n);
  for (int o = 0; o < n; ++o) {
    const RobotSpec& spec = model_->scene().robots[o];
    if (spec.team == Team::kNone) continue;
    VisibleRobot v;
    v.team = kEmbeddedTeamNames[static_cast<int>(spec.team)];
    v.unum = spec.unum;
    for (int k = 0; k < 5; ++k) {
      v.has[k] = part_body_[o][k] >= 0;
      if (v.has[k]) BodyPose(part_body_[o][k], &v.parts[k], &rot);
    }
    visible.push_back(v);
  }
  for (int r = 0; r < n; ++r) {
    Vision& v = perceptions_[r].vision;
    v.Clear();
    if (head_body_[r] < 0) continue;
    Camera cam;
    BodyPose(head_body_[r], &cam.pos, &cam.rot);
    cam.calibration = calibration_[r];
    SeeScene(cam, ball, visible, vision_rng_, &v.landmarks, &v.ball, &v.players, &v.lines);
  }
}

void MujocoWorld::CheckSelfCollisions() {
  const mjModel* m = mj();
  std::vector<Box> boxes;
  for (int r = 0; r < num_robots(); ++r) {
    boxes.clear();
    for (const int g : self_collider_geoms_[r]) {
      Box b;
      b.center = Vec3(d_->geom_xpos[3 * g], d_->geom_xpos[3 * g + 1], d_->geom_xpos[3 * g + 2]);
      b.axes =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->geom_xmat + 9 * g);
      b.half = Vec3(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
      boxes.push_back(b);
    }
    if (self_collision_[r].Update(self_colliders_[r], boxes, cycle_))
      events_.push_back(RefereeEvent::kSelfCollisionFoul);
  }
}

void MujocoWorld::SetJointVelocity(int robot, int joint, double v) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  KSOBI_CHECK(joint >= 0 && joint < num_joints(robot));
  // a NaN command is dropped (the motor keeps its previous target), never simulated
  if (!std::isfinite(v)) return;
  commanded_[robot][joint] = v;
}

void MujocoWorld::PlaceRobot(int robot, double x, double y, double heading_deg, bool noise) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  const RobotIndex& ix = model_->index(robot);
  const PhysicsConfig& p = model_->scene().physics;
  if (noise) {
    x += rng_.Uniform(-1, 1) * p.beam_noise_xy;
    y += rng_.Uniform(-1, 1) * p.beam_noise_xy;
    heading_deg += rng_.Uniform(-1, 1) * p.beam_noise_deg;
  }
  // heading 0 faces +x: the model's forward axis (+y) turned by heading - 90 degrees
  const double yaw = DegToRad(heading_deg - 90.0);
  mjtNum* q = d_->qpos + ix.root_qpos;
  q[0] = x;
  q[1] = y;
  q[2] = model_->description(robot).SoleDepth() + 0.015;
  q[3] = std::cos(yaw / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(yaw / 2);
  for (int i = 0; i < ix.num_dofs; ++i) d_->qvel[ix.first_dof + i] = 0;
  prev_torso_vel_[robot].setZero();
  have_prev_[robot] = 0;
  ClearJointDrift(robot);
}

void MujocoWorld::MoveRobotBy(int robot, const Vec2& delta) {
  const RobotIndex& ix = model_->index(robot);
  mjtNum* q = d_->qpos + ix.root_qpos;
  q[0] += delta.x();
  q[1] += delta.y();
  // its perception and IMU history move with it (no jump in the estimated velocity)
  const Vec3 d3(delta.x(), delta.y(), 0);
  perceptions_[robot].torso_pos += d3;
  prev_torso_pos_[robot] += d3;
  ClearJointDrift(robot);
}

bool MujocoWorld::SetJointAngles(int robot, const robot::JointArray<double>& deg) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  const RobotIndex& ix = model_->index(robot);
  for (int j = 0; j < num_joints(robot); ++j) {
    const double a = std::clamp(DegToRad(deg[j]), ix.lo[j], ix.hi[j]);
    d_->qpos[ix.qpos[j]] = a;
    d_->qvel[ix.dof[j]] = 0;
    commanded_[robot][j] = delayed_[robot][j] = motor_vel_[robot][j] = 0;
  }
  ClearJointDrift(robot);
  return true;
}

void MujocoWorld::PlaceBall(const Vec3& pos, const Vec3& vel) {
  const int qa = model_->ball_qpos(), da = model_->ball_dof();
  d_->qpos[qa + 0] = pos.x();
  d_->qpos[qa + 1] = pos.y();
  d_->qpos[qa + 2] = pos.z();
  d_->qpos[qa + 3] = 1;
  d_->qpos[qa + 4] = d_->qpos[qa + 5] = d_->qpos[qa + 6] = 0;
  for (int i = 0; i < 6; ++i) d_->qvel[da + i] = 0;
  d_->qvel[da + 0] = vel.x();
  d_->qvel[da + 1] = vel.y();
  d_->qvel[da + 2] = vel.z();
}

bool MujocoWorld::PushRobot(int robot, const Vec3& dv) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  if (!dv.allFinite()) return false;
  // the free joint's first three dofs: the torso's linear velocity, world frame
  mjtNum* v = d_->qvel + model_->index(robot).root_dof;
  for (int i = 0; i < 3; ++i) v[i] += dv[i];
  return true;
}

void MujocoWorld::KickOff(Team team) {
  referee_.KickOff(team, rng_.Uniform());
  RefreshGameState();
}

void MujocoWorld::RefreshGameState() {
  for (auto& p : perceptions_) {
    p.play_mode = referee_.play_mode();
    p.game_time = referee_.game_time();
    p.score_left = referee_.score_left();
    p.score_right = referee_.score_right();
  }
}

void MujocoWorld::Step() {
  if (fault_.active) return;
  const mjModel* m = mj();
  const int n = num_robots();
  if (own_) {
    // a robot placed or posed since the last cycle starts its drift here
    bool need = false;
    for (const auto& drift : drift_) need = need || !drift.have_start;
    if (need) {
      mj_kinematics(m, d_);
      mj_comPos(m, d_);
      for (int r = 0; r < n; ++r) {
        if (!drift_[r].have_start) SnapshotJointDrift(r);
      }
    }
  }
  // commands: with latency the agents' commands of the previous cycle act now
  for (int r = 0; r < n; ++r) {
    const RobotIndex& ix = model_->index(r);
    const auto& cmd = latency_ ? delayed_[r] : commanded_[r];
    for (int j = 0; j < num_joints(r); ++j) {
      // SimSpark writes a new motor velocity while the joint is strictly inside its stops, and
      // (measured) one back inside while it is at a stop (stop_takes_command_inside)
      const double q = d_->qpos[ix.qpos[j]];
      const bool inward = model_->scene().physics.stop_takes_command_inside > 0.5 &&
                          ((q >= ix.hi[j] && cmd[j] < 0) || (q <= ix.lo[j] && cmd[j] > 0));
      if ((q > ix.lo[j] && q < ix.hi[j]) || inward) {
        motor_vel_[r][j] = std::clamp(cmd[j], -ix.max_speed[j], ix.max_speed[j]);
      }
      if (self_collision_[r].frozen(j, cycle_)) motor_vel_[r][j] = 0;  // a self-collision foul
    }
    if (latency_) delayed_[r] = commanded_[r];
    // the cycle's motor impulse (N m s) per joint, spent over the sub-steps
    motor_budget_[r].fill(model_->scene().physics.motor_max_torque * kCycle);
  }
  std::fill(touching_.begin(), touching_.end(), 0);
  ball_contacts_.clear();
  if (model_->scene().physics.ball_robot_ode > 0.5) OdeBallContacts();
  const Vec3 prev_ball(d_->qpos[model_->ball_qpos()], d_->qpos[model_->ball_qpos() + 1],
                       d_->qpos[model_->ball_qpos() + 2]);
  for (int s = 0; s < model_->substeps(); ++s) {
    SubStep();
    if (DetectFault()) return;
  }
  ++cycle_;
  UpdatePerceptions(true);
  See();
  // rules
  touches_.clear();
  for (int r = 0; r < n; ++r) {
    if (touching_[r]) touches_.push_back({r, model_->scene().robots[r].team});
  }
  const Vec3 ball_now(d_->qpos[model_->ball_qpos()], d_->qpos[model_->ball_qpos() + 1],
                      d_->qpos[model_->ball_qpos() + 2]);
  const RefereeOutput out = referee_.Update(kCycle, prev_ball, ball_now, touches_, n);
  events_ = out.events;
  repositions_.clear();
  if (out.place_ball) PlaceBall(*out.place_ball);
  // the rules that move players (kick-off clearing, set pieces, robots down too long, a
  // crowded own area): each moved robot keeps its pose, joints and motion
  bool moved = false;
  if (referee_.config().player_rules) {
    players_.clear();
    for (int r = 0; r < n; ++r) {
      const Perception& p = perceptions_[r];
      PlayerState ps;
      ps.robot = r;
      ps.team = model_->scene().robots[r].team;
      ps.goalie = model_->scene().robots[r].unum == 1;
      ps.pos = p.torso_pos.head<2>();
      ps.standing = !Fallen(p);
      ps.on_ground = !ps.standing && p.torso_pos.z() < kLyingTorsoHeight;
      ps.unum = model_->scene().robots[r].unum;
      players_.push_back(ps);
    }
    // who touches whom, and where on average (the last sub-step's contacts)
    pair_contacts_.assign(static_cast<size_t>(n), {});
    for (int c = 0; c < d_->ncon; ++c) {
      const int a = model_->geom_robot(d_->contact[c].geom1);
      const int b = model_->geom_robot(d_->contact[c].geom2);
      if (a < 0 || b < 0 || a == b) continue;
      const Vec2 at(d_->contact[c].pos[0], d_->contact[c].pos[1]);
      auto add = [&](int self, int other) {
        std::vector<int>& v = players_[self].touching;
        const auto it = std::find(v.begin(), v.end(), other);
        const size_t k = static_cast<size_t>(it - v.begin());
        if (it == v.end()) {
          v.push_back(other);
          players_[self].touch_points.push_back(Vec2::Zero());
          pair_contacts_[self].push_back(0);
        }
        players_[self].touch_points[k] += at;
        ++pair_contacts_[self][k];
      };
      add(a, b);
      add(b, a);
    }
    for (int r = 0; r < n; ++r)
      for (size_t k = 0; k < players_[r].touch_points.size(); ++k)
        players_[r].touch_points[k] /= static_cast<double>(pair_contacts_[r][k]);
    repositions_ = referee_.PlacePlayers(kCycle, players_, ball_now);
    for (const Reposition& mv : repositions_) {
      MoveRobotBy(mv.robot, mv.to - players_[mv.robot].pos);
      moved = true;
    }
  }
  if (referee_.config().self_collision_fouls && !IsPaused(referee_.play_mode()))
    CheckSelfCollisions();
  if (out.place_ball || moved) mj_kinematics(m, d_);
  RefreshGameState();
  if (out.place_ball) {
    for (auto& p : perceptions_) {
      p.ball_pos = *out.place_ball;
      p.ball_vel.setZero();
    }
  }
  UpdateJointDrift();
}

void MujocoWorld::SubStep() {
  const mjModel* m = mj();
  const PhysicsConfig& p = model_->scene().physics;
  mj_step1(m, d_);
  // this sub-step's applied forces (drag, the ball's ODE contacts), as joint forces
  mju_zero(d_->qfrc_applied, m->nv);
  ScanBallContacts();
  const bool motor_constraint = p.motor_constraint > 0.5;
  motor_rows_.clear();
  if (motor_constraint) SetMotorConstraintRows();
  for (int r = 0; r < num_robots(); ++r) {
    if (!motor_constraint) DriveJointMotors(r);
    ApplyBodyDrag(r);
  }
  ApplyBallContactForces();
  ApplyBallDrag();
  mj_step2(m, d_);
  if (motor_constraint && p.motor_cycle_impulse > 0.5) SpendMotorImpulse();
}

void MujocoWorld::ScanBallContacts() {
  // contacts of this sub-step: who touches the ball, is the ball on the ground
  const int ball_geom = model_->ball_geom();
  ball_on_ground_ = false;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    int other;
    if (con.geom1 == ball_geom)
      other = con.geom2;
    else if (con.geom2 == ball_geom)
      other = con.geom1;
    else
      continue;
    if (other == model_->ground_geom()) {
      ball_on_ground_ = true;
    } else if (const int r = model_->geom_robot(other); r >= 0) {
      touching_[r] = 1;
    }
  }
}

void MujocoWorld::SetMotorConstraintRows() {
  const mjModel* m = mj();
  const PhysicsConfig& p = model_->scene().physics;
  const double h = p.timestep;
  mju_zero(d_->ctrl, m->nu);
  // ODE-like motor: each joint's dof-friction row (frictionloss = the torque limit) gets the
  // reference acceleration that reaches the target velocity in this sub-step; the solver
  // finds the torques together with the contacts, each within its bound
  for (int i = 0; i < d_->nefc; ++i) {
    if (d_->efc_type[i] != mjCNSTR_FRICTION_DOF) continue;
    const int dof = d_->efc_id[i];
    const auto [r, j] = dof_motor_[dof];
    if (r < 0) continue;
    const RobotIndex& ix = model_->index(r);
    double target = motor_vel_[r][j];
    const double q = d_->qpos[ix.qpos[j]];
    if ((q >= ix.hi[j] && target > 0) || (q <= ix.lo[j] && target < 0)) target = 0;
    d_->efc_aref[i] = (target - d_->qvel[dof]) / h;
    if (p.motor_cycle_impulse > 0.5) d_->efc_frictionloss[i] = motor_budget_[r][j] / h;
    motor_rows_.push_back(i);
  }
}

void MujocoWorld::DriveJointMotors(int r) {
  // velocity motors, as ODE's: each sub-step the joint is driven to its target velocity with
  // at most the torque limit. Euler integrates the joint damping kv implicitly:
  // (M + h kv) dv = h (ctrl - kv qvel + other), so ctrl = kv qvel + (M / h + kv) dv gives the
  // velocity change dv for the joint's own inertia M (diagonal of the mass matrix), with dv
  // limited to what the torque limit allows in one sub-step (h tmax / M)
  const mjModel* m = mj();
  const PhysicsConfig& p = model_->scene().physics;
  const double kv = p.motor_kv, tmax = p.motor_max_torque, h = p.timestep;
  const RobotIndex& ix = model_->index(r);
  for (int j = 0; j < num_joints(r); ++j) {
    const int dof = ix.dof[j];
    const double qv = d_->qvel[dof];
    const double inertia = d_->qM[m->dof_Madr[dof]];
    const bool cycle_impulse = p.motor_cycle_impulse > 0.5;
    const double dv_max = (cycle_impulse ? motor_budget_[r][j] : h * tmax) / inertia;
    // at a stop the motor does not push further into it (ODE's stops are nearly rigid)
    double target = motor_vel_[r][j];
    const double q = d_->qpos[ix.qpos[j]];
    if ((q >= ix.hi[j] && target > 0) || (q <= ix.lo[j] && target < 0)) target = 0;
    const double dv = std::clamp(target - qv, -dv_max, dv_max);
    if (cycle_impulse)
      motor_budget_[r][j] = std::max(0.0, motor_budget_[r][j] - std::abs(dv) * inertia);
    d_->ctrl[ix.actuator[j]] = kv * qv + (inertia / h + kv) * dv;
  }
}

void MujocoWorld::ApplyBodyDrag(int r) {
  // drag on every robot body: -c v and -c omega at the body's centre of mass
  const mjModel* m = mj();
  const RobotIndex& ix = model_->index(r);
  for (int b = ix.first_body; b < ix.first_body + ix.num_bodies; ++b) {
    mjtNum vel[6];
    mj_objectVelocity(m, d_, mjOBJ_BODY, b, vel, 0);
    const mjtNum force[3] = {-robot::kBodyLinearDrag * vel[3], -robot::kBodyLinearDrag * vel[4],
                             -robot::kBodyLinearDrag * vel[5]};
    const mjtNum torque[3] = {-robot::kBodyAngularDrag * vel[0], -robot::kBodyAngularDrag * vel[1],
                              -robot::kBodyAngularDrag * vel[2]};
    AddWrench(m, d_, b, force, torque, d_->xipos + 3 * b, d_->qfrc_applied);
  }
}

void MujocoWorld::ApplyBallContactForces() {
  // the ball's ODE contacts of this cycle push back on the robot parts (ball_robot_ode)
  const mjModel* m = mj();
  for (const BallContact& c : ball_contacts_) {
    const mjtNum force[3] = {c.force.x(), c.force.y(), c.force.z()}, none[3] = {0, 0, 0};
    const mjtNum at[3] = {c.pos.x(), c.pos.y(), c.pos.z()};
    AddWrench(m, d_, c.body, force, none, at, d_->qfrc_applied);
  }
}

void MujocoWorld::ApplyBallDrag() {
  // the ball: drag, and rolling resistance while it touches the ground
  const PhysicsConfig& p = model_->scene().physics;
  const int b = model_->ball_body();
  const mjtNum* v = d_->qvel + model_->ball_dof();  // linear (world), angular (local)
  mjtNum f[6];
  const double roll = ball_on_ground_ ? p.ball_rolling_damping : 0.0;
  f[0] = -(kBallLinearDrag + roll) * v[0];
  f[1] = -(kBallLinearDrag + roll) * v[1];
  f[2] = -kBallLinearDrag * v[2];
  // angular drag: qvel is in the ball frame, the torque in the world frame
  const mjtNum* R = d_->xmat + 9 * b;
  for (int i = 0; i < 3; ++i) {
    f[3 + i] = -kBallAngularDrag * (R[3 * i] * v[3] + R[3 * i + 1] * v[4] + R[3 * i + 2] * v[5]);
  }
  AddWrench(mj(), d_, b, f, f + 3, d_->xipos + 3 * b, d_->qfrc_applied);
}

void MujocoWorld::SpendMotorImpulse() {
  // the motor constraint rows spent their force over the sub-step (motor_cycle_impulse)
  const double h = model_->scene().physics.timestep;
  for (int i : motor_rows_) {
    const DofMotor& k = dof_motor_[d_->efc_id[i]];
    double& budget = motor_budget_[k.robot][k.joint];
    budget = std::max(0.0, budget - std::abs(d_->efc_force[i]) * h);
  }
}

bool MujocoWorld::DetectFault() {
  const mjModel* m = mj();
  std::string what;
  for (int w :
       {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (d_->warning[w].number > warnings_[w]) {
      static const char* names[] = {"near-singular inertia",      "contact list full",
                                    "constraint list full",       "visual geoms full",
                                    "bad qpos (NaN or huge)",     "bad qvel (NaN or huge)",
                                    "bad qacc (physics blow-up)", "bad ctrl"};
      what = std::string("MuJoCo warning: ") + names[w];
      warnings_[w] = d_->warning[w].number;
      break;
    }
  }
  if (what.empty()) {
    for (int i = 0; i < m->nv; ++i) {
      if (!std::isfinite(d_->qvel[i]) || std::abs(d_->qvel[i]) > 1e4) {
        what = "velocity blow-up in dof " + std::to_string(i);
        break;
      }
    }
  }
  if (what.empty()) return false;
  fault_.active = true;
  fault_.what = what + " at t=" + std::to_string(time()) + " s";
  return true;
}

int MujocoWorld::BodyId(int robot, std::string_view name) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  const std::string full = RobotPrefix(robot) + std::string(name);
  return mj_name2id(mj(), mjOBJ_BODY, full.c_str());
}

void MujocoWorld::BodyPose(int body, Vec3* pos, Quat* rot) const {
  KSOBI_CHECK(body >= 0 && body < mj()->nbody);
  const mjtNum* x = d_->xpos + 3 * body;
  const mjtNum* q = d_->xquat + 4 * body;
  *pos = Vec3(x[0], x[1], x[2]);
  *rot = Quat(q[0], q[1], q[2], q[3]);
}

void MujocoWorld::CopyStateFrom(const MujocoWorld& from, std::span<const int> from_robot) {
  KSOBI_CHECK(static_cast<int>(from_robot.size()) == num_robots());
  const mjModel* m = mj();
  const WorldModel& fm = *from.model_;
  // the ball
  for (int i = 0; i < 7; ++i) d_->qpos[model_->ball_qpos() + i] = from.d_->qpos[fm.ball_qpos() + i];
  for (int i = 0; i < 6; ++i) d_->qvel[model_->ball_dof() + i] = from.d_->qvel[fm.ball_dof() + i];
  // the robots kept
  for (int r = 0; r < num_robots(); ++r) {
    const int f = from_robot[r];
    if (f < 0) continue;
    KSOBI_CHECK(f < from.num_robots() && from.num_joints(f) == num_joints(r));
    const RobotIndex& ix = model_->index(r);
    const RobotIndex& fx = fm.index(f);
    for (int i = 0; i < 7; ++i) d_->qpos[ix.root_qpos + i] = from.d_->qpos[fx.root_qpos + i];
    for (int i = 0; i < 6; ++i) d_->qvel[ix.root_dof + i] = from.d_->qvel[fx.root_dof + i];
    for (int j = 0; j < num_joints(r); ++j) {
      d_->qpos[ix.qpos[j]] = from.d_->qpos[fx.qpos[j]];
      d_->qvel[ix.dof[j]] = from.d_->qvel[fx.dof[j]];
    }
    commanded_[r] = from.commanded_[f];
    delayed_[r] = from.delayed_[f];
    motor_vel_[r] = from.motor_vel_[f];
    prev_torso_vel_[r] = from.prev_torso_vel_[f];
    prev_torso_pos_[r] = from.prev_torso_pos_[f];
    prev_torso_rot_[r] = from.prev_torso_rot_[f];
    have_prev_[r] = from.have_prev_[f];
    perceptions_[r] = from.perceptions_[f];
    if (f < static_cast<int>(from.calibration_.size())) calibration_[r] = from.calibration_[f];
    if (own_ && from.own_) {
      drift_[r] = from.drift_[f];
      drift_[r].have_start = false;  // its snapshot belongs to the other world's dof layout
    } else {
      ClearJointDrift(r);
    }
  }
  referee_ = from.referee_;
  rng_ = from.rng_;
  vision_rng_ = from.vision_rng_;
  cycle_ = from.cycle_;
  latency_ = from.latency_;
  fault_ = from.fault_;
  ball_on_ground_ = from.ball_on_ground_;
  mj_forward(m, d_);
  RefreshGameState();
  ApplyJointDrift();
}

void MujocoWorld::RestorePhysicsFrom(const MujocoWorld& snapshot) {
  KSOBI_CHECK(snapshot.num_robots() == num_robots());
  const Referee referee = referee_;
  const Rng rng = rng_, vision_rng = vision_rng_;
  const int64_t cycle = cycle_;
  std::vector<int> same(num_robots());
  for (int r = 0; r < num_robots(); ++r) same[r] = r;
  CopyStateFrom(snapshot, same);
  referee_ = referee;
  rng_ = rng;
  vision_rng_ = vision_rng;
  cycle_ = cycle;
  fault_ = Fault{};
  // MuJoCo counts on after its own reset: the next fault is a new warning
  for (int i = 0; i < mjNWARNING && i < 8; ++i) warnings_[i] = d_->warning[i].number;
  RefreshGameState();
}

void MujocoWorld::ClearJointDrift(int robot) {
  JointDrift& drift = drift_[robot];
  std::fill(drift.error.begin(), drift.error.end(), 0.0);
  drift.have_start = false;
  if (!own_) return;
  const mjModel* base = model_->mj();
  for (int g = 0; g < own_->ngeom; ++g) {
    if (model_->geom_robot(g) != robot) continue;
    for (int k = 0; k < 3; ++k) own_->geom_pos[3 * g + k] = base->geom_pos[3 * g + k];
  }
}

void MujocoWorld::UpdateJointDrift() {
  if (!own_) return;
  const mjModel* m = own_;
  const double h = kCycle;
  const double keep = 1.0 - model_->scene().physics.joint_erp;
  // the configuration at the cycle's end (the sub-steps' kinematics lag it by one sub-step)
  mj_kinematics(m, d_);
  mj_comPos(m, d_);
  constexpr double kMaxDrift = 0.05;  // m; ODE's drift is millimetres, this only guards a blow-up
  std::vector<double> cvel, delta;
  for (int r = 0; r < num_robots(); ++r) {
    const RobotIndex& ix = model_->index(r);
    JointDrift& drift = drift_[r];
    const int nb = ix.num_bodies;
    if (drift.have_start) {
      // each body's velocity as ODE's step has it: this cycle's end velocities through the
      // start configuration's motion dofs (ODE's joint Jacobians of the step's start)
      cvel.assign(6 * nb, 0.0);
      for (int k = 0; k < nb; ++k) {
        const int b = ix.first_body + k;
        const int parent = m->body_parentid[b] - ix.first_body;
        if (parent >= 0) {
          for (int i = 0; i < 6; ++i) cvel[6 * k + i] = cvel[6 * parent + i];
        }
        for (int dof = m->body_dofadr[b]; dof < m->body_dofadr[b] + m->body_dofnum[b]; ++dof) {
          const double* cd = drift.start_cdof.data() + 6 * (dof - ix.first_dof);
          for (int i = 0; i < 6; ++i) cvel[6 * k + i] += cd[i] * d_->qvel[dof];
        }
      }
      // the straight step's miss of where the rigid bodies went
      delta.assign(3 * nb, 0.0);
      for (int k = 0; k < nb; ++k) {
        const Vec3 start(drift.start_pos.data() + 3 * k);
        const Vec3 w(cvel.data() + 6 * k), v_com(cvel.data() + 6 * k + 3);
        const Vec3 v = v_com + w.cross(start - drift.start_com);
        const int b = ix.first_body + k;
        for (int i = 0; i < 3; ++i) delta[3 * k + i] = h * v[i] - (d_->xipos[3 * b + i] - start[i]);
      }
      for (int k = 1; k < nb; ++k) {
        for (int i = 0; i < 3; ++i) {
          double& e = drift.error[3 * k + i];
          e = std::clamp(keep * e + delta[3 * k + i] - delta[i], -kMaxDrift, kMaxDrift);
          if (!std::isfinite(e)) e = 0;
        }
      }
    }
    SnapshotJointDrift(r);
  }
  ApplyJointDrift();
}

void MujocoWorld::SnapshotJointDrift(int robot) {
  const RobotIndex& ix = model_->index(robot);
  JointDrift& drift = drift_[robot];
  const int nb = ix.num_bodies;
  drift.start_pos.assign(d_->xipos + 3 * ix.first_body, d_->xipos + 3 * (ix.first_body + nb));
  drift.start_cdof.assign(d_->cdof + 6 * ix.first_dof, d_->cdof + 6 * (ix.first_dof + ix.num_dofs));
  drift.start_com = Vec3(d_->subtree_com + 3 * own_->body_rootid[ix.first_body]);
  drift.have_start = true;
}

void MujocoWorld::ApplyJointDrift() {
  if (!own_) return;
  // the collision shapes follow: each robot geom displaced by its body's drift (body frame)
  const mjModel* base = model_->mj();
  for (int g = 0; g < own_->ngeom; ++g) {
    const int r = model_->geom_robot(g);
    if (r < 0) continue;
    const int b = own_->geom_bodyid[g];
    const int k = b - model_->index(r).first_body;
    const double* e = drift_[r].error.data() + 3 * k;
    const double* R = d_->xmat + 9 * b;  // body to world, row-major
    for (int i = 0; i < 3; ++i) {
      own_->geom_pos[3 * g + i] =
          base->geom_pos[3 * g + i] + R[i] * e[0] + R[3 + i] * e[1] + R[6 + i] * e[2];
    }
  }
}

void MujocoWorld::UpdatePerceptions(bool stepped) {
  const mjModel* m = mj();
  const int n = num_robots();
  const int bq = model_->ball_qpos(), bd = model_->ball_dof();
  const Vec3 ball_pos(d_->qpos[bq], d_->qpos[bq + 1], d_->qpos[bq + 2]);
  const Vec3 ball_vel(d_->qvel[bd], d_->qvel[bd + 1], d_->qvel[bd + 2]);
  for (int r = 0; r < n; ++r) {
    const RobotIndex& ix = model_->index(r);
    Perception& p = perceptions_[r];
    p.time = time();
    p.num_joints = num_joints(r);
    for (int j = 0; j < p.num_joints; ++j) p.joint_deg[j] = RadToDeg(d_->qpos[ix.qpos[j]]);
    const mjtNum* q = d_->qpos + ix.root_qpos;
    const mjtNum* v = d_->qvel + ix.root_dof;
    p.torso_pos = Vec3(q[0], q[1], q[2]);
    p.torso_rot = Quat(q[3], q[4], q[5], q[6]).normalized();
    // free-joint angular velocity is already in the body frame
    Vec3 omega(v[3], v[4], v[5]);
    Vec3 lin(v[0], v[1], v[2]);
    if (stepped && have_prev_[r] && model_->scene().physics.imu_cycle_mean > 0.5) {
      // the cycle's turn (in the torso frame) and travel over its 0.02 s, as ODE's one step
      const Eigen::AngleAxisd turn(prev_torso_rot_[r].conjugate() * p.torso_rot);
      omega = turn.axis() * (turn.angle() / kCycle);
      lin = (p.torso_pos - prev_torso_pos_[r]) / kCycle;
    }
    p.gyro = Vec3(RadToDeg(omega.x()), RadToDeg(omega.y()), RadToDeg(omega.z()));
    const Vec3 acc_world = (lin - prev_torso_vel_[r]) / kCycle + Vec3(0, 0, kGravity);
    p.acc = p.torso_rot.conjugate() * acc_world;
    prev_torso_vel_[r] = lin;
    prev_torso_pos_[r] = p.torso_pos;
    prev_torso_rot_[r] = p.torso_rot;
    have_prev_[r] = 1;
    p.ball_pos = ball_pos;
    p.ball_vel = ball_vel;
    p.touching_ball = touching_[r] != 0;
    for (auto& f : p.frp) f = ForceResistance{};
    frp_weight_[r].fill(0.0);
  }
  // foot force-resistance: a contact (world point and force on the body) on a foot sensor's
  // body adds to it, the point a mean weighted by `weight` (default: the force along the
  // foot's normal)
  auto foot_sensor = [&](int r, int body) {
    int sensor = -1;
    for (int k = 0; k < 4; ++k) {
      if (model_->index(r).foot_body[k] == body) sensor = k;
    }
    return sensor;
  };
  auto add_to_foot = [&](int r, int sensor, int body, const Vec3& pos, const Vec3& force,
                         std::optional<double> weight) {
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d_->xmat + 9 * body);
    const Vec3 xb(d_->xpos[3 * body], d_->xpos[3 * body + 1], d_->xpos[3 * body + 2]);
    const Vec3 fl = R.transpose() * force;
    const double w = weight ? *weight : std::abs(fl.z());
    ForceResistance& out = perceptions_[r].frp[sensor];
    out.point += w * (R.transpose() * (pos - xb));
    out.force += fl;
    out.contact = true;
    frp_weight_[r][sensor] += w;
  };
  // the last sub-step's contacts (positions of that sub-step), weighted by their normal force
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    for (int side = 0; side < 2; ++side) {
      const int g = side == 0 ? con.geom1 : con.geom2;
      const int r = model_->geom_robot(g);
      if (r < 0) continue;
      const int body = m->geom_bodyid[g];
      const int sensor = foot_sensor(r, body);
      if (sensor < 0) continue;
      mjtNum cf[6];
      mj_contactForce(m, d_, c, cf);
      // force on geom2 is +F along the frame, on geom1 -F
      const mjtNum* fr = con.frame;
      Vec3 fw = cf[0] * Vec3(fr[0], fr[1], fr[2]) + cf[1] * Vec3(fr[3], fr[4], fr[5]) +
                cf[2] * Vec3(fr[6], fr[7], fr[8]);
      if (side == 0) fw = -fw;
      add_to_foot(r, sensor, body, Vec3(con.pos[0], con.pos[1], con.pos[2]), fw, std::abs(cf[0]));
    }
  }
  // the ball's ODE contacts (ball_robot_ode), which the server's FRP counts too
  for (const BallContact& c : ball_contacts_) {
    const int sensor = foot_sensor(c.robot, c.body);
    if (sensor >= 0) add_to_foot(c.robot, sensor, c.body, c.pos, c.force, {});
  }
  for (int r = 0; r < n; ++r) {
    for (int k = 0; k < 4; ++k) {
      if (frp_weight_[r][k] > 0) perceptions_[r].frp[k].point /= frp_weight_[r][k];
    }
  }
  RefreshGameState();
}

void MujocoWorld::OdeBallContacts() {
  const mjModel* m = mj();
  const int bq = model_->ball_qpos(), bd = model_->ball_dof(), bb = model_->ball_body();
  const Vec3 center(d_->qpos + bq);
  // only robots within reach of the ball are tested (a NAO is under 0.6 m from its torso)
  bool near = false;
  for (int r = 0; r < num_robots(); ++r) {
    const Vec3 torso(d_->qpos + model_->index(r).root_qpos);
    near = near || (torso - center).norm() < 0.8;
  }
  if (!near) return;
  // the cycle's start: positions and velocities of now
  mj_kinematics(m, d_);
  mj_comPos(m, d_);
  mj_comVel(m, d_);
  static const OdeSurface kNaoBall;  // simspark-domain.md 3: NAO <-> ball
  const double mass = m->body_mass[bb];
  const double inertia = m->body_inertia[3 * bb];
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> ball_rot(d_->xmat + 9 * bb);
  for (int g = 0; g < m->ngeom; ++g) {
    const int r = model_->geom_robot(g);
    if (r < 0 || m->geom_contype[g] == 0) continue;
    const Vec3 pos(d_->geom_xpos + 3 * g);
    if ((pos - center).norm() > m->geom_rbound[g] + kBallRadius) continue;
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d_->geom_xmat + 9 * g);
    const mjtNum* size = m->geom_size + 3 * g;
    SphereHit hit;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        hit = CollideSphereBox(center, kBallRadius, pos, rot, Vec3(size[0], size[1], size[2]));
        break;
      case mjGEOM_SPHERE:
        hit = CollideSphereSphere(center, kBallRadius, pos, size[0]);
        break;
      case mjGEOM_CAPSULE:
        hit = CollideSphereCapsule(center, kBallRadius, pos, rot, size[0], size[1]);
        break;
      default:
        continue;
    }
    if (!hit.hit) continue;
    touching_[r] = 1;
    // the velocities at the contact point: the ball's (its angular velocity is local) and the
    // robot part's
    const Vec3 arm = hit.pos - center;
    const Vec3 w_ball = ball_rot * Vec3(d_->qvel + bd + 3);
    const Vec3 v_ball = Vec3(d_->qvel + bd) + w_ball.cross(arm);
    const int body = m->geom_bodyid[g];
    mjtNum vel[6];
    mj_objectVelocity(m, d_, mjOBJ_XBODY, body, vel, 0);
    const Vec3 v_part = Vec3(vel + 3) + Vec3(vel).cross(hit.pos - Vec3(d_->xpos + 3 * body));
    const Vec3 impulse = OdeContactImpulse(kNaoBall, kCycle, hit.normal, hit.depth, v_ball - v_part,
                                           SphereInverseMassAt(arm, mass, inertia));
    // the ball changes its velocity at once (later contacts of this cycle see it)
    const Vec3 dw = ball_rot.transpose() * (arm.cross(impulse) / inertia);
    for (int i = 0; i < 3; ++i) {
      d_->qvel[bd + i] += impulse[i] / mass;
      d_->qvel[bd + 3 + i] += dw[i];
    }
    ball_contacts_.push_back({r, body, hit.pos, -impulse / kCycle});
  }
}

}  // namespace ksobi::sim
