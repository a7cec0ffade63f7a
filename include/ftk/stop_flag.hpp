// A request to stop long work early. Another thread or a signal handler (the tools' SIGINT and
// SIGTERM handlers) sets the flag; every loop that can run long checks it, so that a measure
// or a design run ends within a fraction of a second and keeps what it had. A computation the
// flag cut short says so in its result (`interrupted`, `complete = false`): its figures are
// lower bounds, and a designer never takes them for a design's size.
#pragma once

#include <atomic>

namespace ftk {

/// The flag a caller owns and sets to interrupt; nullptr: never interrupted.
using StopFlag = const std::atomic<bool>*;

/// Whether `stop` has been set.
inline bool stop_requested(StopFlag stop) {
  return stop != nullptr && stop->load(std::memory_order_relaxed);
}

}  // namespace ftk
