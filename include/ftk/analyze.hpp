// The run-time facade of the measure: a DH table read at run time and a configuration in, the
// tool pose, the singular values of the task Jacobian and the size of the self-motion manifolds
// of that location (docs/theory.md §2, §5) out, with no template argument in user code:
//   const ftk::AnalyzeResult r = ftk::analyze(table, q);
// The task comes from the options, else the table's '# task:' line, else pose; the joint count
// picks a fixed-size instantiation for the reference shapes (ftk/detail/shapes.hpp) and
// Eigen::Dynamic otherwise. The templated API (measure_size<T, N> and friends) stays for code
// that wants other fixed sizes. Linking ftk::precompiled (FTK_PRECOMPILED) takes the shapes'
// compile time out of the program's own translation units.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "ftk/detail/shapes.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/measure/two_failures.hpp"
#include "ftk/progress.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct AnalyzeOptions {
  std::optional<Task> task;  ///< default: the table's '# task:' line, else pose
  bool measure = true;       ///< false: the kinematics only (tool pose and σ)
  /// The measure (tracer, locked-joint sweep, eq. 7, limits); set
  /// size.manifolds.trace.record_samples to keep the traced samples in size->traced and the
  /// sweep's and eq. 7's configurations in size->visited_locked and size->visited_eq7.
  SizeOptions size;
  SingularityOptions singular;  ///< driving to a singularity (find_singularity, find_max)
  /// > 0: instead of q, measure the largest of the locations reached by driving this many
  /// seeded random configurations to a singularity (redundant tasks only).
  int find_max = 0;
  std::uint64_t seed = 1;  ///< of find_max's random configurations
  /// Set (e.g. from SIGINT) to end the work early: find_max's search stops and the best
  /// location so far is measured, and a measure under way stops (size->interrupted).
  StopFlag stop = nullptr;
  /// Counters for a watcher (ftk/progress.hpp): find_max's starts done of total and the
  /// largest screened size so far.
  Progress* progress = nullptr;
  /// 2: also the two-failure measure (ftk/measure/two_failures.hpp) at the location measured,
  /// seeded by the configurations the size measure visited; 1: the size measure only.
  int failures = 1;
  TwoFailureOptions pairs;  ///< the two-failure measure's options (its stop is options.stop)
};

struct AnalyzeResult {
  Task task = Task::pose;
  int dof = 0;
  int redundancy = 0;  ///< n − m; at most 0, the manifolds are isolated points
  Eigen::VectorXd q;   ///< the configuration measured [rad]
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  Eigen::VectorXd sigma;           ///< σ_1 ≥ … ≥ σ_k of the task Jacobian, k = min(m, n)
  std::optional<SizeResult> size;  ///< when options.measure
  bool outside_limits = false;     ///< the limits apply and q lies outside them
  bool interrupted = false;        ///< options.stop ended find_max's search or the measure early
  std::optional<TwoFailureResult> two_failures;  ///< when options.measure and failures == 2
};

struct FindSingularityResult {
  SingularityResult drive;
  Eigen::VectorXd q;  ///< the configuration reached, each angle wrapped to (−π, π]
  bool converged() const { return drive.converged(); }
};

namespace detail {
template <Task T, int N>
AnalyzeResult analyze_shape(const DhTable& table, const Eigen::VectorXd& q,
                            const AnalyzeOptions& options);
template <Task T, int N>
TwoFailureResult two_failures_shape(const DhTable& table, const Eigen::VectorXd& q,
                                    const AnalyzeOptions& options);
template <Task T, int N>
FindSingularityResult find_singularity_shape(const DhTable& table, const Eigen::VectorXd& q,
                                             const AnalyzeOptions& options);
}  // namespace detail

/// Measures the table at the configuration q [rad] (one angle per joint).
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
AnalyzeResult analyze(const DhTable& table, const Eigen::VectorXd& q,
                      const AnalyzeOptions& options = {}) {
  detail::check_configuration("analyze", table, q);
  return detail::dispatch_shape(table, options.task, [&](auto t, auto n) {
    return detail::analyze_shape<decltype(t)::value, decltype(n)::value>(table, q, options);
  });
}

/// Measures the table at its own configuration (the theta column).
template <int Defer = 0>
AnalyzeResult analyze(const DhTable& table, const AnalyzeOptions& options = {}) {
  return analyze<Defer>(table, table.configuration(), options);
}

/// The two-failure measure alone (docs/theory.md §6.3) of the location f(q), from q and
/// options.pairs (the size measure does not run; options.stop applies).
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
TwoFailureResult two_failures(const DhTable& table, const Eigen::VectorXd& q,
                              const AnalyzeOptions& options = {}) {
  detail::check_configuration("two_failures", table, q);
  return detail::dispatch_shape(table, options.task, [&](auto t, auto n) {
    return detail::two_failures_shape<decltype(t)::value, decltype(n)::value>(table, q, options);
  });
}

/// Drives the arm from q to a singular configuration of its task Jacobian (docs/theory.md §3),
/// where the designer and the paper's figures measure.
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
FindSingularityResult find_singularity(const DhTable& table, const Eigen::VectorXd& q,
                                       const AnalyzeOptions& options = {}) {
  detail::check_configuration("find_singularity", table, q);
  const auto drive = [&](auto t, auto n) {
    return detail::find_singularity_shape<decltype(t)::value, decltype(n)::value>(table, q,
                                                                                  options);
  };
  return detail::dispatch_shape(table, options.task, drive);
}

}  // namespace ftk

#include "ftk/detail/analyze_shape.hpp"
