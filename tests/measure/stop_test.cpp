// A stop request (ftk/stop_flag.hpp) ends every measure at its next step: the tracer, the
// locked-joint sweep, eq. 7 and the size report say they were cut short (the designer's side:
// tests/design/design_test.cpp, CoordinateAscent.AStopBeforeTheRunMeasuresNothing).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "ftk/measure/all_manifolds.hpp"
#include "ftk/measure/eq7.hpp"
#include "ftk/measure/locked_joint.hpp"
#include "ftk/measure/size.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

using ftk::Task;

TEST(Stop, TracerEndsAtTheFirstStep) {
  const ftk::Model<4> model(baseline("4dof.csv"));
  const Vec<4> q = baseline("4dof.csv").configuration();
  std::atomic<bool> stop{true};
  ftk::ManifoldsOptions o;
  o.trace.stop = &stop;
  const ftk::TraceResult r =
      ftk::trace_manifolds<Task::position, 4>(model, tool_pose(model, q), q, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.complete);
  EXPECT_LE(r.steps, 1);
  stop = false;  // the same trace unstopped is complete: the flag, not a budget, cut it
  const ftk::TraceResult full =
      ftk::trace_manifolds<Task::position, 4>(model, tool_pose(model, q), q, o);
  EXPECT_FALSE(full.interrupted);
  EXPECT_TRUE(full.complete);
  EXPECT_GT(full.steps, 100);
}

TEST(Stop, LockedSweepEndsBeforeItsFirstSolve) {
  const ftk::Model<7> model(baseline("pa10.csv"));
  const Vec<7> q = baseline("pa10.csv").configuration();
  std::atomic<bool> stop{true};
  ftk::LockedJointOptions o;
  o.stop = &stop;
  const ftk::LockedJointResult<7> r =
      ftk::locked_joint_measure<Task::pose, 7>(model, tool_pose(model, q), {q}, o);
  EXPECT_EQ(r.status, ftk::LockedJointStatus::interrupted);
  EXPECT_STREQ(ftk::to_string(r.status), "interrupted");
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.solves, 0);
  EXPECT_EQ(r.size, 0);
}

TEST(Stop, Eq7EndsBeforeItsFirstStep) {
  const ftk::Model<8> model(baseline("8dof.csv"));
  const Vec<8> q = baseline("8dof.csv").configuration();
  std::atomic<bool> stop{true};
  ftk::Eq7Options o;
  o.stop = &stop;
  const ftk::Eq7Result r = ftk::eq7_estimate<Task::pose, 8>(model, tool_pose(model, q), q, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.size, 0);
}

TEST(Stop, SizeReportSaysItWasCutShort) {
  const ftk::Model<8> model(baseline("8dof.csv"));
  const Vec<8> q = baseline("8dof.csv").configuration();
  std::atomic<bool> stop{true};
  ftk::SizeOptions o;
  o.stop = &stop;
  const ftk::SizeResult r = ftk::measure_size<Task::pose, 8>(model, q, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.size, 0);
}

// The flag set from another thread while the 8-joint arm's locked-joint sweep runs (it takes
// seconds; the thread waits 50 ms): the measure returns cut short, with figures no larger than
// the arm has (each range at most 2π).
TEST(Stop, FlagSetWhileMeasuringEndsTheMeasure) {
  const ftk::Model<8> model(baseline("8dof.csv"));
  const Vec<8> q = baseline("8dof.csv").configuration();
  std::atomic<bool> stop{false};
  ftk::SizeOptions o;
  o.stop = &stop;
  std::thread setter([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop = true;
  });
  const ftk::SizeResult r = ftk::measure_size<Task::pose, 8>(model, q, o);
  setter.join();
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.complete);
  for (int i = 0; i < 8; ++i) EXPECT_LE(r.ranges[i], ftk::kTwoPi);
}

}  // namespace ftk_test
