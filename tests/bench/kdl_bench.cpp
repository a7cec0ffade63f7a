// Forward kinematics + geometric Jacobian of the PA-10: ftk (fixed Model<7> and dynamic) against
// Orocos KDL (ChainFkSolverPos_recursive + ChainJntToJacSolver) in one binary, on the same
// configurations. Before timing, the program checks that both libraries compute the same tool
// pose and 6×n Jacobian on seeded random configurations and exits non-zero if they do not: a
// speed ratio means nothing unless both compute the same thing. After the run it prints the
// ratios KDL / ftk of the median (or only) real and CPU times.
//
//   kdl_bench [--check-only] [Google Benchmark flags]
//
// --check-only runs the check alone (the ctest bench.kdl_agrees).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/math.hpp"

namespace ftk_test {
namespace {

constexpr int kConfigurations = 64;  // cycled through so the branch predictor cannot memorise one
constexpr int kCheckConfigurations = 1000;
constexpr double kTolerance = 1e-12;  // relative: max |ftk − KDL| / max(1, max |ftk|)

KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

// A KDL segment's joint turns about z of the segment's root frame, before the segment's fixed
// frame. Standard DH (docs/theory.md (2.1)) has joint i turn about z_{i-1}, so a row is one
// segment: RotZ(q_i) then Frame::DH = Rz(offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i). Modified DH (2.2)
// has it turn about z_i, after Rx(alpha_i) Tx(a_i): a fixed segment for those, then the joint
// with Rz(offset_i) Tz(d_i). Base and tool (2.3) are fixed segments, left out when identity so
// that KDL is not timed on segments ftk does not have.
KDL::Chain kdl_chain(const ftk::DhTable& table) {
  KDL::Chain chain;
  if (!table.base.matrix().isIdentity(0.0))
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(table.base)));
  for (const ftk::DhRow& r : table.rows) {
    if (r.type != ftk::JointType::revolute)
      throw std::invalid_argument("kdl_chain: only revolute joints are translated");
    if (table.convention == ftk::Convention::standard) {
      chain.addSegment(
          KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.a, r.alpha, r.d, r.offset)));
    } else {
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                    KDL::Frame::DH_Craig1989(r.a, r.alpha, 0, 0)));
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                    KDL::Frame::DH_Craig1989(0, 0, r.d, r.offset)));
    }
  }
  if (!table.tool.matrix().isIdentity(0.0))
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(table.tool)));
  return chain;
}

// The solvers keep a reference to the chain, so the arm lives where it is built.
struct KdlArm {
  explicit KdlArm(const ftk::DhTable& table)
      : chain(kdl_chain(table)),
        fk(chain),
        jacobian_solver(chain),
        jacobian(chain.getNrOfJoints()) {}
  KdlArm(const KdlArm&) = delete;
  KdlArm& operator=(const KdlArm&) = delete;

  /// FK + Jacobian; false if either solver reports an error.
  bool compute(const KDL::JntArray& q) {
    const int fk_status = fk.JntToCart(q, pose);
    const int jacobian_status = jacobian_solver.JntToJac(q, jacobian);
    return fk_status >= 0 && jacobian_status >= 0;
  }

  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jacobian_solver;
  KDL::Frame pose;
  KDL::Jacobian jacobian;  ///< reference point at the tip, base frame, rows vx vy vz wx wy wz
};

Eigen::Matrix<double, 3, 4> pose_matrix(const KDL::Frame& F) {
  Eigen::Matrix<double, 3, 4> P;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) P(i, j) = F.M(i, j);
    P(i, 3) = F.p(i);
  }
  return P;
}

double relative_error(const Eigen::MatrixXd& ftk_value, const Eigen::MatrixXd& kdl_value) {
  return (ftk_value - kdl_value).cwiseAbs().maxCoeff() /
         std::max(1.0, ftk_value.cwiseAbs().maxCoeff());
}

std::vector<Eigen::VectorXd> random_configurations(int count, int dof, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-ftk::kPi, ftk::kPi);
  std::vector<Eigen::VectorXd> qs(count, Eigen::VectorXd(dof));
  for (Eigen::VectorXd& q : qs)
    for (int i = 0; i < dof; ++i) q[i] = u(rng);
  return qs;
}

KDL::JntArray to_kdl(const Eigen::VectorXd& q) {
  KDL::JntArray k(static_cast<unsigned int>(q.size()));
  k.data = q;
  return k;
}

/// ftk's Model<N> and KDL on kCheckConfigurations random configurations of `table`: tool pose
/// and Jacobian within kTolerance. Prints the first disagreement, or the worst errors.
template <int N>
bool agrees(const char* label, const ftk::DhTable& table) {
  const ftk::Model<N> model(table);
  ftk::Data<N> data(model);
  KdlArm kdl(table);
  const int n = model.dof();
  if (static_cast<int>(kdl.chain.getNrOfJoints()) != n) {
    std::printf("%s: KDL chain has %u joints, ftk %d\n", label, kdl.chain.getNrOfJoints(), n);
    return false;
  }
  double worst_pose = 0, worst_jacobian = 0;
  for (const Eigen::VectorXd& q : random_configurations(kCheckConfigurations, n, 2)) {
    ftk::compute_kinematics(model, data, q);
    if (!kdl.compute(to_kdl(q))) {
      std::printf("%s: a KDL solver failed\n", label);
      return false;
    }
    const Eigen::Matrix<double, 3, 4> ftk_pose = data.tool.matrix().template topRows<3>();
    const Eigen::Matrix<double, 3, 4> kdl_pose = pose_matrix(kdl.pose);
    const double e_pose = relative_error(ftk_pose, kdl_pose);
    const double e_jacobian = relative_error(data.J, kdl.jacobian.data);
    if (!(e_pose <= kTolerance && e_jacobian <= kTolerance)) {
      std::printf("%s: ftk and KDL disagree (relative error: pose %.3g, Jacobian %.3g) at q =",
                  label, e_pose, e_jacobian);
      for (int i = 0; i < n; ++i) std::printf(" %.17g", q[i]);
      std::printf("\n");
      return false;
    }
    worst_pose = std::max(worst_pose, e_pose);
    worst_jacobian = std::max(worst_jacobian, e_jacobian);
  }
  std::printf(
      "%s: ftk and KDL agree on %d configurations (worst relative error: pose %.1e, "
      "Jacobian %.1e)\n",
      label, kCheckConfigurations, worst_pose, worst_jacobian);
  return true;
}

/// The benchmarked PA-10 with both ftk shapes; then the same rows with non-zero lengths and
/// offsets, a base and a tool, in both conventions, so that a swapped DH argument, convention or
/// Jacobian reference point cannot hide behind the PA-10's zero link lengths.
bool check(const ftk::DhTable& pa10) {
  ftk::DhTable general = pa10;
  for (int i = 0; i < general.dof(); ++i) {
    general.rows[i].a = 0.05 * (i + 1);
    general.rows[i].offset = general.rows[i].theta;
  }
  general.base = ftk::xyz_rpy(0.1, -0.2, 0.3, 0.4, -0.5, 0.6);
  general.tool = ftk::xyz_rpy(0.02, 0.03, 0.1, 0.2, 0.3, -0.1);
  ftk::DhTable general_modified = general;
  general_modified.convention = ftk::Convention::modified;
  bool ok = agrees<7>("PA-10, Model<7>", pa10);
  ok = agrees<Eigen::Dynamic>("PA-10, Model<Dynamic>", pa10) && ok;
  ok =
      agrees<Eigen::Dynamic>("PA-10 rows, a != 0, offsets, base, tool, standard DH", general) && ok;
  ok = agrees<Eigen::Dynamic>("PA-10 rows, a != 0, offsets, base, tool, modified DH",
                              general_modified) &&
       ok;
  return ok;
}

// The console output, plus the ratio KDL / ftk of the real and CPU times (the medians when
// repeated) once all benchmarks have run: on a shared machine the real time also counts the time
// other processes took the core. No run is skipped with an error here, so none is filtered out.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : benchmark::ConsoleReporter(OO_None) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const std::string& name = r.run_name.function_name;
      const double to_ns = 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit);
      const Times t{r.GetAdjustedRealTime() * to_ns, r.GetAdjustedCPUTime() * to_ns};
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name == "median") times_[name] = t;
      } else if (times_.count(name) == 0) {
        times_[name] = t;
      }
    }
  }

  void print_ratios() const {
    const auto kdl = times_.find("Pa10/kdl");
    if (kdl == times_.end()) return;
    const std::pair<const char*, const char*> ftk_runs[] = {{"Pa10/ftk_fixed7", "fixed 7"},
                                                            {"Pa10/ftk_dynamic", "dynamic"}};
    for (const auto& [name, shape] : ftk_runs) {
      const auto ftk_time = times_.find(name);
      if (ftk_time == times_.end()) continue;
      const Times& k = kdl->second;
      const Times& f = ftk_time->second;
      std::printf("KDL / ftk (%s): %.2f real time (%.0f ns / %.0f ns), %.2f CPU (%.0f / %.0f)\n",
                  shape, k.real / f.real, k.real, f.real, k.cpu / f.cpu, k.cpu, f.cpu);
    }
  }

 private:
  struct Times {
    double real, cpu;  // ns
  };
  std::map<std::string, Times> times_;
};

// What the timed loops use, built before timing so that they only compute.
struct Pa10Arms {
  explicit Pa10Arms(const ftk::DhTable& table)
      : fixed_model(table),
        fixed_data(fixed_model),
        dynamic_model(table),
        dynamic_data(dynamic_model),
        kdl(table) {
    for (const Eigen::VectorXd& q : random_configurations(kConfigurations, 7, 1)) {
      fixed_q.push_back(q);
      dynamic_q.push_back(q);
      kdl_q.push_back(to_kdl(q));
    }
  }

  ftk::Model<7> fixed_model;
  ftk::Data<7> fixed_data;
  ftk::ModelX dynamic_model;
  ftk::DataX dynamic_data;
  KdlArm kdl;
  std::vector<Eigen::Matrix<double, 7, 1>> fixed_q;
  std::vector<Eigen::VectorXd> dynamic_q;
  std::vector<KDL::JntArray> kdl_q;
};

template <int N>
void ftk_kinematics(benchmark::State& state, const ftk::Model<N>& model, ftk::Data<N>& data,
                    const std::vector<Eigen::Matrix<double, N, 1>>& qs) {
  std::size_t c = 0;
  for (auto _ : state) {
    ftk::compute_kinematics(model, data, qs[c++ % kConfigurations]);
    benchmark::DoNotOptimize(data.J.data());
    benchmark::ClobberMemory();
  }
}

void kdl_kinematics(benchmark::State& state, KdlArm& kdl, const std::vector<KDL::JntArray>& qs) {
  std::size_t c = 0;
  for (auto _ : state) {
    const KDL::JntArray& q = qs[c++ % kConfigurations];
    benchmark::DoNotOptimize(kdl.fk.JntToCart(q, kdl.pose));
    benchmark::DoNotOptimize(kdl.jacobian_solver.JntToJac(q, kdl.jacobian));
    benchmark::ClobberMemory();
  }
}

}  // namespace
}  // namespace ftk_test

int main(int argc, char** argv) {
  using namespace ftk_test;
  bool check_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--check-only") == 0)
      check_only = true;
    else
      args.push_back(argv[i]);
  }
  int args_count = static_cast<int>(args.size());
  benchmark::Initialize(&args_count, args.data());
  if (benchmark::ReportUnrecognizedArguments(args_count, args.data())) return 1;

  try {
    const ftk::DhTable pa10 =
        ftk::io::read_dh_csv(std::string(FTK_DATA_DIR) + "/baselines/pa10.csv");
    if (!check(pa10)) return 1;
    if (check_only) return 0;

    Pa10Arms arms(pa10);
    benchmark::RegisterBenchmark("Pa10/ftk_fixed7", [&arms](benchmark::State& s) {
      ftk_kinematics(s, arms.fixed_model, arms.fixed_data, arms.fixed_q);
    })->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("Pa10/ftk_dynamic", [&arms](benchmark::State& s) {
      ftk_kinematics(s, arms.dynamic_model, arms.dynamic_data, arms.dynamic_q);
    })->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("Pa10/kdl", [&arms](benchmark::State& s) {
      kdl_kinematics(s, arms.kdl, arms.kdl_q);
    })->Unit(benchmark::kNanosecond);
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kdl_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
