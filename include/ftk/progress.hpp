// Counters of long work that another thread may read while it runs (a tool's heartbeat on
// stderr): the designer's restarts and evaluations, --find-max's starts, and the best size so
// far. The work only adds to them; nothing it computes reads them back, so a result never
// depends on whether anyone watches. Options point at one (nullptr: none is kept).
#pragma once

#include <atomic>
#include <cmath>
#include <limits>

namespace ftk {

struct Progress {
  /// Units of work finished: restarts of a design batch, or starts of a --find-max search.
  std::atomic<long> done{0};
  /// Units in all, set when the work begins (0 until then).
  std::atomic<long> total{0};
  /// Size evaluations of the designer, over every restart.
  std::atomic<long> evaluations{0};
  /// The largest size seen so far [rad]; NaN until the first.
  std::atomic<double> best{std::numeric_limits<double>::quiet_NaN()};

  /// Raises `best` to `size` if that is larger (or the first). Safe from any thread.
  void offer_best(double size) {
    if (!std::isfinite(size)) return;
    double seen = best.load(std::memory_order_relaxed);
    while ((std::isnan(seen) || size > seen) &&
           !best.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
    }
  }
};

}  // namespace ftk
