// One full locked-joint measure of each baseline location (default options: 1° grid, seed
// search for the other manifolds, boundaries bisected to 1e-4 rad), the eq. 7 estimate of the
// 8-joint arm, and what `ftk_analyze --dh data/baselines/X.csv` computes (ftk::analyze with its
// default options: at redundancy ≥ 2 the union of the locked-joint and eq. 7 measures). Each runs
// 5 repetitions and reports mean and median.
// DoNotOptimize takes the const result: benchmark 1.7.1's non-const overload ("+m,r") lets GCC
// hand a double through a general register and corrupts it.
#include <benchmark/benchmark.h>

#include <string>

#include "ftk/analyze.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/measure/eq7.hpp"
#include "ftk/measure/locked_joint.hpp"

namespace ftk_test {

template <int N>
struct Location {
  explicit Location(const char* file)
      : table(ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/" + file)),
        model(table),
        q0(table.configuration()) {
    ftk::Data<N> data(model);
    ftk::forward_kinematics(model, data, q0);
    x_d = data.tool;
  }
  ftk::DhTable table;
  ftk::Model<N> model;
  Eigen::Matrix<double, N, 1> q0;
  Eigen::Isometry3d x_d;
};

template <ftk::Task T, int N>
void locked_joint(benchmark::State& state, const char* file) {
  const Location<N> loc(file);
  double size = 0;
  long solves = 0;
  for (auto _ : state) {
    const auto r = ftk::locked_joint_measure<T, N>(loc.model, loc.x_d, {loc.q0});
    benchmark::DoNotOptimize(r);
    size = r.size;
    solves = r.solves;
  }
  state.counters["size"] = size;
  state.counters["solves"] = static_cast<double>(solves);
}

template <ftk::Task T, int N>
void eq7(benchmark::State& state, const char* file) {
  const Location<N> loc(file);
  double size = 0;
  for (auto _ : state) {
    const auto r = ftk::eq7_estimate<T, N>(loc.model, loc.x_d, loc.q0);
    benchmark::DoNotOptimize(r);
    size = r.size;
  }
  state.counters["size"] = size;
}

void analyze(benchmark::State& state, const char* file) {
  const ftk::DhTable table = ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/" + file);
  double size = 0;
  for (auto _ : state) {
    const ftk::AnalyzeResult r = ftk::analyze(table);
    size = r.size ? r.size->size : -1;
    const double observed = size;  // DoNotOptimize on a non-const double misbehaves in 1.7.1
    benchmark::DoNotOptimize(observed);
  }
  state.counters["size"] = size;
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}

void BM_LockedJoint_4dof(benchmark::State& s) {
  locked_joint<ftk::Task::position, 4>(s, "4dof.csv");
}
void BM_LockedJoint_Pa10(benchmark::State& s) { locked_joint<ftk::Task::pose, 7>(s, "pa10.csv"); }
void BM_LockedJoint_8dof(benchmark::State& s) { locked_joint<ftk::Task::pose, 8>(s, "8dof.csv"); }
void BM_Eq7_8dof(benchmark::State& s) { eq7<ftk::Task::pose, 8>(s, "8dof.csv"); }

void BM_Analyze_4dof(benchmark::State& s) { analyze(s, "4dof.csv"); }
void BM_Analyze_Pa10(benchmark::State& s) { analyze(s, "pa10.csv"); }
void BM_Analyze_8dof(benchmark::State& s) { analyze(s, "8dof.csv"); }

BENCHMARK(BM_Analyze_4dof)->Apply(configure);
BENCHMARK(BM_Analyze_Pa10)->Apply(configure);
BENCHMARK(BM_Analyze_8dof)->Apply(configure);
BENCHMARK(BM_LockedJoint_4dof)->Apply(configure);
BENCHMARK(BM_LockedJoint_Pa10)->Apply(configure);
BENCHMARK(BM_LockedJoint_8dof)->Apply(configure);
BENCHMARK(BM_Eq7_8dof)->Apply(configure);

}  // namespace ftk_test
