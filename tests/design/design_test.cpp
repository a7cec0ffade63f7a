// The designer: design-space mask and bounds, the step rules, budgets, determinism across
// thread counts, and small end-to-end designs that must reach the optimum n·2π.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "ftk/design/batch.hpp"
#include "ftk/design/coordinate_ascent.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/design/run_budget.hpp"
#include "ftk/io/dh_csv.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

using ftk::kPi;
using ftk::kTwoPi;
using ftk::design::DesignSpace;
using ftk::design::Kind;

TEST(DesignSpace, VectorLayoutAndRoundTrip) {
  const ftk::DhTable t = baseline("4dof.csv");
  const DesignSpace space(4, 3.0);
  const Eigen::VectorXd p = space.to_vector(t);
  ASSERT_EQ(p.size(), 12);
  EXPECT_EQ(p[0], 1.41);                      // a_1
  EXPECT_EQ(p[4 + 3], 0.50);                  // d_4
  EXPECT_EQ(p[8 + 1], ftk::deg_to_rad(-90));  // alpha_2
  EXPECT_EQ(space.name(9), "alpha_2");
  EXPECT_EQ(space.kind(5), Kind::d);
  const ftk::DhTable back = space.apply(t, p);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(back.rows[i].a, t.rows[i].a);
    EXPECT_EQ(back.rows[i].d, t.rows[i].d);
    EXPECT_EQ(back.rows[i].theta, t.rows[i].theta);
  }
}

TEST(DesignSpace, BoundsKeepTheDesignPhysical) {
  const DesignSpace space(2, 1.5);
  Eigen::VectorXd p(6);
  p << -0.3, 7.0, -9.0, 0.4, 4.0, -kPi;
  space.clamp(p);
  EXPECT_EQ(p[0], 0.0);   // a ≥ 0 (a common-normal length)
  EXPECT_EQ(p[1], 1.5);   // |a| ≤ max
  EXPECT_EQ(p[2], -1.5);  // |d| ≤ max, d signed
  EXPECT_EQ(p[3], 0.4);
  EXPECT_NEAR(p[4], 4.0 - kTwoPi, 1e-12);  // α wrapped to (−π, π]
  EXPECT_NEAR(p[5], kPi, 1e-12);
  // α is snapped to a value a DH CSV holds exactly.
  EXPECT_EQ(ftk::deg_to_rad(*ftk::io::parse_double(ftk::io::format_angle_deg(p[4]))), p[4]);
  EXPECT_THROW(DesignSpace(2, -1.0), ftk::InvalidArgument);
}

TEST(DesignSpace, MaskByKindAndByName) {
  DesignSpace space(3);
  space.set_free_kinds(true, false, true);
  EXPECT_EQ(space.free_count(), 6);
  EXPECT_FALSE(space.is_free(3));  // d_1
  space.fix("alpha_2");
  EXPECT_FALSE(space.is_free(7));
  EXPECT_EQ(space.free_count(), 5);
  EXPECT_THROW(space.fix("alpha_4"), ftk::InvalidArgument);
  EXPECT_THROW(space.fix("theta_1"), ftk::InvalidArgument);
}

TEST(DesignSpace, StepRulesMultiplicativeAndAdditiveForZeros) {
  const DesignSpace space(2);
  Eigen::VectorXd p(6);
  p << 1.0, 0.0, 0.5, 0.0, kPi / 2, 0.0;  // a_2, d_2 and alpha_2 are zero
  EXPECT_DOUBLE_EQ(space.stepped(p, 0, 0.1), 1.1);
  EXPECT_DOUBLE_EQ(space.stepped(p, 0, -0.1), 0.9);
  EXPECT_DOUBLE_EQ(space.stepped(p, 4, 0.2), 1.2 * kPi / 2);
  // A zero length moves by β times the mean non-zero length, (1.0 + 0.5) / 2.
  EXPECT_DOUBLE_EQ(space.stepped(p, 1, 0.1), 0.075);
  EXPECT_DOUBLE_EQ(space.stepped(p, 3, -0.1), -0.075);
  // A zero twist moves by β·90°.
  EXPECT_DOUBLE_EQ(space.stepped(p, 5, 0.1), 0.1 * kPi / 2);
}

ftk::design::DesignOptions quick_options() {
  ftk::design::DesignOptions o;
  o.measure.manifolds.ik_starts = 8;
  o.max_evaluations = 3000;
  return o;
}

// A planar arm (every α = 0, every d = 0) asked for a spatial position task has a rank-2
// Jacobian everywhere: every configuration is "singular" and its manifolds can cover every
// circle, a size of n·2π with no fault tolerance at all. The objective must refuse it, and must
// still take the same arm once one twist makes it spatial.
TEST(SizeObjective, RejectsDesignsThatAreSingularEverywhere) {
  ftk::DhTable planar = baseline("4dof.csv");
  for (ftk::DhRow& r : planar.rows) {
    r.a = 1;
    r.d = 0;
    r.alpha = 0;
  }
  const DesignSpace space(4);
  const ftk::design::DesignOptions o = quick_options();
  const ftk::design::SizeObjective<ftk::Task::position, 4> objective(planar, space, o.measure,
                                                                     o.singular);
  ftk::design::Evaluation<4> e;
  const Eigen::VectorXd p = space.to_vector(planar);
  EXPECT_FALSE(objective.evaluate(p, Eigen::Vector4d(0.3, -0.2, 0.5, 0.1), e));
  EXPECT_TRUE(e.degenerate);
  using Position4 = ftk::design::SizeObjective<ftk::Task::position, 4>;
  using Pose7 = ftk::design::SizeObjective<ftk::Task::pose, 7>;
  EXPECT_FALSE(Position4::full_generic_rank(ftk::Model<4>(planar)));

  ftk::DhTable spatial = planar;
  spatial.rows[1].alpha = kPi / 2;
  EXPECT_TRUE(Position4::full_generic_rank(ftk::Model<4>(spatial)));
  EXPECT_TRUE(Position4::full_generic_rank(ftk::Model<4>(baseline("4dof.csv"))));
  // The pose task with a spherical-wrist 7-joint arm: full rank 6; with its wrist axes all
  // parallel to the shoulder's (every α = 0) it is a planar arm again: rank 3.
  const ftk::DhTable pa10 = baseline("pa10.csv");
  EXPECT_TRUE(Pose7::full_generic_rank(ftk::Model<7>(pa10)));
  ftk::DhTable flat = pa10;
  for (ftk::DhRow& r : flat.rows) r.alpha = 0;
  EXPECT_FALSE(Pose7::full_generic_rank(ftk::Model<7>(flat)));
}

// The optimum n·2π = 25.13 rad (docs/theory.md §4, optimal designs), from the baseline's 14.67;
// the locked-joint measure confirms it within its 0.05 rad.
TEST(CoordinateAscent, FourJointBaselineReachesTheOptimum) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::CoordinateAscent<ftk::Task::position, 4> designer(t, DesignSpace(4),
                                                                 quick_options());
  const ftk::design::DesignResult r = designer.run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::optimal);
  EXPECT_GE(r.fraction(), 0.999);
  EXPECT_TRUE(r.confirmed);
  ASSERT_TRUE(r.report.size_locked.has_value());
  EXPECT_GE(*r.report.size_locked, 0.999 * 4 * kTwoPi - 0.05);
  // Re-measured from its own table (the theta column is the singular configuration), the
  // design gives the size it was reported with.
  const ftk::Model<4> model(r.table);
  const ftk::SizeResult again = ftk::measure_size<ftk::Task::position, 4>(
      model, Eigen::Vector4d(r.table.configuration()), quick_options().measure);
  EXPECT_NEAR(again.size, r.size, 1e-6);
}

// With DesignOptions::pattern_move off the ascent is the source's Algorithm 1 exactly: the
// figures are those of the code before the pattern move existed (ftk_design 919ab1e, --seed 1
// --ik-starts 8 --snap 0 on this baseline: 147 evaluations, size 25.12536427393438, a_2 =
// 0.46780415999999997 m), the same steps to rounding (the measure's arithmetic has changed by
// rounding since: docs/theory.md §2, "Regular points without an SVD").
TEST(CoordinateAscent, WithoutThePatternMoveItIsTheSourcesAlgorithm) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.pattern_move = false;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::optimal);
  EXPECT_EQ(r.evaluations, 147);
  EXPECT_NEAR(r.size, 25.12536427393438, 1e-10);
  EXPECT_NEAR(r.table.rows[1].a, 0.46780415999999997, 1e-12);
}

// The pattern move spends evaluations from the same budget as the sweeps: no run goes past
// max_evaluations or its time limit, whichever move the budget ends in.
TEST(CoordinateAscent, ThePatternMoveKeepsTheEvaluationBudget) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.measure.manifolds.ik_starts = 0;
  for (const long budget : {5L, 17L, 29L, 41L}) {
    o.max_evaluations = budget;
    o.pattern_move = true;
    const auto with =
        ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
    EXPECT_LE(with.evaluations, budget);
    EXPECT_EQ(with.status, ftk::design::DesignStatus::budget);
  }
  o.time_limit = 1e-9;  // out of time after the baseline's measure
  o.max_evaluations = 3000;
  const auto timed =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_EQ(timed.evaluations, 1);
  EXPECT_EQ(timed.status, ftk::design::DesignStatus::budget);
}

// With joint limits the optimum is the sum of the limit widths, not n·2π: the 4-joint
// baseline with joint 1 in [-150°, 150°] and joint 4 in [-120°, 160°] (widths 300° + 280° + two
// full circles). The designer reaches that optimum, no range exceeds its joint's width, and
// the design keeps the limits.
TEST(CoordinateAscent, WithLimitsTheOptimumIsTheSumOfTheLimitWidths) {
  ftk::DhTable t = baseline("4dof.csv");
  const double deg = kPi / 180;
  t.rows[0].lower = -150 * deg;
  t.rows[0].upper = 150 * deg;
  t.rows[3].lower = -120 * deg;
  t.rows[3].upper = 160 * deg;
  const Eigen::Vector4d width(300 * deg, kTwoPi, kTwoPi, 280 * deg);
  ftk::design::DesignOptions o = quick_options();
  o.measure.manifolds.ik_starts = 16;  // as ftk_design
  o.measure.limits = true;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_NEAR(r.optimal_size, width.sum(), 1e-12);
  EXPECT_EQ(r.status, ftk::design::DesignStatus::optimal);
  EXPECT_GE(r.size, 0.999 * width.sum());
  EXPECT_TRUE(r.report.limits);
  ASSERT_EQ(r.report.ranges.size(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_LE(r.report.ranges[i], width[i] + 1e-9) << "joint " << i + 1;
  for (int i : {0, 3}) {
    EXPECT_EQ(r.table.rows[i].lower, t.rows[i].lower);
    EXPECT_EQ(r.table.rows[i].upper, t.rows[i].upper);
  }
  // Without --limits the same table is designed towards 4·2π.
  o.measure.limits = false;
  o.max_evaluations = 1;
  ftk::design::CoordinateAscent<ftk::Task::position, 4> unlimited(t, DesignSpace(4), o);
  EXPECT_NEAR(unlimited.run().optimal_size, 4 * kTwoPi, 1e-12);
}

// Redundancy 2: the search maximizes the eq. 7 estimate, but the design is reported with its
// size as ftk_analyze measures it (SizeMethod::standard: the union of the locked-joint measure
// and eq. 7), so re-measuring the written design gives the same size, and min_cond comes from
// the configurations the locked sweep met, not from the exactly singular θ (σ_min = 0 there:
// a condition number of 1e10 and more).
TEST(CoordinateAscent, RedundancyTwoReportsTheSizeFtkAnalyzeMeasures) {
  const ftk::DhTable t = baseline("8dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 3;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::pose, 8>(t, DesignSpace(8), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::budget);
  ASSERT_TRUE(r.report.size_locked && r.report.size_eq7);
  EXPECT_EQ(r.objective, *r.report.size_eq7);
  EXPECT_GE(r.size, std::max(*r.report.size_locked, *r.report.size_eq7) - 1e-12);
  ftk::SizeOptions standard = o.measure;
  standard.method = ftk::SizeMethod::standard;
  const ftk::Model<8> model(r.table);
  const ftk::SizeResult again = ftk::measure_size<ftk::Task::pose, 8>(
      model, Eigen::Matrix<double, 8, 1>(r.table.configuration()), standard);
  EXPECT_EQ(again.size, r.size);
  EXPECT_EQ(again.min_cond, r.report.min_cond);
  EXPECT_TRUE(std::isfinite(r.report.min_cond));
  EXPECT_LT(r.report.min_cond, 1e3);
}

TEST(CoordinateAscent, MaskedEntriesNeverMoveAndBoundsHold) {
  const ftk::DhTable t = baseline("4dof.csv");
  DesignSpace space(4, 1.6);
  space.set_free_kinds(true, false, true);  // d fixed
  space.fix("alpha_1");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 300;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, space, o).run();
  ASSERT_EQ(r.table.dof(), 4);
  EXPECT_EQ(r.table.rows[0].alpha, t.rows[0].alpha);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(r.table.rows[i].d, t.rows[i].d);
    EXPECT_GE(r.table.rows[i].a, 0);
    EXPECT_LE(r.table.rows[i].a, 1.6);
  }
}

TEST(CoordinateAscent, EvaluationBudgetStopsTheRun) {
  const ftk::DhTable t = baseline("pa10.csv");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 6;
  o.measure.manifolds.ik_starts = 0;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::pose, 7>(t, DesignSpace(7), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::budget);
  EXPECT_LE(r.evaluations, 6);
  EXPECT_GT(r.size, 0);  // the best design so far is still reported
  EXPECT_FALSE(std::isnan(r.size));
}

TEST(CoordinateAscent, InterruptFlagStopsAtOnce) {
  const ftk::DhTable t = baseline("4dof.csv");
  std::atomic<bool> stop{true};
  ftk::design::DesignOptions o = quick_options();
  o.stop = &stop;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::interrupted);
  EXPECT_LE(r.evaluations, 1);
}

TEST(CoordinateAscent, NeverReportsLessThanItStartedWith) {
  // Steps that do not grow the size are undone: the result is at least the baseline's size
  // at the singularity its own configuration leads to.
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 1;
  const auto first =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  o.max_evaluations = 40;
  const auto later =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_GE(later.size, first.size);
}

// DesignResult::history (docs/theory.md §3.7, "History"): one entry per evaluation, numbered
// 1..evaluations; the best is empty only before the first measured evaluation, never falls, is
// always a value measured so far and, without snap, ends at the run's objective. Recording it
// changes nothing: the run without it gives the same design in the same evaluations.
TEST(CoordinateAscent, HistoryRecordsEveryEvaluationAndChangesNothing) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 40;
  const ftk::design::DesignResult on =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  o.record_history = false;
  const ftk::design::DesignResult off =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_TRUE(off.history.empty());
  EXPECT_EQ(off.evaluations, on.evaluations);
  EXPECT_EQ(off.size, on.size);
  EXPECT_EQ(ftk::io::format_dh_csv(off.table), ftk::io::format_dh_csv(on.table));

  ASSERT_EQ(static_cast<long>(on.history.size()), on.evaluations);
  // The first evaluation is the baseline from its table configuration, which reaches a
  // singularity: the run's first best.
  ASSERT_TRUE(on.history[0].value.has_value());
  ASSERT_TRUE(on.history[0].best.has_value());
  EXPECT_EQ(*on.history[0].best, *on.history[0].value);
  for (std::size_t k = 0; k < on.history.size(); ++k) {
    const ftk::design::HistoryEntry& h = on.history[k];
    EXPECT_EQ(h.evaluation, static_cast<long>(k + 1));
    ASSERT_TRUE(h.best.has_value()) << k;
    if (k > 0) {
      EXPECT_GE(*h.best, *on.history[k - 1].best) << k;
    }
    bool seen = false;
    for (std::size_t j = 0; j <= k; ++j) seen = seen || on.history[j].value == *h.best;
    EXPECT_TRUE(seen) << "best " << *h.best << " at " << k << " was never measured";
    // Gains below min_gain count as none: a value may pass the best by that much only.
    if (h.value) {
      EXPECT_LE(*h.value, *h.best + o.min_gain) << k;
    }
  }
  EXPECT_EQ(*on.history.back().best, on.objective);
}

// Each run has its own budget: a designer run twice spends it twice and gives the same design.
TEST(CoordinateAscent, RepeatedRunsGiveTheSameResult) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 40;
  ftk::design::CoordinateAscent<ftk::Task::position, 4> designer(t, DesignSpace(4), o);
  const ftk::design::DesignResult first = designer.run();
  const ftk::design::DesignResult second = designer.run();
  EXPECT_EQ(first.evaluations, 40);
  EXPECT_EQ(second.evaluations, first.evaluations);
  EXPECT_EQ(second.size, first.size);
  EXPECT_EQ(ftk::io::format_dh_csv(second.table), ftk::io::format_dh_csv(first.table));
}

TEST(Budget, CountsEvaluationsAndSaysWhyARunStops) {
  std::atomic<bool> stop{false};
  ftk::design::DesignOptions o;
  o.max_evaluations = 2;
  o.stop = &stop;
  ftk::design::Budget budget(o);
  EXPECT_FALSE(budget.stop_reason().has_value());
  EXPECT_EQ(budget.time_left(), ftk::kInf);  // no time limit
  budget.count_evaluation();
  EXPECT_EQ(budget.evaluations(), 1);
  EXPECT_EQ(budget.evaluations_left(), 1);
  EXPECT_FALSE(budget.exhausted());
  budget.count_evaluation();
  EXPECT_TRUE(budget.exhausted());
  EXPECT_EQ(budget.stop_reason(), ftk::design::DesignStatus::budget);
  stop = true;  // an interruption is reported before an exhausted budget
  EXPECT_TRUE(budget.interrupted());
  EXPECT_EQ(budget.stop_reason(), ftk::design::DesignStatus::interrupted);
}

// The time limit against the budget's own clock, without sleeping: a limit that cannot end
// within this test leaves the budget open, and a budget whose elapsed() has passed its limit is
// exhausted (steady_clock is monotonic, so the check after the loop sees at least that much).
TEST(Budget, TimeLimit) {
  ftk::design::DesignOptions o;
  o.time_limit = 1e9;  // 30 years
  const ftk::design::Budget open(o);
  EXPECT_FALSE(open.exhausted());
  EXPECT_GT(open.time_left(), 0);
  EXPECT_LE(open.time_left(), 1e9);
  EXPECT_FALSE(open.stop_reason().has_value());

  o.time_limit = 1e-3;
  const ftk::design::Budget budget(o);
  EXPECT_LE(budget.time_left(), 1e-3);
  const auto guard = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (budget.elapsed() < o.time_limit && std::chrono::steady_clock::now() < guard) {
  }
  ASSERT_GE(budget.elapsed(), o.time_limit) << "elapsed() does not advance";
  EXPECT_TRUE(budget.exhausted());
  EXPECT_LE(budget.time_left(), 0);
  EXPECT_EQ(budget.stop_reason(), ftk::design::DesignStatus::budget);
}

TEST(Batch, SameCsvForAnyThreadCountAndDistinctDesigns) {
  const ftk::DhTable t = baseline("4dof.csv");
  const auto run = [&](int threads) {
    ftk::design::BatchOptions b;
    b.restarts = 4;
    b.threads = threads;
    return ftk::design::run_batch(
        t, quick_options(), b, [&](const ftk::DhTable& s, const ftk::design::DesignOptions& o) {
          return ftk::design::CoordinateAscent<ftk::Task::position, 4>(s, DesignSpace(4), o);
        });
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  int optimal = 0;
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].seed, two[k].seed);
    EXPECT_EQ(one[k].result.size, two[k].result.size);
    EXPECT_EQ(one[k].result.evaluations, two[k].result.evaluations);
    EXPECT_EQ(ftk::io::format_dh_csv(one[k].result.table),
              ftk::io::format_dh_csv(two[k].result.table));
    optimal += one[k].result.status == ftk::design::DesignStatus::optimal;
  }
  EXPECT_GE(optimal, 2);
  for (std::size_t a = 0; a < one.size(); ++a)
    for (std::size_t b = a + 1; b < one.size(); ++b)
      EXPECT_FALSE(ftk::design::same_design(one[a].result.table, one[b].result.table, 1e-3));
}

// A time limit shorter than any size evaluation ends the run right after the baseline is
// measured, whatever the machine's speed (one evaluation drives the arm to a singularity and
// traces its manifolds: far more than a nanosecond); without it the same options go on to the
// optimum (CoordinateAscent.FourJointBaselineReachesTheOptimum).
TEST(CoordinateAscent, ATimeLimitEndsTheRun) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.time_limit = 1e-9;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::position, 4>(t, DesignSpace(4), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::budget);
  EXPECT_EQ(r.evaluations, 1);  // the baseline only
  EXPECT_GT(r.size, 0);         // and it is measured and kept
}

// A stop for r ≥ 2 skips the final locked-joint measure of the best design, which can take long:
// the run ends `interrupted` with eq. 7's figure only. (Without the stop, the test above shows,
// the run measures the locked-joint figure too.)
// A stop set before the run cuts its first measure short (every measure checks the flag at
// each step): nothing was measured, so the result is `interrupted` with no figures, and the
// cut measure is not taken for the baseline's size.
TEST(CoordinateAscent, AStopBeforeTheRunMeasuresNothing) {
  const ftk::DhTable t = baseline("8dof.csv");
  std::atomic<bool> stop{true};
  ftk::design::DesignOptions o = quick_options();
  o.stop = &stop;
  const ftk::design::DesignResult r =
      ftk::design::CoordinateAscent<ftk::Task::pose, 8>(t, DesignSpace(8), o).run();
  EXPECT_EQ(r.status, ftk::design::DesignStatus::interrupted);
  EXPECT_EQ(r.evaluations, 1);  // the baseline only, no random retries after a stop
  EXPECT_FALSE(r.measured);
  EXPECT_FALSE(r.report.size_locked.has_value());
  EXPECT_FALSE(r.report.size_eq7.has_value());
  EXPECT_FALSE(r.confirmed);
}

// After a stop no further restart starts: the flag raised when restart 0 is done (from the
// progress callback, so independent of timing) leaves restarts 1 and 2 out; a flag raised
// before the batch leaves every restart out.
TEST(Batch, NoRestartStartsAfterAStop) {
  const ftk::DhTable t = baseline("4dof.csv");
  std::atomic<bool> stop{false};
  ftk::design::DesignOptions o = quick_options();
  o.max_evaluations = 5;
  o.stop = &stop;
  ftk::design::BatchOptions b;
  b.restarts = 3;
  b.threads = 1;
  int calls = 0;
  b.progress = [&](int, double) {
    ++calls;
    stop = true;
  };
  const auto designer = [&](const ftk::DhTable& s, const ftk::design::DesignOptions& ro) {
    return ftk::design::CoordinateAscent<ftk::Task::position, 4>(s, DesignSpace(4), ro);
  };
  const auto designs = ftk::design::run_batch(t, o, b, designer);
  ASSERT_EQ(designs.size(), 1u);
  EXPECT_EQ(designs[0].restart, 0);
  EXPECT_EQ(designs[0].result.status, ftk::design::DesignStatus::budget);  // not stopped itself
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(ftk::design::run_batch(t, o, b, designer).empty());
}

}  // namespace ftk_test
