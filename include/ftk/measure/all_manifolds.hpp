// The size of the self-motion manifolds of one location x_d (docs/theory.md §1, §3 "All manifolds
// of a location"): every manifold that multi-start IK finds, traced with all its branches, the
// union of the angle sets, and the fraction of the optimum n·2π.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/manifold_tracer.hpp"
#include "ftk/measure/tracer/exact_circles.hpp"
#include "ftk/random.hpp"

namespace ftk {

struct ManifoldsOptions {
  TraceOptions trace;
  int ik_starts = 32;      ///< random IK starts looking for further manifolds (0: the start's only)
  std::uint64_t seed = 1;  ///< fixes every random choice
  /// Ask, when a start's IK first reaches kEarlyTolerance, whether it already lies on a traced
  /// manifold, and drop it there. The solves that go on are the plain ones, so the manifolds
  /// and sizes are the same either way, bit for bit.
  bool reject_early = true;
  /// Further IK starts, solved and traced before the random ones (one angle per joint): e.g. the
  /// solutions of a nearby location (TraceResult::starts), which lead to its manifolds' nearby
  /// counterparts in a few iterations each, so that fewer random starts are needed there.
  std::vector<Eigen::VectorXd> starts;
};

namespace detail {

/// The task distance to which a start is solved before the on-traced test.
inline constexpr double kEarlyTolerance = 1e-4;

// Whether the full IK solve, continued from its iterate q (task error ‖e‖ ≤ kEarlyTolerance),
// reaches a solution that trace_manifold() finds on a traced manifold, so that the rest of the
// solve can be skipped (docs/theory.md §3 "All manifolds of a location": a start on a traced
// manifold adds nothing). The steps from q on are J⁺_λ e, ‖J⁺‖ = 1/σ_m: the first moves
// η ≤ ‖e‖/σ_m. With ‖∂J/∂θ‖ bounded by the arm's size L, the Newton–Kantorovich condition
// h = L·‖e‖/σ_m² ≤ 1/4 puts the solution the iteration converges to within
// (1 − √(1 − 2h))/h·η ≤ 1.18·η of q; 4η leaves room for the damping and trace_manifold()'s final
// correction. The distance to the traced segments changes by at most the distance moved, so q
// closer than kOnTraced − 4η puts the solution within kOnTraced, where trace_manifold() rejects
// it. Near a singular point (σ_m small) the condition fails or the margin is too wide, and the
// start is solved in full.
template <Task T, int N>
bool on_traced_early(const ManifoldTracer<T, N>& tracer, const Model<N>& model, Data<N>& data,
                     const Eigen::Isometry3d& x_d, const Eigen::Matrix<double, N, 1>& q,
                     double scale) {
  constexpr double on_traced = ManifoldTracer<T, N>::kOnTraced;
  if (!(tracer.distance_to_traced(q, on_traced) < on_traced)) return false;
  compute_kinematics(model, data, q);
  const double e = task_error<T>(x_d, data.tool).norm();
  JacobianGram<T, N> gram(model.dof());
  gram.compute(data);
  const double s2 = gram.sigma_min() * gram.sigma_min();
  if (!(scale * e <= 0.25 * s2)) return false;
  const double within = on_traced - 4 * e / std::sqrt(s2);
  return within > 0 && tracer.distance_to_traced(q, within) < within;
}

}  // namespace detail

/// Traces every manifold of x_d found from `start` (a solution, e.g. the singular
/// configuration), from the IK starts `options.starts` and from `options.ik_starts` seeded random
/// ones (inside the joint limits when options.trace.limits is set). Redundancy 1 only.
template <Task T, int N>
TraceResult trace_manifolds(const Model<N>& model, const Eigen::Isometry3d& x_d,
                            const Eigen::Matrix<double, N, 1>& start,
                            const ManifoldsOptions& options = {}) {
  ManifoldTracer<T, N> tracer(model, options.trace);
  tracer.reset(x_d);
  tracer.trace_manifold(start);
  IkSolver<T, N> ik(model);
  Data<N> data(model);
  const Eigen::Matrix<bool, N, 1> none = Eigen::Matrix<bool, N, 1>::Constant(model.dof(), false);
  const double scale = tracer::arm_scale(model);
  const double early = options.reject_early ? detail::kEarlyTolerance : -1.0;
  const auto on_traced = [&](const auto& q) {
    return detail::on_traced_early(tracer, model, data, x_d, Eigen::Matrix<double, N, 1>(q), scale);
  };
  std::size_t given = 0;
  for (; given < options.starts.size() && !stop_requested(options.trace.stop); ++given) {
    if (options.starts[given].size() != model.dof())
      throw InvalidArgument("trace_manifolds: start " + std::to_string(given + 1) + " has " +
                            std::to_string(options.starts[given].size()) + " angles for " +
                            std::to_string(model.dof()) + " joints");
    Eigen::Matrix<double, N, 1> q = options.starts[given];
    if (ik.solve(x_d, q, none, early, on_traced).converged()) tracer.trace_manifold(q);
  }
  Random rng(Random::derive(options.seed, 0x1f));
  int k = 0;
  for (; k < options.ik_starts && !stop_requested(options.trace.stop); ++k) {
    Eigen::Matrix<double, N, 1> q =
        tracer.limits().template random_configuration<N>(rng, model.dof());
    if (ik.solve(x_d, q, none, early, on_traced).converged()) tracer.trace_manifold(q);
  }
  TraceResult result = tracer.result();
  if (given < options.starts.size() || k < options.ik_starts) {
    // a stop left starts out: manifolds may be missing
    result.interrupted = true;
    result.complete = false;
  }
  return result;
}

}  // namespace ftk
