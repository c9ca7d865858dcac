#include "ksobi/learn/getup_objective.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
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

TEST(GetupObjective, TheSideSkillIsTheLeftsAndTheTrialsAlternateSides) {
  EXPECT_EQ(TrialSide("side", 0), behavior::FallState::kLeft);
  EXPECT_EQ(TrialSide("side", 1), behavior::FallState::kRight);
  EXPECT_EQ(TrialSide("back", 1), behavior::FallState::kBack);
  EXPECT_EQ(TrialSide("right", 0), behavior::FallState::kRight);
  using FS = behavior::FallState;
  EXPECT_EQ(ParseTrialSides("front,back,side"),
            (std::vector<FS>{FS::kFront, FS::kBack, FS::kLeft, FS::kRight}));
  EXPECT_EQ(TrialSide("front,back", 3), FS::kBack);
  EXPECT_THROW(ParseTrialSides("front,,back"), InputError);
  EXPECT_THROW(ParseTrialSides(""), InputError);
  try {
    ParseTrialSides("front,up", "--trial-sides");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--trial-sides"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'up'"), std::string::npos) << e.what();
  }
  GetupObjectiveConfig c;
  c.from = "side";
  EXPECT_EQ(c.Validate(), "");
  EXPECT_EQ(c.side(), behavior::FallState::kLeft);
  c.from = "sideways";
  EXPECT_NE(c.Validate(), "");
  c.from = "side";
  c.trial_sides = "front,lying";
  EXPECT_NE(c.Validate().find("lying"), std::string::npos) << c.Validate();
  c.trial_sides = "side,front";
  c.symmetric = false;
  const behavior::GetupSkills seeds = Skills();
  const GetupObjective obj(seeds, robot::MakeNao(0), c);
  EXPECT_EQ(obj.sides(), (std::vector<FS>{FS::kLeft, FS::kRight, FS::kFront}));
  std::vector<double> x = obj.Initial();
  const std::vector<std::string> names = obj.Names();
  int arm = -1;  // the first left shoulder roll
  for (size_t i = 0; i < names.size() && arm < 0; ++i)
    if (names[i].rfind("lae2@", 0) == 0) arm = static_cast<int>(i);
  ASSERT_GE(arm, 0);
  x[arm] -= 4;
  behavior::GetupSkills s;
  std::string error;
  ASSERT_TRUE(obj.Decode(x, &s, &error)) << error;
  // the side skill changed (left and mirrored right), the others did not
  const skill::Skill& left = s.For(behavior::FallState::kLeft);
  const skill::Skill& right = s.For(behavior::FallState::kRight);
  double moved = 0;
  for (size_t k = 0; k < left.keyframes.size(); ++k) {
    const skill::JointTarget& l = left.keyframes[k].joints[robot::kLae2];
    const skill::JointTarget& r = right.keyframes[k].joints[robot::kRae2];
    if (l.mode != skill::TargetMode::kAbsolute) continue;
    moved = std::max(
        moved,
        std::abs(l.angle -
                 seeds.For(behavior::FallState::kLeft).keyframes[k].joints[robot::kLae2].angle));
    EXPECT_DOUBLE_EQ(r.angle, -l.angle);
  }
  EXPECT_NEAR(moved, 4, 1e-9);
  EXPECT_EQ(s.back.keyframes.size(), seeds.back.keyframes.size());
  EXPECT_EQ(s.back.keyframes[0].joints[robot::kLae2].angle,
            seeds.back.keyframes[0].joints[robot::kLae2].angle);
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
  near.longest_stand_s = 0.99 * c.stand_hold_s;
  near.max_face_down = 1;
  EXPECT_GT(GetupFitness(up, c), GetupFitness(near, c));
  up.time_to_stand_s = 1;
  EXPECT_DOUBLE_EQ(GetupFitness(up, c), 10 + c.seconds - 1);
  behavior::GetupResult flat;
  EXPECT_LT(GetupFitness(flat, c), GetupFitness(near, c));
  behavior::GetupResult rolled = flat;  // from the back onto the front, not up yet
  rolled.max_face_down = 1;
  EXPECT_GT(GetupFitness(rolled, c), GetupFitness(flat, c));
  flat.min_tilt_deg = NAN;
  EXPECT_GE(GetupFitness(flat, c), 0);
}

}  // namespace
}  // namespace ksobi::learn
