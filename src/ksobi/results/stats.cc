#include "ksobi/results/stats.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string_view>

#include "ksobi/common/error.h"

namespace ksobi::results {

namespace {

constexpr std::array<const char*, 11> kColumns = {
    "generation", "best",        "mean",     "median", "best_so_far", "sigma",
    "condition",  "evaluations", "failures", "wall_s", "evals_per_s"};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t p = line.find(',', start);
    out.push_back(Trim(line.substr(start, p == std::string_view::npos ? p : p - start)));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

// a number; from_chars also reads the inf, -inf and nan that printf writes
bool ParseNumber(std::string_view s, double& out) {
  if (s.empty()) {
    out = GenerationStats::kNaN;
    return true;
  }
  if (s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

const std::string& StatsCsvHeader() {
  static const std::string h = [] {
    std::string s;
    for (const char* c : kColumns) s += std::string(s.empty() ? "" : ",") + c;
    return s + "\n";
  }();
  return h;
}

std::string FormatStatsRow(const GenerationStats& st) {
  char row[512];
  std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%lld,%.4f,%.2f\n",
                static_cast<long long>(st.generation), st.best, st.mean, st.median, st.best_so_far,
                st.sigma, st.condition, static_cast<long long>(st.evaluations),
                static_cast<long long>(st.failures), st.wall_s, st.evals_per_s);
  return row;
}

std::vector<GenerationStats> ParseStatsCsv(const std::string& text, const std::string& source) {
  std::vector<GenerationStats> rows;
  std::vector<std::string> header;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::map<std::string, int> col;  // column index of each known field (-1 = absent)
  while (std::getline(in, line)) {
    ++line_no;
    if (Trim(line).empty()) continue;
    const auto fields = SplitCommas(line);
    if (header.empty()) {
      for (const auto& f : fields) header.emplace_back(f);
      for (const char* k : kColumns) {
        const auto it = std::find(header.begin(), header.end(), k);
        col[k] = it == header.end() ? -1 : static_cast<int>(it - header.begin());
      }
      for (const char* k : {"generation", "best", "mean"}) {
        if (col[k] < 0) {
          throw InputError(source, line_no,
                           std::string("header lacks column '") + k + "' (got \"" +
                               std::string(Trim(line)) + "\")");
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError(source, line_no,
                       "expected " + std::to_string(header.size()) + " fields, got " +
                           std::to_string(fields.size()));
    }
    std::map<std::string, double> v;
    for (const char* k : kColumns) {
      const int c = col[k];
      double x = GenerationStats::kNaN;
      if (c >= 0 && !ParseNumber(fields[static_cast<size_t>(c)], x)) {
        throw InputError(source, line_no,
                         std::string("column '") + k + "': not a number: \"" +
                             std::string(fields[static_cast<size_t>(c)]) + "\"");
      }
      v[k] = x;
    }
    auto integer = [&](const char* k, bool required) -> int64_t {
      const double x = v[k];
      if (!std::isfinite(x)) {
        if (required)
          throw InputError(source, line_no, std::string("column '") + k + "': expected an integer");
        return 0;
      }
      if (std::abs(x) > 9e15)
        throw InputError(source, line_no, std::string("column '") + k + "': out of range");
      return static_cast<int64_t>(std::llround(x));
    };
    GenerationStats s;
    s.generation = integer("generation", true);
    s.best = v["best"];
    s.mean = v["mean"];
    s.median = v["median"];
    s.best_so_far = v["best_so_far"];
    s.sigma = v["sigma"];
    s.condition = v["condition"];
    s.evaluations = integer("evaluations", false);
    s.failures = integer("failures", false);
    s.wall_s = v["wall_s"];
    s.evals_per_s = v["evals_per_s"];
    rows.push_back(s);
  }
  if (header.empty())
    throw InputError(source, 1, "empty file (expected a header starting \"generation,best,mean\")");
  return rows;
}

std::string StatsCsvUpTo(const std::string& text, int64_t last) {
  std::istringstream in(text);
  std::string line, kept = StatsCsvHeader();
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (std::atoll(line.c_str()) <= last) kept += line + "\n";
  }
  return kept;
}

double TotalWallSeconds(const std::vector<GenerationStats>& rows) {
  double sum = 0;
  bool any = false;
  for (const GenerationStats& r : rows) {
    if (!std::isfinite(r.wall_s)) continue;
    sum += r.wall_s;
    any = true;
  }
  return any ? sum : GenerationStats::kNaN;
}

}  // namespace ksobi::results
