// Many designs from one baseline: `restarts` independent seeded runs of a backend on `threads`
// workers. Results are ordered by restart index and each restart's seed is derived from the
// base seed and its index, so the output does not depend on the number of threads (only a
// time limit can make it depend on timing). Near-duplicate designs are reported once. Once
// DesignOptions::stop is raised no further restart starts; those under way end early
// (`interrupted`) and keep their best design so far.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "ftk/design/best_design.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/math.hpp"
#include "ftk/progress.hpp"
#include "ftk/random.hpp"

namespace ftk::design {

struct BatchDesign {
  int restart = 0;
  std::uint64_t seed = 0;
  DesignResult result;
};

struct BatchOptions {
  int restarts = 1;
  /// Index of the first restart run: restarts first .. first + restarts - 1, each seeded and
  /// started as in a batch from 0, so {first = k, restarts = 1} is restart k of any larger batch
  /// on its own.
  int first = 0;
  int threads = 1;
  double duplicate_tolerance = 1e-3;  ///< designs closer than this in every entry of p are one
  /// When not empty: run exactly these restart indices (each as in a batch from 0) instead of
  /// first .. first + restarts - 1 — a shard of a campaign, or the restarts a resumed run lacks.
  std::vector<int> indices;
  /// Keep near-duplicate designs (a shard keeps every restart; its merge drops them as a single
  /// run does, in restart order).
  bool keep_duplicates = false;
  /// Called (under the lock, in order of completion) with each restart that ran to its end.
  std::function<void(const BatchDesign&)> on_result;
  /// Called (under a lock) after each restart: restarts done, best size so far. For a watcher
  /// on another thread, DesignOptions::progress counts the same and the evaluations.
  std::function<void(int, double)> progress;
};

/// The seed of restart k.
inline std::uint64_t restart_seed(std::uint64_t seed, int k) {
  return k == 0 ? seed : Random::derive(seed, static_cast<std::uint64_t>(k));
}

/// True when two designs have the same parameters to `tol` (twists compared on the circle).
inline bool same_design(const DhTable& x, const DhTable& y, double tol) {
  if (x.dof() != y.dof()) return false;
  for (int i = 0; i < x.dof(); ++i) {
    if (std::abs(x.rows[i].a - y.rows[i].a) > tol || std::abs(x.rows[i].d - y.rows[i].d) > tol ||
        std::abs(angle_diff(x.rows[i].alpha, y.rows[i].alpha)) > tol)
      return false;
  }
  return true;
}

/// Runs `restarts` designs. make_backend(baseline_for_restart, options_for_restart) returns an
/// object with DesignResult run(). Restart 0 starts at the baseline's own configuration, the
/// others at a seeded random one. After a stop (options.stop) the restarts that never started
/// are left out of the result.
template <typename MakeBackend>
std::vector<BatchDesign> run_batch(const DhTable& baseline, const DesignOptions& options,
                                   const BatchOptions& batch, MakeBackend make_backend) {
  const int restarts =
      batch.indices.empty() ? std::max(0, batch.restarts) : static_cast<int>(batch.indices.size());
  std::vector<BatchDesign> out(restarts);
  std::vector<bool> ran(restarts, false);  // written under the lock
  std::atomic<int> next{0};
  std::mutex lock;
  Progress* progress = options.progress;
  if (progress != nullptr) progress->total.store(restarts, std::memory_order_relaxed);
  int done = 0;
  double best = 0;
  const int first = std::max(0, batch.first);
  const auto worker = [&] {
    for (int i = next++; i < restarts; i = next++) {
      if (stop_requested(options.stop)) break;
      const int k = batch.indices.empty() ? first + i : batch.indices[i];
      DesignOptions o = options;
      o.seed = restart_seed(options.seed, k);
      DhTable start = baseline;
      if (k > 0) {
        Random rng(Random::derive(o.seed, 0x57A7));
        for (DhRow& r : start.rows) r.theta = rng.uniform(-kPi, kPi);
      }
      BatchDesign d;
      d.restart = k;
      d.seed = o.seed;
      d.result = make_backend(start, o).run();
      std::lock_guard<std::mutex> guard(lock);
      out[i] = std::move(d);
      ran[i] = true;
      ++done;
      const DesignResult& r = out[i].result;  // its figure: the size, or a region objective's
      const double figure = r.kind == Objective::point ? r.size : r.objective;
      best = std::max(best, figure);
      if (progress != nullptr) {
        progress->offer_best(figure);
        progress->done.fetch_add(1, std::memory_order_relaxed);
      }
      if (batch.on_result) batch.on_result(out[i]);
      if (batch.progress) batch.progress(done, best);
    }
  };
  const int threads = std::clamp(batch.threads, 1, std::max(1, restarts));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  // Near-duplicates once: the first restart that found a design keeps it.
  std::vector<BatchDesign> unique;
  for (int i = 0; i < restarts; ++i) {
    if (!ran[i]) continue;
    BatchDesign& d = out[i];
    bool dup = false;
    for (const BatchDesign& u : unique)
      dup = dup || (!batch.keep_duplicates &&
                    (u.result.status == d.result.status &&
                     same_design(u.result.table, d.result.table, batch.duplicate_tolerance)));
    if (!dup) unique.push_back(std::move(d));
  }
  return unique;
}

}  // namespace ftk::design
