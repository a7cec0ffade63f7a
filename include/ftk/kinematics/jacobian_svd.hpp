// The SVD of the task Jacobian J (m × n) and what is built from it (docs/theory.md §2): singular
// values σ_1 ≥ … ≥ σ_min(m,n), a null-space basis and projector N_J, the damped-least-squares
// inverse J⁺_λ = Σ σ_j/(σ_j² + λ²) v_j u_jᵀ (2.8), and the condition number σ_1/σ_min(m,n).
// Sized once. For fixed sizes nothing here allocates, compute() included. For Eigen::Dynamic only
// compute() does: Eigen 3.4's QR preconditioner (ColPivHouseholderQR of Jᵀ) makes a small heap
// temporary per Householder step on every call; the rest never allocates after construction
// (tests/kinematics/jacobian_svd_test.cpp checks both).
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <algorithm>
#include <limits>

#include "ftk/dispatch.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/task.hpp"

namespace ftk {

template <Task T, int N = Eigen::Dynamic, typename Scalar = double>
class JacobianSvd {
 public:
  static constexpr int m = TaskTraits<T>::m;
  /// The SVD works on a matrix whose sizes are run-time values: for a fixed N bounded at
  /// compile time by 6 × max(N, kMaxFixedDof), so that its storage is inline and nothing
  /// allocates; for Eigen::Dynamic a MatrixX. Every task and every fixed N ≤ kMaxFixedDof
  /// therefore shares one JacobiSVD instantiation: JacobiSVD is by far the most expensive thing
  /// in ftk to compile, and one type per exact m × N shape would multiply that cost by every
  /// (task, joint count) a program uses. The bounded type is slightly slower per SVD than the
  /// exact one (tests/bench/kinematics_bench.cpp, PoseJacobianSvd, compares them).
  static constexpr int kMaxCols =
      N == Eigen::Dynamic ? Eigen::Dynamic : (N > kMaxFixedDof ? N : kMaxFixedDof);
  static constexpr int kMaxRows = N == Eigen::Dynamic ? Eigen::Dynamic : 6;
  using TaskJacobian =
      Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kMaxCols>;
  // JacobiSVD of a matrix with compile-time bounds cannot compute thin U and V: use full ones.
  using Solver = Eigen::JacobiSVD<TaskJacobian>;
  using SingularValues = typename Solver::SingularValuesType;
  using JointVector = Eigen::Matrix<Scalar, N, 1>;
  using TaskVector = Eigen::Matrix<Scalar, m, 1>;

  explicit JacobianSvd(int n)
      : J_(m, n), svd_(m, n, Eigen::ComputeFullU | Eigen::ComputeFullV), n_(n) {
    J_.setZero();
  }

  /// SVD of the task rows of data.J (compute_jacobian must have run).
  void compute(const Data<N, Scalar>& data) {
    J_ = task_jacobian<T>(data);
    svd_.compute(J_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  }

  /// As compute(data), with the columns of the joints where `locked` is true set to zero: the
  /// SVD of the Jacobian of the remaining joints (the DLS step then leaves locked joints alone).
  template <typename DL>
  void compute(const Data<N, Scalar>& data, const Eigen::DenseBase<DL>& locked) {
    task_jacobian<T>(data, locked, J_);
    svd_.compute(J_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  }

  int dof() const { return n_; }
  int rank_capacity() const { return std::min(m, n_); }   ///< number of singular values
  int redundancy() const { return std::max(0, n_ - m); }  ///< generic null-space dimension
  const TaskJacobian& J() const { return J_; }
  const SingularValues& sigma() const { return svd_.singularValues(); }
  const typename Solver::MatrixUType& U() const { return svd_.matrixU(); }
  const typename Solver::MatrixVType& V() const { return svd_.matrixV(); }

  /// σ_1/σ_min(m,n); +inf at an exact singularity.
  Scalar condition_number() const {
    const Scalar smin = sigma()[rank_capacity() - 1];
    return smin > Scalar(0) ? sigma()[0] / smin : std::numeric_limits<Scalar>::infinity();
  }

  /// Number of singular values ≤ tol · σ_1 (the rank deficiency at a singular point).
  int rank_deficiency(Scalar relative_tol) const {
    int r = 0;
    for (int j = 0; j < rank_capacity(); ++j)
      if (sigma()[j] <= relative_tol * sigma()[0]) ++r;
    return r;
  }

  /// Column k (0-based) of the null-space basis of a full-rank J: V's columns m…n−1, and
  /// beyond them the right singular vectors of the smallest singular values.
  auto null_vector(int k) const { return V().col(n_ - 1 - k); }

  /// N_J = I − J⁺J restricted to the generic null space: Σ_{k<n−m} v_k v_kᵀ.
  template <typename D>
  void null_projector(const Eigen::MatrixBase<D>& P_out) const {
    auto& P = const_cast<Eigen::MatrixBase<D>&>(P_out);
    const int r = redundancy();
    P.noalias() = V().rightCols(r) * V().rightCols(r).transpose();
  }

  /// out = J⁺_λ e, the damped-least-squares step (λ = 0: the pseudo-inverse, with singular
  /// values below `cutoff`·σ_1 dropped).
  template <typename DE, typename DO>
  void dls_solve(const Eigen::MatrixBase<DE>& e, Scalar lambda, const Eigen::MatrixBase<DO>& out_,
                 Scalar cutoff = Scalar(1e-12)) const {
    auto& out = const_cast<Eigen::MatrixBase<DO>&>(out_);
    out.setZero();
    const Scalar l2 = lambda * lambda;
    for (int j = 0; j < rank_capacity(); ++j) {
      const Scalar s = sigma()[j];
      if (s <= cutoff * sigma()[0] && lambda == Scalar(0)) continue;
      const Scalar w = s / (s * s + l2);
      if (w == Scalar(0)) continue;
      out += (w * U().col(j).dot(e)) * V().col(j);
    }
  }

 private:
  TaskJacobian J_;
  Solver svd_;
  int n_;
};

}  // namespace ftk
