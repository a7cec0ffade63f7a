// A_ij of one pair of joints (docs/theory.md §6.3): the K × K grid of locked angles
// (φ_i, φ_j) = (−π + aΔ, −π + bΔ) flooded by continuation. A cell is reachable when IK with
// both joints held there (locked/locked_ik.hpp) reaches x_d to the IK tolerance, inside the
// joint limits when they apply; its solution then starts the IK at its four neighbours
// (indices wrap around the torus). The flood starts from every seed (moved to the cell nearest
// its θ_i, θ_j); where it stops, every cell of a coarser sub-lattice (multistart_spacing) not
// reached gets a seeded multi-start (the seeds nearest in (θ_i, θ_j), then random
// configurations), and any success floods again. A cell
// not found reachable is counted unreachable, so the fraction is a lower bound of the grid's
// (exact up to cells where the reduced arm reaches x_d only at a singular configuration).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/locked/locked_ik.hpp"
#include "ftk/measure/locked/locked_joint_result.hpp"
#include "ftk/measure/pair/two_failure_result.hpp"
#include "ftk/random.hpp"

namespace ftk::pair {

/// K angles per joint for a grid step [rad] (clamped to [0.1°, 45°]).
inline int grid_size(double step) {
  const double s = std::clamp(std::isfinite(step) ? step : kPi / 4, deg_to_rad(0.1), kPi / 4);
  return std::clamp(static_cast<int>(std::ceil(kTwoPi / s - 1e-9)), 8, 3600);
}

/// The options of the IK the pair sweep runs, as LockedIk takes them.
inline LockedJointOptions ik_options(const TwoFailureOptions& o, long max_solves,
                                     double time_limit) {
  LockedJointOptions l;
  l.multistart = o.multistart;
  l.multistart_seeds = o.multistart_seeds;
  l.seed_search = o.seed_search;
  l.seed = o.seed;
  l.max_solves = max_solves;
  l.time_limit = time_limit;
  l.seed_tolerance = o.seed_tolerance;
  l.continuation_iterations = o.continuation_iterations;
  l.multistart_iterations = o.multistart_iterations;
  l.ik_tolerance = o.ik_tolerance;
  l.rank_loss_ik_tolerance = o.rank_loss_ik_tolerance;
  l.limits = o.limits;
  l.stop = o.stop;
  return l;
}

inline TwoFailureStatus to_pair_status(LockedJointStatus s) {
  switch (s) {
    case LockedJointStatus::budget:
      return TwoFailureStatus::budget;
    case LockedJointStatus::time_limit:
      return TwoFailureStatus::time_limit;
    case LockedJointStatus::interrupted:
      return TwoFailureStatus::interrupted;
    default:
      return TwoFailureStatus::complete;
  }
}

template <Task T, int N>
class PairSweep {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  /// `ik_opt` (from ik_options) and `seeds` must outlive the sweep.
  PairSweep(const Model<N>& model, const Eigen::Isometry3d& x_d, const LockedJointOptions& ik_opt,
            const TwoFailureOptions& options, const std::vector<JointVector>& seeds)
      : opt_(options),
        seeds_(seeds),
        n_(model.dof()),
        K_(grid_size(options.step)),
        delta_(kTwoPi / K_),
        ik_(model, x_d, ik_opt),
        limits_(model, options.limits) {}

  /// A_ij for joints i < j.
  PairArea run(int i, int j) {
    i_ = i;
    j_ = j;
    ik_.lock_pair(i, j);
    rng_ = Random(Random::derive(opt_.seed, 0x7a11 + static_cast<std::uint64_t>(i * n_ + j)));
    const std::size_t cells = static_cast<std::size_t>(K_) * K_;
    reach_.assign(cells, kUnknown);
    solution_.assign(cells, JointVector::Zero(n_));
    queue_.clear();
    head_ = 0;
    PairArea area;
    area.i = i;
    area.j = j;
    for (int a = 0; a < K_; ++a)
      for (int b = 0; b < K_; ++b)
        if (!limits_.inside(i, phi(a)) || !limits_.inside(j, phi(b)))
          reach_[index(a, b)] = kOutside;
    for (const JointVector& s : seeds_) {
      if (ik_.aborted()) break;
      const int c = index(nearest(s[i]), nearest(s[j]));
      if (reach_[c] != kUnknown) continue;
      JointVector q = s;
      try_cell(c, q, false);
      flood();
    }
    const int s = lattice_stride();
    for (int a = 0; a < K_ && !ik_.aborted(); a += s)
      for (int b = 0; b < K_ && !ik_.aborted(); b += s) {
        const int c = index(a, b);
        if (reach_[c] != kUnknown) continue;
        if (!multistart(c)) reach_[c] = kFailed;
        flood();
      }
    for (std::size_t c = 0; c < cells; ++c) {
      if (reach_[c] == kOutside) continue;
      ++area.cells;
      if (reach_[c] == kReachable) ++area.reachable;
    }
    area.fraction =
        area.cells > 0 ? static_cast<double>(area.reachable) / static_cast<double>(area.cells) : 0;
    area.solves = ik_.solves();
    area.status = to_pair_status(ik_.abort_status());
    if (opt_.record_cells) {
      area.cells_found.resize(cells);
      for (std::size_t c = 0; c < cells; ++c) {
        area.cells_found[c].reachable = reach_[c] == kReachable;
        if (reach_[c] == kReachable) area.cells_found[c].theta = solution_[c];
      }
    }
    return area;
  }

  int grid() const { return K_; }

 private:
  enum : unsigned char { kUnknown, kReachable, kFailed, kOutside };

  double phi(int a) const { return -kPi + delta_ * a; }
  /// Every s-th angle of each joint gets the cold starts (TwoFailureOptions::multistart_spacing).
  int lattice_stride() const {
    const double s = opt_.multistart_spacing / delta_;
    return std::clamp(static_cast<int>(std::lround(std::isfinite(s) ? s : 1.0)), 1, K_);
  }
  int wrap_index(int a) const { return ((a % K_) + K_) % K_; }
  int nearest(double x) const {
    return wrap_index(static_cast<int>(std::lround((wrap_angle(x) + kPi) / delta_)));
  }
  int index(int a, int b) const { return a * K_ + b; }

  /// IK at cell c from q; on success the cell is reachable and queued.
  bool try_cell(int c, JointVector& q, bool cold) {
    const int saved = cold ? ik_.set_max_iterations(opt_.multistart_iterations) : 0;
    const IkResult r = ik_.solve_at(q, phi(c / K_), phi(c % K_));
    if (cold) ik_.set_max_iterations(saved);
    if (!r.converged()) return false;
    locked::wrap(q);
    q[i_] = wrap_angle(phi(c / K_));
    q[j_] = wrap_angle(phi(c % K_));
    reach_[c] = kReachable;
    solution_[c] = q;
    queue_.push_back(c);
    return true;
  }

  /// Continuation: each reachable cell's solution starts the IK at its unknown neighbours.
  void flood() {
    while (head_ < queue_.size()) {
      const int c = queue_[head_++];
      const int a = c / K_, b = c % K_;
      const int next[4] = {index(wrap_index(a + 1), b), index(wrap_index(a - 1), b),
                           index(a, wrap_index(b + 1)), index(a, wrap_index(b - 1))};
      for (const int d : next) {
        if (ik_.aborted()) return;
        if (reach_[d] != kUnknown) continue;
        JointVector q = solution_[c];
        try_cell(d, q, false);
      }
    }
  }

  /// The seeds nearest to cell c in (θ_i, θ_j), moved there, then random configurations.
  bool multistart(int c) {
    const double pa = phi(c / K_), pb = phi(c % K_);
    order_.clear();
    for (std::size_t s = 0; s < seeds_.size(); ++s)
      order_.push_back({std::max(std::abs(angle_diff(seeds_[s][i_], pa)),
                                 std::abs(angle_diff(seeds_[s][j_], pb))),
                        s});
    const std::size_t use =
        std::min(order_.size(), static_cast<std::size_t>(std::max(0, opt_.multistart_seeds)));
    std::partial_sort(order_.begin(), order_.begin() + use, order_.end());
    for (std::size_t s = 0; s < use; ++s) {
      if (ik_.aborted()) return false;
      JointVector q = seeds_[order_[s].second];
      if (try_cell(c, q, true)) return true;
    }
    for (int s = 0; s < opt_.multistart; ++s) {
      if (ik_.aborted()) return false;
      JointVector q = ik_.limits().template random_configuration<N>(rng_, n_);
      if (try_cell(c, q, true)) return true;
    }
    return false;
  }

  const TwoFailureOptions& opt_;
  const std::vector<JointVector>& seeds_;
  int n_;
  int K_;
  double delta_;
  locked::LockedIk<T, N> ik_;
  JointLimits limits_;
  int i_ = 0, j_ = 1;
  Random rng_{1};
  std::vector<unsigned char> reach_;
  std::vector<JointVector> solution_;
  std::vector<int> queue_;
  std::size_t head_ = 0;
  std::vector<std::pair<double, std::size_t>> order_;
};

}  // namespace ftk::pair
