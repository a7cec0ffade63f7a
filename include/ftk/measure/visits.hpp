// The configurations the measures of redundancy ≥ 2 visit and how well conditioned they are
// (docs/theory.md §3.6): the locked-joint sweep's solution at every grid angle it reaches, and
// eq. 7's start and accepted steps. frac_cond_below is the share of those with a finite
// condition number whose condition number is below the threshold; the tracer's (r = 1) is a
// share of arc length instead, which a sweep over a grid of locked angles has no analogue of.
// The configurations themselves are kept only when asked (`--trace`).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/local.hpp"

namespace ftk {

/// How the measures count and keep the configurations they visit.
struct VisitOptions {
  double cond_threshold = 10;  ///< frac_cond_below counts the visits with cond below it
  bool record = false;         ///< keep every visited configuration (for --trace)
};

/// One configuration a measure visited (kept when VisitOptions::record is set).
struct Visit {
  int joint = 0;  ///< 0-based: the joint held (locked-joint sweep) or walked (eq. 7); -1: a start
  Eigen::VectorXd theta;  ///< [rad]
  double cond = kInf;     ///< of the task Jacobian; infinite where it is exactly singular
  std::optional<double> rel_manipulability;  ///< min_i ρ_i (local.hpp); empty: J singular
};

/// The visited configurations of one measure: counts always, the configurations on request.
struct Visits {
  long regular = 0;  ///< visits with a finite condition number
  long below = 0;    ///< of those, the ones below VisitOptions::cond_threshold
  std::vector<Visit> samples;
  LocalBest local;  ///< the largest min_i ρ_i over the visits (local.hpp), and where

  /// Counts theta, of condition number `cond` and min_i ρ_i `rho` (empty: J singular).
  template <typename Derived>
  void add(int joint, const Eigen::MatrixBase<Derived>& theta, double cond,
           const std::optional<double>& rho, const VisitOptions& options) {
    if (std::isfinite(cond)) {
      ++regular;
      if (cond < options.cond_threshold) ++below;
    }
    local.offer(rho, theta);
    if (options.record) samples.push_back({joint, Eigen::VectorXd(theta), cond, rho});
  }

  /// The counts of both (the samples stay where they are).
  void add_counts(const Visits& other) {
    regular += other.regular;
    below += other.below;
  }

  /// The share of regular visits below the threshold; empty when there was none.
  std::optional<double> fraction() const {
    if (regular == 0) return std::nullopt;
    return static_cast<double>(below) / static_cast<double>(regular);
  }
};

namespace detail {

/// The condition number of the task Jacobian at a configuration, and min_i ρ_i there, with its
/// own kinematics so that a measure's solver state is left untouched. Both come from J Jᵀ where
/// J is well conditioned (σ_m/σ_1 ≥ kGramRatio), else from the SVD.
template <Task T, int N>
class ConditionProbe {
 public:
  explicit ConditionProbe(const Model<N>& model)
      : model_(&model), data_(model), gram_(model.dof()), svd_(model.dof()), rho_(model.dof()) {}

  double operator()(const Eigen::Matrix<double, N, 1>& q) {
    compute_kinematics(*model_, data_, q);
    gram_.compute(data_);
    if (gram_.well_conditioned(kGramRatio)) {
      rho_min_ = rho_(gram_.J());
      return gram_.condition_number();
    }
    svd_.compute(data_);
    rho_min_ = local_rho_min(svd_);
    return svd_.condition_number();
  }

  /// min_i ρ_i at the configuration of the last call (local.hpp); empty where J is singular.
  std::optional<double> rel_manipulability() const { return rho_min_; }

 private:
  const Model<N>* model_;
  Data<N> data_;
  JacobianGram<T, N> gram_;
  JacobianSvd<T, N> svd_;
  GramRho<T, N> rho_;
  std::optional<double> rho_min_;
};

}  // namespace detail
}  // namespace ftk
