#pragma once
// a run directory for a learn test: a fresh path under the system's temp directory (not
// created: a new run makes it), removed with everything in it at the end

#include <unistd.h>

#include <filesystem>
#include <string>

namespace ksobi::learn::testing {

struct TempDir {
  std::string path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("ksobi_learn_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  static inline int counter = 0;
};

}  // namespace ksobi::learn::testing
