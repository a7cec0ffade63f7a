// The best design of one run so far, and the rule that says when it is optimal (docs/theory.md
// §3.7), shared by every design backend.
//
// Designs are compared by the objective the backend maximizes. For redundancy 1 that is the
// traced size, exact, and a design is optimal when it reaches (1 − tolerance) of the optimum;
// the locked-joint measure then cross-checks it. For redundancy ≥ 2 the default objective is
// the eq. 7 estimate: fast, but a weak and noisy lower bound that depends on the singular
// configuration the arm was driven to. There a design's size is the one ftk_analyze reports
// (the union of the locked-joint measure and eq. 7's arcs, docs/theory.md §3.6), and that
// figure decides: it is taken of every new best design whose estimate comes within
// `locked_within` of the optimum, and of the final design.
//
// A region objective (DesignOptions::region, docs/theory.md §6.1) compares designs by the
// region's figure, which is optimal at 1 − tolerance; with any region given, the final design's
// region figures are measured once more from its DH CSV as written, so that ftk_map reports the
// same figures for the file. The two-failure objective (DesignOptions::two_failures, §6.3)
// compares designs by the two-failure size on the search's coarse grid, optimal at
// 1 − tolerance; the final design is measured once more on the fine grid from its DH CSV as
// written, as ftk_analyze --failures 2 measures the file.
//
// With DesignOptions::snap the final design is put on a decimal grid first and evaluated
// afresh — driven to a singularity again from its configuration, since the grid moves it by up
// to half a step and a singular configuration of the old arm is not one of the new — so that
// the table written is the one measured.
#pragma once

#include <Eigen/Core>
#include <utility>

#include "ftk/design/design_space.hpp"
#include "ftk/design/objective.hpp"
#include "ftk/design/types.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/size.hpp"

namespace ftk::design {

/// The best design of one run so far (see the top of this file).
template <Task T, int N>
class BestDesign {
 public:
  BestDesign(const SizeObjective<T, N>& objective, const DesignOptions& options)
      : objective_(&objective), options_(&options) {
    result_.optimal_size = objective.optimal_size();
    result_.kind = objective.kind();
  }

  double goal() const { return (1 - options_->tolerance) * objective_->best_score(); }
  double objective() const { return result_.objective; }
  bool optimal() const { return optimal_; }

  /// Takes evaluation c if it scores higher than the best so far; true if it did.
  bool offer(const Evaluation<N>& c) {
    if (!c.ok || (has_ && c.score <= result_.objective)) return false;
    has_ = true;
    result_.objective = c.score;
    result_.size = c.size;
    take(c);
    if (!objective_->objective_is_bound()) {
      optimal_ = c.score >= goal();
    } else if (c.size >= (1 - options_->locked_within) * result_.optimal_size) {
      measure();
    } else {
      optimal_ = false;
    }
    if (options_->progress != nullptr)
      options_->progress->offer_best(result_.kind == Objective::point ? result_.size
                                                                      : result_.objective);
    if (!result_.history.empty() && result_.history.back().value == c.score)
      result_.history.back().best = result_.objective;
    return true;
  }

  /// Appends evaluation `index` (1-based) to the history (DesignOptions::record_history), with
  /// the best value so far; offer() updates that when it takes the evaluation.
  void record(long index, const Evaluation<N>& e) {
    if (!options_->record_history) return;
    HistoryEntry h;
    h.evaluation = index;
    if (e.ok) h.value = e.score;
    if (has_) h.best = result_.objective;
    result_.history.push_back(h);
  }

  /// Records a design that could not be measured at all (the result is then `failed`).
  void set_unmeasured(const DhTable& table) {
    if (!has_) result_.table = table;
  }

  /// The run's result: `status` is why the backend stopped, unless the best design is optimal.
  /// After a stop (DesignOptions::stop) the final measure is skipped, so that the run ends
  /// promptly: for r ≥ 2 the size is then the objective's (eq. 7) and the locked-joint figure
  /// stays empty, for r = 1 an optimal design is not cross-checked; either way the status is
  /// `interrupted`. A stop during the final measure ends it the same way.
  DesignResult finish(DesignStatus status, long evaluations, int sweeps, double seconds) {
    const bool stopped = stop_requested(options_->stop);
    if (has_ && stopped &&
        (objective_->objective_is_bound() ? !measured_ : optimal_ && options_->confirm_locked)) {
      optimal_ = false;
      status = DesignStatus::interrupted;
    } else if (has_) {
      if (options_->snap > 0) snap();
      if (objective_->objective_is_bound() && !measured_) measure();
      if (optimal_ && !objective_->objective_is_bound() && objective_->kind() == Objective::point) {
        result_.confirmed = !options_->confirm_locked || cross_check();
        if (!result_.confirmed) {
          optimal_ = false;  // the run stopped at the goal, but the cross-check disagrees
          status = DesignStatus::no_improvement;
        }
      }
      if (objective_->region().given() && !cut_short_) measure_region();
      if (objective_->two_failures().on && !cut_short_) measure_pairs();
      if (optimal_) status = DesignStatus::optimal;
      if (cut_short_) status = DesignStatus::interrupted;
    } else {
      status = stopped ? DesignStatus::interrupted : DesignStatus::failed;
    }
    result_.status = status;
    result_.measured = has_;
    result_.evaluations = evaluations;
    result_.sweeps = sweeps;
    result_.seconds = seconds;
    return result_;
  }

 private:
  /// Evaluation c as the best design (its objective figures; not yet measured as reported).
  void take(const Evaluation<N>& c) {
    result_.report = c.report;
    result_.table = objective_->space().apply(objective_->baseline(), c.p);
    for (int i = 0; i < c.q.size(); ++i) result_.table.rows[i].theta = c.q[i];
    p_ = c.p;
    q_ = c.q;
    measured_ = false;
  }

  /// The best design on the grid of DesignOptions::snap, evaluated from its configuration (see
  /// the top of this file). A design already on the grid stays as it is; one whose evaluation
  /// fails or is cut short by a stop stays off the grid, as it was measured.
  void snap() {
    const Eigen::VectorXd p = objective_->space().snapped(p_, options_->snap);
    if (p == p_) return;
    Evaluation<N> e;
    if (!objective_->evaluate(p, q_, e, true)) return;
    result_.objective = e.score;
    result_.size = e.size;
    take(e);
    if (!objective_->objective_is_bound()) optimal_ = e.score >= goal();
  }

  /// The region's figures of the final design as its DH CSV reads back, so that ftk_map
  /// reports the same for the file. A stop during the map leaves them empty and the run
  /// `interrupted`.
  void measure_region() {
    const DhTable written = io::parse_dh_csv(io::format_dh_csv(result_.table), "the design");
    result_.region = objective_->region_figures(written);
    cut_short_ = !result_.region.has_value();
  }

  /// The two-failure figures of the final design as its DH CSV reads back, on the fine grid. A
  /// stop during the measure leaves them empty and the run `interrupted`.
  void measure_pairs() {
    const DhTable written = io::parse_dh_csv(io::format_dh_csv(result_.table), "the design");
    result_.pairs = objective_->pair_figures(written);
    cut_short_ = !result_.pairs.has_value();
  }

  /// r ≥ 2: the design's size as ftk_analyze reports it, which decides whether it is optimal.
  /// A stop during the measure leaves the objective's figures in place (a cut measure is a
  /// lower bound, not the design's size).
  void measure() {
    SizeResult reported = objective_->reported(result_.table);
    if ((cut_short_ = reported.interrupted)) {
      optimal_ = false;
      return;
    }
    result_.report = std::move(reported);
    result_.size = result_.report.size;
    optimal_ = result_.confirmed = result_.size >= goal();
    measured_ = true;
  }

  /// r = 1: the locked-joint measure of an optimal design, within 0.05 rad of the goal.
  bool cross_check() {
    SizeOptions o = objective_->measure();
    o.method = SizeMethod::locked;
    const Eigen::Matrix<double, N, 1> q = result_.table.configuration();
    const SizeResult locked = measure_size<T, N>(Model<N>(result_.table), q, o);
    if ((cut_short_ = locked.interrupted)) return false;  // a lower bound checks nothing
    result_.report.size_locked = locked.size;
    result_.report.ranges_locked = locked.ranges;
    return locked.size >= goal() - 0.05;
  }

  const SizeObjective<T, N>* objective_;
  const DesignOptions* options_;
  DesignResult result_;
  Eigen::VectorXd p_;              ///< the best design's parameters (clamped)
  Eigen::Matrix<double, N, 1> q_;  ///< and its singular configuration
  bool has_ = false;               ///< a design was measured
  bool optimal_ = false;
  bool measured_ = false;   ///< r ≥ 2: result_ holds the reported size of the best design
  bool cut_short_ = false;  ///< a stop cut the reported size or the cross-check short
};

}  // namespace ftk::design
