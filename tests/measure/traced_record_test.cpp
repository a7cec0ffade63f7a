// TracedRecord's indexed on-traced test against a plain scan written here: the same answer for
// every query, on random polylines on the torus with segments across ±π, long segments, single
// samples and a non-finite sample, for queries on, near and far from them.
#include "ftk/measure/tracer/traced_record.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/random.hpp"

namespace {

using Vec = Eigen::VectorXd;
using Polylines = std::vector<std::vector<Vec>>;

double torus(double x) { return std::remainder(x, ftk::kTwoPi); }

// The distance from q to the segment from a along the shortest way to b (b = a: the point),
// measured from a's side: q − a taken mod 2π per angle.
double segment_distance(const Vec& q, const Vec& a, const Vec* b) {
  const int n = static_cast<int>(q.size());
  std::vector<double> pa(n), ab(n, 0.0);
  double l2 = 0, dot = 0;
  for (int i = 0; i < n; ++i) {
    pa[i] = torus(q[i] - a[i]);
    if (b) ab[i] = torus((*b)[i] - a[i]);
    l2 += ab[i] * ab[i];
    dot += pa[i] * ab[i];
  }
  const double t = l2 > 0 ? std::min(1.0, std::max(0.0, dot / l2)) : 0.0;
  double d2 = 0;
  for (int i = 0; i < n; ++i) d2 += (pa[i] - t * ab[i]) * (pa[i] - t * ab[i]);
  return std::sqrt(d2);
}

// Every segment's distance from q, in the order added (NaN where a sample is not finite).
std::vector<double> scan(const Polylines& lines, const Vec& q) {
  std::vector<double> d;
  for (const auto& line : lines)
    for (std::size_t k = 0; k < line.size(); ++k)
      d.push_back(segment_distance(q, line[k], k + 1 < line.size() ? &line[k + 1] : nullptr));
  return d;
}

// Random polylines in n angles: random walks with steps up to `step` that wrap across ±π, a few
// long jumps (up to 2.5 rad per angle), single-sample polylines, one non-finite sample.
template <int N>
Polylines random_polylines(ftk::Random& rng, int n, double step, ftk::tracer::TracedRecord<N>& r) {
  Polylines lines(12);
  for (std::size_t b = 0; b < lines.size(); ++b) {
    r.begin_branch();
    const int count = b % 4 == 3 ? 1 : 6 + static_cast<int>(rng.uniform() * 40);
    Vec p = rng.configuration<Eigen::Dynamic>(n);
    if (b == 0) p[0] = ftk::kPi - 0.01;  // starts at the seam
    for (int k = 0; k < count; ++k) {
      if (b == 5 && k == 3) p[1] = std::numeric_limits<double>::quiet_NaN();
      lines[b].push_back(p);
      r.add(p);
      const double jump = rng.uniform() < 0.1 ? 2.5 : step;
      for (int i = 0; i < n; ++i) p[i] = ftk::wrap_angle(p[i] + jump * rng.uniform(-1, 1));
      if (b == 5 && k == 3) p[1] = 0.5;
    }
  }
  return lines;
}

// Queries on the segments, near them and anywhere.
Vec random_query(ftk::Random& rng, const Polylines& lines, int n, int trial) {
  const auto& line = lines[static_cast<std::size_t>(trial) % lines.size()];
  const std::size_t k = static_cast<std::size_t>(rng.uniform() * line.size());
  Vec q = line[k];
  if (k + 1 < line.size()) {
    const double t = rng.uniform();
    for (int i = 0; i < n; ++i) q[i] += t * torus(line[k + 1][i] - line[k][i]);
  }
  const double spread = trial % 3 == 0 ? 0.0 : trial % 3 == 1 ? 3e-3 : 3.0;
  for (int i = 0; i < n; ++i) q[i] = ftk::wrap_angle(q[i] + spread * rng.normal());
  if (!q.allFinite()) q = rng.configuration<Eigen::Dynamic>(n);
  return q;
}

// For each query and radius: below `enough` exactly when the scan finds a segment closer, and
// then the first such segment's distance; and the full minimum with enough = 0.
template <int N>
void expect_same_answers(double radius, double piece, double step, std::uint64_t seed) {
  ftk::Random rng(seed);
  const int n = N == Eigen::Dynamic ? 7 : N;
  ftk::tracer::TracedRecord<N> record(radius, piece);
  const Polylines lines = random_polylines<N>(rng, n, step, record);
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec q = random_query(rng, lines, n, trial);
    const Eigen::Matrix<double, N, 1> qn = q;
    const std::vector<double> all = scan(lines, q);
    double min = ftk::kInf;
    for (double d : all)
      if (d < min) min = d;  // NaN never
    for (double enough : {1e-3, 2e-3, 0.5 * radius, radius}) {
      const double d = record.distance(qn, enough);
      // The index changes which segments are measured, never how: exactly the full scan's
      // verdict.
      EXPECT_EQ(d < enough, record.distance(qn) < enough) << "trial " << trial;
      if (std::abs(min - enough) < 1e-12) continue;  // a tie up to rounding: either answer
      if (min < enough) {
        ++hits;
        const double first =
            *std::find_if(all.begin(), all.end(), [&](double x) { return x < enough; });
        EXPECT_NEAR(d, first, 1e-12) << "trial " << trial << " enough " << enough;
      } else {
        EXPECT_GE(d, enough) << "trial " << trial << " enough " << enough;
      }
    }
    EXPECT_NEAR(record.distance(qn), min, 1e-12);
  }
  EXPECT_GT(hits, 100);  // the queries do test the near case
}

}  // namespace

TEST(TracedRecordIndex, SameAnswersAsAScanWithCellsOfAStep) {
  expect_same_answers<4>(0.01, 0.06, 0.06, 1);
  expect_same_answers<Eigen::Dynamic>(0.01, 0.06, 0.06, 2);
}

TEST(TracedRecordIndex, SameAnswersWithSegmentsOfManyPieces) {
  // Cells 0.012 wide, steps up to 0.1 per angle: most segments span several cells.
  expect_same_answers<4>(2e-3, 0.01, 0.1, 3);
  expect_same_answers<Eigen::Dynamic>(3e-3, 0.01, 0.1, 4);
}

TEST(TracedRecordIndex, SameAnswersWithOneOrTwoCellsPerAngle) {
  expect_same_answers<4>(0.01, 2.5, 0.06, 5);  // two cells per angle: every cell a neighbour
  expect_same_answers<3>(0.01, 4.0, 0.3, 6);   // one cell
}

TEST(TracedRecordIndex, SameAnswersWithoutAnIndex) {
  expect_same_answers<4>(0, 0, 0.06, 7);  // no radius: every query scans
}

TEST(TracedRecordIndex, EmptyAndSingleSampleRecords) {
  ftk::tracer::TracedRecord<3> record(0.01, 0.06);
  const Eigen::Vector3d q(ftk::kPi - 1e-3, 0, 0);
  EXPECT_EQ(record.distance(q, 2e-3), ftk::kInf);
  record.begin_branch();
  record.add(Eigen::Vector3d(-ftk::kPi + 5e-4, 0, 0));  // 1.5e-3 from q across the seam
  EXPECT_NEAR(record.distance(q, 2e-3), 1.5e-3, 1e-12);
  EXPECT_GE(record.distance(q, 1e-3), 1e-3);
  record.begin_branch();  // an empty branch, then a segment through q
  record.begin_branch();
  record.add(Eigen::Vector3d(ftk::kPi - 1e-3, -1, 0));
  record.add(Eigen::Vector3d(ftk::kPi - 1e-3, 1, 0));    // 2 rad long: many cells
  EXPECT_NEAR(record.distance(q, 2e-3), 1.5e-3, 1e-12);  // the first in order wins
  EXPECT_NEAR(record.distance(q, 1e-3), 0, 1e-15);
  EXPECT_NEAR(record.distance(q), 0, 1e-15);
  record.clear();
  EXPECT_EQ(record.distance(q, 2e-3), ftk::kInf);
}
