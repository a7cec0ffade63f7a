// JacobianSvd (jacobian_svd.hpp): null space, projector, damped least squares, condition
// number, the PA-10's rank-2 singularity, and that the kinematics and SVD never allocate for
// fixed sizes. JacobianGram (jacobian_gram.hpp), the SVD-free path of well-conditioned points:
// the same σ, steps, null vectors and singular vectors as the SVD, its criterion against the
// closed-form singular values of the planar two-link arm, and that it never allocates.
// Allocations are counted by support/count_allocations.hpp, which must come first.
// clang-format off
#include "support/count_allocations.hpp"
// clang-format on

#include "ftk/kinematics/jacobian_svd.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/damped_qr.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_derivatives.hpp"
#include "ftk/kinematics/jacobian_gram.hpp"
#include "support/eigen_near.hpp"
#include "support/random_robot.hpp"
#include "support/reference_kinematics.hpp"
#include "support/robot_sweep.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::Task;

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

// ---- JacobianGram: the SVD-free path --------------------------------------------------------

template <Task T>
void check_gram_against_svd(int n, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  Rng rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(std::string(ftk::to_string(T)) + ", n = " + std::to_string(n) + ", trial " +
                 std::to_string(trial));
    GenericRobot<T> robot(rng, n);
    ftk::JacobianGram<T> gram(n);
    gram.compute(robot.data);
    const auto& sigma = robot.svd.sigma();
    ASSERT_TRUE(gram.well_conditioned(1e-3)) << "a generic random arm: pick another seed";
    for (int j = 0; j < m; ++j) EXPECT_NEAR(gram.sigma(j), sigma[j], 1e-12 * sigma[0]) << j;
    EXPECT_NEAR(gram.condition_number(), robot.svd.condition_number(),
                1e-11 * robot.svd.condition_number());
    // The damped step, with nothing and with one joint locked.
    Eigen::VectorXd e(m);
    for (int i = 0; i < m; ++i) e[i] = uniform(rng, -1, 1);
    for (const double mu : {1e-3 * sigma[0], 0.3 * sigma[0]}) {
      Eigen::VectorXd by_gram(n), by_svd(n);
      ASSERT_TRUE(gram.dls_solve(e, mu, by_gram));
      robot.svd.dls_solve(e, mu, by_svd);
      EXPECT_EIGEN_NEAR(by_gram, by_svd, 1e-11 * by_svd.norm());
    }
    Eigen::Matrix<bool, Eigen::Dynamic, 1> locked =
        Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(n, false);
    locked[trial % n] = true;
    ftk::JacobianSvd<T> svd_locked(n);
    svd_locked.compute(robot.data, locked);
    ftk::JacobianGram<T> gram_locked(n);
    gram_locked.compute(robot.data, locked);
    Eigen::VectorXd by_gram(n), by_svd(n);
    ASSERT_TRUE(gram_locked.dls_solve(e, 1e-2 * sigma[0], by_gram));
    svd_locked.dls_solve(e, 1e-2 * sigma[0], by_svd);
    EXPECT_EQ(by_gram[trial % n], 0.0);  // a locked joint does not move at all
    EXPECT_EIGEN_NEAR(by_gram, by_svd, 1e-11 * by_svd.norm());
    // The smallest singular value's vectors, up to a common sign.
    Eigen::Matrix<double, m, 1> u;
    Eigen::VectorXd v(n);
    gram.sigma_min_vectors(u, v);
    EXPECT_NEAR(u.dot(robot.J * v), sigma[m - 1], 1e-12 * sigma[0]);
    const double sign = u.dot(robot.svd.U().col(m - 1)) < 0 ? -1.0 : 1.0;
    EXPECT_EIGEN_NEAR(u, sign * robot.svd.U().col(m - 1), 1e-10);
    EXPECT_EIGEN_NEAR(v, sign * robot.svd.V().col(m - 1), 1e-10);
    // Redundancy 1: the projection of a vector onto the null space is ± the SVD's null vector.
    if (n == m + 1) {
      Eigen::VectorXd t = robot.svd.null_vector(0) + 0.3 * Eigen::VectorXd::Ones(n);
      t.normalize();
      Eigen::VectorXd p(n);
      ASSERT_TRUE(gram.project_null(t, p));
      EXPECT_GT(p.dot(t), 0);
      p.normalize();
      const Eigen::VectorXd v0 = robot.svd.null_vector(0);
      EXPECT_EIGEN_NEAR(p, (v0.dot(t) < 0 ? -1.0 : 1.0) * v0, 1e-12);
    }
  }
}

TEST(JacobianGram, MatchesTheSvdForEveryTask) {
  check_gram_against_svd<Task::pose>(7, 90);
  check_gram_against_svd<Task::pose>(8, 91);
  check_gram_against_svd<Task::position>(4, 92);
  check_gram_against_svd<Task::position>(6, 93);
  check_gram_against_svd<Task::orientation>(4, 94);
  check_gram_against_svd<Task::planar>(3, 95);
}

// The planar two-link arm with unit links at θ = (0, δ): σ_1² + σ_2² = tr(J Jᵀ) = 3 + 2 cos δ and
// σ_1 σ_2 = |det J| = |sin δ|, so its singular values are known in closed form at every distance
// from the stretched-out singularity. well_conditioned() must agree with them on both sides of
// its threshold, with and without damping, and σ from J Jᵀ must be exact where it says so.
TEST(JacobianGram, CriterionAgreesWithTheClosedFormOfThePlanarTwoLink) {
  const ftk::DhTable table = planar_two_link(1, 1);
  const ftk::ModelX model(table);
  ftk::DataX data(model);
  ftk::JacobianGram<Task::planar> gram(2);
  int checked = 0;
  for (double delta = 1e-7; delta < 3; delta *= 1.37) {
    Eigen::VectorXd q(2);
    q << 0.0, delta;
    ftk::compute_kinematics(model, data, q);
    gram.compute(data);
    const double S = 3 + 2 * std::cos(delta), P = std::abs(std::sin(delta));
    const double l2 = 2 * P * P / (S + std::sqrt(S * S - 4 * P * P));  // σ_2², without cancellation
    const double l1 = S - l2;
    for (const double min_ratio : {1e-3, 1e-2}) {
      for (const double mu : {0.0, 1e-4, 3e-3}) {
        const double ratio2 = (l2 + mu * mu) / (l1 + mu * mu);
        const double margin = std::abs(ratio2 / (min_ratio * min_ratio) - 1);
        if (margin < 1e-6) continue;  // too close to the threshold to tell by rounding
        EXPECT_EQ(gram.well_conditioned(min_ratio, mu), ratio2 >= min_ratio * min_ratio)
            << "delta " << delta << ", ratio " << std::sqrt(ratio2) << ", mu " << mu;
        ++checked;
        // The bounded solve (the IK's, without eigenvalues) accepts only what the closed form
        // calls conditioned, always accepts a ratio m² = 4 times above the threshold, and then
        // agrees with the SVD's step.
        if (mu > 0) {
          ftk::JacobianGram<Task::planar> bounded(2);
          bounded.compute_matrix(data);
          Eigen::Vector2d e(0.3, -0.7);
          Eigen::VectorXd by_gram(2), by_svd(2);
          const bool solved = bounded.dls_solve_bounded(e, mu, min_ratio, by_gram);
          if (solved) {
            EXPECT_GE(ratio2, min_ratio * min_ratio) << delta;
          }
          if (ratio2 > 4.01 * min_ratio * min_ratio) {
            EXPECT_TRUE(solved) << delta;
          }
          if (solved) {
            ftk::JacobianSvd<Task::planar> svd(2);
            svd.compute(data);
            svd.dls_solve(e, mu, by_svd);
            EXPECT_LT((by_gram - by_svd).norm(), 1e-9 * by_svd.norm()) << delta << " " << mu;
          }
          EXPECT_NEAR(bounded.trace(), l1 + l2, 1e-14 * (l1 + l2));
        }
      }
      // The bounds never contradict the closed form, and decide wherever the ratio is further
      // than a factor m² = 4 from the threshold.
      {
        const double r2 = min_ratio * min_ratio, ratio2 = l2 / l1;
        ftk::JacobianGram<Task::planar> bounds(2);
        bounds.compute_matrix(data);
        const int side = bounds.compare_ratio_squared(r2);
        if (side < 0) {
          EXPECT_LT(ratio2, r2) << delta;
        }
        if (side > 0) {
          EXPECT_GE(ratio2, r2) << delta;
        }
        if (ratio2 < r2 / 4.01) {
          EXPECT_EQ(side, -1) << delta;
        }
        if (ratio2 > r2 * 4.01) {
          EXPECT_EQ(side, 1) << delta;
        }
      }
      if (gram.well_conditioned(min_ratio)) {
        EXPECT_NEAR(gram.sigma_max(), std::sqrt(l1), 1e-14 * std::sqrt(l1));
        EXPECT_NEAR(gram.sigma_min(), std::sqrt(l2), 1e-11 * std::sqrt(l2)) << delta;
      }
    }
  }
  EXPECT_GT(checked, 200);
  // Stretched out exactly: σ_2 = 0, never well conditioned without damping.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  ftk::compute_kinematics(model, data, q);
  gram.compute(data);
  EXPECT_FALSE(gram.well_conditioned(1e-8));
  EXPECT_TRUE(gram.well_conditioned(1e-3, 0.1));
  gram.compute_matrix(data);
  EXPECT_EQ(gram.compare_ratio_squared(1e-20), -1);  // not positive definite: below anything
}

// ---- DampedQr: the damped step where J is nearly singular --------------------------------------

// The QR step against the SVD's (both to ~ε·σ_1/√(σ_m² + μ²) relative), on random arms with and
// without a locked joint, for dampings down to 1e-9·σ_1.
template <Task T>
void check_damped_qr_against_svd(int n, std::uint64_t seed) {
  constexpr int m = ftk::TaskTraits<T>::m;
  Rng rng(seed);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(std::string(ftk::to_string(T)) + ", n = " + std::to_string(n) + ", trial " +
                 std::to_string(trial));
    GenericRobot<T> robot(rng, n);
    Eigen::Matrix<bool, Eigen::Dynamic, 1> locked =
        Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(n, false);
    if (trial % 2 == 1) locked[trial % n] = true;
    ftk::JacobianSvd<T> svd(n);
    svd.compute(robot.data, locked);
    ftk::DampedQr<T> qr(n);
    qr.factor(robot.data, locked);
    Eigen::Matrix<double, m, 1> e;
    for (int i = 0; i < m; ++i) e[i] = uniform(rng, -1, 1);
    const double s1 = svd.sigma()[0], sm = svd.sigma()[svd.rank_capacity() - 1];
    for (const double mu : {0.3 * s1, 1e-3 * s1, 1e-6 * s1, 1e-9 * s1}) {
      Eigen::VectorXd by_qr(n), by_svd(n);
      qr.solve(e, mu, by_qr);
      svd.dls_solve(e, mu, by_svd);
      EXPECT_EIGEN_NEAR(by_qr, by_svd, 1e-13 * s1 / std::hypot(sm, mu) * by_svd.norm());
    }
  }
}

TEST(DampedQr, MatchesTheSvdForEveryTask) {
  check_damped_qr_against_svd<Task::pose>(7, 190);
  check_damped_qr_against_svd<Task::pose>(8, 191);
  check_damped_qr_against_svd<Task::position>(4, 192);
  check_damped_qr_against_svd<Task::orientation>(4, 194);
  check_damped_qr_against_svd<Task::planar>(3, 195);
}

// The planar two-link arm with unit links at θ = (0, δ), whose singular values are known in
// closed form (σ_1² + σ_2² = 3 + 2 cos δ, σ_1 σ_2 = |sin δ|): the step Σ σ_j/(σ_j² + μ²) v_j u_jᵀ e
// from them, close to the stretched-out singularity and with little damping, where the Cholesky
// solve of J Jᵀ + μ²I would keep no digit.
TEST(DampedQr, AgreesWithTheClosedFormOfThePlanarTwoLink) {
  const ftk::DhTable table = planar_two_link(1, 1);
  const ftk::ModelX model(table);
  ftk::DataX data(model);
  ftk::DampedQr<Task::planar> qr(2);
  const Eigen::Matrix<bool, Eigen::Dynamic, 1> none =
      Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(2, false);
  for (const double delta : {1e-1, 1e-4, 1e-7}) {
    Eigen::VectorXd q(2);
    q << 0.0, delta;
    ftk::compute_kinematics(model, data, q);
    qr.factor(data, none);
    const Eigen::Matrix2d J = ftk::task_jacobian<Task::planar>(data);
    // U, V from the closed-form σ: v_j is the eigenvector of JᵀJ for σ_j², u_j = J v_j / σ_j.
    const double S = 3 + 2 * std::cos(delta), P = std::abs(std::sin(delta));
    const double l2 = 2 * P * P / (S + std::sqrt(S * S - 4 * P * P)), l1 = S - l2;
    const Eigen::Matrix2d JtJ = J.transpose() * J;
    for (const double mu : {1e-2, 1e-6, 1e-9}) {
      const Eigen::Vector2d e(0.3, -0.7);
      Eigen::Vector2d expected = Eigen::Vector2d::Zero();
      for (const double l : {l1, l2}) {
        // (JᵀJ − l I) v = 0: v ⊥ the first row of JᵀJ − l I (or its second, if that is larger)
        const Eigen::Matrix2d M = JtJ - l * Eigen::Matrix2d::Identity();
        const Eigen::Vector2d r = M.row(0).norm() > M.row(1).norm() ? Eigen::Vector2d(M.row(0))
                                                                    : Eigen::Vector2d(M.row(1));
        const Eigen::Vector2d v = Eigen::Vector2d(-r[1], r[0]).normalized();
        const double s = std::sqrt(l);
        const Eigen::Vector2d u = J * v / s;
        expected += s / (l + mu * mu) * u.dot(e) * v;
      }
      Eigen::VectorXd step(2);
      qr.solve(e, mu, step);
      const double accuracy = 1e-13 * std::sqrt(l1) / std::hypot(std::sqrt(l2), mu);
      EXPECT_EIGEN_NEAR(step, expected, accuracy * expected.norm())
          << "delta " << delta << ", mu " << mu;
    }
  }
}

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
// step. So does DampedQr's HouseholderQR. So the dynamic check leaves svd.compute() and the QR
// step outside the watch.
template <Task T, int N>
void expect_no_allocation(const ftk::DhTable& table, Rng& rng) {
  constexpr int m = ftk::TaskTraits<T>::m;
  constexpr bool kFixed = N != Eigen::Dynamic;
  const int n = table.dof();
  const ftk::Model<N> model(table);
  ftk::Data<N> data(model);
  ftk::JacobianSvd<T, N> svd(n);
  ftk::JacobianGram<T, N> gram(n);
  ftk::DampedQr<T, N> qr(n);
  const Eigen::Matrix<bool, N, 1> unlocked = Eigen::Matrix<bool, N, 1>::Constant(n, false);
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
    qr.factor(data, unlocked);
    qr.solve(e, 1e-6, out);
    sink += out.sum();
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
    gram.compute(data);
    sink += gram.condition_number() + gram.sigma_max() + (gram.well_conditioned(1e-3) ? 1 : 0);
    if (gram.dls_solve(e, 0.05, out)) sink += out.sum();
    if (gram.project_null(grad, out)) sink += out.sum();
    if (n > m && gram.sigma_min() > 0) {
      Eigen::Matrix<double, m, 1> u;
      gram.sigma_min_vectors(u, out);
      sink += u.sum() + out.sum();
    }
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
