// The two-failure measure (docs/theory.md §6.2) of the 8-joint baseline (data/baselines/8dof.csv,
// task pose, r = 2: 28 pairs) at its table configuration, on grids of 5° (72 × 72 cells a pair)
// and 2° (180 × 180), one thread, default options otherwise. It runs through the run-time facade
// ftk::two_failures, which ftk::precompiled compiles once, so this file instantiates no measure.
// Counters: mean and worst pair fraction, IK solves, seeds.
#include <benchmark/benchmark.h>

#include <string>

#include "ftk/analyze.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/math.hpp"

namespace ftk_test {

void two_failures_8dof(benchmark::State& state) {
  const ftk::DhTable table =
      ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/8dof.csv");
  ftk::AnalyzeOptions options;
  options.pairs.step = ftk::deg_to_rad(static_cast<double>(state.range(0)));
  ftk::TwoFailureResult r;
  for (auto _ : state) {
    r = ftk::two_failures(table, table.configuration(), options);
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
