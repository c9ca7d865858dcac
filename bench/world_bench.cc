// one agent cycle of the embedded world, for 1 and 22 robots, without and with the robots'
// cameras (SceneConfig::vision); one camera's See alone
#include <benchmark/benchmark.h>

#include "ksobi/common/rng.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/sim/vision.h"

namespace {

void BM_WorldCycle(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ksobi::sim::SceneConfig scene = ksobi::sim::MakeScene(n);
  scene.vision = state.range(1) != 0;
  const auto model = ksobi::sim::WorldModel::Create(scene);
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
BENCHMARK(BM_WorldCycle)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({22, 0})
    ->Args({22, 1})
    ->ArgNames({"robots", "vision"})
    ->Unit(benchmark::kMicrosecond);

// one camera's See in the middle of the field facing a goal: the landmarks, the ball, 5 parts
// of each of `robots` robots and the lines (what the world does per robot every 3rd cycle)
void BM_SeeOneCamera(benchmark::State& state) {
  using namespace ksobi;
  const int n = static_cast<int>(state.range(0));
  sim::Camera cam;
  cam.pos = Vec3(0, 0, 0.5);
  cam.rot = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitZ()));
  Rng rng(1);
  std::vector<Vec3> parts;
  for (int r = 0; r < 5 * n; ++r) parts.emplace_back(1.0 + 0.5 * r, 0.1 * (r % 7), 0.3);
  sim::Vision v;
  for (auto _ : state) {
    v.Clear();
    Polar pol;
    for (const sim::Landmark& l : sim::Landmarks())
      if (sim::SeePoint(cam, l.pos, rng, &pol)) v.landmarks.push_back({std::string(l.name), pol});
    if (sim::SeePoint(cam, Vec3(2, 0, 0.04), rng, &pol)) v.ball = pol;
    for (const Vec3& p : parts)
      if (sim::SeePoint(cam, p, rng, &pol)) v.landmarks.push_back({"head", pol});
    sim::SeeLines(cam, rng, &v.lines);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_SeeOneCamera)->Arg(1)->Arg(22)->ArgNames({"robots"});

}  // namespace
