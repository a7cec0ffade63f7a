// The predictor–corrector step of the tracer (docs/theory.md §3 "Trace the manifold", eq. 6):
// predict θ + γ·v̂ along the unit null vector v̂ of J (its sign kept continuous along the curve),
// then correct by Newton with the minimum-norm inverse J⁺ back onto f(θ) = x_d. A step is taken
// only if the tangent turned by less than the largest accepted turn and the corrected point
// moved about γ forward; otherwise γ is halved and the step retried.
//
// Also what the tracer reads off the Jacobian at the current point: σ_m/σ_1, the slope of σ_m
// along the curve, whether the point lies in a singular set, the condition number.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_derivatives.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/tracer/trace_result.hpp"

namespace ftk::tracer {

template <Task T, int N>
class Corrector {
 public:
  static constexpr int m = TaskTraits<T>::m;
  /// σ_m/σ_1 below which a point counts as inside a positive-dimensional singular set.
  static constexpr double kSetRatio = 1e-5;
  /// Further rounds of Newton iterations that correct_in_set() may take.
  static constexpr int kFoldRounds = 9;
  using JointVector = Eigen::Matrix<double, N, 1>;

  Corrector(const Model<N>& model, const TraceOptions& options)
      : model_(&model),
        iterations_(options.corrector_iterations),
        tolerance_(options.corrector_tolerance),
        data_(model),
        svd_(model.dof()),
        x_d_(Eigen::Isometry3d::Identity()) {}

  void set_target(const Eigen::Isometry3d& x_d) { x_d_ = x_d; }
  const Eigen::Isometry3d& target() const { return x_d_; }

  /// Newton with the minimum-norm inverse onto f(θ) = x_d; leaves the kinematics (and, with
  /// `svd`, the SVD) at the result. The iterations solve J Jᵀ y = e by Cholesky, with a damping
  /// of 1e-12·tr(J Jᵀ) that keeps it defined at singular points (a tenth of the cost of an SVD);
  /// the SVD runs once, at the end, unless the caller only asks in_singular_set() afterwards.
  /// With `locked` ≥ 0 that joint stays where it is (its column of J is left out). Each step is
  /// at most max_step long. Returns whether task_distance reached the tolerance.
  bool correct(JointVector& q, double max_step, bool svd = true, int locked = -1) {
    bool converged = false;
    for (int it = 0; it <= iterations_; ++it) {
      compute_kinematics(*model_, data_, q);
      if (task_distance<T>(x_d_, data_.tool) <= tolerance_) {
        converged = true;
        break;
      }
      if (it == iterations_) break;
      const Eigen::Matrix<double, m, 1> e = task_error<T>(x_d_, data_.tool);
      Eigen::Matrix<double, m, N> J = task_jacobian<T>(data_);
      if (locked >= 0) J.col(locked).setZero();
      Eigen::Matrix<double, m, m> JJt = J * J.transpose();
      JJt.diagonal().array() += 1e-12 * JJt.trace() + 1e-300;
      const Eigen::Matrix<double, m, 1> y = JJt.llt().solve(e);
      JointVector dq = J.transpose() * y;
      const double norm = dq.norm();
      if (!std::isfinite(norm)) break;
      if (norm > max_step) dq *= max_step / norm;
      q += dq;
    }
    if (svd) svd_.compute(data_);
    return converged;
  }

  /// correct() where the solutions may be folds of a singular set: where J has lost rank along
  /// the whole manifold (a location at the edge of what some joint can reach, everywhere on
  /// it), Newton with J⁺ converges only linearly, halving the error per iteration at best, and
  /// 12 iterations end short. It continues for up to kFoldRounds more rounds while each round at
  /// least halves the task error, and accepts an error within `fold_tolerance` where the point
  /// lies in a singular set. Leaves the kinematics and the SVD at the result.
  bool correct_in_set(JointVector& q, double max_step, double fold_tolerance) {
    if (correct(q, max_step)) return true;
    double before = task_distance<T>(x_d_, data_.tool);
    for (int round = 0; round < kFoldRounds; ++round) {
      if (correct(q, max_step)) return true;
      const double now = task_distance<T>(x_d_, data_.tool);
      if (!(now < 0.5 * before)) break;
      before = now;
    }
    return task_distance<T>(x_d_, data_.tool) <= fold_tolerance && sigma_ratio() < kSetRatio;
  }

  /// One step of eq. 6 from q along the unit tangent t, with γ halved until it is accepted (or
  /// below step_min: false). On success `next` is the corrected point, `v` the tangent there
  /// (the null vector with the sign of t) and the SVD is at next.
  bool predict_correct(const JointVector& q, const JointVector& t, double& gamma, double step_min,
                       double cos_turn, JointVector& next, JointVector& v) {
    while (gamma >= step_min) {
      next = q + gamma * t;
      if (correct(next, gamma)) {
        v = svd_.null_vector(0);
        if (v.dot(t) < 0) v = -v;
        const JointVector disp = next - q;
        if (v.dot(t) >= cos_turn && disp.norm() <= 1.5 * gamma && disp.dot(t) > 0.5 * gamma)
          return true;
      }
      gamma *= 0.5;
    }
    return false;
  }

  /// Replaces the unit direction t by the null vector at the current point when the two agree
  /// (up to sign, which is taken from t): a branch then starts along the curve itself.
  void orient_tangent(JointVector& t) const {
    JointVector v = svd_.null_vector(0);
    if (v.dot(t) < 0) v = -v;
    if (v.dot(t) > 0.5) t = v;
  }

  /// Kinematics and SVD at q.
  void evaluate(const JointVector& q) {
    compute_kinematics(*model_, data_, q);
    svd_.compute(data_);
  }

  /// σ_m/σ_1 at the point the SVD was computed at (0 when J = 0).
  double sigma_ratio() const {
    const double s1 = svd_.sigma()[0];
    return s1 > 0 ? svd_.sigma()[m - 1] / s1 : 0.0;
  }
  double sigma_min() const { return svd_.sigma()[m - 1]; }
  double condition() const { return svd_.condition_number(); }
  const JacobianSvd<T, N>& svd() const { return svd_; }
  /// The kinematics at the point last corrected or evaluated.
  const Data<N>& data() const { return data_; }

  /// d σ_m / d s along the unit tangent t, at the point the SVD was computed at.
  double sigma_slope(const JointVector& t) {
    JointVector g = JointVector::Zero(model_->dof());
    singular_value_gradient<T>(*model_, data_, svd_.U().col(m - 1), svd_.V().col(m - 1), g);
    return g.dot(t);
  }

  /// Whether the point the kinematics were computed at lies in a singular set
  /// (σ_m/σ_1 < kSetRatio), without an SVD: from the eigenvalues of J Jᵀ,
  /// σ_m²/σ_1² = λ_min/λ_max. Their absolute error is ~ε·λ_max, so the ratio is exact to ~1e-6
  /// relative at kSetRatio² = 1e-10; the branch probes ask this hundreds of times per singular
  /// point, at a fifth of an SVD's cost.
  bool in_singular_set() const {
    const Eigen::Matrix<double, m, N> J = task_jacobian<T>(data_);
    const Eigen::Matrix<double, m, m> JJt = J * J.transpose();
    const Eigen::Matrix<double, m, 1> lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m, m>>(JJt, Eigen::EigenvaluesOnly)
            .eigenvalues();  // ascending
    return !(lambda[m - 1] > 0) || lambda[0] < kSetRatio * kSetRatio * lambda[m - 1];
  }

 private:
  const Model<N>* model_;
  int iterations_;
  double tolerance_;
  Data<N> data_;
  JacobianSvd<T, N> svd_;
  Eigen::Isometry3d x_d_;
};

}  // namespace ftk::tracer
