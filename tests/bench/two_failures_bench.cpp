// The two-failure measure (docs/theory.md §6.3) of the 8-joint baseline (data/baselines/8dof.csv,
// task pose, r = 2: 28 pairs) at its table configuration, on grids of 5° (72 × 72 cells a pair)
// and 2° (180 × 180), one thread, default options otherwise. Only the pair measure of the one
// shape (pose, 8) is called here, not the size measure; with ftk::precompiled (FTK_PRECOMPILED)
// it is the library's instance, compiled once. Counters: mean and worst pair fraction, IK
// solves, seeds, complete (1: no budget was hit).
#include <benchmark/benchmark.h>

#include <string>

#include "ftk/detail/shapes.hpp"  // the precompiled shapes (FTK_PRECOMPILED)
#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/two_failures.hpp"

namespace ftk_test {

void two_failures_8dof(benchmark::State& state) {
  const ftk::DhTable table =
      ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/8dof.csv");
  const ftk::Model<8> model(table);
  const Eigen::Matrix<double, 8, 1> q0 = table.configuration();
  ftk::TwoFailureOptions options;
  options.step = ftk::deg_to_rad(static_cast<double>(state.range(0)));
  ftk::TwoFailureResult r;
  for (auto _ : state) {
    r = ftk::two_failure_measure<ftk::Task::pose, 8>(model, q0, options);
    benchmark::DoNotOptimize(r.mean);
  }
  state.counters["pair_mean"] = r.mean;
  state.counters["pair_worst"] = r.worst_fraction();
  state.counters["solves"] = static_cast<double>(r.solves);
  state.counters["seeds"] = r.seeds;
  state.counters["complete"] = r.complete() ? 1 : 0;
}
BENCHMARK(two_failures_8dof)->Arg(5)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace ftk_test
