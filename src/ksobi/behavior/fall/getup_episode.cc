#include "ksobi/behavior/fall/getup_episode.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "ksobi/behavior/fall/fall_over.h"
#include "ksobi/common/rng.h"
#include "ksobi/robot/joints.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::behavior {

double FeetLoad(const sim::Perception& p) {
  double n = 0;
  for (const sim::ForceResistance& f : p.frp) n += f.force.norm();
  return n;
}

const skill::Skill& GetupSkills::For(FallState lying) const {
  switch (lying) {
    case FallState::kFront:
      return front;
    case FallState::kBack:
      return back;
    case FallState::kLeft:
      return side_left_;
    case FallState::kRight:
      return side_right_;
    case FallState::kStanding:
      break;
  }
  throw std::logic_error("GetupSkills::For: a standing robot has no get-up skill");
}

void GetupSkills::Set(FallState lying, skill::Skill s) {
  switch (lying) {
    case FallState::kFront:
      front = std::move(s);
      return;
    case FallState::kBack:
      back = std::move(s);
      return;
    case FallState::kLeft:
    case FallState::kRight:
      side_right_ = skill::Mirror(s, s.name);
      side_left_ = std::move(s);
      return;
    case FallState::kStanding:
      break;
  }
  throw std::logic_error("GetupSkills::Set: a standing robot has no get-up skill");
}

std::string GetupSkillFile(const std::string& dir, const std::string& name, int robot_type) {
  const std::string own = dir + "/type" + std::to_string(robot_type) + "/" + name + ".json";
  if (std::filesystem::exists(own)) return own;
  const std::string shared = dir + "/" + name + ".json";
  return std::filesystem::exists(shared) ? shared : "";
}

GetupSkills LoadGetupSkills(const std::string& dir, int robot_type) {
  GetupSkills s;
  auto load = [&](const char* name) {
    const std::string f = GetupSkillFile(dir, name, robot_type);
    return skill::LoadSkill(f.empty() ? dir + "/" + name + ".json" : f);  // names the file
  };
  s.front = load("getup_front");
  s.back = load("getup_back");
  if (const std::string side = GetupSkillFile(dir, "getup_side", robot_type); !side.empty()) {
    s.Set(FallState::kLeft, skill::LoadSkill(side));
  } else {
    std::fprintf(stderr,
                 "ksobi: warning: %s/getup_side.json: no such file; falls on a side use "
                 "getup_back\n",
                 dir.c_str());
    s.Set(FallState::kLeft, s.back);
  }
  return s;
}

const skill::Skill* GetupSkillFor(const GetupSkills& skills, FallState lying) {
  return lying == FallState::kStanding ? nullptr : &skills.For(lying);
}

std::string GetupTraceCsvHeader() {
  std::string out =
      "trial,t,detected,attempt,keyframe,torso_z,tilt_deg,feet_n,standing,acc_x,acc_y,acc_z";
  for (int j = 0; j < robot::kNumBaseJoints; ++j) (out += ',') += robot::PerceptorName(j);
  for (int j = 0; j < robot::kNumBaseJoints; ++j) (out += ",T") += robot::EffectorName(j);
  return out + "\n";
}

std::string GetupTraceCsvRow(int trial, const GetupTraceRow& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d,%.2f,%s,%d,%d,%.4f,%.2f,%.1f,%d,%.2f,%.2f,%.2f", trial, r.t,
                std::string(FallStateName(r.detected)).c_str(), r.attempt, r.keyframe, r.torso_z,
                r.tilt_deg, r.feet_n, r.standing ? 1 : 0, r.acc.x(), r.acc.y(), r.acc.z());
  std::string out = buf;
  for (const auto* q : {r.measured, r.target})
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      std::snprintf(buf, sizeof buf, ",%.1f", q ? (*q)[j] : 0.0);
      out += buf;
    }
  return out + "\n";
}

GetupResult RunGetupEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                            const GetupEpisodeConfig& config) {
  std::unique_ptr<skill::Executor> exec =
      skill::MakeExecutor(skill::ExecutorKind::kKeyframe, world.description(robot));
  FallDetector detector;
  // the seeded variation of the fall
  robot::JointArray<double> offset{};
  if (config.noise_seed != 0) {
    Rng rng(config.noise_seed);
    for (int j = 0; j < world.num_joints(robot); ++j)
      offset[j] = rng.Uniform(-1, 1) * config.pose_noise_deg;
  }
  const int fall_cycles =
      FallOver(world, robot, config.from, config.x, config.y, config.heading_deg, config.beam_noise,
               exec.get(), &detector, config.fall_timeout, &offset);
  const bool toppled = detector.fallen();
  GetupResult out = RunGetupController(world, robot, skills, config, exec.get(), &detector);
  out.toppled = toppled;
  out.fall_s = fall_cycles * sim::kCycle;
  return out;
}

GetupBehavior::GetupBehavior(const GetupSkills& skills, skill::Executor* exec,
                             FallDetector* detector)
    : skills_(skills),
      exec_(exec),
      detector_(detector),
      // a robot that has been lying still (FallOver waited for it) may start at once
      still_(detector->fallen() && detector->still() ? kStillCycles : 0) {}

void GetupBehavior::Command(sim::Simulator& world, int robot) {
  // a skill starts once the robot lies still, and a running one gives way to the skill of
  // another side once the robot lies still on that side
  const bool other_side = !exec_->done() && detector_->state() != running_for_;
  if ((exec_->done() || other_side) && detector_->fallen() && still_ >= kStillCycles) {
    running_for_ = detector_->state();
    if (attempts_ == 0) first_ = detector_->state();
    exec_->Start(*GetupSkillFor(skills_, detector_->state()), world.perception(robot).joint_deg);
    ++attempts_;
    still_ = 0;
  }
  exec_->Cycle(world.perception(robot).joint_deg, &command_);
  for (int j = 0, n = world.num_joints(robot); j < n; ++j)
    world.SetJointVelocity(robot, j, command_[j]);
}

void GetupBehavior::Observe(const sim::Perception& p) {
  detector_->Update(p.acc, p.gyro);
  still_ = detector_->fallen() && detector_->still() ? still_ + 1 : 0;
}

GetupResult RunGetupController(sim::Simulator& world, int robot, const GetupSkills& skills,
                               const GetupEpisodeConfig& config, skill::Executor* exec,
                               FallDetector* detector) {
  GetupResult out;
  out.lying = detector->state();
  const double weight = world.description(robot).TotalMass() * 9.81;
  auto standing = [&](const sim::Perception& p) {
    return sim::TiltDeg(p.torso_rot) < config.stand_tilt_deg &&
           p.torso_pos.z() > config.stand_height_m &&
           FeetLoad(p) >= config.stand_feet_share * weight;
  };
  const int cycles = sim::CyclesIn(config.seconds), hold = sim::CyclesIn(config.stand_hold_s);
  GetupBehavior controller(skills, exec, detector);
  int stand_start = -1;  // the cycle the current standing stretch began, -1 if none
  bool was_standing = standing(world.perception(robot));
  if (was_standing) stand_start = 0;
  for (int i = 0; i < cycles + hold && !world.fault().active; ++i) {
    controller.Command(world, robot);
    world.Step();
    const sim::Perception& p = world.perception(robot);
    controller.Observe(p);
    out.attempts = controller.attempts();
    if (out.attempts > 0) out.lying = controller.first_lying();
    // the measurement: ground truth
    const double tilt = sim::TiltDeg(p.torso_rot);
    out.min_tilt_deg = std::min(out.min_tilt_deg, tilt);
    out.max_torso_z = std::max(out.max_torso_z, p.torso_pos.z());
    out.max_face_down = std::max(out.max_face_down, -(p.torso_rot * Vec3::UnitY()).z());
    if (tilt < config.stand_tilt_deg && FeetLoad(p) >= config.stand_feet_share * weight)
      out.best_upright_z = std::max(out.best_upright_z, p.torso_pos.z());
    const bool now = standing(p);
    if (now && !was_standing) stand_start = i + 1;
    if (!now) stand_start = -1;
    was_standing = now;
    if (stand_start >= 0)
      out.longest_stand_s = std::max(out.longest_stand_s, (i + 1 - stand_start) * sim::kCycle);
    if (config.trace) {
      GetupTraceRow row;
      row.t = (i + 1) * sim::kCycle;
      row.detected = detector->state();
      row.attempt = controller.attempts();
      row.keyframe = exec->keyframe();
      row.torso_z = p.torso_pos.z();
      row.tilt_deg = tilt;
      row.feet_n = FeetLoad(p);
      row.standing = now;
      row.acc = detector->filtered_acc();
      row.measured = &p.joint_deg;
      row.target = &exec->targets();
      config.trace(row);
    }
    if (stand_start >= 0 && i + 1 - stand_start >= hold && stand_start <= cycles) {
      out.success = true;
      out.time_to_stand_s = stand_start * sim::kCycle;
      break;
    }
    if (stand_start < 0 && i + 1 >= cycles) break;  // not standing at the deadline
  }
  out.standing_at_end = standing(world.perception(robot));
  out.fault = world.fault().active;
  out.fault_what = world.fault().what;
  return out;
}

PushResult RunPushEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                          const PushEpisodeConfig& config) {
  const robot::NaoDescription& nao = world.description(robot);
  std::unique_ptr<skill::Executor> exec = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, nao);
  const GetupEpisodeConfig& g = config.getup;
  // stand in the pose the front get-up ends in (the back's and the side's hand over to it once
  // the robot lies face down; the standing pose where it sets none)
  robot::JointArray<double> stand = nao.StandingPose();
  for (const skill::Keyframe& k : skills.front.keyframes) {
    for (int j = 0; j < nao.num_joints(); ++j)
      if (k.joints[j].mode == skill::TargetMode::kAbsolute) stand[j] = k.joints[j].angle;
  }
  skill::PlaceInPose(world, robot, stand, g.x, g.y, g.heading_deg);
  if (g.beam_noise) world.PlaceRobot(robot, g.x, g.y, g.heading_deg, true);
  world.SetPlayMode(sim::PlayMode::kPlayOn);
  exec->SetTargets(stand);
  FallDetector detector;
  robot::JointArray<double> command{};
  const int n = nao.num_joints();
  for (int i = 0, end = sim::CyclesIn(config.settle_s); i < end && !world.fault().active; ++i) {
    exec->Cycle(world.perception(robot).joint_deg, &command);
    for (int j = 0; j < n; ++j) world.SetJointVelocity(robot, j, command[j]);
    world.Step();
    const sim::Perception& p = world.perception(robot);
    detector.Update(p.acc, p.gyro);
  }
  PushResult out;
  out.pushed = world.PushRobot(robot, config.dv);
  // the controller, watching whether it falls on the way
  GetupEpisodeConfig watch = g;
  auto user_trace = g.trace;
  watch.trace = [&](const GetupTraceRow& r) {
    if (r.detected != FallState::kStanding) out.fell = true;
    if (user_trace) user_trace(r);
  };
  out.getup = RunGetupController(world, robot, skills, watch, exec.get(), &detector);
  return out;
}

}  // namespace ksobi::behavior
