// the kinematics per call: whole-body forward kinematics, the centre of mass from joint
// angles, the leg IK (all six joints; the yaw-pitch given; both legs with one yaw-pitch, as
// the walk calls it each cycle). Inputs cycle through 1024 poses prepared beforehand: random
// angles within the limits ("random"), or walk-like ones ("walk": knees bent, feet under the
// hips, both legs' yaw-pitch within 10 degrees of each other)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "ksobi/common/rng.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/leg_ik.h"

namespace {

using namespace ksobi;
using namespace ksobi::kinematics;

constexpr int kPoses = 1024;

struct Inputs {
  robot::NaoDescription robot;
  KinematicModel model;
  LegIk ik;
  std::vector<robot::JointArray<double>> q;
  std::vector<Pose> left, right;
  std::vector<double> yaw_pitch;  ///< deg, within 15 of the left leg's own
};

Inputs MakeInputs(int type, bool walk) {
  Inputs in{robot::MakeNao(type),
            KinematicModel(robot::MakeNao(type)),
            LegIk(robot::MakeNao(type)),
            {},
            {},
            {},
            {}};
  Rng rng(42);
  BodyPoses poses;
  for (int i = 0; i < kPoses; ++i) {
    robot::JointArray<double> q{};
    for (const auto& j : in.robot.joints) q[j.id] = rng.Uniform(j.min_deg, j.max_deg);
    if (walk) {
      for (int first : {robot::kLle1, robot::kRle1}) {
        const double roll = rng.Uniform(-8, 8);
        q[first + 1] = roll;
        q[first + 2] = rng.Uniform(15, 45);
        q[first + 3] = -rng.Uniform(30, 80);
        q[first + 4] = -(q[first + 2] + q[first + 3]) + rng.Uniform(-5, 5);  // sole near flat
        q[first + 5] = -roll + rng.Uniform(-3, 3);
      }
      q[robot::kLle1] = rng.Uniform(-20, 0);
      q[robot::kRle1] = std::clamp(q[robot::kLle1] + rng.Uniform(-10, 10), -90.0, 1.0);
    }
    ForwardKinematics(in.model, q, &poses);
    in.q.push_back(q);
    in.left.push_back(FootPose(in.model, poses, Side::kLeft));
    in.right.push_back(FootPose(in.model, poses, Side::kRight));
    in.yaw_pitch.push_back(std::clamp(q[robot::kLle1] + rng.Uniform(-15, 15), -90.0, 1.0));
  }
  return in;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Inputs in = MakeInputs(static_cast<int>(state.range(0)), false);
  BodyPoses poses;
  int i = 0;
  for (auto _ : state) {
    ForwardKinematics(in.model, in.q[i++ & (kPoses - 1)], &poses);
    benchmark::DoNotOptimize(poses.body.data());
  }
  state.counters["bodies"] = in.model.num_bodies();
}
BENCHMARK(BM_ForwardKinematics)->Arg(0)->Arg(4);

// forward kinematics and the mass-weighted sum: the centre of mass from angles
void BM_CenterOfMass(benchmark::State& state) {
  const Inputs in = MakeInputs(static_cast<int>(state.range(0)), false);
  int i = 0;
  for (auto _ : state) {
    const Vec3 com = CenterOfMass(in.model, in.q[i++ & (kPoses - 1)]);
    benchmark::DoNotOptimize(com.data());
  }
}
BENCHMARK(BM_CenterOfMass)->Arg(0)->Arg(4);

// range(0): 0 random, 1 walk
void BM_LegIkSolve(benchmark::State& state) {
  const Inputs in = MakeInputs(0, state.range(0) == 1);
  int i = 0, not_ok = 0;
  for (auto _ : state) {
    const LegIkResult r = in.ik.Solve(Side::kLeft, in.left[i++ & (kPoses - 1)]);
    not_ok += r.status != IkStatus::kOk;
    benchmark::DoNotOptimize(r.angles_deg.data());
  }
  state.counters["not_ok"] = benchmark::Counter(not_ok, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LegIkSolve)->ArgName("walk")->Arg(0)->Arg(1);

void BM_LegIkSolveWithYawPitch(benchmark::State& state) {
  const Inputs in = MakeInputs(0, state.range(0) == 1);
  int i = 0, not_ok = 0;
  for (auto _ : state) {
    const int k = i++ & (kPoses - 1);
    const LegIkResult r = in.ik.SolveWithYawPitch(Side::kLeft, in.left[k], in.yaw_pitch[k]);
    not_ok += r.status != IkStatus::kOk;
    benchmark::DoNotOptimize(r.angles_deg.data());
  }
  state.counters["not_ok"] = benchmark::Counter(not_ok, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LegIkSolveWithYawPitch)->ArgName("walk")->Arg(0)->Arg(1);

// one walk cycle's IK: both legs alone, then both with the mean yaw-pitch
void BM_LegIkSolveCoupled(benchmark::State& state) {
  const Inputs in = MakeInputs(0, state.range(0) == 1);
  int i = 0, not_ok = 0;
  for (auto _ : state) {
    const int k = i++ & (kPoses - 1);
    const LegPairResult r = in.ik.SolveCoupled(in.left[k], in.right[k]);
    not_ok += r.left.status != IkStatus::kOk || r.right.status != IkStatus::kOk;
    benchmark::DoNotOptimize(r.left.angles_deg.data());
    benchmark::DoNotOptimize(r.right.angles_deg.data());
  }
  state.counters["not_ok"] = benchmark::Counter(not_ok, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LegIkSolveCoupled)->ArgName("walk")->Arg(0)->Arg(1);

}  // namespace
