// Tracing the self-motion manifolds of a location x_d for redundancy 1 (n = m + 1), with every
// branch (docs/theory.md §3.2 "Trace the manifold").
//
// From a solution q of f(q) = x_d:
//   1. Follow the curve both ways from q by eq. 6 as predictor and corrector
//      (tracer/corrector.hpp): θ ← θ + γ·v̂, then Newton with J⁺ back onto f(θ) = x_d.
//   2. A branch ends where it closes on its start, at a joint limit (tracer/limit_cut.hpp), at
//      a budget, or at a singular point: where σ_m heads for zero the tracer locates the point
//      by Newton along the curve (tracer/branch_probe.hpp). Where no step is accepted, or the
//      steps crawl, near a point of small σ_m (a degenerate singular point) that point counts as
//      singular too.
//   3. At a singular point, probe the null space for the branches that leave it and queue them
//      (tracer/branch_probe.hpp, tracer/manifold_graph.hpp); a branch that arrives at a known
//      point joins its manifold to that point's.
//   4. Trace the queued branches, those of singular points first; walk the directions that lie
//      in a positive-dimensional singular set (the PA-10's torus) last, in straight lines of
//      bounded length, without branching (tracer/singular_set_walk.hpp). The circles that the
//      axes make exact (tracer/exact_circles.hpp) are added whole at starts and singular points.
// Along every branch each joint's unwrapped angle sweeps [min, max], which is added to A_i
// (tracer/coverage.hpp); every sample is kept (tracer/traced_record.hpp), so that a later start
// on a manifold already traced is recognised by its distance to the traced segments.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "ftk/error.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/tracer/branch_probe.hpp"
#include "ftk/measure/tracer/corrector.hpp"
#include "ftk/measure/tracer/coverage.hpp"
#include "ftk/measure/tracer/exact_circles.hpp"
#include "ftk/measure/tracer/limit_cut.hpp"
#include "ftk/measure/tracer/manifold_graph.hpp"
#include "ftk/measure/tracer/singular_set_walk.hpp"
#include "ftk/measure/tracer/torus.hpp"
#include "ftk/measure/tracer/trace_result.hpp"
#include "ftk/measure/tracer/traced_record.hpp"

namespace ftk {

template <Task T, int N = Eigen::Dynamic>
class ManifoldTracer {
 public:
  static constexpr int m = TaskTraits<T>::m;
  using JointVector = Eigen::Matrix<double, N, 1>;
  using Transform = Eigen::Isometry3d;
  /// How close to the traced polylines a start lies on a manifold traced already [rad].
  static constexpr double kOnTraced = 2e-3;

  ManifoldTracer(const Model<N>& model, TraceOptions options = {})
      : options_(options),
        limits_(model, options.limits),
        corrector_(model, options),
        model_(&model),
        scale_(tracer::arm_scale(model)),
        n_(model.dof()),
        // Indexed for the on-traced tests' radii (starts here, probes in choose_set_walks) and
        // for segments of up to a step.
        traced_(std::max(kOnTraced, 0.3 * options.probe_radius), options.step_max) {
    if (n_ != m + 1)
      throw InvalidArgument("ManifoldTracer: redundancy 1 needs n = m + 1 joints (n = " +
                            std::to_string(n_) + ", m = " + std::to_string(m) + ")");
    reset(Transform::Identity());
  }

  /// Starts a new location: forgets everything traced.
  void reset(const Transform& x_d) {
    corrector_.set_target(x_d);
    result_ = TraceResult();
    result_.sets.assign(n_, ArcSet());
    traced_.clear();
    graph_.clear();
  }

  const TraceResult& result() const { return result_; }
  const TraceOptions& options() const { return options_; }
  const JointLimits& limits() const { return limits_; }

  /// Distance (on the torus) from q to the traced polylines; with enough > 0 it stops at the
  /// first sample or segment closer than `enough` and returns that distance, or else some
  /// distance ≥ enough (tracer::TracedRecord::distance).
  double distance_to_traced(const JointVector& q, double enough = 0) const {
    return traced_.distance(q, enough);
  }

  /// Traces the whole manifold through q (a solution of f(q) = x_d), with all its branches.
  /// Returns false, tracing nothing, when q lies on a manifold traced before or is no solution.
  bool trace_manifold(JointVector q, double on_traced_tolerance = kOnTraced) {
    if (!q.allFinite() || !corrector_.correct(q, 0.1) || !limits_.inside(q)) return false;
    if (distance_to_traced(q, on_traced_tolerance) < on_traced_tolerance) return false;
    if (corrector_.sigma_ratio() < Corrector::kSetRatio && singular_set_of(q) >= 0) return false;
    const int manifold = graph_.add_manifold();
    result_.manifolds = graph_.count_manifolds();
    result_.starts.emplace_back(q);
    add_exact_circles(q);
    tracer::BranchQueue queue;
    if (corrector_.sigma_ratio() <= options_.singular_tolerance * 100 ||
        tracer::cannot_step(corrector_, q, options_)) {
      add_node(q, manifold, queue);  // a singular start: the manifold begins with its branches
    } else {
      const JointVector v = corrector_.svd().null_vector(0);
      if (!trace_branch(q, v, manifold, -1, queue, true))
        trace_branch(q, -v, manifold, -1, queue, false);
    }
    while (!queue.empty()) {
      if (budget_spent()) {
        result_.complete = false;
        break;
      }
      const tracer::Job job = queue.pop();
      tracer::Node<N>& node = graph_.node(job.node);
      if (node.visited[job.dir]) continue;
      node.visited[job.dir] = true;
      if (node.singular_set[job.dir])
        walk_set(node.theta, node.starts[job.dir], manifold);
      else
        trace_branch(node.starts[job.dir], node.dirs[job.dir], manifold, job.node, queue, false);
    }
    result_.manifolds = graph_.count_manifolds();
    if (limits_.any())  // parabola-refined extremes may overshoot a limit by rounding
      for (int i = 0; i < n_; ++i) result_.sets[i] = limits_.clip(i, result_.sets[i]);
    return true;
  }

 private:
  using Corrector = tracer::Corrector<T, N>;
  /// Consecutive crawling steps after which a branch ends at a stuck point.
  static constexpr int kCrawlSteps = 64;

  // The branch being traced.
  struct Walk {
    int branch, manifold;
    JointVector q, t;  // the current point and the unit tangent there
    double s, cond, gamma;
    tracer::BranchCoverage<N> cov;
  };

  bool budget_spent() {
    return interrupted() || result_.steps >= options_.max_steps ||
           result_.branches >= options_.max_branches;
  }

  // Whether the caller asked the trace to stop (TraceOptions::stop); from then on, always.
  bool interrupted() {
    return result_.interrupted = result_.interrupted || stop_requested(options_.stop);
  }

  // `rho`: min_i ρ_i at q (ftk/measure/local.hpp), a candidate for TraceResult::local.
  void keep_sample(const JointVector& q, int manifold, int branch, double s, double cond,
                   const std::optional<double>& rho = std::nullopt) {
    traced_.add(q);
    result_.local.offer(rho, q);
    if (options_.record_samples)
      result_.samples.push_back({manifold, branch, s, Eigen::VectorXd(q), cond, rho});
  }

  // Follows one branch from q along t until it closes on its start (with may_close: a regular
  // start), reaches a joint limit or a singular point, or runs out of budget. `from_node`: the
  // singular point it leaves, or -1. Returns whether it closed.
  bool trace_branch(JointVector q, JointVector t, int manifold, int from_node,
                    tracer::BranchQueue& queue, bool may_close) {
    const int branch = result_.branches++;
    traced_.begin_branch();
    const JointVector start = q;
    if (!corrector_.correct(q, 0.1)) return false;
    t.normalize();
    corrector_.orient_tangent(t);
    // The polyline of a branch of a singular point begins at the point itself.
    if (from_node >= 0) keep_sample(graph_.node(from_node).theta, manifold, branch, 0, kInf);
    Walk w{branch,
           manifold,
           q,
           t,
           0,
           corrector_.condition(),
           options_.step_initial,
           tracer::BranchCoverage<N>(q)};
    keep_sample(q, manifold, branch, 0, w.cond, corrector_.rel_manipulability());
    const double cos_turn = std::cos(deg_to_rad(options_.max_turn_deg));
    double far = 0;  // the furthest the branch has been from its start
    int crawl = 0;   // consecutive steps shorter than 1e-3·step_max
    bool closed = false;
    while (true) {
      if (w.s > options_.max_branch_length || result_.steps >= options_.max_steps ||
          interrupted()) {
        result_.complete = false;
        break;
      }
      if (ends_at_singular_point(w, queue)) break;
      JointVector next, v;
      if (!corrector_.predict_correct(w.q, w.t, w.gamma, options_.step_min, cos_turn, next, v)) {
        if (!ends_at_stuck_point(w, queue)) result_.complete = false;
        break;
      }
      ++result_.steps;
      const bool cut = tracer::cut_at_limit(corrector_, limits_, options_.step_min, w.q, next);
      const double ds = (next - w.q).norm();
      const double cond_next = corrector_.condition();
      w.cov.step(w.q, next, ds);
      tracer::add_dexterity(result_, options_.cond_threshold, next, cond_next, w.cond, ds);
      w.s += ds;
      keep_sample(next, manifold, branch, w.s, cond_next, corrector_.rel_manipulability(v));
      if (cut) break;  // the manifold ends at a joint limit
      if (may_close && tracer::closes_on<N>(start, w.q, next, ds, 4 * options_.step_max, far)) {
        w.cov.step(next, start, tracer::wrapped<N>(start - next).norm());
        closed = true;
        break;
      }
      w.q = next;
      w.t = v;
      w.cond = cond_next;
      if (w.gamma < options_.step_max) w.gamma = std::min(w.gamma * 1.5, options_.step_max);
      // Steps far below step_max, one after another: the branch crawls towards a degenerate
      // singular point that σ_m's slope does not find, and would spend the step budget there.
      crawl = ds < 1e-3 * options_.step_max ? crawl + 1 : 0;
      if (crawl >= kCrawlSteps) {
        if (!ends_at_stuck_point(w, queue)) result_.complete = false;
        break;
      }
    }
    w.cov.add_to(result_.sets);
    return closed;
  }

  // Where σ_m heads for zero within reach: locates the singular point, ends the branch there
  // and queues the branches that leave it (true). Otherwise shortens γ so that the next step
  // does not pass a zero of σ_m ahead.
  bool ends_at_singular_point(Walk& w, tracer::BranchQueue& queue) {
    const double ratio = corrector_.sigma_ratio();
    if (!(ratio < options_.watch_ratio)) return false;
    const double slope = corrector_.sigma_slope(w.t);
    if (!(slope < 0)) return false;
    const double dist = -corrector_.sigma_min() / slope;
    if (dist < 2.5 * w.gamma || ratio <= options_.singular_tolerance) {
      JointVector sq = w.q;
      if (tracer::locate_singular(corrector_, sq, w.t, std::max(3 * w.gamma, 4 * options_.step_min),
                                  options_.singular_tolerance)) {
        const bool cut = tracer::cut_at_limit(corrector_, limits_, options_.step_min, w.q, sq);
        const double ds = (sq - w.q).norm();
        const double cond = cut ? corrector_.condition() : kInf;  // a limit before the point
        w.cov.step(w.q, sq, ds);
        w.s += ds;
        keep_sample(sq, w.manifold, w.branch, w.s, cond,
                    cut ? corrector_.rel_manipulability() : std::nullopt);
        tracer::add_dexterity(result_, options_.cond_threshold, sq, cond, w.cond, ds);
        if (!cut) graph_.mark_arrival(add_node(sq, w.manifold, queue), w.t);
        return true;
      }
      corrector_.evaluate(w.q);
    }
    w.gamma = std::min(w.gamma, std::max(0.4 * dist, options_.step_min));
    return false;
  }

  // Where no step is accepted close to a singular point (a degenerate one, where σ_m does not
  // vanish linearly and locate_singular cannot reach it), the branch ends there and the point
  // counts as singular: a known node within the probe radius takes the arrival, or else the
  // point becomes a node whose probes, at the probe radius, find the branches past it.
  bool ends_at_stuck_point(Walk& w, tracer::BranchQueue& queue) {
    corrector_.evaluate(w.q);
    if (!(corrector_.sigma_ratio() < options_.watch_ratio)) return false;
    for (int k = 0; k < graph_.node_count(); ++k)
      if (tracer::wrapped<N>(graph_.node(k).theta - w.q).norm() < options_.probe_radius) {
        graph_.join(w.manifold, graph_.node(k).manifold);
        graph_.mark_arrival(k, w.t);
        return true;
      }
    const int node = add_node(w.q, w.manifold, queue);
    graph_.mark_arrival(node, w.t);
    return node >= 0;
  }

  // Registers the singular point s_point of `manifold`, probes its branches and queues them;
  // returns its index. A point known already joins its manifold to `manifold` instead.
  int add_node(const JointVector& s_point, int manifold, tracer::BranchQueue& queue) {
    const int existing = graph_.find_node(s_point);
    if (existing >= 0) {
      graph_.join(manifold, graph_.node(existing).manifold);
      return existing;
    }
    if (graph_.node_count() >= options_.max_singular_points) {
      result_.complete = false;
      return -1;
    }
    add_exact_circles(s_point);
    tracer::BranchProbe<N> probe =
        tracer::probe_branches(corrector_, s_point, options_.probe_radius,
                               0x5eed + static_cast<std::uint64_t>(graph_.node_count()));
    tracer::Node<N> node = tracer::node_of_probe(s_point, probe, manifold);
    // A singular set already walked from another of its points is walked again only along
    // directions that leave what was traced (tracer/singular_set_walk.hpp).
    const int known_set = node.in_set ? singular_set_of(s_point) : -1;
    if (known_set >= 0) graph_.join(manifold, graph_.node(known_set).manifold);
    tracer::choose_set_walks(node, known_set >= 0, options_, [&](const JointVector& p, double e) {
      return distance_to_traced(p, e);
    });
    result_.singular_points.push_back(tracer::singular_point_of(node, probe.rank_deficiency));
    const int index = graph_.add_node(std::move(node));
    tracer::Node<N>& added = graph_.node(index);
    for (std::size_t c = 0; c < added.dirs.size(); ++c)
      queue.push({index, static_cast<int>(c)}, added.singular_set[c]);
    tracer::cover_probe_legs(added, limits_, result_.sets);
    return index;
  }

  // The circles through q that the axes' geometry makes exact (tracer/exact_circles.hpp): added
  // whole (within the limits), and kept as traced polylines so that a start on one is known.
  // Leaves the corrector's kinematics and SVD at q.
  void add_exact_circles(const JointVector& q) {
    corrector_.evaluate(q);
    const std::vector<tracer::ExactCircle> circles =
        tracer::exact_circles<T, N>(*model_, corrector_.data(), scale_);
    tracer::add_exact_sets<N>(circles, q, limits_, result_.sets);
    for (const tracer::ExactCircle& c : circles) {
      traced_.begin_branch();
      for (const JointVector& p : tracer::exact_circle_points<N>(c, q, limits_)) traced_.add(p);
    }
  }

  int singular_set_of(const JointVector& q) {
    return tracer::singular_set_of(corrector_, graph_, q, options_.step_max);
  }

  // A straight walk through a singular set (tracer/singular_set_walk.hpp), a branch of its own.
  void walk_set(const JointVector& from, const JointVector& q, int manifold) {
    const int branch = result_.branches++;
    traced_.begin_branch();
    tracer::walk_singular_set(corrector_, limits_, options_, from, q, result_,
                              [&](const JointVector& p, double s, double cond) {
                                keep_sample(p, manifold, branch, s, cond);
                              });
  }

  TraceOptions options_;
  JointLimits limits_;
  Corrector corrector_;
  const Model<N>* model_;
  double scale_;
  int n_;
  TraceResult result_;
  tracer::TracedRecord<N> traced_;
  tracer::ManifoldGraph<N> graph_;
};

}  // namespace ftk
