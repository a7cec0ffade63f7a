// Joint limits in the measure (joint_limits.hpp, `--limits`): the arithmetic of the arcs, and
// the tracer, the locked-joint sweep and the eq. 7 estimate against a planar case solved in
// closed form, where the limits of joints 1 and 3 cut the manifold; then the tracer against the
// locked-joint sweep with limits on the 4-joint baseline.
#include "ftk/measure/joint_limits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "ftk/measure/all_manifolds.hpp"
#include "ftk/measure/eq7.hpp"
#include "ftk/measure/locked_joint.hpp"
#include "ftk/measure/size.hpp"
#include "support/baselines.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::deg_to_rad;
using ftk::kPi;
using ftk::kTwoPi;

ftk::DhTable with_limits(ftk::DhTable t, const std::vector<std::pair<double, double>>& deg) {
  for (std::size_t i = 0; i < deg.size(); ++i) {
    t.rows[i].lower = deg_to_rad(deg[i].first);
    t.rows[i].upper = deg_to_rad(deg[i].second);
  }
  return t;
}

TEST(JointLimits, ArcsInsideAndTheFractionOfAStep) {
  const double inf = ftk::kInf;
  ftk::DhTable t;
  t.rows.resize(4);
  // Joint 1: [170°, 190°], an arc through ±180°. Joint 2: unlimited. Joint 3: [-30°, 60°].
  // Joint 4: [-200°, 200°], wider than the circle, so unlimited on it.
  t = with_limits(t, {{170, 190}, {-inf, inf}, {-30, 60}, {-200, 200}});
  const ftk::Model<4> model(t);
  const ftk::JointLimits none(model, false), lim(model, true);
  EXPECT_FALSE(none.any());
  EXPECT_NEAR(none.optimum(4), 4 * kTwoPi, 1e-15);
  ASSERT_TRUE(lim.any());
  EXPECT_TRUE(lim.limited(0));
  EXPECT_FALSE(lim.limited(1));
  EXPECT_TRUE(lim.limited(2));
  EXPECT_FALSE(lim.limited(3));
  EXPECT_NEAR(lim.optimum(4), deg_to_rad(20 + 90) + 2 * kTwoPi, 1e-14);
  EXPECT_TRUE(lim.inside(0, deg_to_rad(-175)));  // = 185°
  EXPECT_TRUE(lim.inside(0, deg_to_rad(175 + 720)));
  EXPECT_FALSE(lim.inside(0, deg_to_rad(160)));
  EXPECT_FALSE(lim.inside(2, deg_to_rad(61)));
  EXPECT_TRUE(lim.inside(2, deg_to_rad(-30 + 360)));
  EXPECT_TRUE(lim.inside(3, deg_to_rad(180)));

  // A step from joint 3 at 50° by +20° reaches 60° halfway; joint 1 stays inside.
  Vec<4> a(kPi, 0, deg_to_rad(50), 0), d(deg_to_rad(2), 1, deg_to_rad(20), 1);
  int joint = -1;
  EXPECT_NEAR(lim.fraction_inside(a, d, &joint), 0.5, 1e-12);
  EXPECT_EQ(joint, 2);
  d[0] = deg_to_rad(-20);  // joint 1 from 180° down to 160°: leaves at 170°, also halfway...
  d[2] = deg_to_rad(5);
  EXPECT_NEAR(lim.fraction_inside(a, d, &joint), 0.5, 1e-12);
  EXPECT_EQ(joint, 0);
  d.setZero();
  EXPECT_EQ(lim.fraction_inside(a, d), 1.0);

  ftk::Random rng(3);
  for (int k = 0; k < 1000; ++k) EXPECT_TRUE(lim.inside(lim.random_configuration<4>(rng, 4)));

  // clip: A ∩ arc.
  ftk::ArcSet s;
  s.add_interval(deg_to_rad(0), deg_to_rad(100));
  EXPECT_NEAR(lim.clip(2, s).measure(), deg_to_rad(60), 1e-14);
  EXPECT_NEAR(lim.clip(1, s).measure(), deg_to_rad(100), 1e-14);
  EXPECT_NEAR(lim.clip(0, ftk::ArcSet::full()).measure(), deg_to_rad(20), 1e-14);
}

// The planar arm of three unit links reaching (1, 0), with θ1 ∈ [30°, 120°] and
// θ3 ∈ [0°, 100°]. With d = |(1, 0) − l1·e(θ1)| = 2 sin(θ1/2), cos θ3 = (d² − 2)/2 =
// −cos θ1, so θ3 = ±(180° − θ1): the limits keep the elbow θ3 = 180° − θ1 ≤ 100°, i.e.
// θ1 ∈ [80°, 120°] and θ3 ∈ [60°, 100°]. The manifold is cut at θ3 = 100° and at θ1 = 120°.
ftk::DhTable limited_planar_arm() {
  return with_limits(planar_three_link(1, 1, 1), {{30, 120}, {-ftk::kInf, ftk::kInf}, {0, 100}});
}

Eigen::Isometry3d planar_target() {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << 1, 0, 0;
  return x_d;
}

// θ2 in closed form on the limited piece: the elbow at e(θ1), the wrist problem solved.
Vec<3> planar_solution(double t1) {
  const Eigen::Vector2d D = Eigen::Vector2d(1, 0) - Eigen::Vector2d(std::cos(t1), std::sin(t1));
  const double t3 = kPi - t1;
  const double t2 = std::atan2(D.y(), D.x()) - t1 - std::atan2(std::sin(t3), 1 + std::cos(t3));
  return Vec<3>(t1, t2, t3);
}

// Joint 2's range on the piece, by dense sampling of the closed form. On this elbow the wrist
// sits at the base (unit distance from both the elbow and the target), so link 2 folds back onto
// link 1: θ2 = 180° throughout and the range is 0, which the test below checks too.
double planar_range2() {
  double lo = ftk::kInf, hi = -ftk::kInf;
  const double ref = planar_solution(deg_to_rad(100))[1];
  for (int k = 0; k <= 200000; ++k) {
    const double t1 = deg_to_rad(80 + 40.0 * k / 200000);
    const double u = ref + ftk::angle_diff(planar_solution(t1)[1], ref);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  return hi - lo;
}

TEST(JointLimits, TracerCutsThePlanarManifoldAtTheLimits) {
  const ftk::Model<3> model(limited_planar_arm());
  ftk::ManifoldsOptions options;
  options.trace.limits = true;
  options.ik_starts = 32;
  const Vec<3> start = planar_solution(deg_to_rad(100));
  ASSERT_LT(ftk::task_distance<ftk::Task::planar>(planar_target(), tool_pose(model, start)), 1e-12);
  const ftk::TraceResult m =
      ftk::trace_manifolds<ftk::Task::planar, 3>(model, planar_target(), start, options);
  EXPECT_NEAR(m.range(0), deg_to_rad(40), 1e-6);
  EXPECT_NEAR(m.range(2), deg_to_rad(40), 1e-6);
  EXPECT_NEAR(planar_range2(), 0, 1e-12);
  EXPECT_NEAR(m.range(1), planar_range2(), 1e-4);
  EXPECT_TRUE(m.sets[0].contains(deg_to_rad(81)));
  EXPECT_FALSE(m.sets[0].contains(deg_to_rad(79)));
  EXPECT_FALSE(m.sets[2].contains(deg_to_rad(101)));
  EXPECT_EQ(m.manifolds, 1);

  // Without limits the same start traces the whole circle of θ1.
  options.trace.limits = false;
  const ftk::TraceResult free =
      ftk::trace_manifolds<ftk::Task::planar, 3>(model, planar_target(), start, options);
  EXPECT_NEAR(free.range(0), kTwoPi, 1e-9);
}

TEST(JointLimits, LockedSweepAndEq7KeepToTheLimits) {
  const ftk::Model<3> model(limited_planar_arm());
  ftk::LockedJointOptions options;
  options.limits = true;
  const Vec<3> start = planar_solution(deg_to_rad(100));
  const auto r =
      ftk::locked_joint_measure<ftk::Task::planar, 3>(model, planar_target(), {start}, options);
  EXPECT_EQ(r.status, ftk::LockedJointStatus::complete);
  EXPECT_NEAR(r.ranges[0], deg_to_rad(40), 5e-4);  // bisection to 1e-4 at each end
  EXPECT_NEAR(r.ranges[2], deg_to_rad(40), 5e-4);
  EXPECT_NEAR(r.ranges[1], planar_range2(), 5e-4);

  // eq. 7 at redundancy 1 walks the same piece: a lower bound inside the limits.
  ftk::Eq7Options eq7;
  eq7.limits = true;
  const ftk::Eq7Result e =
      ftk::eq7_estimate<ftk::Task::planar, 3>(model, planar_target(), start, eq7);
  for (int i = 0; i < 3; ++i) EXPECT_LE(e.ranges[i], r.ranges[i] + 1e-3) << "joint " << i + 1;
  EXPECT_GT(e.ranges[0], deg_to_rad(35));
}

TEST(JointLimits, SizeReportsTheLimitsOptimum) {
  const ftk::Model<3> model(limited_planar_arm());
  ftk::SizeOptions options;
  options.limits = true;
  options.verify_locked = true;
  const ftk::SizeResult r =
      ftk::measure_size<ftk::Task::planar, 3>(model, planar_solution(deg_to_rad(100)), options);
  EXPECT_TRUE(r.limits);
  EXPECT_NEAR(r.optimal_size, deg_to_rad(90 + 100) + kTwoPi, 1e-12);
  EXPECT_NEAR(r.size, deg_to_rad(80) + planar_range2(), 1e-4);
  ASSERT_TRUE(r.size_locked.has_value());
  EXPECT_NEAR(*r.size_locked, r.size, 2e-3);
  // A start outside the limits: the IK starts find the piece inside them.
  const ftk::SizeResult outside =
      ftk::measure_size<ftk::Task::planar, 3>(model, planar_solution(deg_to_rad(60)), options);
  EXPECT_NEAR(outside.size, r.size, 1e-4);
}

// The size with limits at the table's configuration, cross-checked by the locked sweep: the
// tracer and the sweep agree joint by joint, and no range exceeds its joint's limit width.
template <ftk::Task T, int N>
ftk::SizeResult expect_limited_agreement(const ftk::DhTable& t) {
  const ftk::Model<N> model(t);
  ftk::SizeOptions options;
  options.limits = true;
  options.verify_locked = true;
  const ftk::SizeResult r = ftk::measure_size<T, N>(model, Vec<N>(t.configuration()), options);
  EXPECT_TRUE(r.size_locked.has_value());
  if (!r.size_locked) return r;
  for (int i = 0; i < model.dof(); ++i) {
    EXPECT_NEAR(r.ranges[i], r.ranges_locked[i], 0.05) << "joint " << i + 1;
    EXPECT_LE(r.ranges[i], model.upper()[i] - model.lower()[i] + 1e-12) << "joint " << i + 1;
  }
  return r;
}

TEST(JointLimits, TracerAndLockedSweepAgreeOnTheFourJointBaseline) {
  // ±100° around the table configuration on every joint: the limits cut the manifolds.
  ftk::DhTable t = baseline("4dof.csv");
  for (ftk::DhRow& row : t.rows) {
    row.lower = row.theta - deg_to_rad(100);
    row.upper = row.theta + deg_to_rad(100);
  }
  const ftk::SizeResult r = expect_limited_agreement<ftk::Task::position, 4>(t);
  EXPECT_NEAR(r.optimal_size, 4 * deg_to_rad(200), 1e-12);
  const ftk::Model<4> model(t);
  ftk::SizeOptions free;
  const ftk::SizeResult u =
      ftk::measure_size<ftk::Task::position, 4>(model, Vec<4>(t.configuration()), free);
  EXPECT_LT(r.size, u.size - 0.5);  // the limits do cut something
}

// The KUKA iiwa 7 (data/robots/kuka_iiwa7.urdf as `ftk_analyze --to-dh` converts it, with its
// URDF limits: ±170° on joints 1, 3, 5, ±120° on 2, 4, 6, ±175° on 7) at q [deg].
ftk::DhTable iiwa(const std::array<double, 7>& q_deg) {
  const double rows[7][5] = {{-90, 0, 0.34, -170, 170}, {90, 0, 0, -120, 120},
                             {90, 0, 0.4, -170, 170},   {-90, 0, 0, -120, 120},
                             {-90, 0, 0.4, -170, 170},  {90, 0, 0, -120, 120},
                             {0, 0, 0.2294, -175, 175}};
  ftk::DhTable t;
  t.rows.resize(7);
  for (int i = 0; i < 7; ++i) {
    t.rows[i].alpha = deg_to_rad(rows[i][0]);
    t.rows[i].a = rows[i][1];
    t.rows[i].d = rows[i][2];
    t.rows[i].lower = deg_to_rad(rows[i][3]);
    t.rows[i].upper = deg_to_rad(rows[i][4]);
    t.rows[i].theta = deg_to_rad(q_deg[i]);
  }
  return t;
}

// At a generic configuration the tracer and the locked sweep agree joint by joint.
TEST(JointLimits, TracerAndLockedSweepAgreeOnTheIiwa) {
  const ftk::DhTable t = iiwa({10, 30, 20, -60, 15, 40, 5});
  const ftk::SizeResult r = expect_limited_agreement<ftk::Task::pose, 7>(t);
  EXPECT_NEAR(r.optimal_size, deg_to_rad(2 * (3 * 170 + 3 * 120 + 175)), 1e-12);
  // The elbow of an S-R-S arm is fixed on a self-motion manifold (shoulder–wrist distance).
  EXPECT_LT(r.ranges[3], 1e-6);
}

// The iiwa stretched out (q = 0, exactly singular): axes 1, 3, 5 and 7 lie on one line. The
// pose is reached exactly where θ_4 = 0 (the shoulder–wrist distance is the largest), θ_2 = 0
// (the wrist straight above the shoulder; 180° is outside ±120°), θ_6 = 0 (likewise) and the
// turns about the line cancel: ±t_1 ± t_3 ± t_5 ± t_7 = 0 (mod 2π), each within its limits.
// So joint k takes every angle of its limits that the other three can balance: its range is
// min(its width, the sum of the others' spans on each side), and joints 2, 4, 6 are fixed. No
// pair of coaxial joints reaches as far as the four together.
void expect_coaxial_balance(const ftk::DhTable& t, const std::array<double, 7>& expected_deg) {
  const ftk::Model<7> model(t);
  const Vec<7> q = t.configuration();
  ftk::SizeOptions options;
  options.limits = true;
  const ftk::SizeResult traced = ftk::measure_size<ftk::Task::pose, 7>(model, q, options);
  ftk::LockedJointOptions locked_options;
  locked_options.limits = true;
  const ftk::LockedJointResult<7> locked =
      ftk::locked_joint_measure<ftk::Task::pose, 7>(model, q, locked_options);
  for (int i = 0; i < 7; ++i) {
    // At the fold both measures accept a task error of 1e-9 (TraceOptions::fold_tolerance,
    // LockedJointOptions::rank_loss_ik_tolerance); the elbow's shoulder–wrist distance there
    // is 0.8·cos(θ_4/2) ≈ 0.8 − 0.1·θ_4², so θ_4 may wander by ±√(1e-9/0.1) = ±1e-4.
    const double tol = expected_deg[i] == 0 ? 2e-4 : 1e-9;
    EXPECT_NEAR(traced.ranges[i], deg_to_rad(expected_deg[i]), tol) << "traced, joint " << i + 1;
    EXPECT_NEAR(locked.ranges[i], deg_to_rad(expected_deg[i]), tol) << "locked, joint " << i + 1;
  }
}

TEST(JointLimits, FourCoaxialJointsOfTheStretchedIiwaBalanceEachOther) {
  // Joint 7 (±175°) is balanced by 1, 3, 5 together (±510°): its whole width, 350°.
  expect_coaxial_balance(iiwa({0, 0, 0, 0, 0, 0, 0}), {340, 0, 340, 0, 340, 0, 350});
}

TEST(JointLimits, CoaxialJointsWithNarrowLimitsBalanceOnlyTogether) {
  // Joints 1, 3, 5 within ±30°: joint 7 turns by at most their sum, ±90° (a pair: ±30°), at a
  // start off the middle of its limits (θ_7 = 100°: 75° up to its limit, 90° down).
  ftk::DhTable t = iiwa({0, 0, 0, 0, 0, 0, 100});
  for (int i : {0, 2, 4}) {
    t.rows[i].lower = deg_to_rad(-30);
    t.rows[i].upper = deg_to_rad(30);
  }
  expect_coaxial_balance(t, {60, 0, 60, 0, 60, 0, 75 + 90});
  // The same arm with axis 3 pointing the other way (z_2 flipped: α_2 and α_3 turn by 180°,
  // d_3 changes sign): the same frames at q, joint 3 turning the other way round.
  ftk::DhTable flipped = t;
  flipped.rows[1].alpha = deg_to_rad(-90);
  flipped.rows[2].alpha = deg_to_rad(-90);
  flipped.rows[2].d = -0.4;
  const ftk::Model<7> model_a(t), model_b(flipped);
  ftk::Data<7> a(model_a), b(model_b);
  ftk::forward_kinematics(model_a, a, Vec<7>(t.configuration()));
  ftk::forward_kinematics(model_b, b, Vec<7>(flipped.configuration()));
  ASSERT_TRUE(a.tool.isApprox(b.tool, 1e-12));
  ASSERT_TRUE(a.axes.col(2).isApprox(-b.axes.col(2), 1e-12));
  expect_coaxial_balance(flipped, {60, 0, 60, 0, 60, 0, 75 + 90});
}

}  // namespace ftk_test
