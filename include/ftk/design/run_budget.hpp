// What every design backend does the same way (docs/theory.md §3.7, the source's Algorithm 1):
// the budget of a run (evaluations, wall time, the stop flag) and its start, which measures the
// baseline design before the backend changes anything.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <optional>

#include "ftk/design/best_design.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/design/objective.hpp"
#include "ftk/design/types.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/random.hpp"

namespace ftk::design {

/// The evaluation and time budget of one run, and its stop flag (DesignOptions). The clock
/// starts at construction; it is read only when a time limit is set, so that a run without one
/// depends on nothing but its options.
class Budget {
 public:
  explicit Budget(const DesignOptions& options)
      : max_evaluations_(options.max_evaluations),
        time_limit_(options.time_limit),
        stop_(options.stop),
        progress_(options.progress),
        t0_(std::chrono::steady_clock::now()) {}

  void count_evaluation() {
    ++evaluations_;
    if (progress_ != nullptr) progress_->evaluations.fetch_add(1, std::memory_order_relaxed);
  }
  long evaluations() const { return evaluations_; }
  long evaluations_left() const { return max_evaluations_ - evaluations_; }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  /// Seconds left; infinite without a time limit.
  double time_left() const { return time_limit_ > 0 ? time_limit_ - elapsed() : kInf; }

  bool interrupted() const { return stop_requested(stop_); }
  /// The evaluations or the time are used up.
  bool exhausted() const {
    return evaluations_ >= max_evaluations_ || (time_limit_ > 0 && elapsed() >= time_limit_);
  }
  /// Why the run must stop now, if it must: an interruption before an exhausted budget.
  std::optional<DesignStatus> stop_reason() const {
    if (interrupted()) return DesignStatus::interrupted;
    if (exhausted()) return DesignStatus::budget;
    return std::nullopt;
  }

 private:
  long max_evaluations_;
  double time_limit_;
  StopFlag stop_;
  Progress* progress_;
  std::chrono::steady_clock::time_point t0_;
  long evaluations_ = 0;
};

/// One run of a backend: its budget, its random start configurations (seeded from
/// options.seed and the backend's own salt, so that backends draw independent sequences), every
/// evaluation of the objective, counted, and the best design so far.
template <Task T, int N>
class RunContext {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  /// objective and options must outlive the run.
  RunContext(const SizeObjective<T, N>& objective, const DesignOptions& options, std::uint64_t salt)
      : objective_(&objective),
        budget_(options),
        rng_(Random::derive(options.seed, salt)),
        best_(objective, options) {}

  Budget& budget() { return budget_; }
  BestDesign<T, N>& best() { return best_; }

  /// Measures design p from q_start (see SizeObjective::evaluate); every call counts and is
  /// recorded in the history (BestDesign::record). A backend offers an evaluation to best()
  /// right after making it, before the next one, so that the history's best column is right.
  bool evaluate(const Eigen::VectorXd& p, const JointVector& q_start, Evaluation<N>& out) {
    budget_.count_evaluation();
    const bool ok = objective_->evaluate(p, q_start, out);
    best_.record(budget_.evaluations(), out);
    return ok;
  }

  JointVector random_start() { return objective_->random_start(rng_); }

  /// The start of a run: the baseline's design p (clamped) measured from the baseline's own
  /// configuration or, when that is hopeless (NaN, no singularity nearby), from up to
  /// kStartRetries random ones (none after a stop), and offered as the first best design. False
  /// when none could be measured; the run's result is then `failed`, with the baseline's table.
  bool start(const DhTable& baseline, const DesignSpace& space, Eigen::VectorXd& p,
             Evaluation<N>& cur) {
    p = space.to_vector(baseline);
    space.clamp(p);
    if (!evaluate(p, baseline.configuration(), cur)) {
      for (int k = 0; k < kStartRetries && !cur.ok && !budget_.interrupted(); ++k)
        evaluate(p, random_start(), cur);
    }
    if (!cur.ok) {
      best_.set_unmeasured(space.apply(baseline, p));
      return false;
    }
    best_.offer(cur);
    return true;
  }

  /// The run's result (see BestDesign::finish).
  DesignResult finish(DesignStatus status, int sweeps) {
    return best_.finish(status, budget_.evaluations(), sweeps, budget_.elapsed());
  }

  static constexpr int kStartRetries = 8;

 private:
  const SizeObjective<T, N>* objective_;
  Budget budget_;
  Random rng_;
  BestDesign<T, N> best_;
};

}  // namespace ftk::design
