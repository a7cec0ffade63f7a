// The graph the tracer explores at one location: singular points (nodes) with the branches
// that leave them, the branches still to trace, and which traced pieces form one manifold.
// Two pieces that meet at a singular point are one manifold: a union–find over manifold ids
// joins them, so that a location's manifold count is the number of its connected components.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/tracer/branch_probe.hpp"
#include "ftk/measure/tracer/torus.hpp"
#include "ftk/measure/tracer/trace_result.hpp"

namespace ftk::tracer {

/// A singular point and the branches that leave it (ftk/measure/tracer/branch_probe.hpp).
template <int N>
struct Node {
  using JointVector = Eigen::Matrix<double, N, 1>;
  JointVector theta;
  std::vector<JointVector> dirs, starts;  ///< per branch: unit direction, first point
  std::vector<bool> visited;              ///< per branch: traced, or not to be traced
  std::vector<bool> singular_set;         ///< per branch: it runs inside a singular set
  bool in_set = false;                    ///< lies in a positive-dimensional singular set
  int manifold = 0;
};

/// The node of singular point s_point on `manifold` with the branches that `probe` found, none
/// visited yet.
template <int N>
Node<N> node_of_probe(const Eigen::Matrix<double, N, 1>& s_point, BranchProbe<N>& probe,
                      int manifold) {
  Node<N> node;
  node.theta = s_point;
  node.dirs = std::move(probe.dirs);
  node.starts = std::move(probe.starts);
  node.singular_set = std::move(probe.singular_set);
  node.visited.assign(node.dirs.size(), false);
  node.manifold = manifold;
  for (const bool singular : node.singular_set) node.in_set = node.in_set || singular;
  return node;
}

/// What the tracer reports of a node (rank_deficiency: of J at it).
template <int N>
SingularPoint singular_point_of(const Node<N>& node, int rank_deficiency) {
  SingularPoint sp;
  sp.theta = node.theta;
  sp.rank_deficiency = rank_deficiency;
  sp.branches = static_cast<int>(node.dirs.size());
  sp.in_singular_set = node.in_set;
  sp.manifold = node.manifold;
  return sp;
}

/// The probes stand at distance ρ from the point: covers that short leg too, up to a limit it
/// crosses (linearly: ρ is small); a branch that starts outside the limits is not traced.
template <int N>
void cover_probe_legs(Node<N>& node, const JointLimits& limits, std::vector<ArcSet>& sets) {
  const Eigen::Matrix<double, N, 1>& p = node.theta;
  for (std::size_t c = 0; c < node.dirs.size(); ++c) {
    const Eigen::Matrix<double, N, 1> leg = node.starts[c] - p;
    const double t = limits.inside(p) ? limits.fraction_inside(p, leg) : 0.0;
    if (t < 1) node.visited[c] = true;
    for (int i = 0; i < p.size(); ++i) sets[i].add_step(p[i], p[i] + t * leg[i]);
  }
}

/// A branch of a node still to trace.
struct Job {
  int node;
  int dir;
};

/// The branches still to trace: the branches of singular points first, the walks inside
/// singular sets last (docs/theory.md §3.2, §3.9: a tracer that steps onto a singular set
/// wanders; those walks are bounded and come after everything else).
class BranchQueue {
 public:
  void push(Job job, bool in_singular_set) { (in_singular_set ? last_ : first_).push_back(job); }
  bool empty() const { return first_.empty() && last_.empty(); }
  Job pop() {
    std::deque<Job>& from = !first_.empty() ? first_ : last_;
    const Job job = from.front();
    from.pop_front();
    return job;
  }

 private:
  std::deque<Job> first_, last_;
};

template <int N>
class ManifoldGraph {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  void clear() {
    nodes_.clear();
    parent_.clear();
  }

  /// A new manifold id, in a component of its own.
  int add_manifold() {
    const int id = static_cast<int>(parent_.size());
    parent_.push_back(id);
    return id;
  }
  int root(int a) const {
    while (parent_[a] != a) a = parent_[a];
    return a;
  }
  void join(int a, int b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  /// The number of components: manifolds joined through a singular point count once.
  int count_manifolds() const {
    int c = 0;
    for (int a = 0; a < static_cast<int>(parent_.size()); ++a) c += root(a) == a;
    return c;
  }

  int add_node(Node<N> node) {
    nodes_.push_back(std::move(node));
    return static_cast<int>(nodes_.size()) - 1;
  }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  Node<N>& node(int k) { return nodes_[k]; }
  const Node<N>& node(int k) const { return nodes_[k]; }

  /// The node within 1e-5 (on the torus) of q, or -1.
  int find_node(const JointVector& q) const {
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      if (wrapped<N>(nodes_[k].theta - q).norm() < 1e-5) return static_cast<int>(k);
    return -1;
  }

  /// A branch that arrived at `node` along the unit tangent `incoming` is the reverse of one of
  /// the node's branches (the one within 35° of −incoming, if any): that one needs no tracing.
  void mark_arrival(int node, const JointVector& incoming) {
    if (node < 0) return;
    Node<N>& nd = nodes_[node];
    int best = -1;
    double best_dot = std::cos(deg_to_rad(35));
    for (std::size_t c = 0; c < nd.dirs.size(); ++c) {
      const double dot = -nd.dirs[c].dot(incoming);
      if (dot > best_dot) {
        best_dot = dot;
        best = static_cast<int>(c);
      }
    }
    if (best >= 0) nd.visited[best] = true;
  }

 private:
  std::vector<Node<N>> nodes_;
  std::vector<int> parent_;  // union–find over manifold ids
};

}  // namespace ftk::tracer
