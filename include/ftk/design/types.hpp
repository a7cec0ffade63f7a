// The options, result and status of a design run, shared by every backend (docs/theory.md §3.7).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ftk/detail/enum_names.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/pair/two_failure_result.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/progress.hpp"
#include "ftk/region/map.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk::design {

enum class DesignStatus {
  optimal,
  budget,
  no_improvement,
  interrupted,
  failed,
  not_redundant,  ///< n ≤ m: the manifolds are isolated points, there is nothing to design
};

inline const char* to_string(DesignStatus s) {
  static constexpr ftk::detail::EnumName<DesignStatus> kNames[] = {
      {DesignStatus::optimal, "optimal"},
      {DesignStatus::budget, "budget"},
      {DesignStatus::no_improvement, "no-improvement"},
      {DesignStatus::interrupted, "interrupted"},
      {DesignStatus::failed, "failed"},
      {DesignStatus::not_redundant, "not-redundant"}};
  return ftk::detail::name_of(kNames, s);
}

/// What a design maximizes (docs/theory.md §6.1, §6.3): the size at its singular location (the
/// source's objective), a figure of a region of locations (RegionObjective), or the two-failure
/// size at its singular location (TwoFailureObjective).
enum class Objective {
  point,         ///< the size of the manifolds at the design's singular location
  region,        ///< the mean fraction size/optimal over the region's reachable locations
  region_ft,     ///< the fault-tolerant fraction of the region's reachable locations
  two_failures,  ///< the two-failure size (mean pair fraction) at the singular location
};

inline const char* to_string(Objective o) {
  static constexpr ftk::detail::EnumName<Objective> kNames[] = {
      {Objective::point, "point"},
      {Objective::region, "region"},
      {Objective::region_ft, "region-ft"},
      {Objective::two_failures, "two-failures"}};
  return ftk::detail::name_of(kNames, o);
}

/// The region of a region objective, and of the region figures a design's result carries
/// (with Objective::point too, when a region is given: they are then measured once, of the
/// final design). Either `around` locations that move with the design — drawn as
/// around_locations(x*, task, around, radius, angle, map.seed) about its singular location x*,
/// the same offsets for every design — or a `fixed` region of the task space.
struct RegionObjective {
  Objective kind = Objective::point;
  std::optional<Region> fixed;  ///< locations fixed in the task space (a grid, a file)
  int around = 0;               ///< > 0: this many locations about the singular location
  double radius = 0;            ///< [m]
  double angle = 0;             ///< [rad], pose and orientation tasks
  /// The measure at each location, as ftk_map's (its seed also draws the `around` offsets). Its
  /// task, reference, threads, stop and progress are the designer's: a design's locations are
  /// mapped on the thread of its restart, from its singular configuration.
  MapOptions map;

  bool given() const { return fixed.has_value() || around > 0; }
};

/// The two-failure objective (ftk_design --failures 2, docs/theory.md §6.3): a design scores the
/// two-failure size at its singular location, measured as ftk_analyze --failures 2 measures it
/// (seeded by the configurations of the size measure ftk_analyze reports). The search measures on
/// a coarse grid, `search.step`, since one measure costs K² IK solves per pair; the final design
/// is measured once more on the fine grid, `final_step`, from its DH CSV as written.
struct TwoFailureObjective {
  bool on = false;
  /// The measure of every evaluation; its stop, limits and threads (1: restarts run in
  /// parallel) are the designer's.
  TwoFailureOptions search = [] {
    TwoFailureOptions o;
    o.step = deg_to_rad(15.0);
    return o;
  }();
  double final_step = deg_to_rad(5.0);  ///< [rad]
};

struct DesignOptions {
  /// The objective: for r ≥ 2 the eq. 7 estimate by default (SizeMethod::eq7), or the
  /// locked-joint measure (locked), or their union as ftk_analyze reports it (standard).
  SizeOptions measure = [] {
    SizeOptions o;
    o.method = SizeMethod::eq7;
    return o;
  }();
  SingularityOptions singular;  ///< driving to a singularity
  double beta_initial = 0.2;    ///< first step size β (relative)
  double beta_min = 1e-3;       ///< β is reset to beta_initial after it shrinks below this
  double beta_shrink = 0.5;     ///< β ← β·shrink after a sweep without gain
  double tolerance = 1e-3;      ///< optimal when size ≥ (1 − tolerance)·optimum
  double locked_within = 0.02;  ///< eq. 7 objective: a new best within this fraction of the
                                ///< optimum is measured by the locked-joint measure
  double min_gain = 1e-6;       ///< smaller gains count as none [rad]
  int max_sweeps = 400;
  long max_evaluations = 20000;
  double time_limit = 0;         ///< seconds; 0 = none (only this makes a run timing-dependent)
  int max_failed_sweeps = 16;    ///< consecutive sweeps without gain before giving up
  int max_steps_per_entry = 50;  ///< repeated steps of one entry within a sweep
  int restart_starts = 4;        ///< random start configurations tried after a failed sweep
  /// ftk's addition to Algorithm 1 (coordinate_ascent.hpp, docs/theory.md §3.7): after a sweep
  /// that gained, step along the sweep's whole change of p while that gains. Off (the default,
  /// by measurement: README "Benchmarks"): the source's Algorithm 1 exactly.
  bool pattern_move = false;
  std::uint64_t seed = 1;
  bool confirm_locked = true;  ///< r = 1: cross-check an optimal design by the locked measure
  /// > 0: the final design's free a, d [m] and α [deg] are put on multiples of this (decimal)
  /// step before its final measure (best_design.hpp), so that it prints short and what is
  /// written is what was measured; 0: full precision. The search itself is never snapped.
  double snap = 0;
  StopFlag stop = nullptr;  ///< set to interrupt (e.g. from SIGINT); ftk/stop_flag.hpp
  /// Counters for a watcher (ftk/progress.hpp): evaluations, restarts done of total, best size.
  Progress* progress = nullptr;
  /// The objective and its region (default: the size at the singular location, no region).
  RegionObjective region;
  /// On: maximize the two-failure size instead (region.kind must then be point; a region given
  /// is measured of the final design only).
  TwoFailureObjective two_failures;
  /// Keep DesignResult::history, one entry per evaluation. Off, a campaign of many long
  /// restarts holds no per-evaluation record; on or off, the designs are the same.
  bool record_history = true;
};

/// One evaluation of the objective in a design run (docs/theory.md §3.7, "History"), in the
/// order the backend made them. `value` is what the backend maximizes (the size, eq. 7's
/// estimate for r ≥ 2 by default), named generically so that any objective fits.
struct HistoryEntry {
  long evaluation = 0;          ///< 1 .. DesignResult::evaluations
  std::optional<double> value;  ///< the objective measured; none: no singularity was reached
                                ///< (or a stop cut the measure short)
  std::optional<double> best;   ///< the best value of the run once this evaluation was
                                ///< offered; none until a first design was measured
};

struct DesignResult {
  DesignStatus status = DesignStatus::failed;
  DhTable table;      ///< the best design; its theta column is the singular configuration measured
  SizeResult report;  ///< its size as ftk_analyze reports it (r ≥ 2: locked ∪ eq. 7)
  double size = 0;    ///< report.size
  double objective = 0;  ///< what the backend maximized (r ≥ 2 by default: the eq. 7 estimate;
                         ///< a region objective: the region's figure)
  double optimal_size = 0;
  long evaluations = 0;
  int sweeps = 0;
  double seconds = 0;
  bool confirmed = false;  ///< the locked-joint measure agreed with an optimal size
  bool measured = false;   ///< some design was measured; false: size, report, fraction are no
                           ///< figures (status failed, or a stop cut the first measure short)
  /// With a region (DesignOptions::region): the region's figures of the design as written (its
  /// DH CSV read back), the figures ftk_map reports for it. Empty without a region, or when a
  /// stop cut them short.
  std::optional<RegionSummary> region;
  /// With DesignOptions::two_failures: the final design's two-failure figures on the fine grid
  /// (TwoFailureObjective::final_step), measured from its DH CSV as written, as ftk_analyze
  /// --failures 2 measures the file. Empty otherwise, or when a stop cut them short.
  std::optional<TwoFailureResult> pairs;
  Objective kind = Objective::point;  ///< what `objective` is the figure of
  /// Every evaluation of the run (DesignOptions::record_history; empty when off): entry k is
  /// evaluation k + 1. The final best is `objective` unless DesignOptions::snap moved the design
  /// (its re-measure is not an evaluation of the search).
  std::vector<HistoryEntry> history;
  double fraction() const { return optimal_size > 0 ? size / optimal_size : 0; }
};

}  // namespace ftk::design
