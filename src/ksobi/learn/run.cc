#include "ksobi/learn/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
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

void RefuseExistingRun(const std::string& dir) {
  fs::create_directories(dir);
  if (fs::exists(dir + "/checkpoint.json"))
    throw InputError(dir, 0, "holds a checkpoint already: use --resume, or another --out");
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
