// Per-joint range estimate on a self-motion manifold of redundancy ≥ 2 (docs/theory.md §3, eq. 7):
// for joint i and each sign, repeat
//     Δθ = ±γ · N_J ê_i + J⁺ (x_d − f(θ))
// (N_J the null-space projector, ê_i the i-th unit vector, J⁺ the damped-least-squares inverse)
// until joint i has covered 2π or the projection N_J ê_i vanishes (a local extreme of θ_i on
// the manifold). Here it runs as predictor–corrector: the predictor moves γ along the unit
// direction N_J ê_i/‖N_J ê_i‖, the corrector is the J⁺ e term iterated (IK) until f(θ) = x_d
// again; γ adapts (grown after an easy correction, halved after a failed one or a step that
// does not advance θ_i).
//
// It is a lower bound on |A_i| and a weak one: it stops at local extremes of θ_i and it stalls
// when started exactly on a singular configuration, where the numerical null space contains a
// direction that leaves the manifold. So it runs from the start and from several slightly
// perturbed starts re-projected onto the manifold by IK, and takes the union per joint.
// Every loop is capped (steps per run, halvings per step, corrector iterations).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "ftk/detail/enum_names.hpp"
#include "ftk/error.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/local.hpp"
#include "ftk/measure/visits.hpp"
#include "ftk/random.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct Eq7Options {
  double gamma_initial = 0.05;  ///< null-space step [rad]
  double gamma_min = 1e-5;      ///< below it a run stops (stalled or at an extreme)
  double gamma_max = 0.2;
  double null_tolerance = 1e-6;         ///< ‖N_J ê_i‖ below it: a local extreme of θ_i, stop
  int max_steps = 4000;                 ///< accepted or rejected steps per run
  long max_total_steps = 60000;         ///< over all runs: a budget on the estimate's cost
  int correction_iterations = 8;        ///< corrector (DLS) iterations per step
  double correction_tolerance = 1e-10;  ///< task_distance a corrected step must reach
  int perturbed_starts = 4;             ///< extra starts: the start perturbed and re-projected
  double perturbation = 0.05;           ///< standard deviation of the perturbation [rad]
  double singular_tolerance = 1e-8;     ///< a perturbed start with σ_m ≤ this·σ_1 is retried
  bool include_start = true;            ///< also run from the unperturbed start
  bool all_joints = false;  ///< count every joint's sweep on every run (a tighter lower bound)
                            ///< instead of joint i on its own runs only (the source's eq. 7)
  std::uint64_t seed = 1;
  bool limits = false;      ///< runs stop at the model's joint limits (a start outside is skipped)
  StopFlag stop = nullptr;  ///< set to end the estimate at the next step (`interrupted`)
  VisitOptions visits;      ///< the walks' conditioning (and configurations, if asked)
};

enum class RangeEstimateStatus {
  ok,
  no_start,       ///< neither the start nor a perturbed start reaches x_d: size 0
  invalid_input,  ///< x_d or the start not finite: size 0
};

inline const char* to_string(RangeEstimateStatus s) {
  static constexpr detail::EnumName<RangeEstimateStatus> kNames[] = {
      {RangeEstimateStatus::ok, "ok"},
      {RangeEstimateStatus::no_start, "no_start"},
      {RangeEstimateStatus::invalid_input, "invalid_input"},
  };
  return detail::name_of(kNames, s);
}

struct Eq7Result {
  RangeEstimateStatus status = RangeEstimateStatus::no_start;
  std::vector<ArcSet> sets;  ///< visited angles per joint (a subset of A_i)
  Eigen::VectorXd ranges;    ///< their measures [rad]
  double size = 0;           ///< Σ ranges, a lower bound on size(x_d)
  long steps = 0;            ///< predictor steps tried, over all runs
  int starts = 0;            ///< starts that reached the manifold and were run
  bool interrupted = false;  ///< Eq7Options::stop cut the estimate short (a smaller bound)
  Visits visits;             ///< every start run and every accepted step of the walks
};

namespace detail {

template <Task T, int N>
class RangeEstimator {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;
  using Projector = Eigen::Matrix<double, N, N>;

  RangeEstimator(const Model<N>& model, const Eigen::Isometry3d& x_d, const Eq7Options& options,
                 Eq7Result& result)
      : model_(model),
        x_d_(x_d),
        opt_(options),
        result_(result),
        n_(model.dof()),
        data_(model),
        gram_(model.dof()),
        svd_(model.dof()),
        gram_rho_(model.dof()),
        ik_(model),
        limits_(model, options.limits),
        P_(model.dof(), model.dof()),
        e_(model.dof()),
        column_(model.dof()),
        lo_(model.dof()),
        hi_(model.dof()) {
    ik_.options().max_iterations = std::max(1, options.correction_iterations);
    ik_.options().tolerance = options.correction_tolerance;
  }

  /// Brings q onto the manifold (IK, joint `lock` held fixed if ≥ 0); false if it does not get
  /// there.
  bool project(JointVector& q, int lock = -1) {
    const int saved = ik_.options().max_iterations;
    ik_.options().max_iterations = 100;
    Eigen::Matrix<bool, N, 1> locked = Eigen::Matrix<bool, N, 1>::Constant(n_, false);
    if (lock >= 0) locked[lock] = true;
    const IkResult r = ik_.solve(x_d_, q, locked);
    ik_.options().max_iterations = saved;
    return r.converged() && q.allFinite();
  }

  /// True if J at q has full rank m (σ_m > tol·σ_1).
  bool regular(const JointVector& q, double tol) {
    compute_kinematics(model_, data_, q);
    analyse();
    if (!by_svd_) return true;  // σ_m/σ_1 ≥ kGramRatio > tol
    const int m = svd_.rank_capacity();
    return svd_.sigma()[m - 1] > tol * svd_.sigma()[0];
  }

  /// Perturbed start number s: `start` perturbed and re-projected onto the manifold, in `found`
  /// (false if no attempt reached it). A perturbation re-projected by plain IK often falls
  /// straight back onto a singular sheet of the manifold (the 8-joint table location:
  /// θ2 = θ7 = 0 is a 2-D set of singular solutions), so the projection holds one perturbed
  /// joint fixed, and a start that is still singular is retried with another joint held and a
  /// larger perturbation; the last one reached is kept.
  bool perturbed_start(const JointVector& start, int s, Random& rng, JointVector& found) {
    bool have = false;
    for (int attempt = 0; attempt < 2 * n_; ++attempt) {
      const int hold = (s + attempt) % n_;
      const double eps = opt_.perturbation * (1.0 + attempt / n_);
      JointVector q = start;
      for (int i = 0; i < n_; ++i) q[i] += eps * rng.normal();
      if (!project(q, hold)) {
        q = start;
        for (int i = 0; i < n_; ++i) q[i] += eps * rng.normal();
        if (!project(q)) continue;
      }
      found = q;
      have = true;
      if (regular(q, opt_.singular_tolerance)) break;
    }
    return have;
  }

  /// All runs (every joint, both signs) from one start on the manifold.
  void run_start(const JointVector& start) {
    if (!limits_.inside(start)) return;
    ++result_.starts;
    compute_kinematics(model_, data_, start);
    analyse();
    visit(-1, start);
    for (int i = 0; i < n_; ++i)
      for (int sign : {+1, -1}) run(start, i, sign);
  }

 private:
  /// One run of eq. 7 for joint i in direction sign.
  void run(const JointVector& start, int i, int sign) {
    JointVector theta = start, trial(n_);
    lo_ = start;
    hi_ = start;
    double gamma = std::clamp(opt_.gamma_initial, opt_.gamma_min, opt_.gamma_max);
    bool unvisited = false;  // theta is an accepted step not counted yet (the start is)
    bool current = false;    // data_ and column_ are at theta (a rejected step leaves them)
    double norm = 0;
    for (int step = 0; step < opt_.max_steps && result_.steps < opt_.max_total_steps; ++step) {
      if ((result_.interrupted = result_.interrupted || stop_requested(opt_.stop))) break;
      ++result_.steps;
      if (!current) {
        // The corrector leaves its kinematics at the step it converged to, theta.
        if (unvisited)
          data_ = ik_.data();
        else
          compute_kinematics(model_, data_, theta);
        analyse();
        if (unvisited) visit(i, theta);
        unvisited = false;
        null_column(i);
        norm = column_.norm();
        if (!(norm > opt_.null_tolerance)) break;  // local extreme of θ_i (or NaN)
        current = true;
      }
      // Predictor along N_J ê_i (unit), then the J⁺ e corrector iterated to the manifold.
      trial = theta + (sign * gamma / norm) * column_;
      const IkResult r = ik_.solve(x_d_, trial);
      const double advance = sign * (trial[i] - theta[i]);
      const double moved = (trial - theta).norm();
      if (r.converged() && trial.allFinite() && advance > 0 && moved <= 2 * gamma &&
          limits_.inside(trial)) {
        theta = trial;
        unvisited = true;
        current = false;
        lo_ = lo_.cwiseMin(theta);
        hi_ = hi_.cwiseMax(theta);
        if (hi_[i] - lo_[i] >= kTwoPi) break;  // joint i went all the way round
        if (r.iterations <= 2) gamma = std::min(gamma * 1.5, opt_.gamma_max);
      } else {
        gamma *= 0.5;
        if (gamma < opt_.gamma_min) break;  // stalled, or pinned at an extreme
      }
    }
    if (unvisited) {
      data_ = ik_.data();  // no solve since the one that reached theta
      analyse();
      visit(i, theta);
    }
    // The path is continuous, so joint j covered the unwrapped interval [lo_j, hi_j].
    for (int j = 0; j < n_; ++j)
      if (opt_.all_joints || j == i) result_.sets[j].add_interval(lo_[j], hi_[j]);
  }

  /// σ at the current kinematics from J Jᵀ where J is well conditioned, else by the SVD
  /// (docs/theory.md §2, "Regular points without an SVD").
  void analyse() {
    gram_.compute(data_);
    by_svd_ = !gram_.well_conditioned(kGramRatio);
    if (by_svd_) svd_.compute(data_);
  }

  /// column_ = N_J ê_i, column i of the null-space projector, at the point analysed: at a
  /// well-conditioned point ê_i − Jᵀ(J Jᵀ)⁻¹ J ê_i.
  void null_column(int i) {
    e_.setZero();
    e_[i] = 1;
    if (!by_svd_ && gram_.project_null(e_, column_)) return;
    if (!by_svd_) svd_.compute(data_);
    by_svd_ = true;
    svd_.null_projector(P_);
    column_ = P_.col(i);
  }

  /// Counts theta, whose kinematics are the current ones and analysed (joint -1: a start).
  void visit(int joint, const JointVector& theta) {
    const double cond = by_svd_ ? svd_.condition_number() : gram_.condition_number();
    const std::optional<double> rho = by_svd_ ? local_rho_min(svd_) : gram_rho_(gram_.J());
    result_.visits.add(joint, theta, cond, rho, opt_.visits);
  }

  const Model<N>& model_;
  Eigen::Isometry3d x_d_;
  const Eq7Options& opt_;
  Eq7Result& result_;
  int n_;
  Data<N> data_;
  JacobianGram<T, N> gram_;
  JacobianSvd<T, N> svd_;
  bool by_svd_ = false;  // the point analysed is not well conditioned: svd_ holds it
  GramRho<T, N> gram_rho_;
  IkSolver<T, N> ik_;
  JointLimits limits_;
  Projector P_;
  JointVector e_, column_, lo_, hi_;
};

}  // namespace detail

/// The eq. 7 estimate of the per-joint ranges of the manifold through `start` (projected onto
/// f(θ) = x_d first), as the union over the start and options.perturbed_starts perturbed,
/// re-projected starts. Every range is a lower bound on the locked-joint measure's.
template <Task T, int N>
Eq7Result eq7_estimate(const Model<N>& model, const Eigen::Isometry3d& x_d,
                       const Eigen::Matrix<double, N, 1>& start, const Eq7Options& options = {}) {
  if (start.size() != model.dof())
    throw InvalidArgument("ftk::eq7_estimate: the start has " + std::to_string(start.size()) +
                          " joints, the model " + std::to_string(model.dof()));
  if (!model.all_revolute())
    throw InvalidArgument("ftk::eq7_estimate: every joint must be revolute");
  const int n = model.dof();
  Eq7Result result;
  result.sets.assign(n, ArcSet());
  result.ranges = Eigen::VectorXd::Zero(n);
  if (!x_d.matrix().allFinite() || !start.allFinite()) {
    result.status = RangeEstimateStatus::invalid_input;
    return result;
  }
  detail::RangeEstimator<T, N> estimator(model, x_d, options, result);
  if (options.include_start) {
    Eigen::Matrix<double, N, 1> q = start;
    if (estimator.project(q)) estimator.run_start(q);
  }
  Random rng(Random::derive(options.seed, 7));
  for (int s = 0; s < std::max(0, options.perturbed_starts) && !result.interrupted; ++s) {
    Eigen::Matrix<double, N, 1> found;
    if (estimator.perturbed_start(start, s, rng, found)) estimator.run_start(found);
  }
  result.status = result.starts > 0 ? RangeEstimateStatus::ok : RangeEstimateStatus::no_start;
  const JointLimits limits(model, options.limits);
  for (int i = 0; i < n; ++i) {
    result.sets[i] = limits.clip(i, result.sets[i]);
    const double r = result.sets[i].measure();
    result.ranges[i] = std::isfinite(r) ? r : 0.0;
  }
  result.size = result.ranges.sum();
  return result;
}

}  // namespace ftk
