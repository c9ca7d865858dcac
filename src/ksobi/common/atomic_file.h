#pragma once
/// Writing a file so that readers see the old or the new contents, never a half-written one.

#include <string>

namespace ksobi {

/// Writes `text` to path + ".tmp", flushes it to disk, then renames it over `path`.
/// Throws InputError naming the path on failure.
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace ksobi
