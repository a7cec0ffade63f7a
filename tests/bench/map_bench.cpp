// Locations per second of a region map (ftk/region/map.hpp), with and without the neighbour
// warm start, on one and two threads: a grid of 10 × 10 × 10 positions around the table
// location of the 4-joint baseline (±0.2 m) and of the PA-10 (±0.1 m, the table orientation).
// Counters: locations/s (wall time), and the map's figures, which say what the warm start
// changes in the answer (mean fraction, fault-tolerant fraction, reachability).
//   map_bench --benchmark_filter=Pa10
#include <benchmark/benchmark.h>

#include <string>

#include "ftk/io/dh_csv.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"

namespace ftk_test {

template <ftk::Task T, int N>
void map(benchmark::State& state, const char* file, double half_width, bool warm) {
  const ftk::DhTable table = ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/" + file);
  const ftk::Model<N> model(table);
  const Eigen::VectorXd q0 = table.configuration();
  const Eigen::Isometry3d centre = ftk::tool_location(table, q0);
  ftk::Grid grid;
  for (int k = 0; k < 3; ++k)
    grid.axes.push_back(
        {centre.translation()[k] - half_width, centre.translation()[k] + half_width, 10});
  const ftk::Region region = ftk::grid_locations(grid, T, centre.linear());
  ftk::MapOptions options;
  options.warm_start = warm;
  options.threads = static_cast<int>(state.range(0));
  ftk::MapResult r;
  for (auto _ : state) {
    r = ftk::map_locations<T, N>(model, q0, region, options);
    const double observed = r.summary.mean_fraction.value_or(-1);
    benchmark::DoNotOptimize(observed);
  }
  state.counters["locations/s"] = benchmark::Counter(static_cast<double>(region.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  state.counters["mean_fraction"] = r.summary.mean_fraction.value_or(-1);
  state.counters["ft_fraction"] = r.summary.fault_tolerant_fraction.value_or(-1);
  state.counters["reachability"] = r.summary.reachability.value_or(-1);
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Arg(1)->Arg(2);
}

void BM_Map_4dof_Cold(benchmark::State& s) {
  map<ftk::Task::position, 4>(s, "4dof.csv", 0.2, false);
}
void BM_Map_4dof_Warm(benchmark::State& s) {
  map<ftk::Task::position, 4>(s, "4dof.csv", 0.2, true);
}
void BM_Map_Pa10_Cold(benchmark::State& s) { map<ftk::Task::pose, 7>(s, "pa10.csv", 0.1, false); }
void BM_Map_Pa10_Warm(benchmark::State& s) { map<ftk::Task::pose, 7>(s, "pa10.csv", 0.1, true); }

BENCHMARK(BM_Map_4dof_Cold)->Apply(configure);
BENCHMARK(BM_Map_4dof_Warm)->Apply(configure);
BENCHMARK(BM_Map_Pa10_Cold)->Apply(configure);
BENCHMARK(BM_Map_Pa10_Warm)->Apply(configure);

}  // namespace ftk_test
