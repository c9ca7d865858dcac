#include "ksobi/task/start_search.h"

#include <gtest/gtest.h>

#include "ksobi/common/error.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::task {
namespace {

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

TEST(StartSearch, FindsTheStartPoseAKickNeeds) {
  const auto model = sim::WorldModel::Create(sim::MakeScene(1));
  const WorldFactory wf = [model] { return std::make_unique<sim::MujocoWorld>(model, 1); };
  const skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  const StartPose right = SkillStartPose(s);
  StartPose far = right;
  far.dx -= 0.10;  // 10 cm too far behind the ball: the swing misses
  const KickTask task{KickTaskConfig{}};
  const FitnessConfig f;
  const Evaluation missed = EvaluateSkill(wf, task, f, s, far, 2, 5, 2);
  ASSERT_LT(missed.fitness, 1.0);

  StartSearchConfig c;
  c.dx_from = 0;
  c.dx_to = 0.12;
  c.dx_step = 0.02;
  c.dy = {0.0};
  c.trials = 2;
  const StartSearchResult r = SearchStartPose(wf, task, f, s, far, c, 5, 2);
  ASSERT_EQ(r.grid.size(), 7u);
  EXPECT_NEAR(r.grid[5].pose.dx, far.dx + 0.10, 1e-12);
  EXPECT_GT(r.best_fitness, 1.5);
  EXPECT_NEAR(r.best.dx, right.dx, 0.03);
  for (const auto& p : r.grid) EXPECT_LE(p.fitness, r.best_fitness);
  // the same seed gives the same search
  const StartSearchResult again = SearchStartPose(wf, task, f, s, far, c, 5, 1);
  EXPECT_EQ(again.best.dx, r.best.dx);
  EXPECT_EQ(again.best_fitness, r.best_fitness);
  EXPECT_NE(r.ToJson().find("\"grid\""), std::string::npos);
}

TEST(StartSearch, RejectsABadGrid) {
  StartSearchConfig c;
  c.dx_step = 0;
  EXPECT_NE(c.Validate(), "");
  c = {};
  c.dx_to = c.dx_from - 1;
  EXPECT_NE(c.Validate(), "");
  c = {};
  c.dy.clear();
  EXPECT_NE(c.Validate(), "");
  EXPECT_EQ(StartSearchConfig{}.Validate(), "");
}

}  // namespace
}  // namespace ksobi::task
