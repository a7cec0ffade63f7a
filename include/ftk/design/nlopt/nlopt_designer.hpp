// The NLopt backend of the designer (docs/theory.md §3.7): NLopt's derivative-free
// methods maximize the same objective as the coordinate ascent -- the size of the manifolds at
// the singular configuration the arm is driven to, from where it stood after the previous
// evaluation -- over the free entries of p = [a; d; α] only, within the DesignSpace bounds.
//
// The optimizer works in scaled coordinates: a / max_length ∈ [0, 1], d / max_length ∈ [−1, 1],
// α / π ∈ [−1, 1]. A design that cannot be driven to a singularity scores kFailedSize (never
// NaN). Local methods that converge short of n·2π restart from the best design with a new
// random start configuration until the budget (or max_failed_sweeps restarts without gain).
//
// The only file of ftk that includes <nlopt.hpp>; link ftk::nlopt.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlopt.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "ftk/design/best_design.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/design/objective.hpp"
#include "ftk/design/run_budget.hpp"
#include "ftk/design/types.hpp"
#include "ftk/error.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/random.hpp"

namespace ftk::design {

enum class NloptAlgorithm { bobyqa, cobyla, neldermead, sbplx, direct, crs2 };

inline constexpr NloptAlgorithm kAllNloptAlgorithms[] = {
    NloptAlgorithm::bobyqa, NloptAlgorithm::cobyla, NloptAlgorithm::neldermead,
    NloptAlgorithm::sbplx,  NloptAlgorithm::direct, NloptAlgorithm::crs2};

/// Each method's name (as --backend nlopt:NAME spells it) and NLopt's algorithm.
struct NloptMethod {
  NloptAlgorithm algorithm;
  const char* name;
  nlopt::algorithm nlopt;
};
inline constexpr NloptMethod kNloptMethods[] = {
    {NloptAlgorithm::bobyqa, "bobyqa", nlopt::LN_BOBYQA},
    {NloptAlgorithm::cobyla, "cobyla", nlopt::LN_COBYLA},
    {NloptAlgorithm::neldermead, "neldermead", nlopt::LN_NELDERMEAD},
    {NloptAlgorithm::sbplx, "sbplx", nlopt::LN_SBPLX},
    {NloptAlgorithm::direct, "direct", nlopt::GN_DIRECT_L},
    {NloptAlgorithm::crs2, "crs2", nlopt::GN_CRS2_LM}};

inline const NloptMethod& nlopt_method(NloptAlgorithm a) {
  for (const NloptMethod& m : kNloptMethods)
    if (m.algorithm == a) return m;
  return kNloptMethods[0];
}

inline const char* to_string(NloptAlgorithm a) { return nlopt_method(a).name; }

/// Local methods (LN_*) restart when they converge short of the optimum; global ones do not.
inline bool is_local(NloptAlgorithm a) {
  return a != NloptAlgorithm::direct && a != NloptAlgorithm::crs2;
}

inline nlopt::algorithm to_nlopt(NloptAlgorithm a) { return nlopt_method(a).nlopt; }

/// A designer backend as named on the command line: "coordinate" (Algorithm 1, the default)
/// or "nlopt:NAME" with NAME one of bobyqa, cobyla, neldermead, sbplx, direct, crs2.
struct Backend {
  enum class Kind { coordinate, nlopt };
  Kind kind = Kind::coordinate;
  NloptAlgorithm algorithm = NloptAlgorithm::bobyqa;  ///< when kind is nlopt
  std::string name() const {
    return kind == Kind::coordinate ? "coordinate" : std::string("nlopt:") + to_string(algorithm);
  }
};

inline std::string backend_choices() {
  std::string s = "coordinate";
  for (NloptAlgorithm a : kAllNloptAlgorithms) s += std::string(", nlopt:") + to_string(a);
  return s;
}

/// Parses "coordinate" or "nlopt:NAME"; throws InvalidArgument naming the choices otherwise.
inline Backend parse_backend(std::string_view s) {
  Backend b;
  if (s == "coordinate") return b;
  constexpr std::string_view prefix = "nlopt:";
  if (s.substr(0, prefix.size()) == prefix) {
    const std::string_view name = s.substr(prefix.size());
    for (NloptAlgorithm a : kAllNloptAlgorithms)
      if (name == to_string(a)) {
        b.kind = Backend::Kind::nlopt;
        b.algorithm = a;
        return b;
      }
  }
  throw InvalidArgument("unknown design backend '" + std::string(s) +
                        "' (expected one of: " + backend_choices() + ")");
}

/// An NLopt algorithm by its bare name ("sbplx") or backend name ("nlopt:sbplx").
inline NloptAlgorithm parse_nlopt_algorithm(std::string_view s) {
  for (NloptAlgorithm a : kAllNloptAlgorithms)
    if (s == to_string(a)) return a;
  const Backend b = [&] {
    try {
      return parse_backend(s);
    } catch (const InvalidArgument&) {
      std::string names;
      for (NloptAlgorithm a : kAllNloptAlgorithms)
        names += std::string(names.empty() ? "" : ", ") + to_string(a);
      throw InvalidArgument("unknown NLopt algorithm '" + std::string(s) +
                            "' (expected one of: " + names + ")");
    }
  }();
  if (b.kind != Backend::Kind::nlopt)
    throw InvalidArgument("'" + std::string(s) + "' is not an NLopt algorithm");
  return b.algorithm;
}

/// What a design that cannot be driven to a singularity scores: below any measured size.
inline constexpr double kFailedSize = -1.0;

template <Task T, int N>
class NloptDesigner {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  NloptDesigner(DhTable baseline, DesignSpace space, DesignOptions options,
                NloptAlgorithm algorithm)
      : baseline_(std::move(baseline)),
        space_(std::move(space)),
        options_(options),
        algorithm_(algorithm),
        objective_(baseline_, space_, options_.measure, options_.singular, options_.stop,
                   options_.region, options_.two_failures) {}

  NloptDesigner(DhTable baseline, DesignSpace space, DesignOptions options,
                std::string_view algorithm)
      : NloptDesigner(std::move(baseline), std::move(space), options,
                      parse_nlopt_algorithm(algorithm)) {}

  NloptAlgorithm algorithm() const { return algorithm_; }

  DesignResult run() {
    RunContext<T, N> run(objective_, options_, kSalt);
    run_ = &run;
    interrupted_ = false;
    free_.clear();
    const DesignResult result = run_from_start(run);
    run_ = nullptr;
    return result;
  }

 private:
  using Current = Evaluation<N>;
  enum class Outcome { optimal, converged, budget, interrupted };
  static constexpr std::uint64_t kSalt = 0xB2;       ///< of the random start configurations
  static constexpr std::uint64_t kNloptSalt = 0xB3;  ///< of NLopt's own random numbers

  DesignResult run_from_start(RunContext<T, N>& run) {
    Eigen::VectorXd p;
    Current cur;
    if (!run.start(baseline_, space_, p, cur)) return run.finish(DesignStatus::failed, 0);
    q_ = cur.q;
    best_p_ = cur.p;

    for (int i = 0; i < space_.size(); ++i)
      if (space_.is_free(i)) free_.push_back(i);
    DesignStatus status = DesignStatus::budget;
    if (run.best().optimal()) status = DesignStatus::optimal;
    if (free_.empty() && status != DesignStatus::optimal) status = DesignStatus::no_improvement;

    // NLopt's own random numbers (CRS2's population, ...) are thread-local in NLopt 2.7: seed
    // them here so that a run depends on options.seed only.
    nlopt::srand(static_cast<unsigned long>(Random::derive(options_.seed, kNloptSalt)));

    int sweeps = 0;
    int failed = 0;
    while (status == DesignStatus::budget) {
      if (const auto reason = run.budget().stop_reason()) {
        status = *reason;
        break;
      }
      ++sweeps;
      const double before = run.best().objective();
      const Outcome outcome = optimize(run.budget().evaluations_left(), run.budget().time_left());
      status = after_optimize(outcome, before, failed);
    }
    return run.finish(status, sweeps);
  }

  /// The run's status after one NLopt run; `budget` goes on. A run that converged short of the
  /// optimum (or stopped at an objective value the locked-joint measure did not confirm) ends
  /// for a global method, which has nothing more to offer; a local one restarts from the best
  /// design with a new random start configuration, until max_failed_sweeps restarts in a row
  /// gain nothing.
  DesignStatus after_optimize(Outcome outcome, double before, int& failed) {
    BestDesign<T, N>& best = run_->best();
    if (best.optimal()) return DesignStatus::optimal;
    if (outcome == Outcome::interrupted) return DesignStatus::interrupted;
    if (outcome == Outcome::budget) return DesignStatus::budget;  // the run's checks end it
    if (!is_local(algorithm_)) return DesignStatus::no_improvement;
    failed = best.objective() > before + options_.min_gain ? 0 : failed + 1;
    if (failed >= options_.max_failed_sweeps) return DesignStatus::no_improvement;
    for (int k = 0; k < kRestartTries; ++k) {
      if (run_->budget().stop_reason()) break;
      Current fresh;
      if (run_->evaluate(best_p_, run_->random_start(), fresh)) {
        q_ = fresh.q;
        best.offer(fresh);
        break;
      }
    }
    return best.optimal() ? DesignStatus::optimal : DesignStatus::budget;
  }

  double scale(int index) const {
    return space_.kind(index) == Kind::alpha ? kPi : space_.max_length();
  }

  /// One NLopt run from the best design so far.
  Outcome optimize(long evals_left, double time_left) {
    std::vector<double> x;
    nlopt::opt opt = make_optimizer(evals_left, time_left, x);
    opt.set_max_objective(
        [](unsigned n, const double* xs, double* grad, void* self) -> double {
          (void)grad;  // derivative-free methods only
          return static_cast<NloptDesigner*>(self)->objective(n, xs);
        },
        this);

    double f = 0;
    nlopt::result r = nlopt::FAILURE;
    interrupted_ = false;
    try {
      r = opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      if (run_->best().optimal()) return Outcome::optimal;
      return Outcome::interrupted;
    } catch (const nlopt::roundoff_limited&) {
      if (interrupted_) return Outcome::interrupted;
      return Outcome::converged;  // no further progress possible from here
    }
    // Not every NLopt method reports a forced stop as such (CRS2 may take the value the C++
    // wrapper returns for a throwing objective as a new optimum and report convergence).
    if (interrupted_) return Outcome::interrupted;
    // Other nlopt failures (std::runtime_error, invalid_argument, bad_alloc) propagate: they
    // mean a programming error here, not an outcome of the design.
    switch (r) {
      case nlopt::STOPVAL_REACHED:
        return Outcome::optimal;
      case nlopt::MAXEVAL_REACHED:
      case nlopt::MAXTIME_REACHED:
        return Outcome::budget;
      default:
        return Outcome::converged;  // SUCCESS, FTOL_REACHED, XTOL_REACHED
    }
  }

  /// The optimizer over the free entries in scaled coordinates, within the bounds and the
  /// budget left, and its start x: the best design so far.
  nlopt::opt make_optimizer(long evals_left, double time_left, std::vector<double>& x) const {
    const int k = static_cast<int>(free_.size());
    nlopt::opt opt(to_nlopt(algorithm_), static_cast<unsigned>(k));
    std::vector<double> lower(k), upper(k), step(k);
    x.resize(k);
    for (int j = 0; j < k; ++j) {
      const int i = free_[j];
      lower[j] = space_.kind(i) == Kind::a ? 0.0 : -1.0;
      upper[j] = 1.0;
      x[j] = std::clamp(best_p_[i] / scale(i), lower[j], upper[j]);
      step[j] = kInitialStep;
    }
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_stopval(run_->best().goal());
    if (is_local(algorithm_)) {
      // Converged = no longer moving: then a restart (see after_optimize()).
      opt.set_initial_step(step);
      opt.set_xtol_abs(kXtol);
      opt.set_ftol_abs(options_.min_gain);
    }
    // The global methods run to the budget: CRS2 would take any new best point that gains
    // less than ftol for convergence, which the noise of the objective (each evaluation drives
    // from where the previous one left the arm) makes happen early.
    opt.set_maxeval(static_cast<int>(std::min<long>(evals_left, std::numeric_limits<int>::max())));
    if (std::isfinite(time_left)) opt.set_maxtime(time_left);
    return opt;
  }

  double objective(unsigned n, const double* xs) {
    BestDesign<T, N>& best = run_->best();
    if (best.optimal()) throw nlopt::forced_stop();  // e.g. confirmed by the locked measure
    if (interrupted_ || run_->budget().interrupted()) {
      interrupted_ = true;
      throw nlopt::forced_stop();
    }
    Eigen::VectorXd p = best_p_;
    for (unsigned j = 0; j < n; ++j) p[free_[j]] = xs[j] * scale(free_[j]);
    Current e;
    if (!run_->evaluate(p, q_, e)) return kFailedSize;
    q_ = e.q;  // the next evaluation drives from where the arm stood
    if (best.offer(e)) best_p_ = e.p;
    return e.score;
  }

  static constexpr double kInitialStep = 0.1;  ///< scaled units: 0.1·max_length, 18°
  static constexpr double kXtol = 1e-5;        ///< scaled units
  static constexpr int kRestartTries = 8;      ///< random start configurations per restart

  DhTable baseline_;
  DesignSpace space_;
  DesignOptions options_;
  NloptAlgorithm algorithm_;
  SizeObjective<T, N> objective_;
  std::vector<int> free_;
  Eigen::VectorXd best_p_;
  JointVector q_;                    ///< where the arm stood after the last evaluation
  RunContext<T, N>* run_ = nullptr;  ///< the run under way
  bool interrupted_ = false;         ///< the objective saw options.stop raised
};

}  // namespace ftk::design
