// The NLopt backend of the designer (nlopt_designer.hpp): reaches n·2π from the 4-joint baseline,
// respects the mask and the bounds, is deterministic for a seed, rejects unknown algorithm
// names and stops when interrupted.
#include "ftk/design/nlopt/nlopt_designer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "ftk/io/dh_csv.hpp"
#include "support/baselines.hpp"
#include "support/expect_throw.hpp"

namespace ftk_test {

using namespace ftk;
using namespace ftk::design;

using Designer4 = NloptDesigner<Task::position, 4>;

DesignOptions small_budget(long evaluations) {
  DesignOptions o;
  o.max_evaluations = evaluations;
  o.time_limit = 0;  // the evaluation budget ends these runs, whatever the machine's speed
  o.seed = 3;
  return o;
}

TEST(NloptBackend, ParsesBackendNames) {
  EXPECT_EQ(parse_backend("coordinate").kind, Backend::Kind::coordinate);
  for (NloptAlgorithm a : kAllNloptAlgorithms) {
    const std::string name = std::string("nlopt:") + to_string(a);
    const Backend b = parse_backend(name);
    EXPECT_EQ(b.kind, Backend::Kind::nlopt);
    EXPECT_EQ(b.algorithm, a);
    EXPECT_EQ(b.name(), name);
    EXPECT_EQ(parse_nlopt_algorithm(to_string(a)), a);
    EXPECT_EQ(parse_nlopt_algorithm(name), a);
  }
  EXPECT_TRUE(is_local(NloptAlgorithm::sbplx));
  EXPECT_FALSE(is_local(NloptAlgorithm::crs2));
}

TEST(NloptBackend, RejectsUnknownAlgorithmsListingTheChoices) {
  for (const char* bad : {"nlopt:foo", "nlopt:", "nlopt", "bobyqa ", "NLOPT:bobyqa", "", "lbfgs"}) {
    SCOPED_TRACE(std::string("'") + bad + "'");
    const std::string quoted = std::string("'") + bad + "'";
    EXPECT_THROW_MSG(parse_backend(bad), InvalidArgument, quoted, "coordinate", "nlopt:bobyqa",
                     "nlopt:cobyla", "nlopt:neldermead", "nlopt:sbplx", "nlopt:direct",
                     "nlopt:crs2");
  }
  EXPECT_THROW(parse_nlopt_algorithm("coordinate"), InvalidArgument);
  EXPECT_THROW(parse_nlopt_algorithm("mma"), InvalidArgument);
  const DhTable t = baseline("4dof.csv");
  EXPECT_THROW(Designer4(t, DesignSpace(4), DesignOptions{}, "nlopt:praxis"), InvalidArgument);
  EXPECT_THROW(Designer4(t, DesignSpace(4), DesignOptions{}, "simplex"), InvalidArgument);
}

// The main job: n·2π = 25.13 rad from the 4-joint baseline, which measures 14.67 at its table
// configuration (docs/theory.md §4), confirmed by the locked-joint measure, with each of two
// local methods other than Nelder–Mead and a modest budget.
TEST(NloptBackend, FourJointBaselineReachesTheOptimum) {
  const DhTable t = baseline("4dof.csv");
  DesignOptions o = small_budget(1500);
  o.seed = 1;
  for (const char* algorithm : {"bobyqa", "sbplx"}) {
    const DesignResult r = Designer4(t, DesignSpace(4), o, algorithm).run();
    SCOPED_TRACE(algorithm);
    EXPECT_NEAR(r.optimal_size, 4 * kTwoPi, 1e-12);
    EXPECT_LE(r.evaluations, o.max_evaluations + 8);
    ASSERT_EQ(r.status, DesignStatus::optimal);  // each method on its own, not either of them
    EXPECT_GE(r.fraction(), 0.999);
    EXPECT_TRUE(r.confirmed);
    ASSERT_TRUE(r.report.size_locked.has_value());
    EXPECT_GE(*r.report.size_locked, 0.999 * r.optimal_size - 0.05);
    // The theta column holds the singular configuration the design was measured at: measuring
    // the written table again gives the same size.
    const Model<4> model(r.table);
    SizeOptions so;
    const SizeResult again = measure_size<Task::position, 4>(model, r.table.configuration(), so);
    EXPECT_NEAR(again.size, r.size, 1e-9);
  }
}

// Fixed entries stay as they were; free ones stay within the bounds. DIRECT samples the whole
// box, corners and faces included, so it is the method most likely to leave it; a bound that
// cuts the baseline (a = 1.41 > 1.3) must be enforced too.
TEST(NloptBackend, RespectsMaskAndBounds) {
  const DhTable t = baseline("4dof.csv");
  DesignSpace space(4, 1.3);
  space.fix("alpha_2");
  space.fix("d_3");
  space.fix("a_1");
  space.fix("a_4");
  for (const char* algorithm : {"direct", "crs2", "bobyqa", "cobyla", "neldermead", "sbplx"}) {
    SCOPED_TRACE(algorithm);
    DesignOptions o = small_budget(40);
    o.confirm_locked = false;
    const DesignResult r = Designer4(t, space, o, algorithm).run();
    ASSERT_EQ(r.table.dof(), 4);
    EXPECT_LE(r.evaluations, o.max_evaluations + 8);
    const Eigen::VectorXd p = space.to_vector(r.table);
    const Eigen::VectorXd p0 = space.to_vector(t);
    Eigen::VectorXd clamped0 = p0;
    space.clamp(clamped0);
    for (int i = 0; i < space.size(); ++i) {
      SCOPED_TRACE(space.name(i));
      if (!space.is_free(i)) {
        EXPECT_EQ(p[i], clamped0[i]);
      }
      switch (space.kind(i)) {
        case Kind::a:
          EXPECT_GE(p[i], 0.0);
          EXPECT_LE(p[i], 1.3);
          break;
        case Kind::d:
          EXPECT_LE(std::abs(p[i]), 1.3);
          break;
        case Kind::alpha:
          EXPECT_LE(std::abs(p[i]), kPi);
          break;
      }
    }
    EXPECT_EQ(p[0], 1.3);  // a_1 fixed, but cut to the bound
    // θ, offsets and the rest of the table are the baseline's, but for the theta column.
    for (int j = 0; j < 4; ++j) EXPECT_EQ(r.table.rows[j].offset, t.rows[j].offset);
  }
}

// With everything fixed there is nothing to optimize: the baseline is measured and returned.
TEST(NloptBackend, NothingFreeKeepsTheBaseline) {
  const DhTable t = baseline("4dof.csv");
  DesignSpace space(4);
  space.set_free_kinds(false, false, false);
  const DesignResult r = Designer4(t, space, small_budget(50), "sbplx").run();
  EXPECT_EQ(space.to_vector(r.table), space.to_vector(t));
  EXPECT_EQ(r.status, DesignStatus::no_improvement);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_GT(r.size, 0);
}

// Same seed, same run: the design, its size and the evaluation count. Covers NLopt's own
// random numbers (CRS2) and the random restarts of a local method.
TEST(NloptBackend, DeterministicForASeed) {
  const DhTable t = baseline("4dof.csv");
  for (const char* algorithm : {"crs2", "neldermead"}) {
    SCOPED_TRACE(algorithm);
    DesignOptions o = small_budget(std::string(algorithm) == "crs2" ? 80 : 120);
    o.confirm_locked = false;
    o.max_failed_sweeps = 1000;
    o.tolerance = -1;  // never "optimal": spend the whole budget, restarts included
    const DesignResult r1 = Designer4(t, DesignSpace(4), o, algorithm).run();
    const DesignResult r2 = Designer4(t, DesignSpace(4), o, algorithm).run();
    EXPECT_EQ(r1.evaluations, r2.evaluations);
    EXPECT_EQ(r1.sweeps, r2.sweeps);
    EXPECT_EQ(r1.size, r2.size);
    EXPECT_EQ(to_string(r1.status), to_string(r2.status));
    EXPECT_EQ(DesignSpace(4).to_vector(r1.table), DesignSpace(4).to_vector(r2.table));
    EXPECT_EQ(r1.table.configuration(), r2.table.configuration());
    // The best design is not the baseline, so the (random) search decided the outcome.
    EXPECT_NE(DesignSpace(4).to_vector(r1.table), DesignSpace(4).to_vector(t));
    if (std::string(algorithm) == "crs2") {
      o.seed += 1;  // another seed, another population
      const DesignResult r3 = Designer4(t, DesignSpace(4), o, algorithm).run();
      EXPECT_NE(DesignSpace(4).to_vector(r1.table), DesignSpace(4).to_vector(r3.table));
    }
  }
}

// One free entry (BOBYQA and the simplex methods need care in one dimension), and run()
// twice on one designer gives the same result twice.
TEST(NloptBackend, OneFreeEntryAndRepeatedRuns) {
  const DhTable t = baseline("4dof.csv");
  DesignSpace space(4);
  space.set_free_kinds(false, false, false);
  space.set_free(space.dof() + 3, true);  // d_4
  for (NloptAlgorithm a : kAllNloptAlgorithms) {
    SCOPED_TRACE(to_string(a));
    DesignOptions o = small_budget(15);
    o.confirm_locked = false;
    Designer4 designer(t, space, o, a);
    const DesignResult r1 = designer.run();
    const DesignResult r2 = designer.run();
    EXPECT_EQ(r1.evaluations, r2.evaluations);
    EXPECT_EQ(r1.size, r2.size);
    const Eigen::VectorXd p = space.to_vector(r1.table), p0 = space.to_vector(t);
    for (int i = 0; i < space.size(); ++i) {
      if (i != space.dof() + 3) {
        EXPECT_EQ(p[i], p0[i]) << space.name(i);
      }
    }
    EXPECT_LE(std::abs(p[space.dof() + 3]), space.max_length());
  }
}

TEST(NloptBackend, AlreadySetStopFlagInterrupts) {
  const DhTable t = baseline("4dof.csv");
  std::atomic<bool> stop{true};
  DesignOptions o = small_budget(100000);
  o.stop = &stop;
  const DesignResult r = Designer4(t, DesignSpace(4), o, "bobyqa").run();
  EXPECT_EQ(r.status, DesignStatus::interrupted);
  EXPECT_EQ(r.evaluations, 1);  // the baseline only
  EXPECT_EQ(r.table.dof(), 4);
}

// The flag raised while NLopt is running stops it from inside the objective.
TEST(NloptBackend, StopFlagInterruptsARunningOptimizer) {
  const DhTable t = baseline("4dof.csv");
  for (const char* algorithm : {"crs2", "sbplx"}) {
    SCOPED_TRACE(algorithm);
    std::atomic<bool> stop{false};
    DesignOptions o = small_budget(1000000);
    o.time_limit = 0;
    o.tolerance = -1;  // unreachable: only the flag can end this run
    o.max_failed_sweeps = 1000000;
    o.stop = &stop;
    // Nothing but the flag can end the run, so the result does not depend on when it comes
    // (only whether the optimizer is already running then, which it is on any but a stalled
    // machine).
    std::thread raiser([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      stop = true;
    });
    const DesignResult r = Designer4(t, DesignSpace(4), o, algorithm).run();
    raiser.join();
    EXPECT_EQ(r.status, DesignStatus::interrupted);
    EXPECT_GE(r.evaluations, 1);
    EXPECT_GT(r.size, 0);  // the best design so far is kept
  }
}

// A time limit shorter than any size evaluation ends the run right after the baseline is
// measured, whatever the machine's speed; the budget alone would allow 200 evaluations.
TEST(NloptBackend, ATimeLimitEndsTheRun) {
  const DhTable t = baseline("4dof.csv");
  DesignOptions o = small_budget(200);
  o.time_limit = 1e-9;
  const DesignResult r = Designer4(t, DesignSpace(4), o, "sbplx").run();
  EXPECT_EQ(r.status, DesignStatus::budget);
  EXPECT_EQ(r.evaluations, 1);  // the baseline only
  EXPECT_GT(r.size, 0);
}

TEST(NloptBackend, BudgetStops) {
  const DhTable t = baseline("4dof.csv");
  DesignOptions o = small_budget(25);
  o.tolerance = -1;  // unreachable
  const DesignResult r = Designer4(t, DesignSpace(4), o, "cobyla").run();
  EXPECT_EQ(r.status, DesignStatus::budget);
  EXPECT_GE(r.evaluations, 25);
  EXPECT_LE(r.evaluations, 25 + 8);
}

}  // namespace ftk_test
