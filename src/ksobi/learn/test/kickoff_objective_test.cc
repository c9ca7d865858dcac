#include "ksobi/learn/kickoff_objective.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {
namespace {

struct Fixture {
  Fixture() {
    const std::string d = std::string(KSOBI_DATA_DIR) + "/skills/";
    model = sim::WorldModel::Create(task::KickoffScene(nullptr));
    const auto& nao = model->description(0);
    toucher = std::make_shared<const reduce::Parametrization>(
        reduce::Parametrization::Build(skill::LoadSkill(d + "toucher.json"), nao, {}));
    reduce::ReductionConfig rc;
    rc.last_keyframe = 28;  // the kick keyframe + 10: the recovery frozen
    kicker = std::make_shared<const reduce::Parametrization>(
        reduce::Parametrization::Build(skill::LoadSkill(d + "learned_kick.json"), nao, rc));
  }
  // the two players' embedded worlds
  sim::WorldFactory Worlds() const {
    return [m = model] { return std::make_unique<sim::MujocoWorld>(m, 1); };
  }
  std::shared_ptr<const sim::WorldModel> model;
  std::shared_ptr<const reduce::Parametrization> toucher, kicker;
};

TEST(KickoffObjective, ConcatenatesBothParametrizationsAndTheDelay) {
  Fixture f;
  KickoffObjectiveConfig c;
  c.delay0 = 0.5;
  const KickoffObjective o(f.toucher, f.kicker, c);
  ASSERT_EQ(o.size(), f.toucher->size() + f.kicker->size() + 1);
  const auto x = o.Initial();
  EXPECT_EQ(x.back(), 0.5);
  EXPECT_EQ(o.Upper().back(), 3.0);
  KickoffCandidate cand;
  std::string error;
  ASSERT_TRUE(o.Decode(x, &cand, &error)) << error;
  EXPECT_EQ(cand.toucher.keyframes.size(), f.toucher->seed().keyframes.size());
  EXPECT_EQ(cand.kicker.keyframes.size(), f.kicker->seed().keyframes.size());
  EXPECT_DOUBLE_EQ(cand.kicker_delay, 0.5);
  EXPECT_DOUBLE_EQ(cand.toucher_start.dy, f.toucher->seed_start()[1]);
  // units: the toucher's scaled by toucher_step, the kicker's as they are, 0.1 s for the delay
  KickoffObjectiveConfig small = c;
  small.toucher_step = 0.1;
  const auto u1 = o.Units(), u01 = KickoffObjective(f.toucher, f.kicker, small).Units();
  ASSERT_EQ(u1.size(), x.size());
  EXPECT_DOUBLE_EQ(u01[0], 0.1 * u1[0]);
  EXPECT_DOUBLE_EQ(u01[f.toucher->size()], u1[f.toucher->size()]);
  EXPECT_DOUBLE_EQ(u01.back(), 0.1);
  small.toucher_step = 0;
  EXPECT_THROW(KickoffObjective(f.toucher, f.kicker, small), InputError);
  std::vector<double> bad = x;
  bad.pop_back();
  EXPECT_FALSE(o.Decode(bad, &cand, &error));
  bad = x;
  bad[0] = std::nan("");
  EXPECT_FALSE(o.Decode(bad, &cand, &error));
  EXPECT_NE(error.find("not a number"), std::string::npos);
}

TEST(KickoffObjective, AFixedToucherIsNotPartOfTheParameters) {
  Fixture f;
  KickoffObjectiveConfig c;
  c.optimize_toucher = false;
  c.delay0 = -2.0;
  c.delay_min = -3.0;
  const KickoffObjective o(f.toucher, f.kicker, c);
  ASSERT_EQ(o.size(), f.kicker->size() + 1);
  EXPECT_EQ(o.toucher_size(), 0);
  const auto x = o.Initial();
  ASSERT_EQ(static_cast<int>(x.size()), o.size());
  EXPECT_EQ(o.Lower().size(), x.size());
  EXPECT_EQ(o.Upper().size(), x.size());
  EXPECT_EQ(o.Units().size(), x.size());
  EXPECT_EQ(x.front(), f.kicker->initial().front());
  EXPECT_EQ(x.back(), -2.0);
  EXPECT_EQ(o.Lower().back(), -3.0);
  // any x decodes to the toucher's start values
  skill::Skill toucher0;
  double st[3];
  std::string error;
  ASSERT_TRUE(f.toucher->Decode(f.toucher->initial(), &toucher0, st, &error)) << error;
  std::vector<double> moved = x;
  for (double& v : moved) v += 0.5;
  KickoffCandidate cand;
  ASSERT_TRUE(o.Decode(moved, &cand, &error)) << error;
  EXPECT_EQ(cand.toucher.keyframes, toucher0.keyframes);
  EXPECT_DOUBLE_EQ(cand.toucher_start.dx, st[0]);
  EXPECT_DOUBLE_EQ(cand.kicker_delay, -1.5);
  // ... while the kicker moved with x
  KickoffCandidate at0;
  ASSERT_TRUE(o.Decode(x, &at0, &error)) << error;
  EXPECT_NE(cand.kicker.keyframes, at0.kicker.keyframes);
}

TEST(KickoffObjective, WorkerIsDeterministicAndRunResumes) {
  Fixture f;
  KickoffObjectiveConfig c;
  const KickoffObjective o(f.toucher, f.kicker, c);
  auto w = o.Factory(f.Worlds())();
  const eval::EvalResult a = w->Evaluate(o.Initial(), 3), b = w->Evaluate(o.Initial(), 3);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_TRUE(a.fitness == -1.0 || a.fitness >= 100.0);

  const std::string dir = ::testing::TempDir() + "/kickoff_run";
  std::filesystem::remove_all(dir);
  auto backend = eval::MakeSerialBackend(o.Factory(f.Worlds()));
  eval::OptimizeConfig oc;
  oc.population = 4;
  oc.generations = 1;
  EXPECT_EQ(eval::OptimizationRun::Start(o, *backend, oc, dir)->Run().generations, 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.json"));
  oc.generations = 2;
  const bool had_best = std::filesystem::exists(dir + "/best_kicker.json");
  eval::BestCandidate rec;
  EXPECT_EQ(o.LoadBest(dir, &rec), had_best);
  auto resumed = eval::OptimizationRun::Resume(o, *backend, oc, dir);
  EXPECT_EQ(resumed->Run().generations, 2);
  EXPECT_THROW(eval::OptimizationRun::Start(o, *backend, oc, dir), InputError);
}

}  // namespace
}  // namespace ksobi::learn
