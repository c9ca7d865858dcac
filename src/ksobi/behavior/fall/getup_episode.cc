#include "ksobi/behavior/fall/getup_episode.h"

#include "ksobi/behavior/fall/fall_over.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::behavior {

GetupSkills LoadGetupSkills(const std::string& dir) {
  return {skill::LoadSkill(dir + "/getup_front.json"), skill::LoadSkill(dir + "/getup_back.json")};
}

GetupResult RunGetupEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                            const GetupEpisodeConfig& config) {
  const robot::NaoDescription& nao = world.description(robot);
  std::unique_ptr<skill::Executor> exec = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, nao);
  FallDetector detector;
  GetupResult out;
  FallOver(world, robot, config.from, config.x, config.y, config.heading_deg, config.beam_noise,
           exec.get(), &detector, config.fall_timeout);
  out.lying = detector.state();

  auto standing = [&] {
    const sim::Perception& p = world.perception(robot);
    return sim::TiltDeg(p.torso_rot) < config.stand_tilt_deg &&
           p.torso_pos.z() > config.stand_height_m;
  };
  robot::JointArray<double> command{};
  const int n = nao.num_joints();
  const int cycles = sim::CyclesIn(config.seconds);
  int still = 0;
  for (int i = 0; i < cycles && !world.fault().active; ++i) {
    // the controller: perceptors only
    if (exec->done()) {
      if (detector.fallen() && (out.attempts == 0 || still >= kStillCycles)) {
        exec->Start(detector.state() == FallState::kFront ? skills.front : skills.back,
                    world.perception(robot).joint_deg);
        ++out.attempts;
        still = 0;
      }
    }
    exec->Cycle(world.perception(robot).joint_deg, &command);
    for (int j = 0; j < n; ++j) world.SetJointVelocity(robot, j, command[j]);
    world.Step();
    const sim::Perception& p = world.perception(robot);
    detector.Update(p.acc, p.gyro);
    still = detector.fallen() && detector.still() ? still + 1 : 0;
    // the measurement: ground truth
    if (!out.success && standing()) {
      out.success = true;
      out.time_to_stand_s = (i + 1) * sim::kCycle;
    }
  }
  out.standing_at_end = standing();
  out.fault = world.fault().active;
  out.fault_what = world.fault().what;
  return out;
}

}  // namespace ksobi::behavior
