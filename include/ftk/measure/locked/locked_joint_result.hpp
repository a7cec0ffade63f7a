// What the locked-joint measure (ftk/measure/locked_joint.hpp) takes and gives back:
// LockedJointOptions -> locked_joint_measure(...) -> LockedJointResult.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ftk/detail/enum_names.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/visits.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct LockedJointOptions {
  double step = deg_to_rad(1.0);  ///< grid resolution of the sweep [rad]
  int multistart = 16;            ///< random starts where continuation fails
  int multistart_seeds = 8;       ///< before them: this many seeds (nearest θ_i first)
  int seed_search = 32;    ///< unlocked multi-start IK runs that look for more seeds (the other
                           ///< manifolds of x_d) before the sweep; 0: the given seeds only
  std::uint64_t seed = 1;  ///< fixes every random choice
  double boundary_tolerance = 1e-4;  ///< bisection width at a range boundary [rad]
  long max_solves = 2'000'000;       ///< budget: IK solves in total
  double time_limit = 0;             ///< seconds; 0 = none (a cut run is not deterministic)
  double seed_tolerance = 1e-6;  ///< a seed must satisfy task_distance ≤ this (polished by IK)
  double max_jump = 1.0;  ///< a continuation step whose solution moves any joint further than
                          ///< this [rad] does not count as crossing the interval
  int continuation_iterations = 30;      ///< IK iterations for a warm-started (continuation) solve
  int multistart_iterations = 100;       ///< IK iterations for a cold (multi-start) solve
  double ik_tolerance = 1e-11;           ///< IK convergence, on task_distance
  double rank_loss_ik_tolerance = 1e-9;  ///< IK convergence where the reduced arm has lost rank
                                         ///< (σ_m/σ_1 ≤ 1e-3 with the joint locked)
  bool limits = false;      ///< only configurations inside the model's joint limits count
  StopFlag stop = nullptr;  ///< set to end the sweep at the next IK solve
  VisitOptions visits;      ///< the grid solutions' conditioning (and the solutions, if asked)
};

enum class LockedJointStatus {
  complete,       ///< every joint swept
  budget,         ///< max_solves reached: the sets are a lower bound
  time_limit,     ///< time_limit reached: the sets are a lower bound
  interrupted,    ///< LockedJointOptions::stop was set: the sets are a lower bound
  no_solution,    ///< no seed reaches x_d (unreachable location): size 0
  invalid_input,  ///< x_d not finite: size 0
};

inline const char* to_string(LockedJointStatus s) {
  static constexpr detail::EnumName<LockedJointStatus> kNames[] = {
      {LockedJointStatus::complete, "complete"},
      {LockedJointStatus::budget, "budget"},
      {LockedJointStatus::time_limit, "time_limit"},
      {LockedJointStatus::interrupted, "interrupted"},
      {LockedJointStatus::no_solution, "no_solution"},
      {LockedJointStatus::invalid_input, "invalid_input"},
  };
  return detail::name_of(kNames, s);
}

template <int N = Eigen::Dynamic>
struct LockedJointResult {
  using JointVector = Eigen::Matrix<double, N, 1>;
  LockedJointStatus status = LockedJointStatus::no_solution;
  std::vector<ArcSet> sets;  ///< A_i per joint
  Eigen::VectorXd ranges;    ///< |A_i| per joint [rad], in [0, 2π]
  double size = 0;           ///< Σ ranges
  long solves = 0;           ///< IK solves spent (each start of a multi-start counts one)
  int seeds = 0;             ///< valid seeds used (given ones and found ones)
  /// Per joint: configurations reaching x_d at the seeds' angles and at every refined range
  /// boundary (θ_i there is the boundary angle), wrapped to [-π, π).
  std::vector<std::vector<JointVector>> witnesses;
  Visits visits;  ///< the solution at every grid angle reached, per locked joint
  bool complete() const { return status == LockedJointStatus::complete; }
};

}  // namespace ftk
