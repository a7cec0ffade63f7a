// JacobianSvd (jacobian_svd.hpp): null space, projector, damped least squares, condition
// number, the PA-10's rank-2 singularity, and that the kinematics and SVD never allocate for
// fixed sizes.
//
// Allocation checks: every heap allocation is counted twice over. Eigen's own allocations go
// through its EIGEN_RUNTIME_NO_MALLOC hook, whose eigen_assert is redefined here to count
// (the default is a plain assert, compiled out under NDEBUG, so it could never fail in a
// release build); everything else (std::vector, std::string, …) goes through the replaced
// global operator new below.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace ftk_test {
inline std::atomic<long> eigen_assert_failures{0};
inline std::atomic<long> new_calls{0};
inline std::atomic<bool> counting{false};
inline void eigen_assert_failed(const char* expr, const char* file, int line) {
  ++eigen_assert_failures;
  std::fprintf(stderr, "%s:%d: eigen_assert(%s) failed\n", file, line, expr);
}
}  // namespace ftk_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : ::ftk_test::eigen_assert_failed(#x, __FILE__, __LINE__))

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_derivatives.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "support/eigen_near.hpp"
#include "support/random_robot.hpp"
#include "support/reference_kinematics.hpp"
#include "support/robot_sweep.hpp"
#include "support/sample_arms.hpp"

// ---- counting global operator new ------------------------------------------------------------

namespace ftk_test {
void* counted_alloc(std::size_t size) {
  if (counting) ++new_calls;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_alloc(std::size_t size, std::align_val_t al) {
  if (counting) ++new_calls;
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace ftk_test

void* operator new(std::size_t size) { return ftk_test::counted_alloc(size); }
void* operator new[](std::size_t size) { return ftk_test::counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ftk_test::counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ftk_test::counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t al) {
  return ftk_test::counted_aligned_alloc(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return ftk_test::counted_aligned_alloc(size, al);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace ftk_test {

using ftk::Task;

/// Counts heap allocations between construction and stop(); no gtest macro may run inside.
/// (The counters are named in full: new_calls() here is the count of one watch.)
class AllocationWatch {
 public:
  AllocationWatch() {
    eigen0_ = ftk_test::eigen_assert_failures;
    new0_ = ftk_test::new_calls;
    ftk_test::counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~AllocationWatch() { stop(); }
  void stop() {
    if (stopped_) return;
    Eigen::internal::set_is_malloc_allowed(true);
    ftk_test::counting = false;
    eigen_ = ftk_test::eigen_assert_failures - eigen0_;
    new_ = ftk_test::new_calls - new0_;
    stopped_ = true;
  }
  long eigen_allocations() const { return eigen_; }
  long new_calls() const { return new_; }

 private:
  long eigen0_ = 0, new0_ = 0, eigen_ = 0, new_ = 0;
  bool stopped_ = false;
};

template <Task T>
Eigen::MatrixXd task_rows(const Eigen::MatrixXd& J) {
  return J.middleRows(ftk::TaskTraits<T>::first_row, ftk::TaskTraits<T>::m);
}

// A random robot without special angles, at its table configuration: its task Jacobian and SVD.
template <Task T>
struct GenericRobot {
  GenericRobot(Rng& rng, int n) : table(make_table(rng, n)), model(table), data(model), svd(n) {
    ftk::compute_kinematics(model, data, table.configuration());
    svd.compute(data);
    J = task_rows<T>(data.J);
  }
  static ftk::DhTable make_table(Rng& rng, int n) {
    RandomRobotOptions opt = random_robot_options(n);
    opt.special_probability = 0;
    return random_dh_table(rng, opt);
  }
  ftk::DhTable table;
  ftk::ModelX model;
  ftk::DataX data;
  ftk::JacobianSvd<T> svd;
  Eigen::MatrixXd J;
};

// ---- null space and projector ----------------------------------------------------------------

template <Task T>
void check_null_space(int n, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  Rng rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(std::string(ftk::to_string(T)) + ", n = " + std::to_string(n) + ", trial " +
                 std::to_string(trial));
    const GenericRobot<T> robot(rng, n);
    const ftk::JacobianSvd<T>& svd = robot.svd;
    const Eigen::MatrixXd& J = robot.J;
    EXPECT_EIGEN_NEAR(svd.J(), J, 0);
    ASSERT_EQ(svd.redundancy(), n - m);
    Eigen::MatrixXd basis(n, n - m);
    for (int k = 0; k < n - m; ++k) basis.col(k) = svd.null_vector(k);
    EXPECT_EIGEN_NEAR(J * basis, Eigen::MatrixXd::Zero(m, n - m), 1e-12);
    EXPECT_EIGEN_NEAR(basis.transpose() * basis, Eigen::MatrixXd::Identity(n - m, n - m), 1e-12);
    // Its dimension is right: J has full row rank here, so [J⁺J basis] spans everything.
    Eigen::MatrixXd P(n, n);
    svd.null_projector(P);
    EXPECT_EIGEN_NEAR(P * P, P, 1e-12);
    EXPECT_EIGEN_NEAR(P, P.transpose(), 1e-12);
    EXPECT_EIGEN_NEAR(J * P, Eigen::MatrixXd::Zero(m, n), 1e-12);
    EXPECT_NEAR(P.trace(), n - m, 1e-12);
    // Independent: I − J⁺J with the pseudo-inverse of a complete orthogonal decomposition.
    const Eigen::MatrixXd pinv = J.completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_EIGEN_NEAR(P, Eigen::MatrixXd::Identity(n, n) - pinv * J, 1e-10);
  }
}

TEST(JacobianSvd, NullSpaceOfRedundantPose) {
  for (int n = 7; n <= 9; ++n) check_null_space<Task::pose>(n, 10 + n);
}
TEST(JacobianSvd, NullSpaceOfRedundantPosition) {
  for (int n = 4; n <= 7; ++n) check_null_space<Task::position>(n, 20 + n);
}
TEST(JacobianSvd, NullSpaceOfRedundantOrientation) {
  for (int n = 4; n <= 6; ++n) check_null_space<Task::orientation>(n, 30 + n);
}
TEST(JacobianSvd, NullSpaceOfRedundantPlanar) {
  for (int n = 3; n <= 5; ++n) check_null_space<Task::planar>(n, 40 + n);
}

TEST(JacobianSvd, NonRedundantTaskHasAnEmptyProjector) {
  Rng rng(50);
  const KinematicRobot robot(rng, random_robot_options(4));
  ftk::JacobianSvd<Task::pose> svd(4);
  svd.compute(robot.data);
  EXPECT_EQ(svd.redundancy(), 0);
  EXPECT_EQ(svd.rank_capacity(), 4);
  Eigen::MatrixXd P = Eigen::MatrixXd::Constant(4, 4, 7.0);
  svd.null_projector(P);
  EXPECT_EIGEN_NEAR(P, Eigen::MatrixXd::Zero(4, 4), 0);
}

// ---- damped least squares ----------------------------------------------------------------------

template <Task T>
void check_dls(int n, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  Rng rng(seed);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(std::string(ftk::to_string(T)) + ", n = " + std::to_string(n) + ", trial " +
                 std::to_string(trial));
    const GenericRobot<T> robot(rng, n);
    const ftk::JacobianSvd<T>& svd = robot.svd;
    const Eigen::MatrixXd& J = robot.J;
    Eigen::VectorXd e(m);
    for (int i = 0; i < m; ++i) e[i] = uniform(rng, -1, 1);
    Eigen::VectorXd out = Eigen::VectorXd::Constant(n, 9.0);
    svd.dls_solve(e, 0.0, out);
    const Eigen::VectorXd pinv_e = J.completeOrthogonalDecomposition().pseudoInverse() * e;
    EXPECT_EIGEN_NEAR(out, pinv_e, 1e-9);
    // Damped: J⁺_λ = Jᵀ (J Jᵀ + λ² I)⁻¹ = (JᵀJ + λ² I)⁻¹ Jᵀ.
    const double lambda = 0.1;
    svd.dls_solve(e, lambda, out);
    const Eigen::VectorXd damped =
        (J.transpose() * J + lambda * lambda * Eigen::MatrixXd::Identity(n, n))
            .ldlt()
            .solve(J.transpose() * e);
    EXPECT_EIGEN_NEAR(out, damped, 1e-12);
  }
}

TEST(JacobianSvd, DlsSolveMatchesPseudoInverseAndDampedNormalEquations) {
  check_dls<Task::pose>(7, 60);
  check_dls<Task::pose>(6, 61);
  check_dls<Task::pose>(4, 62);  // tall: least squares
  check_dls<Task::position>(5, 63);
  check_dls<Task::position>(2, 64);
  check_dls<Task::orientation>(4, 65);
  check_dls<Task::planar>(3, 66);
}

// ---- condition number and rank deficiency ----------------------------------------------------

TEST(JacobianSvd, ConditionNumberMatchesAnIndependentSvd) {
  Rng rng(70);
  for (int n = 2; n <= 8; ++n) {
    const KinematicRobot robot(rng, random_robot_options(n));
    ftk::JacobianSvd<Task::position> svd(n);
    svd.compute(robot.data);
    const Eigen::VectorXd s =
        Eigen::JacobiSVD<Eigen::MatrixXd>(robot.data.J.topRows(3)).singularValues();
    EXPECT_EIGEN_NEAR(svd.sigma(), s, 1e-12) << "n = " << n;
    EXPECT_NEAR(svd.condition_number(), s[0] / s[s.size() - 1], 1e-9 * s[0] / s[s.size() - 1])
        << "n = " << n;
  }
}

// A single revolute joint whose tool point lies on its own axis cannot move it: J = 0 exactly.
TEST(JacobianSvd, ConditionNumberIsInfiniteAtAnExactSingularity) {
  ftk::DhTable t;
  t.rows.resize(1);
  const ftk::ModelX model(t);
  ftk::DataX data(model);
  ftk::compute_kinematics(model, data, Eigen::VectorXd::Constant(1, 0.3));
  ftk::JacobianSvd<Task::position> svd(1);
  svd.compute(data);
  EXPECT_EQ(svd.sigma()[0], 0.0);
  EXPECT_EQ(svd.condition_number(), std::numeric_limits<double>::infinity());
}

TEST(JacobianSvd, PlanarArmStretchedOutIsRankDeficient) {
  const ftk::Model<2> model(planar_two_link(1.0, 0.5));
  ftk::Data<2> data(model);
  ftk::JacobianSvd<Task::planar, 2> svd(2);
  ftk::compute_kinematics(model, data, Eigen::Vector2d(0.4, 0.0));
  svd.compute(data);
  EXPECT_EQ(svd.rank_deficiency(1e-12), 1);
  EXPECT_GT(svd.condition_number(), 1e14);
  ftk::compute_kinematics(model, data, Eigen::Vector2d(0.4, 1.0));
  svd.compute(data);
  EXPECT_EQ(svd.rank_deficiency(1e-12), 0);
  // det J = l1 l2 sin θ2 = σ1 σ2 for the planar 2-link arm.
  EXPECT_NEAR(svd.sigma()[0] * svd.sigma()[1], 0.5 * std::sin(1.0), 1e-14);
}

// ---- the PA-10 at its table configuration ----------------------------------------------------

TEST(JacobianSvd, Pa10TableConfigurationHasTwoZeroSingularValues) {
  const ftk::DhTable table = baseline("pa10.csv");
  ASSERT_EQ(table.dof(), 7);
  const Eigen::VectorXd q = table.configuration();

  // Independent: FD Jacobian of our own FK, then Eigen's JacobiSVD.
  const Eigen::MatrixXd J_fd = fd_geometric_jacobian(table, q);
  const Eigen::VectorXd s_ref = Eigen::JacobiSVD<Eigen::MatrixXd>(J_fd).singularValues();
  ASSERT_EQ(s_ref.size(), 6);
  EXPECT_LT(s_ref[4], 1e-9) << s_ref.transpose();
  EXPECT_LT(s_ref[5], 1e-9) << s_ref.transpose();
  EXPECT_GT(s_ref[3], 0.1) << "rank must be exactly 4: " << s_ref.transpose();

  // The library agrees.
  const ftk::Model<7> model(table);
  ftk::Data<7> data(model);
  ftk::compute_kinematics(model, data, Eigen::Matrix<double, 7, 1>(q));
  EXPECT_EIGEN_NEAR(data.J, J_fd, 1e-9);
  ftk::JacobianSvd<Task::pose, 7> svd(7);
  svd.compute(data);
  EXPECT_EIGEN_NEAR(svd.sigma(), s_ref, 1e-9);
  EXPECT_LT(svd.sigma()[4], 1e-9);
  EXPECT_LT(svd.sigma()[5], 1e-9);
  EXPECT_EQ(svd.rank_deficiency(1e-9), 2);
  // At a rank-4 point the null space is 3-D: the last three right singular vectors.
  for (int k = 0; k < 3; ++k)
    EXPECT_EIGEN_NEAR(J_fd * svd.null_vector(k), Eigen::VectorXd::Zero(6), 1e-9) << "k = " << k;
}

// ---- no heap allocation for fixed sizes --------------------------------------------------------

// The watch itself, against allocations whose count is known: one Eigen matrix of dynamic size
// is one Eigen allocation (and no operator new: Eigen allocates with malloc), one std::vector is
// one operator new (and no Eigen allocation), fixed-size arithmetic is none of either, and what
// happens after stop() is not counted.
TEST(NoAllocation, WatchDetectsAllocations) {
  AllocationWatch eigen;
  Eigen::MatrixXd big(20, 20);
  big.setZero();
  eigen.stop();
  std::vector<int> v(100, 1);  // after stop(): not counted
  EXPECT_EQ(eigen.eigen_allocations(), 1);
  EXPECT_EQ(eigen.new_calls(), 0);

  AllocationWatch standard;
  std::vector<int> w(100, 1);
  standard.stop();
  EXPECT_EQ(standard.new_calls(), 1);
  EXPECT_EQ(standard.eigen_allocations(), 0);

  AllocationWatch none;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m = m * m + Eigen::Matrix4d::Constant(1.0);
  none.stop();
  EXPECT_EQ(none.new_calls(), 0);
  EXPECT_EQ(none.eigen_allocations(), 0);
  EXPECT_EQ(big(3, 3) + v[0] + w[0] + m(0, 0), 4);
}

// For N = Eigen::Dynamic the kinematics, the derivatives and everything built on an SVD allocate
// nothing after construction, but JacobiSVD::compute itself may: Eigen 3.4's QR preconditioner
// (ColPivHouseholderQR of Jᵀ, applyHouseholderOnTheLeft) makes a heap temporary per Householder
// step. So the dynamic check leaves svd.compute() outside the watch.
template <Task T, int N>
void expect_no_allocation(const ftk::DhTable& table, Rng& rng) {
  constexpr int m = ftk::TaskTraits<T>::m;
  constexpr bool kFixed = N != Eigen::Dynamic;
  const int n = table.dof();
  const ftk::Model<N> model(table);
  ftk::Data<N> data(model);
  ftk::JacobianSvd<T, N> svd(n);
  Eigen::Matrix<double, N, 1> grad(n), out(n);
  Eigen::Matrix<double, 6, N> dJ(6, n);
  Eigen::Matrix<double, N, N> P(n, n);
  Eigen::Matrix<double, m, 1> e;
  for (int i = 0; i < m; ++i) e[i] = uniform(rng, -1, 1);
  std::vector<Eigen::Matrix<double, N, 1>> configurations;
  for (int s = 0; s < 5; ++s) configurations.push_back(random_configuration(rng, table));
  double sink = 0;
  long eigen_allocations = 0, new_calls = 0;
  for (const auto& qs : configurations) {
    AllocationWatch watch;
    ftk::forward_kinematics(model, data, qs);
    ftk::compute_jacobian(model, data);
    ftk::compute_kinematics(model, data, qs);
    if (!kFixed) watch.stop();
    svd.compute(data);
    watch.stop();
    AllocationWatch rest;
    for (int j = 0; j < svd.rank_capacity(); ++j) {
      ftk::singular_value_gradient<T>(model, data, svd.U().col(j), svd.V().col(j), grad);
      sink += grad.sum();
    }
    for (int k = 0; k < n; ++k) {
      ftk::jacobian_derivative(model, data, k, dJ);
      sink += dJ.sum();
    }
    svd.null_projector(P);
    svd.dls_solve(e, 0.0, out);
    sink += out.sum() + P.trace();
    svd.dls_solve(e, 0.05, out);
    sink += out.sum() + svd.condition_number() + svd.rank_deficiency(1e-9);
    rest.stop();
    eigen_allocations += watch.eigen_allocations() + rest.eigen_allocations();
    new_calls += watch.new_calls() + rest.new_calls();
  }
  const std::string what =
      std::string(ftk::to_string(T)) + ", N = " + std::to_string(N) + ", n = " + std::to_string(n);
  EXPECT_EQ(eigen_allocations, 0) << what;
  EXPECT_EQ(new_calls, 0) << what;
  EXPECT_TRUE(std::isfinite(sink)) << what;
}

// One instantiation per solver shape (6×7, 3×4, 2×2) keeps the build time sane: the fixed-size
// JacobiSVD is by far the most expensive thing in this file to compile.
TEST(NoAllocation, FixedSizeKinematicsSvdAndGradients) {
  Rng rng(80);
  const ftk::DhTable pa10 = baseline("pa10.csv");
  expect_no_allocation<Task::pose, 7>(pa10, rng);
  RandomRobotOptions opt = random_robot_options(4);
  opt.prismatic_probability = 0.3;
  const ftk::DhTable four = random_dh_table(rng, opt);
  expect_no_allocation<Task::position, 4>(four, rng);
  expect_no_allocation<Task::orientation, 4>(four, rng);
  opt.dof = 2;
  const ftk::DhTable two = random_dh_table(rng, opt);
  expect_no_allocation<Task::planar, 2>(two, rng);
}

TEST(NoAllocation, DynamicSizeExceptTheSvdItself) {
  Rng rng(81);
  const ftk::DhTable pa10 = baseline("pa10.csv");
  expect_no_allocation<Task::pose, Eigen::Dynamic>(pa10, rng);
  expect_no_allocation<Task::position, Eigen::Dynamic>(pa10, rng);
  expect_no_allocation<Task::planar, Eigen::Dynamic>(pa10, rng);
}

}  // namespace ftk_test
