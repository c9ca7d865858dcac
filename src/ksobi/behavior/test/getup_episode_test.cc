// the get-up in the embedded world: a robot toppled onto its front, back and side
// (what the hand-written skills achieve today; see data/skills/getup_*.md)

#include "ksobi/behavior/fall/getup_episode.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::behavior {
namespace {

GetupResult Getup(FallState from, int type = 0, uint64_t seed = 1) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type), {}, seed)();
  const GetupSkills skills = LoadGetupSkills(std::string(KSOBI_DATA_DIR) + "/skills");
  GetupEpisodeConfig c;
  c.from = from;
  const GetupResult r = RunGetupEpisode(*world, 0, skills, c);
  std::printf("from %s: lying %s success %d time %.2f attempts %d end %d\n",
              std::string(FallStateName(from)).c_str(), std::string(FallStateName(r.lying)).c_str(),
              r.success, r.time_to_stand_s, r.attempts, r.standing_at_end);
  return r;
}

TEST(GetupEpisode, Front) {
  const GetupResult r = Getup(FallState::kFront);
  EXPECT_EQ(r.lying, FallState::kFront);
  EXPECT_GE(r.attempts, 1);
  EXPECT_FALSE(r.fault);
}
TEST(GetupEpisode, Back) {
  const GetupResult r = Getup(FallState::kBack);
  EXPECT_EQ(r.lying, FallState::kBack);
  EXPECT_GE(r.attempts, 1);
  EXPECT_FALSE(r.fault);
}
TEST(GetupEpisode, Side) {
  const GetupResult r = Getup(FallState::kLeft);
  EXPECT_EQ(r.lying, FallState::kLeft);
  EXPECT_GE(r.attempts, 1);
  EXPECT_FALSE(r.fault);
}

}  // namespace
}  // namespace ksobi::behavior
