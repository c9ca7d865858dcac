#include "ksobi/reduce/parametrization.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/format.h"
#include "ksobi/common/rng.h"

namespace ksobi::reduce {
namespace {

using robot::kHe1;
using robot::kLae1;
using robot::kLle3;
using robot::kRle3;
using robot::kRle4;
using skill::Keyframe;
using skill::Skill;
using skill::TargetMode;

const robot::NaoDescription& Nao() {
  static const robot::NaoDescription nao = robot::MakeNao(0);
  return nao;
}

double Mid(int j) { return (Nao().joints[j].min_deg + Nao().joints[j].max_deg) / 2; }

// 10 keyframes x 22 joints, all absolute, plant keyframe 3 (metadata). Every joint steps by
// 2 deg over keyframes 0..3 and is constant (change 0) over 3..9, except lle3 and rle4 which
// change by 5 deg every keyframe. All values are exact in binary.
Skill CountSkill() {
  Skill s;
  s.name = "counts";
  s.metadata[skill::kMetaPlantKeyframe] = "3";
  for (int k = 0; k < 10; ++k) {
    Keyframe kf;
    kf.hold = 0.04 + 0.01 * k;
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      double v = Mid(j) - 2.0 * std::max(0, 3 - k);
      if (j == kLle3 || j == kRle4) v = Mid(j) + 5.0 * (k - 5);
      kf.Set(j, v, 1.0);
    }
    s.keyframes.push_back(kf);
  }
  return s;
}

// the same motion written thesis-style: the first keyframe absolute, the others relative
Skill ToRelative(const Skill& a) {
  Skill r = a;
  const auto acc = skill::AccumulatedTargets(a, Nao().StandingPose());
  for (size_t k = 1; k < a.keyframes.size(); ++k) {
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      if (a.keyframes[k].joints[j].mode == TargetMode::kNone) continue;
      r.keyframes[k].joints[j].mode = TargetMode::kRelative;
      r.keyframes[k].joints[j].angle = acc[k][j] - acc[k - 1][j];
    }
  }
  return r;
}

// random trajectories with inexact decimals; mode: 0 absolute, 1 relative, 2 mixed with gaps
Skill RandomSkill(uint64_t seed, int mode) {
  Rng rng(seed);
  Skill s;
  s.name = "random" + std::to_string(mode);
  s.metadata[skill::kMetaStartPose] = "-0.19,0.03,7.5";
  s.metadata[skill::kMetaPlantKeyframe] = "4";
  robot::JointArray<double> cur = Nao().StandingPose();
  for (int k = 0; k < 15; ++k) {
    Keyframe kf;
    kf.hold = rng.Uniform(0.02, 0.3);
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      const auto& spec = Nao().joints[j];
      // slow joints sometimes (fusable), fast otherwise; increments are arbitrary decimals
      double d = rng.Uniform() < 0.4 ? rng.Uniform(-0.3, 0.3) : rng.Uniform(-4, 4);
      if (cur[j] + d < spec.min_deg + 1 || cur[j] + d > spec.max_deg - 1) d = -d;
      int m = mode == 0 || k == 0 ? 0 : 1;
      if (mode == 2 && k > 0) {
        const double u = rng.Uniform();
        m = u < 0.2 ? -1 : (u < 0.6 ? 0 : 1);
      }
      if (m == 0) {
        const double target =
            k == 0 ? rng.Uniform(spec.min_deg + 10, spec.max_deg - 10) : cur[j] + d;
        kf.Set(j, target, rng.Uniform() < 0.5 ? std::optional<double>(0.7) : std::nullopt);
        cur[j] = target;
      }
      if (m == 1) {
        kf.Increment(j, d);
        cur[j] += d;
      }
    }
    s.keyframes.push_back(kf);
  }
  return s;
}

int IndexOf(const Parametrization& p, const std::string& name) {
  for (int i = 0; i < p.size(); ++i) {
    if (p.parameters()[i].name == name) return i;
  }
  return -1;
}

std::string ThrownMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

// (1) decoding the seed's own values gives the seed back, bit for bit
TEST(Parametrization, LastKeyframeAfterKickFreezesTheRecovery) {
  skill::Skill s;
  s.keyframes.resize(30);
  EXPECT_EQ(LastKeyframeAfterKick(s, 10), -1);  // no kick keyframe: no limit
  s.metadata[skill::kMetaKickKeyframe] = "18";
  EXPECT_EQ(LastKeyframeAfterKick(s, 10), 28);
  EXPECT_EQ(LastKeyframeAfterKick(s, 11), 29);
  EXPECT_EQ(LastKeyframeAfterKick(s, 12), -1);  // past the last keyframe: no limit
}

TEST(Parametrization, DecodeOfInitialIsTheSeed) {
  ReductionConfig with_holds;
  with_holds.optimize_holds = true;
  const std::vector<Skill> seeds = {CountSkill(), ToRelative(CountSkill()), RandomSkill(1, 0),
                                    RandomSkill(2, 1), RandomSkill(3, 2)};
  for (const Skill& seed : seeds) {
    for (const ReductionConfig& config : {ReductionConfig{}, with_holds}) {
      const Parametrization p = Parametrization::Build(seed, Nao(), config);
      Skill out;
      double start[3] = {1, 1, 1};
      std::string error;
      int clamped = -1;
      ASSERT_TRUE(p.Decode(p.initial(), &out, start, &error, &clamped)) << error;
      EXPECT_TRUE(out == seed) << seed.name;
      EXPECT_EQ(clamped, 0);
      EXPECT_EQ(start[0], p.seed_start()[0]);
      EXPECT_EQ(start[2], p.seed_start()[2]);
    }
  }
  // the relative and mixed seeds really exercise relative slots, with increments that a
  // difference of accumulated targets would not give back exactly
  const Skill relative = RandomSkill(2, 1);
  EXPECT_TRUE(relative.keyframes[5].IsRelative());
  const auto acc = skill::AccumulatedTargets(relative, Nao().StandingPose());
  int inexact = 0;
  for (size_t k = 1; k < acc.size(); ++k) {
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      inexact += acc[k][j] - acc[k - 1][j] != relative.keyframes[k].joints[j].angle;
    }
  }
  EXPECT_GT(inexact, 0);
  const Skill mixed = RandomSkill(3, 2);
  EXPECT_FALSE(mixed.keyframes[5].IsRelative());
  EXPECT_FALSE(mixed.keyframes[5].IsAbsolute());
}

TEST(Parametrization, UnitsAreDegreesCentimetresAndTenMilliseconds) {
  ReductionConfig with_holds;
  with_holds.optimize_holds = true;
  const Parametrization p = Parametrization::Build(CountSkill(), Nao(), with_holds);
  const std::vector<double> u = p.units();
  ASSERT_EQ(static_cast<int>(u.size()), p.size());
  int holds = 0, starts = 0;
  for (int i = 0; i < p.size(); ++i) {
    const Parameter::Kind k = p.parameters()[i].kind;
    const bool small = k == Parameter::Kind::kHold || k == Parameter::Kind::kStartX ||
                       k == Parameter::Kind::kStartY;
    EXPECT_EQ(u[i], small ? 0.01 : 1.0) << i;
    holds += k == Parameter::Kind::kHold;
    starts += k == Parameter::Kind::kStartX || k == Parameter::Kind::kStartY;
  }
  EXPECT_GT(holds, 0);
  EXPECT_EQ(starts, 2);
}

// (2) each heuristic removes exactly the computed number of slots
TEST(Parametrization, CountsOfEachHeuristic) {
  const Skill seed = CountSkill();
  auto summary = [&](const ReductionConfig& c) {
    return Parametrization::Build(seed, Nao(), c).summary();
  };

  // 20 head slots, 20 x 3 before the plant, 18 constant joints fused over 7 keyframes, 2 x 7
  // changing
  ReductionSummary s = summary({});
  EXPECT_EQ(s.total_angles, 220);
  EXPECT_EQ(s.removed_missing, 0);
  EXPECT_EQ(s.removed_head, 20);
  EXPECT_EQ(s.removed_before_plant, 60);
  EXPECT_EQ(s.removed_fused, 108);
  EXPECT_EQ(s.angle_params, 32);
  EXPECT_EQ(s.start_params, 3);
  EXPECT_EQ(s.total_params(), 35);

  ReductionConfig c;
  c.freeze_head = false;  // the head is constant from keyframe 3 on too
  s = summary(c);
  EXPECT_EQ(s.removed_head, 0);
  EXPECT_EQ(s.removed_before_plant, 66);
  EXPECT_EQ(s.removed_fused, 120);
  EXPECT_EQ(s.angle_params, 34);

  c = {};
  c.drop_before_plant = false;  // keyframes 0, 1, 2 and the run 3..9 for the constant joints
  s = summary(c);
  EXPECT_EQ(s.removed_before_plant, 0);
  EXPECT_EQ(s.removed_fused, 108);
  EXPECT_EQ(s.angle_params, 18 * 4 + 2 * 10);

  c = {};
  c.fuse = false;
  s = summary(c);
  EXPECT_EQ(s.removed_fused, 0);
  EXPECT_EQ(s.angle_params, 140);

  c = {};
  c.freeze_head = c.fuse = c.drop_before_plant = false;
  EXPECT_EQ(summary(c).angle_params, 220);

  c = {};
  c.fuse_threshold_deg = 5;  // steps of exactly 5 deg fuse now
  s = summary(c);
  EXPECT_EQ(s.removed_fused, 120);
  EXPECT_EQ(s.angle_params, 20);

  c = {};
  c.plant_keyframe = 5;  // the config overrides the metadata
  s = summary(c);
  EXPECT_EQ(s.removed_before_plant, 100);
  EXPECT_EQ(s.removed_fused, 18 * 4);
  EXPECT_EQ(s.angle_params, 18 + 2 * 5);

  c = {};
  c.last_keyframe = 6;  // keyframes 7, 8, 9 frozen: 3 x 20 slots (head counted first)
  s = summary(c);
  EXPECT_EQ(s.last_keyframe, 6);
  EXPECT_EQ(s.removed_before_plant, 60);
  EXPECT_EQ(s.removed_after_last, 60);
  EXPECT_EQ(s.removed_fused, 18 * 3);
  EXPECT_EQ(s.angle_params, 18 + 2 * 4);
  const Parametrization limited = Parametrization::Build(seed, Nao(), c);
  for (const auto& prm : limited.parameters()) {
    if (prm.kind == Parameter::Kind::kAngle) {
      EXPECT_LE(prm.last, 6) << prm.name;
    }
  }
  c.last_keyframe = 2;  // before the plant keyframe 3
  EXPECT_THROW(summary(c), ksobi::InputError);
  c.last_keyframe = 10;  // past the end
  EXPECT_THROW(summary(c), ksobi::InputError);

  Skill no_plant = seed;
  no_plant.metadata.erase(skill::kMetaPlantKeyframe);
  s = Parametrization::Build(no_plant, Nao(), {}).summary();
  EXPECT_EQ(s.plant_keyframe, -1);
  EXPECT_EQ(s.removed_before_plant, 0);

  // the relative form of the same motion gives the same parameters
  EXPECT_EQ(Parametrization::Build(ToRelative(seed), Nao(), {}).parameters(),
            Parametrization::Build(seed, Nao(), {}).parameters());

  // slots without a target count as missing
  Skill gaps = seed;
  gaps.keyframes[6].joints[kLae1] = {};
  gaps.keyframes[7].joints[kHe1] = {};
  s = Parametrization::Build(gaps, Nao(), {}).summary();
  EXPECT_EQ(s.removed_missing, 2);
  EXPECT_EQ(s.removed_head, 19);
  EXPECT_EQ(s.angle_params, 33);  // lae1 splits into 3..5 and 8..9
  EXPECT_EQ(s.removed_fused, 108 - 1 - 1);
}

TEST(Parametrization, NamesBoundsAndReport) {
  const Parametrization p = Parametrization::Build(CountSkill(), Nao(), {});
  const auto& ps = p.parameters();
  EXPECT_EQ(ps[0].name, "lae1@3-9");
  EXPECT_EQ(ps[0].kind, Parameter::Kind::kAngle);
  EXPECT_EQ(ps[0].joint, kLae1);
  EXPECT_EQ(ps[0].first, 3);
  EXPECT_EQ(ps[0].last, 9);
  const int i = IndexOf(p, "lle3@4");
  ASSERT_GE(i, 0);
  EXPECT_EQ(ps[i].value, Mid(kLle3) - 5);
  EXPECT_EQ(ps[i].lower, Nao().joints[kLle3].min_deg);
  EXPECT_EQ(ps[i].upper, Nao().joints[kLle3].max_deg);
  EXPECT_EQ(ps[p.size() - 3].name, "start.dx");
  EXPECT_EQ(ps[p.size() - 1].name, "start.yaw");
  EXPECT_EQ(p.summary().Report(),
            "angles: 10 keyframes x 22 joints = 220\n"
            "  without a target: 0\n"
            "  head frozen: 20\n"
            "  before plant keyframe 3 frozen: 60\n"
            "  fused (threshold 0.5 deg): 108\n"
            "  angle parameters: 32\n"
            "  hold parameters: 0\n"
            "  start pose parameters: 3\n"
            "  total: 35\n");

  // a fused run's bounds keep every keyframe in range
  Skill varied = CountSkill();
  varied.keyframes[4].joints[kLae1].angle -= 0.25;  // steps 0.25, 0.5, 0.25: still one run
  varied.keyframes[5].joints[kLae1].angle += 0.25;
  const Parametrization q = Parametrization::Build(varied, Nao(), {});
  const int ri = IndexOf(q, "lae1@3-9");
  ASSERT_GE(ri, 0);
  const Parameter& r = q.parameters()[ri];
  EXPECT_EQ(r.value, Mid(kLae1));
  EXPECT_EQ(r.lower, Nao().joints[kLae1].min_deg + 0.25);
  EXPECT_EQ(r.upper, Nao().joints[kLae1].max_deg - 0.25);
}

TEST(Parametrization, ToeJointsOfType4) {
  const robot::NaoDescription nao4 = robot::MakeNao(4);
  Skill s;
  s.name = "toes";
  Keyframe k;
  for (int j = 0; j < robot::kMaxJoints; ++j) k.Set(j, 0);
  s.keyframes = {k, k};
  const Parametrization p = Parametrization::Build(s, nao4, {});
  EXPECT_EQ(p.summary().joints, 24);
  EXPECT_EQ(p.summary().total_angles, 48);
  EXPECT_EQ(p.summary().angle_params, 22);
  EXPECT_GE(IndexOf(p, "lle7@0-1"), 0);
}

// (3) a changed parameter moves exactly the keyframes it covers
TEST(Parametrization, DecodeMovesCoveredKeyframes) {
  Skill seed;
  seed.name = "moves";
  Keyframe k0;
  for (int j = 0; j < robot::kNumBaseJoints; ++j) k0.Set(j, Mid(j));
  seed.keyframes.push_back(k0);
  // lle3: a slowly varying run 0..3, then steps of 5; rle3: run 0..3, a gap at 4, relative at 5
  const double lle3_inc[] = {0.25, 0.25, 0, 5, 5, 5};
  const double rle3_inc[] = {0.1, 0.2, 0.1, 0, 3, 3};
  for (int k = 1; k <= 6; ++k) {
    Keyframe kf;
    kf.Increment(kLle3, lle3_inc[k - 1]);
    if (k != 4) kf.Increment(kRle3, rle3_inc[k - 1]);
    kf.Increment(kLae1, 10);
    seed.keyframes.push_back(kf);
  }
  const Parametrization p = Parametrization::Build(seed, Nao(), {});
  const int run = IndexOf(p, "lle3@0-3");
  const int rrun = IndexOf(p, "rle3@0-3");
  ASSERT_GE(run, 0);
  ASSERT_GE(rrun, 0);
  ASSERT_GE(IndexOf(p, "lle3@4"), 0);
  ASSERT_GE(IndexOf(p, "rle3@5"), 0);

  std::vector<double> x = p.initial();
  x[run] += 2;
  x[rrun] -= 1.5;
  Skill out;
  ASSERT_TRUE(p.Decode(x, &out, nullptr, nullptr));
  const auto before = skill::AccumulatedTargets(seed, Nao().StandingPose());
  const auto after = skill::AccumulatedTargets(out, Nao().StandingPose());
  for (int k = 0; k <= 6; ++k) {
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      double expected = before[k][j];
      if (j == kLle3 && k <= 3) expected += 2;  // the run moves together, variation kept
      if (j == kRle3 && k <= 4)
        expected -= 1.5;  // keyframe 4 has no target: it keeps the moved one
      EXPECT_NEAR(after[k][j], expected, 1e-12) << "keyframe " << k << " joint " << j;
    }
  }
  // written in the seed's modes: the run's first keyframe absolute, then increments
  EXPECT_EQ(out.keyframes[0].joints[kLle3].mode, TargetMode::kAbsolute);
  EXPECT_EQ(out.keyframes[0].joints[kLle3].angle, Mid(kLle3) + 2);
  EXPECT_EQ(out.keyframes[2].joints[kLle3].angle, 0.25);  // inside the run: unchanged increment
  EXPECT_EQ(out.keyframes[4].joints[kLle3].mode, TargetMode::kRelative);
  EXPECT_EQ(out.keyframes[4].joints[kLle3].angle,
            3);  // 5 - 2: keyframe 4 keeps its absolute target
  EXPECT_EQ(out.keyframes[5].joints[kLle3].angle, 5);
  EXPECT_EQ(out.keyframes[4].joints[kRle3].mode, TargetMode::kNone);
  EXPECT_NEAR(out.keyframes[5].joints[kRle3].angle, 3 + 1.5, 1e-12);
  for (int k = 0; k <= 6; ++k)
    EXPECT_EQ(out.keyframes[k].joints[kLae1], seed.keyframes[k].joints[kLae1]);

  // an absolute seed: a fused run moves all its keyframes by the same offset, nothing else moves
  const Skill abs_seed = CountSkill();
  const Parametrization q = Parametrization::Build(abs_seed, Nao(), {});
  std::vector<double> y = q.initial();
  y[IndexOf(q, "lae1@3-9")] += 3;
  ASSERT_TRUE(q.Decode(y, &out, nullptr, nullptr));
  for (int k = 0; k < 10; ++k) {
    for (int j = 0; j < robot::kNumBaseJoints; ++j) {
      const double shift = j == kLae1 && k >= 3 ? 3 : 0;
      EXPECT_EQ(out.keyframes[k].joints[j].angle, abs_seed.keyframes[k].joints[j].angle + shift);
    }
  }
}

TEST(Parametrization, RandomGenotypesDecodeIntoValidSkills) {
  ReductionConfig c;
  c.optimize_holds = true;
  Rng rng(7);
  for (int mode = 0; mode < 3; ++mode) {
    const Skill seed = RandomSkill(10 + mode, mode);
    const Parametrization p = Parametrization::Build(seed, Nao(), c);
    const auto lo = p.lower(), hi = p.upper();
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> x(p.size());
      for (int i = 0; i < p.size(); ++i) x[i] = rng.Uniform(lo[i] - 5, hi[i] + 5);
      Skill out;
      ASSERT_TRUE(p.Decode(x, &out, nullptr, nullptr));
      EXPECT_EQ(skill::Validate(out, Nao()), "") << "mode " << mode << " trial " << trial;
    }
  }
}

// (4) NaN is refused with the exact message; out-of-bounds values are clamped and counted
TEST(Parametrization, DecodeRejectsNanAndClamps) {
  const Parametrization p = Parametrization::Build(CountSkill(), Nao(), {});
  std::vector<double> x = p.initial();
  x[7] = std::numeric_limits<double>::quiet_NaN();
  Skill out;
  out.name = "untouched";
  double start[3] = {9, 9, 9};
  std::string error;
  int clamped = 42;
  EXPECT_FALSE(p.Decode(x, &out, start, &error, &clamped));
  EXPECT_EQ(error, "parameter 7 (rae4@3-9) is not a number");
  EXPECT_EQ(out.name, "untouched");
  EXPECT_EQ(start[0], 9);
  EXPECT_EQ(clamped, 42);

  x[7] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(p.Decode(x, &out, start, &error));
  EXPECT_EQ(error, "parameter 7 (rae4@3-9) is not finite");
  EXPECT_FALSE(p.Decode(std::vector<double>(3, 0.0), &out, start, &error));
  EXPECT_EQ(error, "expected 35 parameters, got 3");
  EXPECT_EQ(out.name, "untouched");

  x = p.initial();
  const int i = IndexOf(p, "lle3@5");
  x[0] = p.upper()[0] + 100;
  x[i] = p.lower()[i] - 1;
  x[p.size() - 1] = 1e6;  // start yaw
  ASSERT_TRUE(p.Decode(x, &out, start, &error, &clamped));
  EXPECT_EQ(clamped, 3);
  EXPECT_EQ(out.keyframes[3].joints[kLae1].angle, p.upper()[0]);
  EXPECT_EQ(out.keyframes[5].joints[kLle3].angle, Nao().joints[kLle3].min_deg);
  EXPECT_EQ(start[2], 20);
  EXPECT_EQ(skill::Validate(out, Nao()), "");
}

// (5) JSON round trip, and refusal of malformed or mismatching text
TEST(Parametrization, JsonRoundTripAndRefusals) {
  ReductionConfig c;
  c.optimize_holds = true;
  c.fuse_threshold_deg = 0.3;
  const Skill seed = RandomSkill(5, 2);
  const Parametrization p = Parametrization::Build(seed, Nao(), c);
  const std::string text = p.ToJson();
  const Parametrization q = Parametrization::FromJson(text, "p.json", seed, Nao());
  EXPECT_EQ(q.parameters(), p.parameters());
  EXPECT_EQ(q.summary().Report(), p.summary().Report());
  EXPECT_EQ(ConfigToJson(q.config()), ConfigToJson(c));
  EXPECT_EQ(q.ToJson(), text);

  auto from = [&](const std::string& t, const Skill& s) {
    return ThrownMessage([&] { Parametrization::FromJson(t, "p.json", s, Nao()); });
  };
  EXPECT_EQ(from("{\n  \"format\": ", seed).rfind("p.json:2: invalid JSON", 0), 0u)
      << from("{\n \"format\": ", seed);
  EXPECT_EQ(from("[]", seed), "p.json: expected a JSON object");

  Skill renamed = seed;
  renamed.name = "other";
  EXPECT_EQ(from(text, renamed), "p.json: skill: built for 'random2', but the seed is 'other'");

  // the same name and structure, but a changed motion: lae1's fused run has another value
  {
    const Skill counts = CountSkill();
    const std::string counts_text = Parametrization::Build(counts, Nao(), {}).ToJson();
    Skill edited = counts;
    for (int k = 0; k < 10; ++k) edited.keyframes[k].joints[kLae1].angle += 1;
    EXPECT_EQ(
        ThrownMessage([&] { Parametrization::FromJson(counts_text, "c.json", edited, Nao()); }),
        "c.json: parameters[0].value: " + ShortestDouble(Mid(kLae1)) +
            " does not match the seed's " + ShortestDouble(Mid(kLae1) + 1));
  }
  const Parameter& first = p.parameters()[0];

  // field-level edits
  auto replaced = [&](const std::string& what, const std::string& with) {
    std::string t = text;
    const size_t at = t.find(what);
    EXPECT_NE(at, std::string::npos) << what;
    return t.replace(at, what.size(), with);
  };
  EXPECT_EQ(from(replaced("\"fuse_threshold_deg\": 0.3", "\"fuse_threshold_deg\": \"x\""), seed),
            "p.json: config.fuse_threshold_deg: expected a number");
  EXPECT_EQ(from(replaced("\"fuse_threshold_deg\": 0.3", "\"fuse_treshold_deg\": 0.3"), seed),
            "p.json: config.fuse_treshold_deg: unknown field");
  EXPECT_EQ(from(replaced("\"robot_type\": 0", "\"robot_type\": 2"), seed),
            "p.json: robot_type: built for type 2, but the robot is type 0");
  const std::string n0 = "\"name\": \"" + first.name + "\"";
  EXPECT_EQ(from(replaced(n0, "\"nome\": \"x\""), seed), "p.json: parameters[0].name: missing");
  // a different config gives a different count
  const std::string other =
      from(replaced("\"fuse_threshold_deg\": 0.3", "\"fuse_threshold_deg\": 3"), seed);
  EXPECT_NE(other.find("p.json: parameters: "), std::string::npos) << other;

  // bounds may be narrowed by hand, not widened
  auto with_lower = [&](const std::string& value) {
    std::string t = text;
    const size_t name_at = t.find(n0);
    const size_t at = t.rfind("\"lower\": ", name_at);  // keys are sorted: lower precedes name
    const size_t begin = at + 9, end = t.find(',', begin);
    return t.replace(begin, end - begin, value);
  };
  const Parametrization narrowed =
      Parametrization::FromJson(with_lower(ShortestDouble(first.value)), "p.json", seed, Nao());
  EXPECT_EQ(narrowed.parameters()[0].lower, first.value);
  EXPECT_EQ(narrowed.parameters()[1], p.parameters()[1]);
  const std::string wide = from(with_lower("-1000.0"), seed);
  EXPECT_NE(wide.find("p.json: parameters[0]: bounds -1000 .. "), std::string::npos) << wide;
  EXPECT_NE(wide.find("wider than the seed allows"), std::string::npos) << wide;
}

// (6) hold and start parameters decode into the holds and start[]
TEST(Parametrization, HoldAndStartParameters) {
  Skill seed = CountSkill();
  seed.metadata[skill::kMetaStartPose] = "-0.18,0.03,5";
  seed.keyframes[8].hold = 1.5;  // beyond hold_max: the bounds widen
  ReductionConfig c;
  c.optimize_holds = true;
  const Parametrization p = Parametrization::Build(seed, Nao(), c);
  EXPECT_EQ(p.summary().hold_params, 7);  // keyframes 3..9
  EXPECT_EQ(IndexOf(p, "hold@2"), -1);
  const int h5 = IndexOf(p, "hold@5");
  const int h8 = IndexOf(p, "hold@8");
  ASSERT_GE(h5, 0);
  EXPECT_EQ(p.parameters()[h5].lower, 0.02);
  EXPECT_EQ(p.parameters()[h5].upper, 1.0);
  EXPECT_EQ(p.parameters()[h8].upper, 1.5);
  const int sx = IndexOf(p, "start.dx");
  ASSERT_GE(sx, 0);
  EXPECT_EQ(p.parameters()[sx].value, -0.18);
  EXPECT_NEAR(p.parameters()[sx].lower, -0.28, 1e-15);
  EXPECT_NEAR(p.parameters()[sx + 2].upper, 25, 1e-15);

  std::vector<double> x = p.initial();
  x[h5] = 0.5;
  x[sx] = -0.25;
  x[sx + 1] = 0.05;
  x[sx + 2] = 10;
  Skill out;
  double start[3] = {0, 0, 0};
  ASSERT_TRUE(p.Decode(x, &out, start, nullptr));
  EXPECT_EQ(out.keyframes[5].hold, 0.5);
  EXPECT_EQ(out.keyframes[4].hold, seed.keyframes[4].hold);
  EXPECT_EQ(start[0], -0.25);
  EXPECT_EQ(start[1], 0.05);
  EXPECT_EQ(start[2], 10);
  EXPECT_EQ(out.metadata.at(skill::kMetaStartPose), "-0.25,0.05,10");

  // frozen start: the seed's values; absent metadata: the default -0.2, 0, 0
  c.optimize_start = false;
  const Parametrization f = Parametrization::Build(seed, Nao(), c);
  EXPECT_EQ(f.size(), p.size() - 3);
  ASSERT_TRUE(f.Decode(f.initial(), &out, start, nullptr));
  EXPECT_EQ(start[0], -0.18);
  EXPECT_EQ(start[2], 5);
  Skill bare = CountSkill();
  const Parametrization d = Parametrization::Build(bare, Nao(), {});
  ASSERT_TRUE(d.Decode(d.initial(), &out, start, nullptr));
  EXPECT_EQ(start[0], -0.2);
  EXPECT_EQ(start[1], 0);
  EXPECT_EQ(start[2], 0);
  EXPECT_EQ(out.metadata.count(skill::kMetaStartPose), 0u);
}

// (7) the config validates itself; Build refuses bad configs and bad seeds
TEST(Parametrization, ValidateAndBadInput) {
  EXPECT_EQ(ReductionConfig{}.Validate(), "");
  ReductionConfig c;
  c.fuse_threshold_deg = -0.1;
  EXPECT_EQ(c.Validate().rfind("fuse_threshold_deg:", 0), 0u) << c.Validate();
  EXPECT_NE(ThrownMessage([&] {
              Parametrization::Build(CountSkill(), Nao(), c);
            }).find("fuse_threshold_deg"),
            std::string::npos);
  c = {};
  c.hold_max = 0.01;
  EXPECT_EQ(c.Validate().rfind("hold_max:", 0), 0u);
  c = {};
  c.plant_keyframe = -2;
  EXPECT_NE(c.Validate(), "");

  Skill s = CountSkill();
  s.metadata[skill::kMetaPlantKeyframe] = "three";
  EXPECT_EQ(ThrownMessage([&] { Parametrization::Build(s, Nao(), {}); }),
            "skill counts: metadata plant_keyframe: expected a keyframe index, got \"three\"");
  s.metadata[skill::kMetaPlantKeyframe] = "10";
  EXPECT_NE(ThrownMessage([&] {
              Parametrization::Build(s, Nao(), {});
            }).find("the skill has 10 keyframes"),
            std::string::npos);
  s = CountSkill();
  s.metadata[skill::kMetaStartPose] = "-0.2;0;0";
  EXPECT_NE(ThrownMessage([&] { Parametrization::Build(s, Nao(), {}); }).find("start_pose"),
            std::string::npos);
  s = CountSkill();
  s.keyframes[2].joints[kLle3].angle = 500;
  EXPECT_NE(ThrownMessage([&] { Parametrization::Build(s, Nao(), {}); }).find("outside the range"),
            std::string::npos);

  // config JSON
  ReductionConfig d;
  d.optimize_holds = true;
  d.start_yaw_range = 12.5;
  const ReductionConfig back = ConfigFromJson(ConfigToJson(d), "c.json");
  EXPECT_EQ(back.optimize_holds, true);
  EXPECT_EQ(back.start_yaw_range, 12.5);
  EXPECT_EQ(ConfigFromJson("{}", "c.json").fuse_threshold_deg, 0.5);
  EXPECT_EQ(ThrownMessage([] {
              ConfigFromJson("{\"fuse_threshold_deg\": -1}", "c.json");
            }).rfind("c.json: fuse_threshold_deg:", 0),
            0u);
}

}  // namespace
}  // namespace ksobi::reduce
