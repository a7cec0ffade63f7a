// The pieces of the locked-joint sweep (ftk/measure/locked/), each on its own: the grid against
// its closed-form geometry, the locked IK, the seeds and the multi-start fallback against the
// closed-form solutions of a planar 3-link arm.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

#include "ftk/measure/locked/locked_ik.hpp"
#include "ftk/measure/locked/seeds.hpp"
#include "ftk/measure/locked/sweep_grid.hpp"
#include "ftk/random.hpp"
#include "support/eigen_near.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::kPi;
using ftk::kTwoPi;
using ftk::Task;
using Vec3 = Eigen::Vector3d;
using LockedIk = ftk::locked::LockedIk<Task::planar, 3>;

constexpr double kL1 = 1.0, kL2 = 0.8, kL3 = 0.5, kR = 1.2;  // links; the target (kR, 0)

ftk::DhTable arm() { return planar_three_link(kL1, kL2, kL3); }

Eigen::Isometry3d target() {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << kR, 0, 0;
  return x_d;
}

// The tool in closed form: Σ l_k (cos φ_k, sin φ_k), φ_k = θ_1 + … + θ_k.
Eigen::Vector2d tool(const Vec3& q) {
  const double p1 = q[0], p2 = p1 + q[1], p3 = p2 + q[2];
  return {kL1 * std::cos(p1) + kL2 * std::cos(p2) + kL3 * std::cos(p3),
          kL1 * std::sin(p1) + kL2 * std::sin(p2) + kL3 * std::sin(p3)};
}

// The solution with θ1 = phi (elbow up): the 2-link sub-problem from the elbow, in closed form.
Vec3 solution(double phi) {
  const Eigen::Vector2d d =
      Eigen::Vector2d(kR, 0) - kL1 * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  const double t3 = std::acos((d.squaredNorm() - kL2 * kL2 - kL3 * kL3) / (2 * kL2 * kL3));
  const double t2 =
      std::atan2(d.y(), d.x()) - std::atan2(kL3 * std::sin(t3), kL2 + kL3 * std::cos(t3)) - phi;
  return {phi, t2, t3};
}

// θ1 reaches the target iff the elbow lies within [l2 − l3, l2 + l3] of it:
// r² + l1² − 2 r l1 cos θ1 ∈ [(l2 − l3)², (l2 + l3)²], i.e. |θ1| ∈ [0.2048, 1.2532] here.
bool reachable(double phi) {
  const double d2 = kR * kR + kL1 * kL1 - 2 * kR * kL1 * std::cos(phi);
  return d2 >= (kL2 - kL3) * (kL2 - kL3) && d2 <= (kL2 + kL3) * (kL2 + kL3);
}

// --- SweepGrid -------------------------------------------------------------------------------

TEST(SweepGrid, GeometryOfTheGrid) {
  const ftk::locked::SweepGrid<3> grid(ftk::deg_to_rad(1.0), 3);
  EXPECT_EQ(grid.size(), 360);
  EXPECT_DOUBLE_EQ(grid.delta(), kTwoPi / 360);
  EXPECT_EQ(grid.phi(0), -kPi);
  EXPECT_NEAR(grid.phi(360), kPi, 1e-14);
  EXPECT_NEAR(grid.phi(180), 0, 1e-14);
  EXPECT_EQ(grid.wrap_index(-1), 359);
  EXPECT_EQ(grid.wrap_index(360), 0);
  EXPECT_EQ(grid.wrap_index(725), 5);
  EXPECT_EQ(grid.edge_of(-kPi), 0);
  EXPECT_EQ(grid.edge_of(ftk::deg_to_rad(0.5)), 180);   // [0°, 1°]
  EXPECT_EQ(grid.edge_of(ftk::deg_to_rad(-0.5)), 179);  // [-1°, 0°]
  EXPECT_EQ(grid.edge_of(kPi - 1e-12), 359);
  // The step is clamped to [1e-5, π/4] and rounded to a whole number of points.
  EXPECT_EQ(ftk::locked::SweepGrid<3>(10.0, 3).size(), 8);
  EXPECT_EQ(ftk::locked::SweepGrid<3>(0.7, 3).size(), 9);  // ⌈2π / 0.7⌉ = ⌈8.98⌉
  EXPECT_EQ(ftk::locked::SweepGrid<3>(kTwoPi / 100, 3).size(), 100);  // exact: no extra point
}

TEST(SweepGrid, EdgesArePassedOncePerDirectionAndNotOnceCovered) {
  ftk::locked::SweepGrid<3> grid(ftk::deg_to_rad(10.0), 3);
  EXPECT_TRUE(grid.try_edge(4, +1));
  EXPECT_FALSE(grid.try_edge(4, +1));
  EXPECT_TRUE(grid.try_edge(4, -1));
  EXPECT_TRUE(grid.try_edge(5, +1));
  grid.cover(6);
  EXPECT_TRUE(grid.covered(6));
  EXPECT_FALSE(grid.try_edge(6, +1));
  EXPECT_FALSE(grid.try_edge(6, -1));
  grid.clear();
  EXPECT_FALSE(grid.covered(6));
  EXPECT_TRUE(grid.try_edge(4, +1));
}

TEST(SweepGrid, AReachablePointKeepsAWrappedSolutionAtExactlyItsAngle) {
  ftk::locked::SweepGrid<3> grid(ftk::deg_to_rad(10.0), 3);
  EXPECT_EQ(grid.reach(3), ftk::locked::Reach::unknown);
  Vec3 q(grid.phi(3) + kTwoPi + 1e-9, 4.0, -7.0);
  grid.mark_reachable(3, q, 0);
  EXPECT_EQ(grid.reach(3), ftk::locked::Reach::reachable);
  EXPECT_EQ(grid.solution(3)[0], ftk::wrap_angle(grid.phi(3)));
  EXPECT_NEAR(grid.solution(3)[1], 4.0 - kTwoPi, 1e-14);
  EXPECT_NEAR(grid.solution(3)[2], -7.0 + kTwoPi, 1e-14);
  EXPECT_EIGEN_NEAR(q, grid.solution(3), 0);  // q is wrapped in place too
  grid.mark_failed(4);
  EXPECT_EQ(grid.reach(4), ftk::locked::Reach::failed);
}

TEST(LockedAngles, WrappedDistanceIsTheLargestJointDifferenceOnTheCircle) {
  EXPECT_NEAR(ftk::locked::wrapped_distance<3>(Vec3(kPi - 0.1, 0, 1), Vec3(-kPi + 0.1, 0.05, 1)),
              0.2, 1e-12);
  Vec3 q(3 * kPi, -kPi - 0.5, 0.25);
  ftk::locked::wrap<3>(q);
  EXPECT_EIGEN_NEAR(q, Vec3(-kPi, kPi - 0.5, 0.25), 1e-12);
}

// --- LockedIk --------------------------------------------------------------------------------

TEST(LockedIk, SolvesWithTheLockedJointExactlyAtItsAngle) {
  const ftk::Model<3> model(arm());
  const ftk::LockedJointOptions options;
  LockedIk ik(model, target(), options);
  ik.lock(0);
  EXPECT_EQ(ik.joint(), 0);
  ASSERT_TRUE(reachable(0.75));
  Vec3 q = solution(0.7);
  ASSERT_TRUE(ik.solve_at(q, 0.75).converged());
  EXPECT_EQ(q[0], 0.75);
  EXPECT_LT((tool(q) - Eigen::Vector2d(kR, 0)).norm(), 1e-10);
  // Beyond the band of θ1 there is no solution.
  ASSERT_FALSE(reachable(0.1));
  q = solution(0.7);
  EXPECT_FALSE(ik.solve_at(q, 0.1).converged());
  EXPECT_EQ(q[0], 0.1);
  EXPECT_EQ(ik.solves(), 2);
}

TEST(LockedIk, ASolutionOutsideTheLimitsIsNoSolution) {
  ftk::DhTable table = arm();
  table.rows[2].lower = -0.5;  // the elbow-up solutions have θ3 ≈ 1.5..2.6: outside
  table.rows[2].upper = 0.5;
  const ftk::Model<3> model(table);
  ftk::LockedJointOptions options;
  options.limits = true;
  LockedIk ik(model, target(), options);
  ik.lock(0);
  Vec3 q = solution(0.7);
  EXPECT_FALSE(ik.solve_at(q, 0.75).converged());
  options.limits = false;
  LockedIk unlimited(model, target(), options);
  unlimited.lock(0);
  q = solution(0.7);
  EXPECT_TRUE(unlimited.solve_at(q, 0.75).converged());
}

TEST(LockedIk, TheBudgetStopsItAndSaysWhy) {
  const ftk::Model<3> model(arm());
  ftk::LockedJointOptions options;
  options.max_solves = 3;
  LockedIk ik(model, target(), options);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(ik.aborted());
    Vec3 q = solution(0.7);
    ik.solve(q);
  }
  EXPECT_TRUE(ik.aborted());
  EXPECT_EQ(ik.abort_status(), ftk::LockedJointStatus::budget);
  options.max_solves = 100;
  options.time_limit = 1e-12;
  LockedIk timed(model, target(), options);
  Vec3 q = solution(0.7);
  timed.solve(q);
  EXPECT_TRUE(timed.aborted());
  EXPECT_EQ(timed.abort_status(), ftk::LockedJointStatus::time_limit);
}

// --- Seeds and multi-start -------------------------------------------------------------------

TEST(LockedSeeds, KeepsDistinctPolishedSolutionsOnly) {
  const ftk::Model<3> model(arm());
  ftk::LockedJointOptions options;
  options.seed_search = 0;
  LockedIk ik(model, target(), options);
  const Vec3 s = solution(0.7);
  const Vec3 nan(std::nan(""), 0, 0);
  const std::vector<Vec3> seeds = ftk::locked::collect_seeds<Task::planar, 3>(
      ik, {s, s + Vec3(kTwoPi, 0, -kTwoPi), nan, solution(-0.9)}, options, 3);
  ASSERT_EQ(seeds.size(), 2u);  // s and its 2π shift are one; NaN is none
  EXPECT_NEAR(ftk::locked::wrapped_distance<3>(seeds[0], s), 0, 1e-9);
  EXPECT_NEAR(seeds[1][0], -0.9, 1e-9);
  for (const Vec3& q : seeds) {
    EXPECT_LT((tool(q) - Eigen::Vector2d(kR, 0)).norm(), 1e-6);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(q[i] >= -kPi && q[i] < kPi);
  }
  // An unreachable target: no seed from anywhere.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3, 0, 0;
  options.seed_search = 8;
  LockedIk ik_far(model, far, options);
  const auto none = ftk::locked::collect_seeds<Task::planar, 3>(ik_far, {s}, options, 3);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(ik_far.solves(), 9);
}

TEST(LockedSeeds, MultistartFindsASolutionWhereOneExistsOnly) {
  const ftk::Model<3> model(arm());
  ftk::LockedJointOptions options;
  LockedIk ik(model, target(), options);
  ik.lock(0);
  const std::vector<Vec3> seeds = {solution(0.3), solution(-1.0)};
  std::vector<std::pair<double, std::size_t>> order;
  ftk::Random rng(5);
  Vec3 q;
  for (const double at : {-1.2, -0.5, 0.25, 1.1}) {
    ASSERT_TRUE(reachable(at));
    ASSERT_TRUE(ftk::locked::multistart_at(ik, seeds, at, options, 3, rng, order, q)) << at;
    EXPECT_EQ(q[0], at);
    EXPECT_LT((tool(q) - Eigen::Vector2d(kR, 0)).norm(), 1e-10);
  }
  const long before = ik.solves();
  ASSERT_FALSE(reachable(2.0));
  EXPECT_FALSE(ftk::locked::multistart_at(ik, seeds, 2.0, options, 3, rng, order, q));
  // Every seed (2 of the 8 allowed), then every random start.
  EXPECT_EQ(ik.solves() - before, 2 + options.multistart);
}

}  // namespace ftk_test
