#pragma once
/// Number formatting shared by the file writers.

#include <charconv>
#include <string>

namespace ksobi {

/// Shortest text that reads back as exactly the same double ("0.3", "-1e-07").
inline std::string ShortestDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace ksobi
