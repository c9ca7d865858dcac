#include "ksobi/optimize/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"

namespace ksobi::optimize {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "ksobi-cmaes-checkpoint";
constexpr const char* kTrailer = "#ksobi-cmaes-checkpoint-end";

uint64_t Fnv1a64(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string Hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// ---------------------------------------------------------------------------
// writing

Json D(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

Json Vec(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(D(v[i]));
  return a;
}

Json Vec(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(D(x));
  return a;
}

Json Mat(const Eigen::MatrixXd& m) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < m.size(); ++i) a.push_back(D(m.data()[i]));  // column-major
  return Json{{"rows", m.rows()}, {"cols", m.cols()}, {"data", a}};
}

Json OptionsJson(const Options& o) {
  Json j;
  j["n"] = o.n;
  j["x0"] = Vec(o.x0);
  j["sigma0"] = D(o.sigma0);
  j["lambda"] = o.lambda;
  j["seed"] = o.seed;
  j["lower"] = Vec(o.lower);
  j["upper"] = Vec(o.upper);
  j["maximize"] = o.maximize;
  j["active"] = o.active;
  j["alpha_cov"] = D(o.alpha_cov);
  j["eigen_gap"] = o.eigen_gap;
  j["max_generations"] = o.max_generations;
  j["max_evaluations"] = o.max_evaluations;
  j["target_f"] = D(o.target_f);
  j["max_failed_generations"] = o.max_failed_generations;
  j["max_run_generations"] = o.max_run_generations;
  j["tol_fun"] = D(o.tol_fun);
  j["tol_fun_hist"] = D(o.tol_fun_hist);
  j["tol_x"] = D(o.tol_x);
  j["tol_up_sigma"] = D(o.tol_up_sigma);
  j["tol_fac_up_x"] = D(o.tol_fac_up_x);
  j["max_condition"] = D(o.max_condition);
  j["no_effect_axis"] = o.no_effect_axis;
  j["no_effect_coord"] = o.no_effect_coord;
  j["stagnation"] = o.stagnation;
  j["flat_fitness_generations"] = o.flat_fitness_generations;
  j["max_retries"] = o.max_retries;
  j["rank_ungraded_failures"] = o.rank_ungraded_failures;
  j["restarts"] = ToString(o.restarts);
  j["max_restarts"] = o.max_restarts;
  j["population_factor"] = D(o.population_factor);
  j["check_invariants"] = o.check_invariants;
  return j;
}

Json StateJson(const CmaesState& s) {
  Json j;
  j["lambda"] = s.lambda;
  j["mean"] = Vec(s.mean);
  j["sigma"] = D(s.sigma);
  j["cov"] = Mat(s.cov);
  j["eigvec"] = Mat(s.eigvec);
  j["axis_len"] = Vec(s.axis_len);
  j["p_sigma"] = Vec(s.p_sigma);
  j["p_c"] = Vec(s.p_c);
  j["eigen_update"] = s.eigen_update;
  j["generation"] = s.generation;
  j["evaluations"] = s.evaluations;
  j["failed_evaluations"] = s.failed_evaluations;
  j["retried_evaluations"] = s.retried_evaluations;
  j["run_generation"] = s.run_generation;
  j["run_updates"] = s.run_updates;
  j["run_start_evaluations"] = s.run_start_evaluations;
  j["rng"] = s.rng.ToString();
  j["has_best"] = s.has_best;
  j["best_f"] = D(s.best_f);
  j["best_x"] = Vec(s.best_x);
  j["best_evaluation"] = s.best_evaluation;
  j["run_best_f"] = D(s.run_best_f);
  j["best_history"] = Vec(s.best_history.ToVector());
  j["stag_best"] = Vec(s.stag_best.ToVector());
  j["stag_median"] = Vec(s.stag_median.ToVector());
  j["flat_generations"] = s.flat_generations;
  j["failed_generations"] = s.failed_generations;
  j["numerical_error"] = s.numerical_error;
  j["restarts"] = s.restarts;
  j["run_sigma0"] = D(s.run_sigma0);
  j["small_regime"] = s.small_regime;
  j["large_lambda"] = s.large_lambda;
  j["large_evaluations"] = s.large_evaluations;
  j["small_evaluations"] = s.small_evaluations;
  Json runs = Json::array();
  for (const RunRecord& r : s.runs) {
    runs.push_back(Json{{"lambda", r.lambda},
                        {"sigma0", D(r.sigma0)},
                        {"small_regime", r.small_regime},
                        {"generations", r.generations},
                        {"evaluations", r.evaluations},
                        {"best_f", D(r.best_f)},
                        {"reason", ToString(r.reason)}});
  }
  j["runs"] = runs;
  j["reason"] = ToString(s.reason);
  j["in_flight"] = s.in_flight;
  j["rng_at_ask"] = s.rng_at_ask.ToString();
  j["cand_state"] = s.cand_state;
  j["values"] = Vec(s.values);
  j["retries"] = s.retries;
  j["eval_index"] = s.eval_index;
  return j;
}

// ---------------------------------------------------------------------------
// reading: every accessor names the field in its error

std::string Join(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(source_, 0, "checkpoint field '" + field + "': " + what);
  }

  const Json& Get(const Json& obj, const std::string& prefix, const char* key) const {
    if (!obj.is_object()) Fail(prefix, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(prefix, key), "missing");
    return *it;
  }

  double Double(const Json& v, const std::string& field) const {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    Fail(field, "expected a number");
  }
  double Double(const Json& obj, const std::string& prefix, const char* key) const {
    return Double(Get(obj, prefix, key), Join(prefix, key));
  }

  int64_t Int(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    if (!v.is_number_integer()) Fail(Join(prefix, key), "expected an integer");
    return v.get<int64_t>();
  }
  int Int32(const Json& obj, const std::string& prefix, const char* key) const {
    const int64_t v = Int(obj, prefix, key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      Fail(Join(prefix, key), "out of range");
    }
    return static_cast<int>(v);
  }
  uint64_t UInt(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    if (!v.is_number_unsigned()) Fail(Join(prefix, key), "expected an unsigned integer");
    return v.get<uint64_t>();
  }
  bool Bool(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    if (!v.is_boolean()) Fail(Join(prefix, key), "expected true or false");
    return v.get<bool>();
  }
  std::string String(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    if (!v.is_string()) Fail(Join(prefix, key), "expected a string");
    return v.get<std::string>();
  }
  std::vector<double> Doubles(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    const std::string field = Join(prefix, key);
    if (!v.is_array()) Fail(field, "expected an array");
    std::vector<double> out;
    out.reserve(v.size());
    for (const Json& x : v) out.push_back(Double(x, field));
    return out;
  }
  Eigen::VectorXd Vector(const Json& obj, const std::string& prefix, const char* key) const {
    const std::vector<double> d = Doubles(obj, prefix, key);
    return Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
  }
  template <typename T>
  std::vector<T> Ints(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& v = Get(obj, prefix, key);
    const std::string field = Join(prefix, key);
    if (!v.is_array()) Fail(field, "expected an array");
    std::vector<T> out;
    for (const Json& x : v) {
      if (!x.is_number_integer()) Fail(field, "expected integers");
      out.push_back(x.get<T>());
    }
    return out;
  }
  Eigen::MatrixXd Matrix(const Json& obj, const std::string& prefix, const char* key) const {
    const Json& m = Get(obj, prefix, key);
    const std::string field = Join(prefix, key);
    const int64_t rows = Int(m, field, "rows"), cols = Int(m, field, "cols");
    const std::vector<double> d = Doubles(m, field, "data");
    if (rows < 0 || cols < 0 || static_cast<int64_t>(d.size()) != rows * cols) {
      Fail(field, "data size does not match rows x cols");
    }
    return Eigen::Map<const Eigen::MatrixXd>(d.data(), rows, cols);
  }
  Rng RngState(const Json& obj, const std::string& prefix, const char* key, uint64_t seed) const {
    Rng rng(seed);
    if (!rng.FromString(String(obj, prefix, key)))
      Fail(Join(prefix, key), "malformed generator state");
    return rng;
  }
  TerminationReason Reason(const Json& obj, const std::string& prefix, const char* key) const {
    TerminationReason r;
    if (!TerminationReasonFromString(String(obj, prefix, key), &r)) {
      Fail(Join(prefix, key), "unknown termination reason");
    }
    return r;
  }

 private:
  std::string source_;
};

Options OptionsFromJson(const Reader& r, const Json& j) {
  const std::string p = "options";
  Options o;
  o.n = r.Int32(j, p, "n");
  o.x0 = r.Vector(j, p, "x0");
  o.sigma0 = r.Double(j, p, "sigma0");
  o.lambda = r.Int32(j, p, "lambda");
  o.seed = r.UInt(j, p, "seed");
  o.lower = r.Vector(j, p, "lower");
  o.upper = r.Vector(j, p, "upper");
  o.maximize = r.Bool(j, p, "maximize");
  o.active = r.Bool(j, p, "active");
  o.alpha_cov = r.Double(j, p, "alpha_cov");
  o.eigen_gap = r.Int32(j, p, "eigen_gap");
  o.max_generations = r.Int(j, p, "max_generations");
  o.max_evaluations = r.Int(j, p, "max_evaluations");
  o.target_f = r.Double(j, p, "target_f");
  o.max_failed_generations = r.Int32(j, p, "max_failed_generations");
  o.max_run_generations = r.Int(j, p, "max_run_generations");
  o.tol_fun = r.Double(j, p, "tol_fun");
  o.tol_fun_hist = r.Double(j, p, "tol_fun_hist");
  o.tol_x = r.Double(j, p, "tol_x");
  o.tol_up_sigma = r.Double(j, p, "tol_up_sigma");
  o.tol_fac_up_x = r.Double(j, p, "tol_fac_up_x");
  o.max_condition = r.Double(j, p, "max_condition");
  o.no_effect_axis = r.Bool(j, p, "no_effect_axis");
  o.no_effect_coord = r.Bool(j, p, "no_effect_coord");
  o.stagnation = r.Bool(j, p, "stagnation");
  o.flat_fitness_generations = r.Int32(j, p, "flat_fitness_generations");
  o.max_retries = r.Int32(j, p, "max_retries");
  o.rank_ungraded_failures = r.Bool(j, p, "rank_ungraded_failures");
  if (!RestartStrategyFromString(r.String(j, p, "restarts"), &o.restarts)) {
    r.Fail("options.restarts", "expected none, ipop or bipop");
  }
  o.max_restarts = r.Int32(j, p, "max_restarts");
  o.population_factor = r.Double(j, p, "population_factor");
  o.check_invariants = r.Bool(j, p, "check_invariants");
  const std::string error = o.Validate();
  if (!error.empty()) r.Fail("options", error);
  return o;
}

History HistoryFromValues(const std::vector<double>& values) {
  History h(static_cast<int>(values.size()));
  h.Assign(values);
  return h;
}

CmaesState StateFromJson(const Reader& r, const Json& j, uint64_t seed) {
  const std::string p = "state";
  CmaesState s;
  s.lambda = r.Int32(j, p, "lambda");
  s.mean = r.Vector(j, p, "mean");
  s.sigma = r.Double(j, p, "sigma");
  s.cov = r.Matrix(j, p, "cov");
  s.eigvec = r.Matrix(j, p, "eigvec");
  s.axis_len = r.Vector(j, p, "axis_len");
  s.p_sigma = r.Vector(j, p, "p_sigma");
  s.p_c = r.Vector(j, p, "p_c");
  s.eigen_update = r.Int(j, p, "eigen_update");
  s.generation = r.Int(j, p, "generation");
  s.evaluations = r.Int(j, p, "evaluations");
  s.failed_evaluations = r.Int(j, p, "failed_evaluations");
  s.retried_evaluations = r.Int(j, p, "retried_evaluations");
  s.run_generation = r.Int(j, p, "run_generation");
  s.run_updates = r.Int(j, p, "run_updates");
  s.run_start_evaluations = r.Int(j, p, "run_start_evaluations");
  s.rng = r.RngState(j, p, "rng", seed);
  s.has_best = r.Bool(j, p, "has_best");
  s.best_f = r.Double(j, p, "best_f");
  s.best_x = r.Vector(j, p, "best_x");
  s.best_evaluation = r.Int(j, p, "best_evaluation");
  s.run_best_f = r.Double(j, p, "run_best_f");
  s.best_history = HistoryFromValues(r.Doubles(j, p, "best_history"));
  s.stag_best = HistoryFromValues(r.Doubles(j, p, "stag_best"));
  s.stag_median = HistoryFromValues(r.Doubles(j, p, "stag_median"));
  s.flat_generations = r.Int32(j, p, "flat_generations");
  s.failed_generations = r.Int32(j, p, "failed_generations");
  s.numerical_error = r.Bool(j, p, "numerical_error");
  s.restarts = r.Int32(j, p, "restarts");
  s.run_sigma0 = r.Double(j, p, "run_sigma0");
  s.small_regime = r.Bool(j, p, "small_regime");
  s.large_lambda = r.Int32(j, p, "large_lambda");
  s.large_evaluations = r.Int(j, p, "large_evaluations");
  s.small_evaluations = r.Int(j, p, "small_evaluations");
  const Json& runs = r.Get(j, p, "runs");
  if (!runs.is_array()) r.Fail("state.runs", "expected an array");
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string q = "state.runs[" + std::to_string(i) + "]";
    RunRecord rec;
    rec.lambda = r.Int32(runs[i], q, "lambda");
    rec.sigma0 = r.Double(runs[i], q, "sigma0");
    rec.small_regime = r.Bool(runs[i], q, "small_regime");
    rec.generations = r.Int(runs[i], q, "generations");
    rec.evaluations = r.Int(runs[i], q, "evaluations");
    rec.best_f = r.Double(runs[i], q, "best_f");
    rec.reason = r.Reason(runs[i], q, "reason");
    s.runs.push_back(rec);
  }
  s.reason = r.Reason(j, p, "reason");
  s.in_flight = r.Bool(j, p, "in_flight");
  s.rng_at_ask = r.RngState(j, p, "rng_at_ask", seed);
  s.cand_state = r.Ints<int>(j, p, "cand_state");
  s.values = r.Doubles(j, p, "values");
  s.retries = r.Ints<int>(j, p, "retries");
  s.eval_index = r.Ints<int64_t>(j, p, "eval_index");
  return s;
}

}  // namespace

std::string CheckpointToText(const Options& options, const CmaesState& state) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kCheckpointVersion;
  j["options"] = OptionsJson(options);
  j["state"] = StateJson(state);
  const std::string body = j.dump(1) + "\n";
  return body + kTrailer + " bytes=" + std::to_string(body.size()) +
         " fnv1a64=" + Hex64(Fnv1a64(body)) + "\n";
}

CheckpointData CheckpointFromText(const std::string& text, const std::string& source) {
  auto fail = [&](const std::string& what) { throw InputError(source, 0, what); };
  if (text.empty()) fail("empty file, not a CMA-ES checkpoint");

  // trailer: the last line, "#ksobi-cmaes-checkpoint-end bytes=N fnv1a64=H"
  const std::string marker = std::string("\n") + kTrailer + " ";
  const size_t pos = text.rfind(marker);
  if (pos == std::string::npos || text.back() != '\n') {
    fail("checkpoint is truncated: the end marker line '" + std::string(kTrailer) +
         " ...' is missing");
  }
  const std::string body = text.substr(0, pos + 1);
  const std::string trailer = text.substr(pos + 1, text.size() - pos - 2);
  unsigned long long bytes = 0;
  char hex[17] = {0};
  const std::string pattern = std::string(kTrailer) + " bytes=%llu fnv1a64=%16[0-9a-f]";
  if (std::sscanf(trailer.c_str(), pattern.c_str(), &bytes, hex) != 2 ||
      trailer != std::string(kTrailer) + " bytes=" + std::to_string(bytes) + " fnv1a64=" + hex) {
    fail("checkpoint end marker is malformed: '" + trailer + "'");
  }
  if (bytes != body.size()) {
    fail("checkpoint is truncated or corrupt: " + std::to_string(body.size()) +
         " bytes before the end marker, the marker says " + std::to_string(bytes));
  }
  const std::string computed = Hex64(Fnv1a64(body));
  if (computed != hex) {
    fail("checkpoint is corrupt: checksum mismatch (stored fnv1a64 " + std::string(hex) +
         ", computed " + computed + ")");
  }

  Json j;
  try {
    j = Json::parse(body);
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("checkpoint is not valid JSON: ") + e.what());
  }
  const Reader r(source);
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat) {
    fail("not a ksobi CMA-ES checkpoint (format field missing or different)");
  }
  const int64_t version = r.Int(j, "", "version");
  if (version != kCheckpointVersion) {
    fail("unsupported checkpoint version " + std::to_string(version) + " (this build reads " +
         std::to_string(kCheckpointVersion) + ")");
  }
  CheckpointData data;
  data.options = OptionsFromJson(r, r.Get(j, "", "options"));
  data.state = StateFromJson(r, r.Get(j, "", "state"), data.options.seed);
  return data;
}

void WriteCheckpoint(const std::string& path, const Options& options, const CmaesState& state) {
  WriteFileAtomic(path, CheckpointToText(options, state));
}

CheckpointData ReadCheckpoint(const std::string& path) {
  return CheckpointFromText(ReadFile(path, "the checkpoint"), path);
}

}  // namespace ksobi::optimize
