// the get-up in the embedded world: a robot toppled onto its front, back and side, and a
// standing robot pushed (what the shipped skills achieve: data/skills/getup_*.md)

#include "ksobi/behavior/fall/getup_episode.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

GetupSkills Skills() { return LoadGetupSkills(std::string(KSOBI_DATA_DIR) + "/skills"); }

GetupResult Getup(FallState from, int type, uint64_t noise_seed = 0) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type), {}, 1)();
  GetupEpisodeConfig c;
  c.from = from;
  c.noise_seed = noise_seed;
  const GetupResult r = RunGetupEpisode(*world, 0, Skills(), c);
  std::printf(
      "type %d from %s: lying %s success %d time %.2f attempts %d max z %.3f min tilt %.1f\n", type,
      std::string(FallStateName(from)).c_str(), std::string(FallStateName(r.lying)).c_str(),
      r.success, r.time_to_stand_s, r.attempts, r.max_torso_z, r.min_tilt_deg);
  return r;
}

// what every get-up does today: the detector names the side, a skill starts and lifts the
// torso well off the ground (lying, its centre is 0.05-0.08 m high)
void ExpectGetupStarted(const GetupResult& r, FallState from) {
  EXPECT_EQ(r.lying, from);
  EXPECT_GE(r.attempts, 1);
  EXPECT_GT(r.max_torso_z, 0.12);
  EXPECT_FALSE(r.fault) << r.fault_what;
}

TEST(GetupEpisode, FrontType0) {
  ExpectGetupStarted(Getup(FallState::kFront, 0), FallState::kFront);
}
TEST(GetupEpisode, BackType0) { ExpectGetupStarted(Getup(FallState::kBack, 0), FallState::kBack); }
TEST(GetupEpisode, SideType0) { ExpectGetupStarted(Getup(FallState::kLeft, 0), FallState::kLeft); }
TEST(GetupEpisode, FrontType3) {
  ExpectGetupStarted(Getup(FallState::kFront, 3), FallState::kFront);
}
TEST(GetupEpisode, BackType3) { ExpectGetupStarted(Getup(FallState::kBack, 3), FallState::kBack); }
TEST(GetupEpisode, SideType3) {
  ExpectGetupStarted(Getup(FallState::kRight, 3), FallState::kRight);
}

TEST(GetupEpisode, SeededFallVariationsDiffer) {
  const GetupResult a = Getup(FallState::kBack, 0, 11), b = Getup(FallState::kBack, 0, 11);
  const GetupResult c = Getup(FallState::kBack, 0, 12);
  EXPECT_DOUBLE_EQ(a.min_tilt_deg, b.min_tilt_deg);
  EXPECT_DOUBLE_EQ(a.max_torso_z, b.max_torso_z);
  EXPECT_NE(a.max_torso_z, c.max_torso_z);
}

// the front get-up stands (data/skills/getup_front.md: about 90 % of varied falls for types
// 0, 2 and 4): at least 4 of 5 seeded falls, each within 5 s
void ExpectFrontGetups(int type) {
  int ok = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const GetupResult r = Getup(FallState::kFront, type, seed);
    EXPECT_FALSE(r.fault) << r.fault_what;
    if (r.success) {
      ++ok;
      EXPECT_LT(r.time_to_stand_s, 5);
      EXPECT_TRUE(r.standing_at_end);
    }
  }
  EXPECT_GE(ok, 4) << "type " << type;
}
TEST(GetupEpisode, GetsUpFromTheFrontType0) { ExpectFrontGetups(0); }
TEST(GetupEpisode, GetsUpFromTheFrontType2) { ExpectFrontGetups(2); }

// issue 19's goal from the back and the sides, not met yet by the shipped back skill
// (data/skills/getup_back.md): enable when `ksobi getup evaluate --from back` reports it standing
TEST(GetupEpisode, DISABLED_GetsUpFromTheBackAndSideWithin5s) {
  for (int type : {0, 2}) {
    for (FallState from : {FallState::kBack, FallState::kLeft}) {
      const GetupResult r = Getup(from, type);
      EXPECT_TRUE(r.success);
      EXPECT_LT(r.time_to_stand_s, 5);
    }
  }
}

PushResult Push(double dv, double dir_deg) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, 0), {}, 1)();
  PushEpisodeConfig c;
  const double a = dir_deg * M_PI / 180;
  c.dv = Vec3(dv * std::cos(a), dv * std::sin(a), 0);
  return RunPushEpisode(*world, 0, Skills(), c);
}

TEST(PushEpisode, ASmallPushIsWithstood) {
  const PushResult r = Push(0.1, 0);
  EXPECT_TRUE(r.pushed);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.getup.success);
  EXPECT_DOUBLE_EQ(r.getup.time_to_stand_s, 0);
  EXPECT_EQ(r.getup.attempts, 0);
}

TEST(PushEpisode, AHardPushTopplesItAndTheGetupStarts) {
  const PushResult fwd = Push(1.0, 0), back = Push(1.0, 180);
  EXPECT_TRUE(fwd.fell);
  EXPECT_EQ(fwd.getup.lying, FallState::kFront);
  EXPECT_GE(fwd.getup.attempts, 1);
  // face down the front get-up brings it back to a stand
  EXPECT_TRUE(fwd.getup.success);
  EXPECT_LT(fwd.getup.time_to_stand_s, 5);
  EXPECT_TRUE(back.fell);
  EXPECT_EQ(back.getup.lying, FallState::kBack);
  EXPECT_GE(back.getup.attempts, 1);
}

}  // namespace
}  // namespace ksobi::behavior
