// The singularity finder (eq. 16): it reaches σ_m ≈ 0, checked with an SVD of a Jacobian
// built independently, by finite differences of the reference forward kinematics
// (support/reference_kinematics.hpp).
#include "ftk/kinematics/singularity.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/random.hpp"
#include "support/baselines.hpp"
#include "support/reference_kinematics.hpp"

namespace ftk_test {

template <ftk::Task T, int N>
void drive_from_random_starts(const char* file, int rank, int expected_successes) {
  const ftk::DhTable table = baseline(file);
  const ftk::Model<N> model(table);
  ftk::SingularityOptions options;
  options.rank = rank;
  ftk::SingularityFinder<T, N> finder(model, options);
  ftk::Random rng(3);
  int ok = 0;
  for (int s = 0; s < 20; ++s) {
    Eigen::Matrix<double, N, 1> q = rng.configuration<N>(model.dof());
    const ftk::SingularityResult r = finder.drive(q);
    EXPECT_LE(r.iterations, options.max_iterations);
    if (!r.converged()) continue;
    ++ok;
    EXPECT_GE(r.rank_deficiency, rank);
    const Eigen::MatrixXd J = fd_geometric_jacobian(table, q).middleRows(
        ftk::TaskTraits<T>::first_row, ftk::TaskTraits<T>::m);
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
    // The differences (support/reference_kinematics.hpp) carry ~1e-11 of error; the finder's
    // own tolerance is 1e-10.
    EXPECT_LT(sigma[sigma.size() - rank] / sigma[0], 1e-7) << "start " << s;
  }
  EXPECT_GE(ok, expected_successes);
}

TEST(SingularityFinder, FourJointArmRank1) {
  drive_from_random_starts<ftk::Task::position, 4>("4dof.csv", 1, 18);
}
TEST(SingularityFinder, Pa10Rank1) {
  drive_from_random_starts<ftk::Task::pose, 7>("pa10.csv", 1, 18);
}
TEST(SingularityFinder, EightJointArmRank1) {
  drive_from_random_starts<ftk::Task::pose, 8>("8dof.csv", 1, 18);
}
TEST(SingularityFinder, Pa10Rank2) {
  drive_from_random_starts<ftk::Task::pose, 7>("pa10.csv", 2, 10);
}

TEST(SingularityFinder, AlreadySingularStartStaysPut) {
  const ftk::DhTable table = baseline("pa10.csv");
  const ftk::Model<7> model(table);
  ftk::SingularityFinder<ftk::Task::pose, 7> finder(model);
  Eigen::Matrix<double, 7, 1> q = table.configuration();
  const Eigen::Matrix<double, 7, 1> q0 = q;
  const ftk::SingularityResult r = finder.drive(q);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.rank_deficiency, 2);  // σ5 = σ6 = 0 (docs/theory.md §4, the PA-10's torus)
  EXPECT_EQ((q - q0).norm(), 0);
}

TEST(SingularityFinder, NanStartIsInvalidNotAHang) {
  const ftk::Model<4> model(baseline("4dof.csv"));
  ftk::SingularityFinder<ftk::Task::position, 4> finder(model);
  Eigen::Vector4d q = Eigen::Vector4d::Constant(std::nan(""));
  EXPECT_EQ(finder.drive(q).status, ftk::SingularityStatus::invalid);
}

TEST(SingularityFinder, ZeroLengthRobotDoesNotCrash) {
  ftk::DhTable t;
  t.rows.resize(4);  // every link of zero length: J_linear ≡ 0
  const ftk::Model<4> model(t);
  ftk::SingularityFinder<ftk::Task::position, 4> finder(model);
  Eigen::Vector4d q(0.1, 0.2, 0.3, 0.4);
  const ftk::SingularityResult r = finder.drive(q);
  EXPECT_TRUE(q.allFinite());
  EXPECT_FALSE(std::isnan(r.sigma_ratio));
}

}  // namespace ftk_test
