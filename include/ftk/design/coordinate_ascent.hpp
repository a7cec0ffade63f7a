// The source's Algorithm 1 (docs/theory.md §3.7): drive the arm to a singular configuration,
// measure the size of the manifolds there, and sweep the design parameters p = [a; d; α] one
// at a time with multiplicative steps β·p_i (additive where p_i = 0), re-driving to a
// singularity from where the arm stood after every change. A step that grows the size is kept
// and repeated; one that does not is undone. A sweep without any gain halves β and measures the
// best design so far again from new random configurations. The run stops at the optimum
// (within a tolerance; see best_design.hpp) or at a sweep, evaluation or time budget, or when
// asked to. With a region objective (DesignOptions::region) "the size" is the region's figure:
// the ascent compares Evaluation::score, which is the size for the source's objective.
//
// ftk's addition (DesignOptions::pattern_move, on by default; off gives the source's algorithm
// exactly): a pattern move in the manner of Hooke and Jeeves. One-at-a-time steps crawl where
// the optimum wants several entries to change together (many zero lengths made non-zero at
// once): each sweep gains a little on every entry and the next sweep must find the same
// direction again. So after a sweep that gained, the sweep's whole change d = p_after −
// p_before is taken again as one move from where the sweep ended, and the move is repeated
// with d doubled while it gains; the first move that does not gain is undone. The sweep stays
// the core: the pattern move only extrapolates what a sweep found, under the same budgets.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>

#include "ftk/design/best_design.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/design/objective.hpp"
#include "ftk/design/run_budget.hpp"
#include "ftk/design/types.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"

namespace ftk::design {

template <Task T, int N>
class CoordinateAscent {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  CoordinateAscent(DhTable baseline, DesignSpace space, DesignOptions options)
      : baseline_(std::move(baseline)),
        space_(std::move(space)),
        options_(options),
        objective_(baseline_, space_, options_.measure, options_.singular, options_.stop,
                   options_.region, options_.two_failures) {}

  DesignResult run() {
    RunContext<T, N> run(objective_, options_, kSalt);
    Ascent a(run);
    if (!run.start(baseline_, space_, a.p, a.cur)) return run.finish(DesignStatus::failed, 0);
    a.best_p = a.cur.p;
    a.beta = options_.beta_initial;
    a.stop = run.best().optimal();
    int sweeps = 0;
    int failed = 0;
    for (int sweep = 0; !a.stop && sweep < options_.max_sweeps; ++sweep) {
      sweeps = sweep + 1;
      const Eigen::VectorXd before = a.p;
      const bool gained = this->sweep(a);
      if (a.stop) break;
      if (gained) {
        failed = 0;
        if (options_.pattern_move) pattern_move(a, a.p - before);
        continue;
      }
      if (++failed >= options_.max_failed_sweeps) {
        a.status = DesignStatus::no_improvement;
        break;
      }
      a.beta *= options_.beta_shrink;
      if (a.beta < options_.beta_min) a.beta = options_.beta_initial;
      remeasure_best(a);
      if ((a.stop = a.stop || run.best().optimal())) break;
    }
    return run.finish(a.status, sweeps);
  }

 private:
  using Current = Evaluation<N>;
  static constexpr std::uint64_t kSalt = 0xA1;  ///< of the random start configurations
  static constexpr double kPatternGrowth = 2;   ///< of the step of a pattern move that gained

  /// The state of one run.
  struct Ascent {
    explicit Ascent(RunContext<T, N>& r) : run(r) {}
    RunContext<T, N>& run;
    Eigen::VectorXd p;       ///< the current design
    Current cur;             ///< its evaluation
    Eigen::VectorXd best_p;  ///< the best design so far
    double beta = 0;
    JointVector seen_q;  ///< where the last evaluation that reached a singularity stood
    bool seen = false;
    void saw(const JointVector& q) {
      seen_q = q;
      seen = true;
    }
    bool stop = false;  ///< at the optimum, out of budget or interrupted
    DesignStatus status = DesignStatus::budget;
  };

  /// Sets a.status and a.stop when the budget is used up or the run is interrupted.
  static bool out_of_budget(Ascent& a) {
    const auto reason = a.run.budget().stop_reason();
    if (!reason) return false;
    a.status = *reason;
    return a.stop = true;
  }

  /// One sweep over the free entries; true if any step gained.
  bool sweep(Ascent& a) {
    bool gained = false;
    for (int i = 0; i < space_.size() && !a.stop; ++i) {
      if (!space_.is_free(i)) continue;
      for (const double sign : {+1.0, -1.0}) {
        const bool moved = climb(a, i, sign);
        gained = gained || moved;
        if (moved || a.stop) break;  // a direction that paid off is not undone by the other
      }
    }
    return gained;
  }

  /// Steps entry i in direction `sign` while the size grows; true if it moved at all. The
  /// first step that does not gain is undone (a.p and a.cur stay as they were).
  bool climb(Ascent& a, int i, double sign) {
    bool moved = false;
    for (int k = 0; k < options_.max_steps_per_entry; ++k) {
      if (out_of_budget(a)) break;
      Eigen::VectorXd trial = a.p;
      trial[i] = space_.stepped(a.p, i, sign * a.beta);
      space_.clamp(trial);
      if (trial[i] == a.p[i]) break;  // at a bound
      Current next;
      const bool ok = a.run.evaluate(trial, a.cur.q, next);
      if (ok) a.saw(next.q);
      if (!ok || next.score <= a.cur.score + options_.min_gain) break;
      moved = true;
      if (accept(a, trial, next)) break;
    }
    return moved;
  }

  /// Makes the evaluated trial the current design; true when that ends the run (optimal).
  static bool accept(Ascent& a, const Eigen::VectorXd& trial, const Current& next) {
    a.p = trial;
    a.cur = next;
    if (a.run.best().offer(a.cur)) a.best_p = a.cur.p;
    return a.stop = a.run.best().optimal();
  }

  /// ftk's pattern move after a sweep that gained (see the top of this file): d = the sweep's
  /// change of p; from its end p, p + d, then steps of 2d, 4d, ... while the size grows; the
  /// first that does not grow is undone. True if it moved. The twists' share of d is wrapped,
  /// so that a sweep that carried an α across ±π does not extrapolate a full turn.
  bool pattern_move(Ascent& a, Eigen::VectorXd d) {
    bool moved = false;
    for (int i = 2 * space_.dof(); i < space_.size(); ++i) d[i] = wrap_angle(d[i]);
    for (int k = 0; k < options_.max_steps_per_entry; ++k, d *= kPatternGrowth) {
      if (out_of_budget(a)) break;
      Eigen::VectorXd trial = a.p + d;
      space_.clamp(trial);
      if (trial == a.p) break;  // at the bounds
      Current next;
      // A move of several entries at once can take the arm too far for the drive from the
      // current configuration; the last one that reached a singularity is tried next.
      bool ok = a.run.evaluate(trial, a.cur.q, next);
      if (!ok && a.seen && a.seen_q != a.cur.q && !out_of_budget(a))
        ok = a.run.evaluate(trial, a.seen_q, next);
      if (ok) a.saw(next.q);
      if (!ok || next.score <= a.cur.score + options_.min_gain) break;
      moved = true;
      if (accept(a, trial, next)) break;
    }
    return moved;
  }

  /// After a sweep without gain. The size depends on the singular location the arm is driven
  /// to: the best design so far is measured again from new random start configurations, and
  /// the ascent goes on from the best of them. (Going on from the current design at whatever
  /// location a random start reaches, often a much smaller one, would lead the ascent away
  /// from its best design.)
  void remeasure_best(Ascent& a) {
    BestDesign<T, N>& best = a.run.best();
    Current restart;
    for (int k = 0, found = 0; k < 4 * options_.restart_starts && found < options_.restart_starts;
         ++k) {
      if (out_of_budget(a)) break;
      Current fresh;
      if (!a.run.evaluate(a.best_p, a.run.random_start(), fresh)) continue;
      ++found;
      if (best.offer(fresh)) a.best_p = fresh.p;
      if (!restart.ok || fresh.score > restart.score) restart = fresh;
      if (best.optimal()) break;
    }
    if (restart.ok) {
      a.p = restart.p;
      a.cur = restart;
    }
  }

  DhTable baseline_;
  DesignSpace space_;
  DesignOptions options_;
  SizeObjective<T, N> objective_;
};

}  // namespace ftk::design
