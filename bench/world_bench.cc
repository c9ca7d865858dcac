// one agent cycle of the embedded world, for 1 and 22 robots
#include <benchmark/benchmark.h>

#include "ksobi/sim/mujoco/mujoco_world.h"

namespace {

void BM_WorldCycle(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto model = ksobi::sim::WorldModel::Create(ksobi::sim::MakeScene(n));
  ksobi::sim::MujocoWorld w(model, 1);
  for (int r = 0; r < n; ++r) {
    w.SetJointAngles(r, model->description(r).StandingPose());
    w.PlaceRobot(r, -13.0 + 1.2 * (r % 11), -6.0 + 1.2 * (r / 11), 0);
  }
  for (auto _ : state) {
    for (int r = 0; r < n; ++r) {
      const auto pose = model->description(r).StandingPose();
      const auto& p = w.perception(r);
      for (int j = 0; j < w.num_joints(r); ++j)
        w.SetJointVelocity(r, j, 0.15 * (pose[j] - p.joint_deg[j]));
    }
    w.Step();
  }
  state.counters["cycles_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldCycle)->Arg(1)->Arg(22)->Unit(benchmark::kMicrosecond);

}  // namespace
