// Inverse kinematics (ik.hpp): targets that are known to be reachable (the tool pose of a random
// configuration) are reached to the tolerance, locked joints never move, and targets that cannot
// be reached (out of the workspace, or NaN) end within the iteration cap without NaN.
#include "ftk/kinematics/ik.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ftk/kinematics/jacobian_svd.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

using ftk::Task;

template <Task T>
double distance_to(const ftk::Model<>& model, const Eigen::VectorXd& q,
                   const Eigen::Isometry3d& x) {
  return ftk::task_distance<T>(tool_pose(model, q), x);
}

// From random starts to the pose of another random configuration: multistart IK reaches it to
// tolerance, and the solution's own forward kinematics (computed afresh) agrees.
template <Task T>
void reaches_random_targets(const char* file, int min_converged) {
  const ftk::Model<> model(baseline(file));
  const int n = model.dof();
  ftk::IkSolver<T> ik(model);
  ftk::Random rng(11);
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q_target = rng.configuration<Eigen::Dynamic>(n);
    const Eigen::Isometry3d x = tool_pose(model, q_target);
    Eigen::VectorXd q = rng.configuration<Eigen::Dynamic>(n);
    const Eigen::Matrix<bool, Eigen::Dynamic, 1> none =
        Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(n, false);
    const ftk::IkResult r = ik.solve_multistart(x, q, none, rng, 8);
    ASSERT_TRUE(q.allFinite());
    ASSERT_TRUE(std::isfinite(r.distance));
    EXPECT_LE(r.iterations, ik.options().max_iterations);
    if (!r.converged()) continue;
    ++converged;
    EXPECT_LE(distance_to<T>(model, q, x), 1e-10) << file << " trial " << trial;
    EXPECT_NEAR(r.distance, distance_to<T>(model, q, x), 1e-12);
  }
  EXPECT_GE(converged, min_converged) << file;
}

TEST(Ik, ReachesRandomPositionsOfTheFourJointArm) {
  reaches_random_targets<Task::position>("4dof.csv", 19);
}
TEST(Ik, ReachesRandomPosesOfThePa10) { reaches_random_targets<Task::pose>("pa10.csv", 19); }
TEST(Ik, ReachesRandomPosesOfTheEightJointArm) {
  reaches_random_targets<Task::pose>("8dof.csv", 19);
}

// A locked joint keeps its value exactly; the others still reach a target the locked arm can
// reach (the pose of a configuration with that joint at the locked value) wherever the locked
// arm is well conditioned there. (Locked near 0 or π, the PA-10's joint 2 makes joints 1 and 3
// nearly coaxial: the remaining six joints are then all but a 5-joint arm, and random starts
// rarely find the one narrow solution.)
TEST(Ik, LockedJointsNeverMove) {
  const ftk::Model<> model(baseline("pa10.csv"));
  const int n = model.dof();
  ftk::IkSolver<Task::pose> ik(model);
  ftk::Random rng(12);
  int well_conditioned = 0;
  for (int c = 0; c < 3 * n; ++c) {
    const int locked_joint = c % n;
    Eigen::VectorXd q_target = rng.configuration<Eigen::Dynamic>(n);
    Eigen::VectorXd q = rng.configuration<Eigen::Dynamic>(n);
    q[locked_joint] = q_target[locked_joint];
    const double kept = q[locked_joint];
    Eigen::Matrix<bool, Eigen::Dynamic, 1> locked =
        Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(n, false);
    locked[locked_joint] = true;
    const Eigen::Isometry3d x = tool_pose(model, q_target);
    const ftk::IkResult r = ik.solve_multistart(x, q, locked, rng, 16);
    EXPECT_EQ(q[locked_joint], kept) << "joint " << locked_joint + 1;
    ftk::Data<> data(model);
    ftk::compute_kinematics(model, data, q_target);
    ftk::JacobianSvd<Task::pose> svd(n);
    svd.compute(data, locked);
    if (svd.condition_number() > 100) continue;
    ++well_conditioned;
    EXPECT_TRUE(r.converged()) << "joint " << locked_joint + 1 << " locked at " << kept
                               << " rad: distance " << r.distance << ", condition number "
                               << svd.condition_number();
  }
  EXPECT_GE(well_conditioned, n);
}

// Out of reach: the 4-joint arm's links sum to < 6 m, so a point 100 m away is unreachable. The
// solver stops within its cap, reports a finite distance of about 100 m, and q stays finite.
TEST(Ik, UnreachableTargetEndsWithinTheCap) {
  const ftk::Model<4> model(baseline("4dof.csv"));
  ftk::IkSolver<Task::position, 4> ik(model);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(100, 0, 0);
  Vec<4> q = Vec<4>::Zero();
  const ftk::IkResult r = ik.solve(far, q);
  EXPECT_FALSE(r.converged());
  EXPECT_LE(r.iterations, ik.options().max_iterations);
  EXPECT_TRUE(q.allFinite());
  EXPECT_GT(r.distance, 90);
  EXPECT_LT(r.distance, 100);
}

TEST(Ik, NanTargetIsNotConvergedAndLeavesNoNan) {
  const ftk::Model<4> model(baseline("4dof.csv"));
  ftk::IkSolver<Task::position, 4> ik(model);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation() = Eigen::Vector3d(std::nan(""), 0, 0);
  Vec<4> q = Vec<4>::Constant(0.3);
  const ftk::IkResult r = ik.solve(bad, q);
  EXPECT_FALSE(r.converged());
  EXPECT_LE(r.iterations, ik.options().max_iterations);
  EXPECT_TRUE(q.allFinite());
}

}  // namespace ftk_test
