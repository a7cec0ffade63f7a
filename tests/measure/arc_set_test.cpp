// ArcSet (angle_set.hpp): exact measures by hand, and random unions of arcs against a fine
// brute-force grid on the circle.
//
// Built in libstdc++'s debug mode, so that ArcSet's own vector handling is checked too (index
// bounds in normalize(), and the self-insert that `s.merge(s)` would otherwise do silently).
// Nothing here passes a standard container across the GoogleTest boundary. (Other standard
// libraries ignore the macro.)
#define _GLIBCXX_DEBUG 1
#include "ftk/measure/arc_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace ftk_test {

using ftk::ArcSet;
using ftk::kPi;
using ftk::kTwoPi;

// ---- wrap_angle / angle_diff -----------------------------------------------------------------

TEST(WrapAngle, MapsIntoMinusPiPi) {
  EXPECT_DOUBLE_EQ(ftk::wrap_angle(0.5), 0.5);
  EXPECT_NEAR(ftk::wrap_angle(0.5 + 3 * kTwoPi), 0.5, 1e-14);
  EXPECT_NEAR(ftk::wrap_angle(-0.5 - 7 * kTwoPi), -0.5, 1e-13);
  EXPECT_NEAR(ftk::wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(ftk::wrap_angle(kPi), -kPi);
  EXPECT_NEAR(ftk::angle_diff(-3.0, 3.0), kTwoPi - 6.0, 1e-15);
  EXPECT_NEAR(ftk::angle_diff(3.0, -3.0), 6.0 - kTwoPi, 1e-15);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng), w = ftk::wrap_angle(x);
    EXPECT_GE(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(x - w, kTwoPi), 0.0, 1e-12) << x;
  }
}

// ---- exact cases -----------------------------------------------------------------------------

TEST(ArcSet, EmptyAndFull) {
  ArcSet s;
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.measure(), 0.0);
  EXPECT_FALSE(s.contains(0.0));
  EXPECT_FALSE(s.is_full());
  const ArcSet f = ArcSet::full();
  EXPECT_DOUBLE_EQ(f.measure(), kTwoPi);
  EXPECT_TRUE(f.is_full());
  EXPECT_TRUE(f.contains(123.0));
}

TEST(ArcSet, SingleArc) {
  ArcSet s;
  s.add_interval(0.25, 1.25);
  EXPECT_DOUBLE_EQ(s.measure(), 1.0);
  EXPECT_TRUE(s.contains(1.0));
  EXPECT_TRUE(s.contains(1.0 + kTwoPi));
  EXPECT_TRUE(s.contains(0.25));
  EXPECT_FALSE(s.contains(1.3));
  EXPECT_TRUE(s.contains(1.3, 0.1));
  EXPECT_FALSE(s.contains(-1.0));
  // Reversed bounds mean the same sweep.
  ArcSet r;
  r.add_interval(1.25, 0.25);
  EXPECT_DOUBLE_EQ(r.measure(), 1.0);
}

// docs/theory.md §1: an arc from 170° to −170° through 180° counts 20°, not 340°.
TEST(ArcSet, ArcThroughPiCountsTheShortWay) {
  const double deg = kPi / 180;
  ArcSet s;
  s.add_step(170 * deg, -170 * deg);
  EXPECT_NEAR(s.measure(), 20 * deg, 1e-14);
  EXPECT_TRUE(s.contains(kPi));
  EXPECT_TRUE(s.contains(-kPi));
  EXPECT_TRUE(s.contains(175 * deg));
  EXPECT_TRUE(s.contains(-175 * deg));
  EXPECT_FALSE(s.contains(0.0));
  EXPECT_FALSE(s.contains(165 * deg));
  ASSERT_EQ(s.arcs().size(), 2u);  // split at ±π
  // The same arc as an unwrapped interval, in both directions of add_step.
  ArcSet t;
  t.add_interval(170 * deg, 190 * deg);
  EXPECT_NEAR(t.measure(), 20 * deg, 1e-14);
  ArcSet u;
  u.add_step(-170 * deg, 170 * deg);
  EXPECT_NEAR(u.measure(), 20 * deg, 1e-14);
  // Wrapped to a far-away turn.
  ArcSet v;
  v.add_interval(170 * deg + 10 * kTwoPi, 190 * deg + 10 * kTwoPi);
  EXPECT_NEAR(v.measure(), 20 * deg, 1e-12);
  EXPECT_TRUE(v.contains(kPi));
}

TEST(ArcSet, ToleranceWrapsAroundPi) {
  ArcSet s;
  s.add_interval(kPi - 0.5, kPi - 0.01);  // ends just before +π
  EXPECT_FALSE(s.contains(-kPi + 0.01));
  EXPECT_TRUE(s.contains(-kPi + 0.01, 0.03));
  ArcSet t;
  t.add_interval(-kPi + 0.01, -kPi + 0.5);  // starts just after −π
  EXPECT_FALSE(t.contains(kPi - 0.01));
  EXPECT_TRUE(t.contains(kPi - 0.01, 0.03));
}

TEST(ArcSet, ArcsOfTwoPiOrMoreAreFull) {
  ArcSet s;
  s.add_interval(0.3, 0.3 + kTwoPi);
  EXPECT_TRUE(s.is_full());
  EXPECT_DOUBLE_EQ(s.measure(), kTwoPi);
  ArcSet t;
  t.add_interval(-20.0, 20.0);
  EXPECT_DOUBLE_EQ(t.measure(), kTwoPi);
  t.add_interval(0, 1);  // nothing to add to a full set
  EXPECT_DOUBLE_EQ(t.measure(), kTwoPi);
  // Just short of a full turn.
  ArcSet u;
  u.add_interval(1.0, 1.0 + kTwoPi - 1e-3);
  EXPECT_NEAR(u.measure(), kTwoPi - 1e-3, 1e-12);
  EXPECT_FALSE(u.is_full());
  EXPECT_FALSE(u.contains(1.0 - 5e-4));
}

TEST(ArcSet, OverlapsAreCountedOnce) {
  ArcSet s;
  s.add_interval(0, 1);
  s.add_interval(0.5, 1.5);
  s.add_interval(0.2, 0.3);
  s.add_interval(2, 2.5);
  EXPECT_DOUBLE_EQ(s.measure(), 2.0);
  const auto& arcs = s.arcs();
  ASSERT_EQ(arcs.size(), 2u);
  EXPECT_DOUBLE_EQ(arcs[0].first, 0.0);
  EXPECT_DOUBLE_EQ(arcs[0].second, 1.5);
  EXPECT_DOUBLE_EQ(arcs[1].first, 2.0);
  EXPECT_DOUBLE_EQ(arcs[1].second, 2.5);
  // Arcs that together close the circle.
  ArcSet c;
  c.add_interval(-kPi, 0);
  c.add_interval(0, kPi);
  EXPECT_DOUBLE_EQ(c.measure(), kTwoPi);
  EXPECT_TRUE(c.is_full());
}

TEST(ArcSet, PointsCountZeroButAreContained) {
  ArcSet s;
  s.add_point(0.7);
  s.add_point(-2.0 + kTwoPi);
  EXPECT_EQ(s.measure(), 0.0);
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(s.contains(0.7));
  EXPECT_TRUE(s.contains(-2.0, 1e-12));
  EXPECT_FALSE(s.contains(0.8));
}

TEST(ArcSet, NonFiniteInputIsIgnored) {
  ArcSet s;
  s.add_interval(0, std::nan(""));
  s.add_interval(-std::numeric_limits<double>::infinity(), 0);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.measure(), 0.0);
}

TEST(ArcSet, Merge) {
  ArcSet a, b;
  a.add_interval(0, 1);
  b.add_interval(0.5, 2);
  b.add_step(3.0, -3.0);
  a.merge(b);
  EXPECT_NEAR(a.measure(), 2.0 + (kTwoPi - 6.0), 1e-14);
  EXPECT_NEAR(b.measure(), 1.5 + (kTwoPi - 6.0), 1e-14);  // b unchanged
  ArcSet full = ArcSet::full();
  a.merge(full);
  EXPECT_TRUE(a.is_full());
  ArcSet c;
  c.add_interval(1, 2);
  full.merge(c);
  EXPECT_DOUBLE_EQ(full.measure(), kTwoPi);
  // Merging a set into itself changes nothing.
  ArcSet d;
  for (int i = 0; i < 20; ++i) d.add_interval(0.3 * i - 3, 0.3 * i - 2.95);
  const double before = d.measure();
  d.merge(d);
  EXPECT_DOUBLE_EQ(d.measure(), before);
}

// ---- random arcs against a brute-force grid ----------------------------------------------------

constexpr int kBins = 2'000'000;
constexpr double kBinWidth = kTwoPi / kBins;

struct Arc {
  double lo, hi;  // unwrapped, hi ≥ lo
};

// Angle x is in the sweep [lo, hi] iff its turn past lo, in [0, 2π), is at most hi − lo.
bool in_arc(double x, const Arc& a) {
  if (a.hi - a.lo >= kTwoPi) return true;
  double t = std::fmod(x - a.lo, kTwoPi);
  if (t < 0) t += kTwoPi;
  return t <= a.hi - a.lo;
}

// Marks bins whose centre lies on an arc, by walking the arc's bins from its start (independent
// of ArcSet's split-at-±π logic).
std::vector<char> grid_bins(const std::vector<Arc>& arcs) {
  std::vector<char> bin(kBins, 0);
  for (const Arc& a : arcs) {
    const double len = std::min(a.hi - a.lo, kTwoPi);
    // First bin centre at or after lo: centre of bin i is −π + (i + ½)·w.
    const double start = (a.lo + kPi) / kBinWidth - 0.5;
    const auto first = static_cast<std::int64_t>(std::ceil(start));
    const auto count = static_cast<std::int64_t>(std::floor(start + len / kBinWidth)) - first + 1;
    for (std::int64_t k = 0; k < std::min<std::int64_t>(count, kBins); ++k) {
      std::int64_t i = (first + k) % kBins;
      if (i < 0) i += kBins;
      bin[i] = 1;
    }
  }
  return bin;
}

double grid_measure(const std::vector<Arc>& arcs) {
  std::int64_t filled = 0;
  for (char b : grid_bins(arcs)) filled += b;
  return filled * kBinWidth;
}

TEST(ArcSet, RandomArcsMatchABruteForceGrid) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> start(-20, 20), unit(0, 1);
  std::uniform_int_distribution<int> how_many(1, 12);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Arc> arcs;
    ArcSet s;
    const int count = how_many(rng);
    for (int i = 0; i < count; ++i) {
      const double lo = start(rng);
      // Mostly short arcs, some long, now and then longer than a full turn.
      const double r = unit(rng);
      const double len = r < 0.6 ? 0.8 * unit(rng) : r < 0.95 ? 5.0 * unit(rng) : 7 + unit(rng);
      const int how = static_cast<int>(unit(rng) * 3);
      if (how == 0) {
        s.add_interval(lo, lo + len);
        arcs.push_back({lo, lo + len});
      } else if (how == 1) {
        s.add_interval(lo + len, lo);  // reversed
        arcs.push_back({lo, lo + len});
      } else {
        // add_step covers the shorter way round, whichever direction it is given.
        const double to = lo + (unit(rng) < 0.5 ? 1 : -1) * std::min(len, kPi - 1e-6);
        s.add_step(lo, to);
        arcs.push_back({std::min(lo, to), std::max(lo, to)});
      }
    }
    // Sometimes build it as two sets merged.
    ArcSet merged;
    if (trial % 3 == 0) {
      ArcSet a, b;
      for (std::size_t i = 0; i < arcs.size(); ++i)
        (i % 2 ? a : b).add_interval(arcs[i].lo, arcs[i].hi);
      merged = a;
      merged.merge(b);
    }
    const double expected = grid_measure(arcs);
    const double tol = 3 * kBinWidth * static_cast<double>(arcs.size());
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(arcs.size()) + " arcs");
    EXPECT_NEAR(s.measure(), expected, tol);
    if (trial % 3 == 0) {
      EXPECT_NEAR(merged.measure(), expected, tol);
    }
    // The arcs are disjoint, sorted, inside [−π, π] and add up to the measure.
    double sum = 0, last = -kPi;
    for (const auto& [a, b] : s.arcs()) {
      EXPECT_GE(a, -kPi);
      EXPECT_LE(b, kPi);
      EXPECT_LE(a, b);
      EXPECT_GE(a, last);
      last = b;
      sum += b - a;
    }
    EXPECT_NEAR(std::min(sum, kTwoPi), s.measure(), 1e-12);
    // contains() against the definition, away from the arc ends.
    for (int p = 0; p < 200; ++p) {
      const double x = start(rng);
      bool inside = false, near_end = false;
      for (const Arc& a : arcs) {
        inside = inside || in_arc(x, a);
        near_end = near_end ||
                   (a.hi - a.lo < kTwoPi && (std::abs(std::remainder(x - a.lo, kTwoPi)) < 1e-9 ||
                                             std::abs(std::remainder(x - a.hi, kTwoPi)) < 1e-9));
      }
      if (near_end) continue;
      EXPECT_EQ(s.contains(x), inside) << "x = " << x;
    }
  }
}

// A ∩ B (the part of an angle set inside a joint's limits) against the grid: a bin counts when
// both unions hold it.
TEST(ArcSet, RandomIntersectionsMatchABruteForceGrid) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> start(-20, 20), unit(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Arc> arcs[2];
    ArcSet sets[2];
    for (int k = 0; k < 2; ++k)
      for (int i = 0, count = 1 + trial % 5; i < count; ++i) {
        const double lo = start(rng), len = unit(rng) < 0.1 ? 7.0 : 3.0 * unit(rng);
        arcs[k].push_back({lo, lo + len});
        sets[k].add_interval(lo, lo + len);
      }
    const std::vector<char> a = grid_bins(arcs[0]), b = grid_bins(arcs[1]);
    std::int64_t both = 0;
    for (int i = 0; i < kBins; ++i) both += a[i] && b[i];
    const ArcSet x = sets[0].intersection(sets[1]);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(x.measure(), both * kBinWidth, 3 * kBinWidth * (arcs[0].size() + arcs[1].size()));
    EXPECT_NEAR(sets[1].intersection(sets[0]).measure(), x.measure(), 1e-12);
    EXPECT_NEAR(x.intersection(x).measure(), x.measure(), 1e-12);
    EXPECT_LE(x.measure(), std::min(sets[0].measure(), sets[1].measure()) + 1e-12);
  }
  EXPECT_EQ(ArcSet().intersection(ArcSet::full()).measure(), 0.0);
}

// The grid itself must be right, or the property test above proves nothing.
TEST(ArcSet, BruteForceGridSelfCheck) {
  EXPECT_NEAR(grid_measure({{0, 1}}), 1.0, 2 * kBinWidth);
  EXPECT_NEAR(grid_measure({{3, 4}}), 1.0, 2 * kBinWidth);  // through π
  EXPECT_NEAR(grid_measure({{0, 1}, {0.5, 1.5}}), 1.5, 2 * kBinWidth);
  EXPECT_NEAR(grid_measure({{0, 10}}), kTwoPi, 0);
  EXPECT_NEAR(grid_measure({{-40, -39}}), 1.0, 2 * kBinWidth);
}

}  // namespace ftk_test
