#include "ksobi/behavior/approach/approach.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/geometry.h"
#include "ksobi/common/json.h"
#include "ksobi/common/record.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/episode.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::behavior {

using kinematics::Pose;
using kinematics::Side;

namespace {

Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }

int LegJoint(Side s, int i) { return (s == Side::kLeft ? robot::kLle1 : robot::kRle1) + i; }

Pose SolePose(const kinematics::KinematicModel& km, const robot::JointArray<double>& q, Side s) {
  kinematics::BodyPoses poses;
  kinematics::ForwardKinematics(km, q, &poses);
  return kinematics::FootPose(km, poses, s);
}

Pose TorsoWorld(const sim::Perception& p) {
  Pose t;
  t.position = p.torso_pos;
  t.rotation = p.torso_rot.toRotationMatrix();
  return t;
}

}  // namespace

std::string BoundingBox::Validate() const {
  for (double v : {left_m, right_m, front_m, back_m})
    if (!(v >= 0 && v <= 0.5)) return "box: left_m, right_m, front_m and back_m must be 0..0.5 m";
  if (!(ccw_deg >= 0 && ccw_deg <= 90) || !(cw_deg >= 0 && cw_deg <= 90))
    return "box: ccw_deg and cw_deg must be 0..90 deg";
  return "";
}

bool InBox(const StartOffset& o, const BoundingBox& b) {
  return o.right_m <= b.right_m && -o.right_m <= b.left_m && o.forward_m <= b.front_m &&
         -o.forward_m <= b.back_m && o.ccw_deg <= b.ccw_deg && -o.ccw_deg <= b.cw_deg;
}

std::string ApproachParams::Validate() const {
  if (std::string e = box.Validate(); !e.empty()) return e;
  if (std::string e = plant.Validate(); !e.empty()) return e;
  if (std::string e = stabilize.Validate(); !e.empty()) return e;
  for (double v : {start_right_m, start_forward_m, plant_right_m, plant_forward_m, torso_right_m,
                   torso_forward_m, com_forward_m, com_left_m})
    if (!(std::abs(v) <= 0.1))
      return "start_*_m, plant_*_m, torso_*_m and com_*_m must be finite and within 0.1 m";
  if (!(std::abs(plant_ccw_deg) <= 30)) return "plant_ccw_deg must be within 30 deg";
  if (!(plant_follow >= 0 && plant_follow <= 1)) return "plant_follow must be 0..1";
  if (!(to_kick_pose_s > 0 && to_kick_pose_s <= 3))
    return "to_kick_pose_s must be above 0 and at most 3 s";
  for (double v : {key_ankle_pitch_deg, key_ankle_roll_deg, key_hip_roll_deg})
    if (!(std::abs(v) <= 20)) return "key_*_deg must be within 20 deg";
  if (!(stabilize_s >= 0 && stabilize_s <= 3)) return "stabilize_s must be 0..3 s";
  if (!(release_s >= 0.02 && release_s <= 2)) return "release_s must be 0.02..2 s";
  if (walk_set.empty()) return "walk_set must name a walk set";
  if (!(go_to.reach_m > 0) || !(go_to.turn_gain > 0) || !(go_to.decel_mps2 > 0))
    return "go_to.reach_m, turn_gain and decel_mps2 must be above 0";
  if (!(nav_ball_angle_deg >= 0 && nav_ball_angle_deg <= 180))
    return "nav_ball_angle_deg must be 0..180";
  if (!(nav_ball_dist_m >= 0.1 && nav_ball_dist_m <= 2)) return "nav_ball_dist_m must be 0.1..2 m";
  if (!(foot_hysteresis_s >= 0)) return "foot_hysteresis_s must be >= 0";
  if (!(turn_slow_deg >= 0 && turn_slow_deg <= 180)) return "turn_slow_deg must be 0..180";
  if (!(near_ball_mps >= 0)) return "near_ball_mps must be >= 0";
  if (!(time_limit_s > 0)) return "time_limit_s must be above 0";
  return "";
}

ApproachParams ForKickingLeg(const ApproachParams& p, Side leg) {
  if (leg == Side::kLeft) return p;
  ApproachParams m = p;
  std::swap(m.box.left_m, m.box.right_m);
  std::swap(m.box.ccw_deg, m.box.cw_deg);
  for (double* v : {&m.start_right_m, &m.plant_right_m, &m.plant_ccw_deg, &m.torso_right_m,
                    &m.com_left_m, &m.key_ankle_roll_deg, &m.key_hip_roll_deg})
    *v = -*v;
  return m;
}

namespace {
// the mode is a name in the file
struct ParamsFile {
  ApproachParams p;
  std::string mode = "momentum";
  template <class V, class S>
  static void Fields(V& v, S& s) {
    ApproachParams::Fields(v, s.p);
    v("mode", s.mode);
  }
};
}  // namespace

ApproachParams LoadApproachParams(const std::string& path) {
  const nlohmann::json j = ParseJson(ReadFile(path), path);
  if (!j.is_object()) throw InputError(path, 0, "expected a JSON object of approach parameters");
  nlohmann::json body = j;
  body.erase("about");  // free-form provenance
  for (const std::string& k : UnknownRecordKeys<ParamsFile>(body))
    throw InputError(path, 0, "field '" + k + "': not an approach parameter (docs/approach.md)");
  ParamsFile f;
  FromRecord(body, path, &f);
  try {
    f.p.mode = StabilizeModeFromName(f.mode);
  } catch (const InputError&) {
    throw InputError(path, 0,
                     "field 'mode': '" + f.mode + "' is not keyframe, dynamic or momentum");
  }
  if (const std::string e = f.p.Validate(); !e.empty()) throw InputError(path, 0, e);
  return f.p;
}

nlohmann::json ApproachParamsToJson(const ApproachParams& p) {
  ParamsFile f{p, std::string(StabilizeModeName(p.mode))};
  return ToRecord(f);
}

std::string ApproachTraceCsvHeader() {
  return "trial,t_s,phase,keyframe,torso_x,torso_y,torso_z,heading_deg,tilt_deg,ball_x,ball_y,"
         "ball_z,plant_x,plant_y,plant_z,kick_x,kick_y,kick_z,com_fwd,com_left,goal_fwd,"
         "goal_left\n";
}

std::string ApproachTraceCsvRow(int trial, const ApproachTraceRow& r) {
  char b[512];
  std::snprintf(b, sizeof b,
                "%d,%.2f,%s,%d,%.4f,%.4f,%.4f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
                "%.4f,%.4f,%.4f,%.4f,%.4f\n",
                trial, r.t, r.phase.c_str(), r.keyframe, r.torso.x(), r.torso.y(), r.torso.z(),
                r.heading_deg, r.tilt_deg, r.ball.x(), r.ball.y(), r.ball.z(), r.plant_sole.x(),
                r.plant_sole.y(), r.plant_sole.z(), r.kick_sole.x(), r.kick_sole.y(),
                r.kick_sole.z(), r.com.x(), r.com.y(), r.com_goal.x(), r.com_goal.y());
  return b;
}

KickGeometry MakeKickGeometry(const skill::Skill& kick, const robot::NaoDescription& nao,
                              const robot::JointArray<double>& standing) {
  const kinematics::KinematicModel km(nao);
  KickGeometry g;
  g.kick_pose = skill::FirstPose(kick, nao);
  const std::vector<robot::JointArray<double>> frames =
      skill::AccumulatedTargets(kick, g.kick_pose);
  // the kicking leg: the metadata, else the foot that rises most over the keyframes
  const auto leg = kick.metadata.find(skill::kMetaKickingLeg);
  if (leg != kick.metadata.end() && (leg->second == "left" || leg->second == "right")) {
    g.kick_leg = leg->second == "left" ? Side::kLeft : Side::kRight;
  } else {
    double rise[2] = {0, 0};
    for (Side s : {Side::kLeft, Side::kRight}) {
      const Side o = Other(s);
      const double z0 =
          (SolePose(km, g.kick_pose, o).Inverse() * SolePose(km, g.kick_pose, s)).position.z();
      for (const auto& q : frames)
        rise[static_cast<int>(s)] =
            std::max(rise[static_cast<int>(s)],
                     (SolePose(km, q, o).Inverse() * SolePose(km, q, s)).position.z() - z0);
    }
    if (std::max(rise[0], rise[1]) < 0.01)
      throw InputError(kick.name + ": neither foot lifts and no kicking_leg metadata");
    g.kick_leg = rise[0] >= rise[1] ? Side::kLeft : Side::kRight;
  }
  g.plant = Other(g.kick_leg);
  double dx = 0, dy = 0, yaw = 0;
  if (!skill::StartPoseOf(kick, &dx, &dy, &yaw))
    throw InputError(kick.name + ": no start_pose metadata (where the kick stands from the ball)");
  const Pose p0 = SolePose(km, g.kick_pose, g.plant), k0 = SolePose(km, g.kick_pose, g.kick_leg);
  g.torso_in_plant = p0.Inverse();
  g.kick_foot_in_plant = Flat(p0.Inverse() * k0);
  g.com_in_plant = ComInSole(km, g.kick_pose, g.plant).head<2>();
  // the torso upright at the start pose (dx along the kick direction, dy to its left)
  Pose torso = YawPose(-dy, dx, DegToRad(yaw));
  torso.position.z() = -p0.position.z();
  g.plant_in_kick = Flat(torso * p0);
  const Pose stand_sole = SolePose(km, standing, g.kick_leg);
  g.stand_torso_in_kick = Flat(g.plant_in_kick * g.kick_foot_in_plant * stand_sole.Inverse());
  g.stand_place_in_kick = g.stand_torso_in_kick;
  // the end of the double support: the kicking sole 1 cm above its first height
  const double z0 = (p0.Inverse() * k0).position.z();
  g.lift_keyframe = static_cast<int>(frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    const Pose rel =
        SolePose(km, frames[k], g.plant).Inverse() * SolePose(km, frames[k], g.kick_leg);
    if (rel.position.z() - z0 > 0.01) {
      g.lift_keyframe = static_cast<int>(k);
      break;
    }
  }
  g.kick_keyframe = task::KickKeyframeOf(kick);
  if (g.kick_keyframe < 0) g.kick_keyframe = static_cast<int>(frames.size());
  return g;
}

void CalibrateKickGeometry(sim::Simulator& world, const skill::Skill& kick, const WalkParams& walk,
                           KickGeometry* g) {
  const robot::NaoDescription& nao = world.description(0);
  const kinematics::KinematicModel km(nao);
  auto faulted = [&](const char* what) {
    if (world.fault().active)
      throw InputError(std::string("measuring the approach's geometry (") + what +
                       "): the world faulted (" + world.fault().what + ")");
  };
  // the kick's feet after the kick task's set-up
  world.Reset();
  const Vec3 ball(0, 0, sim::kBallRadius);
  skill::SkillEpisode ep(world, 0, nao, &kick);
  const task::StartPose sp = task::SkillStartPose(kick);
  ep.Place(ball.x() + sp.dx, ball.y() + sp.dy, sp.yaw);
  world.PlaceBall(ball);
  world.SetPlayMode(sim::PlayMode::kPlayOn);
  ep.Settle(skill::kDefaultSettle);
  faulted("the kick's plant pose");
  {
    const sim::Perception& p = world.perception(0);
    const Pose torso = TorsoWorld(p);
    const Pose plant = Flat(torso * SolePose(km, p.joint_deg, g->plant));
    const Pose foot = Flat(torso * SolePose(km, p.joint_deg, g->kick_leg));
    g->plant_in_kick = KickFrame(ball, 0).Inverse() * plant;
    g->kick_foot_in_plant = plant.Inverse() * foot;
  }
  // a standing robot: its kicking sole from its settled torso and from its placement
  world.Reset();
  world.PlaceBall(Vec3(5, 5, sim::kBallRadius));
  WalkStart ws;
  ws.x = 0;
  ws.y = 0;
  ws.heading_deg = 0;
  ws.beam_noise = false;
  const WalkDriver driver(world, 0, walk, ws);
  faulted("standing");
  const sim::Perception& p = world.perception(0);
  const Pose torso = TorsoWorld(p);
  const Pose sole = Flat(torso * SolePose(km, p.joint_deg, g->kick_leg));
  const Pose sole_from_torso = Flat(torso).Inverse() * sole;
  const Pose sole_from_place = YawPose(0, 0, -kPi / 2).Inverse() * sole;
  const Pose sole_target = g->plant_in_kick * g->kick_foot_in_plant;
  g->stand_torso_in_kick = sole_target * sole_from_torso.Inverse();
  g->stand_place_in_kick = sole_target * sole_from_place.Inverse();
  world.Reset();
}

Pose KickFrame(const Vec3& ball, double dir_rad) {
  return YawPose(ball.x(), ball.y(), dir_rad - kPi / 2);
}

Pose2 FieldPose(const Pose& t) {
  const Vec3 fwd = t.rotation * Vec3::UnitY();
  return {t.position.x(), t.position.y(), std::atan2(fwd.y(), fwd.x())};
}

Pose IdealStart(const KickGeometry& g, const ApproachParams& ap, bool placement) {
  return YawPose(ap.start_right_m, ap.start_forward_m, 0) *
         (placement ? g.stand_place_in_kick : g.stand_torso_in_kick);
}

StartOffset OffsetFromIdeal(const Pose2& robot, const Pose& kick_world, const KickGeometry& g,
                            const ApproachParams& ap) {
  const Pose2 ideal = FieldPose(kick_world * IdealStart(g, ap, false));
  const Vec3 d(robot.x - ideal.x, robot.y - ideal.y, 0);
  const Vec3 x = kick_world.rotation.col(0), y = kick_world.rotation.col(1);
  return {d.dot(x), d.dot(y), RadToDeg(WrapRad(robot.heading - ideal.heading))};
}

ApproachKicks MakeApproachKicks(const skill::Skill& kick, const robot::NaoDescription& nao,
                                const WalkParams& walk, bool both_feet, skill::Skill* mirror,
                                sim::Simulator* world) {
  const WalkEngine engine(nao, walk);
  ApproachKicks k;
  k.kicks.push_back({&kick, MakeKickGeometry(kick, nao, engine.standing_pose())});
  if (both_feet) {
    *mirror = skill::Mirror(kick, kick.name + "_mirrored");  // the other leg, the start reflected
    k.kicks.push_back({mirror, MakeKickGeometry(*mirror, nao, engine.standing_pose())});
  }
  if (world)
    for (ApproachKick& a : k.kicks) CalibrateKickGeometry(*world, *a.skill, walk, &a.geometry);
  return k;
}

namespace {

// within a metre of the ball, the steps at most near_ball_mps
WalkRequest NearBall(WalkRequest req, double ball_dist_m, const ApproachParams& ap) {
  const double v = std::hypot(req.forward_mps, req.sideways_mps);
  if (ap.near_ball_mps > 0 && ball_dist_m < 1 && v > ap.near_ball_mps) {
    req.forward_mps *= ap.near_ball_mps / v;
    req.sideways_mps *= ap.near_ball_mps / v;
  }
  return req;
}

// The walk toward the stand point: around the ball when not behind it, then to the ideal start
WalkRequest ApproachRequest(const Pose2& pose, const Pose& kick_world, const KickGeometry& g,
                            const ApproachParams& ap, const WalkParams& walk) {
  const Pose2 ideal = FieldPose(kick_world * IdealStart(g, ap, false));
  const Vec3 rk = kick_world.Inverse() * Vec3(pose.x, pose.y, 0);  // the robot in K
  const double behind = std::atan2(rk.x(), -rk.y());               // 0: straight behind the ball
  const double r = std::hypot(rk.x(), rk.y());
  GoToConfig go = ap.go_to;
  if (std::abs(behind) > DegToRad(ap.nav_ball_angle_deg) && r < 3) {
    // a point on the circle around the ball, up to 45 degrees further round toward behind
    const double a = behind - std::copysign(std::min(std::abs(behind), DegToRad(45)), behind);
    const double rad = std::max(ap.nav_ball_dist_m, std::min(r, ap.nav_ball_dist_m * 1.5));
    const Vec3 wk(rad * std::sin(a), -rad * std::cos(a), 0);
    const Vec3 w = kick_world * wk;
    const Pose2 way{w.x(), w.y(), ideal.heading};
    go.decel_mps2 = 1e3;  // no slowing down at a waypoint
    return NearBall(GoToRequest(pose, way, true, walk, go), r, ap);
  }
  go.reach_m = 1e-3;  // the box decides when it is there
  go.reach_deg = 0.1;
  WalkRequest req = GoToRequest(pose, ideal, true, walk, go);
  // near the stand point it turns to the kick's heading: the more it has to turn, the slower
  // it steps (turning hard while stepping fast sideways or back is what fells a walk)
  const double d = std::hypot(ideal.x - pose.x, ideal.y - pose.y);
  const double off = RadToDeg(std::abs(WrapRad(ideal.heading - pose.heading)));
  if (ap.turn_slow_deg > 0 && d <= go.face_dist_m && off > ap.turn_slow_deg) {
    const double k = ap.turn_slow_deg / off;
    req.forward_mps *= k;
    req.sideways_mps *= k;
  }
  return NearBall(req, r, ap);
}

// the cost of kicking with a kick from here: the way to its stand point, the turn, the ball in
// the way
double KickCost(const Pose2& pose, const Pose& kick_world, const KickGeometry& g,
                const ApproachParams& ap, const Vec3& ball) {
  const Pose2 ideal = FieldPose(kick_world * IdealStart(g, ap, false));
  const Vec2 a(pose.x, pose.y), b(ideal.x, ideal.y), c(ball.x(), ball.y());
  double cost = (b - a).norm() + 0.3 * std::abs(WrapRad(ideal.heading - pose.heading));
  const Vec2 ab = b - a;
  const double t =
      ab.squaredNorm() > 1e-9 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0;
  if ((a + t * ab - c).norm() < 0.15) cost += 0.5;
  return cost;
}

}  // namespace

ApproachBehavior::ApproachBehavior(sim::Simulator& world, int robot, WalkDriver& driver,
                                   const ApproachKicks& kicks, const ApproachParams& params,
                                   const WalkParams& walk, const Vec3& ball, const Vec2& target,
                                   bool walk_first)
    : world_(world),
      robot_(robot),
      driver_(driver),
      kicks_(kicks),
      walk_(walk),
      ball_(ball),
      km_(world.description(robot)),
      ik_(world.description(robot)),
      phase_(walk_first ? Phase::kWalk : Phase::kPlant) {
  if (kicks.kicks.empty()) throw std::logic_error("ApproachBehavior: no kick");
  // each kick's parameters, reflected for a right-footed one
  for (const ApproachKick& k : kicks.kicks)
    sided_.push_back(ForKickingLeg(params, k.geometry.kick_leg));
  const Vec2 to_target = target - ball.head<2>();
  kick_world_ = KickFrame(ball, std::atan2(to_target.y(), to_target.x()));
  if (!walk_first) BeginPlant();
}

ApproachBehavior::~ApproachBehavior() = default;

bool ApproachBehavior::kick_done() const { return kexec_ && kexec_->done(); }

void ApproachBehavior::Send(skill::Executor& e) {
  e.Cycle(world_.perception(robot_).joint_deg, &command_);
  for (int j = 0, n = world_.num_joints(robot_); j < n; ++j)
    world_.SetJointVelocity(robot_, j, command_[j]);
}

// the robot tipping over its plant foot: the CoM from the plant sole's place under the
// torso's orientation, minus the same from the perceived angles with the sole flat
Vec2 ApproachBehavior::Tipping() const {
  const KickGeometry& g = kicks_.kicks[chosen_].geometry;
  const sim::Perception& p = world_.perception(robot_);
  const Pose torso = TorsoWorld(p);
  const Pose sole = Flat(torso * SolePose(km_, p.joint_deg, g.plant));
  const Vec3 l = sole.Inverse() * (torso * kinematics::CenterOfMass(km_, p.joint_deg));
  return Vec2(l.y(), -l.x()) - ComInSole(km_, p.joint_deg, g.plant).head<2>();
}

// the kick's pose q with the kicking leg reaching its foot moved by delta in the plant frame:
// q itself when the foot stands where the kick has it
robot::JointArray<double> ApproachBehavior::Adapted(const robot::JointArray<double>& qk,
                                                    double weight) const {
  const KickGeometry& g = kicks_.kicks[chosen_].geometry;
  robot::JointArray<double> out = qk;
  const Pose pk = SolePose(km_, qk, g.plant), kk = SolePose(km_, qk, g.kick_leg);
  const kinematics::LegIkResult r = ik_.Solve(g.kick_leg, pk * delta_ * pk.Inverse() * kk);
  for (int i = 0; i < 6; ++i) {
    const int j = LegJoint(g.kick_leg, i);
    out[j] = qk[j] + weight * (r.angles_deg[i] - qk[j]);
  }
  return out;
}

void ApproachBehavior::BeginPlant() {
  phase_ = Phase::kPlant;
  const KickGeometry& g = kicks_.kicks[chosen_].geometry;
  const ApproachParams& ap = sided_[chosen_];
  planted_from_ = OffsetFromIdeal(FieldPoseOf(world_.perception(robot_)), kick_world_, g, ap);
  // targets in the standing sole's ground frame G, planned from the held targets (the
  // robot's commanded pose: no jump at the start)
  const sim::Perception& p0 = world_.perception(robot_);
  const robot::JointArray<double> q = driver_.targets();
  const Pose stand_sole = SolePose(km_, q, g.kick_leg);
  const Pose g_world = Flat(TorsoWorld(p0) * stand_sole);
  // the plant foot's place: ideal from the ball, moved with the kicking foot by plant_follow
  // of how far that stands from its own ideal place
  Pose plant_world = kick_world_ * g.plant_in_kick *
                     YawPose(ap.plant_right_m, ap.plant_forward_m, DegToRad(ap.plant_ccw_deg));
  {
    const Pose nominal_foot = plant_world * g.kick_foot_in_plant;
    const Vec3 d = g_world.position - nominal_foot.position;
    const double dyaw = WrapRad(YawOf(g_world.rotation) - YawOf(nominal_foot.rotation));
    plant_world = YawPose(plant_world.position.x() + ap.plant_follow * d.x(),
                          plant_world.position.y() + ap.plant_follow * d.y(),
                          YawOf(plant_world.rotation) + ap.plant_follow * dyaw);
  }
  const Pose plant_g = Flat(g_world.Inverse() * plant_world);
  // the kicking foot's displacement from where the kick has it, in the plant frame
  delta_ = Flat(plant_g.Inverse() * g.kick_foot_in_plant.Inverse());
  Pose torso_end = plant_g * g.torso_in_plant;
  torso_end.position += plant_g.rotation * Vec3(ap.torso_right_m, ap.torso_forward_m, 0);
  const robot::NaoDescription& nao = world_.description(robot_);
  step_ = std::make_unique<PlantStep>(nao, g.plant, ap.plant);
  const PlantCheck check = step_->Begin(q, plant_g, torso_end, g.kick_pose);
  max_plant_ik_error_m_ = check.worst_position_error_m;
  if (!check.ok) {
    failure_ = "plant_unreachable";
    detail_ = check.why;
    failed_in_ = Phase::kPlant;
    phase_ = Phase::kFailed;
    return;
  }
  exec_ = skill::MakeExecutor(skill::ExecutorKind::kSlot, nao);
  exec_->SetTargets(driver_.targets());
  targets_ = driver_.targets();
}

void ApproachBehavior::BeginStabilize() {
  phase_ = Phase::kStabilize;
  const KickGeometry& g = kicks_.kicks[chosen_].geometry;
  const ApproachParams& ap = sided_[chosen_];
  planted_ = targets_;
  base_ = planted_;
  entry_ = Adapted(g.kick_pose, ap.retarget ? 1.0 : 0.0);
  stab_ = std::make_unique<Stabilizer>(world_.description(robot_), g.plant, ap.mode, ap.stabilize);
  com_goal_ = g.com_in_plant + Vec2(ap.com_forward_m, ap.com_left_m);
  goal_now_ = com_goal_;
  offsets_.fill(0);
  stab_i_ = 0;
  stab_n_ = sim::CyclesIn(ap.stabilize_s);
}

void ApproachBehavior::BeginKick() {
  phase_ = Phase::kKick;
  kexec_ = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, world_.description(robot_));
  kexec_->SetTargets(base_);
  kexec_->Start(*kicks_.kicks[chosen_].skill, world_.perception(robot_).joint_deg);
  kcycles_ = 0;
  lift_cycle_ = -1;
}

ApproachBehavior::Phase ApproachBehavior::Command() {
  for (;;) {
    switch (phase_) {
      case Phase::kFailed:
        return phase_;
      case Phase::kWalk: {
        const Pose2 pose = FieldPoseOf(world_.perception(robot_));
        // the kicking foot by cost, kept for foot_hysteresis_s
        held_ += sim::kCycle;
        if (kicks_.kicks.size() > 1 && held_ >= sided_[chosen_].foot_hysteresis_s) {
          int best = chosen_;
          double best_cost =
              KickCost(pose, kick_world_, kicks_.kicks[chosen_].geometry, sided_[chosen_], ball_);
          for (int k = 0; k < static_cast<int>(kicks_.kicks.size()); ++k) {
            const double c =
                KickCost(pose, kick_world_, kicks_.kicks[k].geometry, sided_[k], ball_);
            if (c < best_cost - 0.05) {
              best = k;
              best_cost = c;
            }
          }
          if (best != chosen_) held_ = 0;
          chosen_ = best;
        }
        const KickGeometry& g = kicks_.kicks[chosen_].geometry;
        const ApproachParams& ap = sided_[chosen_];
        const bool in = InBox(OffsetFromIdeal(pose, kick_world_, g, ap), ap.box);
        if (in && !driver_.engine().status().walking) {
          BeginPlant();
          continue;
        }
        if (cycles_ * sim::kCycle > ap.time_limit_s) {
          failure_ = "approach_timeout";
          detail_ = "not in the box after " + std::to_string(ap.time_limit_s) + " s";
          failed_in_ = Phase::kWalk;
          phase_ = Phase::kFailed;
          return phase_;
        }
        driver_.Command(in ? WalkRequest{} : ApproachRequest(pose, kick_world_, g, ap, walk_));
        ++cycles_;
        return Phase::kWalk;
      }
      case Phase::kPlant: {
        if (plant_done_) {  // the step's last targets went out last cycle
          BeginStabilize();
          continue;
        }
        plant_done_ = !step_->Cycle(&targets_);
        exec_->SetTargets(targets_);
        Send(*exec_);
        ++cycles_;
        return Phase::kPlant;
      }
      case Phase::kStabilize: {
        if (stab_i_ >= stab_n_) {
          BeginKick();
          continue;
        }
        const ApproachParams& ap = sided_[chosen_];
        const int i = stab_i_++;
        if (ap.to_kick_pose) {
          const double s = std::min(1.0, (i + 1.0) / std::max(1, sim::CyclesIn(ap.to_kick_pose_s)));
          const double w = 0.5 - 0.5 * std::cos(kPi * s);
          for (int j = 0; j < robot::kMaxJoints; ++j)
            base_[j] = planted_[j] + w * (entry_[j] - planted_[j]);
          exec_->SetTargets(base_);
        }
        if (ap.mode == StabilizeMode::kKeyframe) {
          // the stabilization keyframe: the planted pose with its offsets, reached over the phase
          const double s = std::min(1.0, (i + 1.0) / std::max(1, stab_n_ / 2));
          offsets_.fill(0);
          // (lle6 and rle6, lle2 and rle2 turn about the same axis: one sign is one direction)
          for (Side sd : {Side::kLeft, Side::kRight}) {
            offsets_[LegJoint(sd, 4)] = s * ap.key_ankle_pitch_deg;
            offsets_[LegJoint(sd, 5)] = s * ap.key_ankle_roll_deg;
            offsets_[LegJoint(sd, 1)] = s * ap.key_hip_roll_deg;
          }
        } else {
          const StabilizeStep st =
              stab_->Solve(base_, true, com_goal_, Tipping(),
                           stab_->TipVelocity(world_.perception(robot_).gyro), &offsets_);
          refusals_ += st.refusals;
        }
        exec_->SetOffsets(offsets_);
        Send(*exec_);
        ++cycles_;
        return Phase::kStabilize;
      }
      case Phase::kKick: {
        // the kick from its plant keyframe, the kicking leg kept on the ground by the IK until
        // the kick lifts it; the stabilizer goes on from the stabilization's offsets
        const KickGeometry& g = kicks_.kicks[chosen_].geometry;
        const ApproachParams& ap = sided_[chosen_];
        kf_ = kexec_->keyframe();
        const robot::JointArray<double>& nominal = kexec_->targets();
        if (lift_cycle_ < 0 && (kf_ < 0 || kf_ >= g.lift_keyframe)) lift_cycle_ = kcycles_;
        // retarget: the kicking foot where the plant put it, seen from the torso the plant
        // leg's nominal angles give
        double keep = 1;
        if (lift_cycle_ >= 0)
          keep = std::max(0.0, 1 - (kcycles_ - lift_cycle_) * sim::kCycle / ap.release_s);
        robot::JointArray<double> retarget{}, stab_off{}, total{};
        if (ap.retarget && keep > 0) {
          const robot::JointArray<double> a = Adapted(nominal, keep);
          for (int j = 0; j < robot::kMaxJoints; ++j) retarget[j] = a[j] - nominal[j];
        }
        if (ap.stabilize_kick && ap.mode != StabilizeMode::kKeyframe && keep > 0) {
          // through the double support, released as the kick lifts its foot
          robot::JointArray<double> with = nominal;
          for (int j = 0; j < robot::kMaxJoints; ++j) with[j] += retarget[j];
          const Vec2 goal = ComInSole(km_, nominal, g.plant).head<2>();
          goal_now_ = goal;
          const StabilizeStep st =
              stab_->Solve(with, lift_cycle_ < 0, goal, Tipping(),
                           stab_->TipVelocity(world_.perception(robot_).gyro), &stab_off);
          refusals_ += st.refusals;
          for (double& v : stab_off) v *= keep;
        }
        for (int j = 0; j < robot::kMaxJoints; ++j) total[j] = retarget[j] + stab_off[j];
        kexec_->SetOffsets(total);
        Send(*kexec_);
        ++cycles_;
        ++kcycles_;
        return Phase::kKick;
      }
    }
  }
}

namespace {

const char* PhaseName(ApproachBehavior::Phase p) {
  switch (p) {
    case ApproachBehavior::Phase::kWalk:
      return "walk";
    case ApproachBehavior::Phase::kPlant:
      return "plant";
    case ApproachBehavior::Phase::kStabilize:
      return "stabilize";
    case ApproachBehavior::Phase::kKick:
      return "kick";
    case ApproachBehavior::Phase::kFailed:
      break;
  }
  return "failed";
}

}  // namespace

ApproachResult RunApproach(sim::Simulator& world, const ApproachKicks& kicks,
                           const ApproachParams& params, const WalkParams& walk,
                           const ApproachStart& start, double min_distance_m,
                           const ApproachTrace& trace) {
  ApproachResult res;
  world.Reset();
  const robot::NaoDescription& nao = world.description(0);
  if (kicks.kicks.empty()) throw std::logic_error("RunApproach: no kick");
  for (const ApproachKick& k : kicks.kicks) {
    if (const std::string e = skill::Validate(*k.skill, nao); !e.empty()) {
      res.failure = "invalid";
      res.detail = e;
      return res;
    }
  }
  std::vector<ApproachParams> sided;
  for (const ApproachKick& k : kicks.kicks)
    sided.push_back(ForKickingLeg(params, k.geometry.kick_leg));
  const Vec2 to_target = start.target - start.ball.head<2>();
  const double dir = std::atan2(to_target.y(), to_target.x());
  const Pose kick_world = KickFrame(start.ball, dir);
  world.PlaceBall(start.ball);
  res.ball_start = start.ball;

  WalkStart ws;
  ws.settle = start.settle_s;
  ws.beam_noise = start.beam_noise;
  if (start.at_ideal) {
    const Pose2 ideal = FieldPose(kick_world * IdealStart(kicks.kicks[0].geometry, sided[0], true));
    const Vec3 x = kick_world.rotation.col(0), y = kick_world.rotation.col(1);
    ws.x = ideal.x + start.offset.right_m * x.x() + start.offset.forward_m * y.x();
    ws.y = ideal.y + start.offset.right_m * x.y() + start.offset.forward_m * y.y();
    ws.heading_deg = RadToDeg(ideal.heading) + start.offset.ccw_deg;
  } else {
    ws.x = start.x;
    ws.y = start.y;
    ws.heading_deg = start.heading_deg;
  }
  // the walk's share of the time floor: straight to the nearest ideal start at top speed
  double floor_walk_s = 1e9;
  for (size_t k = 0; k < kicks.kicks.size(); ++k) {
    const Pose2 ideal =
        FieldPose(kick_world * IdealStart(kicks.kicks[k].geometry, sided[k], false));
    const double d = start.at_ideal ? 0 : std::hypot(ideal.x - ws.x, ideal.y - ws.y);
    floor_walk_s = std::min(floor_walk_s, d / walk.max_forward_mps());
  }
  WalkDriver driver(world, 0, walk, ws);
  // the ball again, now that the game is on (rcssserver3d puts it back on the centre spot when
  // the play mode changes), and a few cycles for the placement to show
  world.PlaceBall(start.ball);
  for (int i = 0; i < 10; ++i) driver.Cycle(WalkRequest{});
  int cycle = 0;
  auto fail = [&](const std::string& why, const std::string& detail) {
    if (res.failure.empty()) {
      res.failure = why;
      res.detail = detail;
    }
  };
  const kinematics::KinematicModel km(nao);
  const ApproachBehavior* behavior = nullptr;  // once it exists
  int kf_now = -1;
  auto record = [&]() {
    if (!trace) return;
    const sim::Perception& p = world.perception(0);
    const int chosen = behavior ? behavior->kick_index() : 0;
    const ApproachKick& k = kicks.kicks[chosen];
    ApproachTraceRow r;
    r.t = cycle * sim::kCycle;
    r.phase = res.phase;
    r.keyframe = kf_now;
    r.torso = p.torso_pos;
    r.heading_deg = sim::Heading(p.torso_rot);
    r.tilt_deg = sim::TiltDeg(p.torso_rot);
    r.ball = p.ball_pos;
    r.plant_sole = (TorsoWorld(p) * SolePose(km, p.joint_deg, k.geometry.plant)).position;
    r.kick_sole = (TorsoWorld(p) * SolePose(km, p.joint_deg, k.geometry.kick_leg)).position;
    r.com = ComInSole(km, p.joint_deg, k.geometry.plant).head<2>();
    r.com_goal = behavior ? behavior->com_goal() : Vec2::Zero();
    trace(r);
  };
  auto watch = [&]() {  // every cycle before the kick: false ends the trial
    record();
    const sim::Perception& p = world.perception(0);
    if (world.fault().active) {
      res.fault = true;
      fail("world_fault", world.fault().what);
    } else if (sim::Fallen(p)) {
      fail("fell", "fell " + std::to_string(cycle * sim::kCycle) + " s into the " + res.phase);
    } else if (p.touching_ball) {
      fail("ran_into_ball", "touched the ball in the " + res.phase);
    }
    return res.failure.empty();
  };
  res.phase = "walk";
  if (!watch()) return res;
  // the settle is over: a robot placed against the ball has pushed it meanwhile
  if ((world.perception(0).ball_pos - start.ball).head<2>().norm() > 0.01) {
    const Vec3& b = world.perception(0).ball_pos;
    char where[96];
    std::snprintf(where, sizeof where, " (from %.3f, %.3f to %.3f, %.3f)", start.ball.x(),
                  start.ball.y(), b.x(), b.y());
    fail("ran_into_ball", std::string("the ball moved while the robot stood at its start") + where);
    return res;
  }

  ApproachBehavior b(world, 0, driver, kicks, params, walk, start.ball, start.target,
                     !start.at_ideal);
  behavior = &b;
  // the trial's measurements of the behaviour, also on an early end
  auto sync = [&]() { res.stabilizer_refusals = b.stabilizer_refusals(); };
  bool planting = false;
  auto planted = [&]() {  // the walk is over: when and from where it plants
    if (planting) return;
    planting = true;
    res.walk_s = cycle * sim::kCycle;
    res.kick_leg = kicks.kicks[b.kick_index()].geometry.kick_leg;
    res.planted_from = b.planted_from();
    res.max_plant_ik_error_m = b.max_plant_ik_error_m();
  };
  task::KickTaskConfig kc;
  kc.target_x = start.target.x();
  kc.target_y = start.target.y();
  kc.ball_x = start.ball.x();
  task::KickResult kr;
  kr.ball_start = start.ball;
  kr.spot_x = start.ball.x();
  std::unique_ptr<task::KickJudge> judge;
  int kick_start_cycle = 0, kcycles = 0;
  const int max_kick_cycles = sim::CyclesIn(kc.time_limit);
  for (;;) {
    const ApproachBehavior::Phase ph = b.Command();
    if (ph == ApproachBehavior::Phase::kFailed) {
      if (b.failed_in() != ApproachBehavior::Phase::kWalk) planted();
      res.phase = PhaseName(b.failed_in());
      fail(b.failure(), b.detail());
      sync();
      return res;
    }
    if (ph != ApproachBehavior::Phase::kWalk) planted();
    res.phase = PhaseName(ph);
    if (ph == ApproachBehavior::Phase::kKick && !judge) {
      kick_start_cycle = cycle;
      judge = std::make_unique<task::KickJudge>(kc, *kicks.kicks[b.kick_index()].skill, start.ball,
                                                true, &kr);
    }
    world.Step();
    ++cycle;
    if (ph != ApproachBehavior::Phase::kKick) {
      if (!watch()) {
        sync();
        return res;
      }
      continue;
    }
    if (world.fault().active) {
      res.fault = true;
      judge->Fail(task::Failure::kWorldFault, world.fault().what);
      break;
    }
    kf_now = b.keyframe();
    record();
    // (it ends too where the game stops: a goal, the ball out)
    if (judge->Observe(world.perception(0), kcycles++, b.keyframe(), b.kick_done())) break;
    if (kcycles >= max_kick_cycles) break;
  }
  sync();
  judge->Finish(world.perception(0).ball_pos, kcycles);
  res.goal = kr.goal;
  res.ball_final = kr.ball_final;
  const Vec2 travel = (kr.ball_final - kr.ball_start).head<2>();
  const Vec2 u(std::cos(dir), std::sin(dir));
  res.distance_m = travel.dot(u);
  res.angle_error_deg = kr.angle_offset_deg;
  if (kr.touched) {
    res.time_to_kick_s = kick_start_cycle * sim::kCycle + kr.first_touch_time;
    res.time_floor_s = floor_walk_s + kr.first_touch_time;
  }
  if (kr.failure != task::Failure::kNone) {
    fail(std::string(task::FailureName(kr.failure)), kr.detail);
  } else if (res.distance_m < min_distance_m && !res.goal) {
    fail("short_kick", "the ball went " + std::to_string(res.distance_m) + " m, below " +
                           std::to_string(min_distance_m) + " m");
  }
  res.success = res.failure.empty();
  return res;
}

}  // namespace ksobi::behavior
