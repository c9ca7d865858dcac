#pragma once
/// The searched parameters of an optimization over a configuration struct's named numeric
/// fields (the walk's and the approach's sets): each a dotted key (RecordNumber), its bounds
/// and the optimizer's unit. The one implementation of choosing them by --keys, of their
/// bounds and start, of decoding a vector into the struct, and of the best candidate's record
/// file the objectives keep beside their best set.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ksobi/common/record.h"
#include "ksobi/eval/run_problem.h"

namespace ksobi::learn {

/// One searched parameter: its key, bounds and the optimizer's unit (a step of 1 in CMA-ES's
/// space moves it by `unit`).
struct ParamRange {
  std::string key;
  double lower = 0, upper = 0, unit = 1;
};

/// The ranges of `keys` among `all` (all of them if empty), in the order given; InputError
/// naming --keys for a key not in `all` (listing them: "not a searched WHAT parameter") or one
/// given twice.
std::vector<ParamRange> PickRanges(const std::vector<ParamRange>& all,
                                   const std::vector<std::string>& keys, const std::string& what);
/// Each range's lower bound, upper bound, unit.
std::vector<double> Lowers(const std::vector<ParamRange>& ranges);
std::vector<double> Uppers(const std::vector<ParamRange>& ranges);
std::vector<double> Units(const std::vector<ParamRange>& ranges);

/// The start of a search: each key's value in `seed`, inside its bounds (0 for a key the
/// struct does not have).
template <class C>
std::vector<double> InitialOf(C seed, const std::vector<ParamRange>& ranges) {
  std::vector<double> x;
  for (const ParamRange& r : ranges) {
    const double* v = RecordNumber(&seed, r.key);
    x.push_back(std::clamp(v ? *v : 0.0, r.lower, r.upper));
  }
  return x;
}

/// `x` written into `out` (a copy of the seed), each value clamped to its bounds; false with
/// `*error` on a wrong size ("expected N WHAT parameters, got M"), a value that is not a
/// number ("WHAT parameter 'KEY' is not a number") or a key the struct does not have.
template <class C>
bool SetRanges(const std::vector<double>& x, const std::vector<ParamRange>& ranges,
               const std::string& what, C* out, std::string* error) {
  if (x.size() != ranges.size()) {
    *error = "expected " + std::to_string(ranges.size()) + " " + what + " parameters, got " +
             std::to_string(x.size());
    return false;
  }
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      *error = what + " parameter '" + ranges[i].key + "' is not a number";
      return false;
    }
    double* v = RecordNumber(out, ranges[i].key);
    if (!v) {
      *error = "no " + what + " parameter '" + ranges[i].key + "'";
      return false;
    }
    *v = std::clamp(x[i], ranges[i].lower, ranges[i].upper);
  }
  return true;
}

/// DIR/best_record.json: the record written beside a best set, and read back into `b`
/// (false if there is none).
void WriteBestRecord(const std::string& dir, const nlohmann::json& record);
bool ReadBestRecord(const std::string& dir, eval::BestCandidate* b);

}  // namespace ksobi::learn
