// The region's locations (grid, CSV file, around a centre, sampled configurations) and the region
// figures, against values worked out by hand in each test.
#include "ftk/region/locations.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ftk/region/map.hpp"
#include "support/expect_throw.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

TEST(Grid, ParsesAxesAndLaysThePointsXFastest) {
  const ftk::Grid grid = ftk::parse_grid(" 0:1:3 , -1:1:2,0.5:0.5:1");
  ASSERT_EQ(grid.axes.size(), 3u);
  EXPECT_EQ(grid.count(), 6);
  const ftk::Region r = ftk::grid_locations(grid, ftk::Task::position, Eigen::Matrix3d::Identity());
  ASSERT_EQ(r.size(), 6u);
  const double expected[6][3] = {{0, -1, 0.5}, {0.5, -1, 0.5}, {1, -1, 0.5},
                                 {0, 1, 0.5},  {0.5, 1, 0.5},  {1, 1, 0.5}};
  for (int k = 0; k < 6; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.locations[k].translation()[c], expected[k][c]);
  // Two axes with more than one point: a plane, cells of 0.5 m × 2 m.
  ASSERT_TRUE(r.cell_measure);
  EXPECT_DOUBLE_EQ(*r.cell_measure, 1.0);
  EXPECT_EQ(r.cell_dimension, 2);
}

TEST(Grid, TakesTheOrientationGivenAndKnowsItsCellVolume) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const ftk::Region r =
      ftk::grid_locations(ftk::parse_grid("0:0.2:3,0:0.1:2,1:1.4:5"), ftk::Task::pose, R);
  EXPECT_EQ(r.size(), 30u);
  for (const Eigen::Isometry3d& x : r.locations) EXPECT_EQ(x.linear(), R);
  EXPECT_EQ(r.locations.back().translation(), Eigen::Vector3d(0.2, 0.1, 1.4));
  EXPECT_NEAR(*r.cell_measure, 0.1 * 0.1 * 0.1, 1e-15);
  EXPECT_EQ(r.cell_dimension, 3);
}

TEST(Grid, PlanarTakesTwoAxesAndTheOrientationTaskNone) {
  const ftk::Region r = ftk::grid_locations(ftk::parse_grid("-1:1:5,0:2:3"), ftk::Task::planar,
                                            Eigen::Matrix3d::Identity());
  EXPECT_EQ(r.size(), 15u);
  EXPECT_EQ(r.locations[7].translation(), Eigen::Vector3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(*r.cell_measure, 0.5);
  EXPECT_EQ(r.cell_dimension, 2);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_THROW_MSG(ftk::grid_locations(ftk::parse_grid("0:1:2,0:1:2,0:1:2"), ftk::Task::planar, I),
                   ftk::InvalidArgument, "planar task has no z");
  EXPECT_THROW_MSG(ftk::grid_locations(ftk::parse_grid("0:1:2,0:1:2"), ftk::Task::position, I),
                   ftk::InvalidArgument, "position task needs three axes");
  EXPECT_THROW_MSG(
      ftk::grid_locations(ftk::parse_grid("0:1:2,0:1:2,0:0:1"), ftk::Task::orientation, I),
      ftk::InvalidArgument, "orientation task has no position");
}

TEST(Grid, RejectsBadTextSayingWhichAxis) {
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3"), ftk::InvalidArgument, "got 1 axis in '0:1:3'");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,0:1:3,0:1:3,0:1:3"), ftk::InvalidArgument, "4 axes");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,0:1,0:1:3"), ftk::InvalidArgument,
                   "axis y '0:1' is not LO:HI:COUNT");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,0:1:3,a:1:3"), ftk::InvalidArgument,
                   "axis z: LO 'a' is not a finite number");
  EXPECT_THROW_MSG(ftk::parse_grid("0:nan:3,0:1:3,0:1:3"), ftk::InvalidArgument,
                   "axis x: HI 'nan'");
  for (const char* count : {"0", "2.5", "-1", "x", "2e6"})
    EXPECT_THROW_MSG(ftk::parse_grid(std::string("0:1:") + count + ",0:1:3,0:1:3"),
                     ftk::InvalidArgument, "axis x: COUNT '", "' is not a whole number");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,1:0:3,0:1:3"), ftk::InvalidArgument,
                   "axis y: LO 1 is above HI 0");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,0:1:1,0:1:3"), ftk::InvalidArgument,
                   "axis y: a COUNT of 1");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:3,0:1:3,2:2:4"), ftk::InvalidArgument,
                   "axis z: LO = HI gives a single value");
  EXPECT_THROW_MSG(ftk::parse_grid("0:1:1000,0:1:1001"), ftk::InvalidArgument,
                   "the grid has 1001000 points; at most 1000000");
}

TEST(LocationsCsv, ReadsRowsOfThreeAndSevenWithCommentsAndAHeader) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::string text =
      "\xEF\xBB\xBF# a region\r\n"
      "x_m,y_m,z_m,qw,qx,qy,qz\r\n"
      "\n"
      " 1, 2 ,3, 0.70710678, 0.70710678, 0, 0  # turned 90 deg about x\r\n"
      "-1e-1,0,0,1,0,0,0\n";
  const ftk::Region r = ftk::parse_locations_csv(text, "region.csv", R);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.locations[0].translation(), Eigen::Vector3d(1, 2, 3));
  const Eigen::Matrix3d Rx =
      Eigen::AngleAxisd(ftk::kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(r.locations[0].linear().isApprox(Rx, 1e-12));
  EXPECT_EQ(r.locations[1].translation(), Eigen::Vector3d(-0.1, 0, 0));
  EXPECT_TRUE(r.locations[1].linear().isIdentity(0));
  // Rows of three take the default orientation; no header is needed.
  const ftk::Region three = ftk::parse_locations_csv("0,0,1\n2,0,1\n", "r.csv", R);
  ASSERT_EQ(three.size(), 2u);
  EXPECT_EQ(three.locations[1].linear(), R);
  EXPECT_FALSE(three.cell_measure);
}

TEST(LocationsCsv, NamesTheFileLineAndColumnOfWhatIsWrong) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const auto parse = [&](const char* text) { return ftk::parse_locations_csv(text, "r.csv", I); };
  EXPECT_THROW_MSG(parse("# nothing\n\n"), ftk::ParseError, "r.csv:2: error: no locations");
  EXPECT_THROW_MSG(parse("0,0,0\n1,2\n"), ftk::ParseError,
                   "r.csv:2: error: expected 3 numbers x,y,z or 7", "got 2 cells");
  EXPECT_THROW_MSG(parse("0,0,0\n1, 2,abc\n"), ftk::ParseError,
                   "r.csv:2:6: error: z 'abc' is not a number");
  EXPECT_THROW_MSG(parse("0,0,inf\n"), ftk::ParseError, "r.csv:1:5: error: z 'inf' is not finite");
  EXPECT_THROW_MSG(parse("x,y,z\n1,2,3,1,0,0,0\n"), ftk::ParseError,
                   "r.csv:2: error: expected 3 numbers x,y,z, got 7");
  EXPECT_THROW_MSG(parse("a,b,c\n"), ftk::ParseError, "r.csv:1:1: error: expected a header");
  EXPECT_THROW_MSG(parse("1,2,3,2,0,0,0\n"), ftk::ParseError,
                   "r.csv:1:7: error: the quaternion qw,qx,qy,qz has norm 2, not 1");
  EXPECT_THROW_MSG(parse("1,2,3e7\n"), ftk::ParseError, "r.csv:1:5: error: z is ",
                   "ftk accepts lengths up to");
  EXPECT_THROW_MSG(ftk::read_locations_csv("no/such/region.csv", I), ftk::ParseError,
                   "no/such/region.csv: error: no such file");
}

TEST(Around, StaysWithinTheRadiusAndAngleAndEachLocationIsItsOwnStream) {
  Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();
  centre.translation() << 0.3, -0.2, 1.0;
  centre.linear() =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const double radius = 0.05, angle = ftk::deg_to_rad(5);
  const ftk::Region r = ftk::around_locations(centre, ftk::Task::pose, 200, radius, angle, 7);
  ASSERT_EQ(r.size(), 200u);
  double farthest = 0, widest = 0;
  for (const Eigen::Isometry3d& x : r.locations) {
    const double d = (x.translation() - centre.translation()).norm();
    const double a = Eigen::AngleAxisd(x.linear() * centre.linear().transpose()).angle();
    EXPECT_LE(d, radius);
    EXPECT_LE(a, angle + 1e-12);
    farthest = std::max(farthest, d);
    widest = std::max(widest, a);
  }
  // Uniform in the ball: of 200 points, some lie in the outer shell (P(none beyond 0.9 R) =
  // 0.729^200).
  EXPECT_GT(farthest, 0.9 * radius);
  EXPECT_GT(widest, 0.9 * angle);
  const ftk::Region fewer = ftk::around_locations(centre, ftk::Task::pose, 3, radius, angle, 7);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fewer.locations[k].isApprox(r.locations[k], 0));
  const ftk::Region other = ftk::around_locations(centre, ftk::Task::pose, 3, radius, angle, 8);
  EXPECT_FALSE(other.locations[0].isApprox(r.locations[0], 0));
}

TEST(Around, PlanarStaysInTheDiscAndPositionKeepsTheOrientation) {
  Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();
  centre.translation() << 1, 2, 3;
  const ftk::Region planar = ftk::around_locations(centre, ftk::Task::planar, 50, 0.1, 1, 1);
  const ftk::Region position = ftk::around_locations(centre, ftk::Task::position, 50, 0.1, 1, 1);
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(planar.locations[k].translation().z(), 3);
    EXPECT_LE((planar.locations[k].translation() - centre.translation()).norm(), 0.1);
    EXPECT_TRUE(position.locations[k].linear().isIdentity(0));
  }
}

TEST(Sample, TheLocationsAreTheToolPosesOfTheirConfigurations) {
  ftk::DhTable table = planar_three_link(1, 0.8, 0.5);
  for (int i = 0; i < 3; ++i) {
    table.rows[i].lower = ftk::deg_to_rad(-30);
    table.rows[i].upper = ftk::deg_to_rad(60);
  }
  const ftk::Region r = ftk::sample_locations(table, 20, 3, true);
  ASSERT_EQ(r.size(), 20u);
  ASSERT_EQ(r.configurations.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd& q = r.configurations[k];
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(q[i], ftk::deg_to_rad(-30));
      EXPECT_LE(q[i], ftk::deg_to_rad(60));
    }
    // The tool of a planar arm: Σ l_i (cos, sin)(θ_1 + … + θ_i).
    const double l[3] = {1, 0.8, 0.5};
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double phi = 0;
    for (int i = 0; i < 3; ++i) {
      phi += q[i];
      p += l[i] * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    }
    EXPECT_LT((r.locations[k].translation() - p).norm(), 1e-14);
  }
}

ftk::LocationResult reached(double size, double optimal, std::vector<double> ranges, double tau) {
  ftk::LocationResult r;
  r.measured = r.reachable = true;
  r.size.size = size;
  r.size.optimal_size = optimal;
  r.size.ranges =
      Eigen::Map<Eigen::VectorXd>(ranges.data(), static_cast<Eigen::Index>(ranges.size()));
  r.fault_tolerant = size >= (1 - tau) * optimal;
  for (double x : ranges) r.joint_fault_tolerant.push_back(x >= (1 - tau) * ftk::kTwoPi);
  return r;
}

TEST(RegionSummary, CountsSharesOfTheReachableAndTheWorstLocation) {
  const double t = ftk::kTwoPi;
  std::vector<ftk::LocationResult> map = {
      reached(2 * t, 2 * t, {t, t}, 0.01),          // fault tolerant, fraction 1
      reached(1.5 * t, 2 * t, {t, 0.5 * t}, 0.01),  // joint 1 only, fraction 0.75
      ftk::LocationResult(),                        // not measured (a stop came first)
      reached(0.5 * t, 2 * t, {0, 0.5 * t}, 0.01),  // neither, fraction 0.25: the worst
  };
  ftk::LocationResult unreachable;
  unreachable.measured = true;
  map.push_back(unreachable);
  ftk::Region region;
  region.cell_measure = 0.125;
  region.cell_dimension = 3;
  const ftk::RegionSummary s = ftk::summarize_region(map, 2, region);
  EXPECT_EQ(s.locations, 5);
  EXPECT_EQ(s.measured, 4);
  EXPECT_EQ(s.reachable, 3);
  EXPECT_EQ(s.fault_tolerant, 1);
  EXPECT_DOUBLE_EQ(*s.reachability, 0.75);
  EXPECT_DOUBLE_EQ(*s.fault_tolerant_fraction, 1.0 / 3);
  ASSERT_EQ(s.joint_fractions.size(), 2u);
  EXPECT_DOUBLE_EQ(s.joint_fractions[0], 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.joint_fractions[1], 1.0 / 3);
  EXPECT_DOUBLE_EQ(*s.mean_fraction, (1 + 0.75 + 0.25) / 3);
  EXPECT_EQ(s.worst, 3);
  EXPECT_DOUBLE_EQ(*s.fault_tolerant_measure, 0.125);
  EXPECT_EQ(s.cell_dimension, 3);
  // Nothing reachable: the shares of the reachable are empty, not 0.
  const ftk::RegionSummary none = ftk::summarize_region({unreachable}, 2, ftk::Region());
  EXPECT_DOUBLE_EQ(*none.reachability, 0);
  EXPECT_FALSE(none.fault_tolerant_fraction);
  EXPECT_FALSE(none.mean_fraction);
  EXPECT_TRUE(none.joint_fractions.empty());
  EXPECT_EQ(none.worst, -1);
  EXPECT_FALSE(none.fault_tolerant_measure);
  EXPECT_FALSE(none.rel_manipulability_mean);
  EXPECT_EQ(none.rel_manipulability_min_index, -1);
}

// The local figures of a region: the mean and minimum of the reachable locations' best
// worst-case relative manipulability where it was computed, and where the minimum is.
TEST(RegionSummary, LocalRelativeManipulability) {
  const double t = ftk::kTwoPi;
  std::vector<ftk::LocationResult> map = {
      reached(2 * t, 2 * t, {t, t}, 0.01), reached(2 * t, 2 * t, {t, t}, 0.01),
      reached(2 * t, 2 * t, {t, t}, 0.01), reached(2 * t, 2 * t, {t, t}, 0.01)};
  map[0].size.local.rel_manipulability = 0.3;
  map[1].size.local.rel_manipulability = 0.1;  // the minimum
  map[2].size.local.rel_manipulability = 0.1;  // a tie: the lower index stays
  // map[3]: no regular configuration visited, not counted
  ftk::LocationResult unreachable;
  unreachable.measured = true;
  unreachable.size.local.rel_manipulability = 0.01;  // not reachable: not counted either
  map.push_back(unreachable);
  const ftk::RegionSummary s = ftk::summarize_region(map, 2, ftk::Region());
  EXPECT_EQ(s.rel_manipulability_locations, 3);
  EXPECT_DOUBLE_EQ(*s.rel_manipulability_mean, (0.3 + 0.1 + 0.1) / 3);
  EXPECT_DOUBLE_EQ(*s.rel_manipulability_min, 0.1);
  EXPECT_EQ(s.rel_manipulability_min_index, 1);
}

}  // namespace ftk_test
