// the approach's per-call costs: one Stabilizer::Solve (the thesis's equations on a pose,
// dynamic and momentum, one and two feet on the ground; a cycle of the kick's double support
// calls it once) and PlantStep::Begin (the whole IK plant planned and checked: about 85
// cycles of both legs' IK, once per approach). Inputs cycle through 256 poses near the walk's
// standing pose and CoM goals within 3 cm.
#include <benchmark/benchmark.h>

#include <vector>

#include "ksobi/behavior/approach/plant_step.h"
#include "ksobi/behavior/approach/stabilizer.h"
#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/common/rng.h"

namespace {

using namespace ksobi;
using namespace ksobi::behavior;
using kinematics::Side;

constexpr int kPoses = 256;

struct Inputs {
  robot::NaoDescription robot = robot::MakeNao(0);
  std::vector<robot::JointArray<double>> q;
  std::vector<Vec2> goal;
};

const Inputs& Poses() {
  static const Inputs in = [] {
    Inputs in;
    const WalkEngine e(in.robot, WalkParams{});
    const kinematics::KinematicModel km(in.robot);
    Rng rng(7);
    for (int i = 0; i < kPoses; ++i) {
      robot::JointArray<double> q = e.standing_pose();
      for (int j = robot::kLle1; j <= robot::kRle6; ++j) q[j] += rng.Uniform(-3, 3);
      in.q.push_back(q);
      in.goal.push_back(ComInSole(km, q, Side::kRight).head<2>() +
                        Vec2(rng.Uniform(-0.03, 0.03), rng.Uniform(-0.03, 0.03)));
    }
    return in;
  }();
  return in;
}

void BM_StabilizerSolve(benchmark::State& state) {
  const Inputs& in = Poses();
  const auto mode = state.range(0) ? StabilizeMode::kMomentum : StabilizeMode::kDynamic;
  const bool both = state.range(1) != 0;
  StabilizeConfig c;
  c.ankle_threshold_m = 0;  // the ankles always: the equations' full cost
  Stabilizer st(in.robot, Side::kRight, mode, c);
  robot::JointArray<double> off{};
  int i = 0;
  for (auto _ : state) {
    const StabilizeStep s =
        st.Solve(in.q[i], both, in.goal[i], Vec2(0.002, 0), Vec2(0.05, 0.01), &off);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % kPoses;
  }
}
BENCHMARK(BM_StabilizerSolve)
    ->ArgNames({"momentum", "double_support"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1});

void BM_PlantStepBegin(benchmark::State& state) {
  const Inputs& in = Poses();
  PlantStep step(in.robot, Side::kRight, PlantStepConfig{});
  const kinematics::KinematicModel km(in.robot);
  int i = 0;
  for (auto _ : state) {
    kinematics::BodyPoses poses;
    kinematics::ForwardKinematics(km, in.q[i], &poses);
    const kinematics::Pose g = kinematics::FootPose(km, poses, Side::kLeft).Inverse();
    const kinematics::Pose target =
        Flat(g * kinematics::FootPose(km, poses, Side::kRight)) * YawPose(0.02, 0.08, -0.1);
    kinematics::Pose torso_end = target * YawPose(-0.05, -0.03, 0);
    torso_end.position.z() = g.position.z() + 0.02;
    const PlantCheck c = step.Begin(in.q[i], target, torso_end, in.q[i]);
    benchmark::DoNotOptimize(c);
    i = (i + 1) % kPoses;
  }
}
BENCHMARK(BM_PlantStepBegin);

}  // namespace
