#pragma once
/// Exceptions for bad input at the edges (files, configs, CLI, network).

#include <stdexcept>
#include <string>

namespace ksobi {

/// Bad input: the message names the source (file:line or field) and what is wrong.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  /// "source:line: what" (line omitted when <= 0).
  InputError(const std::string& source, int line, const std::string& what);
};

}  // namespace ksobi
