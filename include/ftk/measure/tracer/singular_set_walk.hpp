// Inside a positive-dimensional singular set (docs/theory.md §3.2 "Trace the manifold"): whether
// a point lies in a set walked before, and the bounded straight walk the tracer takes through a
// set instead of a branch. Every point of such a set has a null space of dimension ≥ 2, so no
// null vector is the tangent of a curve there (the PA-10's torus of singular points; a location
// at the edge of what some joint can reach, where the whole manifold is singular).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/tracer/branch_probe.hpp"
#include "ftk/measure/tracer/corrector.hpp"
#include "ftk/measure/tracer/coverage.hpp"
#include "ftk/measure/tracer/limit_cut.hpp"
#include "ftk/measure/tracer/manifold_graph.hpp"
#include "ftk/measure/tracer/trace_result.hpp"

namespace ftk::tracer {

/// The index of a node of `graph` in a singular set that q is joined to inside that set, or -1.
template <Task T, int N>
int singular_set_of(Corrector<T, N>& corrector, const ManifoldGraph<N>& graph,
                    const Eigen::Matrix<double, N, 1>& q, double step_max) {
  for (int k = 0; k < graph.node_count(); ++k)
    if (graph.node(k).in_set && joined_in_singular_set(corrector, q, graph.node(k).theta, step_max))
      return k;
  return -1;
}

/// Which of a new node's directions inside a singular set are walked: at most
/// options.max_singular_set_walks, and where the node lies in a set walked before (`known_set`)
/// only those whose probe is further than 0.3·ρ from the polylines traced so far
/// (distance(θ, enough), as TracedRecord::distance): a manifold that is singular everywhere
/// consists of several curves that cross, each to be walked. The others are marked visited.
template <int N, class Distance>
void choose_set_walks(Node<N>& node, bool known_set, const TraceOptions& options,
                      Distance&& distance) {
  const double on_traced = 0.3 * options.probe_radius;
  int walks = 0;
  for (std::size_t c = 0; c < node.dirs.size(); ++c) {
    if (!node.singular_set[c]) continue;
    const bool walked = known_set && distance(node.starts[c], on_traced) < on_traced;
    if (walked || walks++ >= options.max_singular_set_walks) node.visited[c] = true;
  }
}

/// Nothing is left for a walk along t to learn once every joint it moves is full.
template <int N>
bool moved_joints_full(const Eigen::Matrix<double, N, 1>& t, const BranchCoverage<N>& cov,
                       const std::vector<ArcSet>& sets) {
  for (int i = 0; i < t.size(); ++i)
    if (std::abs(t[i]) > 1e-3 && !(cov.hi()[i] - cov.lo()[i] >= kTwoPi || sets[i].is_full()))
      return false;
  return true;
}

/// Straight walk inside a singular set from `from` through q, bounded in length
/// (options.singular_set_length) and by the step budget (result.steps). Every point is
/// corrected onto f(θ) = x_d with correct_in_set(), since Newton converges only linearly at a
/// fold; the walk ends where a correction fails or turns back, at a joint limit, or once every
/// joint it moves is full. keep(θ, s, cond) records each sample (cond only where
/// options.record_samples asks for the samples: an SVD per sample); the joint ranges swept are
/// added to result.sets.
template <Task T, int N, class Keep>
void walk_singular_set(Corrector<T, N>& corrector, const JointLimits& limits,
                       const TraceOptions& options, const Eigen::Matrix<double, N, 1>& from,
                       Eigen::Matrix<double, N, 1> q, TraceResult& result, Keep&& keep) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  keep(from, 0.0, kInf);
  BranchCoverage<N> cov(from);
  JointVector t = (q - from).normalized();
  double s = (q - from).norm();
  cov.step(from, q, s);
  keep(q, s, kInf);
  const double gamma = options.step_max;
  for (int k = 0; s < options.singular_set_length && result.steps < options.max_steps; ++k) {
    if (k % 16 == 15 && moved_joints_full<N>(t, cov, result.sets)) break;
    JointVector next = q + gamma * t;
    if (!corrector.correct_in_set(next, gamma, options.fold_tolerance)) break;
    const bool cut = cut_at_limit(corrector, limits, options.step_min, q, next);
    const JointVector d = next - q;
    const double ds = d.norm();
    if (!cut && (ds < 0.25 * gamma || d.dot(t) < 0.5 * ds)) break;
    ++result.steps;
    cov.step(q, next, ds);
    s += ds;
    keep(next, s, options.record_samples ? corrector.svd().condition_number() : kInf);
    if (cut) break;
    t = d / ds;
    q = next;
  }
  cov.add_to(result.sets);
}

}  // namespace ftk::tracer
