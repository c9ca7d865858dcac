#include "ksobi/reduce/parametrization.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/format.h"

namespace ksobi::reduce {

int LastKeyframeAfterKick(const skill::Skill& s, int after) {
  const auto it = s.metadata.find(skill::kMetaKickKeyframe);
  if (it == s.metadata.end()) return -1;
  const int last = std::atoi(it->second.c_str()) + after;
  return last < static_cast<int>(s.keyframes.size()) ? last : -1;
}

namespace {

using nlohmann::json;
using Kind = Parameter::Kind;

constexpr const char* kFormat = "ksobi.parametrization";
constexpr int kVersion = 1;

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kAngle:
      return "angle";
    case Kind::kHold:
      return "hold";
    case Kind::kStartX:
      return "start_x";
    case Kind::kStartY:
      return "start_y";
    case Kind::kStartYaw:
      return "start_yaw";
  }
  return "?";
}

std::string Where(const std::string& where, const std::string& field) {
  return where.empty() ? field : where + "." + field;
}

// typed access to json fields, throwing InputError(source, field)
const json& Member(const json& o, const std::string& key, const std::string& source,
                   const std::string& where) {
  if (!o.contains(key)) throw InputError(source, 0, Where(where, key) + ": missing");
  return o[key];
}

double Number(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_number()) throw InputError(source, 0, field + ": expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(source, 0, field + ": not a finite number");
  return d;
}

int Integer(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_number_integer()) throw InputError(source, 0, field + ": expected an integer");
  const auto i = v.get<int64_t>();
  if (i < -1000000 || i > 1000000) throw InputError(source, 0, field + ": out of range");
  return static_cast<int>(i);
}

bool Boolean(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_boolean()) throw InputError(source, 0, field + ": expected true or false");
  return v.get<bool>();
}

std::string String(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_string()) throw InputError(source, 0, field + ": expected a string");
  return v.get<std::string>();
}

int LineOf(const std::string& text, size_t byte) {
  int line = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

json Parse(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source, LineOf(text, e.byte), std::string("invalid JSON: ") + e.what());
  }
}

json ConfigObject(const ReductionConfig& c) {
  json o = json::object();
  o["freeze_head"] = c.freeze_head;
  o["fuse"] = c.fuse;
  o["fuse_threshold_deg"] = c.fuse_threshold_deg;
  o["drop_before_plant"] = c.drop_before_plant;
  o["plant_keyframe"] = c.plant_keyframe;
  o["last_keyframe"] = c.last_keyframe;
  o["optimize_holds"] = c.optimize_holds;
  o["optimize_start"] = c.optimize_start;
  o["start_xy_range"] = c.start_xy_range;
  o["start_yaw_range"] = c.start_yaw_range;
  o["hold_min"] = c.hold_min;
  o["hold_max"] = c.hold_max;
  return o;
}

ReductionConfig ConfigFrom(const json& o, const std::string& source, const std::string& where) {
  if (!o.is_object())
    throw InputError(source, 0, (where.empty() ? "config" : where) + ": expected an object");
  ReductionConfig c;
  for (const auto& [key, v] : o.items()) {
    const std::string f = Where(where, key);
    if (key == "freeze_head")
      c.freeze_head = Boolean(v, source, f);
    else if (key == "fuse")
      c.fuse = Boolean(v, source, f);
    else if (key == "fuse_threshold_deg")
      c.fuse_threshold_deg = Number(v, source, f);
    else if (key == "drop_before_plant")
      c.drop_before_plant = Boolean(v, source, f);
    else if (key == "plant_keyframe")
      c.plant_keyframe = Integer(v, source, f);
    else if (key == "last_keyframe")
      c.last_keyframe = Integer(v, source, f);
    else if (key == "optimize_holds")
      c.optimize_holds = Boolean(v, source, f);
    else if (key == "optimize_start")
      c.optimize_start = Boolean(v, source, f);
    else if (key == "start_xy_range")
      c.start_xy_range = Number(v, source, f);
    else if (key == "start_yaw_range")
      c.start_yaw_range = Number(v, source, f);
    else if (key == "hold_min")
      c.hold_min = Number(v, source, f);
    else if (key == "hold_max")
      c.hold_max = Number(v, source, f);
    else
      throw InputError(source, 0, f + ": unknown field");
  }
  if (const std::string e = c.Validate(); !e.empty()) {
    throw InputError(source, 0, (where.empty() ? "" : where + ".") + e);
  }
  return c;
}

// the seed's start pose "dx,dy,yaw" (m, m, deg); the default if absent
void SeedStart(const skill::Skill& s, double out[3]) {
  skill::StartPoseOf(s, &out[0], &out[1], &out[2]);
}

// the plant keyframe to drop before, -1 if none
int PlantKeyframe(const skill::Skill& s, const ReductionConfig& c) {
  const int n = static_cast<int>(s.keyframes.size());
  int plant = c.plant_keyframe;
  std::string from = "config plant_keyframe";
  if (plant < 0) {
    const auto it = s.metadata.find(skill::kMetaPlantKeyframe);
    if (it == s.metadata.end()) return -1;
    const std::string& t = it->second;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), plant);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || plant < 0) {
      throw InputError("skill " + s.name, 0,
                       std::string("metadata ") + skill::kMetaPlantKeyframe +
                           ": expected a keyframe index, got \"" + t + "\"");
    }
    from = std::string("metadata ") + skill::kMetaPlantKeyframe;
  }
  if (plant >= n) {
    throw InputError("skill " + s.name, 0,
                     from + ": keyframe " + std::to_string(plant) + " but the skill has " +
                         std::to_string(n) + " keyframes");
  }
  return plant;
}

std::string AngleName(int joint, int first, int last) {
  std::string n = std::string(robot::EffectorName(joint)) + "@" + std::to_string(first);
  if (last != first) n += "-" + std::to_string(last);
  return n;
}

}  // namespace

std::string ReductionConfig::Validate() const {
  if (!std::isfinite(fuse_threshold_deg) || fuse_threshold_deg < 0) {
    return "fuse_threshold_deg: must be a finite number >= 0 (got " +
           ShortestDouble(fuse_threshold_deg) + ")";
  }
  if (plant_keyframe < -1) {
    return "plant_keyframe: must be a keyframe index or -1 (got " + std::to_string(plant_keyframe) +
           ")";
  }
  if (last_keyframe < -1) {
    return "last_keyframe: must be a keyframe index or -1 (got " + std::to_string(last_keyframe) +
           ")";
  }
  if (!std::isfinite(start_xy_range) || start_xy_range < 0) {
    return "start_xy_range: must be a finite number >= 0 (got " + ShortestDouble(start_xy_range) +
           ")";
  }
  if (!std::isfinite(start_yaw_range) || start_yaw_range < 0) {
    return "start_yaw_range: must be a finite number >= 0 (got " + ShortestDouble(start_yaw_range) +
           ")";
  }
  if (!std::isfinite(hold_min) || hold_min <= 0) {
    return "hold_min: must be a finite number > 0 (got " + ShortestDouble(hold_min) + ")";
  }
  if (!std::isfinite(hold_max) || hold_max < hold_min) {
    return "hold_max: must be a finite number >= hold_min (got " + ShortestDouble(hold_max) + ")";
  }
  return "";
}

std::string ConfigToJson(const ReductionConfig& config) { return ConfigObject(config).dump(2); }

ReductionConfig ConfigFromJson(const std::string& text, const std::string& source) {
  return ConfigFrom(Parse(text, source), source, "");
}

int ReductionSummary::total_params() const { return angle_params + hold_params + start_params; }

std::string ReductionSummary::Report() const {
  std::ostringstream os;
  os << "angles: " << keyframes << " keyframes x " << joints << " joints = " << total_angles
     << '\n';
  os << "  without a target: " << removed_missing << '\n';
  if (head_frozen)
    os << "  head frozen: " << removed_head << '\n';
  else
    os << "  head: not frozen\n";
  if (plant_keyframe >= 0) {
    os << "  before plant keyframe " << plant_keyframe << " frozen: " << removed_before_plant
       << '\n';
  } else {
    os << "  before plant keyframe: nothing frozen (no plant keyframe or not dropping)\n";
  }
  if (last_keyframe >= 0)
    os << "  after keyframe " << last_keyframe << " frozen: " << removed_after_last << '\n';
  if (fuse_threshold_deg >= 0) {
    os << "  fused (threshold " << ShortestDouble(fuse_threshold_deg) << " deg): " << removed_fused
       << '\n';
  } else {
    os << "  fused: not fusing\n";
  }
  os << "  angle parameters: " << angle_params << '\n';
  os << "  hold parameters: " << hold_params << '\n';
  os << "  start pose parameters: " << start_params << '\n';
  os << "  total: " << total_params() << '\n';
  return os.str();
}

Parametrization Parametrization::Build(const skill::Skill& seed, const robot::NaoDescription& robot,
                                       const ReductionConfig& config) {
  if (const std::string e = config.Validate(); !e.empty())
    throw InputError("reduction config", 0, e);
  if (const std::string e = skill::Validate(seed, robot); !e.empty()) {
    throw InputError("skill " + seed.name, 0, e);
  }
  Parametrization p;
  p.config_ = config;
  p.seed_ = seed;
  p.robot_type_ = robot.type;
  p.num_joints_ = robot.num_joints();
  SeedStart(seed, p.seed_start_);
  const int nk = static_cast<int>(seed.keyframes.size());
  const int nj = p.num_joints_;
  const int plant = config.drop_before_plant ? PlantKeyframe(seed, config) : -1;
  const int last = config.last_keyframe;
  if (last >= nk) {
    throw InputError("reduction config", 0,
                     "last_keyframe: keyframe " + std::to_string(last) + " but the skill has " +
                         std::to_string(nk) + " keyframes");
  }
  if (last >= 0 && last < plant) {
    throw InputError("reduction config", 0,
                     "last_keyframe: " + std::to_string(last) + " is before the plant keyframe " +
                         std::to_string(plant));
  }
  const auto acc = skill::AccumulatedTargets(seed, robot.StandingPose());

  ReductionSummary& sum = p.summary_;
  sum.keyframes = nk;
  sum.joints = nj;
  sum.total_angles = nk * nj;
  sum.head_frozen = config.freeze_head;
  sum.plant_keyframe = plant;
  sum.last_keyframe = last;
  sum.fuse_threshold_deg = config.fuse ? config.fuse_threshold_deg : -1;

  // classify slots: missing, then head, then before plant; the rest are free
  std::vector<robot::JointArray<bool>> free(nk);
  for (int k = 0; k < nk; ++k) {
    free[k].fill(false);
    for (int j = 0; j < nj; ++j) {
      if (seed.keyframes[k].joints[j].mode == skill::TargetMode::kNone)
        ++sum.removed_missing;
      else if (config.freeze_head && robot::IsHeadJoint(j))
        ++sum.removed_head;
      else if (k < plant)
        ++sum.removed_before_plant;
      else if (last >= 0 && k > last)
        ++sum.removed_after_last;
      else
        free[k][j] = true;
    }
  }

  // maximal runs of consecutive free slots whose accumulated target steps <= threshold
  struct Run {
    int joint, first, last;
  };
  std::vector<Run> runs;
  for (int j = 0; j < nj; ++j) {
    for (int k = 0; k < nk; ++k) {
      if (!free[k][j]) continue;
      const int first = k;
      while (config.fuse && k + 1 < nk && free[k + 1][j] &&
             std::abs(acc[k + 1][j] - acc[k][j]) <= config.fuse_threshold_deg) {
        ++k;
      }
      runs.push_back({j, first, k});
    }
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) {
    return std::tie(a.first, a.joint) < std::tie(b.first, b.joint);
  });

  // angle parameters: bounds keep every keyframe of the run inside the joint range
  p.owner_.assign(nk, {});
  for (auto& o : p.owner_) o.fill(-1);
  for (const Run& r : runs) {
    const auto& spec = robot.joints[r.joint];
    Parameter a;
    a.name = AngleName(r.joint, r.first, r.last);
    a.kind = Kind::kAngle;
    a.joint = r.joint;
    a.first = r.first;
    a.last = r.last;
    a.value = acc[r.first][r.joint];
    double lo = a.value, hi = a.value;
    for (int k = r.first; k <= r.last; ++k) {
      lo = std::min(lo, acc[k][r.joint]);
      hi = std::max(hi, acc[k][r.joint]);
      p.owner_[k][r.joint] = p.size();
    }
    a.lower = std::min(a.value, spec.min_deg + (a.value - lo));
    a.upper = std::max(a.value, spec.max_deg - (hi - a.value));
    sum.removed_fused += r.last - r.first;
    p.parameters_.push_back(a);
  }
  sum.angle_params = p.size();

  // hold times, widened to include the seed's
  p.hold_owner_.assign(nk, -1);
  if (config.optimize_holds) {
    for (int k = std::max(plant, 0); k < (last >= 0 ? last + 1 : nk); ++k) {
      Parameter h;
      h.name = "hold@" + std::to_string(k);
      h.kind = Kind::kHold;
      h.first = h.last = k;
      h.value = seed.keyframes[k].hold;
      h.lower = std::min(config.hold_min, h.value);
      h.upper = std::max(config.hold_max, h.value);
      p.hold_owner_[k] = p.size();
      p.parameters_.push_back(h);
      ++sum.hold_params;
    }
  }

  // start pose
  if (config.optimize_start) {
    p.start_index_ = p.size();
    const char* names[3] = {"start.dx", "start.dy", "start.yaw"};
    const Kind kinds[3] = {Kind::kStartX, Kind::kStartY, Kind::kStartYaw};
    const double ranges[3] = {config.start_xy_range, config.start_xy_range, config.start_yaw_range};
    for (int i = 0; i < 3; ++i) {
      Parameter s;
      s.name = names[i];
      s.kind = kinds[i];
      s.value = p.seed_start_[i];
      s.lower = s.value - ranges[i];
      s.upper = s.value + ranges[i];
      p.parameters_.push_back(s);
      ++sum.start_params;
    }
  }
  KSOBI_CHECK(sum.total_angles == sum.removed_missing + sum.removed_head +
                                      sum.removed_before_plant + sum.removed_after_last +
                                      sum.removed_fused + sum.angle_params);
  return p;
}

double ParameterUnit(Parameter::Kind k) {
  switch (k) {
    case Parameter::Kind::kStartX:
    case Parameter::Kind::kStartY:
    case Parameter::Kind::kHold:
      return 0.01;
    default:
      return 1.0;
  }
}

std::vector<double> Parametrization::units() const {
  std::vector<double> u;
  for (const Parameter& p : parameters_) u.push_back(ParameterUnit(p.kind));
  return u;
}

std::vector<double> Parametrization::initial() const {
  std::vector<double> v;
  v.reserve(parameters_.size());
  for (const auto& p : parameters_) v.push_back(p.value);
  return v;
}

std::vector<double> Parametrization::lower() const {
  std::vector<double> v;
  v.reserve(parameters_.size());
  for (const auto& p : parameters_) v.push_back(p.lower);
  return v;
}

std::vector<double> Parametrization::upper() const {
  std::vector<double> v;
  v.reserve(parameters_.size());
  for (const auto& p : parameters_) v.push_back(p.upper);
  return v;
}

bool Parametrization::Decode(const std::vector<double>& x, skill::Skill* out, double start[3],
                             std::string* error, int* clamped) const {
  KSOBI_CHECK(out != nullptr);
  // reject before touching any output
  if (x.size() != parameters_.size()) {
    if (error)
      *error =
          "expected " + std::to_string(size()) + " parameters, got " + std::to_string(x.size());
    return false;
  }
  int n_clamped = 0;
  for (int i = 0; i < size(); ++i) {
    if (std::isnan(x[i]) || std::isinf(x[i])) {
      if (error) {
        *error = "parameter " + std::to_string(i) + " (" + parameters_[i].name + ") is " +
                 (std::isnan(x[i]) ? "not a number" : "not finite");
      }
      return false;
    }
    n_clamped += x[i] < parameters_[i].lower || x[i] > parameters_[i].upper;
  }
  auto value = [&](int i) { return std::clamp(x[i], parameters_[i].lower, parameters_[i].upper); };

  *out = seed_;
  // offsets of the accumulated absolute targets; slots without a target follow the previous one
  robot::JointArray<double> prev{};
  robot::JointArray<double> off{};
  for (size_t k = 0; k < seed_.keyframes.size(); ++k) {
    const skill::Keyframe& sk = seed_.keyframes[k];
    skill::Keyframe& ok = out->keyframes[k];
    for (int j = 0; j < num_joints_; ++j) {
      const skill::JointTarget& st = sk.joints[j];
      if (st.mode == skill::TargetMode::kNone) {
        off[j] = prev[j];
        continue;
      }
      const int pi = owner_[k][j];
      const double v = pi >= 0 ? value(pi) : 0.0;
      off[j] = pi >= 0 ? v - parameters_[pi].value : 0.0;
      if (st.mode == skill::TargetMode::kAbsolute) {
        // a run's first keyframe takes the parameter exactly
        if (pi >= 0 && parameters_[pi].first == static_cast<int>(k))
          ok.joints[j].angle = v;
        else if (off[j] != 0)
          ok.joints[j].angle = st.angle + off[j];
      } else {
        const double d = off[j] - prev[j];
        if (d != 0) ok.joints[j].angle = st.angle + d;
      }
    }
    prev = off;
    if (hold_owner_[k] >= 0) ok.hold = value(hold_owner_[k]);
  }

  double s[3] = {seed_start_[0], seed_start_[1], seed_start_[2]};
  if (start_index_ >= 0) {
    for (int i = 0; i < 3; ++i) s[i] = value(start_index_ + i);
    if (s[0] != seed_start_[0] || s[1] != seed_start_[1] || s[2] != seed_start_[2]) {
      skill::SetStartPose(out, s[0], s[1], s[2]);
    }
  }
  if (start) std::copy(s, s + 3, start);
  if (clamped) *clamped = n_clamped;
  return true;
}

std::string Parametrization::ToJson() const {
  json o = json::object();
  o["format"] = kFormat;
  o["version"] = kVersion;
  o["skill"] = seed_.name;
  o["robot_type"] = robot_type_;
  o["keyframes"] = seed_.keyframes.size();
  o["config"] = ConfigObject(config_);
  json ps = json::array();
  for (const auto& p : parameters_) {
    json e = json::object();
    e["name"] = p.name;
    e["kind"] = KindName(p.kind);
    e["joint"] = p.joint >= 0 ? json(std::string(robot::EffectorName(p.joint))) : json(nullptr);
    e["first"] = p.first;
    e["last"] = p.last;
    e["value"] = p.value;
    e["lower"] = p.lower;
    e["upper"] = p.upper;
    ps.push_back(e);
  }
  o["parameters"] = ps;
  const ReductionSummary& s = summary_;
  o["summary"] = {{"keyframes", s.keyframes},
                  {"joints", s.joints},
                  {"total_angles", s.total_angles},
                  {"removed_missing", s.removed_missing},
                  {"removed_head", s.removed_head},
                  {"removed_before_plant", s.removed_before_plant},
                  {"removed_after_last", s.removed_after_last},
                  {"removed_fused", s.removed_fused},
                  {"angle_params", s.angle_params},
                  {"hold_params", s.hold_params},
                  {"start_params", s.start_params},
                  {"total_params", s.total_params()}};
  return o.dump(2) + "\n";
}

Parametrization Parametrization::FromJson(const std::string& text, const std::string& source,
                                          const skill::Skill& seed,
                                          const robot::NaoDescription& robot) {
  const json o = Parse(text, source);
  if (!o.is_object()) throw InputError(source, 0, "expected a JSON object");
  if (String(Member(o, "format", source, ""), source, "format") != kFormat) {
    throw InputError(source, 0, std::string("format: expected \"") + kFormat + "\"");
  }
  if (const int v = Integer(Member(o, "version", source, ""), source, "version"); v != kVersion) {
    throw InputError(source, 0,
                     "version: " + std::to_string(v) + " is not supported (expected " +
                         std::to_string(kVersion) + ")");
  }
  const std::string name = String(Member(o, "skill", source, ""), source, "skill");
  if (name != seed.name) {
    throw InputError(source, 0,
                     "skill: built for '" + name + "', but the seed is '" + seed.name + "'");
  }
  const int type = Integer(Member(o, "robot_type", source, ""), source, "robot_type");
  if (type != robot.type) {
    throw InputError(source, 0,
                     "robot_type: built for type " + std::to_string(type) +
                         ", but the robot is type " + std::to_string(robot.type));
  }
  const int nk = Integer(Member(o, "keyframes", source, ""), source, "keyframes");
  if (nk != static_cast<int>(seed.keyframes.size())) {
    throw InputError(source, 0,
                     "keyframes: built for " + std::to_string(nk) +
                         " keyframes, but the seed has " + std::to_string(seed.keyframes.size()));
  }
  const ReductionConfig config = ConfigFrom(Member(o, "config", source, ""), source, "config");

  Parametrization p;
  try {
    p = Build(seed, robot, config);
  } catch (const InputError& e) {
    throw InputError(source, 0, std::string("cannot rebuild from the seed: ") + e.what());
  }

  // the stored parameters must be the ones the seed gives; bounds may only be narrowed
  const json& ps = Member(o, "parameters", source, "");
  if (!ps.is_array()) throw InputError(source, 0, "parameters: expected an array");
  if (ps.size() != p.parameters_.size()) {
    throw InputError(source, 0,
                     "parameters: " + std::to_string(ps.size()) + " stored, but the seed gives " +
                         std::to_string(p.parameters_.size()) + " with this config");
  }
  for (size_t i = 0; i < ps.size(); ++i) {
    const std::string w = "parameters[" + std::to_string(i) + "]";
    const json& e = ps[i];
    if (!e.is_object()) throw InputError(source, 0, w + ": expected an object");
    Parameter& q = p.parameters_[i];
    auto mismatch = [&](const std::string& field, const std::string& got, const std::string& want) {
      return InputError(source, 0,
                        w + "." + field + ": " + got + " does not match the seed's " + want);
    };
    const std::string pname = String(Member(e, "name", source, w), source, w + ".name");
    if (pname != q.name) throw mismatch("name", "'" + pname + "'", "'" + q.name + "'");
    const std::string kind = String(Member(e, "kind", source, w), source, w + ".kind");
    if (kind != KindName(q.kind))
      throw mismatch("kind", "'" + kind + "'", std::string("'") + KindName(q.kind) + "'");
    const json& jv = Member(e, "joint", source, w);
    const std::string want_joint =
        q.joint >= 0 ? std::string(robot::EffectorName(q.joint)) : "null";
    const std::string got_joint = jv.is_null() ? "null" : String(jv, source, w + ".joint");
    if (got_joint != want_joint) throw mismatch("joint", got_joint, want_joint);
    const int first = Integer(Member(e, "first", source, w), source, w + ".first");
    if (first != q.first) throw mismatch("first", std::to_string(first), std::to_string(q.first));
    const int last = Integer(Member(e, "last", source, w), source, w + ".last");
    if (last != q.last) throw mismatch("last", std::to_string(last), std::to_string(q.last));
    const double value = Number(Member(e, "value", source, w), source, w + ".value");
    if (value != q.value) throw mismatch("value", ShortestDouble(value), ShortestDouble(q.value));
    const double lo = Number(Member(e, "lower", source, w), source, w + ".lower");
    const double hi = Number(Member(e, "upper", source, w), source, w + ".upper");
    if (lo > value || hi < value) {
      throw InputError(source, 0,
                       w + ": bounds " + ShortestDouble(lo) + " .. " + ShortestDouble(hi) +
                           " do not contain the value " + ShortestDouble(value));
    }
    if (lo < q.lower || hi > q.upper) {
      throw InputError(source, 0,
                       w + ": bounds " + ShortestDouble(lo) + " .. " + ShortestDouble(hi) +
                           " are wider than the seed allows (" + ShortestDouble(q.lower) + " .. " +
                           ShortestDouble(q.upper) + ")");
    }
    q.lower = lo;
    q.upper = hi;
  }
  return p;
}

}  // namespace ksobi::reduce
