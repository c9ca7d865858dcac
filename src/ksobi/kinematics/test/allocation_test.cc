// Forward kinematics, the centre of mass and the leg IK do not allocate (style: hot loops do
// not allocate; the walk calls them every cycle): operator new is replaced for this test
// binary and counts inside the measured window only. Not available under AddressSanitizer,
// which owns the allocator.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "ksobi/common/rng.h"
#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/leg_ik.h"
#include "test_util.h"

#if defined(__SANITIZE_ADDRESS__)
#define KSOBI_COUNT_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KSOBI_COUNT_NEW 0
#endif
#endif
#ifndef KSOBI_COUNT_NEW
#define KSOBI_COUNT_NEW 1
#endif

#if KSOBI_COUNT_NEW
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};
}  // namespace

// operator new and delete are malloc and free here, so they match
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace ksobi::kinematics {
namespace {

#if KSOBI_COUNT_NEW
TEST(Allocation, KinematicsCallsDoNotAllocate) {
  const auto d = robot::MakeNao(4);
  const KinematicModel m(d);
  const LegIk ik(d);
  Rng rng(1);
  // inputs prepared outside the window
  std::vector<robot::JointArray<double>> qs;
  for (int i = 0; i < 100; ++i) qs.push_back(testing::RandomAngles(d, rng));
  BodyPoses poses;
  double sink = 0;
  g_news = 0;
  g_counting = true;
  for (const auto& q : qs) {
    ForwardKinematics(m, q, &poses);
    sink += CenterOfMass(m, poses).x() + CenterOfMass(m, q).y();
    const Pose l = FootPose(m, poses, Side::kLeft), r = FootPose(m, poses, Side::kRight);
    const LegPairResult both = ik.SolveCoupled(l, r);
    sink += both.left.angles_deg[3] + ik.Solve(Side::kRight, r).angles_deg[2];
    sink += ik.SolveWithYawPitch(Side::kLeft, l, -20).position_error;
  }
  g_counting = false;
  EXPECT_EQ(g_news.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}
#else
TEST(Allocation, NotCountedUnderAddressSanitizer) { GTEST_SKIP() << "ASan owns operator new"; }
#endif

}  // namespace
}  // namespace ksobi::kinematics
