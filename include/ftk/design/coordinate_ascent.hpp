// Algorithm 1 of the source (DESIGN.md §3 "Coordinate ascent on the design"): drive the arm to
// a singular configuration, measure the size of the manifolds there, and sweep the design
// parameters p = [a; d; α] one at a time with multiplicative steps β·p_i (additive where
// p_i = 0), re-driving to a singularity from where the arm stood after every change. A step
// that grows the size is kept and repeated; one that does not is undone. A sweep without any
// gain halves β and restarts from a new random configuration. The run stops at n·2π (within a
// tolerance) or at a sweep, evaluation or time budget, or when asked to.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "ftk/design/design_space.hpp"
#include "ftk/design/objective.hpp"
#include "ftk/dh_table.hpp"
#include "ftk/model.hpp"
#include "ftk/random.hpp"
#include "ftk/singularity.hpp"
#include "ftk/size_measure.hpp"
#include "ftk/task.hpp"

namespace ftk::design {

enum class DesignStatus { optimal, budget, no_improvement, interrupted, failed };

inline const char* to_string(DesignStatus s) {
  switch (s) {
    case DesignStatus::optimal: return "optimal";
    case DesignStatus::budget: return "budget";
    case DesignStatus::no_improvement: return "no-improvement";
    case DesignStatus::interrupted: return "interrupted";
    case DesignStatus::failed: return "failed";
  }
  return "?";
}

struct DesignOptions {
  SizeOptions measure;           ///< the objective (method eq7 or locked for r ≥ 2)
  SingularityOptions singular;   ///< driving to a singularity
  double beta_initial = 0.2;     ///< first step size β (relative)
  double beta_min = 1e-3;        ///< β is reset to beta_initial after it shrinks below this
  double beta_shrink = 0.5;      ///< β ← β·shrink after a sweep without gain
  double tolerance = 1e-3;       ///< optimal when size ≥ (1 − tolerance)·n·2π
  double min_gain = 1e-6;        ///< smaller gains count as none [rad]
  int max_sweeps = 400;
  long max_evaluations = 20000;
  double time_limit = 0;         ///< seconds; 0 = none (only this makes a run timing-dependent)
  int max_failed_sweeps = 16;    ///< consecutive sweeps without gain before giving up
  int max_steps_per_entry = 50;  ///< repeated steps of one entry within a sweep
  std::uint64_t seed = 1;
  bool confirm_locked = true;    ///< confirm an optimal design with the locked-joint measure
  const std::atomic<bool>* stop = nullptr;  ///< set to interrupt (e.g. from SIGINT)
};

struct DesignResult {
  DesignStatus status = DesignStatus::failed;
  DhTable table;  ///< the best design; its theta column is the singular configuration measured
  SizeReport report;
  double size = 0;
  double optimal_size = 0;
  long evaluations = 0;
  int sweeps = 0;
  double seconds = 0;
  bool confirmed = false;  ///< the locked-joint measure agreed with an optimal size
  double fraction() const { return optimal_size > 0 ? size / optimal_size : 0; }
};

/// Confirms an optimal design by the locked-joint measure (DESIGN.md §3) before it is reported:
/// re-measures best.table at its singular configuration (its θ column) with SizeMethod::locked
/// and stores the result in best.report. A design the locked measure does not find within
/// 0.05 rad of the goal is demoted to no_improvement. Every backend calls this.
template <Task T, int N>
void confirm_locked(DesignResult& best, const DesignOptions& options) {
  const Model<N> model(best.table);
  const Eigen::Matrix<double, N, 1> q = best.table.configuration();
  SizeOptions o = options.measure;
  o.method = SizeMethod::locked;
  const SizeReport locked = measure_size<T, N>(model, q, o);
  best.report.size_locked = locked.size;
  best.report.ranges_locked = locked.ranges;
  const double goal = (1 - options.tolerance) * best.optimal_size;
  best.confirmed = locked.size >= goal - 0.05;
  if (!best.confirmed) best.status = DesignStatus::no_improvement;
}

template <Task T, int N>
class CoordinateAscent {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  CoordinateAscent(DhTable baseline, DesignSpace space, DesignOptions options)
      : baseline_(std::move(baseline)),
        space_(std::move(space)),
        options_(options),
        objective_(baseline_, space_, options_.measure, options_.singular) {}

  DesignResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    Random rng(Random::derive(options_.seed, 0xA1));
    DesignResult best;
    best.optimal_size = baseline_.dof() * kTwoPi;
    const double goal = (1 - options_.tolerance) * best.optimal_size;

    Eigen::VectorXd p = space_.to_vector(baseline_);
    space_.clamp(p);
    JointVector q = baseline_.configuration();
    Current cur;
    if (!evaluate(p, q, cur)) {
      // The baseline's own configuration may be hopeless (NaN, no singularity nearby).
      for (int k = 0; k < 8 && !cur.ok; ++k) evaluate(p, rng.configuration<N>(baseline_.dof()), cur);
    }
    best.evaluations = evaluations_;
    if (!cur.ok) {
      best.table = space_.apply(baseline_, p);
      best.seconds = elapsed();
      return best;
    }
    keep_if_better(cur, best);

    double beta = options_.beta_initial;
    int failed = 0;
    DesignStatus status = DesignStatus::budget;
    const auto out_of_budget = [&] {
      if (options_.stop && options_.stop->load()) {
        status = DesignStatus::interrupted;
        return true;
      }
      if (evaluations_ >= options_.max_evaluations ||
          (options_.time_limit > 0 && elapsed() >= options_.time_limit)) {
        status = DesignStatus::budget;
        return true;
      }
      return false;
    };
    bool stop = best.size >= goal;
    if (stop) status = DesignStatus::optimal;
    for (int sweep = 0; !stop && sweep < options_.max_sweeps; ++sweep) {
      best.sweeps = sweep + 1;
      bool gained = false;
      for (int i = 0; i < space_.size() && !stop; ++i) {
        if (!space_.is_free(i)) continue;
        for (const double sign : {+1.0, -1.0}) {
          bool moved = false;
          for (int k = 0; k < options_.max_steps_per_entry; ++k) {
            if ((stop = out_of_budget())) break;
            Eigen::VectorXd trial = p;
            trial[i] = space_.stepped(p, i, sign * beta);
            space_.clamp(trial);
            if (trial[i] == p[i]) break;  // at a bound
            Current next;
            if (!evaluate(trial, cur.q, next) || next.size <= cur.size + options_.min_gain)
              break;  // restore: p, cur stay as they were
            p = trial;
            cur = next;
            moved = gained = true;
            keep_if_better(cur, best);
            if (best.size >= goal) {
              stop = true;
              status = DesignStatus::optimal;
              break;
            }
          }
          if (moved || stop) break;  // a direction that paid off is not undone by the other
        }
      }
      if (stop) break;
      if (gained) {
        failed = 0;
        continue;
      }
      // No gain in a whole sweep: smaller steps, and a new random start configuration.
      if (++failed >= options_.max_failed_sweeps) {
        status = DesignStatus::no_improvement;
        break;
      }
      beta *= options_.beta_shrink;
      if (beta < options_.beta_min) beta = options_.beta_initial;
      for (int k = 0; k < 8; ++k) {
        if ((stop = out_of_budget())) break;
        Current fresh;
        if (evaluate(p, rng.configuration<N>(baseline_.dof()), fresh)) {
          cur = fresh;
          keep_if_better(cur, best);
          break;
        }
      }
      if (best.size >= goal) {
        status = DesignStatus::optimal;
        break;
      }
    }
    best.status = status;
    if (status == DesignStatus::optimal && options_.confirm_locked) confirm(best);
    best.evaluations = evaluations_;
    best.seconds = elapsed();
    return best;
  }

 private:
  using Current = Evaluation<N>;

  bool evaluate(const Eigen::VectorXd& p, const JointVector& q_start, Current& out) {
    ++evaluations_;
    return objective_.evaluate(p, q_start, out);
  }

  void keep_if_better(const Current& c, DesignResult& best) const {
    if (!c.ok || (best.table.dof() > 0 && c.size <= best.size)) return;
    best.size = c.size;
    best.report = c.report;
    best.table = space_.apply(baseline_, c.p);
    for (int i = 0; i < c.q.size(); ++i) best.table.rows[i].theta = c.q[i];
  }

  void confirm(DesignResult& best) const { confirm_locked<T, N>(best, options_); }

  DhTable baseline_;
  DesignSpace space_;
  DesignOptions options_;
  SizeObjective<T, N> objective_;
  long evaluations_ = 0;
};

}  // namespace ftk::design
