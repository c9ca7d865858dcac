#include "ksobi/behavior/walk/walk_params.h"

#include <cmath>
#include <set>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/geometry.h"
#include "ksobi/common/json.h"
#include "ksobi/common/record.h"

namespace ksobi::behavior {

namespace {

// collects the keys of a Fields list
struct KeyCollector {
  std::vector<std::string>* keys;
  template <class T>
  void operator()(const char* key, const T&) {
    keys->push_back(key);
  }
};

// throws for a key of `obj` that is no parameter ("types" and "about", the file's free-form
// provenance, allowed where `allow_types`)
void CheckKeys(const nlohmann::json& obj, const std::string& source, const std::string& ctx,
               bool allow_types) {
  static const std::vector<std::string> keys = WalkParamKeys();
  static const std::set<std::string> known(keys.begin(), keys.end());
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (allow_types && (it.key() == "types" || it.key() == "about")) continue;
    if (!known.count(it.key()))
      throw InputError(source, 0,
                       "field '" + JoinField(ctx, it.key()) +
                           "': not a walk parameter (docs/walk.md lists them)");
  }
}

}  // namespace

std::vector<std::string> WalkParamKeys() {
  std::vector<std::string> keys;
  KeyCollector c{&keys};
  WalkParams p;
  WalkParams::Fields(c, p);
  return keys;
}

bool GetWalkParam(const WalkParams& p, const std::string& key, double* value) {
  WalkParams copy = p;
  const double* v = RecordNumber(&copy, key);
  if (!v) return false;
  *value = *v;
  return true;
}

bool SetWalkParam(WalkParams* p, const std::string& key, double value) {
  double* v = RecordNumber(p, key);
  if (!v) return false;
  *v = value;
  return true;
}

double WalkParams::max_turn_radps() const { return DegToRad(max_step_turn_deg) / phase_s; }

std::string WalkParams::Validate() const {
  auto bad = [](const char* field, const std::string& what) {
    return std::string("field '") + field + "': " + what;
  };
  // every number finite
  std::string nonfinite;
  struct Finite {
    std::string* out;
    void operator()(const char* key, const double& v) {
      if (out->empty() && !std::isfinite(v)) *out = key;
    }
    void operator()(const char* key, const std::string&) {}
  } finite{&nonfinite};
  WalkParams copy = *this;
  Fields(finite, copy);
  if (!nonfinite.empty()) return bad(nonfinite.c_str(), "must be a finite number");
  if (phase_s < 0.06 || phase_s > 2.0) return bad("phase_s", "must be within 0.06..2 s");
  if (swing_start_fraction < 0 || swing_start_fraction >= swing_end_fraction)
    return bad("swing_start_fraction", "must be 0 or more and below swing_end_fraction");
  if (swing_end_fraction > 1) return bad("swing_end_fraction", "must be at most 1");
  if (step_height_m < 0 || step_height_m > 0.1) return bad("step_height_m", "must be 0..0.1 m");
  if (torso_drop_m < 0 || torso_drop_m > 0.15) return bad("torso_drop_m", "must be 0..0.15 m");
  if (foot_separation_m < 0.08 || foot_separation_m > 0.3)
    return bad("foot_separation_m", "must be 0.08..0.3 m (the feet are 0.08 m wide)");
  if (com_height_m <= 0.05 || com_height_m > 1)
    return bad("com_height_m", "must be above 0.05 and at most 1 m");
  if (sway_m < 0 || sway_m > 0.08) return bad("sway_m", "must be 0..0.08 m");
  if (max_step_forward_m < 0 || max_step_forward_m > 0.2)
    return bad("max_step_forward_m", "must be 0..0.2 m");
  if (max_step_backward_m < 0 || max_step_backward_m > 0.2)
    return bad("max_step_backward_m", "must be 0..0.2 m");
  if (max_step_sideways_m < 0 || max_step_sideways_m > 0.15)
    return bad("max_step_sideways_m", "must be 0..0.15 m");
  if (max_step_turn_deg < 0 || max_step_turn_deg > 45)
    return bad("max_step_turn_deg", "must be 0..45 deg");
  if (step_smoothing <= 0 || step_smoothing > 1)
    return bad("step_smoothing", "must be above 0 and at most 1");
  if (max_step_change_forward_m <= 0) return bad("max_step_change_forward_m", "must be above 0");
  if (max_step_change_sideways_m <= 0) return bad("max_step_change_sideways_m", "must be above 0");
  if (max_step_change_turn_deg <= 0) return bad("max_step_change_turn_deg", "must be above 0");
  if (start_phases < 0 || start_phases > 10) return bad("start_phases", "must be 0..10");
  if (stop_speed_fraction < 0 || stop_speed_fraction >= 1)
    return bad("stop_speed_fraction", "must be 0 or more and below 1");
  if (imu_acc_weight < 0 || imu_acc_weight > 1) return bad("imu_acc_weight", "must be 0..1");
  if (!(imu_acc_tolerance_mps2 > 0)) return bad("imu_acc_tolerance_mps2", "must be above 0");
  if (gyro_yaw_gain < 0) return bad("gyro_yaw_gain", "must be 0 or more");
  if (max_yaw_correction_radps < 0) return bad("max_yaw_correction_radps", "must be 0 or more");
  if (tilt_slow_deg < 0) return bad("tilt_slow_deg", "must be 0 or more");
  if (tilt_stop_deg <= tilt_slow_deg) return bad("tilt_stop_deg", "must be above tilt_slow_deg");
  return "";
}

WalkParams WalkParamsFromJson(const nlohmann::json& j, int type, const std::string& source) {
  if (!j.is_object()) throw InputError(source, 0, "expected a JSON object of walk parameters");
  CheckKeys(j, source, "", true);
  WalkParams p;
  FromRecord(j, source, &p);
  if (const auto t = j.find("types"); t != j.end()) {
    if (!t->is_object())
      throw InputError(source, 0, "field 'types': expected an object keyed by robot type");
    for (auto it = t->begin(); it != t->end(); ++it) {
      const std::string& k = it.key();
      if (k.size() != 1 || k[0] < '0' || k[0] > '4')
        throw InputError(source, 0, "field 'types." + k + "': a robot type is 0..4");
      if (!it->is_object())
        throw InputError(source, 0, "field 'types." + k + "': expected an object");
      CheckKeys(*it, source, "types." + k, false);
      if (k[0] - '0' == type) {
        record_detail::Reader r(*it, source, "types." + k);
        RecordFields<WalkParams>::Visit(r, p);
      } else {
        WalkParams other = p;  // the other types' overrides are checked too
        record_detail::Reader r(*it, source, "types." + k);
        RecordFields<WalkParams>::Visit(r, other);
        if (const std::string e = other.Validate(); !e.empty())
          throw InputError(source, 0, "(type " + k + ") " + e);
      }
    }
  }
  if (const std::string e = p.Validate(); !e.empty())
    throw InputError(source, 0, (type ? "(type " + std::to_string(type) + ") " : "") + e);
  return p;
}

WalkParams LoadWalkParams(const std::string& path, int type) {
  return WalkParamsFromJson(ParseJson(ReadFile(path), path), type, path);
}

nlohmann::json WalkParamsToJson(const WalkParams& p) { return ToRecord(p); }

}  // namespace ksobi::behavior
