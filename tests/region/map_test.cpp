// The region map (ftk/region/map.hpp) of a planar 3-link arm (task planar, r = 1) against a
// brute force that shares no code with the measure: per location and joint, a fine grid of
// locked angles, each decided by the closed-form reachability of the two-link arm that is left
// (the triangle inequality). Then: one location is the measure there bit for bit (what
// ftk_analyze reports), the map does not depend on the threads or on where a shard starts, and
// unreachable and singular locations are results, not errors.
#include "ftk/region/map.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>

#include "ftk/measure/size.hpp"
#include "ftk/region/locations.hpp"
#include "support/baselines.hpp"
#include "support/expect_throw.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::kPi;
using ftk::kTwoPi;
using Links = std::array<double, 3>;
constexpr Links kLinks = {1.0, 0.8, 0.5};

/// Whether the planar arm `l` reaches p with joint i locked at phi, in closed form: what is
/// left is a two-link arm (of lengths a, b) turning about a point at distance r from p, which
/// reaches p iff |a − b| ≤ r ≤ a + b.
bool reaches_locked(const Links& l, const Eigen::Vector2d& p, int i, double phi) {
  const auto two_link = [](double a, double b, double r) {
    return std::abs(a - b) <= r && r <= a + b;
  };
  switch (i) {
    case 0:  // link 1 fixed at phi: links 2 and 3 reach p from its end
      return two_link(l[1], l[2],
                      (p - l[0] * Eigen::Vector2d(std::cos(phi), std::sin(phi))).norm());
    case 1:  // links 1 and 2 rigid at relative angle phi: one link of length |l1 + l2 e^{iφ}|
      return two_link(std::hypot(l[0] + l[1] * std::cos(phi), l[1] * std::sin(phi)), l[2],
                      p.norm());
    default:  // links 2 and 3 rigid
      return two_link(l[0], std::hypot(l[1] + l[2] * std::cos(phi), l[2] * std::sin(phi)),
                      p.norm());
  }
}

constexpr int kCells = 3600;  // locked angles per joint: 0.1°

/// Joint i's range at p: the share of the kCells locked angles that reach p, times 2π.
double brute_range(const Links& l, const Eigen::Vector2d& p, int i) {
  int reached = 0;
  for (int k = 0; k < kCells; ++k)
    reached += reaches_locked(l, p, i, -kPi + (k + 0.5) * kTwoPi / kCells);
  return kTwoPi * reached / kCells;
}

/// Per joint, the measured range may differ from the brute force's by a cell at each of its
/// (at most four) boundaries, 4 · 2π/3600 = 0.007 rad, plus the tracer's error at the extremes
/// (measured: at most 0.0031 rad over this grid).
constexpr double kRangeTolerance = 0.01;

ftk::Model<> planar_model() {
  return ftk::Model<>(planar_three_link(kLinks[0], kLinks[1], kLinks[2]));
}

ftk::MapResult map_planar(const ftk::Region& region, const ftk::MapOptions& options,
                          const Eigen::Vector3d& reference = Eigen::Vector3d(0.3, 1.2, -0.7)) {
  const ftk::Model<> model = planar_model();
  return ftk::map_locations<ftk::Task::planar, Eigen::Dynamic>(model, reference, region, options);
}

ftk::Region planar_grid(const char* text) {
  return ftk::grid_locations(ftk::parse_grid(text), ftk::Task::planar, Eigen::Matrix3d::Identity());
}

void expect_brute_force(const ftk::MapResult& map, double tau) {
  const double full = (1 - tau) * kTwoPi;
  int reachable = 0;
  double fractions = 0;
  for (const ftk::LocationResult& r : map.locations) {
    const Eigen::Vector2d p = r.location.translation().head<2>();
    SCOPED_TRACE("location (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    ASSERT_TRUE(r.measured);
    // Reachable: within the annulus 0 ≤ |p| ≤ 2.3 (the links cannot fold to more than 0).
    const bool inside = p.norm() <= kLinks[0] + kLinks[1] + kLinks[2];
    ASSERT_EQ(r.reachable, inside);
    if (!inside) continue;
    ++reachable;
    double size = 0;
    for (int i = 0; i < 3; ++i) {
      const double expected = brute_range(kLinks, p, i);
      size += expected;
      EXPECT_NEAR(r.size.ranges[i], expected, kRangeTolerance) << "joint " << i + 1;
      if (std::abs(expected - full) > kRangeTolerance) {
        EXPECT_EQ(r.joint_fault_tolerant[i], expected >= full) << "joint " << i + 1;
      }
    }
    if (std::abs(size - 3 * full) > 3 * kRangeTolerance) {
      EXPECT_EQ(r.fault_tolerant, size >= 3 * full);
    }
    fractions += size / (3 * kTwoPi);
  }
  EXPECT_EQ(map.summary.reachable, reachable);
  ASSERT_TRUE(map.summary.mean_fraction);
  EXPECT_NEAR(*map.summary.mean_fraction, fractions / reachable, kRangeTolerance / kTwoPi);
}

TEST(MapRegion, PlanarArmMatchesTheBruteForceColdAndWarm) {
  // 81 points 0.6 m apart over ±2.4 m: the base (0, 0), where joint 1 alone turns freely, the
  // corners beyond the reach of 2.3 m, and everything between.
  const ftk::Region region = planar_grid("-2.4:2.4:9,-2.4:2.4:9");
  ftk::MapOptions options;
  options.tolerance = 0.05;
  for (const bool warm : {false, true}) {
    SCOPED_TRACE(warm ? "warm" : "cold");
    options.warm_start = warm;
    const ftk::MapResult map = map_planar(region, options);
    EXPECT_EQ(map.dof, 3);
    EXPECT_EQ(map.redundancy, 1);
    EXPECT_FALSE(map.interrupted);
    expect_brute_force(map, options.tolerance);
    int warmed = 0;
    for (const ftk::LocationResult& r : map.locations) warmed += r.warm;
    // Chunks of 16: the first of each is cold, and warm starts come from a reachable neighbour
    // within 0.2 m only — none in a grid 0.6 m apart.
    EXPECT_EQ(warmed, 0);
  }
  // A grid fine enough to warm up: 0.05 m apart, through the base, joint 1's full range there.
  options.warm_start = true;
  const ftk::MapResult fine = map_planar(planar_grid("-0.4:0.4:17,0:0:1"), options);
  int warmed = 0;
  for (const ftk::LocationResult& r : fine.locations) warmed += r.warm;
  EXPECT_EQ(warmed, 15);  // a chunk of 16, warm after its first, and a chunk of 1
  expect_brute_force(fine, options.tolerance);
  // The cell of a line of points is its spacing: the fault-tolerant "volume" is a length.
  EXPECT_EQ(fine.summary.cell_dimension, 1);
  EXPECT_NEAR(*fine.summary.fault_tolerant_measure, 0.05 * fine.summary.fault_tolerant, 1e-15);
}

TEST(MapRegion, OneLocationIsTheMeasureThereBitForBit) {
  const ftk::Model<> model = planar_model();
  // A regular configuration, and a singular one inside the workspace (links folded onto one
  // line), where two manifolds of the location join.
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.3, 1.2, -0.7), Eigen::Vector3d(0.3, kPi, 0)}) {
    ftk::Region region;
    region.locations = {tool_pose(model, q)};
    const ftk::MapResult map =
        ftk::map_locations<ftk::Task::planar, Eigen::Dynamic>(model, q, region, {});
    // What ftk::analyze (and ftk_analyze) compute at q with the default options.
    const ftk::SizeResult expected =
        ftk::measure_size<ftk::Task::planar, Eigen::Dynamic>(model, Eigen::VectorXd(q), {});
    const ftk::LocationResult& r = map.locations[0];
    ASSERT_TRUE(r.reachable);
    EXPECT_EQ(r.q, q);
    EXPECT_EQ(r.size.size, expected.size);
    EXPECT_EQ(r.size.ranges, expected.ranges);
    EXPECT_EQ(r.size.manifolds, expected.manifolds);
    EXPECT_EQ(r.size.singular_points, expected.singular_points);
    EXPECT_EQ(r.size.min_cond, expected.min_cond);
    EXPECT_EQ(map.summary.worst, 0);
  }
}

TEST(MapRegion, DoesNotDependOnThreadsOrWhereAShardStarts) {
  // Rows of 6 points 0.1 m apart, 0.52 m from the end of a row to the start of the next.
  const ftk::Region region = planar_grid("0.5:1:6,-0.2:0.2:4");
  ftk::MapOptions options;
  options.chunk = 4;
  const ftk::MapResult one = map_planar(region, options);
  options.threads = 3;
  const ftk::MapResult three = map_planar(region, options);
  // Locations 8..15 on their own: a shard that starts at a chunk boundary.
  ftk::Region shard;
  shard.locations.assign(region.locations.begin() + 8, region.locations.begin() + 16);
  const ftk::MapResult part = map_planar(shard, options);
  int warmed = 0;
  for (std::size_t i = 0; i < region.size(); ++i) {
    const ftk::LocationResult& a = one.locations[i];
    const ftk::LocationResult& b = three.locations[i];
    warmed += a.warm;
    ASSERT_TRUE(a.reachable && b.reachable);
    EXPECT_EQ(a.q, b.q) << i;
    EXPECT_EQ(a.size.ranges, b.size.ranges) << i;
    EXPECT_EQ(a.size.min_cond, b.size.min_cond) << i;
    if (i >= 8 && i < 16) {
      EXPECT_EQ(a.q, part.locations[i - 8].q) << i;
      EXPECT_EQ(a.size.ranges, part.locations[i - 8].size.ranges) << i;
    }
  }
  // 6 chunks of 4, each warm after its first, but for the starts of rows 2 and 4 (indices 6 and
  // 18) inside a chunk.
  EXPECT_EQ(warmed, 16);
}

TEST(MapRegion, UnreachableAndSingularLocationsAreResults) {
  const ftk::Model<> model = planar_model();
  const Eigen::Vector3d stretched = Eigen::Vector3d::Zero();
  ftk::Region region;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.4, 0, 0;  // beyond the reach of 2.3 m
  region.locations = {far, tool_pose(model, stretched)};
  const ftk::MapResult map =
      ftk::map_locations<ftk::Task::planar, Eigen::Dynamic>(model, stretched, region, {});
  const ftk::LocationResult& out = map.locations[0];
  EXPECT_TRUE(out.measured);
  EXPECT_FALSE(out.reachable);
  EXPECT_FALSE(out.fault_tolerant);
  EXPECT_EQ(out.fraction(), 0);
  EXPECT_DOUBLE_EQ(out.size.optimal_size, 3 * kTwoPi);
  // Stretched out, the arm reaches (2.3, 0) in one configuration only: every range is 0.
  const ftk::LocationResult& edge = map.locations[1];
  ASSERT_TRUE(edge.reachable);
  EXPECT_LT(edge.size.size, 1e-3);  // as the tracer's own test of a stretched arm
  EXPECT_FALSE(edge.fault_tolerant);
  EXPECT_EQ(map.summary.measured, 2);
  EXPECT_EQ(map.summary.reachable, 1);
  EXPECT_DOUBLE_EQ(*map.summary.reachability, 0.5);
  EXPECT_EQ(map.summary.worst, 1);
  EXPECT_DOUBLE_EQ(*map.summary.fault_tolerant_fraction, 0);
}

TEST(MapRegion, AStopLeavesTheLocationsUnmeasured) {
  std::atomic<bool> stop{true};
  ftk::MapOptions options;
  options.stop = &stop;
  const ftk::MapResult map = map_planar(planar_grid("0:1:3,0:1:3"), options);
  EXPECT_TRUE(map.interrupted);
  for (const ftk::LocationResult& r : map.locations) EXPECT_FALSE(r.measured);
  EXPECT_EQ(map.summary.measured, 0);
  EXPECT_FALSE(map.summary.reachability);
}

TEST(MapRegion, RejectsBadInput) {
  ftk::Region region = planar_grid("0:1:2,0:0:1");
  region.configurations = {Eigen::Vector3d::Zero()};
  EXPECT_THROW_MSG(map_planar(region, {}), ftk::InvalidArgument,
                   "1 configurations for 2 locations");
  region.configurations.clear();
  region.locations[1].translation().x() = std::nan("");
  EXPECT_THROW_MSG(map_planar(region, {}), ftk::InvalidArgument, "location 1 is not finite");
}

}  // namespace ftk_test
