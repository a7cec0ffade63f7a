// The tracing loop allocates nothing after warm-up: once a tracer has traced a location, tracing
// it again allocates the same small number of times whatever the number of steps — what
// allocates is per manifold, branch or singular point (the queue, the arc sets, the probes),
// never per step. Counted with support/count_allocations.hpp (global operator new and Eigen's
// own hook), for fixed sizes; it must come first.
// clang-format off
#include "support/count_allocations.hpp"
// clang-format on

#include <gtest/gtest.h>

#include <cmath>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/measure/manifold_tracer.hpp"
#include "support/baselines.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::Task;

struct Counted {
  long allocations = 0;
  long steps = 0;
  double size = 0;
};

/// Traces q's manifold twice with one tracer (the first is the warm-up) and counts the second.
template <Task T, int N>
Counted trace_twice(const ftk::Model<N>& model, const Eigen::Matrix<double, N, 1>& q,
                    double step_max) {
  ftk::Data<N> data(model);
  ftk::compute_kinematics(model, data, q);
  ftk::TraceOptions options;
  options.step_max = step_max;
  options.step_initial = std::min(options.step_initial, step_max);
  ftk::ManifoldTracer<T, N> tracer(model, options);
  tracer.reset(data.tool);
  tracer.trace_manifold(q);
  tracer.reset(data.tool);
  AllocationWatch watch;
  const bool traced = tracer.trace_manifold(q);
  watch.stop();
  Counted c;
  c.allocations = watch.new_calls() + watch.eigen_allocations();
  c.steps = traced ? tracer.result().steps : -1;
  for (const ftk::ArcSet& s : tracer.result().sets) c.size += s.measure();
  return c;
}

template <Task T, int N>
void expect_no_allocation_per_step(const ftk::DhTable& table,
                                   const Eigen::Matrix<double, N, 1>& q) {
  const ftk::Model<N> model(table);
  const Counted coarse = trace_twice<T, N>(model, q, 0.06);
  const Counted fine = trace_twice<T, N>(model, q, 0.015);
  ASSERT_GT(coarse.steps, 20);
  ASSERT_GT(fine.steps, 3 * coarse.steps) << "the finer trace must take many more steps";
  EXPECT_NEAR(fine.size, coarse.size, 1e-4) << "the same manifold, traced twice";
  EXPECT_EQ(fine.allocations, coarse.allocations)
      << coarse.steps << " and " << fine.steps << " steps";
  EXPECT_LT(coarse.allocations, 200);
}

// A regular closed curve: the planar 3-link arm reaching a point well inside its workspace.
TEST(TracingAllocations, NonePerStepOnARegularLoop) {
  expect_no_allocation_per_step<Task::planar, 3>(planar_three_link(1, 0.8, 0.6),
                                                 Eigen::Vector3d(0.4, -1.1, 1.3));
}

// The 4-joint baseline at its table configuration: two curves crossing at singular points, with
// branches, probes and the exact circles of its axes.
TEST(TracingAllocations, NonePerStepThroughSingularPoints) {
  const ftk::DhTable table = baseline("4dof.csv");
  expect_no_allocation_per_step<Task::position, 4>(table, table.configuration());
}

}  // namespace ftk_test
