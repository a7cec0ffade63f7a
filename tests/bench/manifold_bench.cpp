// One full size evaluation of each baseline location, as the designer calls it: the tracer
// with branches over every manifold multi-start IK finds (redundancy 1), and the singularity
// drive that precedes every evaluation.
#include <benchmark/benchmark.h>

#include "ftk/detail/shapes.hpp"  // the precompiled shapes (FTK_PRECOMPILED)
#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/measure/size.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

template <ftk::Task T, int N>
void size_evaluation(benchmark::State& state, const char* file, int ik_starts) {
  const ftk::DhTable table = baseline(file);
  const ftk::Model<N> model(table);
  const Eigen::Matrix<double, N, 1> q = table.configuration();
  ftk::SizeOptions options;
  options.manifolds.ik_starts = ik_starts;
  double size = 0;
  for (auto _ : state) {
    const ftk::SizeResult r = ftk::measure_size<T, N>(model, q, options);
    size = r.size;
    const double observed = size;  // DoNotOptimize on a non-const double misbehaves in 1.7.1
    benchmark::DoNotOptimize(observed);
  }
  state.counters["size"] = size;
}

void BM_Size_4dof_TableManifold(benchmark::State& s) {
  size_evaluation<ftk::Task::position, 4>(s, "4dof.csv", 0);
}
void BM_Size_4dof_AllManifolds(benchmark::State& s) {
  size_evaluation<ftk::Task::position, 4>(s, "4dof.csv", 32);
}
void BM_Size_Pa10_TableManifold(benchmark::State& s) {
  size_evaluation<ftk::Task::pose, 7>(s, "pa10.csv", 0);
}
void BM_Size_Pa10_AllManifolds(benchmark::State& s) {
  size_evaluation<ftk::Task::pose, 7>(s, "pa10.csv", 32);
}
// The same evaluations through the Eigen::Dynamic path, which the tools use for every arm that
// has no fixed-size instantiation: the ratio is what a fixed size buys.
void BM_Size_4dof_AllManifolds_Dynamic(benchmark::State& s) {
  size_evaluation<ftk::Task::position, Eigen::Dynamic>(s, "4dof.csv", 32);
}
void BM_Size_Pa10_AllManifolds_Dynamic(benchmark::State& s) {
  size_evaluation<ftk::Task::pose, Eigen::Dynamic>(s, "pa10.csv", 32);
}
BENCHMARK(BM_Size_4dof_TableManifold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size_4dof_AllManifolds_Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size_Pa10_AllManifolds_Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size_4dof_AllManifolds)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size_Pa10_TableManifold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Size_Pa10_AllManifolds)->Unit(benchmark::kMillisecond);

void BM_DriveToSingularity_Pa10(benchmark::State& state) {
  const ftk::Model<7> model(baseline("pa10.csv"));
  ftk::SingularityFinder<ftk::Task::pose, 7> finder(model);
  ftk::Random rng(5);
  for (auto _ : state) {
    Eigen::Matrix<double, 7, 1> q = rng.configuration<7>(7);
    const int iterations = finder.drive(q).iterations;
    benchmark::DoNotOptimize(iterations);
  }
}
BENCHMARK(BM_DriveToSingularity_Pa10)->Unit(benchmark::kMicrosecond);

}  // namespace ftk_test
