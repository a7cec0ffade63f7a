// The shapes (task, joint count) the facades (ftk/analyze.hpp, ftk/design/run.hpp) compile at a
// fixed size: the reference arms of docs/theory.md §4 — the position task with 4 joints, the
// pose task with 7 and 8. Every other count, and the orientation and planar tasks, run the
// Eigen::Dynamic instantiation. Each shape instantiates the tracer, the locked-joint sweep,
// eq. 7, the singularity drive and the designer: tens of CPU-seconds of compile time apiece,
// which is why the list is short and why ftk::precompiled (FTK_PRECOMPILED) compiles each
// shape once, in a translation unit of its own, for every program that links it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ftk/dispatch.hpp"
#include "ftk/error.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/measure/two_failures.hpp"

// X(task, N) for every shape dispatch_shape selects.
#define FTK_SHAPES(X)            \
  X(position, 4)                 \
  X(position, Eigen::Dynamic)    \
  X(pose, 7)                     \
  X(pose, 8)                     \
  X(pose, Eigen::Dynamic)        \
  X(orientation, Eigen::Dynamic) \
  X(planar, Eigen::Dynamic)

// The measure, its two methods (the locked-joint measure from seeds, eq. 7), the two-failure
// measure and the drive of one shape: EXTERN is `extern` for the declaration a program sees,
// empty for the definition ftk::precompiled compiles. The facades instantiate all of them
// anyway; declaring them lets a program that calls them directly (the benchmarks) use those
// instances too.
#define FTK_DETAIL_MEASURE_INSTANCES(EXTERN, task, N)                                      \
  EXTERN template ftk::SizeResult ftk::measure_size<ftk::Task::task, N>(                   \
      const ftk::Model<N>&, const Eigen::Matrix<double, N, 1>&, const ftk::SizeOptions&);  \
  EXTERN template ftk::LockedJointResult<N> ftk::locked_joint_measure<ftk::Task::task, N>( \
      const ftk::Model<N>&, const Eigen::Isometry3d&,                                      \
      const std::vector<Eigen::Matrix<double, N, 1>>&, const ftk::LockedJointOptions&);    \
  EXTERN template ftk::Eq7Result ftk::eq7_estimate<ftk::Task::task, N>(                    \
      const ftk::Model<N>&, const Eigen::Isometry3d&, const Eigen::Matrix<double, N, 1>&,  \
      const ftk::Eq7Options&);                                                             \
  EXTERN template ftk::TwoFailureResult ftk::two_failure_measure<ftk::Task::task, N>(      \
      const ftk::Model<N>&, const Eigen::Isometry3d&,                                      \
      const std::vector<Eigen::Matrix<double, N, 1>>&, const ftk::TwoFailureOptions&);     \
  EXTERN template ftk::SingularityResult ftk::drive_to_singularity<ftk::Task::task, N>(    \
      const ftk::Model<N>&, Eigen::Matrix<double, N, 1>&, const ftk::SingularityOptions&);

namespace ftk::detail {

/// f(DofTag<N>{}) for the shape of (T, n): a fixed N for the shapes of FTK_SHAPES, else
/// Eigen::Dynamic.
template <Task T, typename F>
decltype(auto) dispatch_shape(int n, F&& f) {
  if constexpr (T == Task::position) {
    if (n == 4) return f(DofTag<4>{});
  } else if constexpr (T == Task::pose) {
    if (n == 7) return f(DofTag<7>{});
    if (n == 8) return f(DofTag<8>{});
  }
  return f(DofTag<Eigen::Dynamic>{});
}

/// Throws InvalidArgument unless q has one angle per joint of the table.
inline void check_configuration(const char* what, const DhTable& table, const Eigen::VectorXd& q) {
  if (q.size() != table.dof())
    throw InvalidArgument(std::string(what) + ": q has " + std::to_string(q.size()) +
                          " angles for " + std::to_string(table.dof()) + " joints");
}

/// The task a facade runs: the one asked for, else the table's '# task:' line, else pose.
inline Task resolve_task(const DhTable& table, const std::optional<Task>& task) {
  return task ? *task : table.task.value_or(Task::pose);
}

/// f(TaskTag<T>{}, DofTag<N>{}) for the shape of the table in task space `task` (resolve_task).
template <typename F>
decltype(auto) dispatch_shape(const DhTable& table, const std::optional<Task>& task, F&& f) {
  return dispatch_task(resolve_task(table, task), [&](auto task_tag) {
    constexpr Task T = decltype(task_tag)::value;
    return dispatch_shape<T>(table.dof(), [&](auto dof) { return f(task_tag, dof); });
  });
}

}  // namespace ftk::detail

#ifdef FTK_PRECOMPILED
#define FTK_DETAIL_EXTERN_MEASURE(task, N) FTK_DETAIL_MEASURE_INSTANCES(extern, task, N)
FTK_SHAPES(FTK_DETAIL_EXTERN_MEASURE)
#undef FTK_DETAIL_EXTERN_MEASURE
#endif
