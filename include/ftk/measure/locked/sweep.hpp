// The locked-joint sweep of one location (docs/theory.md §3.4): per joint i, φ is swept over
// the grid (locked/sweep_grid.hpp) by continuation. From each seed the locked IK steps to both
// ends of the grid edge the seed lies on; from a solution at φ_k the locked IK at φ_k±1 starts
// from it (warm start, 2–4 iterations). An edge counts as covered only when a continuation step
// crossed it, so A_i is a union of certified arcs. Where continuation fails:
//   - the boundary between the reachable and the unreachable angle is refined by bisection,
//     continuing from the reachable side, to options.boundary_tolerance, and the certified part
//     is added;
//   - a solution that jumped (moved some joint further than options.max_jump) is another branch:
//     it is continued both ways, without certifying the edge;
//   - no solution at all: multi-start IK at that grid angle (locked/seeds.hpp) looks for
//     another branch, and any success is continued both ways.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/locked/locked_ik.hpp"
#include "ftk/measure/locked/locked_joint_result.hpp"
#include "ftk/measure/locked/seeds.hpp"
#include "ftk/measure/locked/sweep_grid.hpp"
#include "ftk/measure/tracer/exact_circles.hpp"
#include "ftk/measure/visits.hpp"
#include "ftk/random.hpp"

namespace ftk::locked {

template <Task T, int N>
class LockedJointSweep {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  LockedJointSweep(const Model<N>& model, const Eigen::Isometry3d& x_d,
                   const LockedJointOptions& options, LockedJointResult<N>& result)
      : opt_(options),
        result_(result),
        n_(model.dof()),
        ik_(model, x_d, options),
        grid_(options.step, model.dof()),
        probe_(model) {}

  /// Polishes the given seeds and adds those found by unlocked multi-start IK.
  void collect_seeds(const std::vector<JointVector>& given) {
    seeds_ = locked::collect_seeds(ik_, given, opt_, n_);
    result_.seeds = static_cast<int>(seeds_.size());
    result_.solves = ik_.solves();
  }

  bool has_seeds() const { return !seeds_.empty(); }

  /// The circles through the seeds that the axes' geometry makes exact (coaxial joints, or for
  /// position tasks an axis through the tool point; tracer/exact_circles.hpp): joint i locked
  /// anywhere on one, the arm still reaches x_d. They are added whole (within the limits), in
  /// closed form: where the reduced arm is singular along them, continuation in φ converges
  /// only linearly and a sweep of a full circle ends a grid step or two short.
  void add_exact_circles(const Model<N>& model) {
    Data<N> data(model);
    const JointLimits limits(model, opt_.limits);
    const double scale = tracer::arm_scale(model);
    for (const JointVector& seed : seeds_) {
      compute_kinematics(model, data, seed);
      tracer::add_exact_sets<N>(tracer::exact_circles<T, N>(model, data, scale), seed, limits,
                                result_.sets);
    }
  }

  /// A_i from every seed: the seed's angle, then continuation both ways from it.
  void sweep_joint(int i) {
    ik_.lock(i);
    grid_.clear();
    stack_.clear();
    rng_ = Random(Random::derive(opt_.seed, static_cast<std::uint64_t>(i) + 1));
    set_ = &result_.sets[i];
    witnesses_ = &result_.witnesses[i];
    for (const JointVector& seed : seeds_) {
      if (aborted()) break;
      const double s = seed[i];  // wrapped to [-π, π)
      if (set_->contains(s, 1e-12)) continue;
      set_->add_point(s);
      witnesses_->push_back(seed);
      const int k = grid_.edge_of(s);
      const bool up = seed_step(seed, s, k + 1, +1);
      const bool down = seed_step(seed, s, k, -1);
      if (up && down) grid_.cover(k);
      run_stack();
    }
    result_.solves = ik_.solves();
  }

  bool aborted() { return ik_.aborted(); }
  LockedJointStatus abort_status() const { return ik_.abort_status(); }

 private:
  struct Pending {
    int k;
    int dir;
  };

  /// From a seed at angle s on the edge of grid point j (= k or k+1), steps to φ_j (dir: the
  /// direction of the step). Returns whether the step crossed to φ_j.
  bool seed_step(const JointVector& seed, double s, int j, int dir) {
    if (aborted()) return false;
    JointVector q = seed;
    const double target = grid_.phi(j);
    const IkResult r = ik_.solve_at(q, target);
    if (r.converged() && wrapped_distance(q, seed) <= opt_.max_jump) {
      set_->add_interval(std::min(s, target), std::max(s, target));
      reach_point(grid_.wrap_index(j), q, dir);
      return true;
    }
    bisect(seed, s, target);
    if (r.converged())
      reach_point(grid_.wrap_index(j), q, 0);
    else
      try_multistart(grid_.wrap_index(j));
    return false;
  }

  /// Marks grid point j reachable with solution q and queues continuation from it (dir = 0:
  /// both directions).
  void reach_point(int j, JointVector& q, int dir) {
    if (grid_.reach(j) == Reach::reachable) return;
    mark_reachable(j, q);
    if (dir >= 0) stack_.push_back({j, +1});
    if (dir <= 0) stack_.push_back({j, -1});
  }

  void run_stack() {
    while (!stack_.empty()) {
      const Pending t = stack_.back();
      stack_.pop_back();
      continue_from(t.k, t.dir);
    }
  }

  /// Continuation from grid point k in direction dir until it fails or meets known ground.
  void continue_from(int k, int dir) {
    for (int guard = 0; guard <= grid_.size(); ++guard) {
      if (aborted()) return;
      const int j = grid_.wrap_index(k + dir);
      const int e = dir > 0 ? k : j;  // edge e joins grid points e and e+1
      if (!grid_.try_edge(e, dir)) return;
      JointVector q = grid_.solution(k);
      const double from = grid_.phi(k);
      const double to = from + dir * grid_.delta();  // unwrapped
      const IkResult r = ik_.solve_at(q, to);
      if (r.converged() && wrapped_distance(q, grid_.solution(k)) <= opt_.max_jump) {
        grid_.cover(e);
        set_->add_interval(grid_.phi(e), grid_.phi(e + 1));
        if (grid_.reach(j) == Reach::reachable) return;
        mark_reachable(j, q);  // the way back is the edge just crossed
        k = j;
        continue;
      }
      bisect(grid_.solution(k), from, to);
      if (r.converged())
        reach_point(j, q, 0);  // another branch, too far away to certify the interval
      else
        try_multistart(j);
      return;
    }
  }

  /// Grid point j is reachable with solution q, which counts as a visit (visits.hpp).
  void mark_reachable(int j, JointVector& q) {
    grid_.mark_reachable(j, q, ik_.joint());
    const JointVector& solution = grid_.solution(j);
    const double cond = probe_(solution);
    result_.visits.add(ik_.joint(), solution, cond, probe_.rel_manipulability(), opt_.visits);
  }

  /// Refines the boundary between the reachable angle a (solution q_a) and the angle b that
  /// continuation could not reach; adds the certified part [a, boundary] to the set and a
  /// witness at the boundary.
  void bisect(const JointVector& q_a, double a, double b) {
    JointVector qa = q_a;
    double lo = a, hi = b;
    for (int it = 0; it < 64 && std::abs(hi - lo) > opt_.boundary_tolerance; ++it) {
      if (aborted()) break;
      const double mid = 0.5 * (lo + hi);
      JointVector q = qa;
      const IkResult r = ik_.solve_at(q, mid);
      if (r.converged() && wrapped_distance(q, qa) <= opt_.max_jump) {
        lo = mid;
        qa = q;
      } else {
        hi = mid;
      }
    }
    set_->add_interval(std::min(a, lo), std::max(a, lo));
    wrap(qa);
    qa[ik_.joint()] = wrap_angle(lo);
    witnesses_->push_back(qa);
  }

  /// The multi-start fallback at grid point j (once per point); a success is continued both
  /// ways.
  void try_multistart(int j) {
    if (grid_.reach(j) != Reach::unknown) return;
    JointVector q(n_);
    if (multistart_at(ik_, seeds_, grid_.phi(j), opt_, n_, rng_, order_, q))
      reach_point(j, q, 0);
    else
      grid_.mark_failed(j);
  }

  const LockedJointOptions& opt_;
  LockedJointResult<N>& result_;
  int n_;
  LockedIk<T, N> ik_;
  SweepGrid<N> grid_;
  Random rng_{1};
  std::vector<JointVector> seeds_;
  std::vector<Pending> stack_;
  std::vector<std::pair<double, std::size_t>> order_;
  ArcSet* set_ = nullptr;
  std::vector<JointVector>* witnesses_ = nullptr;
  ftk::detail::ConditionProbe<T, N> probe_;
};

}  // namespace ftk::locked
