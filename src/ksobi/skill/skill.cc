#include "ksobi/skill/skill.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ksobi/common/error.h"
#include "ksobi/common/format.h"

namespace ksobi::skill {

void Keyframe::Set(int joint, double deg, std::optional<double> scale) {
  joints[joint].mode = TargetMode::kAbsolute;
  joints[joint].angle = deg;
  if (scale) joints[joint].scale = scale;
}

void Keyframe::Increment(int joint, double deg, std::optional<double> scale) {
  joints[joint].mode = TargetMode::kRelative;
  joints[joint].angle = deg;
  if (scale) joints[joint].scale = scale;
}

bool Keyframe::IsRelative() const {
  bool any = false;
  for (const auto& j : joints) {
    if (j.mode == TargetMode::kAbsolute) return false;
    any |= j.mode == TargetMode::kRelative;
  }
  return any;
}

bool Keyframe::IsAbsolute() const {
  for (const auto& j : joints) {
    if (j.mode == TargetMode::kRelative) return false;
  }
  return true;
}

int Keyframe::NumTargets() const {
  int n = 0;
  for (const auto& j : joints) n += j.mode != TargetMode::kNone;
  return n;
}

double Skill::Duration() const {
  double t = 0;
  for (const auto& k : keyframes) t += k.hold;
  return t;
}

Keyframe Mirror(const Keyframe& k) {
  Keyframe m;
  m.hold = k.hold;
  for (int j = 0; j < robot::kMaxJoints; ++j) {
    const int o = robot::MirrorJoint(j);
    m.joints[o] = k.joints[j];
    m.joints[o].angle = robot::MirrorSign(j) * k.joints[j].angle;
    // -0.0 would break the identity of mirroring twice only in its sign bit; keep +0
    if (m.joints[o].angle == 0) m.joints[o].angle = 0;
  }
  return m;
}

Skill Mirror(const Skill& s, const std::string& new_name) {
  Skill m;
  m.name = new_name.empty() ? s.name + "_mirrored" : new_name;
  m.metadata = s.metadata;
  for (const auto& k : s.keyframes) m.keyframes.push_back(Mirror(k));
  double dx = 0, dy = 0, yaw = 0;
  if (StartPoseOf(s, &dx, &dy, &yaw))
    SetStartPose(&m, dx, dy == 0 ? 0.0 : -dy, yaw == 0 ? 0.0 : -yaw);
  // the kicking leg, where the metadata names one
  if (auto leg = m.metadata.find(kMetaKickingLeg); leg != m.metadata.end()) {
    if (leg->second == "left")
      leg->second = "right";
    else if (leg->second == "right")
      leg->second = "left";
  }
  return m;
}

bool StartPoseOf(const Skill& s, double* dx, double* dy, double* yaw) {
  const auto it = s.metadata.find(kMetaStartPose);
  if (it == s.metadata.end()) return false;
  std::istringstream is(it->second);
  double a = 0, b = 0, c = 0;
  char c1 = 0, c2 = 0;
  if (!(is >> a >> c1 >> b >> c2 >> c) || c1 != ',' || c2 != ',' || !(is >> std::ws).eof() ||
      !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) {
    throw InputError("skill " + s.name, 0,
                     std::string("metadata ") + kMetaStartPose +
                         ": expected \"dx,dy,yaw\", got \"" + it->second + "\"");
  }
  *dx = a;
  *dy = b;
  *yaw = c;
  return true;
}

void SetStartPose(Skill* s, double dx, double dy, double yaw) {
  s->metadata[kMetaStartPose] =
      ShortestDouble(dx) + ',' + ShortestDouble(dy) + ',' + ShortestDouble(yaw);
}

std::vector<robot::JointArray<double>> AccumulatedTargets(const Skill& s,
                                                          const robot::JointArray<double>& start) {
  std::vector<robot::JointArray<double>> out;
  robot::JointArray<double> t = start;
  for (const auto& k : s.keyframes) {
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      if (k.joints[j].mode == TargetMode::kAbsolute) t[j] = k.joints[j].angle;
      if (k.joints[j].mode == TargetMode::kRelative) t[j] += k.joints[j].angle;
    }
    out.push_back(t);
  }
  return out;
}

Skill TrimBefore(const Skill& s, int first, const robot::NaoDescription& robot,
                 const robot::JointArray<double>& start) {
  if (first < 0 || first >= static_cast<int>(s.keyframes.size()))
    throw std::invalid_argument("TrimBefore: keyframe " + std::to_string(first) + " of " +
                                std::to_string(s.keyframes.size()));
  Skill out = s;
  if (first == 0) return out;
  const robot::JointArray<double> targets = AccumulatedTargets(s, start)[first];
  out.keyframes.assign(s.keyframes.begin() + first, s.keyframes.end());
  Keyframe& k0 = out.keyframes.front();
  for (int j = 0; j < robot.num_joints(); ++j) {
    std::optional<double> scale;  // the last one set up to `first`
    for (int i = 0; i <= first; ++i) {
      if (s.keyframes[i].joints[j].scale) scale = s.keyframes[i].joints[j].scale;
    }
    k0.joints[j] = {TargetMode::kAbsolute, targets[j], scale};
  }
  auto shift = [&](const char* key) {
    auto it = out.metadata.find(key);
    if (it == out.metadata.end()) return;
    const int v = std::atoi(it->second.c_str()) - first;
    it->second = std::to_string(std::max(0, v));
  };
  shift(kMetaKickKeyframe);
  shift(kMetaPlantKeyframe);
  int before = 0;
  if (auto it = out.metadata.find("trimmed_before"); it != out.metadata.end())
    before = std::atoi(it->second.c_str());
  out.metadata["trimmed_before"] = std::to_string(before + first);
  out.metadata.erase(kMetaStartPose);
  return out;
}

std::string Validate(const Skill& s, const robot::NaoDescription& robot) {
  if (s.keyframes.empty()) return "the skill has no keyframes";
  const int n = robot.num_joints();
  robot::JointArray<double> t = robot.StandingPose();
  for (size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    const std::string where = "keyframe " + std::to_string(i);
    if (!std::isfinite(k.hold) || k.hold <= 0)
      return where + ": hold time must be > 0 (got " + std::to_string(k.hold) + ")";
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      const JointTarget& jt = k.joints[j];
      if (jt.mode == TargetMode::kNone && !jt.scale) continue;
      const std::string jw = where + ", joint " + std::string(robot::EffectorName(j));
      if (j >= n) return jw + ": robot type " + std::to_string(robot.type) + " has no such joint";
      if (!std::isfinite(jt.angle)) return jw + ": angle is not a number";
      if (jt.scale && (!std::isfinite(*jt.scale) || *jt.scale < 0))
        return jw + ": scale must be a finite number >= 0";
      if (jt.mode == TargetMode::kAbsolute) t[j] = jt.angle;
      if (jt.mode == TargetMode::kRelative) t[j] += jt.angle;
      const auto& spec = robot.joints[j];
      if (jt.mode != TargetMode::kNone && OutsideRange(spec, t[j])) {
        std::ostringstream os;
        os << jw << ": target " << t[j] << " deg outside the range " << spec.min_deg << " .. "
           << spec.max_deg;
        return os.str();
      }
    }
  }
  return "";
}

bool OutsideRange(const robot::JointSpec& spec, double deg) {
  constexpr double kTolerance = 1e-9;
  return deg < spec.min_deg - kTolerance || deg > spec.max_deg + kTolerance;
}

double ClampToRange(const robot::JointSpec& spec, double deg) {
  return std::clamp(deg, spec.min_deg, spec.max_deg);
}

void RangePolicy::Clamped(const std::string& source, int line, const std::string& outside,
                          const std::string& used) const {
  if (strict) throw InputError(source, line, outside);
  if (warnings)
    warnings->push_back(
        InputError(source, line, "warning: " + outside + ", clamped to " + used).what());
}

int ClampToRanges(Skill* s, const robot::NaoDescription& robot) {
  int changed = 0;
  robot::JointArray<double> t = robot.StandingPose();
  for (Keyframe& k : s->keyframes) {
    for (int j = 0; j < robot.num_joints(); ++j) {
      JointTarget& jt = k.joints[j];
      const robot::JointSpec& spec = robot.joints[j];
      if (jt.mode == TargetMode::kAbsolute) {
        const double c = ClampToRange(spec, jt.angle);
        changed += c != jt.angle;
        jt.angle = c;
        t[j] = c;
      } else if (jt.mode == TargetMode::kRelative) {
        const double want = t[j] + jt.angle;
        const double c = ClampToRange(spec, want);
        if (c != want) {
          jt.angle = c - t[j];
          ++changed;
        }
        t[j] += jt.angle;
      }
    }
  }
  return changed;
}

robot::JointArray<double> DefaultResetPose() {
  using namespace robot;
  JointArray<double> q{};
  q[kLae1] = -50;
  q[kLae2] = 30;
  q[kLae3] = 0;
  q[kLae4] = -50;
  q[kLle1] = 0;
  q[kLle2] = 6;
  q[kLle3] = 18;
  q[kLle4] = -30;
  q[kLle5] = 18;
  q[kLle6] = -6;
  for (int j : {kLae1, kLae2, kLae3, kLae4, kLle1, kLle2, kLle3, kLle4, kLle5, kLle6}) {
    q[MirrorJoint(j)] = MirrorSign(j) * q[j];
  }
  return q;
}

}  // namespace ksobi::skill
