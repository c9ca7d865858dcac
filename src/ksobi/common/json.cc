#include "ksobi/common/json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ksobi/common/error.h"

namespace ksobi {

namespace {

template <typename J>
J Parse(const std::string& text, const std::string& source) {
  try {
    return J::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // 1-based line of the byte where parsing stopped
    const size_t end = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
    std::string msg = e.what();
    if (const size_t p = msg.find("] "); p != std::string::npos) msg = msg.substr(p + 2);
    throw InputError(source, line, "malformed JSON: " + msg);
  }
}

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& source) {
  return Parse<nlohmann::json>(text, source);
}

nlohmann::ordered_json ParseOrderedJson(const std::string& text, const std::string& source) {
  return Parse<nlohmann::ordered_json>(text, source);
}

std::string JoinField(const std::string& ctx, const std::string& key) {
  return ctx.empty() ? key : ctx + "." + key;
}

double JsonNumber(const nlohmann::json& v, const std::string& source, const std::string& field) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) {
    throw InputError(source, 0, "field '" + field + "': expected a number, got " + v.type_name());
  }
  return v.get<double>();
}

double JsonNumberAt(const nlohmann::json& obj, const char* key, const std::string& source,
                    const std::string& ctx) {
  const auto it = obj.find(key);
  return it == obj.end() ? std::numeric_limits<double>::quiet_NaN()
                         : JsonNumber(*it, source, JoinField(ctx, key));
}

std::string JsonStringAt(const nlohmann::json& obj, const char* key, const std::string& source,
                         const std::string& ctx) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return "";
  if (!it->is_string()) {
    throw InputError(
        source, 0,
        "field '" + JoinField(ctx, key) + "': expected a string, got " + it->type_name());
  }
  return it->get<std::string>();
}

std::vector<double> JsonNumbers(const nlohmann::json& v, size_t n, const std::string& source,
                                const std::string& field) {
  if (!v.is_array() || v.size() < n) {
    throw InputError(
        source, 0, "field '" + field + "': expected an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) out.push_back(JsonNumber(v[i], source, field));
  return out;
}

}  // namespace ksobi
