// The Gram matrix G = J Jᵀ (m × m) of the task Jacobian, and what a well-conditioned point needs
// from it without an SVD (docs/theory.md §2 "Regular points without an SVD"): the eigenvalues
// λ_j = σ_j² of G, hence σ_1, σ_m and the condition number (and σ_m's singular vectors from the
// eigenvector of λ_min); the damped-least-squares step
// J⁺_μ e = Jᵀ(G + μ²I)⁻¹e of (2.8) by Cholesky; and the projection of a vector onto the null space
// of J, t − Jᵀ G⁻¹ J t.
//
// The eigenvalues of G carry an absolute error of ~ε·σ_1², so σ_m is exact to ~ε·κ² relative and
// the Cholesky solves to the same order: at κ ≤ 10³ that is 2e-10 of the step, at the watch ratio
// of the tracer (κ ≤ 12.5) 4e-14. Callers use this class where well_conditioned() says so and take
// the SVD (jacobian_svd.hpp) elsewhere; both give the same quantities in exact arithmetic.
// Sized once; nothing here allocates, for Eigen::Dynamic too.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/task.hpp"

namespace ftk {

/// σ_m/σ_1 from which the measures read σ, the condition number, null-space projections and ρ
/// off J Jᵀ instead of an SVD: there they are exact to ~ε·κ² ≤ 2e-12 relative.
inline constexpr double kGramRatio = 1e-2;

template <Task T, int N = Eigen::Dynamic, typename Scalar = double>
class JacobianGram {
 public:
  static constexpr int m = TaskTraits<T>::m;
  using TaskJacobian = Eigen::Matrix<Scalar, m, N>;
  using Gram = Eigen::Matrix<Scalar, m, m>;
  using TaskVector = Eigen::Matrix<Scalar, m, 1>;
  using JointVector = Eigen::Matrix<Scalar, N, 1>;

  explicit JacobianGram(int n)
      : J_(m, n), G_(Gram::Zero()), lambda_(TaskVector::Zero()), u_min_(TaskVector::Zero()) {
    J_.setZero();
  }

  /// G and its eigenvalues from the task rows of data.J (compute_jacobian must have run). The
  /// eigenvectors, which only sigma_min_vectors() needs, are left for it to compute, unless
  /// `eigenvectors` asks for them now (one eigen-solve instead of two where they will be needed).
  void compute(const Data<N, Scalar>& data, bool eigenvectors = false) {
    J_ = task_jacobian<T>(data);
    factor(eigenvectors);
  }

  /// As compute(data), with the columns of the joints where `locked` is true set to zero.
  template <typename DL>
  void compute(const Data<N, Scalar>& data, const Eigen::DenseBase<DL>& locked) {
    task_jacobian<T>(data, locked, J_);
    factor(false);
  }

  /// σ_m/σ_1 ≥ min_ratio (and J ≠ 0): the quantities below are then exact to ~ε/min_ratio².
  /// Also false for n < m, where G is singular.
  /// With a damping μ: the same of G + μ²I, √((σ_m² + μ²)/(σ_1² + μ²)) ≥ min_ratio, which
  /// bounds the error of dls_solve(e, μ) to ~ε/min_ratio².
  bool well_conditioned(Scalar min_ratio, Scalar mu = Scalar(0)) const {
    const Scalar mu2 = mu * mu;
    return lambda_[m - 1] > Scalar(0) &&
           lambda_[0] + mu2 >= min_ratio * min_ratio * (lambda_[m - 1] + mu2);
  }

  /// G alone, without its eigenvalues, for compare_ratio_squared() and dls_solve_bounded().
  void compute_matrix(const Data<N, Scalar>& data) {
    J_ = task_jacobian<T>(data);
    matrix_only();
  }

  /// As compute_matrix(data), with the columns of the joints where `locked` is true set to zero.
  template <typename DL>
  void compute_matrix(const Data<N, Scalar>& data, const Eigen::DenseBase<DL>& locked) {
    task_jacobian<T>(data, locked, J_);
    matrix_only();
  }

  /// tr G = ‖J‖²_F = Σ σ_j², which lies in [σ_1², m·σ_1²]; needs only G.
  Scalar trace() const { return G_.trace(); }

  /// Compares (σ_m/σ_1)² with r2 from bounds, at a fifth of the eigenvalues' cost: −1 where it
  /// is certainly below, +1 where certainly not, 0 where undecided (within a factor m² of r2;
  /// compute() then tells). With G = L Lᵀ, tr G/m ≤ λ_max ≤ tr G, and tr G⁻¹ = ‖L⁻¹‖²_F, which
  /// lies in [1/λ_min, m/λ_min]. A G that is not numerically positive definite (λ_min below
  /// ~m·ε·λ_max) is below any r2 ≫ ε.
  int compare_ratio_squared(Scalar r2) {
    const Scalar trace = G_.trace();
    if (!(trace > Scalar(0))) return -1;
    llt_.compute(G_);
    if (llt_.info() != Eigen::Success) return -1;
    const Scalar lo = Scalar(1) / (inverse_trace() * trace);  // ≤ λ_min/λ_max ≤ m²·lo
    if (!std::isfinite(lo)) return -1;
    if (Scalar(m * m) * lo < r2) return -1;
    return lo >= r2 ? 1 : 0;
  }

  /// σ_j, j = 0 … m−1, descending (σ_j = √λ_{m−1−j}; a rounding-negative λ reads as 0).
  Scalar sigma(int j) const { return std::sqrt(std::max(lambda_[m - 1 - j], Scalar(0))); }
  Scalar sigma_max() const { return sigma(0); }
  Scalar sigma_min() const { return sigma(m - 1); }
  /// σ_1/σ_m; +inf where σ_m = 0.
  Scalar condition_number() const {
    const Scalar smin = sigma_min();
    return smin > Scalar(0) ? sigma_max() / smin : std::numeric_limits<Scalar>::infinity();
  }
  /// λ_min/λ_max = (σ_m/σ_1)², 0 where J = 0.
  Scalar ratio_squared() const {
    return lambda_[m - 1] > Scalar(0) ? lambda_[0] / lambda_[m - 1] : Scalar(0);
  }
  const TaskJacobian& J() const { return J_; }

  /// The singular vectors of σ_m: u (the eigenvector of λ_min) and v = Jᵀu/σ_m (so that
  /// uᵀJv = σ_m ≥ 0, as the SVD's pair). Needs σ_m > 0; their error is ~ε·κ²/2 times the SVD's,
  /// which well_conditioned() bounds. The first call after compute() solves the eigenproblem
  /// again, with eigenvectors (its eigenvalues are those of compute(): Eigen's tridiagonal QR
  /// applies the same rotations whether or not it accumulates them).
  template <typename DV>
  void sigma_min_vectors(TaskVector& u, Eigen::MatrixBase<DV>& v) {
    if (!u_valid_) {
      eigen_.compute(G_, Eigen::ComputeEigenvectors);
      u_min_ = eigen_.eigenvectors().col(0);
      u_valid_ = true;
    }
    u = u_min_;
    v.noalias() = J_.transpose() * u_min_;
    v /= sigma_min();
  }

  /// out = Jᵀ(G + μ²I)⁻¹ e, the damped-least-squares step (2.8) with damping μ > 0. False (out
  /// untouched) where the Cholesky factorization fails.
  template <typename DE, typename DO>
  bool dls_solve(const Eigen::MatrixBase<DE>& e, Scalar mu, Eigen::MatrixBase<DO>& out) {
    return dls_solve_bounded(e, mu, Scalar(0), out);
  }

  /// As dls_solve(e, μ, out), where bounds from the Cholesky factor L of D = G + μ²I show that
  /// √(λ_min(D)/λ_max(D)) ≥ min_ratio, so that the solve is exact to ~ε/min_ratio² of the step:
  /// with tr D⁻¹ = ‖L⁻¹‖²_F, λ_min(D)/λ_max(D) ≥ 1/(tr D · tr D⁻¹) (compare_ratio_squared). No
  /// eigenvalues are needed, so this works after compute_matrix(). False (out untouched) where
  /// the bound is not met or the factorization fails; the bound is below the true ratio by at
  /// most m², so a J whose ratio is ≥ m·min_ratio always passes. min_ratio = 0 skips the bound.
  template <typename DE, typename DO>
  bool dls_solve_bounded(const Eigen::MatrixBase<DE>& e, Scalar mu, Scalar min_ratio,
                         Eigen::MatrixBase<DO>& out) {
    damped_ = G_;
    damped_.diagonal().array() += mu * mu;
    const Scalar trace_d = damped_.trace();
    if (!(trace_d > Scalar(0))) return false;
    llt_.compute(damped_);
    if (llt_.info() != Eigen::Success) return false;
    if (min_ratio > Scalar(0) && !(inverse_trace() * trace_d * min_ratio * min_ratio <= Scalar(1)))
      return false;
    y_ = llt_.solve(e);
    out.noalias() = J_.transpose() * y_;
    return out.allFinite();
  }

  /// out = t − Jᵀ G⁻¹ J t, the component of t in the null space of J (full rank: m ≤ n and
  /// well_conditioned). False where the Cholesky factorization of G fails.
  template <typename DT, typename DO>
  bool project_null(const Eigen::MatrixBase<DT>& t, Eigen::MatrixBase<DO>& out) {
    llt_.compute(G_);
    if (llt_.info() != Eigen::Success) return false;
    y_.noalias() = J_ * t;
    y_ = llt_.solve(y_);
    out = t;
    out.noalias() -= J_.transpose() * y_;
    return out.allFinite();
  }

 private:
  /// tr A⁻¹ = ‖L⁻¹‖²_F for the matrix A whose Cholesky factor L llt_ holds, column by column
  /// of L⁻¹ by forward substitution (Eigen's blocked triangular solve costs more than that for
  /// an m × m of at most 6 × 6).
  Scalar inverse_trace() const {
    const Gram& L = llt_.matrixLLT();  // L in the lower triangle
    Scalar sum(0);
    TaskVector x;
    for (int j = 0; j < m; ++j) {
      for (int i = j; i < m; ++i) {
        Scalar s = i == j ? Scalar(1) : Scalar(0);
        for (int k = j; k < i; ++k) s -= L(i, k) * x[k];
        x[i] = s / L(i, i);
        sum += x[i] * x[i];
      }
    }
    return sum;
  }

  void matrix_only() {
    G_ = J_.lazyProduct(J_.transpose());
    lambda_.setZero();  // not computed: well_conditioned() and σ read false and 0
    u_valid_ = false;
  }

  void factor(bool eigenvectors) {
    G_ = J_.lazyProduct(J_.transpose());  // coefficient-wise: no GEMM set-up for 6 × 8
    u_valid_ = false;
    if (!G_.allFinite()) {
      lambda_.setZero();
      return;
    }
    eigen_.compute(G_, eigenvectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
    if (eigen_.info() != Eigen::Success) {
      lambda_.setZero();
      return;
    }
    lambda_ = eigen_.eigenvalues();
    if (eigenvectors) {
      u_min_ = eigen_.eigenvectors().col(0);
      u_valid_ = true;
    }
  }

  TaskJacobian J_;
  Gram G_, damped_;
  TaskVector lambda_, u_min_, y_;  // eigenvalues of G, ascending; the eigenvector of λ_min; work
  Eigen::SelfAdjointEigenSolver<Gram> eigen_;
  Eigen::LLT<Gram> llt_;
  bool u_valid_ = false;  // u_min_ is of the current G
};

}  // namespace ftk
