#pragma once
/// Seeded trials on several worlds at once: every thread owns one world from the factory and
/// takes the next trial until none is left. The trial's own function must depend only on its
/// index (its seed), so the results do not depend on the thread count. The one pool the
/// evaluation verbs (kicks, the kick-off, walk courses, get-ups) share.

#include <functional>

#include "ksobi/sim/simulator.h"

namespace ksobi::sim {

/// Runs `trial(world, i)` for i in [0, trials) on min(threads, trials) threads (at least one:
/// the calling thread), each with its own world from `make_world`. An exception from a
/// trial is rethrown here after every thread has stopped.
void RunTrials(const WorldFactory& make_world, int trials, int threads,
               const std::function<void(Simulator& world, int trial)>& trial);

}  // namespace ksobi::sim
