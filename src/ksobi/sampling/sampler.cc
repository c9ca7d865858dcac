#include "ksobi/sampling/sampler.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "ksobi/common/error.h"

namespace ksobi::sampling {

namespace {

constexpr double kGravity = 9.81;

struct Detection {
  int leg = -1;
  int swing = -1;  // observation index of the swing start
  int plant = -1;  // observation index of the plant
  double peak = 0;
  std::string method;
};

// the last minimum of the hip pitch before observation `swing` (see the header)
int WindUpStart(const std::vector<Observation>& obs, int joint, int swing) {
  double m = obs[swing].angles[joint];
  int i = swing;
  while (i > 0 && obs[i - 1].angles[joint] <= m + 1.0) {
    --i;
    m = std::min(m, obs[i].angles[joint]);
  }
  for (int j = swing; j >= i; --j) {
    if (obs[j].angles[joint] <= m + 0.25) return j;
  }
  return i;
}

Detection Detect(const std::vector<Observation>& obs, const SamplerConfig& c) {
  Detection d;
  const int n = static_cast<int>(obs.size());
  if (n < 3) return d;
  const int hip[2] = {robot::kLle3, robot::kRle3};
  auto speed = [&](int leg, int i) {
    return (obs[i].angles[hip[leg]] - obs[i - 1].angles[hip[leg]]) /
           (obs[i].time - obs[i - 1].time);
  };
  int peak_i = -1;
  for (int leg = 0; leg < 2; ++leg) {
    for (int i = 1; i < n; ++i) {
      if (const double v = speed(leg, i); v > d.peak) {
        d.peak = v;
        d.leg = leg;
        peak_i = i;
      }
    }
  }
  if (d.peak < kMinSwingSpeed) return Detection{};
  int s = peak_i;
  while (s - 1 >= 1 && speed(d.leg, s - 1) > d.peak / 2) --s;
  d.swing = s - 1;

  const int support = 1 - d.leg;
  const bool feet =
      std::all_of(obs.begin(), obs.end(), [](const Observation& o) { return o.has_feet; });
  if (feet) {
    const double w = c.body_mass * kGravity;
    auto unloaded = [&](int i) {
      return obs[i].foot_force[support] < 0.1 * w ||
             obs[i].foot_height[support] > c.foot_down_height;
    };
    auto loaded = [&](int i) {
      return obs[i].foot_force[support] > 0.5 * w &&
             obs[i].foot_height[support] < c.foot_down_height;
    };
    // the end of the last step before the swing: the last run of at least
    // min_unloaded_cycles unloaded observations (a shorter one is a wobble, not a step)
    int last_unloaded = -1;
    for (int i = 0, run = 0; i <= d.swing; ++i) {
      run = unloaded(i) ? run + 1 : 0;
      if (run >= std::max(1, c.min_unloaded_cycles)) last_unloaded = i;
    }
    if (last_unloaded >= 0) {
      // then the first run of min_loaded_cycles loaded observations: the foot carries the
      // weight (its force sensor flickers to 0 for single cycles while the weight shifts)
      for (int i = last_unloaded + 1, run = 0; i <= d.swing; ++i) {
        run = loaded(i) ? run + 1 : 0;
        if (run >= std::max(1, c.min_loaded_cycles)) {
          d.plant = i - run + 1;
          d.method = "landing";
          break;
        }
      }
    } else {
      for (int i = 0; i <= d.swing; ++i) {
        if (obs[i].foot_force[support] > 0.8 * w) {
          d.plant = i;
          d.method = "load";
          break;
        }
      }
    }
  }
  if (d.plant < 0) {
    d.plant = WindUpStart(obs, hip[d.leg], d.swing);
    d.method = "wind-up";
  }
  return d;
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

SampleResult SampleSkill(ObservationSource& source, const SamplerConfig& config) {
  const std::string src = source.name();
  if (config.every < 1)
    throw InputError("sampler", 0, "every must be >= 1 (got " + std::to_string(config.every) + ")");
  if (!(config.cycle > 0) || !std::isfinite(config.cycle)) {
    throw InputError("sampler", 0, "cycle must be > 0 s (got " + Num(config.cycle) + ")");
  }
  // observeSkill: watch until the teacher's skill is done
  std::vector<Observation> obs;
  for (Observation o; source.Next(&o);) obs.push_back(o);
  if (obs.empty()) throw InputError(src, 0, "no observations");
  const int n = static_cast<int>(obs.size());
  const int nj = obs[0].num_joints;
  for (int i = 1; i < n; ++i) {
    if (obs[i].num_joints != nj) {
      throw InputError(src, 0,
                       "observation " + std::to_string(i) + " has " +
                           std::to_string(obs[i].num_joints) + " joints, the first " +
                           std::to_string(nj));
    }
  }
  if (n >= 2) {
    std::vector<double> steps;
    for (int i = 1; i < n; ++i) steps.push_back(obs[i].time - obs[i - 1].time);
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double median = steps[steps.size() / 2];
    if (std::abs(median - config.cycle) > 0.01 * config.cycle) {
      throw InputError(src, 0,
                       "observations are " + Num(median) + " s apart, but the sampler's cycle is " +
                           Num(config.cycle) + " s");
    }
  }

  SampleResult r;
  r.observations = n;
  r.duration = obs.back().time - obs.front().time + config.cycle;
  skill::Skill& s = r.skill;
  s.name = config.name;
  // sampleKeyframe at every k-th observation
  const int k = config.every;
  const double hold = k * config.cycle;
  const Observation* previous = nullptr;
  for (int i = 0; i < n; i += k) {
    skill::Keyframe f;
    f.hold = hold;
    for (int j = 0; j < nj; ++j) {
      if (previous == nullptr || config.absolute)
        f.Set(j, obs[i].angles[j], 1.0);
      else
        f.Increment(j, obs[i].angles[j] - previous->angles[j], 1.0);
    }
    s.keyframes.push_back(f);
    previous = &obs[i];
  }
  s.metadata["source"] = src;
  s.metadata["sampled_every"] = std::to_string(k);

  if (config.detect_plant) {
    const Detection d = Detect(obs, config);
    if (d.leg >= 0) {
      r.kicking_leg = d.leg;
      r.kick_keyframe = d.swing / k;
      r.plant_keyframe = d.plant / k;
      r.swing_time = obs[d.swing].time;
      r.plant_time = obs[d.plant].time;
      r.swing_peak_speed = d.peak;
      r.plant_method = d.method;
      if (const Observation& o = obs[r.plant_keyframe * k]; o.has_pose) {
        r.has_plant_pose = true;
        r.plant_dx = o.torso_dx;
        r.plant_dy = o.torso_dy;
        r.plant_yaw = o.heading_deg;
      }
      s.metadata[skill::kMetaKickKeyframe] = std::to_string(r.kick_keyframe);
      s.metadata[skill::kMetaPlantKeyframe] = std::to_string(r.plant_keyframe);
      s.metadata[skill::kMetaKickingLeg] = d.leg == 0 ? "left" : "right";
    }
  }
  return r;
}

}  // namespace ksobi::sampling
