#include "ksobi/learn/observe.h"

#include "ksobi/common/error.h"
#include "ksobi/sampling/observation.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {

Observed Observe(const ObserveConfig& c) {
  if (c.teacher.empty() == c.recording.empty())
    throw InputError("ksobi observe", 0, "give exactly one of --teacher or --recording");
  const robot::NaoDescription nao = robot::MakeNao(c.robot_type);
  Observed o;
  if (!c.teacher.empty()) {
    o.teacher = skill::LoadSkill(c.teacher, c.skill_name, c.skill_params);
    o.executor = skill::ChooseExecutor(c.teacher, o.teacher);
    o.teacher_start = task::SkillStartPose(o.teacher);
    const std::unique_ptr<sim::Simulator> w =
        sim::MakeWorldFactory(sim::MakeScene(1, c.robot_type), {}, c.world_seed)();
    sampling::LiveTeacher source(*w, 0, nao, o.teacher, o.teacher_start.dx, o.teacher_start.dy,
                                 o.teacher_start.yaw, c.settle, o.executor);
    sampling::SamplerConfig sc = c.sampler;
    sc.name = c.seed_name.empty() ? o.teacher.name + "_seed" : c.seed_name;
    o.sampled = sampling::SampleSkill(source, sc);
  } else {
    sampling::RecordingSource source(c.recording, nao.num_joints());
    o.teacher_start = c.recording_start;
    sampling::SamplerConfig sc = c.sampler;
    sc.name = c.seed_name.empty() ? "recording_seed" : c.seed_name;
    o.sampled = sampling::SampleSkill(source, sc);
  }
  const sampling::SampleResult& r = o.sampled;
  o.full = r.skill;
  o.clamped = skill::ClampToRanges(&o.full, nao);
  skill::SetStartPose(&o.full, o.teacher_start.dx, o.teacher_start.dy, o.teacher_start.yaw);
  o.seed = o.full;
  o.seed_start = o.teacher_start;
  const bool can_trim = r.has_plant_pose && r.plant_keyframe > 0;
  if (c.trim == "required" && !can_trim) {
    throw InputError("ksobi observe --trim", 0,
                     "no plant keyframe with a teacher pose (a live teacher is needed)");
  }
  if (c.trim != "never" && can_trim) {
    o.seed = skill::TrimBefore(o.full, r.plant_keyframe, nao, nao.StandingPose());
    o.seed_start = {r.plant_dx, r.plant_dy, r.plant_yaw};
    skill::SetStartPose(&o.seed, r.plant_dx, r.plant_dy, r.plant_yaw);
    o.trimmed = true;
  }
  return o;
}

}  // namespace ksobi::learn
