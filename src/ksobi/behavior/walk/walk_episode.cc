#include "ksobi/behavior/walk/walk_episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ksobi/common/json.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/episode.h"

namespace ksobi::behavior {

WalkDriver::WalkDriver(sim::Simulator& world, int robot, const WalkParams& params,
                       const WalkStart& start)
    : world_(&world),
      robot_(robot),
      engine_(world.description(robot), params),
      exec_(skill::MakeExecutor(start.executor, world.description(robot))),
      targets_(engine_.standing_pose()) {
  if (start.place) {
    skill::PlaceInPose(world, robot, targets_, start.x, start.y, start.heading_deg);
    if (start.beam_noise)  // the world's seeded beam noise, in that pose
      world.PlaceRobot(robot, start.x, start.y, start.heading_deg, true);
    world.SetPlayMode(sim::PlayMode::kPlayOn);
  }
  exec_->SetTargets(targets_);
  for (int i = 0, n = sim::CyclesIn(start.settle); i < n; ++i) Cycle(WalkRequest{});
}

void WalkDriver::Command(const WalkRequest& request) {
  if (world_->fault().active) return;
  engine_.Cycle(request, SensorsOf(world_->perception(robot_)), &targets_);
  exec_->SetTargets(targets_);
  exec_->Cycle(world_->perception(robot_).joint_deg, &command_);
  for (int j = 0, n = world_->num_joints(robot_); j < n; ++j)
    world_->SetJointVelocity(robot_, j, command_[j]);
}

void WalkDriver::Cycle(const WalkRequest& request) {
  if (world_->fault().active) return;
  Command(request);
  world_->Step();
}

WalkSample WalkDriver::Sample(double t) const {
  const sim::Perception& p = perception();
  WalkSample s;
  s.time = t;
  s.torso = p.torso_pos;
  s.heading_deg = sim::Heading(p.torso_rot);
  s.fallen = sim::Fallen(p);
  s.phase = engine_.status().phase;
  s.left_support = engine_.status().left_support;
  s.step_forward_m = engine_.status().step.forward_m;
  s.pitch_deg = engine_.status().pitch_deg;
  s.roll_deg = engine_.status().roll_deg;
  // the torso's forward (y) and right (x) axes against world up
  const Vec3 fwd = p.torso_rot * Vec3::UnitY(), right = p.torso_rot * Vec3::UnitX();
  s.true_pitch_deg = RadToDeg(-std::asin(std::clamp(fwd.z(), -1.0, 1.0)));
  s.true_roll_deg = RadToDeg(-std::asin(std::clamp(right.z(), -1.0, 1.0)));
  s.gyro_dps = p.gyro;
  s.acc_mps2 = p.acc;
  for (int f = 0; f < 2; ++f) s.foot_force_n[f] = p.frp[f].contact ? p.frp[f].force.z() : 0.0;
  s.joint_deg = p.joint_deg;
  s.target_deg = targets_;
  return s;
}

std::string WalkTraceCsv(const std::vector<WalkSample>& trajectory) {
  std::string out =
      "time_s,x_m,y_m,z_m,heading_deg,fallen,phase,left_support,step_forward_m,pitch_deg,roll_deg,"
      "true_pitch_deg,true_roll_deg,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,left_force_n,"
      "right_force_n";
  const int first = kinematics::FirstLegJoint(kinematics::Side::kLeft);
  for (const char* prefix : {"", "T_"})
    for (int j = first; j < first + 12; ++j)
      out += "," + std::string(prefix) + std::string(robot::PerceptorName(j));
  out += "\n";
  char buf[64];
  auto num = [&](double v, const char* fmt) {
    std::snprintf(buf, sizeof buf, fmt, v);
    out += buf;
  };
  for (const WalkSample& s : trajectory) {
    num(s.time, "%.2f");
    for (int i = 0; i < 3; ++i) num(s.torso[i], ",%.4f");
    num(s.heading_deg, ",%.2f");
    out += s.fallen ? ",1" : ",0";
    out += "," + std::to_string(s.phase) + (s.left_support ? ",1" : ",0");
    num(s.step_forward_m, ",%.4f");
    num(s.pitch_deg, ",%.2f");
    num(s.roll_deg, ",%.2f");
    num(s.true_pitch_deg, ",%.2f");
    num(s.true_roll_deg, ",%.2f");
    for (int i = 0; i < 3; ++i) num(s.gyro_dps[i], ",%.2f");
    for (int i = 0; i < 3; ++i) num(s.acc_mps2[i], ",%.2f");
    num(s.foot_force_n[0], ",%.2f");
    num(s.foot_force_n[1], ",%.2f");
    for (const auto* q : {&s.joint_deg, &s.target_deg})
      for (int j = first; j < first + 12; ++j) num((*q)[j], ",%.2f");
    out += "\n";
  }
  return out;
}

WalkResult RunWalkEpisode(sim::Simulator& world, int robot, const WalkParams& params,
                          const WalkEpisodeConfig& config) {
  WalkDriver walk(world, robot, params, config.start);
  WalkResult out;

  // the walk
  const sim::Perception& p0 = world.perception(robot);
  const Vec3 start = p0.torso_pos;
  const double h0 = sim::Heading(p0.torso_rot);
  double heading = h0, last = h0;
  const int cycles = sim::CyclesIn(config.seconds);
  if (config.record) out.trajectory.reserve(cycles);
  for (int i = 0; i < cycles; ++i) {
    if (world.fault().active) break;
    walk.Cycle(config.request);
    ++out.cycles;
    // ground truth, for the measurement only
    const sim::Perception& pc = world.perception(robot);
    const double h = sim::Heading(pc.torso_rot);
    heading += WrapDeg(h - last);
    last = h;
    const bool fallen = sim::Fallen(pc);
    if (fallen) {
      out.time_fallen_s += sim::kCycle;
      if (!out.fell) out.fell_at_s = out.cycles * sim::kCycle;
      out.fell = true;
    }
    if (config.record) out.trajectory.push_back(walk.Sample(out.cycles * sim::kCycle));
  }
  out.fault = world.fault().active;
  out.fault_what = world.fault().what;
  out.seconds = out.cycles * sim::kCycle;
  out.ik_not_ok = walk.engine().status().ik_not_ok;
  out.ik_unreachable = walk.engine().status().ik_unreachable;

  // the travel in the start heading's frame (forward, left)
  const Vec3 d = world.perception(robot).torso_pos - start;
  const double c = std::cos(DegToRad(h0)), s = std::sin(DegToRad(h0));
  out.forward_m = c * d.x() + s * d.y();
  out.sideways_m = -s * d.x() + c * d.y();
  out.turn_deg = heading - h0;
  const WalkRequest& r = config.request;
  const double v = std::hypot(r.forward_mps, r.sideways_mps);
  if (v > 0) {
    const double uf = r.forward_mps / v, ul = r.sideways_mps / v;
    out.distance_m = uf * out.forward_m + ul * out.sideways_m;
    out.lateral_drift_m = -ul * out.forward_m + uf * out.sideways_m;
  } else {
    out.distance_m = std::hypot(out.forward_m, out.sideways_m);
    out.lateral_drift_m = 0;
  }
  out.speed_mps = out.seconds > 0 ? out.distance_m / out.seconds : 0;
  out.heading_drift_deg = out.turn_deg - RadToDeg(r.turn_radps) * out.seconds;
  return out;
}

nlohmann::json WalkResultToJson(const WalkResult& r) {
  return {{"distance_m", r.distance_m},
          {"speed_mps", r.speed_mps},
          {"lateral_drift_m", r.lateral_drift_m},
          {"heading_drift_deg", r.heading_drift_deg},
          {"fell", r.fell},
          {"time_fallen_s", r.time_fallen_s},
          {"fell_at_s", JsonOrNull(r.fell ? r.fell_at_s : NAN)},
          {"forward_m", r.forward_m},
          {"sideways_m", r.sideways_m},
          {"turn_deg", r.turn_deg},
          {"seconds", r.seconds},
          {"cycles", r.cycles},
          {"ik_not_ok_cycles", r.ik_not_ok},
          {"ik_unreachable_cycles", r.ik_unreachable},
          {"fault", r.fault ? nlohmann::json(r.fault_what) : nlohmann::json(nullptr)}};
}

}  // namespace ksobi::behavior
