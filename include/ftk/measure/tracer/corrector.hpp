// The predictor–corrector step of the tracer (docs/theory.md §3 "Trace the manifold", eq. 6):
// predict θ + γ·v̂ along the unit null vector v̂ of J (its sign kept continuous along the curve),
// then correct by Newton with the minimum-norm inverse J⁺ back onto f(θ) = x_d. A step is taken
// only if the tangent turned by less than the largest accepted turn and the corrected point
// moved about γ forward; otherwise γ is halved and the step retried.
//
// Also what the tracer reads off the Jacobian at the current point: σ_m/σ_1, the slope of σ_m
// along the curve, whether the point lies in a singular set, the condition number. Where J is
// well conditioned (σ_m/σ_1 ≥ kGramRatio) these come from the Gram matrix J Jᵀ — its eigen-
// decomposition and Cholesky factor (kinematics/jacobian_gram.hpp), the tangent as the projection
// of the previous one onto the null space — and the SVD is computed only closer to a singular
// point, or where a caller asks for it (docs/theory.md §2, "Regular points without an SVD").
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_derivatives.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/local.hpp"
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
        watch_ratio_(options.watch_ratio),
        data_(model),
        J_(m, model.dof()),
        dq_(model.dof()),
        v_(model.dof()),
        g_(model.dof()),
        gram_(model.dof()),
        svd_(model.dof()),
        gram_rho_(model.dof()),
        x_d_(Eigen::Isometry3d::Identity()) {}

  void set_target(const Eigen::Isometry3d& x_d) { x_d_ = x_d; }
  const Eigen::Isometry3d& target() const { return x_d_; }

  /// Newton with the minimum-norm inverse onto f(θ) = x_d; leaves the kinematics (and, with
  /// `svd`, σ, the condition number and the tangent) at the result. The iterations solve
  /// J Jᵀ y = e by Cholesky, with a damping of 1e-12·tr(J Jᵀ) that keeps it defined at singular
  /// points; the result is analysed once, at the end (analyse()), unless the caller only asks
  /// in_singular_set() afterwards.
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
      J_ = task_jacobian<T>(data_);
      if (locked >= 0) J_.col(locked).setZero();
      Eigen::Matrix<double, m, m> JJt = J_ * J_.transpose();
      JJt.diagonal().array() += 1e-12 * JJt.trace() + 1e-300;
      llt_.compute(JJt);
      const Eigen::Matrix<double, m, 1> y = llt_.solve(e);
      dq_.noalias() = J_.transpose() * y;
      const double norm = dq_.norm();
      if (!std::isfinite(norm)) break;
      if (norm > max_step) dq_ *= max_step / norm;
      q += dq_;
    }
    analysed_ = svd_valid_ = false;
    if (svd) analyse();
    return converged;
  }

  /// correct() where the solutions may be folds of a singular set: where J has lost rank along
  /// the whole manifold (a location at the edge of what some joint can reach, everywhere on
  /// it), Newton with J⁺ converges only linearly, halving the error per iteration at best, and
  /// 12 iterations end short. It continues for up to kFoldRounds more rounds while each round at
  /// least halves the task error, and accepts an error within `fold_tolerance` where the point
  /// lies in a singular set. Leaves the kinematics at the result, not analysed: svd() computes
  /// the SVD there when a caller wants it (the walks through singular sets only for --trace).
  bool correct_in_set(JointVector& q, double max_step, double fold_tolerance) {
    if (correct(q, max_step, false)) return true;
    double before = task_distance<T>(x_d_, data_.tool);
    for (int round = 0; round < kFoldRounds; ++round) {
      if (correct(q, max_step, false)) return true;
      const double now = task_distance<T>(x_d_, data_.tool);
      if (!(now < 0.5 * before)) break;
      before = now;
    }
    return task_distance<T>(x_d_, data_.tool) <= fold_tolerance && in_singular_set();
  }

  /// One step of eq. 6 from q along the unit tangent t, with γ halved until it is accepted (or
  /// below step_min: false). On success `next` is the corrected point, `v` the tangent there
  /// (the null vector with the sign of t) and the SVD is at next.
  bool predict_correct(const JointVector& q, const JointVector& t, double& gamma, double step_min,
                       double cos_turn, JointVector& next, JointVector& v) {
    while (gamma >= step_min) {
      next = q + gamma * t;
      if (correct(next, gamma)) {
        tangent_near(t, v);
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
  void orient_tangent(JointVector& t) {
    tangent_near(t, v_);
    if (v_.dot(t) > 0.5) t = v_;
  }

  /// Kinematics and σ at q (and the SVD, where q is not regular or when svd() asks for it).
  void evaluate(const JointVector& q) {
    compute_kinematics(*model_, data_, q);
    analyse();
  }

  /// σ_m/σ_1 at the point last analysed (0 when J = 0).
  double sigma_ratio() const {
    if (!svd_valid_) return std::sqrt(gram_.ratio_squared());
    const double s1 = svd_.sigma()[0];
    return s1 > 0 ? svd_.sigma()[m - 1] / s1 : 0.0;
  }
  double sigma_min() const { return svd_valid_ ? svd_.sigma()[m - 1] : gram_.sigma_min(); }
  double condition() const {
    return svd_valid_ ? svd_.condition_number() : gram_.condition_number();
  }
  /// The SVD at the point last analysed (computed now if that point was regular).
  const JacobianSvd<T, N>& svd() {
    ensure_svd();
    return svd_;
  }
  /// min_i ρ_i (ftk/measure/local.hpp) at the point last analysed: from its SVD where it was
  /// computed, else from J Jᵀ (a regular point); empty where J is singular or nothing was
  /// analysed. Reads the analysis, changes nothing.
  std::optional<double> rel_manipulability() {
    if (svd_valid_) return local_rho_min(svd_);
    if (!analysed_) return std::nullopt;
    return gram_rho_(gram_.J());
  }
  /// min_i ρ_i from the unit tangent v of the point last analysed (the unit null vector for
  /// redundancy 1, so ρ_i = |v_i|); empty where J is singular.
  std::optional<double> rel_manipulability(const JointVector& v) const {
    if (!(sigma_ratio() > kLocalSingularRatio)) return std::nullopt;
    return v.cwiseAbs().minCoeff();
  }
  /// Whether the point last analysed needed no SVD (σ_m/σ_1 ≥ kGramRatio).
  bool regular() const { return analysed_ && !svd_valid_; }
  /// The kinematics at the point last corrected or evaluated.
  const Data<N>& data() const { return data_; }

  /// d σ_m / d s along the unit tangent t, at the point last analysed.
  double sigma_slope(const JointVector& t) {
    g_.setZero();
    if (svd_valid_) {
      singular_value_gradient<T>(*model_, data_, svd_.U().col(m - 1), svd_.V().col(m - 1), g_);
    } else {
      gram_.sigma_min_vectors(u_, v_);
      singular_value_gradient<T>(*model_, data_, u_, v_, g_);
    }
    return g_.dot(t);
  }

  /// Whether the point the kinematics were computed at lies in a singular set
  /// (σ_m/σ_1 < kSetRatio), without an SVD: from the eigenvalues of J Jᵀ,
  /// σ_m²/σ_1² = λ_min/λ_max, which analyse() has computed already where the point was analysed,
  /// or else from bounds on them (JacobianGram::compare_ratio_squared).
  /// Their absolute error is ~ε·λ_max, so the ratio is exact to ~1e-6 relative at
  /// kSetRatio² = 1e-10; the branch probes ask this hundreds of times per singular point.
  bool in_singular_set() {
    if (!analysed_) {
      // Most points are far from the threshold either way: bounds from a Cholesky factor of
      // J Jᵀ decide them, and only the others need the eigenvalues.
      gram_.compute_matrix(data_);
      const int side = gram_.compare_ratio_squared(kSetRatio * kSetRatio);
      if (side != 0) return side < 0;
      gram_.compute(data_);  // analysed_ stays false: analyse() also decides on the SVD
    }
    return gram_.ratio_squared() < kSetRatio * kSetRatio;
  }

 private:
  /// σ from the eigenvalues of J Jᵀ at the current kinematics; the SVD as well where the point
  /// is not regular.
  void analyse() {
    // The slope of σ_m, which needs σ_m's singular vectors, is asked for below the watch ratio:
    // where the point before was near it, the eigenvectors come with the eigenvalues.
    gram_.compute(data_, last_ratio_ < 2 * watch_ratio_);
    last_ratio_ = std::sqrt(gram_.ratio_squared());
    analysed_ = true;
    svd_valid_ = false;
    if (!gram_.well_conditioned(kGramRatio)) ensure_svd();
  }

  void ensure_svd() {
    if (svd_valid_) return;
    svd_.compute(data_);
    svd_valid_ = true;
  }

  /// v = the unit null vector of J at the point last analysed, with the sign of t: at a regular
  /// point the projection of t onto the null space (t turns by at most max_turn_deg per step, so
  /// the projection is far from zero), elsewhere the SVD's.
  void tangent_near(const JointVector& t, JointVector& v) {
    if (!svd_valid_ && gram_.project_null(t, v)) {
      const double norm = v.norm();
      if (norm > 1e-3) {
        v /= norm;
        return;
      }
    }
    ensure_svd();
    v = svd_.null_vector(0);
    if (v.dot(t) < 0) v = -v;
  }

  const Model<N>* model_;
  int iterations_;
  double tolerance_;
  double watch_ratio_;
  double last_ratio_ = 1;  // σ_m/σ_1 at the point analysed before
  Data<N> data_;
  Eigen::Matrix<double, m, N> J_;
  JointVector dq_, v_, g_;
  Eigen::Matrix<double, m, 1> u_;
  Eigen::LLT<Eigen::Matrix<double, m, m>> llt_;
  JacobianGram<T, N> gram_;
  JacobianSvd<T, N> svd_;
  GramRho<T, N> gram_rho_;
  bool analysed_ = false;   // gram_ is at the current kinematics
  bool svd_valid_ = false;  // svd_ is at the current kinematics
  Eigen::Isometry3d x_d_;
};

}  // namespace ftk::tracer
