// Local fault tolerance at one configuration (docs/theory.md §6.2): how much dexterity the arm
// keeps right after a joint locks. With J the task Jacobian (m × n, rank m, redundancy
// r = n − m) and ⁱJ the m × (n − 1) Jacobian without column i (joint i locked):
//
//   relative manipulability   ρ_i = √(det(ⁱJ ⁱJᵀ) / det(J Jᵀ)) = ‖row i of N‖,
//
// N (n × r) an orthonormal basis of the null space of J. Why the two agree: ⁱJ ⁱJᵀ = J Jᵀ − j_i
// j_iᵀ (j_i column i of J), so by the matrix determinant lemma the ratio is 1 − j_iᵀ(J Jᵀ)⁻¹ j_i =
// 1 − (J⁺J)_ii = (N Nᵀ)_ii. Summed over i that is trace(N Nᵀ) = r, so the worst case min_i ρ_i is
// at most √(r/n), with equality exactly when every row of N has the same norm (an optimally locally
// fault-tolerant configuration). Also the worst-case post-failure minimum singular value min_i
// σ_m(ⁱJ).
//
// Where J is singular — σ_m ≤ kLocalSingularRatio · σ_1, J = 0, or n < m — the null space is not
// the manifold's tangent space and ρ_i is 0/0: nothing is computed (valid() is false, the
// figures of a result are empty), never 0 or nan.
//
// LocalFaultTolerance<T, N> computes every figure at one configuration. Sized once; for fixed N
// nothing allocates (it reuses JacobianSvd's bounded matrix and solver types, so it adds no
// JacobiSVD instantiation to a program). The measures keep only min_i ρ_i at every
// configuration they visit (LocalBest), from the SVD or the Gram factor they have computed there
// anyway (local_rho_min), and this class evaluates the rest at the best one.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"

namespace ftk {

/// σ_m/σ_1 at or below which J counts as singular and the local measures are not computed (the
/// tolerance to which ftk drives a configuration to a singularity is 1e-10).
inline constexpr double kLocalSingularRatio = 1e-9;

/// √(r/n), the largest min_i ρ_i any configuration can have; 0 for r ≤ 0 or n ≤ 0.
inline double rel_manipulability_bound(int n, int m) {
  return n > 0 && n > m ? std::sqrt(static_cast<double>(n - m) / n) : 0.0;
}

/// min_i ρ_i from the SVD of a task Jacobian: the smallest row norm of V's last n − m columns;
/// empty where J is singular (see the top of this file).
template <Task T, int N>
std::optional<double> local_rho_min(const JacobianSvd<T, N>& svd) {
  constexpr int m = TaskTraits<T>::m;
  const int n = svd.dof();
  if (n < m || !(svd.sigma()[0] > 0) ||
      !(svd.sigma()[m - 1] > kLocalSingularRatio * svd.sigma()[0]))
    return std::nullopt;
  const int r = n - m;
  double best = kInf;
  for (int i = 0; i < n; ++i) best = std::min(best, svd.V().row(i).tail(r).squaredNorm());
  return std::sqrt(best);
}

/// min_i ρ_i from a well-conditioned task Jacobian J (m × n) without an SVD: with J Jᵀ = L Lᵀ,
/// ρ_i² = 1 − ‖L⁻¹ j_i‖² (the determinant lemma above). Exact to ~ε·κ² absolute in ρ_i², so only
/// for the points the measures analyse from J Jᵀ because they are well conditioned (κ ≤ 100; the
/// caller checks). Empty where the Cholesky factorization fails. Nothing allocates for fixed N.
template <Task T, int N>
class GramRho {
 public:
  static constexpr int m = TaskTraits<T>::m;

  explicit GramRho(int n) : X_(m, n) { X_.setZero(); }

  template <typename D>
  std::optional<double> operator()(const Eigen::MatrixBase<D>& J) {
    const int n = static_cast<int>(J.cols());
    if (n < m) return std::nullopt;
    G_ = J.lazyProduct(J.transpose());
    llt_.compute(G_);
    if (llt_.info() != Eigen::Success) return std::nullopt;
    X_ = J;
    llt_.matrixL().solveInPlace(X_);
    double best = kInf;
    for (int i = 0; i < n; ++i) best = std::min(best, 1.0 - X_.col(i).squaredNorm());
    return std::isfinite(best) ? std::optional(std::sqrt(std::max(best, 0.0))) : std::nullopt;
  }

 private:
  Eigen::Matrix<double, m, m> G_;
  Eigen::LLT<Eigen::Matrix<double, m, m>> llt_;
  Eigen::Matrix<double, m, N> X_;
};

/// The best worst-case relative manipulability max_θ min_i ρ_i(θ) over the configurations
/// offered, and where (the first offered of a tie). A configuration whose figure is empty
/// (singular J) is not a candidate.
struct LocalBest {
  std::optional<double> rel_manipulability;
  Eigen::VectorXd theta;  ///< [rad]

  template <typename D>
  void offer(const std::optional<double>& rho_min, const Eigen::MatrixBase<D>& q) {
    if (rho_min && (!rel_manipulability || *rho_min > *rel_manipulability)) {
      rel_manipulability = rho_min;
      theta = q;
    }
  }
  void merge(const LocalBest& other) { offer(other.rel_manipulability, other.theta); }
};

/// The local measures at a configuration of the measure's choice (SizeResult::local): the one
/// where min_i ρ_i was largest, and every figure there. Empty figures: not computed (no regular
/// configuration was visited).
struct LocalFaultToleranceResult {
  std::optional<double> rel_manipulability;      ///< max over the visited θ of min_i ρ_i(θ)
  std::optional<double> bound;                   ///< √(r/n); empty for r < 0
  Eigen::VectorXd theta;                         ///< where the maximum is reached [rad]
  Eigen::VectorXd rho;                           ///< ρ_i there (empty vector when not computed)
  Eigen::VectorXd post_failure_sigma;            ///< σ_m(ⁱJ) there, per joint
  std::optional<double> post_failure_sigma_min;  ///< min_i σ_m(ⁱJ) there
};

/// Every local figure at one configuration: ρ_i per joint, min_i ρ_i, the bound √(r/n), σ_m(ⁱJ)
/// per joint and its minimum.
template <Task T, int N = Eigen::Dynamic>
class LocalFaultTolerance {
 public:
  static constexpr int m = TaskTraits<T>::m;
  using Svd = JacobianSvd<T, N>;
  using TaskJacobian = typename Svd::TaskJacobian;  // bounded by 6 × kMaxCols: inline storage
  using Solver = typename Svd::Solver;
  using JointVector = Eigen::Matrix<double, N, 1>;

  explicit LocalFaultTolerance(int n)
      : J_(m, n),
        reduced_(m, std::max(n - 1, 0)),
        svd_(m, n, Eigen::ComputeFullU | Eigen::ComputeFullV),
        reduced_svd_(m, std::max(n - 1, 1), 0),
        rho_(n),
        post_(n),
        n_(n) {
    J_.setZero();
    reduced_.setZero();
    rho_.setZero();
    post_.setZero();
  }

  /// The figures at the configuration of `data` (compute_jacobian must have run). Returns
  /// valid().
  bool compute(const Data<N>& data) { return compute_jacobian(task_jacobian<T>(data)); }

  /// The figures of a task Jacobian J (m × n) given directly.
  template <typename D>
  bool compute_jacobian(const Eigen::MatrixBase<D>& J) {
    J_ = J;
    valid_ = false;
    if (n_ < m || !J_.allFinite()) return false;
    svd_.compute(J_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& s = svd_.singularValues();
    if (!(s[0] > 0) || !(s[m - 1] > kLocalSingularRatio * s[0])) return false;
    const int r = n_ - m;
    for (int i = 0; i < n_; ++i) rho_[i] = svd_.matrixV().row(i).tail(r).norm();
    for (int i = 0; i < n_; ++i) {
      // ⁱJ: the columns before i, then those after it.
      reduced_.leftCols(i) = J_.leftCols(i);
      reduced_.rightCols(n_ - 1 - i) = J_.rightCols(n_ - 1 - i);
      if (n_ - 1 < m) {
        post_[i] = 0;  // fewer joints left than task coordinates: rank < m
        continue;
      }
      reduced_svd_.compute(reduced_, 0);
      post_[i] = reduced_svd_.singularValues()[m - 1];
    }
    valid_ = true;
    return true;
  }

  /// Whether the last compute found J of full rank m (else no figure is defined).
  bool valid() const { return valid_; }
  int dof() const { return n_; }
  /// ρ_i, i = 0 … n − 1 (valid() only).
  const JointVector& rho() const { return rho_; }
  double rho_min() const { return rho_.minCoeff(); }
  /// The joint of smallest ρ_i (0-based; the lowest of a tie).
  int worst_joint() const {
    int k = 0;
    for (int i = 1; i < n_; ++i)
      if (rho_[i] < rho_[k]) k = i;
    return k;
  }
  /// √(r/n) for this shape.
  double bound() const { return rel_manipulability_bound(n_, m); }
  /// σ_m(ⁱJ), i = 0 … n − 1 (valid() only): 0 where ⁱJ has lost rank.
  const JointVector& post_failure_sigma() const { return post_; }
  double post_failure_sigma_min() const { return post_.minCoeff(); }

 private:
  TaskJacobian J_, reduced_;
  Solver svd_, reduced_svd_;
  JointVector rho_, post_;
  int n_;
  bool valid_ = false;
};

/// Every local figure at the configuration q [rad] of the model, as a result (empty figures
/// where J is singular there; the bound whenever n ≥ m).
template <Task T, int N>
LocalFaultToleranceResult local_fault_tolerance_at(const Model<N>& model,
                                                   const Eigen::Matrix<double, N, 1>& q) {
  constexpr int m = TaskTraits<T>::m;
  const int n = model.dof();
  LocalFaultToleranceResult out;
  if (n >= m) out.bound = rel_manipulability_bound(n, m);
  Data<N> data(model);
  compute_kinematics(model, data, q);
  LocalFaultTolerance<T, N> local(n);
  if (!local.compute(data)) return out;
  out.theta = q;
  out.rel_manipulability = local.rho_min();
  out.rho = local.rho();
  out.post_failure_sigma = local.post_failure_sigma();
  out.post_failure_sigma_min = local.post_failure_sigma_min();
  return out;
}

/// The local result of a measure: every figure at best.theta, the configuration of largest
/// min_i ρ_i it visited (min_i ρ_i recomputed there from the SVD, equal to the measure's own to
/// rounding). Only the bound where it visited no regular configuration.
template <Task T, int N>
LocalFaultToleranceResult local_fault_tolerance_of(const Model<N>& model, const LocalBest& best) {
  if (!best.rel_manipulability) {
    LocalFaultToleranceResult out;
    constexpr int m = TaskTraits<T>::m;
    if (model.dof() >= m) out.bound = rel_manipulability_bound(model.dof(), m);
    return out;
  }
  LocalFaultToleranceResult out =
      local_fault_tolerance_at<T, N>(model, Eigen::Matrix<double, N, 1>(best.theta));
  if (!out.rel_manipulability) {  // singular to the SVD's σ, regular to the measure's: its figure
    out.rel_manipulability = best.rel_manipulability;
    out.theta = best.theta;
  }
  return out;
}

}  // namespace ftk
