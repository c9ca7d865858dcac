// the teacher kick of data/skills/teacher_kick.xml and the seed sampled from it (issue 6)
#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/reduce/parametrization.h"
#include "ksobi/sampling/observation.h"
#include "ksobi/sampling/sampler.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/evaluate.h"

namespace ksobi {
namespace {

const std::string kTeacher = std::string(KSOBI_DATA_DIR) + "/skills/teacher_kick.xml";

TEST(Teacher, KicksReliablyWithItsSlotExecutor) {
  const skill::Skill t = skill::LoadSkill(kTeacher);
  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  task::WorldFactory wf = [model] { return std::make_unique<sim::MujocoWorld>(model, 1); };
  task::KickTaskConfig tc;
  tc.slot_executor = true;
  const task::Evaluation e = task::EvaluateSkill(wf, task::KickTask(tc), task::FitnessConfig{}, t,
                                                 task::SkillStartPose(t), 10, 2024, 2);
  EXPECT_EQ(e.failures, 0);
  EXPECT_GT(e.ball_x, 4.0);
  for (const auto& trial : e.per_trial) EXPECT_GT(trial.result.ball_final.x(), 3.0) << trial.seed;
}

TEST(Teacher, SeedSampledEveryThreeCyclesHasDurationOver006Keyframes) {
  const skill::Skill t = skill::LoadSkill(kTeacher);
  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  sim::MujocoWorld w(model, 1);
  const auto& nao = model->description(0);
  const task::StartPose p = task::SkillStartPose(t);
  sampling::LiveTeacher source(w, 0, nao, t, p.dx, p.dy, p.yaw, 1.0, true);
  sampling::SamplerConfig sc;
  sc.every = 3;
  sampling::SampleResult r = sampling::SampleSkill(source, sc);
  const double expected = r.duration / 0.06;
  EXPECT_NEAR(static_cast<double>(r.skill.keyframes.size()), expected, 1.0);
  EXPECT_NEAR(r.duration, t.Duration(), 0.1);
  for (const auto& k : r.skill.keyframes) EXPECT_EQ(k.NumTargets(), 22);
  EXPECT_TRUE(r.skill.keyframes.front().IsAbsolute());
  EXPECT_TRUE(r.skill.keyframes.back().IsRelative());
  EXPECT_GE(r.plant_keyframe, 0);
  EXPECT_GT(r.kick_keyframe, r.plant_keyframe);
  skill::ClampToRanges(&r.skill, nao);
  const auto params = reduce::Parametrization::Build(r.skill, nao, {});
  EXPECT_EQ(params.summary().total_angles, 22 * static_cast<int>(r.skill.keyframes.size()));
  EXPECT_LT(params.summary().angle_params, params.summary().total_angles / 5);
  EXPECT_EQ(params.summary().start_params, 3);
}

}  // namespace
}  // namespace ksobi
