// Locked-joint measure (docs/theory.md §3): closed forms derived here by hand, the reference
// figures of docs/theory.md §4, determinism, budgets and degenerate inputs.
#include "ftk/measure/locked_joint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "support/baselines.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using namespace ftk;  // the library's names unqualified

Eigen::Isometry3d planar_point(double x, double y) {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << x, y, 0;
  return x_d;
}

/// Measure of { u : lo ≤ cos u ≤ hi } on the circle.
double cos_band_measure(double lo, double hi) {
  lo = std::clamp(lo, -1.0, 1.0);
  hi = std::clamp(hi, -1.0, 1.0);
  if (lo > hi) return 0;
  return 2 * (std::acos(lo) - std::acos(hi));
}

template <int N>
void expect_clean(const LockedJointResult<N>& r, int n) {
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

// ---- closed form: planar 3-link arm placing a point at distance r --------------------------
//
// Joint 1 at θ1 puts joint 2 at P1 = l1·(cos θ1, sin θ1); links 2 and 3 reach the target from
// there iff |l2 − l3| ≤ |x_d − P1| ≤ l2 + l3, and |x_d − P1|² = r² + l1² − 2 r l1 cos(θ1 − ψ)
// (ψ the target's direction). So cos(θ1 − ψ) ∈ [c_lo, c_hi] with
//   c_lo = (r² + l1² − (l2 + l3)²)/(2 r l1),  c_hi = (r² + l1² − (l2 − l3)²)/(2 r l1).
// Joint 2 locked makes joints 1–2 rigid: joint 3 sits at distance s from the base with
// s² = l1² + l2² + 2 l1 l2 cos θ2 and link 3 reaches the target iff |s − l3| ≤ r ≤ s + l3.
// Joint 3 locked makes links 2–3 rigid of length ρ² = l2² + l3² + 2 l2 l3 cos θ3, and the
// two-link arm (l1, ρ) reaches r iff |l1 − ρ| ≤ r ≤ l1 + ρ.
struct PlanarCase {
  double l1, l2, l3, r, psi;
  double c1_lo() const { return (r * r + l1 * l1 - (l2 + l3) * (l2 + l3)) / (2 * r * l1); }
  double c1_hi() const { return (r * r + l1 * l1 - (l2 - l3) * (l2 - l3)) / (2 * r * l1); }
  double range1() const { return cos_band_measure(c1_lo(), c1_hi()); }
  double range2() const {
    const double s_lo = std::abs(r - l3), s_hi = r + l3;
    return cos_band_measure((s_lo * s_lo - l1 * l1 - l2 * l2) / (2 * l1 * l2),
                            (s_hi * s_hi - l1 * l1 - l2 * l2) / (2 * l1 * l2));
  }
  double range3() const {
    const double p_lo = std::abs(r - l1), p_hi = r + l1;
    return cos_band_measure((p_lo * p_lo - l2 * l2 - l3 * l3) / (2 * l2 * l3),
                            (p_hi * p_hi - l2 * l2 - l3 * l3) / (2 * l2 * l3));
  }
  /// A solution with θ1 = ψ + u (cos u inside the band), elbow sign `elbow`.
  Vec<3> solution(double u, int elbow) const {
    const double t1 = psi + u;
    const Eigen::Vector2d target(r * std::cos(psi), r * std::sin(psi));
    const Eigen::Vector2d D = target - l1 * Eigen::Vector2d(std::cos(t1), std::sin(t1));
    const double c3 = (D.squaredNorm() - l2 * l2 - l3 * l3) / (2 * l2 * l3);
    const double t3 = elbow * std::acos(std::clamp(c3, -1.0, 1.0));
    const double t2 =
        std::atan2(D.y(), D.x()) - t1 - std::atan2(l3 * std::sin(t3), l2 + l3 * std::cos(t3));
    return Vec<3>(t1, t2, t3);
  }
};

TEST(LockedJointPlanar, ThreeLinkAnnulusMatchesTriangleInequality) {
  const PlanarCase c{1.0, 0.8, 0.3, 1.2, 0.4};
  // Both annulus bounds are active: joint 1 has two arcs, ψ ± [acos c_hi, acos c_lo].
  ASSERT_GT(c.c1_lo(), -1);
  ASSERT_LT(c.c1_hi(), 1);
  const Model<3> model(planar_arm({c.l1, c.l2, c.l3}));
  const Eigen::Isometry3d x_d = planar_point(c.r * std::cos(c.psi), c.r * std::sin(c.psi));
  const double u = 0.5 * (std::acos(c.c1_lo()) + std::acos(c.c1_hi()));
  const Vec<3> seed = c.solution(u, +1);
  ASSERT_LT(task_distance<Task::planar>(x_d, tool_pose(model, seed)), 1e-12);

  const auto r = locked_joint_measure<Task::planar, 3>(model, x_d, {seed});
  expect_clean(r, 3);
  EXPECT_EQ(r.status, LockedJointStatus::complete);
  // Bisection refines the boundaries to 1e-4 rad, far below the 1° grid.
  EXPECT_NEAR(r.ranges[0], c.range1(), 5e-4);
  EXPECT_NEAR(r.ranges[1], c.range2(), 5e-4);
  EXPECT_NEAR(r.ranges[2], c.range3(), 5e-4);
  EXPECT_NEAR(c.range3(), kTwoPi, 1e-12);  // ρ ∈ [0.5, 1.1] ⊂ [|r − l1|, r + l1]: any θ3
  // The two arcs of joint 1, each [ψ ± acos c_hi, ψ ± acos c_lo].
  const double a = std::acos(c.c1_hi()), b = std::acos(c.c1_lo());
  for (int sign : {+1, -1}) {
    EXPECT_TRUE(r.sets[0].contains(c.psi + sign * 0.5 * (a + b)));
    EXPECT_TRUE(r.sets[0].contains(c.psi + sign * (a + 2e-4)));
    EXPECT_TRUE(r.sets[0].contains(c.psi + sign * (b - 2e-4)));
    EXPECT_FALSE(r.sets[0].contains(c.psi + sign * (a - 2e-3)));
    EXPECT_FALSE(r.sets[0].contains(c.psi + sign * (b + 2e-3)));
  }
  EXPECT_FALSE(r.sets[0].contains(c.psi));
  // Witnesses reach x_d and sit at the angle they witness.
  for (int i = 0; i < 3; ++i)
    for (const Vec<3>& w : r.witnesses[i]) {
      EXPECT_LT(task_distance<Task::planar>(x_d, tool_pose(model, w)), 1e-9);
      EXPECT_TRUE(r.sets[i].contains(w[i], 1e-9));
    }
}

TEST(LockedJointPlanar, OuterBoundOnlyAndCoarseGrid) {
  // Only the outer bound of the annulus is active; joint 1 is one arc of width
  // 2·acos(c_lo). A 5° grid gives the same ranges thanks to the boundary bisection.
  const PlanarCase c{1.0, 1.0, 1.0, 1.5, -2.0};
  ASSERT_GE(c.c1_hi(), 1);
  const Model<3> model(planar_arm({c.l1, c.l2, c.l3}));
  const Eigen::Isometry3d x_d = planar_point(c.r * std::cos(c.psi), c.r * std::sin(c.psi));
  const Vec<3> seed = c.solution(0.3, -1);
  LockedJointOptions options;
  options.step = deg_to_rad(5.0);
  const auto r = locked_joint_measure<Task::planar, 3>(model, x_d, {seed}, options);
  EXPECT_NEAR(c.range1(), 2 * std::acos(c.c1_lo()), 1e-12);
  EXPECT_NEAR(r.ranges[0], c.range1(), 5e-4);
  EXPECT_NEAR(r.ranges[1], c.range2(), 5e-4);
  EXPECT_NEAR(r.ranges[2], c.range3(), 5e-4);
}

TEST(LockedJointPlanar, EqualLinksReachingTheBase) {
  // Three unit links closing on the base point form an equilateral triangle: joints 2 and 3
  // are fixed at ±120° (a set of two points, measure 0), joint 1 turns freely.
  const Model<3> model(planar_arm({1, 1, 1}));
  const Eigen::Isometry3d x_d = planar_point(0, 0);
  const double t = 2 * kPi / 3;
  const Vec<3> up(0.3, t, t), down(-1.0, -t, -t);
  ASSERT_LT(task_distance<Task::planar>(x_d, tool_pose(model, up)), 1e-12);
  ASSERT_LT(task_distance<Task::planar>(x_d, tool_pose(model, down)), 1e-12);
  LockedJointOptions options;
  options.seed_search = 0;
  const auto r = locked_joint_measure<Task::planar, 3>(model, x_d, {up, down}, options);
  expect_clean(r, 3);
  EXPECT_NEAR(r.ranges[0], kTwoPi, 1e-9);
  for (int i : {1, 2}) {
    EXPECT_LT(r.ranges[i], 1e-3) << "joint " << i + 1;
    EXPECT_TRUE(r.sets[i].contains(t, 1e-9));
    EXPECT_TRUE(r.sets[i].contains(-t, 1e-9));
    EXPECT_FALSE(r.sets[i].contains(t + 0.01));
    EXPECT_FALSE(r.sets[i].contains(0));
  }
  // From one elbow alone, the seed search finds the other.
  const auto s = locked_joint_measure<Task::planar, 3>(model, x_d, {up});
  for (int i : {1, 2}) EXPECT_TRUE(s.sets[i].contains(-t, 1e-6)) << "joint " << i + 1;
}

TEST(LockedJointPlanar, FixedAndDynamicSizesAgree) {
  const PlanarCase c{1.0, 0.8, 0.3, 1.2, 0.4};
  const DhTable table = planar_arm({c.l1, c.l2, c.l3});
  const Eigen::Isometry3d x_d = planar_point(c.r * std::cos(c.psi), c.r * std::sin(c.psi));
  const Vec<3> seed = c.solution(0.7, +1);
  const auto fixed = locked_joint_measure<Task::planar, 3>(Model<3>(table), x_d, {seed});
  const ModelX dyn_model(table);
  const auto dyn =
      locked_joint_measure<Task::planar, Eigen::Dynamic>(dyn_model, x_d, {Eigen::VectorXd(seed)});
  expect_clean(dyn, 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(fixed.ranges[i], dyn.ranges[i], 1e-6);
}

// ---- the 8-joint arm ---------------------------------------------------------------------
//
// Joints 1–3 meet at the origin O (a spherical shoulder), joints 6–8 at the wrist centre W
// (joint 6's axis z5 passes through the elbow point E = frame-3 origin and through W), and
// joints 4 and 5 intersect at E with |OE| = d3 = 0.54, |EW| = d6 = 0.50. In frame 3 the
// shoulder axis z2 is −y3 and z5 = (−s5 c4, −s5 s4, c5), so cos∠OEW = −z2·z5 = −s4 s5 and
//   |OW|² = 0.54² + 0.50² + 2·0.54·0.50·s4 s5.
// W = p − 0.45 z_tool is fixed by x_d, so s4 s5 = c is constant on every manifold: θ4 needs
// |s4| ≥ |c| (θ5 then follows) and A_4 = A_5 = {|sin θ| ≥ |c|}, of measure 2π − 4 asin|c|.
TEST(LockedJoint8Dof, JointsFourAndFiveFollowTheElbowTriangle) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  const Eigen::Vector3d W = x_d.translation() - 0.45 * x_d.linear().col(2);
  const double c = (W.squaredNorm() - 0.54 * 0.54 - 0.5 * 0.5) / (2 * 0.54 * 0.5);
  EXPECT_NEAR(c, -0.506, 1e-3);
  const double a = std::asin(std::abs(c));
  const double expected = kTwoPi - 4 * a;
  EXPECT_NEAR(expected, 4.160, 1e-3);

  const auto r = locked_joint_measure<Task::pose, 8>(model, x_d, {q0});
  expect_clean(r, 8);
  EXPECT_EQ(r.status, LockedJointStatus::complete);
  for (int i : {3, 4}) {
    EXPECT_NEAR(r.ranges[i], expected, 2e-3) << "joint " << i + 1;
    EXPECT_TRUE(r.sets[i].contains(kPi / 2));
    EXPECT_TRUE(r.sets[i].contains(-kPi / 2));
    EXPECT_FALSE(r.sets[i].contains(0));
    EXPECT_FALSE(r.sets[i].contains(kPi));
    EXPECT_FALSE(r.sets[i].contains(a - 0.01));
    EXPECT_TRUE(r.sets[i].contains(a + 0.01));
    // Every witness keeps s4 s5 = c and reaches x_d.
    for (const Vec<8>& w : r.witnesses[i]) {
      EXPECT_NEAR(std::sin(w[3]) * std::sin(w[4]), c, 1e-8);
      EXPECT_LT(task_distance<Task::pose>(x_d, tool_pose(model, w)), 1e-9);
    }
  }
}

void expect_ranges(const Eigen::VectorXd& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), static_cast<int>(want.size()));
  for (int i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "joint " << i + 1;
}

TEST(LockedJointBaselines, EightJointTableLocation) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const auto r = locked_joint_measure<Task::pose, 8>(model, tool_pose(model, q0), {q0});
  EXPECT_EQ(r.status, LockedJointStatus::complete);
  expect_ranges(r.ranges, {kTwoPi, 3.93, kTwoPi, 4.15, 4.15, kTwoPi, 4.49, kTwoPi}, 0.05);
  EXPECT_NEAR(r.size, 41.85, 0.1);
  EXPECT_LT(r.solves, 20000);
}

TEST(LockedJointBaselines, Pa10TableLocation) {
  // The table θ is rank-2 singular (θ2 = θ6 = 0): the seed sits on a torus of singular
  // solutions, and joint 4 (the elbow) is pinned to one value.
  const DhTable table = baseline("pa10.csv");
  const Model<7> model(table);
  const Vec<7> q0 = table.configuration();
  const auto r = locked_joint_measure<Task::pose, 7>(model, tool_pose(model, q0), {q0});
  EXPECT_EQ(r.status, LockedJointStatus::complete);
  expect_ranges(r.ranges, {kTwoPi, kTwoPi, kTwoPi, 0, kTwoPi, 4.48, kTwoPi}, 0.05);
  EXPECT_NEAR(r.size, 35.90, 0.1);
  EXPECT_TRUE(r.sets[3].contains(q0[3], 1e-9));
}

TEST(LockedJointBaselines, Pa10OtherSignVariant) {
  // docs/theory.md §4: θ3 and θ5 may each be ±90°; the size is the same.
  DhTable table = baseline("pa10.csv");
  table.rows[2].theta = -kPi / 2;
  table.rows[4].theta = -kPi / 2;
  const Model<7> model(table);
  const Vec<7> q0 = table.configuration();
  const auto r = locked_joint_measure<Task::pose, 7>(model, tool_pose(model, q0), {q0});
  expect_ranges(r.ranges, {kTwoPi, kTwoPi, kTwoPi, 0, kTwoPi, 4.48, kTwoPi}, 0.05);
  EXPECT_NEAR(r.size, 35.90, 0.1);
}

TEST(LockedJointBaselines, FourJointAllManifoldsOfTheTableLocation) {
  const DhTable table = baseline("4dof.csv");
  const Model<4> model(table);
  const Vec<4> q0 = table.configuration();
  const auto r = locked_joint_measure<Task::position, 4>(model, tool_pose(model, q0), {q0});
  EXPECT_EQ(r.status, LockedJointStatus::complete);
  EXPECT_GT(r.seeds, 1);
  expect_ranges(r.ranges, {kTwoPi, 2.34, 2.22, 3.82}, 0.05);
  EXPECT_NEAR(r.size, 14.67, 0.1);
}

TEST(LockedJointBaselines, FourJointTableManifoldFromItsSeedAlone) {
  // Without the seed search the sweep stays on the table θ's manifold here (docs/theory.md §4,
  // "the manifold through the table θ alone": 11.96).
  const DhTable table = baseline("4dof.csv");
  const Model<4> model(table);
  const Vec<4> q0 = table.configuration();
  LockedJointOptions options;
  options.seed_search = 0;
  const auto r =
      locked_joint_measure<Task::position, 4>(model, tool_pose(model, q0), {q0}, options);
  EXPECT_EQ(r.seeds, 1);
  expect_ranges(r.ranges, {kTwoPi, 1.37, 2.22, 2.09}, 0.05);
  EXPECT_NEAR(r.size, 11.96, 0.1);
}

// ---- determinism, budgets, degenerate input ----------------------------------------------

TEST(LockedJoint, SameSeedSameResult) {
  const DhTable table = baseline("4dof.csv");
  const Model<4> model(table);
  const Vec<4> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  LockedJointOptions options;
  options.seed = 42;
  const auto a = locked_joint_measure<Task::position, 4>(model, x_d, {q0}, options);
  const auto b = locked_joint_measure<Task::position, 4>(model, x_d, {q0}, options);
  EXPECT_EQ(a.solves, b.solves);
  EXPECT_EQ(a.seeds, b.seeds);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.ranges[i], b.ranges[i]);
    EXPECT_EQ(a.sets[i].arcs(), b.sets[i].arcs());
    ASSERT_EQ(a.witnesses[i].size(), b.witnesses[i].size());
    for (std::size_t k = 0; k < a.witnesses[i].size(); ++k)
      EXPECT_EQ(a.witnesses[i][k], b.witnesses[i][k]);
  }
  // Another seed is another random path, and the same answer.
  options.seed = 7;
  const auto c = locked_joint_measure<Task::position, 4>(model, x_d, {q0}, options);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.ranges[i], c.ranges[i], 1e-3);
}

TEST(LockedJoint, UnreachableLocationHasSizeZero) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 5, 0, 0;  // the arm reaches about 1.5 m
  const auto r = locked_joint_measure<Task::pose, 8>(model, far, {table.configuration()});
  expect_clean(r, 8);
  EXPECT_EQ(r.status, LockedJointStatus::no_solution);
  EXPECT_EQ(r.size, 0);
  EXPECT_EQ(r.seeds, 0);
  // No seeds at all, and no search: the same.
  LockedJointOptions options;
  options.seed_search = 0;
  const auto e = locked_joint_measure<Task::pose, 8>(model, far, {}, options);
  EXPECT_EQ(e.status, LockedJointStatus::no_solution);
  EXPECT_EQ(e.solves, 0);
}

TEST(LockedJoint, NanLocationIsInvalidInput) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  Eigen::Isometry3d x_d = tool_pose(model, Vec<8>(table.configuration()));
  x_d.translation().x() = std::nan("");
  const auto r = locked_joint_measure<Task::pose, 8>(model, x_d, {table.configuration()});
  expect_clean(r, 8);
  EXPECT_EQ(r.status, LockedJointStatus::invalid_input);
  EXPECT_EQ(r.size, 0);
  // A NaN seed is dropped, not propagated.
  Vec<8> bad = table.configuration();
  bad[2] = std::nan("");
  LockedJointOptions options;
  options.seed_search = 0;
  const Eigen::Isometry3d table_x = tool_pose(model, Vec<8>(table.configuration()));
  const auto s = locked_joint_measure<Task::pose, 8>(model, table_x, {bad}, options);
  expect_clean(s, 8);
  EXPECT_EQ(s.status, LockedJointStatus::no_solution);
}

TEST(LockedJoint, ZeroLengthLinks) {
  // Every a = d = 0: the tool never leaves the origin. At the origin every configuration is a
  // solution (every joint spans 2π); anywhere else nothing is.
  DhTable table;
  for (double alpha : {90.0, -90.0, 90.0, 0.0}) {
    DhRow r;
    r.alpha = deg_to_rad(alpha);
    table.rows.push_back(r);
  }
  const Model<4> model(table);
  const Vec<4> q0(0.1, 0.2, 0.3, 0.4);
  const auto r = locked_joint_measure<Task::position, 4>(model, tool_pose(model, q0), {q0});
  expect_clean(r, 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.ranges[i], kTwoPi, 1e-12);
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() << 0.1, 0, 0;
  const auto u = locked_joint_measure<Task::position, 4>(model, away, {q0});
  expect_clean(u, 4);
  EXPECT_EQ(u.status, LockedJointStatus::no_solution);
  EXPECT_EQ(u.size, 0);
}

TEST(LockedJoint, BudgetAndTimeLimitStopEarlyWithALowerBound) {
  const DhTable table = baseline("8dof.csv");
  const Model<8> model(table);
  const Vec<8> q0 = table.configuration();
  const Eigen::Isometry3d x_d = tool_pose(model, q0);
  LockedJointOptions options;
  options.max_solves = 300;
  const auto r = locked_joint_measure<Task::pose, 8>(model, x_d, {q0}, options);
  expect_clean(r, 8);
  EXPECT_EQ(r.status, LockedJointStatus::budget);
  EXPECT_LE(r.solves, 300);
  EXPECT_LT(r.size, 41.0);
  options.max_solves = 2'000'000;
  options.time_limit = 1e-4;
  const auto t = locked_joint_measure<Task::pose, 8>(model, x_d, {q0}, options);
  expect_clean(t, 8);
  EXPECT_EQ(t.status, LockedJointStatus::time_limit);
}

TEST(LockedJoint, RejectsPrismaticJoints) {
  DhTable table = planar_arm({1, 1, 1});
  table.rows[1].type = JointType::prismatic;
  const Model<3> model(table);
  EXPECT_THROW((locked_joint_measure<Task::planar, 3>(model, planar_point(1, 0), {})),
               InvalidArgument);
}

}  // namespace ftk_test
