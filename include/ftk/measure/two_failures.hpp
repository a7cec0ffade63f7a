// The two-failure measure of a task location (docs/theory.md §6.3). Joints i and j locked at
// (φ_i, φ_j) leave the location reachable iff some configuration on its self-motion manifolds
// has θ_i = φ_i and θ_j = φ_j; A_ij ⊂ T² is that set, and its area fraction |A_ij| / 4π² is 1
// when every pair of locked angles is survivable. The two-failure size is the mean fraction
// over the n(n−1)/2 pairs; the worst pair is reported too. For redundancy r < 2 two locked
// joints leave fewer joints than the task has coordinates, so every fraction is 0 by
// definition (status not_redundant, nothing computed).
//
//   1. Seeds (locked/seeds.hpp): the given configurations (e.g. the manifold samples and the
//      configurations the one-failure measures visited), polished by IK, plus those of a seeded
//      unlocked multi-start IK (`seed_search`).
//   2. Per pair, the K × K grid of locked angles is flooded by continuation from the seeds,
//      with a seeded multi-start at every cell the flood did not reach (pair/pair_sweep.hpp).
//      The fraction is the share of reachable cells.
//
// Every loop is bounded (K² cells, 4 continuation attempts and multistart_seeds + multistart
// cold starts per cell, IK iterations, a budget of IK solves per pair, an optional time limit
// and the stop flag, checked before every solve). Pairs run on options.threads threads; each
// pair depends only on the seeds, the options and its own seeded random stream, so the result
// does not depend on the thread count (unless the time limit cuts it). With options.limits the
// locked angles range over the joints' limits: only the cells inside both limits count, and a
// configuration counts only inside all of them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/locked/locked_ik.hpp"
#include "ftk/measure/locked/seeds.hpp"
#include "ftk/measure/pair/pair_sweep.hpp"
#include "ftk/measure/pair/two_failure_result.hpp"

namespace ftk {

/// The two-failure measure of location x_d (docs/theory.md §6.3) from known configurations
/// `seeds` on its manifolds (each is polished by IK and dropped if it does not reach x_d; more
/// than options.max_given_seeds are thinned evenly).
template <Task T, int N>
TwoFailureResult two_failure_measure(const Model<N>& model, const Eigen::Isometry3d& x_d,
                                     const std::vector<Eigen::Matrix<double, N, 1>>& seeds,
                                     const TwoFailureOptions& options = {}) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  if (!model.all_revolute())
    throw InvalidArgument("ftk::two_failure_measure: every joint must be revolute");
  const int n = model.dof();
  TwoFailureResult result;
  result.dof = n;
  result.redundancy = n - TaskTraits<T>::m;
  result.grid = pair::grid_size(options.step);
  result.step = kTwoPi / result.grid;
  if (result.redundancy < 2) {
    result.status = TwoFailureStatus::not_redundant;
    result.mean = 0;
    return result;
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      PairArea a;
      a.i = i;
      a.j = j;
      result.pairs.push_back(a);
    }
  if (!x_d.matrix().allFinite()) {
    result.status = TwoFailureStatus::invalid_input;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto remaining = [&]() -> double {
    if (!(options.time_limit > 0)) return 0;
    const double left =
        options.time_limit -
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::max(left, 1e-9);
  };

  // 1. Seeds, once for every pair.
  std::vector<JointVector> given;
  const std::size_t keep = static_cast<std::size_t>(std::max(1, options.max_given_seeds));
  if (seeds.size() <= keep) {
    given = seeds;
  } else {
    for (std::size_t k = 0; k < keep; ++k) given.push_back(seeds[k * seeds.size() / keep]);
  }
  const LockedJointOptions seed_opt =
      pair::ik_options(options, options.max_solves_per_pair, remaining());
  std::vector<JointVector> found;
  LockedJointStatus seed_status;
  {
    locked::LockedIk<T, N> ik(model, x_d, seed_opt);
    found = locked::collect_seeds(ik, given, seed_opt, n);
    result.solves = ik.solves();
    seed_status = ik.aborted() ? ik.abort_status() : LockedJointStatus::complete;
  }
  result.seeds = static_cast<int>(found.size());
  if (found.empty()) {
    result.status = seed_status == LockedJointStatus::complete ? TwoFailureStatus::no_solution
                                                               : pair::to_pair_status(seed_status);
    for (PairArea& a : result.pairs) {
      a.status = result.status;
      a.cells = static_cast<long>(result.grid) * result.grid;
    }
    return result;
  }

  // 2. The pairs, on threads; each writes its own slot.
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t p = next.fetch_add(1); p < result.pairs.size(); p = next.fetch_add(1)) {
      const LockedJointOptions ik_opt =
          pair::ik_options(options, options.max_solves_per_pair, remaining());
      pair::PairSweep<T, N> sweep(model, x_d, ik_opt, options, found);
      result.pairs[p] = sweep.run(result.pairs[p].i, result.pairs[p].j);
    }
  };
  const int threads =
      std::clamp(options.threads, 1, std::max(1, static_cast<int>(result.pairs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  // The summary: the most serious status of a pair, the mean and the worst pair.
  result.status = TwoFailureStatus::complete;
  const auto rank = [](TwoFailureStatus s) {
    switch (s) {
      case TwoFailureStatus::interrupted:
        return 3;
      case TwoFailureStatus::time_limit:
        return 2;
      case TwoFailureStatus::budget:
        return 1;
      default:
        return 0;
    }
  };
  double sum = 0;
  for (std::size_t p = 0; p < result.pairs.size(); ++p) {
    const PairArea& a = result.pairs[p];
    if (rank(a.status) > rank(result.status)) result.status = a.status;
    sum += a.fraction;
    result.solves += a.solves;
    if (result.worst < 0 || a.fraction < result.pairs[result.worst].fraction)
      result.worst = static_cast<int>(p);
  }
  result.mean = sum / static_cast<double>(result.pairs.size());
  return result;
}

/// Convenience: the measure from one configuration q0 on a manifold of the location f(q0).
template <Task T, int N>
TwoFailureResult two_failure_measure(const Model<N>& model, const Eigen::Matrix<double, N, 1>& q0,
                                     const TwoFailureOptions& options = {}) {
  Data<N> data(model);
  forward_kinematics(model, data, q0);
  return two_failure_measure<T, N>(model, data.tool, {q0}, options);
}

}  // namespace ftk
