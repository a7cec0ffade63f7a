// The solver of the locked-joint sweep (docs/theory.md §3.4): inverse kinematics to x_d with
// one joint held at a given angle (its Jacobian column left out) — or two, for the two-failure
// measure (ftk/measure/two_failures.hpp) — where a solution outside the
// joint limits (when they apply) is no solution; and the sweep's budget, a number of IK solves
// and an optional time limit, checked before every solve.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/locked/locked_joint_result.hpp"

namespace ftk::locked {

/// q with every angle wrapped to [-π, π).
template <int N>
void wrap(Eigen::Matrix<double, N, 1>& q) {
  for (int l = 0; l < q.size(); ++l) q[l] = wrap_angle(q[l]);
}

/// The largest difference of two configurations in any joint, on the circle.
template <int N>
double wrapped_distance(const Eigen::Matrix<double, N, 1>& a,
                        const Eigen::Matrix<double, N, 1>& b) {
  double d = 0;
  for (int l = 0; l < a.size(); ++l) d = std::max(d, std::abs(angle_diff(a[l], b[l])));
  return d;
}

template <Task T, int N>
class LockedIk {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;
  using LockMask = Eigen::Matrix<bool, N, 1>;

  /// Nothing locked yet; the iterations are options.continuation_iterations.
  LockedIk(const Model<N>& model, const Eigen::Isometry3d& x_d, const LockedJointOptions& options)
      : x_d_(x_d),
        opt_(options),
        ik_(model, ik_options(options)),
        gram_(model.dof()),
        svd_(model.dof()),
        limits_(model, options.limits),
        locked_(LockMask::Constant(model.dof(), false)),
        start_time_(std::chrono::steady_clock::now()) {}

  /// Holds joint i from now on (and frees the joint held before).
  void lock(int i) {
    joint_ = i;
    second_ = -1;
    locked_.setConstant(false);
    locked_[i] = true;
  }
  /// Holds joints i and j (i ≠ j) from now on, for solve_at(q, a, b).
  void lock_pair(int i, int j) {
    lock(i);
    second_ = j;
    locked_[j] = true;
  }
  int joint() const { return joint_; }
  int second_joint() const { return second_; }

  /// IK from q (the locked joint, if any, held where it is).
  IkResult solve(JointVector& q) {
    ++solves_;
    IkResult r = solve_polished(q);
    if (r.converged() && !limits_.inside(q)) r.status = IkStatus::stalled;
    return r;
  }

  /// IK from q with the locked joint moved to `at` and held there.
  IkResult solve_at(JointVector& q, double at) {
    q[joint_] = at;
    ++solves_;
    IkResult r = solve_polished(q);
    q[joint_] = at;
    if (!q.allFinite() || (r.converged() && !limits_.inside(q))) r.status = IkStatus::stalled;
    return r;
  }

  /// IK from q with the two joints of lock_pair moved to a and b and held there.
  IkResult solve_at(JointVector& q, double a, double b) {
    q[joint_] = a;
    q[second_] = b;
    ++solves_;
    IkResult r = solve_polished(q);
    q[joint_] = a;
    q[second_] = b;
    if (!q.allFinite() || (r.converged() && !limits_.inside(q))) r.status = IkStatus::stalled;
    return r;
  }

  /// Sets the IK iterations per solve; returns the previous value.
  int set_max_iterations(int iterations) {
    const int previous = ik_.options().max_iterations;
    ik_.options().max_iterations = iterations;
    return previous;
  }

  /// True once the budget is spent or a stop was asked for (and from then on); abort_status()
  /// says which.
  bool aborted() {
    if (abort_ != LockedJointStatus::complete) return true;
    if (stop_requested(opt_.stop)) {
      abort_ = LockedJointStatus::interrupted;
      return true;
    }
    if (solves_ >= opt_.max_solves) {
      abort_ = LockedJointStatus::budget;
      return true;
    }
    if (opt_.time_limit > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count() >
            opt_.time_limit) {
      abort_ = LockedJointStatus::time_limit;
      return true;
    }
    return false;
  }
  LockedJointStatus abort_status() const { return abort_; }
  long solves() const { return solves_; }
  const JointLimits& limits() const { return limits_; }

 private:
  /// Rounds of further iterations a solve may take while its error still falls fast.
  static constexpr int kPolishRounds = 9;
  /// σ_m/σ_1 at or below which the reduced Jacobian counts as having lost rank.
  static constexpr double kRankLossRatio = 1e-3;

  // Where the reduced arm reaches x_d only at (or near) a singular configuration of its own —
  // at a fold of θ_i on the manifold, and everywhere on a manifold of singular points — DLS
  // converges linearly, not quadratically, and the iterations of one solve end short of the
  // tolerance while every step still lowers the error. Such a solve continues for up to
  // kPolishRounds more rounds of as many iterations, each while the round before at least
  // halved the error; an unreachable angle, where the error levels off at the least-squares
  // residual, stops after one round.
  //
  // At a degenerate singular solution (where the error grows with the third or fourth power of
  // the distance, as on a manifold of singular points of an exactly singular arm) even that
  // ends short: the error stalls near 1e-10 while the solve moves along a flat valley. A solve
  // that ends within options.rank_loss_ik_tolerance where the reduced Jacobian has lost rank
  // counts as converged. Beyond a true boundary φ* of A_i the least-squares error grows at least
  // quadratically in φ − φ*, so this widens A_i by at most ~1e-4 rad, the boundary tolerance.
  IkResult solve_polished(JointVector& q) {
    IkResult r = ik_.solve(x_d_, q, locked_);
    for (int round = 0; round < kPolishRounds && r.status == IkStatus::max_iterations; ++round) {
      const double before = r.distance;
      r = ik_.solve(x_d_, q, locked_);
      if (!(r.distance < 0.5 * before) && !r.converged()) break;
    }
    if (!r.converged() && r.distance <= opt_.rank_loss_ik_tolerance && q.allFinite() && lost_rank())
      r.status = IkStatus::converged;
    return r;
  }

  /// Whether the reduced Jacobian at the solver's kinematics (it leaves them at q) has
  /// σ_m ≤ kRankLossRatio·σ_1 (or is zero). Bounds from a Cholesky factor of J Jᵀ decide most
  /// points (JacobianGram::compare_ratio_squared); the SVD decides those within their factor m²
  /// of the threshold, so the answer is the SVD's to rounding.
  bool lost_rank() {
    gram_.compute_matrix(ik_.data(), locked_);
    const int side = gram_.compare_ratio_squared(kRankLossRatio * kRankLossRatio);
    if (side != 0) return side < 0;
    svd_.compute(ik_.data(), locked_);
    const double s1 = svd_.sigma()[0];
    return !(s1 > 0) || svd_.sigma()[TaskTraits<T>::m - 1] <= kRankLossRatio * s1;
  }

  static IkOptions ik_options(const LockedJointOptions& o) {
    IkOptions ik;
    ik.max_iterations = std::max(1, o.continuation_iterations);
    ik.tolerance = o.ik_tolerance;
    return ik;
  }

  Eigen::Isometry3d x_d_;
  const LockedJointOptions& opt_;
  IkSolver<T, N> ik_;
  JacobianGram<T, N> gram_;
  JacobianSvd<T, N> svd_;
  JointLimits limits_;
  LockMask locked_;
  int joint_ = 0;
  int second_ = -1;
  long solves_ = 0;
  std::chrono::steady_clock::time_point start_time_;
  LockedJointStatus abort_ = LockedJointStatus::complete;
};

}  // namespace ftk::locked
