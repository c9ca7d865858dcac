#pragma once
/// Reading a whole file, and writing one so that readers see the old or the new contents,
/// never a half-written one. Both throw InputError naming the path.

#include <string>

namespace ksobi {

/// The whole contents of `path`. `what` names the file in the error ("file", "the
/// recording", ...): "PATH: cannot open WHAT", "PATH: cannot read WHAT", "PATH: is a
/// directory".
std::string ReadFile(const std::string& path, const std::string& what = "file");

/// Writes `text` to a temporary file beside `path`, flushes it to disk, renames it over
/// `path` and flushes the directory. Throws InputError naming the path (and the system's
/// reason) on failure.
void WriteFileAtomic(const std::string& path, const std::string& text);

/// The resident memory of process `pid` (0 = this one) in kB, from /proc/PID/status
/// (VmRSS); -1 when it cannot be read (no such process, no /proc).
long ResidentKb(int pid = 0);

}  // namespace ksobi
