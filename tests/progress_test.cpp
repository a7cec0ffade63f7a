// progress.hpp: the counters a watcher reads while the work runs. The best size only rises and
// is safe from many threads; the designer counts every evaluation and restart (the results'
// own counts are the reference) and --find-max every start; and a run that keeps counters
// gives the same results as one that does not.
#include "ftk/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <thread>
#include <vector>

#include "ftk/analyze.hpp"
#include "ftk/design/batch.hpp"
#include "ftk/design/coordinate_ascent.hpp"
#include "ftk/io/dh_csv.hpp"
#include "support/baselines.hpp"

namespace ftk_test {

using ftk::Progress;
using ftk::Task;

TEST(Progress, BestOnlyRises) {
  Progress p;
  EXPECT_TRUE(std::isnan(p.best.load()));
  p.offer_best(2.5);
  EXPECT_EQ(p.best.load(), 2.5);
  p.offer_best(1.0);
  EXPECT_EQ(p.best.load(), 2.5);
  p.offer_best(std::nan(""));
  p.offer_best(ftk::kInf);
  EXPECT_EQ(p.best.load(), 2.5);
  p.offer_best(7.0);
  EXPECT_EQ(p.best.load(), 7.0);
}

TEST(Progress, CountsAndBestFromManyThreads) {
  Progress p;
  constexpr int kThreads = 4, kEach = 20000;
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&p, t] {
      for (int i = 0; i < kEach; ++i) {
        p.evaluations.fetch_add(1);
        // Every thread offers a different sequence; the largest of all is thread 3's last.
        p.offer_best(static_cast<double>(i * kThreads + t));
      }
    });
  for (std::thread& t : pool) t.join();
  EXPECT_EQ(p.evaluations.load(), kThreads * kEach);
  EXPECT_EQ(p.best.load(), static_cast<double>((kEach - 1) * kThreads + kThreads - 1));
}

namespace {

ftk::design::DesignOptions quick_options() {
  ftk::design::DesignOptions o;
  o.measure.manifolds.ik_starts = 8;
  o.max_evaluations = 60;
  return o;
}

std::vector<ftk::design::BatchDesign> batch(Progress* progress, int threads) {
  const ftk::DhTable t = baseline("4dof.csv");
  ftk::design::DesignOptions o = quick_options();
  o.progress = progress;
  ftk::design::BatchOptions b;
  b.restarts = 3;
  b.threads = threads;
  b.duplicate_tolerance = -1;  // every restart's design is kept, so that each can be counted
  return ftk::design::run_batch(
      t, o, b, [](const ftk::DhTable& s, const ftk::design::DesignOptions& options) {
        return ftk::design::CoordinateAscent<Task::position, 4>(s, ftk::design::DesignSpace(4),
                                                                options);
      });
}

}  // namespace

TEST(Progress, TheDesignerCountsEveryEvaluationAndRestart) {
  Progress p;
  const auto designs = batch(&p, 2);
  ASSERT_EQ(designs.size(), 3u);
  long evaluations = 0;
  double best = 0;
  for (const auto& d : designs) {
    evaluations += d.result.evaluations;
    best = std::max(best, d.result.size);
  }
  EXPECT_EQ(p.total.load(), 3);
  EXPECT_EQ(p.done.load(), 3);
  EXPECT_EQ(p.evaluations.load(), evaluations);
  EXPECT_EQ(p.best.load(), best);  // redundancy 1: the size is the objective
}

TEST(Progress, CountersDoNotChangeADesign) {
  Progress p;
  const auto watched = batch(&p, 1), plain = batch(nullptr, 1);
  ASSERT_EQ(watched.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(watched[k].result.size, plain[k].result.size);
    EXPECT_EQ(watched[k].result.evaluations, plain[k].result.evaluations);
    EXPECT_EQ(ftk::io::format_dh_csv(watched[k].result.table),
              ftk::io::format_dh_csv(plain[k].result.table));
  }
}

TEST(Progress, FindMaxCountsEveryStartAndKeepsItsWinner) {
  const ftk::DhTable t = baseline("4dof.csv");
  const ftk::Model<4> model(t);
  ftk::AnalyzeOptions o;
  o.find_max = 25;
  o.size.manifolds.ik_starts = 4;
  const auto search = [&](Progress* progress, std::optional<ftk::SizeResult>& screen) {
    ftk::AnalyzeOptions options = o;
    options.progress = progress;
    bool interrupted = false;
    const Eigen::Vector4d q = ftk::detail::largest_singular_location<Task::position, 4>(
        model, t.configuration(), options, interrupted, screen);
    EXPECT_FALSE(interrupted);
    return q;
  };
  Progress p;
  std::optional<ftk::SizeResult> watched_screen, plain_screen;
  const Eigen::Vector4d watched = search(&p, watched_screen), plain = search(nullptr, plain_screen);
  EXPECT_EQ(p.total.load(), 25);
  EXPECT_EQ(p.done.load(), 25);
  ASSERT_TRUE(watched_screen && plain_screen);
  EXPECT_EQ(p.best.load(), watched_screen->size);  // the winner is the largest screened
  EXPECT_EQ(watched, plain);
  EXPECT_EQ(watched_screen->size, plain_screen->size);
}

}  // namespace ftk_test
