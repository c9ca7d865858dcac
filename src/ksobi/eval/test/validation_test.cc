#include "ksobi/eval/validation.h"
#include "ksobi/eval/run_problem.h"

#include <gtest/gtest.h>

#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::eval {
namespace {

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

struct Fixture : ::testing::Test {
  std::shared_ptr<const sim::WorldModel> model = sim::WorldModel::Create(sim::MakeScene(1));
  task::WorldFactory wf = [m = model] { return std::make_unique<sim::MujocoWorld>(m, 1); };
  task::KickTask task{task::KickTaskConfig{}};
  task::FitnessConfig initial;
  skill::Skill stand = skill::LoadSkill(Data("stand.json"));
  skill::Skill kick = skill::LoadSkill(Data("kick_short_left.json"));
  skill::Skill falls = [this] {
    skill::Skill s = stand;  // leaning far forward on the ankles topples the robot
    skill::Keyframe lean;
    lean.Set(robot::kLle5, -40);
    lean.Set(robot::kRle5, -40);
    lean.Set(robot::kLle3, 40);
    lean.Set(robot::kRle3, 40);
    lean.hold = 0.5;
    s.keyframes.push_back(lean);
    s.metadata[skill::kMetaStartPose] = "-0.5,0,0";
    return s;
  }();
};

TEST_F(Fixture, TheSafeOptionWithTheHighestFitnessIsChosen) {
  const ValidationChoice c =
      ChooseByValidation(wf, task, initial, {{"stand", stand}, {"kick", kick}}, 3, 9, 2, 0.05);
  ASSERT_EQ(c.results.size(), 2u);
  EXPECT_EQ(c.chosen, 1);
  EXPECT_TRUE(c.safe);
  EXPECT_GT(c.results[1].fitness, c.results[0].fitness);
  EXPECT_EQ(c.results[0].trials, 3);
  EXPECT_NE(c.ToJson(0.05, 9).find("\"chosen\": \"kick\""), std::string::npos);
}

TEST_F(Fixture, AnOptionThatFallsLosesToOneThatDoesNot) {
  const ValidationChoice c =
      ChooseByValidation(wf, task, initial, {{"falls", falls}, {"stand", stand}}, 2, 9, 2, 0.05);
  EXPECT_EQ(c.chosen, 1);
  EXPECT_DOUBLE_EQ(c.results[0].fall_rate, 1.0);
  EXPECT_DOUBLE_EQ(c.results[1].fall_rate, 0.0);
  // with only unsafe options, the one that fell least
  const ValidationChoice only =
      ChooseByValidation(wf, task, initial, {{"falls", falls}}, 2, 9, 1, 0.05);
  EXPECT_EQ(only.chosen, 0);
  EXPECT_FALSE(only.safe);
  EXPECT_EQ(ChooseByValidation(wf, task, initial, {}, 2, 9, 1, 0.05).chosen, -1);
}

}  // namespace
}  // namespace ksobi::eval

namespace ksobi::eval {
namespace {

TEST(RunMetadata, AFinalMeanKeepsNoInheritedRecord) {
  skill::Skill s = skill::LoadSkill(Data("kick_short_left.json"));
  BestCandidate b;
  b.fitness = 9.5;
  b.generation = 12;
  b.run_seed = 3;
  WriteBestMetadata(b, "initial", 2, &s);  // the seed's record, as a chosen best carries it
  s.metadata["chosen_from"] = "best";      // and the seed's validation label
  skill::Skill scored = s;
  WriteBestMetadata(b, "accuracy", 3, &scored);  // a new best candidate decoded from the seed
  EXPECT_EQ(scored.metadata.count("chosen_from"), 0u);
  EXPECT_EQ(scored.metadata.at("optimized_trials"), "3");
  MarkAsFinalMean("accuracy", 50, 4, &s);
  EXPECT_EQ(s.metadata.count("chosen_from"), 0u);
  EXPECT_EQ(s.metadata.count("optimized_fitness"), 0u);
  EXPECT_EQ(s.metadata.at("optimized_fitness_function"), "accuracy");
  EXPECT_EQ(s.metadata.at("optimized_generation"), "50");
  EXPECT_EQ(s.metadata.at("optimized_run_seed"), "4");
  EXPECT_NE(s.metadata.at("optimized_from").find("mean"), std::string::npos);
  // a best candidate decoded from a final mean is not a final mean
  skill::Skill from_mean = s;
  WriteBestMetadata(b, "kickoff", 3, &from_mean);
  EXPECT_EQ(from_mean.metadata.count("optimized_from"), 0u);
  EXPECT_EQ(from_mean.metadata.at("optimized_fitness"), "9.5");
  const std::string f = ::testing::TempDir() + "/mean_meta.json";
  skill::SaveSkills(f, {s});
  BestCandidate back;
  EXPECT_FALSE(ReadBestMetadata(f, &back));  // not a scored best candidate
}

}  // namespace
}  // namespace ksobi::eval
