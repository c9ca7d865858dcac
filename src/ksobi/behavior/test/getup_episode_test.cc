// the get-up in the embedded world: a robot toppled onto its front, back and side, and a
// standing robot pushed (what the shipped skills achieve: data/skills/getup_*.md)

#include "ksobi/behavior/fall/getup_episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "ksobi/robot/joints.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {
namespace {

GetupSkills Skills(int type = 0) {
  return LoadGetupSkills(std::string(KSOBI_DATA_DIR) + "/skills", type);
}

GetupResult Getup(FallState from, int type, uint64_t noise_seed = 0) {
  const auto world = sim::MakeWorldFactory(sim::MakeScene(1, type), {}, 1)();
  GetupEpisodeConfig c;
  c.from = from;
  c.noise_seed = noise_seed;
  const GetupResult r = RunGetupEpisode(*world, 0, Skills(type), c);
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

TEST(GetupSkills, TheRightSideRunsTheLeftSidesSkillMirrored) {
  const GetupSkills s = Skills();
  const skill::Skill& left = s.For(FallState::kLeft);
  const skill::Skill& right = s.For(FallState::kRight);
  ASSERT_FALSE(left.keyframes.empty());
  ASSERT_EQ(left.keyframes.size(), right.keyframes.size());
  const skill::Skill mirrored = skill::Mirror(left);
  for (size_t k = 0; k < left.keyframes.size(); ++k) {
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      EXPECT_EQ(right.keyframes[k].joints[j].angle, mirrored.keyframes[k].joints[j].angle);
      EXPECT_EQ(right.keyframes[k].joints[j].mode, mirrored.keyframes[k].joints[j].mode);
    }
  }
  EXPECT_EQ(GetupSkillFor(s, FallState::kStanding), nullptr);
  EXPECT_EQ(GetupSkillFor(s, FallState::kFront), &s.front);
  EXPECT_THROW(s.For(FallState::kStanding), std::logic_error);
}

TEST(GetupSkills, WithoutASideSkillTheSidesUseTheBacksSkill) {
  const std::string dir = ::testing::TempDir() + "/getup_no_side";
  std::filesystem::create_directories(dir);
  const std::string from = std::string(KSOBI_DATA_DIR) + "/skills/";
  for (const char* f : {"getup_front.json", "getup_back.json"})
    std::filesystem::copy_file(from + f, dir + "/" + f,
                               std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir + "/getup_side.json");
  const GetupSkills s = LoadGetupSkills(dir);
  ASSERT_EQ(s.For(FallState::kLeft).keyframes.size(), s.back.keyframes.size());
  EXPECT_EQ(s.For(FallState::kLeft).keyframes[0].joints[robot::kLae2].angle,
            s.back.keyframes[0].joints[robot::kLae2].angle);
}

TEST(GetupSkills, ATypesOwnFileComesFirst) {
  const std::string dir = ::testing::TempDir() + "/getup_per_type";
  std::filesystem::create_directories(dir + "/type3");
  const std::string from = std::string(KSOBI_DATA_DIR) + "/skills/";
  for (const char* f : {"getup_front.json", "getup_back.json", "getup_side.json"})
    std::filesystem::copy_file(from + f, dir + "/" + f,
                               std::filesystem::copy_options::overwrite_existing);
  skill::Skill own = skill::LoadSkill(from + "getup_back.json");
  own.keyframes.resize(2);
  skill::SaveSkills(dir + "/type3/getup_back.json", {own});
  EXPECT_EQ(GetupSkillFile(dir, "getup_back", 3), dir + "/type3/getup_back.json");
  EXPECT_EQ(GetupSkillFile(dir, "getup_back", 2), dir + "/getup_back.json");
  EXPECT_EQ(GetupSkillFile(dir, "getup_kneel", 3), "");
  EXPECT_EQ(LoadGetupSkills(dir, 3).back.keyframes.size(), 2u);
  EXPECT_GT(LoadGetupSkills(dir, 2).back.keyframes.size(), 2u);
}

TEST(GetupTrace, TheCsvRowHasAColumnForEveryHeaderName) {
  robot::JointArray<double> q{};
  q[0] = 12.5;
  GetupTraceRow row;
  row.t = 0.4;
  row.detected = FallState::kBack;
  row.acc = Vec3(0.5, 9.7, 0.1);
  row.measured = &q;
  row.target = &q;
  const std::string head = GetupTraceCsvHeader(), line = GetupTraceCsvRow(3, row);
  ASSERT_EQ(head.back(), '\n');
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(head.begin(), head.end(), ','), std::count(line.begin(), line.end(), ','));
  EXPECT_EQ(line.rfind("3,0.40,back,", 0), 0u) << line;
  EXPECT_NE(line.find(",0.50,9.70,0.10,"), std::string::npos) << line;
  EXPECT_NE(line.find(",12.5,"), std::string::npos) << line;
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

// the front get-up stands (docs/getup.md: 97-100 % of 100 varied falls for types 0, 2 and
// 4): at least 4 of 5 seeded falls, each within 5 s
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

// from the back and the sides (docs/getup.md: 96-100 % of 100 varied falls for types 0, 1, 2
// and 4): at least 4 of 5 seeded falls onto each side stand within 5 s
void ExpectBackAndSideGetups(int type) {
  for (FallState from : {FallState::kBack, FallState::kLeft, FallState::kRight}) {
    int ok = 0;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const GetupResult r = Getup(from, type, seed);
      EXPECT_FALSE(r.fault) << r.fault_what;
      EXPECT_TRUE(r.toppled);
      if (r.success) {
        ++ok;
        EXPECT_LT(r.time_to_stand_s, 5);
        EXPECT_TRUE(r.standing_at_end);
      }
    }
    EXPECT_GE(ok, 4) << FallStateName(from) << ", type " << type;
  }
}
TEST(GetupEpisode, GetsUpFromTheBackAndTheSidesType0) { ExpectBackAndSideGetups(0); }
TEST(GetupEpisode, GetsUpFromTheBackAndTheSidesType4) { ExpectBackAndSideGetups(4); }
// type 1 with its own front get-up (data/skills/type1/getup_front.json)
TEST(GetupEpisode, GetsUpFromTheBackAndTheSidesType1) { ExpectBackAndSideGetups(1); }
TEST(GetupEpisode, GetsUpFromTheFrontType1) { ExpectFrontGetups(1); }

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
