// What the two-failure measure (ftk/measure/two_failures.hpp) takes and gives back:
// TwoFailureOptions -> two_failure_measure(...) -> TwoFailureResult.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ftk/detail/enum_names.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/locked/locked_joint_result.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct TwoFailureOptions {
  /// Grid step of the torus of locked angles [rad]: K = ⌈2π/step⌉ angles per joint (step clamped
  /// to [0.1°, 45°]), K² cells per pair.
  double step = deg_to_rad(5.0);
  int multistart_seeds = 2;  ///< at a cell continuation did not reach: this many seeds (nearest
                             ///< in the two locked angles first), moved there
  int multistart = 2;        ///< then this many seeded random configurations
  /// The cold starts (multistart_seeds + multistart) run only at the cells of a sub-lattice of
  /// this spacing [rad] (every s-th angle of each joint, s = round(spacing / step) ≥ 1) that the
  /// flood has not reached; a success floods the whole grid from there. A part of A_ij that holds
  /// no seed's cell and no lattice cell is missed.
  double multistart_spacing = deg_to_rad(15.0);
  int seed_search = 32;       ///< unlocked multi-start IK runs looking for more seeds (the other
                              ///< manifolds of x_d) before the pairs; 0: the given seeds only
  int max_given_seeds = 512;  ///< given seeds beyond this many are thinned (evenly, in order)
  std::uint64_t seed = 1;     ///< fixes every random choice
  /// Budget per pair (so that the result does not depend on the thread count): IK solves.
  long max_solves_per_pair = 1'000'000;
  double time_limit = 0;         ///< seconds, all pairs together; 0 = none (a cut run is not
                                 ///< deterministic)
  int threads = 1;               ///< pairs measured in parallel; the result does not depend on it
  double seed_tolerance = 1e-6;  ///< a seed must satisfy task_distance ≤ this
  int continuation_iterations = 30;      ///< IK iterations from a neighbouring cell's solution
  int multistart_iterations = 100;       ///< IK iterations from a seed or a random start
  double ik_tolerance = 1e-11;           ///< a cell is reachable when IK gets this close
  double rank_loss_ik_tolerance = 1e-9;  ///< … or this close where the reduced arm lost rank
  bool limits = false;  ///< only configurations inside the joint limits count; the locked angles
                        ///< then range over the limits (cells outside them are not counted)
  bool record_cells = false;  ///< keep every cell's state and solution (PairArea::cells)
  StopFlag stop = nullptr;    ///< set to end the measure at the next IK solve
};

enum class TwoFailureStatus {
  complete,       ///< every pair measured
  budget,         ///< a pair hit max_solves_per_pair: its fraction is a lower bound
  time_limit,     ///< time_limit reached: the fractions are lower bounds
  interrupted,    ///< TwoFailureOptions::stop was set: the fractions are lower bounds
  no_solution,    ///< no seed reaches x_d (unreachable location): every fraction 0
  not_redundant,  ///< redundancy r < 2: two locked joints leave fewer joints than the task
                  ///< needs, so every fraction is 0 by definition (not computed)
  invalid_input,  ///< x_d not finite
};

inline const char* to_string(TwoFailureStatus s) {
  static constexpr detail::EnumName<TwoFailureStatus> kNames[] = {
      {TwoFailureStatus::complete, "complete"},
      {TwoFailureStatus::budget, "budget"},
      {TwoFailureStatus::time_limit, "time_limit"},
      {TwoFailureStatus::interrupted, "interrupted"},
      {TwoFailureStatus::no_solution, "no_solution"},
      {TwoFailureStatus::not_redundant, "not_redundant"},
      {TwoFailureStatus::invalid_input, "invalid_input"},
  };
  return detail::name_of(kNames, s);
}

/// One cell of a pair's grid (when recorded): whether the pair (φ_i, φ_j) at its centre is
/// reachable, and the configuration found there.
struct PairCell {
  bool reachable = false;
  Eigen::VectorXd theta;  ///< [rad], wrapped to [-π, π); empty when not reachable
};

/// A_ij of one pair of joints on the K × K grid of (φ_i, φ_j) = (−π + aΔ, −π + bΔ), Δ = 2π/K.
struct PairArea {
  int i = 0, j = 0;     ///< 0-based, i < j
  long reachable = 0;   ///< cells found reachable
  long cells = 0;       ///< cells counted: K², or those inside both joints' limits
  double fraction = 0;  ///< reachable / cells, the area fraction |A_ij| / 4π² on the grid
  long solves = 0;      ///< IK solves spent on this pair
  TwoFailureStatus status = TwoFailureStatus::complete;
  std::vector<PairCell> cells_found;  ///< K² cells, row a·K + b, when options.record_cells
};

struct TwoFailureResult {
  TwoFailureStatus status = TwoFailureStatus::no_solution;
  int dof = 0;
  int redundancy = 0;
  int grid = 0;                 ///< K, angles per joint
  double step = 0;              ///< Δ = 2π/K [rad]
  std::vector<PairArea> pairs;  ///< (0,1), (0,2), …, (n−2, n−1); empty when not_redundant
  double mean = 0;              ///< mean fraction over the pairs, the two-failure size
  int worst = -1;               ///< index into pairs of the smallest fraction (first of ties)
  long solves = 0;              ///< IK solves in total (seeds and pairs)
  int seeds = 0;                ///< valid seeds used
  bool complete() const { return status == TwoFailureStatus::complete; }
  /// The fraction of the worst pair, 0 when there is none.
  double worst_fraction() const { return worst >= 0 ? pairs[worst].fraction : 0.0; }
};

}  // namespace ftk
