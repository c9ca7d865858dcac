// keyframe sampling (observeSkill / sampleKeyframe) and plant-foot detection
#include "ksobi/sampling/sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/sim/mujoco/mujoco_world.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"

namespace ksobi::sampling {
namespace {

using robot::JointArray;

std::string Data(const std::string& f) { return std::string(KSOBI_DATA_DIR) + "/skills/" + f; }

// a teacher with known smooth trajectories: joint j follows a sine of its own
// amplitude, frequency and phase
class SineTeacher : public ObservationSource {
 public:
  explicit SineTeacher(int cycles, double step = 0.02) : cycles_(cycles), step_(step) {}
  static double Angle(int j, double t) {
    return 10.0 + j + (5.0 + j) * std::sin((1.0 + 0.3 * j) * t + 0.2 * j);
  }
  bool Next(Observation* out) override {
    if (i_ >= cycles_) return false;
    out->time = i_ * step_;
    out->num_joints = 22;
    for (int j = 0; j < 22; ++j) out->angles[j] = Angle(j, out->time);
    ++i_;
    return true;
  }
  std::string name() const override { return "sines"; }

 private:
  int cycles_, i_ = 0;
  double step_;
};

TEST(Sampler, EveryKthObservationBecomesAKeyframeWhoseTargetsAreTheObservedAngles) {
  JointArray<double> garbage;
  garbage.fill(123.0);  // the first keyframe must set every joint itself
  for (int k : {1, 3, 5}) {
    for (bool absolute : {false, true}) {
      SineTeacher teacher(100);
      SamplerConfig c;
      c.every = k;
      c.absolute = absolute;
      const SampleResult r = SampleSkill(teacher, c);
      const skill::Skill& s = r.skill;
      EXPECT_EQ(r.observations, 100);
      ASSERT_EQ(static_cast<int>(s.keyframes.size()), (100 + k - 1) / k) << k;
      const auto targets = skill::AccumulatedTargets(s, garbage);
      for (size_t m = 0; m < s.keyframes.size(); ++m) {
        const skill::Keyframe& f = s.keyframes[m];
        EXPECT_EQ(f.hold, k * 0.02);
        EXPECT_EQ(f.NumTargets(), 22);
        if (m == 0 || absolute)
          EXPECT_TRUE(f.IsAbsolute()) << m;
        else
          EXPECT_TRUE(f.IsRelative()) << m;
        const double t = static_cast<double>(m * k) * 0.02;
        for (int j = 0; j < 22; ++j) {
          ASSERT_TRUE(f.joints[j].scale.has_value());
          EXPECT_EQ(*f.joints[j].scale, 1.0);
          if (absolute || m == 0)
            EXPECT_EQ(targets[m][j], SineTeacher::Angle(j, t)) << k << " " << m << " " << j;
          else
            EXPECT_NEAR(targets[m][j], SineTeacher::Angle(j, t), 1e-9) << k << " " << m << " " << j;
        }
      }
      EXPECT_EQ(s.metadata.at("sampled_every"), std::to_string(k));
      EXPECT_EQ(s.metadata.at("source"), "sines");
      EXPECT_EQ(s.name, "sampled");
      EXPECT_NEAR(r.duration, 2.0, 1e-12);
    }
  }
}

TEST(Sampler, RelativeIncrementsAreAgainstThePreviousSampleNotThePreviousObservation) {
  SineTeacher teacher(10);
  SamplerConfig c;
  c.every = 3;
  const skill::Skill s = SampleSkill(teacher, c).skill;
  ASSERT_EQ(s.keyframes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.keyframes[2].joints[5].angle,
                   SineTeacher::Angle(5, 0.12) - SineTeacher::Angle(5, 0.06));
}

TEST(Sampler, RejectsBadInput) {
  SineTeacher none(0);
  EXPECT_THROW(SampleSkill(none), InputError);
  SineTeacher slow(10, 0.04);
  try {
    SampleSkill(slow);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "sines: observations are 0.04 s apart, but the sampler's cycle is 0.02 s");
  }
  SineTeacher ok(10);
  SamplerConfig c;
  c.every = 0;
  EXPECT_THROW(SampleSkill(ok, c), InputError);
}

// a synthetic kick: the kicking hip rests at 10 deg, winds back to -10 deg over 20..30,
// swings to 60 deg over 30..35, returns; the support foot is lifted over 5..15 and put
// down at 15 (loaded from then on)
class SyntheticKick : public ObservationSource {
 public:
  SyntheticKick(int leg, bool feet, bool lift_support, bool flicker = false)
      : leg_(leg), feet_(feet), lift_(lift_support), flicker_(flicker) {}
  bool Next(Observation* out) override {
    if (i_ >= 60) return false;
    const int i = i_++;
    *out = Observation{};
    out->time = i * 0.02;
    double hip = 10;
    if (i >= 20 && i < 30)
      hip = 10 - 2.0 * (i - 20);
    else if (i >= 30 && i < 35)
      hip = -10 + 14.0 * (i - 30);
    else if (i >= 35)
      hip = 60;
    out->angles[leg_ == 0 ? robot::kLle3 : robot::kRle3] = hip;
    out->angles[leg_ == 0 ? robot::kRle3 : robot::kLle3] =
        10 + 0.1 * std::sin(i);  // the support hip barely moves
    out->has_feet = feet_;
    const int support = 1 - leg_;
    const double w = 4.6071 * 9.81;
    const bool up = lift_ && i >= 5 && i < 15;
    if (lift_)
      out->foot_force[support] = up ? 0 : (i >= 15 ? w : w / 2);
    else
      out->foot_force[support] = i >= 13 ? w : w / 2 + 0.1 * i;
    // a real foot sensor: the weight shifts in over 15..16, and the force reads 0 for
    // single cycles (18, 27) while the foot stays down
    if (flicker_ && (i == 15 || i == 16)) out->foot_force[support] = 0.3 * w;
    if (flicker_ && (i == 18 || i == 27)) out->foot_force[support] = 0;
    out->foot_height[support] = up ? 0.05 : 0.01;
    out->foot_force[leg_] = std::max(0.0, w - out->foot_force[support]);
    out->foot_height[leg_] = i >= 20 ? 0.05 : 0.01;
    return true;
  }
  std::string name() const override { return "synthetic kick"; }

 private:
  int leg_;
  bool feet_, lift_, flicker_;
  int i_ = 0;
};

TEST(PlantDetection, SyntheticKickWithFootData) {
  for (int leg : {0, 1}) {
    SyntheticKick kick(leg, true, true);
    const SampleResult r = SampleSkill(kick);
    EXPECT_EQ(r.kicking_leg, leg);
    EXPECT_NEAR(r.swing_peak_speed, 700, 1e-9);
    // the swing's fast run starts at observation 31 (velocity 700 deg/s) -> start 30
    EXPECT_DOUBLE_EQ(r.swing_time, 30 * 0.02);
    EXPECT_EQ(r.kick_keyframe, 10);
    // the support foot lands at 15 -> sample 5
    EXPECT_EQ(r.plant_method, "landing");
    EXPECT_DOUBLE_EQ(r.plant_time, 15 * 0.02);
    EXPECT_EQ(r.plant_keyframe, 5);
    EXPECT_EQ(r.skill.metadata.at("plant_keyframe"), "5");
    EXPECT_EQ(r.skill.metadata.at("kick_keyframe"), "10");
    EXPECT_EQ(r.skill.metadata.at("kicking_leg"), leg == 0 ? "left" : "right");
  }
}

TEST(PlantDetection, SensorFlickersAfterTheLandingAreNotSteps) {
  SyntheticKick kick(0, true, true, true);
  const SampleResult r = SampleSkill(kick);
  EXPECT_EQ(r.plant_method, "landing");
  // loaded at 17, a flicker at 18, loaded 19..26: the first 5 loaded in a row start at 19
  // (the flicker at 27 is not the last step: that would put the plant at 28)
  EXPECT_DOUBLE_EQ(r.plant_time, 19 * 0.02);
  EXPECT_EQ(r.plant_keyframe, 6);
}

TEST(PlantDetection, SupportFootNeverUnloadedUsesTheFirstFullLoad) {
  SyntheticKick kick(0, true, false);
  const SampleResult r = SampleSkill(kick);
  EXPECT_EQ(r.plant_method, "load");
  // the support foot carries > 0.8 W from observation 13 on -> sample 4
  EXPECT_DOUBLE_EQ(r.plant_time, 13 * 0.02);
  EXPECT_EQ(r.plant_keyframe, 4);
}

TEST(PlantDetection, WithoutFootDataThePlantIsTheLastHipMinimumBeforeTheSwing) {
  SyntheticKick kick(1, false, true);
  const SampleResult r = SampleSkill(kick);
  EXPECT_EQ(r.kicking_leg, 1);
  EXPECT_EQ(r.plant_method, "wind-up");
  EXPECT_DOUBLE_EQ(r.plant_time, 30 * 0.02);  // the hip is lowest (-10) at 30
  EXPECT_EQ(r.plant_keyframe, 10);
  EXPECT_EQ(r.kick_keyframe, 10);
}

TEST(PlantDetection, NoSwingNoMetadata) {
  // a robot standing still
  class Still : public ObservationSource {
   public:
    bool Next(Observation* out) override {
      if (i_ >= 50) return false;
      *out = Observation{};
      out->time = 0.02 * i_++;
      return true;
    }
    std::string name() const override { return "still"; }

   private:
    int i_ = 0;
  } still;
  const SampleResult r = SampleSkill(still);
  EXPECT_EQ(r.kicking_leg, -1);
  EXPECT_EQ(r.plant_keyframe, -1);
  EXPECT_EQ(r.kick_keyframe, -1);
  EXPECT_EQ(r.skill.metadata.count("plant_keyframe"), 0u);
  SamplerConfig c;
  c.detect_plant = false;
  SyntheticKick kick(0, true, true);
  EXPECT_EQ(SampleSkill(kick, c).skill.metadata.count("kick_keyframe"), 0u);
}

struct World {
  World() : model(sim::WorldModel::Create(sim::MakeScene(1))), w(model, 1) {}
  std::shared_ptr<const sim::WorldModel> model;
  sim::MujocoWorld w;
  const robot::NaoDescription& nao() const { return model->description(0); }
};

TEST(LiveTeacher, KickShortLeftPlantAndKickKeyframes) {
  const skill::Skill kick = skill::LoadSkill(Data("kick_short_left.json"));
  double dx, dy, yaw;
  ASSERT_TRUE(skill::StartPoseOf(kick, &dx, &dy, &yaw));
  World t;
  LiveTeacher teacher(t.w, 0, t.nao(), kick, dx, dy, yaw);
  const SampleResult r = SampleSkill(teacher);
  EXPECT_FALSE(teacher.faulted());
  EXPECT_EQ(r.observations, static_cast<int>(std::lround(kick.Duration() / 0.02)) + 1);
  EXPECT_EQ(r.kicking_leg, 0);
  EXPECT_EQ(r.plant_method, "landing");
  EXPECT_GE(r.plant_keyframe, 0);
  EXPECT_LT(r.plant_keyframe, r.kick_keyframe);
  const int swing = std::stoi(kick.metadata.at(skill::kMetaKickKeyframe));
  double swing_start = 0;
  for (int i = 0; i < swing; ++i) swing_start += kick.keyframes[i].hold;
  EXPECT_NEAR(r.kick_keyframe * 3 * 0.02, swing_start, 0.2);
  // the plant lies after the skill's weight shift began
  double plant_start = 0;
  for (int i = 0; i < std::stoi(kick.metadata.at(skill::kMetaPlantKeyframe)); ++i)
    plant_start += kick.keyframes[i].hold;
  EXPECT_GE(r.plant_time, plant_start);
  EXPECT_EQ(r.skill.metadata.at("source"), "live teacher kick_short_left");
  EXPECT_EQ(r.skill.metadata.at("kicking_leg"), "left");
  // where the torso stood at the plant: behind the ball, at most a step from the start
  ASSERT_TRUE(r.has_plant_pose);
  EXPECT_LT(r.plant_dx, 0);
  EXPECT_NEAR(r.plant_dx, dx, 0.15);
  EXPECT_NEAR(r.plant_dy, dy, 0.15);
  EXPECT_NEAR(r.plant_yaw, yaw, 20);
}

TEST(LiveTeacher, MirroredKickKicksWithTheRightLeg) {
  const skill::Skill kick = skill::Mirror(skill::LoadSkill(Data("kick_short_left.json")));
  double dx, dy, yaw;
  ASSERT_TRUE(skill::StartPoseOf(kick, &dx, &dy, &yaw));
  World t;
  LiveTeacher teacher(t.w, 0, t.nao(), kick, dx, dy, yaw);
  const SampleResult r = SampleSkill(teacher);
  EXPECT_EQ(r.kicking_leg, 1);
  EXPECT_LT(r.plant_keyframe, r.kick_keyframe);
}

TEST(RoundTrip, RecordedRunSamplesLikeTheLiveTeacher) {
  const skill::Skill kick = skill::LoadSkill(Data("kick_short_left.json"));
  std::ostringstream csv;
  {
    World a;
    skill::RunOptions o;
    o.record = &csv;
    skill::RunSkill(a.w, 0, a.nao(), kick, o);
  }
  RecordingSource rec = RecordingSource::Parse(csv.str(), "run.csv");
  World b;
  double dx, dy, yaw;
  ASSERT_TRUE(skill::StartPoseOf(kick, &dx, &dy, &yaw));
  LiveTeacher live(b.w, 0, b.nao(), kick, dx, dy, yaw);
  const SampleResult from_rec = SampleSkill(rec);
  const SampleResult from_live = SampleSkill(live);
  EXPECT_EQ(from_rec.observations, from_live.observations);
  ASSERT_EQ(from_rec.skill.keyframes.size(), from_live.skill.keyframes.size());
  // runner.cc writes 10 significant digits, so the values agree to ~1e-8, not exactly
  double max_diff = 0;
  for (size_t m = 0; m < from_rec.skill.keyframes.size(); ++m) {
    const skill::Keyframe& x = from_rec.skill.keyframes[m];
    const skill::Keyframe& y = from_live.skill.keyframes[m];
    EXPECT_EQ(x.hold, y.hold);
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      EXPECT_EQ(x.joints[j].mode, y.joints[j].mode);
      EXPECT_EQ(x.joints[j].scale, y.joints[j].scale);
      max_diff = std::max(max_diff, std::abs(x.joints[j].angle - y.joints[j].angle));
    }
  }
  EXPECT_LT(max_diff, 1e-6);
  EXPECT_GT(max_diff, 0);  // documents that 10 digits are not enough for exact equality
  // the recording has no foot data: its plant comes from the hip wind-up, its swing is the same
  EXPECT_EQ(from_rec.plant_method, "wind-up");
  EXPECT_EQ(from_rec.kicking_leg, 0);
  EXPECT_EQ(from_rec.kick_keyframe, from_live.kick_keyframe);
  EXPECT_LT(from_rec.plant_keyframe, from_rec.kick_keyframe);
}

}  // namespace
}  // namespace ksobi::sampling
