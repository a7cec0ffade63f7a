// The fixed-size bodies behind ftk/analyze.hpp, one instantiation per shape of FTK_SHAPES.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "ftk/analyze.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/two_failures.hpp"
#include "ftk/random.hpp"

namespace ftk::detail {

/// The largest manifold anywhere: drive seeded random configurations to singularities, measure
/// each location and return the best (docs/theory.md §4, 4-joint row). For redundancy ≥ 2 the
/// cheap eq. 7 estimate screens; the caller measures the winner in full. A stop (options.stop)
/// ends the search (a screen it cut short does not count); `interrupted` says so, and `screen`
/// keeps the winner's screening measure, which is then the row's (a final measure would be cut
/// at once).
template <Task T, int N>
Eigen::Matrix<double, N, 1> largest_singular_location(const Model<N>& model,
                                                      const Eigen::Matrix<double, N, 1>& q,
                                                      const AnalyzeOptions& options,
                                                      bool& interrupted,
                                                      std::optional<SizeResult>& screen) {
  const int n = model.dof();
  Random rng(Random::derive(options.seed, 0xF1));
  SizeOptions screening = options.size;
  screening.stop = options.stop;
  screening.manifolds.trace.record_samples = false;
  if (n - TaskTraits<T>::m >= 2) screening.method = SizeMethod::eq7;
  double best = -1;
  Eigen::Matrix<double, N, 1> best_q = q;
  Progress* const progress = options.progress;
  if (progress != nullptr) progress->total.store(options.find_max, std::memory_order_relaxed);
  const auto start_done = [progress] {
    if (progress != nullptr) progress->done.fetch_add(1, std::memory_order_relaxed);
  };
  for (int k = 0; k < options.find_max; ++k) {
    if ((interrupted = stop_requested(options.stop))) break;
    Eigen::Matrix<double, N, 1> start = rng.configuration<N>(n);
    if (!drive_to_singularity<T, N>(model, start, options.singular).converged()) {
      start_done();
      continue;
    }
    for (int i = 0; i < n; ++i) start[i] = wrap_angle(start[i]);
    SizeResult r = measure_size<T, N>(model, start, screening);
    if (r.interrupted) continue;  // the loop ends at its next check
    start_done();
    if (progress != nullptr) progress->offer_best(r.size);
    if (r.size > best) {
      best = r.size;
      best_q = start;
      screen = std::move(r);
    }
  }
  return best_q;
}

template <Task T, int N>
TwoFailureResult two_failures_shape(const DhTable& table, const Eigen::VectorXd& q_in,
                                    const AnalyzeOptions& options) {
  const Model<N> model(table);
  const Eigen::Matrix<double, N, 1> q = q_in;
  TwoFailureOptions pairs = options.pairs;
  pairs.stop = options.stop;
  pairs.limits = options.size.limits;
  return two_failure_measure<T, N>(model, q, pairs);
}

template <Task T, int N>
AnalyzeResult analyze_shape(const DhTable& table, const Eigen::VectorXd& q_in,
                            const AnalyzeOptions& options) {
  const Model<N> model(table);
  Data<N> data(model);
  Eigen::Matrix<double, N, 1> q = q_in;
  const int n = model.dof();
  AnalyzeResult result;
  result.task = T;
  result.dof = n;
  result.redundancy = n - TaskTraits<T>::m;
  std::optional<SizeResult> screen;
  if (options.measure && options.find_max > 0 && result.redundancy > 0)
    q = largest_singular_location<T, N>(model, q, options, result.interrupted, screen);
  compute_kinematics(model, data, q);
  JacobianSvd<T, N> svd(n);
  svd.compute(data);
  result.q = q;
  result.tool = data.tool;
  result.sigma = svd.sigma().head(svd.rank_capacity());
  if (!options.measure) return result;
  result.outside_limits = options.size.limits && !JointLimits(model, true).inside(q);
  if (result.interrupted && screen) {
    result.size = std::move(screen);
    return result;
  }
  SizeOptions size = options.size;
  size.stop = options.stop;
  if (options.failures >= 2) size.manifolds.trace.record_samples = true;  // the pairs' seeds
  result.size = measure_size<T, N>(model, q, size);
  result.interrupted = result.interrupted || result.size->interrupted;
  if (options.failures >= 2) {
    TwoFailureOptions pairs = options.pairs;
    pairs.stop = options.stop;
    pairs.limits = options.size.limits;
    result.two_failures = two_failure_measure<T, N>(
        model, data.tool, ftk::visited_configurations<N>(q, *result.size), pairs);
    result.interrupted =
        result.interrupted || result.two_failures->status == TwoFailureStatus::interrupted;
    if (!options.size.manifolds.trace.record_samples) {  // not asked for: drop them
      result.size->traced.samples.clear();
      result.size->visited_locked.samples.clear();
      result.size->visited_eq7.samples.clear();
    }
  }
  return result;
}

template <Task T, int N>
FindSingularityResult find_singularity_shape(const DhTable& table, const Eigen::VectorXd& q_in,
                                             const AnalyzeOptions& options) {
  const Model<N> model(table);
  Eigen::Matrix<double, N, 1> q = q_in;
  FindSingularityResult result;
  result.drive = drive_to_singularity<T, N>(model, q, options.singular);
  for (int i = 0; i < model.dof(); ++i) q[i] = wrap_angle(q[i]);
  result.q = q;
  return result;
}

}  // namespace ftk::detail

// The facade's bodies of one shape: EXTERN is `extern` for the declaration a program sees,
// empty for the definition ftk::precompiled compiles.
#define FTK_DETAIL_ANALYZE_INSTANCES(EXTERN, task, N)                                              \
  EXTERN template ftk::AnalyzeResult ftk::detail::analyze_shape<ftk::Task::task, N>(               \
      const ftk::DhTable&, const Eigen::VectorXd&, const ftk::AnalyzeOptions&);                    \
  EXTERN template ftk::TwoFailureResult ftk::detail::two_failures_shape<ftk::Task::task, N>(       \
      const ftk::DhTable&, const Eigen::VectorXd&, const ftk::AnalyzeOptions&);                    \
  EXTERN template ftk::FindSingularityResult                                                       \
  ftk::detail::find_singularity_shape<ftk::Task::task, N>(                                         \
      const ftk::DhTable&, const Eigen::VectorXd&, const ftk::AnalyzeOptions&);                    \
  EXTERN template Eigen::Matrix<double, N, 1>                                                      \
  ftk::detail::largest_singular_location<ftk::Task::task, N>(                                      \
      const ftk::Model<N>&, const Eigen::Matrix<double, N, 1>&, const ftk::AnalyzeOptions&, bool&, \
      std::optional<ftk::SizeResult>&);

#ifdef FTK_PRECOMPILED
#define FTK_DETAIL_EXTERN_ANALYZE(task, N) FTK_DETAIL_ANALYZE_INSTANCES(extern, task, N)
FTK_SHAPES(FTK_DETAIL_EXTERN_ANALYZE)
#undef FTK_DETAIL_EXTERN_ANALYZE
#endif
