// The redundancy-1 tracer against cases whose answer is known in closed form, and against the
// reference figures of docs/theory.md §4 (re-measured independently; ±0.05 rad per joint).
#include "ftk/measure/manifold_tracer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/ik.hpp"
#include "ftk/measure/all_manifolds.hpp"
#include "support/baselines.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::kPi;
using ftk::kTwoPi;

Eigen::Isometry3d point_target(double x, double y) {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << x, y, 0;
  return x_d;
}

// A solution of the planar 3-link arm reaching (r, 0), by elementary geometry: put the elbow
// (after link 1) at angle phi, then solve the 2-link sub-problem in closed form.
Eigen::Vector3d planar_solution(double l1, double l2, double l3, double r, double phi) {
  const Eigen::Vector2d e(l1 * std::cos(phi), l1 * std::sin(phi));
  const Eigen::Vector2d d = Eigen::Vector2d(r, 0) - e;
  const double c3 = (d.squaredNorm() - l2 * l2 - l3 * l3) / (2 * l2 * l3);
  const double t3 = std::acos(std::clamp(c3, -1.0, 1.0));
  const double t2 =
      std::atan2(d.y(), d.x()) - std::atan2(l3 * std::sin(t3), l2 + l3 * std::cos(t3)) - phi;
  return {phi, t2, t3};
}

ftk::TraceResult measure_planar(double l1, double l2, double l3, double r, double phi,
                                int ik_starts) {
  const ftk::Model<3> model(planar_three_link(l1, l2, l3));
  ftk::ManifoldsOptions options;
  options.ik_starts = ik_starts;
  return ftk::trace_manifolds<ftk::Task::planar, 3>(model, point_target(r, 0),
                                                    planar_solution(l1, l2, l3, r, phi), options);
}

// Joint 1 of a planar 3-link arm reaching distance r: the elbow at distance l1 from the base
// must lie within [|l2 - l3|, l2 + l3] of the target, so cos θ1 ∈ [c_lo, c_hi] with
// c = (r² + l1² - ρ²) / (2 r l1); the set of such θ1 has measure 2 (acos c_lo - acos c_hi).
double planar_joint1_range(double l1, double l2, double l3, double r) {
  const auto c = [&](double rho) {
    return std::clamp((r * r + l1 * l1 - rho * rho) / (2 * r * l1), -1.0, 1.0);
  };
  return 2 * (std::acos(c(l2 + l3)) - std::acos(c(std::abs(l2 - l3))));
}

TEST(ManifoldTracer, PlanarArmJoint1RangeFollowsTheTriangleInequality) {
  struct Case {
    double l1, l2, l3, r;
  };
  for (const Case& k :
       {Case{1.0, 0.8, 0.5, 1.2}, Case{1.0, 0.7, 0.6, 0.4}, Case{0.5, 1.0, 0.8, 1.5},
        Case{1.2, 0.5, 0.4, 1.0}, Case{1.0, 1.0, 0.3, 1.9}}) {
    const double expected = planar_joint1_range(k.l1, k.l2, k.l3, k.r);
    // A start inside the admissible band of θ1: the middle of [acos c_hi, acos c_lo].
    const double c_hi = std::clamp(
        (k.r * k.r + k.l1 * k.l1 - (k.l2 - k.l3) * (k.l2 - k.l3)) / (2 * k.r * k.l1), -1.0, 1.0);
    const double c_lo = std::clamp(
        (k.r * k.r + k.l1 * k.l1 - (k.l2 + k.l3) * (k.l2 + k.l3)) / (2 * k.r * k.l1), -1.0, 1.0);
    const double phi = 0.5 * (std::acos(c_hi) + std::acos(c_lo));
    const ftk::TraceResult m = measure_planar(k.l1, k.l2, k.l3, k.r, phi, 16);
    EXPECT_NEAR(m.range(0), expected, 1e-3)
        << "l = " << k.l1 << ", " << k.l2 << ", " << k.l3 << ", r = " << k.r;
    EXPECT_TRUE(m.complete);
  }
}

TEST(ManifoldTracer, ThreeEqualLinksAtTheBaseFixJoints2And3At120Degrees) {
  // Reaching the base point with three equal links closes an equilateral triangle: θ2 and θ3
  // are ±120° on the two manifolds, θ1 turns all the way round.
  const ftk::Model<3> model(planar_three_link(1, 1, 1));
  const Eigen::Vector3d q(0.3, 2 * kPi / 3, 2 * kPi / 3);
  ftk::ManifoldsOptions options;
  options.ik_starts = 32;
  const ftk::TraceResult m =
      ftk::trace_manifolds<ftk::Task::planar, 3>(model, point_target(0, 0), q, options);
  EXPECT_NEAR(m.range(0), kTwoPi, 1e-9);
  EXPECT_NEAR(m.range(1), 0, 1e-6);
  EXPECT_NEAR(m.range(2), 0, 1e-6);
  EXPECT_EQ(m.manifolds, 2);
  for (int j = 1; j < 3; ++j) {
    EXPECT_TRUE(m.sets[j].contains(2 * kPi / 3, 1e-6));
    EXPECT_TRUE(m.sets[j].contains(-2 * kPi / 3, 1e-6));
    EXPECT_FALSE(m.sets[j].contains(0, 1e-3));
  }
}

TEST(ManifoldTracer, WorkspaceBoundaryGivesASinglePoint) {
  // Fully stretched: the only solution is θ = 0; the manifold is one point, the size 0.
  const ftk::Model<3> model(planar_three_link(1, 0.7, 0.4));
  ftk::ManifoldsOptions options;
  options.ik_starts = 8;
  const ftk::TraceResult m = ftk::trace_manifolds<ftk::Task::planar, 3>(
      model, point_target(2.1, 0), Eigen::Vector3d::Zero(), options);
  EXPECT_NEAR(m.size(), 0, 1e-3);
  EXPECT_FALSE(std::isnan(m.size()));
}

template <ftk::Task T, int N>
ftk::TraceResult measure_table(const ftk::DhTable& table, int ik_starts) {
  const ftk::Model<N> model(table);
  ftk::Data<N> data(model);
  const Eigen::Matrix<double, N, 1> q = table.configuration();
  ftk::forward_kinematics(model, data, q);
  ftk::ManifoldsOptions options;
  options.ik_starts = ik_starts;
  return ftk::trace_manifolds<T, N>(model, data.tool, q, options);
}

void expect_ranges(const ftk::TraceResult& m, std::initializer_list<double> ranges, double size) {
  int i = 0;
  for (double r : ranges) {
    EXPECT_NEAR(m.range(i), r, 0.05) << "joint " << i + 1;
    ++i;
  }
  EXPECT_NEAR(m.size(), size, 0.05);
}

TEST(ManifoldTracer, FourJointArmManifoldThroughTheTableConfiguration) {
  const auto m = measure_table<ftk::Task::position, 4>(baseline("4dof.csv"), 0);
  expect_ranges(m, {kTwoPi, 1.37, 2.22, 2.09}, 11.96);
}

TEST(ManifoldTracer, FourJointArmAllManifoldsOfTheTableLocation) {
  const auto m = measure_table<ftk::Task::position, 4>(baseline("4dof.csv"), 32);
  expect_ranges(m, {kTwoPi, 2.34, 2.22, 3.82}, 14.67);
  EXPECT_GE(m.manifolds, 2);
}

TEST(ManifoldTracer, Pa10AtItsTableConfiguration) {
  const auto m = measure_table<ftk::Task::pose, 7>(baseline("pa10.csv"), 0);
  expect_ranges(m, {kTwoPi, kTwoPi, kTwoPi, 0, kTwoPi, 4.48, kTwoPi}, 35.90);
  EXPECT_GE(m.singular_points.size(), 1u);
  EXPECT_TRUE(m.singular_points.front().in_singular_set);  // the torus of docs/theory.md §3
  EXPECT_EQ(m.singular_points.front().rank_deficiency, 2);
}

TEST(ManifoldTracer, DeterministicAndFixedDynamicAgree) {
  const ftk::DhTable table = baseline("4dof.csv");
  const auto a = measure_table<ftk::Task::position, 4>(table, 16);
  const auto b = measure_table<ftk::Task::position, 4>(table, 16);
  const auto c = measure_table<ftk::Task::position, Eigen::Dynamic>(table, 16);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(a.size(), c.size(), 1e-9);
}

TEST(ManifoldTracer, RejectsBadStartsWithoutTracing) {
  const ftk::DhTable table = baseline("4dof.csv");
  const ftk::Model<4> model(table);
  ftk::ManifoldTracer<ftk::Task::position, 4> tracer(model);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 100, 0, 0;  // unreachable
  tracer.reset(far);
  EXPECT_FALSE(tracer.trace_manifold(Eigen::Vector4d::Zero()));
  EXPECT_FALSE(tracer.trace_manifold(Eigen::Vector4d::Constant(std::nan(""))));
  EXPECT_EQ(tracer.result().size(), 0);
  EXPECT_THROW((ftk::ManifoldTracer<ftk::Task::pose, 4>(model)), ftk::InvalidArgument);
}

TEST(ManifoldTracer, ZeroLengthLinksGiveADefinedResult) {
  ftk::DhTable t = planar_three_link(1, 0, 1);  // a zero-length middle link
  const ftk::Model<3> model(t);
  ftk::ManifoldsOptions options;
  options.ik_starts = 8;
  const auto m = ftk::trace_manifolds<ftk::Task::planar, 3>(
      model, point_target(1.2, 0.3), Eigen::Vector3d(0.2, 0.1, -0.5), options);
  EXPECT_FALSE(std::isnan(m.size()));
  EXPECT_GE(m.size(), 0);
  EXPECT_LE(m.size(), 3 * kTwoPi + 1e-12);
}

}  // namespace ftk_test
