#include "ksobi/learn/getup_objective.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {
namespace {

using eval::EvalStatus;

behavior::GetupSkills Skills() {
  return behavior::LoadGetupSkills(std::string(KSOBI_DATA_DIR) + "/skills");
}

TEST(GetupObjective, MirrorsTheRightLimbs) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  GetupObjectiveConfig c;
  c.from = "front";
  const GetupObjective sym(Skills(), nao, c);
  c.symmetric = false;
  const GetupObjective all(Skills(), nao, c);
  EXPECT_LT(sym.size(), all.size());
  EXPECT_EQ(all.size(), all.parametrization().size());
  // a moved left hip pitch moves the right one the same way (pitch: same sign)
  std::vector<double> x = sym.Initial();
  const std::vector<std::string> names = sym.Names();
  int hip = -1;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind("lle3@", 0) == 0 && hip < 0) hip = static_cast<int>(i);
  ASSERT_GE(hip, 0);
  x[hip] -= 7;
  behavior::GetupSkills s;
  std::string error;
  ASSERT_TRUE(sym.Decode(x, &s, &error)) << error;
  bool checked = false;
  for (const skill::Keyframe& k : s.front.keyframes) {
    if (k.joints[robot::kLle3].mode == skill::TargetMode::kAbsolute &&
        k.joints[robot::kRle3].mode == skill::TargetMode::kAbsolute) {
      EXPECT_DOUBLE_EQ(k.joints[robot::kLle3].angle, k.joints[robot::kRle3].angle);
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
}

TEST(GetupObjective, SameParametersAndSeedSameFitnessNanFails) {
  const robot::NaoDescription nao = robot::MakeNao(0);
  GetupObjectiveConfig c;
  c.from = "back";
  c.trials = 1;
  const GetupObjective obj(Skills(), nao, c);
  const eval::WorkerFactory make = obj.Factory(sim::MakeWorldFactory(sim::MakeScene(1, 0)));
  const auto a = make(), b = make();
  const std::vector<double> x = obj.Initial();
  const eval::EvalResult r1 = a->Evaluate(x, 5);
  const eval::EvalResult r2 = b->Evaluate(x, 5);
  const eval::EvalResult r3 = a->Evaluate(x, 5);  // the same worker again: its world is reset
  EXPECT_EQ(r1.status, EvalStatus::kOk);
  EXPECT_GT(r1.fitness, 0);
  EXPECT_DOUBLE_EQ(r1.fitness, r2.fitness);
  EXPECT_DOUBLE_EQ(r1.fitness, r3.fitness);
  std::vector<double> bad = x;
  bad[0] = std::nan("");
  const eval::EvalResult r4 = a->Evaluate(bad, 5);
  EXPECT_EQ(r4.status, EvalStatus::kFailed);
  EXPECT_NE(r4.detail.find("is not a number"), std::string::npos) << r4.detail;
  // the fitness of the shipped skill is its trial's GetupFitness
  const behavior::GetupResult g =
      RunGetupTrial(*sim::MakeWorldFactory(sim::MakeScene(1, 0))(), Skills(),
                    behavior::FallState::kBack, c.trial, task::TrialSeed(5, 0));
  EXPECT_DOUBLE_EQ(r1.fitness, GetupFitness(g, c.trial));
}

TEST(GetupFitness, SuccessOutranksEveryFailure) {
  GetupTrialConfig c;
  behavior::GetupResult up;
  up.success = true;
  up.time_to_stand_s = c.seconds;  // the slowest success
  behavior::GetupResult near;
  near.best_upright_z = 1.0;  // stood up briefly, fell again
  near.min_tilt_deg = 0;
  EXPECT_GT(GetupFitness(up, c), GetupFitness(near, c));
  up.time_to_stand_s = 1;
  EXPECT_DOUBLE_EQ(GetupFitness(up, c), 10 + c.seconds - 1);
  behavior::GetupResult flat;
  EXPECT_LT(GetupFitness(flat, c), GetupFitness(near, c));
  flat.min_tilt_deg = NAN;
  EXPECT_GE(GetupFitness(flat, c), 0);
}

}  // namespace
}  // namespace ksobi::learn
