// The size of the self-motion manifolds of one location x_d (docs/theory.md §1, §3 "All manifolds
// of a location"): every manifold that multi-start IK finds, traced with all its branches, the
// union of the angle sets, and the fraction of the optimum n·2π.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/manifold_tracer.hpp"
#include "ftk/random.hpp"

namespace ftk {

struct ManifoldsOptions {
  TraceOptions trace;
  int ik_starts = 32;      ///< random IK starts looking for further manifolds (0: the start's only)
  std::uint64_t seed = 1;  ///< fixes every random choice
};

/// Traces every manifold of x_d found from `start` (a solution, e.g. the singular
/// configuration) and from `options.ik_starts` seeded random IK starts (inside the joint
/// limits when options.trace.limits is set). Redundancy 1 only.
template <Task T, int N>
TraceResult trace_manifolds(const Model<N>& model, const Eigen::Isometry3d& x_d,
                            const Eigen::Matrix<double, N, 1>& start,
                            const ManifoldsOptions& options = {}) {
  ManifoldTracer<T, N> tracer(model, options.trace);
  tracer.reset(x_d);
  tracer.trace_manifold(start);
  IkSolver<T, N> ik(model);
  Random rng(Random::derive(options.seed, 0x1f));
  int k = 0;
  for (; k < options.ik_starts && !stop_requested(options.trace.stop); ++k) {
    Eigen::Matrix<double, N, 1> q =
        tracer.limits().template random_configuration<N>(rng, model.dof());
    if (ik.solve(x_d, q).converged()) tracer.trace_manifold(q);
  }
  TraceResult result = tracer.result();
  if (k < options.ik_starts) {  // a stop left starts out: manifolds may be missing
    result.interrupted = true;
    result.complete = false;
  }
  return result;
}

}  // namespace ftk
