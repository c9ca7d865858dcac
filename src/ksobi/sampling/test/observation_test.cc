// observation sources: recordings (parsing and errors), self-observation, live teacher, foot data
#include "ksobi/sampling/observation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "ksobi/common/error.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"

namespace ksobi::sampling {
namespace {

using robot::JointArray;

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

// header: time, then the 22 joints named by `name`, then `extra`
std::string Header(std::string_view (*name)(int), const std::string& extra = "", int skip = -1) {
  std::string h = "time";
  for (int j = 0; j < 22; ++j) {
    if (j != skip) h.append(",").append(name(j));
  }
  return h + extra + "\n";
}

// a row: time, then joint j = base + j
std::string Row(const std::string& time, double base, const std::string& extra = "",
                int skip = -1) {
  std::string r = time;
  for (int j = 0; j < 22; ++j) {
    if (j != skip) r.append(",").append(std::to_string(base + j));
  }
  return r + extra + "\n";
}

std::string ErrorOf(const std::string& text) {
  try {
    RecordingSource::Parse(text, "f.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Recording, ParsesPerceptorNamesWithExtraColumnsIgnored) {
  const std::string text = Header(robot::PerceptorName, ",he1_target,comment") +
                           Row("5", 0, ",99,x") + Row("5.02", 1, ",99,y") +
                           Row("5.04", 2.5, ",99,z");
  RecordingSource r = RecordingSource::Parse(text, "a.csv");
  ASSERT_EQ(r.observations().size(), 3u);
  Observation o;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(r.Next(&o));
    EXPECT_NEAR(o.time, 0.02 * i, 1e-12);  // relative to the first row
    EXPECT_EQ(o.num_joints, 22);
    EXPECT_FALSE(o.has_feet);
    const double base = i == 2 ? 2.5 : i;
    for (int j = 0; j < 22; ++j) EXPECT_EQ(o.angles[j], base + j);
  }
  EXPECT_FALSE(r.Next(&o));
  EXPECT_EQ(r.name(), "recording a.csv");
  r.Rewind();
  EXPECT_TRUE(r.Next(&o));
}

TEST(Recording, ParsesEffectorNamesInAnyOrderWithFootColumnsAndCrlf) {
  // columns reversed, foot columns in front, Windows line ends, a blank line
  std::string h = "lf_force,rf_force,lf_height,rf_height";
  for (int j = 21; j >= 0; --j) h.append(",").append(robot::EffectorName(j));
  h += ",time\r\n";
  std::string text = h;
  for (int i = 0; i < 3; ++i) {
    std::string r = std::to_string(10 * i) + ",20,0.01,0.05";
    for (int j = 21; j >= 0; --j) r.append(",").append(std::to_string(-j - i));
    text += r + "," + std::to_string(0.02 * i) + "\r\n";
    if (i == 0) text += "\r\n";
  }
  RecordingSource r = RecordingSource::Parse(text, "b.csv");
  ASSERT_EQ(r.observations().size(), 3u);
  const Observation& o = r.observations()[2];
  EXPECT_TRUE(o.has_feet);
  EXPECT_EQ(o.foot_force[sim::kLeftFoot], 20);
  EXPECT_EQ(o.foot_force[sim::kRightFoot], 20);
  EXPECT_EQ(o.foot_height[sim::kLeftFoot], 0.01);
  EXPECT_EQ(o.foot_height[sim::kRightFoot], 0.05);
  EXPECT_EQ(r.observations()[1].foot_force[0], 10);
  for (int j = 0; j < 22; ++j) EXPECT_EQ(o.angles[j], -j - 2);
}

TEST(Recording, ToeColumnsAreRequiredOnlyFor24Joints) {
  const std::string text = Header(robot::PerceptorName) + Row("0", 0) + Row("0.02", 0);
  EXPECT_NO_THROW(RecordingSource::Parse(text, "f.csv", 22));
  try {
    RecordingSource::Parse(text, "f.csv", 24);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.csv:1: missing joint columns: llj7 (lle7), rlj7 (rle7)");
  }
}

TEST(Recording, MalformedRecordingsGiveClearErrors) {
  const std::string h = Header(robot::PerceptorName);
  EXPECT_EQ(ErrorOf(""), "f.csv: empty file (expected a header row and data rows)");
  EXPECT_EQ(ErrorOf("\n  \n"), "f.csv: empty file (expected a header row and data rows)");
  EXPECT_EQ(ErrorOf(h), "f.csv:1: no data rows after the header");
  // no time column
  EXPECT_EQ(ErrorOf(Header(robot::PerceptorName).substr(5) + Row("0", 0).substr(2)),
            "f.csv:1: no time column (a column named \"time\" is required)");
  // missing joints, named
  {
    std::string text = "time";
    for (int j = 0; j < 22; ++j) {
      if (j != robot::kHe2 && j != robot::kRle6) text += "," + std::string(robot::PerceptorName(j));
    }
    text += "\n0";
    for (int j = 0; j < 20; ++j) text += ",0";
    EXPECT_EQ(ErrorOf(text + "\n"), "f.csv:1: missing joint columns: hj2 (he2), rlj6 (rle6)");
  }
  // two names for one joint
  EXPECT_EQ(ErrorOf("time,he1," + Header(robot::PerceptorName).substr(5) + Row("0", 0, ",0")),
            "f.csv:1: columns \"he1\" and \"hj1\" both name joint he1");
  // foot columns not all four
  EXPECT_EQ(ErrorOf(Header(robot::PerceptorName, ",lf_force") + Row("0", 0, ",1")),
            "f.csv:1: foot columns come all four together; missing rf_force, lf_height, rf_height");
  // non-monotonic time (blank lines keep their numbers)
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + "\n" + Row("0.02", 0) + Row("0.02", 0)),
            "f.csv:5: time 0.02 is not after the previous row's 0.02");
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + Row("0.02", 0) + Row("0.01", 0)),
            "f.csv:4: time 0.01 is not after the previous row's 0.02");
  // a gap
  EXPECT_EQ(
      ErrorOf(h + Row("0", 0) + Row("0.02", 0) + Row("0.04", 0) + Row("0.1", 0) + Row("0.12", 0)),
      "f.csv:5: gap: time step 0.06 s is more than 1.5 x the median step 0.02 s");
  // NaN, infinity, garbage, empty fields
  std::string bad = Row("0.02", 0);
  bad.replace(bad.find(',') + 1, 8, "nan");  // first joint "0.000000" -> "nan"
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + bad), "f.csv:3: column hj1: \"nan\" is not a finite number");
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + Row("0.02", 0, "", 0).insert(4, ",inf")),
            "f.csv:3: column hj1: \"inf\" is not a finite number");
  EXPECT_EQ(ErrorOf(h + Row("0.0x", 0)), "f.csv:2: column time: \"0.0x\" is not a finite number");
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + Row("0.02", 0, "", 0).insert(4, ",")),
            "f.csv:3: column hj1: \"\" is not a finite number");
  // wrong number of fields
  EXPECT_EQ(ErrorOf(h + Row("0", 0) + Row("0.02", 0, "", 3)), "f.csv:3: 22 fields, expected 23");
  EXPECT_EQ(ErrorOf(h + Row("0", 0, ",1")), "f.csv:2: 24 fields, expected 23");
}

TEST(Recording, ReadsAFileAndReportsAMissingOne) {
  const std::string path = ::testing::TempDir() + "ksobi_sampling_rec.csv";
  {
    std::ofstream f(path);
    f << Header(robot::EffectorName) << Row("0", 1) << Row("0.02", 2);
  }
  RecordingSource r(path);
  EXPECT_EQ(r.observations().size(), 2u);
  EXPECT_EQ(r.observations()[1].angles[robot::kRle6], 23);
  std::remove(path.c_str());
  try {
    RecordingSource missing(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the recording");
  }
}

struct World {
  World() : model(sim::WorldModel::Create(sim::MakeScene(1))), w(model, 1) {}
  std::shared_ptr<const sim::WorldModel> model;
  sim::MujocoWorld w;
  const robot::NaoDescription& nao() const { return model->description(0); }
};

TEST(SelfObservation, YieldsThePerceivedAnglesOfTheDrivenRobot) {
  World t;
  t.w.SetJointAngles(0, t.nao().StandingPose());
  t.w.PlaceRobot(0, -1, 1, 30);
  std::vector<JointArray<double>> perceived;
  std::vector<double> times;
  int calls = 0;
  SelfObservation self(t.w, 0, [&](const sim::Perception& p, JointArray<double>* cmd) {
    ++calls;
    if (perceived.size() == 25) return false;
    perceived.push_back(p.joint_deg);
    times.push_back(p.time);
    cmd->fill(0);
    (*cmd)[robot::kHe1] = 1.0;  // turn the head at 1 rad/s
    return true;
  });
  std::vector<Observation> obs;
  for (Observation o; self.Next(&o);) obs.push_back(o);
  Observation o;
  EXPECT_FALSE(self.Next(&o));
  EXPECT_EQ(calls, 26);  // not asked again once over
  ASSERT_EQ(obs.size(), 25u);
  for (size_t i = 0; i < obs.size(); ++i) {
    EXPECT_EQ(obs[i].angles, perceived[i]) << i;
    EXPECT_NEAR(obs[i].time, times[i] - times[0], 1e-12);
    EXPECT_NEAR(obs[i].time, 0.02 * static_cast<double>(i), 1e-12);
    EXPECT_TRUE(obs[i].has_feet);
  }
  // it really moved: ~0.46 s at 57 deg/s, less the one-cycle latency
  EXPECT_GT(obs.back().angles[robot::kHe1] - obs.front().angles[robot::kHe1], 20.0);
  EXPECT_EQ(self.name(), "self-observation");
}

TEST(FootData, StandingFeetAreDownAndCarryTheWeight) {
  for (double heading : {0.0, 90.0, -135.0}) {
    World t;
    t.w.SetJointAngles(0, t.nao().StandingPose());
    t.w.PlaceRobot(0, 2, -1, heading);
    for (int i = 0; i < 50; ++i) t.w.Step();
    double force[2], height[2];
    FootData(t.nao(), t.w.perception(0), force, height);
    const double weight = t.nao().TotalMass() * 9.81;
    EXPECT_NEAR(force[0] + force[1], weight, 0.05 * weight) << heading;
    EXPECT_NEAR(force[0], force[1], 0.1 * weight) << heading;
    for (int side = 0; side < 2; ++side)
      EXPECT_NEAR(height[side], 0.01, 0.003) << heading;  // half the 0.02 m sole
  }
}

TEST(LiveTeacher, ObservesTheKickWithTheSwingFootUpAndTheSupportFootDown) {
  const skill::Skill kick = skill::LoadSkill(Data("kick_short_left.json"));
  double dx, dy, yaw;
  ASSERT_TRUE(skill::StartPoseOf(kick, &dx, &dy, &yaw));
  World t;
  LiveTeacher teacher(t.w, 0, t.nao(), kick, dx, dy, yaw);
  EXPECT_EQ(teacher.name(), "live teacher kick_short_left");
  std::vector<Observation> obs;
  for (Observation o; teacher.Next(&o);) obs.push_back(o);
  ASSERT_EQ(obs.size(), 152u);  // 3.02 s of keyframes, every cycle
  EXPECT_EQ(obs[0].time, 0);
  EXPECT_NEAR(obs.back().time, 151 * 0.02, 1e-9);
  // the first observation is the start pose of keyframe 0
  EXPECT_NEAR(obs[0].angles[robot::kLle4], -30, 0.5);
  double left_max = 0, right_max_in_swing = 0;
  for (const Observation& o : obs) {
    left_max = std::max(left_max, o.foot_height[sim::kLeftFoot]);
    if (o.time > 1.2 && o.time < 1.4)
      right_max_in_swing = std::max(right_max_in_swing, o.foot_height[sim::kRightFoot]);
  }
  EXPECT_GT(left_max, 0.06);
  EXPECT_LT(right_max_in_swing, 0.02);
  EXPECT_FALSE(teacher.faulted());
}

TEST(LiveTeacher, RunsSlotSkillsWithTheSlotExecutorAndRejectsInvalidSkills) {
  const skill::Skill kick = skill::LoadSkill(Data("kick_short_left.json"));
  World t;
  LiveTeacher slot(t.w, 0, t.nao(), kick, -0.17, -0.055, 0, 0.5, true);
  int n = 0;
  for (Observation o; slot.Next(&o);) ++n;
  EXPECT_NEAR(n, 151, 1);
  skill::Skill bad = kick;
  bad.keyframes[0].hold = -1;
  World u;
  EXPECT_THROW(LiveTeacher(u.w, 0, u.nao(), bad, 0, 0, 0), InputError);
}

}  // namespace
}  // namespace ksobi::sampling
