// The run-time facade of the designer (docs/theory.md §3): a baseline read at run time in, the
// designs of `restarts` seeded runs out, with no template argument in user code:
//   const std::vector<ftk::design::BatchDesign> designs = ftk::design::run(baseline);
// Each restart runs a backend: the coordinate ascent (Algorithm 1) by default, or any
// DesignBackend, e.g. ftk/design/nlopt/run.hpp's nlopt_backend(). The task and the joint count
// are dispatched as in ftk/analyze.hpp (ftk/detail/shapes.hpp); the templated designers
// (CoordinateAscent<T, N>, run_batch) stay for code that wants other fixed sizes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ftk/design/batch.hpp"
#include "ftk/design/best_design.hpp"
#include "ftk/design/coordinate_ascent.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/detail/shapes.hpp"
#include "ftk/error.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/joint_limits.hpp"

namespace ftk::design {

/// One restart of a designer: from `start` (its theta column is the start configuration, its
/// task line the task space) over `space`, with `options` (the restart's seed in options.seed).
/// Called from run_batch's worker threads, so it must not share mutable state across calls.
using DesignBackend = std::function<DesignResult(const DhTable& start, const DesignSpace& space,
                                                 const DesignOptions& options)>;

struct RunOptions {
  std::optional<Task> task;  ///< default: the table's '# task:' line, else pose
  DesignOptions design;
  BatchOptions batch;
  /// Which of a, d, α may change and their bounds; default: every entry free, |a|, |d| ≤ 2 m.
  std::optional<DesignSpace> space;
  DesignBackend backend;  ///< default: coordinate_backend()
};

namespace detail {
template <Task T, int N>
DesignResult coordinate_ascent_shape(const DhTable& start, const DesignSpace& space,
                                     const DesignOptions& options) {
  return CoordinateAscent<T, N>(start, space, options).run();
}

/// shape.run<T, N>(start, space, options) for the shape of start's task and joint count.
template <typename Shape>
DesignResult dispatch_backend(const DhTable& start, const DesignSpace& space,
                              const DesignOptions& options, const Shape& shape) {
  return ftk::detail::dispatch_shape(start, std::nullopt, [&](auto task_tag, auto dof) {
    return shape.template run<decltype(task_tag)::value, decltype(dof)::value>(start, space,
                                                                               options);
  });
}

struct CoordinateShape {
  template <Task T, int N>
  DesignResult run(const DhTable& start, const DesignSpace& space,
                   const DesignOptions& options) const {
    return coordinate_ascent_shape<T, N>(start, space, options);
  }
};
}  // namespace detail

/// The coordinate ascent of Algorithm 1 (CoordinateAscent<T, N>) as a DesignBackend.
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
DesignBackend coordinate_backend() {
  return [](const DhTable& start, const DesignSpace& space, const DesignOptions& options) {
    return detail::dispatch_backend(start, space, options, detail::CoordinateShape{});
  };
}

/// Runs options.batch.restarts designs of the baseline (run_batch): restart 0 from the table's
/// configuration, the others from seeded random ones; results ordered by restart,
/// near-duplicates once. A task the arm is not redundant for (n ≤ m) has no self-motion to
/// design: one result, status not_redundant, no table and no figures; so has a two-failure
/// objective (DesignOptions::two_failures) for redundancy 1, where every design scores 0. Throws
/// InvalidArgument for a table the designer cannot change (a prismatic joint) or a space of another
/// joint count.
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
std::vector<BatchDesign> run(const DhTable& baseline, const RunOptions& options = {}) {
  DhTable table = baseline;
  table.task = ftk::detail::resolve_task(baseline, options.task);
  if (!Model<>(table).all_revolute())
    throw InvalidArgument("design::run: the designer needs revolute joints only");
  const DesignSpace space = options.space.value_or(DesignSpace(table.dof()));
  if (space.dof() != table.dof())
    throw InvalidArgument("design::run: the design space has " + std::to_string(space.dof()) +
                          " joints, the baseline " + std::to_string(table.dof()));
  const TwoFailureObjective& pairs = options.design.two_failures;
  if (pairs.on && options.design.region.kind != Objective::point)
    throw InvalidArgument(
        "design::run: the two-failure objective is not combined with a region objective");
  // Two failures need redundancy 2: with r < 2 every design's two-failure size is 0.
  if (table.dof() - task_dim(*table.task) < (pairs.on ? 2 : 1)) {
    BatchDesign none;
    none.seed = options.design.seed;
    none.result.status = DesignStatus::not_redundant;
    none.result.kind = pairs.on ? Objective::two_failures : options.design.region.kind;
    none.result.optimal_size =
        JointLimits(Model<>(table), options.design.measure.limits).optimum(table.dof());
    return {none};
  }
  const DesignBackend backend = options.backend ? options.backend : coordinate_backend<Defer>();
  struct Restart {
    const DesignBackend* backend;
    const DesignSpace* space;
    DhTable start;
    DesignOptions options;
    DesignResult run() const { return (*backend)(start, *space, options); }
  };
  return run_batch(table, options.design, options.batch,
                   [&](const DhTable& start, const DesignOptions& o) {
                     return Restart{&backend, &space, start, o};
                   });
}

}  // namespace ftk::design

// The coordinate ascent of one shape: EXTERN is `extern` for the declaration a program sees,
// empty for the definition ftk::precompiled compiles.
#define FTK_DETAIL_DESIGN_INSTANCES(EXTERN, task, N)                \
  EXTERN template ftk::design::DesignResult                         \
  ftk::design::detail::coordinate_ascent_shape<ftk::Task::task, N>( \
      const ftk::DhTable&, const ftk::design::DesignSpace&, const ftk::design::DesignOptions&);

#ifdef FTK_PRECOMPILED
#define FTK_DETAIL_EXTERN_DESIGN(task, N) FTK_DETAIL_DESIGN_INSTANCES(extern, task, N)
FTK_SHAPES(FTK_DETAIL_EXTERN_DESIGN)
#undef FTK_DETAIL_EXTERN_DESIGN
#endif
