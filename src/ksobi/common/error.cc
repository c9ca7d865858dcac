#include "ksobi/common/error.h"

namespace ksobi {

static std::string Format(const std::string& source, int line, const std::string& what) {
  if (line > 0) return source + ":" + std::to_string(line) + ": " + what;
  return source + ": " + what;
}

InputError::InputError(const std::string& source, int line, const std::string& what)
    : std::runtime_error(Format(source, line, what)) {}

}  // namespace ksobi
