// the example skills of data/skills on the embedded simulation
#include <gtest/gtest.h>

#include <cmath>

#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"

namespace ksobi::skill {
namespace {

using namespace robot;

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

struct World {
  explicit World(int type = 0)
      : model(sim::WorldModel::Create(sim::MakeScene(1, type))), w(model, 1) {}
  std::shared_ptr<const sim::WorldModel> model;
  sim::MujocoWorld w;
  const NaoDescription& nao() const { return model->description(0); }
  void Drive(KeyframeExecutor& ex) {
    JointArray<double> cmd{};
    ex.Cycle(w.perception(0).joint_deg, &cmd);
    for (int j = 0; j < w.num_joints(0); ++j) w.SetJointVelocity(0, j, cmd[j]);
    w.Step();
  }
};

TEST(SkillSim, StandKeepsTheRobotUprightFor10Seconds) {
  for (const char* f : {"stand.json", "stand.skl", "stand.xml"}) {
    const Skill s = LoadSkill(Data(f));
    World t;
    t.w.PlaceRobot(0, -1, 2, 0);
    KeyframeExecutor ex(t.nao());
    ex.Start(s, t.w.perception(0).joint_deg);
    double min_z = 1, max_tilt = 0;
    for (int i = 0; i < 500; ++i) {
      t.Drive(ex);
      if (i > 50) {
        min_z = std::min(min_z, t.w.perception(0).torso_pos.z());
        max_tilt = std::max(max_tilt, sim::TiltDeg(t.w.perception(0).torso_rot));
      }
    }
    EXPECT_FALSE(t.w.fault().active) << f;
    EXPECT_GT(min_z, 0.37) << f;
    EXPECT_LT(max_tilt, 5) << f;
  }
}

TEST(SkillSim, CrouchReachesItsTargetsWithinOneDegreeWithinOneSecond) {
  const Skill s = LoadSkill(Data("crouch.json"));
  World t;
  t.w.SetJointAngles(0, t.nao().StandingPose());
  t.w.PlaceRobot(0, -1, 2, 0);
  KeyframeExecutor hold(t.nao());
  hold.SetTargets(t.nao().StandingPose());
  for (int i = 0; i < 25; ++i) t.Drive(hold);
  KeyframeExecutor ex(t.nao());
  ex.Start(s, t.w.perception(0).joint_deg);
  for (int i = 0; i < 50; ++i) t.Drive(ex);  // 1 s
  const auto targets = AccumulatedTargets(s, t.nao().StandingPose()).back();
  for (int j : {kLle3, kLle4, kLle5, kRle3, kRle4, kRle5, kLae1, kRae1}) {
    EXPECT_NEAR(t.w.perception(0).joint_deg[j], targets[j], 1.0) << EffectorName(j);
  }
  EXPECT_LT(t.w.perception(0).torso_pos.z(), 0.36);  // it really crouched
}

TEST(SkillSim, ShortKickMovesTheBallForwardAndItsMirrorToTheMirroredSide) {
  const Skill kick = LoadSkill(Data("kick_short_left.json"));
  World a, b;
  const RunResult left = RunSkill(a.w, 0, a.nao(), kick);
  const RunResult right = RunSkill(b.w, 0, b.nao(), Mirror(kick));
  EXPECT_FALSE(left.fell);
  EXPECT_FALSE(right.fell);
  EXPECT_GT(left.ball.x(), 1.5);
  EXPECT_GT(left.ball.y(), 0.05);  // a left-foot kick drifts left
  EXPECT_NEAR(right.ball.x(), left.ball.x(), 0.1);
  EXPECT_NEAR(right.ball.y(), -left.ball.y(), 0.05);
}

TEST(SkillSim, TheThreeFormatsOfTheExamplesHoldTheSameTargets) {
  for (const char* base : {"stand", "crouch", "kick_short_left"}) {
    const Skill j = LoadSkill(Data(std::string(base) + ".json"));
    const Skill k =
        LoadSkill(Data(std::string(base) + ".skl"), "", {Data("kick_short_left_params.txt")});
    const Skill x = LoadSkill(Data(std::string(base) + ".xml"));
    ASSERT_EQ(j.keyframes.size(), k.keyframes.size()) << base;
    ASSERT_EQ(j.keyframes.size(), x.keyframes.size()) << base;
    const auto tj = AccumulatedTargets(j, {}), tk = AccumulatedTargets(k, {}),
               tx = AccumulatedTargets(x, {});
    for (size_t i = 0; i < tj.size(); ++i) {
      EXPECT_NEAR(j.keyframes[i].hold, k.keyframes[i].hold, 1e-12) << base << " keyframe " << i;
      EXPECT_NEAR(j.keyframes[i].hold, x.keyframes[i].hold, 1e-12) << base << " keyframe " << i;
      for (int q = 0; q < kNumBaseJoints; ++q) {
        EXPECT_NEAR(tj[i][q], tk[i][q], 1e-9)
            << base << " keyframe " << i << " " << EffectorName(q);
        EXPECT_NEAR(tj[i][q], tx[i][q], 1e-9)
            << base << " keyframe " << i << " " << EffectorName(q);
      }
    }
  }
}

TEST(SkillSim, SlotKickRunsOnTheSlotExecutor) {
  const Skill x = LoadSkill(Data("kick_short_left.xml"));
  World t;
  RunOptions o;
  o.executor = ExecutorKind::kSlot;
  const RunResult r = RunSkill(t.w, 0, t.nao(), x, o);
  EXPECT_FALSE(r.fault);
  EXPECT_GT(r.duration, x.Duration() - 0.05);
}

}  // namespace
}  // namespace ksobi::skill
