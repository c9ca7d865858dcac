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

ApproachResult RunApproach(sim::Simulator& world, const ApproachKicks& kicks,
                           const ApproachParams& params, const WalkParams& walk,
                           const ApproachStart& start, double min_distance_m,
                           const ApproachTrace& trace) {
  ApproachResult res;
  world.Reset();
  const robot::NaoDescription& nao = world.description(0);
  if (kicks.kicks.empty()) throw std::logic_error("RunApproach: no kick");
  // each kick's parameters, reflected for a right-footed one
  std::vector<ApproachParams> sided;
  for (const ApproachKick& k : kicks.kicks)
    sided.push_back(ForKickingLeg(params, k.geometry.kick_leg));
  for (const ApproachKick& k : kicks.kicks) {
    if (const std::string e = skill::Validate(*k.skill, nao); !e.empty()) {
      res.failure = "invalid";
      res.detail = e;
      return res;
    }
  }
  const Vec2 to_target = start.target - start.ball.head<2>();
  const double dir = std::atan2(to_target.y(), to_target.x());
  const Pose kick_world = KickFrame(start.ball, dir);
  world.PlaceBall(start.ball);
  res.ball_start = start.ball;

  int chosen = 0;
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
  int kf_now = -1;
  Vec2 goal_now = Vec2::Zero();
  auto record = [&]() {
    if (!trace) return;
    const sim::Perception& p = world.perception(0);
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
    r.com_goal = goal_now;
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
  // walk into the box (the box experiment starts there)
  if (!start.at_ideal) {
    double held = 1e9;
    for (;;) {
      const Pose2 pose = FieldPoseOf(world.perception(0));
      // the kicking foot by cost, kept for foot_hysteresis_s
      held += sim::kCycle;
      if (kicks.kicks.size() > 1 && held >= params.foot_hysteresis_s) {
        int best = chosen;
        double best_cost =
            KickCost(pose, kick_world, kicks.kicks[chosen].geometry, sided[chosen], start.ball);
        for (int k = 0; k < static_cast<int>(kicks.kicks.size()); ++k) {
          const double c =
              KickCost(pose, kick_world, kicks.kicks[k].geometry, sided[k], start.ball);
          if (c < best_cost - 0.05) {
            best = k;
            best_cost = c;
          }
        }
        if (best != chosen) held = 0;
        chosen = best;
      }
      const KickGeometry& g = kicks.kicks[chosen].geometry;
      const ApproachParams& ap = sided[chosen];
      const bool in = InBox(OffsetFromIdeal(pose, kick_world, g, ap), ap.box);
      if (in && !driver.engine().status().walking) break;
      if (cycle * sim::kCycle > ap.time_limit_s) {
        fail("approach_timeout", "not in the box after " + std::to_string(ap.time_limit_s) + " s");
        return res;
      }
      driver.Cycle(in ? WalkRequest{} : ApproachRequest(pose, kick_world, g, ap, walk));
      ++cycle;
      if (!watch()) return res;
    }
  }
  res.walk_s = cycle * sim::kCycle;
  const ApproachKick& kick = kicks.kicks[chosen];
  const KickGeometry& g = kick.geometry;
  const ApproachParams& ap = sided[chosen];
  res.kick_leg = g.kick_leg;
  res.planted_from = OffsetFromIdeal(FieldPoseOf(world.perception(0)), kick_world, g, ap);

  // the plant: targets in the standing sole's ground frame G
  res.phase = "plant";
  // planned from the held targets (the robot's commanded pose: no jump at the start)
  const sim::Perception& p0 = world.perception(0);
  const robot::JointArray<double> q = driver.targets();
  const Pose stand_sole = SolePose(km, q, g.kick_leg);
  const Pose g_world = Flat(TorsoWorld(p0) * stand_sole);
  // the plant foot's place: ideal from the ball, moved with the kicking foot by plant_follow
  // of how far that stands from its own ideal place
  Pose plant_world = kick_world * g.plant_in_kick *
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
  const Pose delta = Flat(plant_g.Inverse() * g.kick_foot_in_plant.Inverse());
  Pose torso_end = plant_g * g.torso_in_plant;
  torso_end.position += plant_g.rotation * Vec3(ap.torso_right_m, ap.torso_forward_m, 0);
  PlantStep step(nao, g.plant, ap.plant);
  const PlantCheck check = step.Begin(q, plant_g, torso_end, g.kick_pose);
  res.max_plant_ik_error_m = check.worst_position_error_m;
  if (!check.ok) {
    fail("plant_unreachable", check.why);
    return res;
  }
  std::unique_ptr<skill::Executor> exec = skill::MakeExecutor(skill::ExecutorKind::kSlot, nao);
  exec->SetTargets(driver.targets());
  robot::JointArray<double> targets = driver.targets(), command{};
  auto send = [&](skill::Executor& e) {
    e.Cycle(world.perception(0).joint_deg, &command);
    for (int j = 0, n = world.num_joints(0); j < n; ++j) world.SetJointVelocity(0, j, command[j]);
    world.Step();
    ++cycle;
  };
  for (bool more = true; more;) {
    more = step.Cycle(&targets);
    exec->SetTargets(targets);
    send(*exec);
    if (!watch()) return res;
  }
  // stabilization between the plant and the kick
  res.phase = "stabilize";
  const robot::JointArray<double> planted = targets;
  robot::JointArray<double> base = planted;
  // the kick's pose q with the kicking leg reaching its foot moved by delta in the plant frame:
  // q itself when the foot stands where the kick has it
  const kinematics::LegIk ik(nao);
  auto adapted = [&](const robot::JointArray<double>& qk, double weight) {
    robot::JointArray<double> out = qk;
    const Pose pk = SolePose(km, qk, g.plant), kk = SolePose(km, qk, g.kick_leg);
    const kinematics::LegIkResult r = ik.Solve(g.kick_leg, pk * delta * pk.Inverse() * kk);
    for (int i = 0; i < 6; ++i) {
      const int j = LegJoint(g.kick_leg, i);
      out[j] = qk[j] + weight * (r.angles_deg[i] - qk[j]);
    }
    return out;
  };
  const robot::JointArray<double> entry = adapted(g.kick_pose, ap.retarget ? 1.0 : 0.0);
  Stabilizer stab(nao, g.plant, ap.mode, ap.stabilize);
  const Vec2 com_goal = g.com_in_plant + Vec2(ap.com_forward_m, ap.com_left_m);
  // the robot tipping over its plant foot: the CoM from the plant sole's place under the
  // torso's orientation, minus the same from the perceived angles with the sole flat
  // (a Vec2, not an Eigen expression of the lambda's dead temporaries)
  auto tipping = [&]() -> Vec2 {
    const sim::Perception& p = world.perception(0);
    const Pose torso = TorsoWorld(p);
    const Pose sole = Flat(torso * SolePose(km, p.joint_deg, g.plant));
    const Vec3 l = sole.Inverse() * (torso * kinematics::CenterOfMass(km, p.joint_deg));
    return Vec2(l.y(), -l.x()) - ComInSole(km, p.joint_deg, g.plant).head<2>();
  };
  goal_now = com_goal;
  robot::JointArray<double> offsets{};
  for (int i = 0, n = sim::CyclesIn(ap.stabilize_s); i < n; ++i) {
    if (ap.to_kick_pose) {
      const double s = std::min(1.0, (i + 1.0) / std::max(1, sim::CyclesIn(ap.to_kick_pose_s)));
      const double w = 0.5 - 0.5 * std::cos(kPi * s);
      for (int j = 0; j < robot::kMaxJoints; ++j)
        base[j] = planted[j] + w * (entry[j] - planted[j]);
      exec->SetTargets(base);
    }
    if (ap.mode == StabilizeMode::kKeyframe) {
      // the stabilization keyframe: the planted pose with its offsets, reached over the phase
      const double s = std::min(1.0, (i + 1.0) / std::max(1, n / 2));
      offsets.fill(0);
      // (lle6 and rle6, lle2 and rle2 turn about the same axis: one sign is one direction)
      for (Side sd : {Side::kLeft, Side::kRight}) {
        offsets[LegJoint(sd, 4)] = s * ap.key_ankle_pitch_deg;
        offsets[LegJoint(sd, 5)] = s * ap.key_ankle_roll_deg;
        offsets[LegJoint(sd, 1)] = s * ap.key_hip_roll_deg;
      }
    } else {
      const StabilizeStep st = stab.Solve(base, true, com_goal, tipping(),
                                          stab.TipVelocity(world.perception(0).gyro), &offsets);
      res.stabilizer_refusals += st.refusals;
    }
    exec->SetOffsets(offsets);
    send(*exec);
    if (!watch()) return res;
  }

  // the kick from its plant keyframe, the kicking leg kept on the ground by the IK until the
  // kick lifts it
  res.phase = "kick";
  const int kick_start_cycle = cycle;
  std::unique_ptr<skill::Executor> kexec = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, nao);
  kexec->SetTargets(base);
  kexec->Start(*kick.skill, world.perception(0).joint_deg);
  task::KickTaskConfig kc;
  kc.target_x = start.target.x();
  kc.target_y = start.target.y();
  kc.ball_x = start.ball.x();
  task::KickResult kr;
  kr.ball_start = start.ball;
  kr.spot_x = start.ball.x();
  task::KickJudge judge(kc, *kick.skill, start.ball, true, &kr);
  int kcycles = 0, lift_cycle = -1;
  robot::JointArray<double> retarget{}, stab_off{}, total{};
  // the stabilizer goes on from the stabilization's offsets (rate-limited: no jump)
  for (const int max_cycles = sim::CyclesIn(kc.time_limit); kcycles < max_cycles;) {
    const int kf = kexec->keyframe();
    // drive once to advance the keyframes and see this cycle's nominal targets
    const robot::JointArray<double>& nominal = kexec->targets();
    if (lift_cycle < 0 && (kf < 0 || kf >= g.lift_keyframe)) lift_cycle = kcycles;
    // retarget: the kicking foot where the plant put it, seen from the torso the plant leg's
    // nominal angles give
    double keep = 1;
    if (lift_cycle >= 0)
      keep = std::max(0.0, 1 - (kcycles - lift_cycle) * sim::kCycle / ap.release_s);
    retarget.fill(0);
    if (ap.retarget && keep > 0) {
      const robot::JointArray<double> a = adapted(nominal, keep);
      for (int j = 0; j < robot::kMaxJoints; ++j) retarget[j] = a[j] - nominal[j];
    }
    stab_off.fill(0);
    if (ap.stabilize_kick && ap.mode != StabilizeMode::kKeyframe) {
      // through the double support, released as the kick lifts its foot
      const double keep_s = keep;
      if (keep_s > 0) {
        robot::JointArray<double> with = nominal;
        for (int j = 0; j < robot::kMaxJoints; ++j) with[j] += retarget[j];
        const Vec2 goal = ComInSole(km, nominal, g.plant).head<2>();
        goal_now = goal;
        const StabilizeStep st = stab.Solve(with, lift_cycle < 0, goal, tipping(),
                                            stab.TipVelocity(world.perception(0).gyro), &stab_off);
        res.stabilizer_refusals += st.refusals;
        for (double& v : stab_off) v *= keep_s;
      }
    }
    for (int j = 0; j < robot::kMaxJoints; ++j) total[j] = retarget[j] + stab_off[j];
    kexec->SetOffsets(total);
    send(*kexec);
    if (world.fault().active) {
      res.fault = true;
      judge.Fail(task::Failure::kWorldFault, world.fault().what);
      break;
    }
    kf_now = kf;
    record();
    // (it ends too where the game stops: a goal, the ball out)
    if (judge.Observe(world.perception(0), kcycles++, kf, kexec->done())) break;
  }
  judge.Finish(world.perception(0).ball_pos, kcycles);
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
