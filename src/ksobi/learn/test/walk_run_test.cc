// the walk optimization: the objective decodes and scores like the course, refuses what does
// not decode, and a run stopped and resumed ends as the uninterrupted one, with its chosen set
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/learn/test/temp_dir.h"
#include "ksobi/learn/walk_objective.h"
#include "ksobi/learn/walk_run.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {
namespace {

namespace fs = std::filesystem;

const std::string kNormal = std::string(KSOBI_DATA_DIR) + "/walk/normal.json";

using testing::TempDir;

WalkObjectiveConfig ShortCourse() {
  WalkObjectiveConfig c;
  c.course = "short";
  c.trials = 1;
  c.keys = {"phase_s", "step_height_m", "sway_m", "max_step_forward_m"};
  return c;
}

TEST(WalkObjective, DecodesTheSeedScoresLikeTheCourseAndRefusesWhatDoesNotDecode) {
  const nlohmann::json seed = ParseJson(ReadFile(kNormal), kNormal);
  const WalkObjective obj(seed, 0, kNormal, ShortCourse());
  ASSERT_EQ(obj.size(), 4);
  const std::vector<double> x0 = obj.Initial();
  for (int i = 0; i < obj.size(); ++i) {
    EXPECT_GE(x0[i], obj.Lower()[i]);
    EXPECT_LE(x0[i], obj.Upper()[i]);
    EXPECT_GT(obj.Units()[i], 0);
  }
  behavior::WalkParams p;
  std::string error;
  ASSERT_TRUE(obj.Decode(x0, &p, &error)) << error;
  EXPECT_EQ(p.phase_s, obj.seed().phase_s);
  EXPECT_EQ(p.max_step_forward_m, obj.seed().max_step_forward_m);
  std::vector<double> x = x0;
  x[1] = std::nan("");
  EXPECT_FALSE(obj.Decode(x, &p, &error));
  EXPECT_NE(error.find("step_height_m"), std::string::npos) << error;
  EXPECT_FALSE(obj.Decode({0.2}, &p, &error));
  EXPECT_THROW(WalkSpace({"phase_s", "wings_m"}), InputError);

  // workers: the course's fitness for the seed, the same for the same trial seed, and a failed
  // evaluation (not a crash) for a NaN
  auto backend =
      eval::MakeThreadBackend(obj.Factory(sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)), 2);
  std::vector<eval::Job> jobs = {{x0, 21}, {x0, 21}, {x, 22}};
  const auto r = backend->EvaluateBatch(jobs);
  ASSERT_EQ(r[0].status, eval::EvalStatus::kOk) << r[0].detail;
  EXPECT_EQ(r[0].fitness, r[1].fitness);
  EXPECT_EQ(r[2].status, eval::EvalStatus::kFailed);
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  const behavior::CourseResult direct = behavior::RunWalkCourse(
      *world, 0, obj.seed(), obj.course(), obj.config().course_config, task::TrialSeed(21, 0));
  EXPECT_DOUBLE_EQ(r[0].fitness, direct.fitness);
  EXPECT_GT(r[0].fitness, 3.0);
}

TEST(WalkObjective, ACandidateScoredInSeveralWorldsGetsTheirMean) {
  const nlohmann::json seed = ParseJson(ReadFile(kNormal), kNormal);
  const WalkObjective obj(seed, 0, kNormal, ShortCourse());
  sim::SceneConfig heavy = sim::MakeScene(1, 0);  // heavier joints: the pre-calibration rotors
  heavy.physics.armature = 0.03;
  const sim::WorldFactory a = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1);
  const sim::WorldFactory b = sim::MakeWorldFactory(heavy, {}, 1);
  const std::vector<eval::Job> jobs = {{obj.Initial(), 31}};
  const double fa = eval::MakeThreadBackend(obj.Factory(a), 1)->EvaluateBatch(jobs)[0].fitness;
  const double fb = eval::MakeThreadBackend(obj.Factory(b), 1)->EvaluateBatch(jobs)[0].fitness;
  const auto both = eval::MakeThreadBackend(obj.Factory(std::vector<sim::WorldFactory>{a, b}), 1)
                        ->EvaluateBatch(jobs)[0];
  ASSERT_EQ(both.status, eval::EvalStatus::kOk) << both.detail;
  EXPECT_NE(fa, fb);
  EXPECT_DOUBLE_EQ(both.fitness, 0.5 * (fa + fb));
  // --also-embedded needs servers to be something else
  WalkRunConfig c;
  c.params = kNormal;
  c.also_embedded = true;
  EXPECT_NE(c.Validate().find("--also-embedded"), std::string::npos) << c.Validate();
  c.world.sims = {"simspark://127.0.0.1:3100"};
  EXPECT_EQ(c.Validate(), "");
}

WalkRunConfig SmallRun(int generations) {
  WalkRunConfig c;
  c.params = kNormal;
  c.objective = ShortCourse();
  c.optimize.population = 4;
  c.optimize.generations = generations;
  c.optimize.seed = 5;
  c.validate = 2;
  c.threads = 2;
  return c;
}

TEST(WalkRun, AStoppedRunResumedEndsAsTheUninterruptedOneAndChoosesASet) {
  TempDir whole, parts;
  const WalkRunResult a = RunWalkOptimization(SmallRun(2), whole.path, {});
  ASSERT_EQ(a.summary.generations, 2);
  ASSERT_TRUE(a.has_best());
  std::atomic<bool> stop{false};
  RunControl control;
  control.stop = &stop;
  control.progress = [&](const Progress& p) {
    if (p.stats.generation == 1) stop = true;
  };
  const WalkRunResult b = RunWalkOptimization(SmallRun(2), parts.path, control);
  EXPECT_TRUE(b.summary.interrupted);
  EXPECT_EQ(b.summary.generations, 1);
  EXPECT_TRUE(fs::exists(parts.path + "/seed_params.json"));
  const WalkRunResult c = ResumeWalkOptimization(parts.path, {}, {});
  EXPECT_FALSE(c.summary.interrupted);
  EXPECT_EQ(c.summary.generations, 2);
  EXPECT_EQ(c.summary.best_fitness, a.summary.best_fitness);
  EXPECT_EQ(c.summary.mean_x, a.summary.mean_x);
  EXPECT_EQ(ReadFile(parts.path + "/best.json"), ReadFile(whole.path + "/best.json"));
  EXPECT_THROW(RunWalkOptimization(SmallRun(2), parts.path, {}), InputError);

  // the best set is a walk parameter file with its provenance; the validation chose one
  const behavior::WalkParams best = behavior::LoadWalkParams(whole.path + "/best.json", 0);
  EXPECT_EQ(best.Validate(), "");
  const nlohmann::json best_json = ParseJson(ReadFile(whole.path + "/best.json"), "best.json");
  EXPECT_TRUE(best_json.contains("about"));
  EXPECT_TRUE(best_json.contains("types"));  // the seed's type overrides are kept
  ASSERT_TRUE(a.validation.has_value());
  EXPECT_TRUE(fs::exists(whole.path + "/chosen.json"));
  EXPECT_TRUE(fs::exists(whole.path + "/validation.json"));
  const nlohmann::json j = a.ToJson();
  for (const char* k : {"run_dir", "generations", "evaluations", "best_fitness", "best_params",
                        "seed", "parameters", "chosen_params", "chosen_from", "validation"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.at("parameters"), 4);
}

TEST(WalkRun, TheCourseFiguresOfASetCarryTheirKeys) {
  WalkEvalConfig c;
  c.params = kNormal;
  c.course = "short";
  c.trials = 2;
  c.threads = 2;
  const nlohmann::json j = EvaluateWalkCourse(c);
  EXPECT_EQ(j.at("trials"), 2);
  EXPECT_EQ(j.at("targets_total"), 6);
  EXPECT_GE(j.at("targets_reached").get<int>(), 4);
  EXPECT_EQ(j.at("fall_rate"), 0.0);
  EXPECT_EQ(j.at("seed"), 1);
  EXPECT_EQ(j.at("robot_type"), 0);
  c.params = "/nonexistent/walk.json";
  EXPECT_THROW(EvaluateWalkCourse(c), InputError);
}

}  // namespace
}  // namespace ksobi::learn
