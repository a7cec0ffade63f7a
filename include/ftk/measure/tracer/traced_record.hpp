// The record of what the tracer has traced at one location: every sample, branch after branch,
// as polylines on the torus. A new start is on a traced manifold when it lies within a small
// distance of one of them (docs/theory.md §3 "All manifolds of a location": each manifold is
// traced once however many IK starts land on it).
//
// The record keeps an index so that the on-traced test does not scan every segment: a uniform
// grid over the first (up to) three joint angles mod 2π, hashed, whose cells are at least
// radius + piece wide. Every segment is cut into pieces of at most `piece` (most segments are
// one piece: steps are bounded by TraceOptions::step_max), and the segment is filed under the
// cell of each piece's first point. A segment closer than `enough` ≤ radius to q then has a
// piece whose first point differs from q by less than radius + piece in every angle (mod 2π),
// so it is filed in q's cell or a neighbour of it: a query visits 3³ cells and tests exactly
// the segments it finds there, with the same arithmetic as the full scan.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/measure/tracer/torus.hpp"

namespace ftk::tracer {

template <int N>
class TracedRecord {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  /// Queries with 0 < enough ≤ radius use the index (others scan every segment); segments are
  /// filed in pieces of at most `piece` [rad].
  explicit TracedRecord(double radius = 0.01, double piece = 0.06) {
    const double side = (radius + piece) * (1 + 1e-6);  // the margin covers rounding
    if (radius > 0 && piece > 0 && std::isfinite(side)) {
      radius_ = radius;
      piece_ = piece;
      cells_ = static_cast<std::uint64_t>(
          std::clamp(std::floor(kTwoPi / side), 1.0, static_cast<double>(kMaxCells)));
      side_ = kTwoPi / static_cast<double>(cells_);
    }
  }

  void clear() {
    coords_.clear();
    count_ = 0;
    branch_first_.clear();
    continues_.clear();
    entries_.clear();
    unfiled_.clear();
    std::fill(heads_.begin(), heads_.end(), -1);
  }

  /// Starts a new polyline; the samples added next belong to it.
  void begin_branch() { branch_first_.push_back(count_); }

  void add(const JointVector& q) {
    const std::size_t k = count_++;
    n_ = static_cast<int>(q.size());
    coords_.insert(coords_.end(), q.data(), q.data() + n_);
    continues_.push_back(false);
    if (pa_.size() != q.size()) {  // sized once, so that queries do not allocate
      pa_.resize(q.size());
      ab_.resize(q.size());
    }
    // Samples before the first branch belong to no polyline (the scan never reaches them).
    if (branch_first_.empty()) return;
    const bool first = k == branch_first_.back();
    if (!first) continues_[k - 1] = true;  // the previous sample's point becomes a segment
    if (cells_ == 0) return;
    dims_ = std::min<int>(static_cast<int>(q.size()), 3);
    if (!q.allFinite()) {
      unfiled_.push_back(k);
      return;  // and the segment to q is never closer than anything
    }
    file(k, cell_of(q.data()));
    if (first || !point(k - 1).allFinite()) return;  // no segment to q, or one unfiled already
    // The segment to q: file its further pieces.
    const double* a = coords_.data() + (k - 1) * n_;
    double ab[3], length2 = 0;
    for (int i = 0; i < static_cast<int>(q.size()); ++i) {
      const double d = wrap_angle(q[i] - a[i]);
      if (i < dims_) ab[i] = d;
      length2 += d * d;
    }
    const double pieces = std::ceil(std::sqrt(length2) / piece_);
    if (pieces > kMaxPieces) {
      unfiled_.push_back(k - 1);
      return;
    }
    std::uint64_t last = cell_of(a);
    for (int j = 1; j < pieces; ++j) {
      double p[3];
      for (int i = 0; i < dims_; ++i) p[i] = a[i] + (j / pieces) * ab[i];
      const std::uint64_t c = cell_of(p);
      if (c != last) file(k - 1, c);
      last = c;
    }
  }

  std::size_t samples() const { return count_; }
  std::size_t branches() const { return branch_first_.size(); }

  /// Distance (on the torus) from q to the polylines, each segment measured from its first
  /// sample a as |wrapped(q − a) − t·wrapped(b − a)|; a polyline of one sample is a point. With
  /// enough > 0: the distance to the first sample or segment (in the order added) closer than
  /// `enough`, if any; otherwise a distance ≥ enough (with the index, the nearest of the
  /// segments looked at). With enough ≤ 0: the minimum over all of them. Not for concurrent
  /// queries on one record (they share scratch vectors).
  double distance(const JointVector& q, double enough = 0) const {
    if (enough > 0 && enough <= radius_ && dims_ > 0 && q.allFinite()) return indexed(q, enough);
    double best = kInf;
    for (std::size_t b = 0; b < branch_first_.size(); ++b) {
      const std::size_t end = b + 1 < branch_first_.size() ? branch_first_[b + 1] : count_;
      for (std::size_t k = branch_first_[b]; k < end; ++k) {
        best = std::min(best, element_distance(q, k));
        if (best < enough) return best;
      }
    }
    return best;
  }

 private:
  static constexpr std::uint64_t kMaxCells = 1u << 20;  // per angle: keys fit 60 bits
  static constexpr double kMaxPieces = 4096;  // a longer segment is looked at by every query

  struct Entry {
    std::uint64_t cell;
    std::size_t element;
    std::ptrdiff_t next;  // the next entry of the same hash bucket, or -1
  };

  // Sample k (flat storage: adding a sample allocates only as the vector grows).
  Eigen::Map<const JointVector> point(std::size_t k) const {
    return Eigen::Map<const JointVector>(coords_.data() + k * n_, n_);
  }

  // The distance from q to sample k: to its segment when the branch goes on, else to the point.
  // The same expressions as wrapped() and distance_to_segment(), in scratch vectors.
  double element_distance(const JointVector& q, std::size_t k) const {
    const Eigen::Map<const JointVector> a = point(k);
    pa_ = q - a;
    for (int i = 0; i < pa_.size(); ++i) pa_[i] = wrap_angle(pa_[i]);
    if (!continues_[k]) return pa_.norm();
    ab_ = point(k + 1) - a;
    for (int i = 0; i < ab_.size(); ++i) ab_[i] = wrap_angle(ab_[i]);
    return distance_to_segment<N>(pa_, ab_);
  }

  double indexed(const JointVector& q, double enough) const {
    std::size_t first = count_;  // the first element closer than enough
    double found = kInf, nearest = kInf;
    const auto look = [&](std::size_t k) {
      if (k >= first) return;
      const double d = element_distance(q, k);
      if (d < enough) {
        first = k;
        found = d;
      } else {
        nearest = std::min(nearest, d);
      }
    };
    for (std::size_t k : unfiled_) look(k);
    if (!heads_.empty()) {
      std::uint64_t around[3][3];
      int count[3] = {1, 1, 1};
      for (int i = 0; i < dims_; ++i) {
        const std::uint64_t c = coordinate(q[i]);
        if (cells_ <= 3) {
          for (std::uint64_t j = 0; j < cells_; ++j) around[i][j] = j;
          count[i] = static_cast<int>(cells_);
        } else {
          around[i][0] = c;
          around[i][1] = (c + 1) % cells_;
          around[i][2] = (c + cells_ - 1) % cells_;
          count[i] = 3;
        }
      }
      for (int i = dims_; i < 3; ++i) around[i][0] = 0;
      for (int x = 0; x < count[0]; ++x)
        for (int y = 0; y < count[1]; ++y)
          for (int z = 0; z < count[2]; ++z) {
            const std::uint64_t key =
                around[0][x] + cells_ * (around[1][y] + cells_ * around[2][z]);
            for (std::ptrdiff_t e = heads_[bucket(key)]; e >= 0; e = entries_[e].next)
              if (entries_[e].cell == key) look(entries_[e].element);
          }
    }
    return first < count_ ? found : nearest;
  }

  std::uint64_t coordinate(double angle) const {
    const auto c = static_cast<std::uint64_t>((wrap_angle(angle) + kPi) / side_);
    return std::min(c, cells_ - 1);  // wrap_angle(x) + π may round up to 2π
  }

  std::uint64_t cell_of(const double* p) const {
    std::uint64_t key = 0;
    for (int i = dims_ - 1; i >= 0; --i) key = key * cells_ + coordinate(p[i]);
    return key;
  }

  std::size_t bucket(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (heads_.size() - 1);
  }

  // Files element k under cell `key`; the table doubles when it holds more entries than buckets.
  void file(std::size_t k, std::uint64_t key) {
    if (entries_.size() >= heads_.size()) {
      heads_.assign(std::max<std::size_t>(1024, 2 * heads_.size()), -1);
      for (std::size_t e = 0; e < entries_.size(); ++e) link(e);
    }
    entries_.push_back({key, k, -1});
    link(entries_.size() - 1);
  }

  void link(std::size_t e) {
    std::ptrdiff_t& head = heads_[bucket(entries_[e].cell)];
    entries_[e].next = head;
    head = static_cast<std::ptrdiff_t>(e);
  }

  std::vector<double> coords_;  // every traced sample, branch after branch, n_ angles each
  std::size_t count_ = 0;
  int n_ = 0;
  std::vector<std::size_t> branch_first_;  // index of each branch's first sample
  std::vector<bool> continues_;            // per sample: its branch goes on to the next one
  double radius_ = 0, piece_ = 0, side_ = 0;
  std::uint64_t cells_ = 0;  // per angle; 0: no index
  int dims_ = 0;             // angles the grid covers (set by the first sample filed)
  std::vector<Entry> entries_;
  std::vector<std::ptrdiff_t> heads_;  // per hash bucket: its last entry, or -1
  std::vector<std::size_t> unfiled_;   // samples with a non-finite angle: always looked at
  mutable JointVector pa_, ab_;
};

}  // namespace ftk::tracer
