// The local fault-tolerance measures at one configuration (ftk/measure/local.hpp) against
// independent computations: ρ_i from the determinant formula √(det(ⁱJ ⁱJᵀ)/det(J Jᵀ)) (LU
// determinants) on random Jacobians of every shape m × n with r = 1, 2, 3; Σ ρ_i² = r; a
// constructed optimally locally fault-tolerant Jacobian (all rows of N of equal norm) reaching
// √(r/n); σ_m(ⁱJ) against a BDCSVD of the reduced matrix; a planar 3-link arm whose null vector
// is the cross product of J's two rows; singular Jacobians giving no figure; fixed and dynamic
// sizes agreeing; no allocation for fixed sizes (counted with support/count_allocations.hpp,
// which must come first); the locked-joint sweep's condition probe on both of its paths.
// clang-format off
#include "support/count_allocations.hpp"
// clang-format on

#include "ftk/measure/local.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <random>

#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/measure/visits.hpp"

namespace ftk_test {

using ftk::Task;

Eigen::MatrixXd random_matrix(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd A(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) A(i, j) = g(rng);
  return A;
}

/// J without column i, built column by column.
Eigen::MatrixXd without_column(const Eigen::MatrixXd& J, int i) {
  Eigen::MatrixXd R(J.rows(), J.cols() - 1);
  int c = 0;
  for (int k = 0; k < J.cols(); ++k)
    if (k != i) R.col(c++) = J.col(k);
  return R;
}

/// ρ_i by the determinant formula, with LU determinants (no SVD, no null space).
double rho_by_determinants(const Eigen::MatrixXd& J, int i) {
  const Eigen::MatrixXd Ji = without_column(J, i);
  const double num = (Ji * Ji.transpose()).partialPivLu().determinant();
  const double den = (J * J.transpose()).partialPivLu().determinant();
  return std::sqrt(std::max(num / den, 0.0));
}

/// The checks of one random Jacobian of shape m × n in fixed and dynamic sizes.
template <Task T, int N>
void check_random(int n, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd J = random_matrix(m, n, rng);
    ftk::LocalFaultTolerance<T, N> local(n);
    ftk::LocalFaultTolerance<T, Eigen::Dynamic> dynamic(n);
    ASSERT_TRUE(local.compute_jacobian(J));
    ASSERT_TRUE(dynamic.compute_jacobian(J));
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double expected = rho_by_determinants(J, i);
      EXPECT_NEAR(local.rho()[i], expected, 1e-10 * std::max(1.0, expected))
          << "m " << m << ", n " << n << ", joint " << i;
      EXPECT_NEAR(dynamic.rho()[i], local.rho()[i], 1e-13);
      sum += local.rho()[i] * local.rho()[i];
      // σ_m of ⁱJ from an independent SVD (BDCSVD of the matrix built column by column).
      const Eigen::BDCSVD<Eigen::MatrixXd> svd(without_column(J, i));
      EXPECT_NEAR(local.post_failure_sigma()[i], svd.singularValues()[m - 1],
                  1e-12 * svd.singularValues()[0]);
      EXPECT_NEAR(dynamic.post_failure_sigma()[i], local.post_failure_sigma()[i], 1e-13);
    }
    EXPECT_NEAR(sum, n - m, 1e-12) << "sum of rho_i^2 = r";
    EXPECT_LE(local.rho_min(), local.bound() + 1e-15);
    EXPECT_DOUBLE_EQ(local.bound(), std::sqrt(static_cast<double>(n - m) / n));
    EXPECT_EQ(local.rho_min(), local.rho()[local.worst_joint()]);
    EXPECT_EQ(local.post_failure_sigma_min(), local.post_failure_sigma().minCoeff());
    // The Gram path of the measures gives the same min_i ρ_i.
    ftk::GramRho<T, N> gram(n);
    const Eigen::Matrix<double, m, N> Jf = J;
    const std::optional<double> g = gram(Jf);
    ASSERT_TRUE(g.has_value());
    EXPECT_NEAR(*g, local.rho_min(), 1e-9);
  }
}

TEST(LocalFaultTolerance, RhoIsTheDeterminantRatioOnRandomJacobians) {
  check_random<Task::planar, 3>(3, 1);  // r = 1
  check_random<Task::planar, 4>(4, 2);  // r = 2
  check_random<Task::planar, 5>(5, 3);  // r = 3
  check_random<Task::position, 4>(4, 4);
  check_random<Task::position, 5>(5, 5);
  check_random<Task::position, 6>(6, 6);
  check_random<Task::pose, 7>(7, 7);
  check_random<Task::pose, 8>(8, 8);
  check_random<Task::pose, 9>(9, 9);
}

/// A Jacobian whose null space has the orthonormal basis Nb (n × r): J = A·Cᵀ, C an orthonormal
/// basis of the complement of Nb's columns and A a random invertible m × m matrix.
Eigen::MatrixXd jacobian_with_null_space(const Eigen::MatrixXd& Nb, int m, std::mt19937_64& rng) {
  const int n = static_cast<int>(Nb.rows());
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Nb);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd C = Q.rightCols(n - Nb.cols());
  return random_matrix(m, m, rng) * C.transpose();
}

/// N = (1/√k)[R; R; …; R] (k blocks of a random r × r rotation R, n = k·r), with rows' signs
/// flipped at random: orthonormal columns, every row of norm √(r/n).
Eigen::MatrixXd equal_row_basis(int r, int k, std::mt19937_64& rng) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random_matrix(r, r, rng));
  const Eigen::MatrixXd R = qr.householderQ() * Eigen::MatrixXd::Identity(r, r);
  Eigen::MatrixXd Nb(k * r, r);
  std::bernoulli_distribution flip(0.5);
  for (int b = 0; b < k; ++b) Nb.middleRows(b * r, r) = R / std::sqrt(static_cast<double>(k));
  for (int i = 0; i < k * r; ++i)
    if (flip(rng)) Nb.row(i) *= -1;
  return Nb;
}

template <Task T, int N>
void check_optimal(int r, int k, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  const int n = k * r;
  ASSERT_EQ(n - m, r);
  std::mt19937_64 rng(seed);
  const Eigen::MatrixXd J = jacobian_with_null_space(equal_row_basis(r, k, rng), m, rng);
  ftk::LocalFaultTolerance<T, N> local(n);
  ASSERT_TRUE(local.compute_jacobian(J));
  const double bound = std::sqrt(static_cast<double>(r) / n);
  EXPECT_NEAR(local.rho_min(), bound, 1e-13) << "m " << m << ", n " << n;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(local.rho()[i], bound, 1e-13);
  EXPECT_NEAR(local.bound(), bound, 1e-16);
}

TEST(LocalFaultTolerance, OptimallyLocallyFaultTolerantJacobianReachesTheBound) {
  check_optimal<Task::planar, 3>(1, 3, 11);    // 2 × 3, ρ = √(1/3)
  check_optimal<Task::planar, 4>(2, 2, 12);    // 2 × 4, ρ = √(1/2)
  check_optimal<Task::position, 6>(3, 2, 13);  // 3 × 6, ρ = √(1/2)
  check_optimal<Task::pose, 7>(1, 7, 14);      // 6 × 7, ρ = √(1/7)
  check_optimal<Task::pose, Eigen::Dynamic>(1, 7, 15);
}

// Two rows of N of unequal norm: the worst case is then strictly below the bound.
TEST(LocalFaultTolerance, UnequalRowsStayBelowTheBound) {
  std::mt19937_64 rng(21);
  Eigen::MatrixXd Nb(3, 1);
  Nb << 0.8, 0.36, 0.48;  // unit, rows of norms 0.8, 0.36, 0.48
  const Eigen::MatrixXd J = jacobian_with_null_space(Nb, 2, rng);
  ftk::LocalFaultTolerance<Task::planar, 3> local(3);
  ASSERT_TRUE(local.compute_jacobian(J));
  EXPECT_NEAR(local.rho_min(), 0.36, 1e-13);
  EXPECT_EQ(local.worst_joint(), 1);
  EXPECT_LT(local.rho_min(), local.bound() - 0.2);
}

// A planar 3-link arm: J (2 × 3) has the null vector c = J_row1 × J_row2, so ρ_i = |c_i|/‖c‖
// (c_i = ±det ⁱJ); σ_m(ⁱJ) of a 2 × 2 matrix A is √((‖A‖²_F − √(‖A‖⁴_F − 4 det²A))/2).
TEST(LocalFaultTolerance, PlanarThreeLinkClosedForm) {
  const double l1 = 1.0, l2 = 0.8, l3 = 0.5;
  ftk::DhTable table;
  for (const double l : {l1, l2, l3}) {
    ftk::DhRow row;
    row.a = l;
    table.rows.push_back(row);
  }
  const ftk::Model<3> model(table);
  ftk::Data<3> data(model);
  const Eigen::Vector3d q(0.3, 1.1, -0.7);
  ftk::compute_kinematics(model, data, q);
  // Closed-form Jacobian of the tool point: column i = (−(y − y_{i−1}), x − x_{i−1}).
  const double a1 = q[0], a2 = q[0] + q[1], a3 = a2 + q[2];
  const Eigen::Vector2d o1(l1 * std::cos(a1), l1 * std::sin(a1));
  const Eigen::Vector2d o2 = o1 + Eigen::Vector2d(l2 * std::cos(a2), l2 * std::sin(a2));
  const Eigen::Vector2d p = o2 + Eigen::Vector2d(l3 * std::cos(a3), l3 * std::sin(a3));
  Eigen::Matrix<double, 2, 3> J;
  const Eigen::Vector2d o[3] = {Eigen::Vector2d::Zero(), o1, o2};
  for (int i = 0; i < 3; ++i) J.col(i) << -(p - o[i]).y(), (p - o[i]).x();
  const Eigen::Vector3d c = Eigen::Vector3d(J.row(0).transpose()).cross(J.row(1).transpose());
  ftk::LocalFaultTolerance<Task::planar, 3> local(3);
  ASSERT_TRUE(local.compute(data));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(local.rho()[i], std::abs(c[i]) / c.norm(), 1e-13);
    const Eigen::Matrix2d A = without_column(J, i);
    const double f2 = A.squaredNorm(), det = A.determinant();
    const double smin = std::sqrt((f2 - std::sqrt(f2 * f2 - 4 * det * det)) / 2);
    EXPECT_NEAR(local.post_failure_sigma()[i], smin, 1e-12);
  }
  // The measures' result at q: the same figures, and where.
  const ftk::LocalFaultToleranceResult at =
      ftk::local_fault_tolerance_at<Task::planar, 3>(model, q);
  ASSERT_TRUE(at.rel_manipulability.has_value());
  EXPECT_NEAR(*at.rel_manipulability, c.cwiseAbs().minCoeff() / c.norm(), 1e-13);
  EXPECT_NEAR(*at.bound, std::sqrt(1.0 / 3.0), 1e-16);
  EXPECT_EQ(at.theta, Eigen::VectorXd(q));
  EXPECT_NEAR(*at.post_failure_sigma_min, local.post_failure_sigma_min(), 1e-15);
  // LocalBest keeps the largest offered, the first of a tie, and ignores empty figures.
  ftk::LocalBest best;
  best.offer(std::optional<double>(0.2), Eigen::Vector3d(1, 0, 0));
  best.offer(std::nullopt, Eigen::Vector3d(2, 0, 0));
  best.offer(std::optional<double>(0.4), Eigen::Vector3d(3, 0, 0));
  best.offer(std::optional<double>(0.4), Eigen::Vector3d(4, 0, 0));
  best.offer(std::optional<double>(0.1), Eigen::Vector3d(5, 0, 0));
  ASSERT_TRUE(best.rel_manipulability.has_value());
  EXPECT_EQ(*best.rel_manipulability, 0.4);
  EXPECT_EQ(best.theta[0], 3);
  const ftk::LocalFaultToleranceResult of =
      ftk::local_fault_tolerance_of<Task::planar, 3>(model, {});
  EXPECT_FALSE(of.rel_manipulability.has_value());
  EXPECT_FALSE(of.post_failure_sigma_min.has_value());
  EXPECT_NEAR(*of.bound, std::sqrt(1.0 / 3.0), 1e-16);
}

// The locked-joint sweep's probe of a visited configuration (measure/visits.hpp), on the planar
// 3-link arm: its condition number against the closed form of the 2 × 2 J Jᵀ
// (σ² = (t ± √(t² − 4d))/2, t = ‖J‖²_F its trace, d = ‖c‖² its determinant) and its min_i ρ_i
// against |c_i|/‖c‖ (c = J_row1 × J_row2), at regular configurations (read off J Jᵀ), near the
// stretched-out singularity (σ_m/σ_1 < 10⁻², by the SVD) and at it (no ρ; σ_m is at rounding
// level).
TEST(LocalFaultTolerance, ConditionProbeMatchesTheClosedFormOnBothPaths) {
  const double l[3] = {1.0, 0.8, 0.5};
  ftk::DhTable table;
  for (const double li : l) {
    ftk::DhRow row;
    row.a = li;
    table.rows.push_back(row);
  }
  const ftk::Model<3> model(table);
  ftk::detail::ConditionProbe<Task::planar, 3> probe(model);
  int regular = 0, near_singular = 0;
  for (const Eigen::Vector3d& q :
       {Eigen::Vector3d(0.3, 1.1, -0.7), Eigen::Vector3d(-2.0, 0.4, 2.5),
        Eigen::Vector3d(1.0, 0.02, 0.01), Eigen::Vector3d(0.5, 1e-3, -2e-3),
        Eigen::Vector3d(0.2, 3e-5, 1e-5)}) {
    // Closed-form Jacobian of the tool point: column i = (−(y − y_{i−1}), x − x_{i−1}).
    Eigen::Vector2d o[4] = {Eigen::Vector2d::Zero()};
    double angle = 0;
    for (int i = 0; i < 3; ++i) {
      angle += q[i];
      o[i + 1] = o[i] + l[i] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    Eigen::Matrix<double, 2, 3> J;
    for (int i = 0; i < 3; ++i) J.col(i) << -(o[3] - o[i]).y(), (o[3] - o[i]).x();
    // det(J Jᵀ) = ‖c‖² (Cauchy–Binet), exact near the singularity where det(J Jᵀ) of the
    // product would lose digits: σ_1 σ_2 = ‖c‖.
    const Eigen::Vector3d c = Eigen::Vector3d(J.row(0).transpose()).cross(J.row(1).transpose());
    const double t = J.squaredNorm(), d = c.squaredNorm();
    const double s1 = std::sqrt((t + std::sqrt(t * t - 4 * d)) / 2), s2 = c.norm() / s1;
    const double cond = probe(q);
    EXPECT_NEAR(cond, s1 / s2, 1e-9 * s1 / s2) << q.transpose();
    const std::optional<double> rho = probe.rel_manipulability();
    ASSERT_TRUE(rho.has_value()) << q.transpose();
    EXPECT_NEAR(*rho, c.cwiseAbs().minCoeff() / c.norm(), 1e-9) << q.transpose();
    (s2 / s1 >= ftk::kGramRatio ? regular : near_singular)++;
  }
  EXPECT_EQ(regular, 2);  // both paths were taken
  EXPECT_EQ(near_singular, 3);
  EXPECT_GT(probe(Eigen::Vector3d(0.7, 0, 0)), 1e15);  // σ_m at rounding level
  EXPECT_FALSE(probe.rel_manipulability().has_value());
}

// Singular J (rank < m), J = 0 and n < m: no figure, not 0 or nan.
TEST(LocalFaultTolerance, SingularJacobianHasNoFigure) {
  std::mt19937_64 rng(31);
  Eigen::MatrixXd J = random_matrix(3, 5, rng);
  J.row(2) = 0.5 * J.row(0) - 2 * J.row(1);  // rank 2 of 3
  ftk::LocalFaultTolerance<Task::position, 5> local(5);
  EXPECT_FALSE(local.compute_jacobian(J));
  EXPECT_FALSE(local.valid());
  EXPECT_FALSE(local.compute_jacobian(Eigen::MatrixXd::Zero(3, 5)));
  // Just above the singular ratio it is computed again.
  Eigen::MatrixXd K = J;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  K += 1e-6 * svd.singularValues()[0] * svd.matrixU().col(2) * svd.matrixV().col(2).transpose();
  EXPECT_TRUE(local.compute_jacobian(K));
  ftk::LocalFaultTolerance<Task::pose, 4> short_arm(4);  // n < m
  EXPECT_FALSE(short_arm.compute_jacobian(random_matrix(6, 4, rng)));
  // The measures' result at an exactly singular configuration: the planar 3-link arm stretched
  // out (every joint at 0) has rank 1.
  ftk::DhTable table;
  table.rows.assign(3, ftk::DhRow());
  for (ftk::DhRow& row : table.rows) row.a = 1;
  const ftk::Model<3> model(table);
  const ftk::LocalFaultToleranceResult at =
      ftk::local_fault_tolerance_at<Task::planar, 3>(model, Eigen::Vector3d::Zero());
  EXPECT_FALSE(at.rel_manipulability.has_value());
  EXPECT_FALSE(at.post_failure_sigma_min.has_value());
  EXPECT_EQ(at.rho.size(), 0);
  EXPECT_TRUE(at.bound.has_value());
}

// r = 0 (n = m, full rank): ρ_i = 0 by the determinant formula (ⁱJ has rank m − 1), bound 0.
TEST(LocalFaultTolerance, NotRedundantIsZero) {
  std::mt19937_64 rng(41);
  ftk::LocalFaultTolerance<Task::position, 3> local(3);
  ASSERT_TRUE(local.compute_jacobian(random_matrix(3, 3, rng)));
  EXPECT_EQ(local.rho_min(), 0);
  EXPECT_EQ(local.post_failure_sigma_min(), 0);
  EXPECT_EQ(local.bound(), 0);
}

// Fixed sizes allocate nothing once constructed, the reduced SVDs included.
TEST(LocalFaultTolerance, FixedSizeAllocatesNothing) {
  std::mt19937_64 rng(51);
  const Eigen::Matrix<double, 6, 7> J = random_matrix(6, 7, rng);
  ftk::LocalFaultTolerance<Task::pose, 7> local(7);
  ftk::GramRho<Task::pose, 7> gram(7);
  AllocationWatch watch;
  const bool ok = local.compute_jacobian(J);
  const std::optional<double> g = gram(J);
  watch.stop();
  EXPECT_TRUE(ok);
  EXPECT_TRUE(g.has_value());
  EXPECT_EQ(watch.new_calls() + watch.eigen_allocations(), 0);
}

}  // namespace ftk_test
