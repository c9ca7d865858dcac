#include "ksobi/results/kick_summary.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/common/json.h"

namespace ksobi::results {

namespace {

using Json = nlohmann::json;

// an integer field that may be absent (-1)
int64_t IntAt(const Json& o, const char* key, const std::string& source, const std::string& ctx) {
  const double x = JsonNumberAt(o, key, source, ctx);
  if (!std::isfinite(x)) return -1;
  if (x != std::floor(x) || std::abs(x) > 9e15)
    throw InputError(source, 0, "field '" + JoinField(ctx, key) + "': expected an integer");
  return static_cast<int64_t>(x);
}

Json RowJson(const KickSummary& k) {
  return {{"name", k.name},
          {"mean_distance", JsonOrNull(k.mean_distance)},
          {"stderr", JsonOrNull(k.stderr_m)},
          {"ci95", {JsonOrNull(k.ci_lo), JsonOrNull(k.ci_hi)}},
          {"fall_rate", JsonOrNull(k.fall_rate)},
          {"failure_rate", JsonOrNull(k.failure_rate)},
          {"trials", k.trials},
          {"fitness", JsonOrNull(k.fitness)},
          {"angle_error_deg", JsonOrNull(k.angle_error_deg)},
          {"angle_error_sd_deg", JsonOrNull(k.angle_error_sd_deg)},
          {"air_distance", JsonOrNull(k.air_distance)},
          {"air_distance_sd", JsonOrNull(k.air_distance_sd)},
          {"kicks_without_failure", k.kicks_without_failure},
          {"max_height", JsonOrNull(k.max_height)}};
}

}  // namespace

std::string SummaryJson(const std::vector<KickSummary>& rows) {
  Json root = Json::object();
  for (const KickSummary& k : rows) root[k.key] = RowJson(k);
  return root.dump(1) + "\n";
}

std::vector<KickSummary> ParseSummary(const std::string& text, const std::string& source) {
  const Json root = ParseJson(text, source);
  if (!root.is_object()) throw InputError(source, 0, "expected a JSON object of kicks");
  std::vector<std::string> keys(kRows.begin(), kRows.end());
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end() && it->is_object())
      keys.push_back(it.key());  // other kicks after the five rows, sorted
  }
  std::vector<KickSummary> out;
  for (const std::string& key : keys) {
    const auto it = root.find(key);
    if (it == root.end() || it->is_null()) continue;
    if (!it->is_object())
      throw InputError(source, 0,
                       "field '" + key + "': expected an object, got " + it->type_name());
    const Json& o = *it;
    KickSummary k;
    k.key = key;
    k.name = JsonStringAt(o, "name", source, key);
    k.mean_distance = JsonNumberAt(o, "mean_distance", source, key);
    k.stderr_m = JsonNumberAt(o, "stderr", source, key);
    if (const auto ci = o.find("ci95"); ci != o.end() && !ci->is_null()) {
      const auto v = JsonNumbers(*ci, 2, source, key + ".ci95");
      k.ci_lo = v[0];
      k.ci_hi = v[1];
    }
    k.fall_rate = JsonNumberAt(o, "fall_rate", source, key);
    k.failure_rate = JsonNumberAt(o, "failure_rate", source, key);
    k.trials = IntAt(o, "trials", source, key);
    k.fitness = JsonNumberAt(o, "fitness", source, key);
    k.angle_error_deg = JsonNumberAt(o, "angle_error_deg", source, key);
    k.angle_error_sd_deg = JsonNumberAt(o, "angle_error_sd_deg", source, key);
    k.air_distance = JsonNumberAt(o, "air_distance", source, key);
    k.air_distance_sd = JsonNumberAt(o, "air_distance_sd", source, key);
    k.kicks_without_failure = IntAt(o, "kicks_without_failure", source, key);
    k.max_height = JsonNumberAt(o, "max_height", source, key);
    out.push_back(std::move(k));
  }
  return out;
}

std::string KickEvalJson(const KickEval& e) {
  Json trials = Json::array(), traj = Json::array();
  for (const Trial& t : e.trials) {
    trials.push_back({{"ball_final", {JsonOrNull(t.x), JsonOrNull(t.y)}},
                      {"angle_offset_deg", JsonOrNull(t.angle_offset_deg)},
                      {"air_distance", JsonOrNull(t.air_distance)},
                      {"max_height", JsonOrNull(t.max_height)},
                      {"seed", t.seed},
                      {"failure", t.failure.empty() ? Json() : Json(t.failure)}});
  }
  for (const auto& p : e.trajectory)
    traj.push_back({JsonOrNull(p[0]), JsonOrNull(p[1]), JsonOrNull(p[2])});
  return Json{{"name", e.name}, {"trials", trials}, {"trajectory", traj}}.dump() + "\n";
}

KickEval ParseKickEval(const std::string& text, const std::string& source, const std::string& key) {
  const Json root = ParseJson(text, source);
  if (!root.is_object()) throw InputError(source, 0, "expected a JSON object");
  KickEval e;
  e.key = key;
  e.name = JsonStringAt(root, "name", source, "");
  if (const auto it = root.find("trials"); it != root.end() && !it->is_null()) {
    if (!it->is_array()) throw InputError(source, 0, "field 'trials': expected an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const Json& t = (*it)[i];
      const std::string ctx = "trials[" + std::to_string(i) + "]";
      if (!t.is_object()) throw InputError(source, 0, "field '" + ctx + "': expected an object");
      Trial tr;
      if (const auto b = t.find("ball_final"); b != t.end() && !b->is_null()) {
        const auto v = JsonNumbers(*b, 2, source, ctx + ".ball_final");
        tr.x = v[0];
        tr.y = v[1];
      }
      tr.angle_offset_deg = JsonNumberAt(t, "angle_offset_deg", source, ctx);
      tr.air_distance = JsonNumberAt(t, "air_distance", source, ctx);
      tr.max_height = JsonNumberAt(t, "max_height", source, ctx);
      if (const auto s = t.find("seed"); s != t.end() && s->is_number_unsigned())
        tr.seed = s->get<uint64_t>();
      if (const auto f = t.find("failure"); f != t.end() && !f->is_null()) {
        if (f->is_string())
          tr.failure = f->get<std::string>();
        else if (f->is_boolean())
          tr.failure = f->get<bool>() ? "failed" : "";
        else
          tr.failure = f->dump();
      }
      e.trials.push_back(std::move(tr));
    }
  }
  if (const auto it = root.find("trajectory"); it != root.end() && !it->is_null()) {
    if (!it->is_array()) throw InputError(source, 0, "field 'trajectory': expected an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const auto v = JsonNumbers((*it)[i], 3, source, "trajectory[" + std::to_string(i) + "]");
      e.trajectory.push_back({v[0], v[1], v[2]});
    }
  }
  return e;
}

}  // namespace ksobi::results
