// Inverse kinematics to a task location x_d by damped least squares with adaptive damping
// (Levenberg–Marquardt): Δθ = J⁺_λ e with e = x_d − f(θ) (task.hpp) and J⁺_λ of
// docs/theory.md (2.8), λ shrunk after a step that lowers ‖e‖ and grown after one that does
// not; λ is in units of ‖J‖_F = √tr(J Jᵀ), which lies between σ_1 and √m·σ_1 and costs no
// eigen-solve. Where J Jᵀ + λ²I is provably well conditioned (condition ≤ 1/kRegularRatio², from
// bounds on its Cholesky factor) the step is Jᵀ(J Jᵀ + λ²I)⁻¹e by Cholesky (jacobian_gram.hpp),
// a fraction of an SVD's cost; closer to a singularity, with little damping, it is the same step
// by two QR factorizations (damped_qr.hpp), as accurate as the SVD's Σ σ_j/(σ_j² + λ²) v_j u_jᵀ e
// at a third of its cost (docs/theory.md §2, "Regular points without an SVD"). The kinematics of an
// accepted trial are those of the next iterate, so each iteration computes the forward kinematics
// once per trial and the Jacobian once. Joints may be locked: their Jacobian columns are zeroed, so
// the step never moves them (the locked-joint measure, docs/theory.md §3.4). Convergence is judged
// on task_distance (position error + ‖R − R_d‖_F, docs/theory.md (2.4)), never on e alone.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "ftk/kinematics/damped_qr.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/random.hpp"

namespace ftk {

struct IkOptions {
  int max_iterations = 100;
  double tolerance = 1e-11;      ///< on task_distance
  double lambda_initial = 1e-4;  ///< damping, in units of ‖J‖_F
  double lambda_min = 1e-12;
  double lambda_max = 1e2;
  double max_step = 0.5;  ///< cap on ‖Δθ‖ [rad]
};

enum class IkStatus { converged, max_iterations, stalled };

struct IkResult {
  IkStatus status = IkStatus::stalled;
  int iterations = 0;
  double distance = kInf;  ///< task_distance at the returned configuration
  bool converged() const { return status == IkStatus::converged; }
};

template <Task T, int N = Eigen::Dynamic, typename Scalar = double>
class IkSolver {
 public:
  static constexpr int m = TaskTraits<T>::m;
  /// A bound on √((σ_m² + λ²)/(σ_1² + λ²)) from which the step is taken by Cholesky: there its
  /// rounding error, ~ε/kRegularRatio² of the step, is below 2e-4 (jacobian_gram.hpp), which
  /// only the next iteration sees: convergence is judged on f(θ) itself.
  static constexpr double kRegularRatio = 1e-6;
  using JointVector = Eigen::Matrix<Scalar, N, 1>;
  using LockMask = Eigen::Matrix<bool, N, 1>;
  using Transform = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

  explicit IkSolver(const Model<N, Scalar>& model, IkOptions options = {})
      : model_(&model),
        options_(options),
        data_(model),
        gram_(model.dof()),
        qr_(model.dof()),
        trial_(model.dof()),
        step_(model.dof()),
        none_locked_(LockMask::Constant(model.dof(), false)) {}

  const IkOptions& options() const { return options_; }
  IkOptions& options() { return options_; }

  /// Moves q (in place) to a solution of f(q) = x_d, keeping the locked joints fixed.
  template <typename DQ>
  IkResult solve(const Transform& x_d, Eigen::MatrixBase<DQ>& q, const LockMask& locked) {
    return solve(x_d, q, locked, -1.0, [](const auto&) { return false; });
  }

  /// As solve(x_d, q, locked), asking abandon(q) once, when the task distance first falls to
  /// abandon_tolerance: true ends the solve there (status stalled, q the iterate). The iterates
  /// are the plain solve's, so a solve not abandoned ends where the plain one does.
  template <typename DQ, class Abandon>
  IkResult solve(const Transform& x_d, Eigen::MatrixBase<DQ>& q, const LockMask& locked,
                 double abandon_tolerance, Abandon&& abandon) {
    IkResult result;
    bool asked = false;
    compute_kinematics(*model_, data_, q);
    Eigen::Matrix<Scalar, m, 1> e = task_error<T>(x_d, data_.tool);
    Scalar err = e.norm();
    result.distance = task_distance<T>(x_d, data_.tool);
    Scalar lambda = Scalar(options_.lambda_initial);
    for (int it = 0; it < options_.max_iterations; ++it) {
      if (!(result.distance > options_.tolerance)) {  // also stops on NaN
        result.status = std::isfinite(result.distance) ? IkStatus::converged : IkStatus::stalled;
        return result;
      }
      if (!asked && result.distance <= abandon_tolerance) {
        asked = true;
        if (abandon(q)) {
          result.status = IkStatus::stalled;
          return result;
        }
      }
      result.iterations = it + 1;
      gram_.compute_matrix(data_, locked);
      bool qr_done = false;
      const Scalar scale = std::max(std::sqrt(gram_.trace()), Scalar(1e-12));
      bool improved = false;
      // Grow the damping until a step lowers the error (bounded: λ reaches lambda_max).
      while (!improved) {
        const Scalar mu = lambda * scale;
        if (!gram_.dls_solve_bounded(e, mu, Scalar(kRegularRatio), step_)) {
          if (!qr_done) qr_.factor(data_, locked);
          qr_done = true;
          qr_.solve(e, mu, step_);
        }
        // The zeroed columns leave rounding-level entries in the QR step: a locked joint must
        // not move at all, not even by 1e-17.
        for (int i = 0; i < step_.size(); ++i)
          if (locked[i]) step_[i] = 0;
        const Scalar norm = step_.norm();
        if (norm > options_.max_step) step_ *= Scalar(options_.max_step) / norm;
        trial_ = q + step_;
        forward_kinematics(*model_, data_, trial_);
        const Eigen::Matrix<Scalar, m, 1> e_trial = task_error<T>(x_d, data_.tool);
        const Scalar err_trial = e_trial.norm();
        if (err_trial < err) {
          q = trial_;
          e = e_trial;
          err = err_trial;
          lambda = std::max(lambda * Scalar(0.25), Scalar(options_.lambda_min));
          improved = true;
        } else {
          lambda *= 8;
          if (lambda > options_.lambda_max) break;
        }
      }
      if (improved)
        compute_jacobian(*model_, data_);  // the forward kinematics are the accepted trial's
      else
        compute_kinematics(*model_, data_, q);
      result.distance = task_distance<T>(x_d, data_.tool);
      if (!improved) {
        result.status =
            result.distance <= options_.tolerance ? IkStatus::converged : IkStatus::stalled;
        return result;
      }
    }
    result.status =
        result.distance <= options_.tolerance ? IkStatus::converged : IkStatus::max_iterations;
    return result;
  }

  template <typename DQ>
  IkResult solve(const Transform& x_d, Eigen::MatrixBase<DQ>& q) {
    return solve(x_d, q, none_locked_);
  }

  /// Tries up to `starts` random configurations (joints in [-π, π), locked joints kept at
  /// their value in q) and returns the first that converges, in q.
  template <typename DQ>
  IkResult solve_multistart(const Transform& x_d, Eigen::MatrixBase<DQ>& q, const LockMask& locked,
                            Random& rng, int starts) {
    IkResult best;
    JointVector start = q;
    JointVector best_q = q;
    for (int s = 0; s < starts; ++s) {
      JointVector trial = start;
      for (int i = 0; i < model_->dof(); ++i)
        if (!locked[i]) trial[i] = rng.uniform(-kPi, kPi);
      const IkResult r = solve(x_d, trial, locked);
      if (r.converged()) {
        q = trial;
        return r;
      }
      if (r.distance < best.distance) {
        best = r;
        best_q = trial;
      }
    }
    q = best_q;
    return best;
  }

  const Data<N, Scalar>& data() const { return data_; }

 private:
  const Model<N, Scalar>* model_;
  IkOptions options_;
  Data<N, Scalar> data_;
  JacobianGram<T, N, Scalar> gram_;
  DampedQr<T, N, Scalar> qr_;
  JointVector trial_, step_;
  LockMask none_locked_;
};

}  // namespace ftk
