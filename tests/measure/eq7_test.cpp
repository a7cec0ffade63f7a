// eq. 7 range estimate (docs/theory.md §3): a lower bound on the locked-joint measure, the stall at
// an exactly singular start, determinism and degenerate input.
#include "ftk/measure/eq7.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/measure/locked_joint.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/random.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

using namespace ftk;  // the library's names unqualified

void expect_clean(const Eq7Result& r, int n) {
  ASSERT_EQ(r.ranges.size(), n);
  ASSERT_EQ(static_cast<int>(r.sets.size()), n);
  EXPECT_TRUE(std::isfinite(r.size));
  EXPECT_TRUE(r.ranges.allFinite());
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(r.ranges[i], 0);
    EXPECT_LE(r.ranges[i], kTwoPi + 1e-12);
  }
  EXPECT_NEAR(r.size, r.ranges.sum(), 1e-12);
}

/// eq. 7 ⊆ locked-joint, per joint. The slack covers gaps narrower than one eq. 7 step that a
/// step can jump (the PA-10's joint 2 misses θ2 = π by 1.7e-5 m: a 2.6e-4 rad gap).
template <Task T, int N>
void expect_lower_bound(const char* file, const Eq7Options& options = {}) {
  SCOPED_TRACE(file);
  const DhTable table = baseline(file);
  const Model<N> model(table);
  const Vec<N> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  const Eq7Result e = eq7_estimate<T, N>(model, x_d, q0, options);
  expect_clean(e, model.dof());
  EXPECT_EQ(e.status, RangeEstimateStatus::ok);
  const auto l = locked_joint_measure<T, N>(model, x_d, {q0});
  for (int i = 0; i < model.dof(); ++i) {
    EXPECT_LE(e.ranges[i], l.ranges[i] + 1e-3) << "joint " << i + 1;
    // Set inclusion, sampled: every visited angle is a reachable locked angle.
    for (const auto& [a, b] : e.sets[i].arcs())
      for (int k = 0; k <= 20; ++k) {
        const double x = a + (b - a) * k / 20.0;
        EXPECT_TRUE(l.sets[i].contains(x, 1e-3)) << "joint " << i + 1 << " at " << x;
      }
  }
  EXPECT_LE(e.size, l.size + 1e-3 * model.dof());
}

TEST(Eq7Result, LowerBoundOnTheFourJointArm) { expect_lower_bound<Task::position, 4>("4dof.csv"); }
TEST(Eq7Result, LowerBoundOnThePa10) { expect_lower_bound<Task::pose, 7>("pa10.csv"); }
TEST(Eq7Result, LowerBoundOnTheEightJointArm) {
  expect_lower_bound<Task::pose, 8>("8dof.csv");
  Eq7Options all;
  all.all_joints = true;
  expect_lower_bound<Task::pose, 8>("8dof.csv", all);
}

// A fold of θ5 on the manifold near 154° (tests/data/8dof_fold.csv, a design of the 8-joint
// arm), where a 1° step of θ5 takes a long walk and the reduced arm is nearly singular: the arm
// still reaches x_d with θ5 = 163° -- random multi-start IK with joint 5 locked there finds it,
// independently of both measures. The locked sweep, whose IK keeps iterating while the error
// still falls fast (locked/locked_ik.hpp), crosses the fold and certifies that angle; the
// reported size for redundancy ≥ 2 is the union of both measures' arcs.
TEST(Eq7Result, SizeIsTheUnionWhereTheLockedSweepMissesAFold) {
  const DhTable table = io::read_dh_csv(FTK_TEST_DATA_DIR "/8dof_fold.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  const double phi = 2.85;  // θ5 [rad]
  IkOptions ik_options;
  ik_options.max_iterations = 500;
  IkSolver<Task::pose, 8> ik(model, ik_options);
  Eigen::Matrix<bool, 8, 1> locked = Eigen::Matrix<bool, 8, 1>::Constant(false);
  locked[4] = true;
  Random rng(11);
  bool reachable = false;
  for (int s = 0; s < 2000 && !reachable; ++s) {
    Vec<8> q = rng.configuration<8>(8);
    q[4] = phi;
    reachable = ik.solve(x_d, q, locked).converged() && std::abs(angle_diff(q[4], phi)) < 1e-12 &&
                task_distance<Task::pose>(x_d, tool_pose(model, q)) < 1e-9;
  }
  ASSERT_TRUE(reachable) << "no configuration with θ5 = " << phi << " reaches x_d";

  const Eq7Result e = eq7_estimate<Task::pose, 8>(model, x_d, q0);
  const auto l = locked_joint_measure<Task::pose, 8>(model, x_d, {q0});
  EXPECT_TRUE(e.sets[4].contains(phi) || l.sets[4].contains(phi));
  const SizeResult report = measure_size<Task::pose, 8>(model, q0);
  ASSERT_TRUE(report.size_locked && report.size_eq7);
  EXPECT_NEAR(*report.size_locked, l.size, 1e-12);
  EXPECT_NEAR(*report.size_eq7, e.size, 1e-12);
  for (int i = 0; i < 8; ++i) {
    ArcSet both = l.sets[i];
    both.merge(e.sets[i]);
    EXPECT_NEAR(report.ranges[i], both.measure(), 1e-12) << "joint " << i + 1;
    EXPECT_GE(report.ranges[i], std::max(l.ranges[i], e.ranges[i]) - 1e-12);
  }
  EXPECT_TRUE(l.sets[4].contains(phi)) << "the locked sweep stops at the fold";
}

// The step budget over all runs bounds the cost of one estimate (some designs met by the
// designer made the runs crawl for seconds); what a cut estimate reports is still a subset.
TEST(Eq7Result, TotalStepBudgetIsHonoured) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  const Eq7Result full = eq7_estimate<Task::pose, 8>(model, x_d, q0);
  ASSERT_GT(full.steps, 1000);
  Eq7Options o;
  o.max_total_steps = 1000;
  const Eq7Result cut = eq7_estimate<Task::pose, 8>(model, x_d, q0, o);
  expect_clean(cut, 8);
  EXPECT_LE(cut.steps, 1000);
  EXPECT_LT(cut.size, full.size);
  for (int i = 0; i < 8; ++i) EXPECT_LE(cut.ranges[i], full.ranges[i] + 1e-12) << "joint " << i + 1;
}

TEST(Eq7Result, FourJointArmRedundancyOneFollowsTheWholeLoop) {
  // With redundancy 1 the null space is the manifold's tangent: eq. 7 walks the table θ's
  // loop to both extremes of every joint (docs/theory.md §4: 11.96 = 2π, 1.37, 2.22, 2.09).
  const DhTable table = baseline("4dof.csv");
  const Model<4> model(table);
  const Vec<4> q0 = table.configuration();
  const Eq7Result e = eq7_estimate<Task::position, 4>(model, tool_pose(model, q0), q0);
  const std::vector<double> want = {kTwoPi, 1.37, 2.22, 2.09};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(e.ranges[i], want[i], 0.05) << "joint " << i + 1;
}

TEST(Eq7Result, StallsAtTheExactlySingularEightJointStart) {
  // The 8-joint table θ lies on a 2-D sheet of singular solutions (θ2 = θ7 = 0: shoulder and
  // wrist both aligned). Started there without perturbation, eq. 7 never leaves the sheet:
  // joints 2 and 7 do not move and joints 4 and 5 keep one arc each (docs/theory.md: about 29.3).
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  Eq7Options plain;
  plain.perturbed_starts = 0;
  const Eq7Result stalled = eq7_estimate<Task::pose, 8>(model, x_d, q0, plain);
  expect_clean(stalled, 8);
  EXPECT_EQ(stalled.starts, 1);
  EXPECT_NEAR(stalled.size, 29.3, 0.2);
  EXPECT_LT(stalled.ranges[1], 1e-6);
  EXPECT_LT(stalled.ranges[6], 1e-6);

  const Eq7Result perturbed = eq7_estimate<Task::pose, 8>(model, x_d, q0);
  expect_clean(perturbed, 8);
  EXPECT_EQ(perturbed.starts, 5);
  EXPECT_GT(perturbed.size, stalled.size + 5);
  EXPECT_GT(perturbed.ranges[1], 3.5);  // locked-joint: 3.93
  EXPECT_GT(perturbed.ranges[6], 4.0);  // locked-joint: 4.47
}

TEST(Eq7Result, SameSeedSameResult) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  Eq7Options options;
  options.seed = 9;
  const Eq7Result a = eq7_estimate<Task::pose, 8>(model, x_d, q0, options);
  const Eq7Result b = eq7_estimate<Task::pose, 8>(model, x_d, q0, options);
  EXPECT_EQ(a.steps, b.steps);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(a.ranges[i], b.ranges[i]);
    EXPECT_EQ(a.sets[i].arcs(), b.sets[i].arcs());
  }
}

TEST(Eq7Result, FixedAndDynamicSizesAgree) {
  const DhTable table = baseline("4dof.csv");
  const Vec<4> q0 = table.configuration();
  const Model<4> fixed_model(table);
  const ModelX dyn_model(table);
  const Eigen::Isometry3d x_d = tool_pose(fixed_model, q0);
  const Eq7Result f = eq7_estimate<Task::position, 4>(fixed_model, x_d, q0);
  const Eq7Result d =
      eq7_estimate<Task::position, Eigen::Dynamic>(dyn_model, x_d, Eigen::VectorXd(q0));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f.ranges[i], d.ranges[i], 1e-6);
}

TEST(Eq7Result, DegenerateInputs) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  // Unreachable: no start reaches x_d.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 5, 0, 0;
  const Eq7Result u = eq7_estimate<Task::pose, 8>(model, far, q0);
  expect_clean(u, 8);
  EXPECT_EQ(u.status, RangeEstimateStatus::no_start);
  EXPECT_EQ(u.size, 0);
  // NaN location or start.
  Eigen::Isometry3d nan_x = tool_pose(model, q0);
  nan_x.translation().y() = std::nan("");
  const Eq7Result n = eq7_estimate<Task::pose, 8>(model, nan_x, q0);
  expect_clean(n, 8);
  EXPECT_EQ(n.status, RangeEstimateStatus::invalid_input);
  Vec<8> nan_q = q0;
  nan_q[0] = std::nan("");
  const Eq7Result nq = eq7_estimate<Task::pose, 8>(model, tool_pose(model, q0), nan_q);
  EXPECT_EQ(nq.status, RangeEstimateStatus::invalid_input);
  EXPECT_EQ(nq.size, 0);
  // Wrong size.
  const ModelX dyn(table);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(eq7_estimate<Task::pose>(dyn, tool_pose(model, q0), three), InvalidArgument);
}

TEST(Eq7Result, ZeroLengthLinksDoNotHang) {
  // J = 0 everywhere: every configuration reaches the origin and eq. 7 has no null space
  // information to follow; it must still stop, with finite output.
  DhTable table;
  for (double alpha : {90.0, -90.0, 90.0, 0.0, 90.0}) {
    DhRow r;
    r.alpha = deg_to_rad(alpha);
    table.rows.push_back(r);
  }
  const Model<5> model(table);
  const Vec<5> q0 = Vec<5>::Constant(0.2);
  const Eq7Result e = eq7_estimate<Task::position, 5>(model, tool_pose(model, q0), q0);
  expect_clean(e, 5);
  EXPECT_EQ(e.status, RangeEstimateStatus::ok);
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() << 0, 0, 1;
  const Eq7Result a = eq7_estimate<Task::position, 5>(model, away, q0);
  expect_clean(a, 5);
  EXPECT_EQ(a.status, RangeEstimateStatus::no_start);
}

}  // namespace ftk_test
