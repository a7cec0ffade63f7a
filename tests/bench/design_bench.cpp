// The designer from each baseline (issue 4): wall time to an optimal design (fraction ≥ 0.999,
// confirmed by the locked-joint measure) and evaluations per second, for the coordinate ascent
// and -- when this benchmark is built with ftk::nlopt and FTK_BENCH_WITH_NLOPT -- the NLopt
// backend. Each repetition is one run with its own seed (1, 2, ...); report the median:
//   design_bench --benchmark_filter=4dof
// Counters: optimal (1 when the run reached n·2π and was confirmed), evals (objective
// evaluations), evals_per_s, fraction (best size / n·2π). The 8-joint arm uses the eq. 7
// objective (what ftk_design uses for redundancy ≥ 2).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "ftk/design/coordinate_ascent.hpp"
#include "ftk/design/run.hpp"  // coordinate_ascent_shape, precompiled (FTK_PRECOMPILED)
#include "ftk/io/dh_csv.hpp"
#include "support/baselines.hpp"

#if defined(FTK_BENCH_WITH_NLOPT)
#include "ftk/design/nlopt/nlopt_designer.hpp"
#include "ftk/design/nlopt/run.hpp"  // nlopt_shape, in ftk_design's objects (FTK_PRECOMPILED_NLOPT)
#endif

namespace ftk_test {

using ftk::Task;
using ftk::design::DesignOptions;
using ftk::design::DesignResult;
using ftk::design::DesignSpace;

constexpr double kTimeLimit = 300;  // seconds per run: the floor for pa10 and 8dof

DesignOptions options_for(const ftk::DhTable& t, std::uint64_t seed) {
  DesignOptions o;
  o.seed = seed;
  o.time_limit = kTimeLimit;
  o.max_evaluations = 1000000;  // the time limit ends a run that does not reach the optimum
  if (t.dof() - ftk::task_dim(t.task.value_or(Task::pose)) >= 2)
    o.measure.method = ftk::SizeMethod::eq7;
  return o;
}

/// A different seed for every run of one benchmark, in the order they run.
std::uint64_t next_seed(const std::string& name) {
  static std::map<std::string, std::uint64_t> seeds;
  return ++seeds[name];
}

/// One design run per iteration; `key` names the benchmark (its own sequence of seeds).
template <typename Run>
void design(benchmark::State& state, const std::string& key, const char* file, Run run) {
  const ftk::DhTable t = baseline(file);
  DesignResult r;
  for (auto _ : state) {
    r = run(t, options_for(t, next_seed(key)));
    const double observed = r.size;      // the const overload: benchmark 1.7.1's non-const one
    benchmark::DoNotOptimize(observed);  // ("+m,r") let GCC clobber r.size (fraction read 1e-311)
  }
  state.counters["optimal"] = r.status == ftk::design::DesignStatus::optimal && r.confirmed ? 1 : 0;
  state.counters["evals"] = static_cast<double>(r.evaluations);
  state.counters["evals_per_s"] = r.seconds > 0 ? r.evaluations / r.seconds : 0;
  state.counters["fraction"] = r.fraction();
}

/// CoordinateAscent<T, N>(t, space, o).run(), through the function ftk::precompiled compiles.
template <Task T, int N>
DesignResult coordinate(const ftk::DhTable& t, const DesignOptions& o) {
  return ftk::design::detail::coordinate_ascent_shape<T, N>(t, DesignSpace(t.dof()), o);
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kSecond)
      ->Iterations(1)
      ->Repetitions(5)
      ->UseRealTime()
      ->ReportAggregatesOnly(true);
}

void BM_Design_4dof_Coordinate(benchmark::State& s) {
  design(s, "4dof coordinate", "4dof.csv", coordinate<Task::position, 4>);
}
void BM_Design_Pa10_Coordinate(benchmark::State& s) {
  design(s, "pa10 coordinate", "pa10.csv", coordinate<Task::pose, 7>);
}
void BM_Design_8dof_Coordinate(benchmark::State& s) {
  design(s, "8dof coordinate", "8dof.csv", coordinate<Task::pose, 8>);
}

BENCHMARK(BM_Design_4dof_Coordinate)->Apply(configure);
BENCHMARK(BM_Design_Pa10_Coordinate)->Apply(configure);
BENCHMARK(BM_Design_8dof_Coordinate)->Apply(configure);

}  // namespace ftk_test

#if defined(FTK_BENCH_WITH_NLOPT)
namespace ftk_test {

/// NloptDesigner<T, N>(t, space, o, a).run(), through the function ftk_design's objects compile.
template <Task T, int N>
auto nlopt_backend(ftk::design::NloptAlgorithm a) {
  return [a](const ftk::DhTable& t, const DesignOptions& o) {
    return ftk::design::detail::nlopt_shape<T, N>(t, DesignSpace(t.dof()), o, a);
  };
}

void register_nlopt() {
  for (ftk::design::NloptAlgorithm a : ftk::design::kAllNloptAlgorithms) {
    const std::string name = ftk::design::to_string(a);
    benchmark::RegisterBenchmark(("BM_Design_4dof_Nlopt_" + name).c_str(),
                                 [a, name](benchmark::State& s) {
                                   design(s, "4dof " + name, "4dof.csv",
                                          nlopt_backend<Task::position, 4>(a));
                                 })
        ->Apply(configure);
    benchmark::RegisterBenchmark(("BM_Design_Pa10_Nlopt_" + name).c_str(),
                                 [a, name](benchmark::State& s) {
                                   design(s, "pa10 " + name, "pa10.csv",
                                          nlopt_backend<Task::pose, 7>(a));
                                 })
        ->Apply(configure);
    benchmark::RegisterBenchmark(("BM_Design_8dof_Nlopt_" + name).c_str(),
                                 [a, name](benchmark::State& s) {
                                   design(s, "8dof " + name, "8dof.csv",
                                          nlopt_backend<Task::pose, 8>(a));
                                 })
        ->Apply(configure);
  }
}

[[maybe_unused]] const bool registered = (register_nlopt(), true);

}  // namespace ftk_test
#endif
