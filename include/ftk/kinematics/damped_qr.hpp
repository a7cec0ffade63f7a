// The damped-least-squares step J⁺_μ e = Jᵀ(J Jᵀ + μ²I)⁻¹e of docs/theory.md (2.8) where J is
// nearly singular, by two Householder QR factorizations instead of an SVD, at about a third of
// its cost and with the same accuracy (~ε·σ_1/√(σ_m² + μ²) relative, where the Cholesky solve of
// jacobian_gram.hpp has the square of that). With Jᵀ = Q R (n × m, Q with orthonormal columns),
// J = Rᵀ Qᵀ, so the step is Q z with z = argmin ‖Rᵀz − e‖² + μ²‖z‖²: an m × m damped least-squares
// problem, solved by the QR factorization of [Rᵀ; μI]. The factorization of Jᵀ does not depend on
// μ: factor() once, then solve() for every damping tried. Sized once. For fixed sizes nothing here
// allocates; for Eigen::Dynamic each Householder step on the n rows of Jᵀ makes a small heap
// temporary, as the QR preconditioner of JacobiSVD does (tests/kinematics/jacobian_svd_test.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/task.hpp"

namespace ftk {

template <Task T, int N = Eigen::Dynamic, typename Scalar = double>
class DampedQr {
 public:
  static constexpr int m = TaskTraits<T>::m;
  using JointVector = Eigen::Matrix<Scalar, N, 1>;
  using TaskVector = Eigen::Matrix<Scalar, m, 1>;

  explicit DampedQr(int n) : Jt_(n, m), outer_(n, m) { Jt_.setZero(); }

  /// Factors Jᵀ from the task rows of data.J (compute_jacobian must have run), with the columns
  /// of the joints where `locked` is true set to zero (the step then leaves them alone).
  template <typename DL>
  void factor(const Data<N, Scalar>& data, const Eigen::DenseBase<DL>& locked) {
    auto J = Jt_.transpose();  // J written through a view of Jᵀ's storage
    task_jacobian<T>(data, locked, J);
    outer_.compute(Jt_);
  }

  /// out = Jᵀ(J Jᵀ + μ²I)⁻¹e for the J of the last factor(), μ > 0.
  template <typename DE, typename DO>
  void solve(const Eigen::MatrixBase<DE>& e, Scalar mu, Eigen::MatrixBase<DO>& out) {
    A_.template topRows<m>() =
        outer_.matrixQR().template topRows<m>().template triangularView<Eigen::Upper>().transpose();
    A_.template bottomRows<m>().setZero();
    A_.template bottomRows<m>().diagonal().setConstant(mu);
    inner_.compute(A_);
    b_.template head<m>() = e;
    b_.template tail<m>().setZero();
    b_.applyOnTheLeft(inner_.householderQ().adjoint());
    out.setZero();
    out.template head<m>() =
        inner_.matrixQR().template topRows<m>().template triangularView<Eigen::Upper>().solve(
            b_.template head<m>());
    out.applyOnTheLeft(outer_.householderQ());
  }

 private:
  using Stacked = Eigen::Matrix<Scalar, 2 * m, m>;
  Eigen::Matrix<Scalar, N, m> Jt_;
  Eigen::HouseholderQR<Eigen::Matrix<Scalar, N, m>> outer_;  // Jᵀ = Q R
  Eigen::HouseholderQR<Stacked> inner_;                      // [Rᵀ; μI]
  Stacked A_;
  Eigen::Matrix<Scalar, 2 * m, 1> b_;
};

}  // namespace ftk
