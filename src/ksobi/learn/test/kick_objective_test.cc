#include "ksobi/learn/kick_objective.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {
namespace {

using eval::EvalStatus;
using eval::Job;
using eval::MakeThreadBackend;

TEST(KickObjective, DecodesAndScoresLikeTheTask) {
  const std::string data = std::string(KSOBI_DATA_DIR) + "/skills/kick_short_left.json";
  const skill::Skill s = skill::LoadSkill(data);
  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  auto params = std::make_shared<const reduce::Parametrization>(
      reduce::Parametrization::Build(s, model->description(0), reduce::ReductionConfig{}));
  KickObjectiveConfig c;
  c.trials = 2;
  KickObjective obj(params, c);
  auto backend = MakeThreadBackend(
      obj.Factory([model] { return std::make_unique<sim::MujocoWorld>(model, 1); }), 2);
  std::vector<Job> jobs = {{params->initial(), 11}, {params->initial(), 12}};
  jobs.push_back({params->initial(), 13});
  jobs[2].x[0] = std::nan("");
  const auto r = backend->EvaluateBatch(jobs);
  // the same as evaluating the seed skill directly
  task::WorldFactory wf = [model] { return std::make_unique<sim::MujocoWorld>(model, 1); };
  const task::Evaluation direct =
      task::EvaluateSkill(wf, task::KickTask(c.task), c.fitness, s, task::SkillStartPose(s), 2, 11);
  EXPECT_EQ(r[0].status, EvalStatus::kOk);
  EXPECT_DOUBLE_EQ(r[0].fitness, direct.fitness);
  EXPECT_GT(r[0].fitness, 1.5);
  EXPECT_NE(r[0].fitness, r[1].fitness);
  EXPECT_EQ(r[2].status, EvalStatus::kFailed);
  EXPECT_NE(r[2].detail.find("is not a number"), std::string::npos) << r[2].detail;
}

}  // namespace
}  // namespace ksobi::learn
