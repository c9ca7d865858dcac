#include "ksobi/learn/run.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/sim/worlds/worlds.h"

namespace ksobi::learn {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
void OnSignal(int sig) {
  g_signal = sig;
  g_stop = true;
}
using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL, g_previous_term = SIG_DFL;

}  // namespace

StopOnSignals::StopOnSignals() {
  g_stop = false;
  g_signal = 0;
  g_previous_int = std::signal(SIGINT, OnSignal);
  g_previous_term = std::signal(SIGTERM, OnSignal);
}

StopOnSignals::~StopOnSignals() {
  std::signal(SIGINT, g_previous_int == SIG_ERR ? SIG_DFL : g_previous_int);
  std::signal(SIGTERM, g_previous_term == SIG_ERR ? SIG_DFL : g_previous_term);
}

const std::atomic<bool>* StopOnSignals::stop() const { return &g_stop; }
int StopOnSignals::signal() const { return g_signal; }

void WriteRunRecord(const std::string& dir, const std::string& kind, nlohmann::json config) {
  config["record"] = kRecordVersion;
  config["kind"] = kind;
  config["ksobi_version"] = KSOBI_VERSION;
  config["mujoco_version"] = sim::EmbeddedEngineVersion();
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/config.json", config.dump(1) + "\n");
}

namespace {

// "" if the process may create files in `dir`, else the system's reason
std::string CannotWriteIn(const fs::path& dir) {
  return ::access(dir.c_str(), W_OK | X_OK) == 0 ? "" : std::strerror(errno);
}

// what is wrong with `dir` as a new run's directory, "" if nothing
std::string UnfitRunDirectory(const std::string& dir) {
  if (dir.empty()) return "an empty path: give a directory for the run's files";
  std::error_code ec;
  const fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (ec) return "cannot resolve the path: " + ec.message();
  if (p == p.root_path() || fs::weakly_canonical(p, ec) == p.root_path())
    return "is the root directory: give a directory for the run's files (e.g. runs/NAME)";
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) return "exists and is not a directory";
    if (!fs::exists(p / "config.json") && !fs::is_empty(p, ec)) {
      return "is a directory that holds no ksobi run (no config.json) and is not empty: the "
             "run's files would mix with what is there; give a new or empty directory";
    }
    if (const std::string why = CannotWriteIn(p); !why.empty()) return "cannot write in it: " + why;
    return "";
  }
  // a new directory: its nearest existing ancestor must be a directory we may write in
  fs::path a = p.parent_path();
  while (!a.empty() && a != a.root_path() && !fs::exists(a, ec)) a = a.parent_path();
  if (!fs::is_directory(a, ec)) return "cannot be created: " + a.string() + " is not a directory";
  if (const std::string why = CannotWriteIn(a); !why.empty())
    return "cannot be created in " + a.string() + ": " + why;
  return "";
}

void CollectDifferences(const nlohmann::json& a, const nlohmann::json& b, const std::string& at,
                        const std::vector<std::string>& ignored, std::vector<std::string>* out) {
  if (std::find(ignored.begin(), ignored.end(), at) != ignored.end()) return;
  if (a.is_object() && b.is_object()) {
    std::vector<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.push_back(k);
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) keys.push_back(k);
    for (const std::string& k : keys) {
      const std::string key = at.empty() ? k : at + "." + k;
      if (!a.contains(k) || !b.contains(k)) {
        if (std::find(ignored.begin(), ignored.end(), key) == ignored.end()) out->push_back(key);
        continue;
      }
      CollectDifferences(a.at(k), b.at(k), key, ignored, out);
    }
    return;
  }
  if (a != b) out->push_back(at);
}

// the value at a dotted key, null if absent
nlohmann::json At(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json* v = &j;
  size_t from = 0;
  while (from <= key.size()) {
    const size_t dot = std::min(key.find('.', from), key.size());
    const std::string k = key.substr(from, dot - from);
    if (!v->is_object() || !v->contains(k)) return nullptr;
    v = &v->at(k);
    from = dot + 1;
  }
  return *v;
}

const char* const kFinished = "/finished.json";

}  // namespace

void RefuseExistingRun(const std::string& dir) {
  if (const std::string why = UnfitRunDirectory(dir); !why.empty())
    throw InputError(dir.empty() ? "--out" : dir, 0, why);
  if (HoldsCheckpoint(dir))
    throw InputError(dir, 0, "holds a checkpoint already: use --resume, or another --out");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create the directory: " + ec.message());
}

bool HoldsCheckpoint(const std::string& dir) {
  std::error_code ec;
  return fs::exists(dir + "/checkpoint.json", ec);
}

std::vector<std::string> RecordDifferences(const nlohmann::json& a, const nlohmann::json& b,
                                           std::initializer_list<const char*> ignored) {
  std::vector<std::string> out;
  CollectDifferences(a, b, "", std::vector<std::string>(ignored.begin(), ignored.end()), &out);
  return out;
}

void RequireSameConfiguration(const std::string& dir, const nlohmann::json& recorded,
                              const nlohmann::json& given,
                              std::initializer_list<const char*> ignored) {
  const std::vector<std::string> diff = RecordDifferences(recorded, given, ignored);
  if (diff.empty()) return;
  std::string what;
  for (size_t i = 0; i < diff.size() && i < 5; ++i) {
    what += (i ? "; " : "") + diff[i] + ": recorded " + At(recorded, diff[i]).dump() + ", given " +
            At(given, diff[i]).dump();
  }
  if (diff.size() > 5) what += "; and " + std::to_string(diff.size() - 5) + " more";
  throw InputError(dir, 0,
                   "holds a run with another configuration (" + what +
                       "): give the run's options again, --resume " + dir + ", or another --out");
}

void MarkRunFinished(const std::string& dir, const eval::RunSummary& s) {
  const nlohmann::json j = {{"reason", s.reason},
                            {"generations", s.generations},
                            {"evaluations", s.evaluations},
                            {"best_fitness", JsonOrNull(s.best_fitness)}};
  WriteFileAtomic(dir + kFinished, j.dump(1) + "\n");
}

void ClearRunFinished(const std::string& dir) {
  std::error_code ec;
  fs::remove(dir + kFinished, ec);
}

bool RunFinished(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && fs::exists(dir + kFinished, ec);
}

nlohmann::json ReadRunRecord(const std::string& dir) {
  const std::string p = dir + "/config.json";
  if (!fs::exists(p)) throw InputError(p, 0, "missing: not a ksobi run directory");
  const nlohmann::json j = ParseJson(ReadFile(p, "the run's record"), p);
  if (!j.is_object()) throw InputError(p, 0, "expected a JSON object");
  return j;
}

std::string CopyIntoRun(const std::string& dir, const std::string& file, const std::string& name) {
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/" + name, ReadFile(file));
  return name;
}

std::string RunCopy(const nlohmann::json& config, const std::string& dir, const char* copy_key,
                    const std::string& fallback) {
  return config.contains(copy_key) && config.at(copy_key).is_string()
             ? dir + "/" + config.at(copy_key).get<std::string>()
             : fallback;
}

std::unique_ptr<eval::Backend> MakeRunBackend(const std::string& backend,
                                              const eval::WorkerFactory& workers, int threads,
                                              double job_timeout_s,
                                              std::unique_ptr<eval::MpiSession>* mpi,
                                              bool* worker_rank, const RunControl& control) {
  if (backend != "mpi") return eval::MakeThreadBackend(workers, threads);
  *mpi = std::make_unique<eval::MpiSession>(nullptr, nullptr);
  if ((*mpi)->rank() != 0) {
    eval::RunMpiWorker(workers);
    *worker_rank = true;
    return nullptr;
  }
  return eval::MakeMpiBackend(workers, job_timeout_s, control.log);
}

eval::RunSummary RunGenerations(const eval::RunProblem& problem, eval::Backend& backend,
                                const eval::OptimizeConfig& optimize, const std::string& dir,
                                bool resume, const std::string& step, const RunControl& control) {
  std::unique_ptr<eval::OptimizationRun> run =
      resume ? eval::OptimizationRun::Resume(problem, backend, optimize, dir)
             : eval::OptimizationRun::Start(problem, backend, optimize, dir);
  const auto t0 = std::chrono::steady_clock::now();
  int64_t first = -1;
  return run->Run(
      [&](const eval::GenerationStats& st, int total) {
        if (first < 0) first = st.generation - 1;
        Progress p;
        p.step = step;
        p.stats = st;
        p.total_generations = total;
        p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        p.eta_s = p.elapsed_s / std::max<int64_t>(1, st.generation - first) *
                  static_cast<double>(total - st.generation);
        if (control.progress) control.progress(p);
      },
      control.stop);
}

nlohmann::json FlatRecordPart(const nlohmann::json& record,
                              std::initializer_list<const char*> keys) {
  nlohmann::json part = nlohmann::json::object();
  for (const char* k : keys)
    if (record.contains(k)) part[k] = record[k];
  return part;
}

std::string Duration(double s) {
  char b[64];
  if (s < 120)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 7200)
    std::snprintf(b, sizeof b, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(b, sizeof b, "%.1fh", s / 3600);
  return b;
}

}  // namespace ksobi::learn
