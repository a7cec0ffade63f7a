// Locked-joint measure of a task location (docs/theory.md §3.4): the physical meaning of the size
// of the self-motion manifolds. Joint i locked at angle φ still lets the arm reach x_d iff φ is
// one of the values joint i takes on some self-motion manifold of x_d, so A_i = { φ : the IK
// problem with θ_i = φ has a solution } (eq. 3.2) and size(x_d) = Σ_i |A_i|, over all manifolds
// of x_d.
//
//   1. Seeds (locked/seeds.hpp): the given solutions, polished by IK, plus those of a seeded
//      unlocked multi-start IK (`seed_search`) that finds the other manifolds of x_d.
//   2. Per joint, sweep φ over a grid of resolution `step` by continuation from every seed
//      (locked/sweep.hpp, locked/sweep_grid.hpp), with bisection at every boundary between a
//      reachable and an unreachable grid point and multi-start IK where continuation fails.
//      An interval counts only when a continuation step crossed it (or bisection reached into
//      it), so A_i is a union of certified arcs, exact to `boundary_tolerance` at its ends;
//      gaps narrower than the grid step between two reachable grid points are found only where
//      continuation across them fails.
//
// Every loop is bounded (grid size, bisection depth, IK iterations, a global budget of IK
// solves and an optional time limit, locked/locked_ik.hpp); the result is deterministic for a
// given seed unless the time limit cuts it short. With options.limits, a solution counts only
// inside the model's joint limits (JointLimits), so the bisection finds where the manifold is
// cut by a limit, and A_i lies in joint i's arc; without, A_i is on the full circle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/locked/locked_joint_result.hpp"
#include "ftk/measure/locked/sweep.hpp"

namespace ftk {

/// The locked-joint measure of location x_d (docs/theory.md §3.4) from known solutions `seeds`
/// (configurations with f(q) = x_d; each is polished by IK and dropped if it does not reach
/// x_d). Set options.seed_search > 0 to also look for solutions on other manifolds.
template <Task T, int N>
LockedJointResult<N> locked_joint_measure(const Model<N>& model, const Eigen::Isometry3d& x_d,
                                          const std::vector<Eigen::Matrix<double, N, 1>>& seeds,
                                          const LockedJointOptions& options = {}) {
  if (!model.all_revolute())
    throw InvalidArgument("ftk::locked_joint_measure: every joint must be revolute");
  const int n = model.dof();
  LockedJointResult<N> result;
  result.sets.assign(n, ArcSet());
  result.ranges = Eigen::VectorXd::Zero(n);
  result.witnesses.assign(n, {});
  if (!x_d.matrix().allFinite()) {
    result.status = LockedJointStatus::invalid_input;
    return result;
  }
  locked::LockedJointSweep<T, N> sweep(model, x_d, options, result);
  sweep.collect_seeds(seeds);
  if (!sweep.has_seeds()) {
    result.status = sweep.aborted() ? sweep.abort_status() : LockedJointStatus::no_solution;
    return result;
  }
  sweep.add_exact_circles(model);
  for (int i = 0; i < n && !sweep.aborted(); ++i) sweep.sweep_joint(i);
  result.status = sweep.abort_status();
  const JointLimits limits(model, options.limits);
  for (int i = 0; i < n; ++i) {
    result.sets[i] = limits.clip(i, result.sets[i]);  // drops rounding beyond a limit
    const double r = result.sets[i].measure();
    result.ranges[i] = std::isfinite(r) ? r : 0.0;
  }
  result.size = result.ranges.sum();
  return result;
}

/// Convenience: the measure from one configuration q0 on the manifold of interest.
template <Task T, int N>
LockedJointResult<N> locked_joint_measure(const Model<N>& model,
                                          const Eigen::Matrix<double, N, 1>& q0,
                                          const LockedJointOptions& options = {}) {
  Data<N> data(model);
  forward_kinematics(model, data, q0);
  return locked_joint_measure<T, N>(model, data.tool, {q0}, options);
}

}  // namespace ftk
