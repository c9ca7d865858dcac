#include "ksobi/learn/param_space.h"

#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"

namespace ksobi::learn {

std::vector<ParamRange> PickRanges(const std::vector<ParamRange>& all,
                                   const std::vector<std::string>& keys, const std::string& what) {
  if (keys.empty()) return all;
  std::vector<ParamRange> out;
  for (const std::string& k : keys) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& r) { return r.key == k; });
    if (it == all.end()) {
      std::string known;
      for (const auto& r : all) known += (known.empty() ? "" : ", ") + r.key;
      throw InputError("--keys: '" + k + "' is not a searched " + what + " parameter (" + known +
                       ")");
    }
    if (std::any_of(out.begin(), out.end(), [&](const auto& r) { return r.key == k; }))
      throw InputError("--keys: '" + k + "' given twice");
    out.push_back(*it);
  }
  return out;
}

namespace {
std::vector<double> Column(const std::vector<ParamRange>& ranges, double ParamRange::*field) {
  std::vector<double> v;
  for (const ParamRange& r : ranges) v.push_back(r.*field);
  return v;
}
}  // namespace

std::vector<double> Lowers(const std::vector<ParamRange>& r) {
  return Column(r, &ParamRange::lower);
}
std::vector<double> Uppers(const std::vector<ParamRange>& r) {
  return Column(r, &ParamRange::upper);
}
std::vector<double> Units(const std::vector<ParamRange>& r) { return Column(r, &ParamRange::unit); }

void WriteBestRecord(const std::string& dir, const nlohmann::json& record) {
  WriteFileAtomic(dir + "/best_record.json", record.dump(1) + "\n");
}

bool ReadBestRecord(const std::string& dir, eval::BestCandidate* b) {
  const std::string path = dir + "/best_record.json";
  if (!std::filesystem::exists(path)) return false;
  const nlohmann::json j = ParseJson(ReadFile(path), path);
  b->fitness = j.value("optimized_fitness", 0.0);
  b->trial_seed = j.value("optimized_trial_seed", uint64_t{0});
  b->generation = j.value("optimized_generation", int64_t{0});
  b->run_seed = j.value("optimized_run_seed", uint64_t{0});
  return true;
}

}  // namespace ksobi::learn
