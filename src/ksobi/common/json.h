#pragma once
/// Reading JSON files with errors that name the file, its line and the field: the one parser
/// front end of every ksobi reader (runs, skills, reductions, formations, reports).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ksobi {

/// Parses `text`; a syntax error throws InputError(source, line, "malformed JSON: ...").
nlohmann::json ParseJson(const std::string& text, const std::string& source);
/// The same, keeping the objects' key order (tables that follow the file).
nlohmann::ordered_json ParseOrderedJson(const std::string& text, const std::string& source);

/// "ctx.key", or "key" without a context.
std::string JoinField(const std::string& ctx, const std::string& key);
/// A number; null reads as NaN (NaN and inf are written as null). Anything else throws
/// InputError(source, 0, "field 'F': expected a number, got T").
double JsonNumber(const nlohmann::json& v, const std::string& source, const std::string& field);
/// obj[key] as a number; NaN when absent.
double JsonNumberAt(const nlohmann::json& obj, const char* key, const std::string& source,
                    const std::string& ctx);
/// obj[key] as a string; "" when absent or null.
std::string JsonStringAt(const nlohmann::json& obj, const char* key, const std::string& source,
                         const std::string& ctx);
/// The first `n` numbers of an array of at least `n`.
std::vector<double> JsonNumbers(const nlohmann::json& v, size_t n, const std::string& source,
                                const std::string& field);
/// A double as JSON: null for NaN and inf (JSON has neither).
inline nlohmann::json JsonOrNull(double v) {
  return v - v == 0 ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace ksobi
