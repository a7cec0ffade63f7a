// Two-failure measure (docs/theory.md §6.3) against a closed form on planar 4-joint arms (task
// planar, r = 2), and its determinism across threads, r < 2, budgets, the stop flag and limits.
//
// Closed form. Standard DH with every α = 0 and d = 0: frame k is reached by the planar
// transforms Rot(θ_k + offset_k)·Trans(a_k, 0), and joint k turns about the point O_k (O_0 the
// base, O_n the tool point). With joints i and j locked, the free joints p < q turn about O_p
// and O_q; everything before p is locked, so O_p is fixed, and the locked joints between p and
// q and after q make the links O_p→O_q and O_q→O_n rigid, of lengths l1 = |O_q − O_p| and
// l2 = |O_n − O_q| (independent of the free angles). The target x is reachable iff
// |l1 − l2| ≤ |x − O_p| ≤ l1 + l2. The test computes these points by composing the transforms
// itself (free angles at 0), with no ftk code.
#include "ftk/measure/two_failures.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/random.hpp"
#include "support/planar_arm.hpp"

namespace ftk_test {

using namespace ftk;  // the library's names unqualified

Eigen::Isometry3d planar_point(Point x) {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << x.real(), x.imag(), 0;
  return x_d;
}

/// A coarse grid (cheap under ASan) with cold starts at every other angle, as the default 15°
/// lattice has them on finer grids.
TwoFailureOptions grid_options(double step_deg) {
  TwoFailureOptions o;
  o.step = deg_to_rad(step_deg);
  o.multistart_spacing = deg_to_rad(2 * step_deg);
  o.record_cells = true;
  return o;
}

/// Every pair's grid against the closed form, cell for cell, except cells within `tol` of the
/// boundary; returns the number of cells compared.
long expect_closed_form(const PlanarArm& arm, const TwoFailureResult& r, Point x,
                        double tol = 1e-3) {
  const int K = r.grid;
  const double delta = kTwoPi / K;
  long compared = 0, skipped = 0;
  EXPECT_EQ(r.pairs.size(), 6u);
  double sum = 0;
  for (const PairArea& p : r.pairs) {
    EXPECT_EQ(static_cast<long>(p.cells_found.size()), static_cast<long>(K) * K);
    EXPECT_EQ(p.cells, static_cast<long>(K) * K);
    long reachable = 0, mismatches = 0;
    for (int a = 0; a < K && !p.cells_found.empty(); ++a)
      for (int b = 0; b < K; ++b) {
        const double m = arm.margin(p.i, p.j, -kPi + a * delta, -kPi + b * delta, x);
        const bool found = p.cells_found[a * K + b].reachable;
        reachable += found;
        if (std::abs(m) < tol) {
          ++skipped;
          continue;
        }
        ++compared;
        if (found != (m > 0) && ++mismatches <= 3)
          ADD_FAILURE() << "pair (" << p.i + 1 << "," << p.j + 1 << ") cell (" << a << "," << b
                        << "): closed-form margin " << m << ", measure says "
                        << (found ? "reachable" : "unreachable");
      }
    EXPECT_EQ(mismatches, 0) << "pair (" << p.i + 1 << "," << p.j + 1 << ")";
    EXPECT_EQ(p.reachable, reachable);
    EXPECT_DOUBLE_EQ(p.fraction, static_cast<double>(reachable) / (static_cast<double>(K) * K));
    sum += p.fraction;
  }
  EXPECT_NEAR(r.mean, sum / 6, 1e-15);
  EXPECT_LT(skipped, compared / 20 + 1)
      << "too many cells on the boundary for the test to say much";
  return compared;
}

PlanarArm random_arm(Random& rng) {
  PlanarArm arm;
  for (int k = 0; k < 4; ++k) {
    arm.a.push_back(rng.uniform(0.3, 1.0));
    arm.offset.push_back(rng.uniform(-kPi, kPi));
  }
  return arm;
}

TEST(TwoFailures, RandomPlanarArmsMatchTheClosedForm) {
  Random rng(2026);
  for (int c = 0; c < 3; ++c) {
    const PlanarArm arm = random_arm(rng);
    const Model<> model(arm.table());
    // A reachable target: the tool point of a random configuration, whose angles seed.
    Eigen::VectorXd q0(4);
    for (int k = 0; k < 4; ++k) q0[k] = rng.uniform(-kPi, kPi);
    const Point x = arm.origins({q0[0], q0[1], q0[2], q0[3]}).back();
    const TwoFailureResult r = two_failure_measure<Task::planar>(model, q0, grid_options(15));
    SCOPED_TRACE("arm " + std::to_string(c));
    ASSERT_EQ(r.status, TwoFailureStatus::complete);
    EXPECT_EQ(r.redundancy, 2);
    EXPECT_EQ(r.grid, 24);
    EXPECT_GT(expect_closed_form(arm, r, x), 6 * 24 * 24 * 9 / 10);
    ASSERT_GE(r.worst, 0);
    for (const PairArea& p : r.pairs) EXPECT_LE(r.pairs[r.worst].fraction, p.fraction);
  }
}

// Near the outer edge of the workspace only configurations close to stretched reach the target:
// most locked pairs lose it.
TEST(TwoFailures, TargetNearTheEdgeOfTheWorkspace) {
  const PlanarArm arm{{0.7, 0.5, 0.6, 0.4}, {0.3, -0.2, 0.1, 0.4}};
  const Model<> model(arm.table());
  const Eigen::VectorXd q0 = (Eigen::VectorXd(4) << 0.2, 0.25, -0.3, 0.2).finished();
  const Point x = arm.origins({q0[0], q0[1], q0[2], q0[3]}).back();
  const TwoFailureResult r = two_failure_measure<Task::planar>(model, q0, grid_options(15));
  ASSERT_EQ(r.status, TwoFailureStatus::complete);
  expect_closed_form(arm, r, x);
  EXPECT_LT(r.mean, 0.25);
  EXPECT_GT(r.mean, 0);
}

// Links (0.1, 0.1, 1, 1) and a target 0.92 from the base: with joints 1 and 2 locked joint 3
// sits within 0.2 of the base, and links 3–4 (1, 1) reach every point within 2 of it, at a
// margin of 0.7 or more — that pair's fraction is exactly 1.
TEST(TwoFailures, AFullySurvivablePairHasFractionOne) {
  const PlanarArm arm{{0.1, 0.1, 1.0, 1.0}, {0, 0, 0, 0}};
  const Model<> model(arm.table());
  const Eigen::VectorXd q0 = (Eigen::VectorXd(4) << 0, 0, kPi / 3, 2 * kPi / 3).finished();
  const Point x = arm.origins({q0[0], q0[1], q0[2], q0[3]}).back();
  ASSERT_NEAR(std::abs(x), std::sqrt(0.09 + 0.75), 1e-12);
  const TwoFailureResult r = two_failure_measure<Task::planar>(model, q0, grid_options(15));
  ASSERT_EQ(r.status, TwoFailureStatus::complete);
  expect_closed_form(arm, r, x);
  EXPECT_EQ(r.pairs[0].i, 0);
  EXPECT_EQ(r.pairs[0].j, 1);
  EXPECT_EQ(r.pairs[0].fraction, 1.0);
  EXPECT_LT(r.mean, 1.0);
}

TEST(TwoFailures, UnreachableTargetHasNoSeedAndFractionZero) {
  const PlanarArm arm{{0.5, 0.5, 0.5, 0.5}, {0, 0, 0, 0}};
  const Model<> model(arm.table());
  TwoFailureOptions o = grid_options(15);
  o.seed_search = 8;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(4);
  const TwoFailureResult r =
      two_failure_measure<Task::planar>(model, planar_point({2.5, 0.0}), {q0}, o);
  EXPECT_EQ(r.status, TwoFailureStatus::no_solution);
  EXPECT_EQ(r.mean, 0);
  ASSERT_EQ(r.pairs.size(), 6u);
  for (const PairArea& p : r.pairs) EXPECT_EQ(p.fraction, 0);
}

TEST(TwoFailures, SameResultOnAnyNumberOfThreads) {
  const PlanarArm arm{{0.6, 0.5, 0.4, 0.45, 0.3}, {0.1, 0.5, -0.3, 0.2, 1.0}};
  const Model<> model(arm.table());
  const Eigen::VectorXd q0 = (Eigen::VectorXd(5) << 0.3, 1.1, -0.4, 0.8, -1.2).finished();
  TwoFailureOptions o = grid_options(30);
  const TwoFailureResult one = two_failure_measure<Task::planar>(model, q0, o);
  o.threads = 3;
  const TwoFailureResult three = two_failure_measure<Task::planar>(model, q0, o);
  ASSERT_EQ(one.status, TwoFailureStatus::complete);
  EXPECT_EQ(one.redundancy, 3);
  ASSERT_EQ(one.pairs.size(), 10u);
  ASSERT_EQ(three.pairs.size(), 10u);
  EXPECT_EQ(one.mean, three.mean);
  EXPECT_EQ(one.worst, three.worst);
  EXPECT_EQ(one.solves, three.solves);
  for (std::size_t p = 0; p < one.pairs.size(); ++p) {
    EXPECT_EQ(one.pairs[p].reachable, three.pairs[p].reachable);
    ASSERT_EQ(one.pairs[p].cells_found.size(), three.pairs[p].cells_found.size());
    for (std::size_t c = 0; c < one.pairs[p].cells_found.size(); ++c)
      EXPECT_EQ(one.pairs[p].cells_found[c].theta, three.pairs[p].cells_found[c].theta);
  }
}

TEST(TwoFailures, RedundancyOneIsZeroByDefinition) {
  const PlanarArm arm{{0.5, 0.4, 0.3}, {0, 0, 0}};
  const Model<> model(arm.table());
  const Eigen::VectorXd q0 = (Eigen::VectorXd(3) << 0.3, 0.5, 0.7).finished();
  const TwoFailureResult r = two_failure_measure<Task::planar>(model, q0, grid_options(15));
  EXPECT_EQ(r.status, TwoFailureStatus::not_redundant);
  EXPECT_EQ(r.redundancy, 1);
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.mean, 0);
  EXPECT_EQ(r.solves, 0);
  EXPECT_EQ(r.worst, -1);
}

TEST(TwoFailures, BudgetTimeLimitAndStopCutItShort) {
  const PlanarArm arm{{0.6, 0.5, 0.4, 0.45}, {0.1, 0.5, -0.3, 0.2}};
  const Model<> model(arm.table());
  const Eigen::VectorXd q0 = (Eigen::VectorXd(4) << 0.3, 1.1, -0.4, 0.8).finished();
  TwoFailureOptions o = grid_options(15);
  const TwoFailureResult full = two_failure_measure<Task::planar>(model, q0, o);
  ASSERT_EQ(full.status, TwoFailureStatus::complete);

  o.max_solves_per_pair = 40;
  const TwoFailureResult budget = two_failure_measure<Task::planar>(model, q0, o);
  EXPECT_EQ(budget.status, TwoFailureStatus::budget);
  for (std::size_t p = 0; p < budget.pairs.size(); ++p) {
    EXPECT_LE(budget.pairs[p].solves, 40);
    EXPECT_LE(budget.pairs[p].reachable, full.pairs[p].reachable);
  }
  EXPECT_LT(budget.mean, full.mean);

  o.max_solves_per_pair = TwoFailureOptions{}.max_solves_per_pair;
  o.time_limit = 1e-9;
  EXPECT_EQ(two_failure_measure<Task::planar>(model, q0, o).status, TwoFailureStatus::time_limit);

  o.time_limit = 0;
  std::atomic<bool> stop{true};
  o.stop = &stop;
  const TwoFailureResult stopped = two_failure_measure<Task::planar>(model, q0, o);
  EXPECT_EQ(stopped.status, TwoFailureStatus::interrupted);
  EXPECT_EQ(stopped.solves, 0);
}

// Joint 1 limited to [-90°, 90°]: the pairs with joint 1 locked count only the cells inside,
// and agree with the closed form there (the other joints are unlimited).
TEST(TwoFailures, LimitsRestrictTheLockedAngles) {
  const PlanarArm arm{{0.6, 0.5, 0.4, 0.45}, {0, 0, 0, 0}};
  DhTable table = arm.table();
  table.rows[0].lower = -kPi / 2;
  table.rows[0].upper = kPi / 2;
  const Model<> model(table);
  const Eigen::VectorXd q0 = (Eigen::VectorXd(4) << 0.3, 1.1, -0.4, 0.8).finished();
  const Point x = arm.origins({q0[0], q0[1], q0[2], q0[3]}).back();
  TwoFailureOptions o = grid_options(15);
  o.limits = true;
  const TwoFailureResult r = two_failure_measure<Task::planar>(model, q0, o);
  ASSERT_EQ(r.status, TwoFailureStatus::complete);
  const int K = r.grid;
  for (int p = 0; p < 3; ++p) {  // (1,2), (1,3), (1,4)
    const PairArea& a = r.pairs[p];
    ASSERT_EQ(a.i, 0);
    EXPECT_EQ(a.cells, 13L * K);  // -90°, -75°, …, 90°
    long reachable = 0;
    for (int u = 0; u < K; ++u)
      for (int b = 0; b < K; ++b) {
        const double phi_i = -kPi + u * kTwoPi / K, phi_j = -kPi + b * kTwoPi / K;
        const bool inside = std::abs(phi_i) <= kPi / 2 + 1e-9;
        const bool found = a.cells_found[u * K + b].reachable;
        reachable += found;
        if (!inside) {
          EXPECT_FALSE(found);
          continue;
        }
        const double m = arm.margin(a.i, a.j, phi_i, phi_j, x);
        if (std::abs(m) > 1e-3) {
          EXPECT_EQ(found, m > 0) << u << "," << b;
        }
      }
    EXPECT_DOUBLE_EQ(a.fraction, static_cast<double>(reachable) / (13.0 * K));
  }
}

}  // namespace ftk_test
