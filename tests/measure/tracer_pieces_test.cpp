// The pieces of the redundancy-1 tracer (ftk/measure/tracer/), each on its own, against
// independent answers: a brute-force distance to segments on the torus, the closed-form
// kinematics of a planar 3-link arm, and a singular configuration of that arm whose four branch
// directions are known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/tracer/branch_probe.hpp"
#include "ftk/measure/tracer/corrector.hpp"
#include "ftk/measure/tracer/coverage.hpp"
#include "ftk/measure/tracer/limit_cut.hpp"
#include "ftk/measure/tracer/manifold_graph.hpp"
#include "ftk/measure/tracer/traced_record.hpp"
#include "ftk/random.hpp"
#include "support/eigen_near.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::kPi;
using ftk::kTwoPi;
using ftk::Task;
using Vec3 = Eigen::Vector3d;
using Corrector = ftk::tracer::Corrector<Task::planar, 3>;

// The tool of a planar 3-link arm in closed form: Σ l_k (cos φ_k, sin φ_k), φ_k = θ_1 + … + θ_k.
Eigen::Vector2d planar_tool(const Vec3& l, const Vec3& q) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double phi = 0;
  for (int k = 0; k < 3; ++k) {
    phi += q[k];
    p += l[k] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  return p;
}

Eigen::Isometry3d point_target(double x, double y) {
  Eigen::Isometry3d x_d = Eigen::Isometry3d::Identity();
  x_d.translation() << x, y, 0;
  return x_d;
}

Vec3 wrapped(Vec3 d) {
  for (int i = 0; i < 3; ++i) d[i] = std::remainder(d[i], kTwoPi);
  return d;
}

// --- TracedRecord: the on-traced test --------------------------------------------------------

// Brute force: the distance from q to many points along each segment (a to a + wrapped(b − a)),
// each compared on the torus.
double brute_distance(const std::vector<std::vector<Vec3>>& polylines, const Vec3& q) {
  double best = ftk::kInf;
  for (const auto& line : polylines)
    for (std::size_t k = 0; k < line.size(); ++k) {
      const Vec3 a = line[k];
      const Vec3 ab = k + 1 < line.size() ? wrapped(line[k + 1] - a) : Vec3::Zero();
      const int samples = k + 1 < line.size() ? 20000 : 0;
      for (int j = 0; j <= samples; ++j) {
        const double t = samples > 0 ? double(j) / samples : 0.0;
        best = std::min(best, wrapped(q - (a + t * ab)).norm());
      }
    }
  return best;
}

TEST(TracedRecord, DistanceMatchesABruteForceDistanceToTheSegmentsOnTheTorus) {
  ftk::Random rng(42);
  std::vector<std::vector<Vec3>> lines(3);
  ftk::tracer::TracedRecord<3> record;
  for (auto& line : lines) {
    record.begin_branch();
    Vec3 p = rng.configuration<3>(3);
    const int count = &line == &lines[2] ? 1 : 12;  // the last polyline is a single point
    for (int k = 0; k < count; ++k) {
      line.push_back(p);
      record.add(p);
      for (int i = 0; i < 3; ++i) p[i] = ftk::wrap_angle(p[i] + 0.15 * rng.normal());
    }
  }
  EXPECT_EQ(record.branches(), 3u);
  EXPECT_EQ(record.samples(), 25u);
  for (int trial = 0; trial < 40; ++trial) {
    // Near a polyline the two agree (a segment of ≤ 0.8 rad sampled 20000 times: the brute
    // force is within 2e-5 of the truth).
    const auto& line = lines[trial % 3];
    const Vec3 near =
        line[trial % line.size()] + 0.3 * Vec3(rng.normal(), rng.normal(), rng.normal());
    EXPECT_NEAR(record.distance(near), brute_distance(lines, near), 3e-5) << "trial " << trial;
    // Far from them the record may measure to another lift of q: never less than the truth.
    const Vec3 far = rng.configuration<3>(3);
    EXPECT_GE(record.distance(far), brute_distance(lines, far) - 3e-5) << "trial " << trial;
  }
}

TEST(TracedRecord, AcrossThePiSeamAndWithAnEarlyStop) {
  ftk::tracer::TracedRecord<3> record;
  EXPECT_EQ(record.distance(Vec3::Zero()), ftk::kInf);  // nothing traced
  record.begin_branch();
  record.add(Vec3(kPi - 0.01, 0, 0));
  record.add(Vec3(-kPi + 0.01, 0, 0));  // a segment of 0.02 rad through ±π
  EXPECT_NEAR(record.distance(Vec3(kPi, 0.001, 0)), 0.001, 1e-12);
  EXPECT_NEAR(record.distance(Vec3(-kPi + 0.01, 0, 0.5)), 0.5, 1e-12);
  record.begin_branch();
  record.add(Vec3(1, 1, 1));
  // The early stop returns a distance below `enough` however far the other polylines are.
  EXPECT_LT(record.distance(Vec3(1, 1, 1.0001), 0.01), 0.01);
  record.clear();
  EXPECT_EQ(record.samples(), 0u);
  EXPECT_EQ(record.distance(Vec3(1, 1, 1)), ftk::kInf);
}

// --- BranchCoverage --------------------------------------------------------------------------

TEST(BranchCoverage, RefinesAnExtremeBetweenSamplesByAParabola) {
  // Joint 0 follows sin(s) sampled every 0.4: the samples miss the maximum 1 at s = π/2 by
  // 1 − sin(1.6) ≈ 4.3e-4; the parabola through three samples is within 5e-5 of it.
  auto at = [](double s) { return Vec3(std::sin(s), 0.1 * s, 0); };
  ftk::tracer::BranchCoverage<3> cov(at(0));
  double sample_max = 0;
  for (int k = 1; k <= 7; ++k) {
    const double s = 0.4 * k;
    cov.step(at(s - 0.4), at(s), 0.4);  // arc length measured in s
    sample_max = std::max(sample_max, std::sin(s));
  }
  EXPECT_GT(1 - sample_max, 4e-4);
  EXPECT_NEAR(cov.hi()[0], 1, 5e-5);
  EXPECT_NEAR(cov.lo()[0], 0, 1e-12);          // the start is the minimum; no turn there
  EXPECT_NEAR(cov.hi()[1], 0.1 * 2.8, 1e-12);  // monotone: the last sample
}

TEST(BranchCoverage, UnwrapsAJointThatCrossesPi) {
  // Joint 0 runs 3.0 → π → -3.0 (wrapped): 2π − 6 rad of the circle, the arc through ±π.
  ftk::tracer::BranchCoverage<3> cov(Vec3(3.0, 0, 0));
  const Vec3 mid(kPi, 0, 0), end(-3.0, 0, 0);
  cov.step(Vec3(3.0, 0, 0), mid, kPi - 3.0);
  cov.step(mid, end, kPi - 3.0);
  std::vector<ftk::ArcSet> sets(3);
  cov.add_to(sets);
  EXPECT_NEAR(sets[0].measure(), kTwoPi - 6.0, 1e-12);
  EXPECT_TRUE(sets[0].contains(kPi, 1e-12));
  EXPECT_FALSE(sets[0].contains(0, 1e-3));
  EXPECT_NEAR(sets[1].measure(), 0, 1e-15);
}

TEST(BranchCoverage, DexterityKeepsTheMinimumAndTheArcBelowTheThreshold) {
  ftk::TraceResult r;
  ftk::tracer::add_dexterity(r, 10, Vec3(1, 2, 3), 5.0, 20.0, 0.5);   // one end above: not below
  ftk::tracer::add_dexterity(r, 10, Vec3(4, 5, 6), 3.0, 5.0, 0.25);   // both below
  ftk::tracer::add_dexterity(r, 10, Vec3(7, 8, 9), 30.0, 3.0, 0.25);  // above again
  EXPECT_EQ(r.min_cond, 3.0);
  EXPECT_EIGEN_NEAR(r.min_cond_theta, Vec3(4, 5, 6), 0);
  EXPECT_EQ(r.arc_length, 1.0);
  EXPECT_EQ(r.arc_below_threshold, 0.25);
}

// --- Corrector (eq. 6) -----------------------------------------------------------------------

TEST(Corrector, ConvergesBackOntoTheSolutionSetFromAPerturbedPoint) {
  const Vec3 l(1.0, 0.8, 0.5);
  const ftk::Model<3> model(planar_three_link(l[0], l[1], l[2]));
  Corrector corrector(model, ftk::TraceOptions{});
  const Vec3 solution(0.4, -0.7, 1.1);
  const Eigen::Vector2d x = planar_tool(l, solution);
  corrector.set_target(point_target(x[0], x[1]));
  ftk::Random rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    Vec3 q = solution + 0.05 * Vec3(rng.normal(), rng.normal(), rng.normal());
    const Vec3 q0 = q;
    ASSERT_TRUE(corrector.correct(q, 0.1)) << "trial " << trial;
    EXPECT_LT((planar_tool(l, q) - x).norm(), 1e-10);
    // The minimum-norm correction stays close to where it started.
    EXPECT_LT((q - q0).norm(), 0.2);
  }
  // A target out of reach: no convergence.
  corrector.set_target(point_target(3, 0));
  Vec3 q = solution;
  EXPECT_FALSE(corrector.correct(q, 0.1));
}

TEST(Corrector, PredictorCorrectorStepsAlongTheCurve) {
  // Reaching the base with three equal links: θ2 = θ3 = 120°, θ1 free. The curve is the
  // straight line θ1 ↦ (θ1, 2π/3, 2π/3), so one step moves γ along (1, 0, 0).
  const ftk::Model<3> model(planar_three_link(1, 1, 1));
  Corrector corrector(model, ftk::TraceOptions{});
  corrector.set_target(point_target(0, 0));
  const Vec3 q(0.3, 2 * kPi / 3, 2 * kPi / 3);
  corrector.evaluate(q);
  Vec3 t(1, 0.2, 0);  // roughly along the curve: orient_tangent replaces it by the null vector
  t.normalize();
  corrector.orient_tangent(t);
  EXPECT_EIGEN_NEAR(t, Vec3(1, 0, 0), 1e-12);
  double gamma = 0.05;
  Vec3 next, v;
  ASSERT_TRUE(corrector.predict_correct(q, t, gamma, 1e-6, std::cos(ftk::deg_to_rad(20)), next, v));
  EXPECT_EQ(gamma, 0.05);  // accepted at once
  EXPECT_EIGEN_NEAR(next, Vec3(0.35, 2 * kPi / 3, 2 * kPi / 3), 1e-10);
  EXPECT_EIGEN_NEAR(v, Vec3(1, 0, 0), 1e-10);
  EXPECT_GT(corrector.sigma_ratio(), 0.1);  // regular: the triangle is equilateral
  EXPECT_FALSE(corrector.in_singular_set());
}

// Along a whole manifold the corrector analyses regular points from J Jᵀ and the others by the
// SVD (docs/theory.md §2, "Regular points without an SVD"); wherever it does, σ_m/σ_1, the
// condition number, the slope of σ_m and the tangent must be an independent SVD's, and close to
// the stretched-out singularity it must have switched to the SVD.
TEST(Corrector, GramAndSvdAnalysesAgreeFromRegularToNearlySingular) {
  const ftk::Model<3> model(planar_three_link(1, 0.8, 0.6));
  Corrector corrector(model, ftk::TraceOptions{});
  int regular = 0, by_svd = 0;
  for (int k = 0; k < 60; ++k) {
    // Targets ever closer to the full reach 2.4, where the arm is stretched out (singular).
    const double reach = 2.4 - std::pow(10.0, -0.1 * k);
    corrector.set_target(point_target(reach, 0));
    Vec3 q(0.05 * (k % 3 - 1), 0.3, -0.2);
    if (!corrector.correct(q, 0.1)) continue;
    const Vec3 t = Vec3(1, 0.3, -0.2).normalized();
    const double slope = corrector.sigma_slope(t);
    (corrector.regular() ? regular : by_svd) += 1;
    const bool was_regular = corrector.regular();
    const double ratio = corrector.sigma_ratio(), cond = corrector.condition();
    // Independent: the SVD of the task Jacobian at q.
    ftk::Data<3> data(model);
    ftk::compute_kinematics(model, data, q);
    const Eigen::Matrix<double, 2, 3> J = data.J.topRows<2>();
    const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(
        J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector2d s = svd.singularValues();
    EXPECT_NEAR(ratio, s[1] / s[0], 1e-12) << k;
    EXPECT_NEAR(cond, s[0] / s[1], 1e-10 * s[0] / s[1]) << k;
    EXPECT_EQ(was_regular, s[1] / s[0] >= ftk::kGramRatio) << k;
    // The slope of σ_2 by central differences along t (on the manifold's tangent plane or not,
    // (2.7) is the directional derivative of σ_2 as a function of θ).
    const auto sigma2 = [&](const Vec3& p) {
      ftk::Data<3> d(model);
      ftk::compute_kinematics(model, d, p);
      return Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>>(d.J.topRows<2>()).singularValues()[1];
    };
    const double h = 1e-6;
    EXPECT_NEAR(slope, (sigma2(q + h * t) - sigma2(q - h * t)) / (2 * h), 1e-6) << k;
    // The tangent: ± the SVD's null vector.
    const Vec3 null = svd.matrixV().col(2);
    Vec3 v = null + Vec3(0.1, 0.1, 0.1);
    corrector.orient_tangent(v);
    EXPECT_NEAR(std::abs(v.dot(null)), 1.0, 1e-12) << k;
  }
  EXPECT_GT(regular, 10);
  EXPECT_GT(by_svd, 10);
}

// --- cut_at_limit ----------------------------------------------------------------------------

TEST(LimitCut, EndsTheStepWhereTheJointReachesItsLimitOnTheManifold) {
  ftk::DhTable table = planar_three_link(1, 1, 1);
  table.rows[0].lower = -1;
  table.rows[0].upper = 0.5;
  const ftk::Model<3> model(table);
  const ftk::JointLimits limits(model, true);
  Corrector corrector(model, ftk::TraceOptions{});
  corrector.set_target(point_target(0, 0));
  const Vec3 q(0.45, 2 * kPi / 3, 2 * kPi / 3);
  Vec3 next(0.55, 2 * kPi / 3, 2 * kPi / 3);
  ASSERT_TRUE(ftk::tracer::cut_at_limit(corrector, limits, 1e-6, q, next));
  EXPECT_NEAR(next[0], 0.5, 1e-15);
  EXPECT_LT(planar_tool(Vec3(1, 1, 1), next).norm(), 1e-10);
  // A step inside the limits is left alone.
  Vec3 inside(0.48, 2 * kPi / 3, 2 * kPi / 3);
  const Vec3 before = inside;
  EXPECT_FALSE(ftk::tracer::cut_at_limit(corrector, limits, 1e-6, q, inside));
  EXPECT_EQ(inside, before);
}

// --- Branch probe at a known crossing --------------------------------------------------------

// Links 1, 1, 1 reaching (1, 0) at θ = (0, π, π): forward, back, forward. Two straight lines of
// solutions cross there: the wrist stays at the base, θ = (s, π, −π − s), and the elbow stays
// at the target, θ = (0, π + s, π). J = [[0 0 0], [1 0 1]] has rank 1, so the probe must find
// the four directions ±(1, 0, −1)/√2 and ±(0, 1, 0).
struct Crossing {
  ftk::Model<3> model{planar_three_link(1, 1, 1)};
  Corrector corrector{model, ftk::TraceOptions{}};
  Vec3 point{0, kPi, kPi};
  Crossing() { corrector.set_target(point_target(1, 0)); }
};

TEST(BranchProbe, FindsTheFourBranchDirectionsAtACrossing) {
  Crossing c;
  const auto probe = ftk::tracer::probe_branches(c.corrector, c.point, 0.01, 0x5eed);
  EXPECT_EQ(probe.rank_deficiency, 1);
  const std::vector<Vec3> expected = {Vec3(1, 0, -1) / std::sqrt(2.0),
                                      -Vec3(1, 0, -1) / std::sqrt(2.0), Vec3(0, 1, 0),
                                      Vec3(0, -1, 0)};
  ASSERT_EQ(probe.dirs.size(), 4u);
  for (const Vec3& e : expected) {
    int matches = 0;
    for (std::size_t k = 0; k < probe.dirs.size(); ++k)
      if ((probe.dirs[k] - e).norm() < 1e-5) {
        ++matches;
        EXPECT_FALSE(probe.singular_set[k]);
        // Newton pulls a probe at radius 0.01 towards the point, but not closer than 0.3·ρ
        // (those are dropped as collapsed).
        const double dist = (probe.starts[k] - c.point).norm();
        EXPECT_GE(dist, 0.003);
        EXPECT_LT(dist, 0.01 + 1e-4);
        EXPECT_LT((planar_tool(Vec3(1, 1, 1), probe.starts[k]) - Eigen::Vector2d(1, 0)).norm(),
                  1e-10);
      }
    EXPECT_EQ(matches, 1) << "direction " << e.transpose();
  }
}

TEST(BranchProbe, AFullyStretchedArmHasNoBranches) {
  // The workspace boundary: the solution set is the single point θ = 0.
  const ftk::Model<3> model(planar_three_link(1, 0.7, 0.4));
  Corrector corrector(model, ftk::TraceOptions{});
  corrector.set_target(point_target(2.1, 0));
  const auto probe = ftk::tracer::probe_branches(corrector, Vec3(Vec3::Zero()), 0.01, 0x5eed);
  EXPECT_TRUE(probe.dirs.empty());
}

TEST(BranchProbe, LocatesTheCrossingFromABranchThatRunsIntoIt) {
  // On the first line at s = 5e-4 from the crossing, heading for it. Along the line σ_m/σ_1 is
  // about 0.7·|sin s|, so Newton's first step lands within s³/3 ≈ 4e-11 of the point, on the
  // other side, where σ_m grows again: the point is found.
  Crossing c;
  const Vec3 dir = Vec3(1, 0, -1) / std::sqrt(2.0);
  const Vec3 start = c.point + 5e-4 * std::sqrt(2.0) * dir;  // (5e-4, π, π − 5e-4)
  Vec3 q = start;
  c.corrector.evaluate(q);
  ASSERT_TRUE(ftk::tracer::locate_singular(c.corrector, q, Vec3(-dir), 0.01, 1e-9));
  EXPECT_LT(wrapped(q - c.point).norm(), 1e-9);
  EXPECT_LE(c.corrector.sigma_ratio(), 1e-9);
  // With a reach of 1e-5 it may not go further than 2e-5 from where it started: no point.
  q = start;
  c.corrector.evaluate(q);
  EXPECT_FALSE(ftk::tracer::locate_singular(c.corrector, q, Vec3(-dir), 1e-5, 1e-9));
}

// --- ManifoldGraph ---------------------------------------------------------------------------

TEST(ManifoldGraph, UnionFindCountsJoinedManifoldsOnce) {
  ftk::tracer::ManifoldGraph<3> g;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(g.add_manifold(), k);
  EXPECT_EQ(g.count_manifolds(), 5);
  g.join(3, 1);
  g.join(4, 3);
  EXPECT_EQ(g.count_manifolds(), 3);  // {0}, {1, 3, 4}, {2}
  EXPECT_EQ(g.root(4), 1);            // the smallest id represents its component
  EXPECT_EQ(g.root(2), 2);
  g.join(1, 4);  // already one: nothing changes
  EXPECT_EQ(g.count_manifolds(), 3);
  g.join(2, 0);
  g.join(4, 2);
  EXPECT_EQ(g.count_manifolds(), 1);
  EXPECT_EQ(g.root(3), 0);
  g.clear();
  EXPECT_EQ(g.count_manifolds(), 0);
}

TEST(ManifoldGraph, FindsNodesOnTheTorusAndMarksTheBranchAnArrivalCameBy) {
  ftk::tracer::ManifoldGraph<3> g;
  ftk::tracer::Node<3> node;
  node.theta = Vec3(kPi - 1e-7, 0, 0);
  node.dirs = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};
  node.starts = node.dirs;
  node.visited.assign(4, false);
  node.singular_set.assign(4, false);
  EXPECT_EQ(g.add_node(node), 0);
  EXPECT_EQ(g.find_node(Vec3(-kPi + 1e-7, 0, 0)), 0);  // across the seam
  EXPECT_EQ(g.find_node(Vec3(kPi, 1e-4, 0)), -1);
  // Arriving along +x the branch came in by the one that leaves along −x.
  g.mark_arrival(0, Vec3(1, 0, 0));
  EXPECT_EQ(g.node(0).visited, (std::vector<bool>{false, true, false, false}));
  // 50° from every direction: nothing marked.
  const double a = ftk::deg_to_rad(50);
  g.mark_arrival(0, Vec3(std::cos(a), 0, std::sin(a)));
  EXPECT_EQ(g.node(0).visited, (std::vector<bool>{false, true, false, false}));
  g.mark_arrival(-1, Vec3(1, 0, 0));  // no node: ignored
}

TEST(BranchQueue, RegularBranchesFirstThenSingularSetWalksInOrder) {
  ftk::tracer::BranchQueue queue;
  EXPECT_TRUE(queue.empty());
  queue.push({0, 0}, true);
  queue.push({0, 1}, false);
  queue.push({1, 0}, true);
  queue.push({1, 1}, false);
  std::vector<std::pair<int, int>> order;
  while (!queue.empty()) {
    const ftk::tracer::Job j = queue.pop();
    order.push_back({j.node, j.dir});
  }
  EXPECT_EQ(order, (std::vector<std::pair<int, int>>{{0, 1}, {1, 1}, {0, 0}, {1, 0}}));
}

}  // namespace ftk_test
