// The size of the self-motion manifolds of a location, whatever the redundancy r = n − m
// (docs/theory.md §1, §3): r = 1 traces every manifold (the locked-joint sweep may cross-check
// it); r ≥ 2 reports the union of the locked-joint measure and the eq. 7 estimate (each figure
// also on its own); r ≤ 0 has isolated solutions only, so every range is 0.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/all_manifolds.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/eq7.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/local.hpp"
#include "ftk/measure/locked_joint.hpp"
#include "ftk/measure/visits.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

/// Which figure is "the size" (the designer's objective).
enum class SizeMethod {
  standard,  ///< traced for r = 1, locked-joint ∪ eq. 7 for r ≥ 2 (what ftk_analyze reports)
  eq7,       ///< the eq. 7 estimate for r ≥ 2 (fast lower bound; traced for r = 1)
  locked,    ///< the locked-joint measure for any r
};

struct SizeOptions {
  SizeMethod method = SizeMethod::standard;
  ManifoldsOptions manifolds;  ///< tracer and multi-start IK (r = 1)
  LockedJointOptions locked;   ///< locked-joint sweep
  Eq7Options eq7;              ///< eq. 7 estimate (r ≥ 2)
  bool verify_locked = false;  ///< r = 1: also run the locked-joint sweep
  bool with_eq7 = true;        ///< r ≥ 2 and method standard: also report the eq. 7 figure
  bool limits = false;      ///< apply the model's joint limits (JointLimits): every measure keeps
                            ///< to them and the optimum is the sum of the limit widths
  StopFlag stop = nullptr;  ///< set to end the measure early: the result is `interrupted`
};

struct SizeResult {
  int redundancy = 0;
  double size = 0;
  Eigen::VectorXd ranges;
  /// A_i per joint: the covered arcs whose measures are `ranges` (the tracer's for r = 1, the
  /// locked-joint ∪ eq. 7 union for r ≥ 2, the chosen measure's otherwise; empty for r ≤ 0).
  std::vector<ArcSet> sets;
  double optimal_size = 0;  ///< n·2π, or Σ limit widths with SizeOptions::limits
  bool limits = false;      ///< the joint limits were applied
  int manifolds = 0;
  int singular_points = 0;
  double min_cond = kInf;
  Eigen::VectorXd min_cond_theta;
  /// r = 1: the share of traced arc length where cond < TraceOptions::cond_threshold; r ≥ 2:
  /// the share of the regular configurations the measures visited (visits.hpp) below it. Empty
  /// when nothing regular was visited, and for r ≤ 0 (no manifold to measure).
  std::optional<double> frac_cond_below;
  bool complete = true;      ///< false when a budget or a stop cut a measure short
  bool interrupted = false;  ///< SizeOptions::stop cut it short: every figure is a lower bound
  std::optional<double> size_locked;
  Eigen::VectorXd ranges_locked;
  std::optional<double> size_eq7;
  Eigen::VectorXd ranges_eq7;
  TraceResult traced;     ///< r = 1: the tracer's result (samples when requested)
  Visits visited_locked;  ///< the locked-joint sweep's grid solutions (kept when requested)
  Visits visited_eq7;     ///< eq. 7's starts and steps (kept when requested)
  /// Local fault tolerance (ftk/measure/local.hpp) at the visited configuration of largest
  /// min_i ρ_i: for r = 1 over the traced samples, for r ≥ 2 over visited_locked and visited_eq7
  /// (those of the measures that ran), for r ≤ 0 at q itself.
  LocalFaultToleranceResult local;

  double fraction() const { return optimal_size > 0 ? size / optimal_size : 0; }
};

namespace detail {

// The condition number at the configurations a measure visits: the smallest, and where (the
// tracer keeps its own).
template <Task T, int N>
class DexterityWatch {
 public:
  explicit DexterityWatch(const Model<N>& model) : model_(model), data_(model), svd_(model.dof()) {}

  void consider(SizeResult& report, const Eigen::Matrix<double, N, 1>& c) {
    compute_kinematics(model_, data_, c);
    svd_.compute(data_);
    const double cond = svd_.condition_number();
    if (cond < report.min_cond) {
      report.min_cond = cond;
      report.min_cond_theta = c;
    }
  }

 private:
  const Model<N>& model_;
  Data<N> data_;
  JacobianSvd<T, N> svd_;
};

// r = 1: the size, ranges, manifolds and dexterity are the tracer's.
inline void take_traced(SizeResult& report) {
  const TraceResult& t = report.traced;
  report.size = t.size();
  for (int i = 0; i < report.ranges.size(); ++i) report.ranges[i] = t.range(i);
  report.sets = t.sets;
  report.manifolds = t.manifolds;
  report.singular_points = static_cast<int>(t.singular_points.size());
  report.min_cond = t.min_cond;
  report.min_cond_theta = t.min_cond_theta;
  if (t.arc_length > 0 || t.min_cond < kInf) report.frac_cond_below = t.frac_cond_below();
  report.complete = t.complete;
  report.interrupted = t.interrupted;
}

// The locked-joint figures; as the size (`is_size`: nothing was traced) also its ranges, its
// seeds as the manifolds found, and the dexterity at its witnesses.
template <Task T, int N>
void take_locked(SizeResult& report, const LockedJointResult<N>& r, bool is_size,
                 DexterityWatch<T, N>& dexterity) {
  report.size_locked = r.size;
  report.ranges_locked = r.ranges;
  report.complete = report.complete && r.complete();
  report.interrupted = report.interrupted || r.status == LockedJointStatus::interrupted;
  if (!is_size) return;
  report.size = r.size;
  report.ranges = r.ranges;
  report.sets = r.sets;
  for (const auto& per_joint : r.witnesses)
    for (const auto& w : per_joint) dexterity.consider(report, w);
  report.manifolds = r.seeds;
}

// Both measures consist of arcs certified by paths of configurations that reach x_d: the sweep's
// by continuation in the locked angle, eq. 7's by its null-space walks. Each misses what the
// other finds (a sweep cannot pass a fold of θ_i on the manifold, where a 1° change of θ_i
// takes a long walk; eq. 7 stops at local extremes), so r ≥ 2 reports their union
// (docs/theory.md §3.6); size_locked and size_eq7 keep the two figures.
template <int N>
void take_union(SizeResult& report, const LockedJointResult<N>& locked, const Eq7Result& eq7) {
  for (int i = 0; i < report.ranges.size(); ++i) {
    ArcSet both = locked.sets[i];
    both.merge(eq7.sets[i]);
    const double r = both.measure();
    report.ranges[i] = std::isfinite(r) ? r : 0.0;
    report.sets[i] = std::move(both);
  }
}

}  // namespace detail

/// Measures the location f(q) from the configuration q on one of its manifolds.
template <Task T, int N>
SizeResult measure_size(const Model<N>& model, const Eigen::Matrix<double, N, 1>& q,
                        const SizeOptions& options_in = {}) {
  SizeOptions options = options_in;
  options.manifolds.trace.limits = options.locked.limits = options.eq7.limits = options.limits;
  options.manifolds.trace.stop = options.locked.stop = options.eq7.stop = options.stop;
  options.locked.visits.cond_threshold = options.eq7.visits.cond_threshold =
      options.manifolds.trace.cond_threshold;
  options.locked.visits.record = options.eq7.visits.record = options.manifolds.trace.record_samples;
  constexpr int m = TaskTraits<T>::m;
  const int n = model.dof();
  SizeResult report;
  report.redundancy = n - m;
  report.optimal_size = JointLimits(model, options.limits).optimum(n);
  report.limits = options.limits;
  report.ranges = Eigen::VectorXd::Zero(n);
  report.sets.assign(n, ArcSet());
  Data<N> data(model);
  forward_kinematics(model, data, q);
  const Eigen::Isometry3d x_d = data.tool;
  detail::DexterityWatch<T, N> dexterity(model);
  if (report.redundancy <= 0) {
    dexterity.consider(report, q);
    report.manifolds = 1;
    report.local = local_fault_tolerance_at<T, N>(model, q);
    return report;
  }
  const bool traced = report.redundancy == 1 && options.method != SizeMethod::locked;
  if (traced) {
    report.traced = trace_manifolds<T, N>(model, x_d, q, options.manifolds);
    detail::take_traced(report);
  }
  const bool locked = options.method == SizeMethod::locked ||
                      (report.redundancy >= 2 && options.method == SizeMethod::standard) ||
                      (report.redundancy == 1 && options.verify_locked);
  LockedJointResult<N> locked_result;
  if (locked) {
    locked_result = locked_joint_measure<T, N>(model, x_d, {q}, options.locked);
    detail::take_locked(report, locked_result, !traced, dexterity);
    report.visited_locked = std::move(locked_result.visits);
  }
  const bool eq7 =
      report.redundancy >= 2 && (options.method == SizeMethod::eq7 ||
                                 (options.method == SizeMethod::standard && options.with_eq7));
  if (eq7) {
    Eq7Result e = eq7_estimate<T, N>(model, x_d, q, options.eq7);
    report.visited_eq7 = std::move(e.visits);
    report.size_eq7 = e.size;
    report.interrupted = report.interrupted || e.interrupted;
    report.complete = report.complete && !e.interrupted;
    report.ranges_eq7 = e.ranges;
    if (options.method == SizeMethod::eq7) {
      report.size = e.size;
      report.ranges = e.ranges;
      report.sets = e.sets;
      dexterity.consider(report, q);
      report.manifolds = 1;
    } else if (locked && !traced) {
      detail::take_union(report, locked_result, e);
    }
  }
  if (!std::isfinite(report.min_cond)) dexterity.consider(report, q);
  if (!traced) {
    Visits both;  // the counts of the measures that ran
    both.add_counts(report.visited_locked);
    both.add_counts(report.visited_eq7);
    report.frac_cond_below = both.fraction();
  }
  LocalBest best = traced ? report.traced.local : report.visited_locked.local;
  if (!traced) best.merge(report.visited_eq7.local);
  report.local = local_fault_tolerance_of<T, N>(model, best);
  // A range of rounding-error size is a single angle: report it as 0.
  for (int i = 0; i < n; ++i)
    if (report.ranges[i] < 1e-9) report.ranges[i] = 0;
  report.size = report.ranges.sum();
  return report;
}

/// The configurations a size measure from q visited, after q: the traced samples and the
/// locked-joint sweep's and eq. 7's solutions, when SizeOptions recorded them
/// (manifolds.trace.record_samples). They seed the two-failure measure (two_failures.hpp).
template <int N>
std::vector<Eigen::Matrix<double, N, 1>> visited_configurations(
    const Eigen::Matrix<double, N, 1>& q, const SizeResult& size) {
  std::vector<Eigen::Matrix<double, N, 1>> seeds{q};
  for (const TraceSample& t : size.traced.samples) seeds.emplace_back(t.theta);
  for (const Visit& v : size.visited_locked.samples) seeds.emplace_back(v.theta);
  for (const Visit& v : size.visited_eq7.samples) seeds.emplace_back(v.theta);
  return seeds;
}

}  // namespace ftk
