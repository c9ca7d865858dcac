#pragma once
/// Checkpoint files of the CMA-ES: the options and the complete state as JSON text.
///
/// Layout: one JSON object {"format": "ksobi-cmaes-checkpoint", "version": 1, "options":
/// {...}, "state": {...}}, then the trailer line
///   #ksobi-cmaes-checkpoint-end bytes=<length of the JSON part> fnv1a64=<16 hex digits>
/// Doubles are written in their shortest round-trip form (non-finite ones as the strings
/// "inf", "-inf", "nan"), so a loaded state is bit-identical; the generator state is the
/// Rng::ToString text. Stored: m, sigma, C, its eigendecomposition B and D and the update
/// count at which it was taken (so the lazy schedule continues exactly), the paths, all
/// counters, the generator (and its state before the generation in flight, whose samples
/// are redrawn identically on load), the best so far, the termination histories, the
/// restart state, and the results already reported for the generation in flight.
/// Files are written atomically: temporary file in the same directory, fsync, rename,
/// fsync of the directory. A missing trailer (truncated file), a length or checksum
/// mismatch (corrupt file), another format or version, or an inconsistent field is refused
/// with an InputError naming the file and what is wrong.

#include <string>

#include "ksobi/optimize/cmaes.h"

namespace ksobi::optimize {

inline constexpr int kCheckpointVersion = 1;

/// What a checkpoint holds.
struct CheckpointData {
  Options options;
  CmaesState state;
};

/// The checkpoint text (JSON + trailer).
std::string CheckpointToText(const Options& options, const CmaesState& state);
/// Parses and verifies checkpoint text; `source` names it in errors (InputError).
CheckpointData CheckpointFromText(const std::string& text, const std::string& source);

/// Writes CheckpointToText atomically to `path`; InputError on I/O failure.
void WriteCheckpoint(const std::string& path, const Options& options, const CmaesState& state);
/// Reads and verifies `path`; InputError (naming the file) if unreadable, truncated,
/// corrupt or inconsistent.
CheckpointData ReadCheckpoint(const std::string& path);

}  // namespace ksobi::optimize
