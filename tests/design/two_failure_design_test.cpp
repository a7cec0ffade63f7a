// Designs for two failures (docs/theory.md §6.3, DesignOptions::two_failures):
// a planar 4-joint arm (task planar, redundancy 2) whose lengths the designer
// changes, checked against the closed form of tests/support/planar_arm.hpp;
// threads and the stop flag. One shape only (planar, dynamic), so that the test
// compiles quickly; the facade's rules (redundancy 1, a region objective) are
// checked through ftk_design in tests/apps/cli_tests.cmake
// (design.failures2_*).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ftk/design/batch.hpp"
#include "ftk/design/coordinate_ascent.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "support/planar_arm.hpp"
#include "support/sample_arms.hpp"

namespace ftk_test {

using ftk::design::DesignStatus;
using ftk::design::Objective;
using Designer = ftk::design::CoordinateAscent<ftk::Task::planar, Eigen::Dynamic>;

/// A planar 4-link arm, links 0.1, 0.1, 1, 1 m, at a configuration the drive
/// takes to a folded singular configuration (0°, 180°, 0°, 0°), where the size
/// is 20.65 rad.
ftk::DhTable planar4() {
  ftk::DhTable t = planar_arm({0.1, 0.1, 1.0, 1.0});
  t.rows[1].theta = ftk::deg_to_rad(150);
  t.rows[2].theta = ftk::deg_to_rad(20);
  t.rows[3].theta = ftk::deg_to_rad(10);
  t.task = ftk::Task::planar;
  return t;
}

/// A coarse search grid and a short budget (the coordinate ascent: Algorithm
/// 1). The singular set of a planar arm's planar task has codimension 3 and
/// this arm is badly conditioned (links of 0.1 and 1 m): the drive converges
/// linearly and needs up to about 2000 iterations where 200 are the default.
ftk::design::DesignOptions planar_options() {
  ftk::design::DesignOptions o;
  o.two_failures.on = true;
  o.two_failures.search.step = ftk::deg_to_rad(30.0);
  o.two_failures.final_step = ftk::deg_to_rad(15.0);
  o.max_evaluations = 40;
  o.singular.max_iterations = 3000;
  return o;
}

/// Lengths only: the arm stays planar, so the closed form applies.
ftk::design::DesignSpace lengths_only() {
  ftk::design::DesignSpace space(4, 2.0);
  space.set_free_kinds(true, false, false);
  return space;
}

/// The tool point of a planar table at its theta column.
Point tool_point(const ftk::DhTable &t) {
  const Eigen::VectorXd q = t.configuration();
  return planar_arm_of(t).origins(std::vector<double>(q.data(), q.data() + q.size())).back();
}

/// The closed-form two-failure size of a planar table at its theta column on a
/// K × K grid.
double closed_form_mean(const ftk::DhTable &t, int K) {
  double mean = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      mean += closed_form_pair(planar_arm_of(t), i, j, K, tool_point(t)).fraction / 6;
  return mean;
}

// The designed arm's reported pair fractions are those of its closed form, pair
// for pair (up to the cells on the boundary), at the location it was designed
// at; and the design raised the closed-form two-failure size of the baseline's
// singular location.
TEST(TwoFailureDesign, PlanarArmGainsAndReportsItsClosedForm) {
  const ftk::DhTable baseline = planar4();
  const ftk::design::DesignResult r = Designer(baseline, lengths_only(), planar_options()).run();
  ASSERT_TRUE(r.measured) << ftk::design::to_string(r.status);
  EXPECT_EQ(r.kind, Objective::two_failures);
  EXPECT_LE(r.evaluations, 40);
  ASSERT_TRUE(r.pairs.has_value());
  const ftk::TwoFailureResult &p = *r.pairs;
  EXPECT_EQ(p.status, ftk::TwoFailureStatus::complete);
  EXPECT_EQ(p.grid, 24);  // the final grid, 15°
  ASSERT_EQ(p.pairs.size(), 6u);
  for (const ftk::DhRow &row : r.table.rows) {  // only the lengths moved
    EXPECT_EQ(row.alpha, 0);
    EXPECT_EQ(row.d, 0);
  }
  double sum = 0;
  for (const ftk::PairArea &a : p.pairs) {
    const ClosedFormPair c =
        closed_form_pair(planar_arm_of(r.table), a.i, a.j, p.grid, tool_point(r.table));
    EXPECT_NEAR(a.fraction, c.fraction, (c.boundary + 0.5) / (p.grid * p.grid))
        << "pair " << a.i + 1 << "-" << a.j + 1;
    sum += a.fraction;
  }
  EXPECT_DOUBLE_EQ(p.mean, sum / 6);

  // The baseline at the singular location the designer's first evaluation
  // drives it to.
  Eigen::VectorXd q = baseline.configuration();
  const ftk::Model<> model(baseline);
  using Drive = ftk::SingularityFinder<ftk::Task::planar, Eigen::Dynamic>;
  ASSERT_TRUE(Drive(model, planar_options().singular).drive(q).converged());
  ftk::DhTable at = baseline;
  for (int i = 0; i < 4; ++i) at.rows[i].theta = q[i];
  const double before = closed_form_mean(at, p.grid);
  const double after = closed_form_mean(r.table, p.grid);
  EXPECT_GT(after, before + 0.05) << "before " << before << ", after " << after;
  std::printf("closed-form two-failure size: %.4f before, %.4f after\n", before, after);
  // The objective: the search grid's figure, the history's best, at most 1.
  EXPECT_LE(r.objective, 1.0);
  ASSERT_FALSE(r.history.empty());
  EXPECT_EQ(r.history.back().best, r.objective);
}

// The designs are the same for any thread count (restarts in parallel).
TEST(TwoFailureDesign, SameDesignsForAnyThreadCount) {
  ftk::design::DesignOptions o = planar_options();
  o.max_evaluations = 2;
  o.two_failures.final_step = ftk::deg_to_rad(30.0);
  const auto run = [&](int threads) {
    ftk::design::BatchOptions b;
    b.restarts = 2;
    b.threads = threads;
    return ftk::design::run_batch(planar4(), o, b,
                                  [&](const ftk::DhTable &s, const ftk::design::DesignOptions &d) {
                                    return Designer(s, lengths_only(), d);
                                  });
  };
  const std::vector<ftk::design::BatchDesign> one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  int measured = 0;
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].result.objective, two[k].result.objective);
    ASSERT_EQ(one[k].result.pairs.has_value(), two[k].result.pairs.has_value());
    if (one[k].result.pairs) {
      EXPECT_EQ(one[k].result.pairs->mean, two[k].result.pairs->mean);
    }
    EXPECT_EQ(one[k].result.table.configuration(), two[k].result.table.configuration());
    measured += one[k].result.measured;
  }
  EXPECT_GE(measured, 1);
}

// A stop set before a restart's first measure: that restart measures nothing
// and reports no pair figures, status interrupted (the batch would not start it
// at all).
TEST(TwoFailureDesign, AStopLeavesNoFigures) {
  std::atomic<bool> stop{true};
  ftk::design::DesignOptions o = planar_options();
  o.stop = &stop;
  const ftk::design::DesignResult r = Designer(planar4(), lengths_only(), o).run();
  EXPECT_EQ(r.status, DesignStatus::interrupted);
  EXPECT_FALSE(r.measured);
  EXPECT_FALSE(r.pairs.has_value());
}

}  // namespace ftk_test
