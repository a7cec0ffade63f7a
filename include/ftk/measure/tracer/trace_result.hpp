// What the redundancy-1 tracer (ftk/measure/manifold_tracer.hpp) takes and gives back:
// TraceOptions -> ManifoldTracer::trace_manifold(...) -> TraceResult.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/local.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct TraceOptions {
  double step_initial = 0.02;  ///< γ at the start of a branch [rad]
  double step_min = 1e-6;
  double step_max = 0.06;
  double corrector_tolerance = 1e-11;  ///< on task_distance
  int corrector_iterations = 12;
  double max_turn_deg = 20;          ///< largest accepted turn of the tangent per step
  double singular_tolerance = 1e-9;  ///< σ_m/σ_1 at which a point counts as singular
  double fold_tolerance = 1e-9;      ///< task_distance accepted inside a singular set, where
                                     ///< Newton converges only linearly (a fold)
  double watch_ratio = 0.08;         ///< σ_m/σ_1 below which the tracer looks for a zero
  double probe_radius = 0.01;        ///< radius of the branch probes around a singular point
  double max_branch_length = 60;     ///< [rad]; a longer branch is cut (incomplete)
  double singular_set_length = 20;   ///< walked per direction inside a singular set [rad]
  int max_singular_set_walks = 8;
  long max_steps = 400000;  ///< over all branches of a location
  int max_branches = 400;
  int max_singular_points = 200;
  double cond_threshold = 10;   ///< for the fraction of arc length below it
  bool record_samples = false;  ///< keep every sample (for --trace)
  bool limits = false;          ///< cut the manifolds where a joint reaches the model's limits
  StopFlag stop = nullptr;      ///< set to end the trace at the next step (incomplete)
};

/// One sample of a traced manifold (kept when TraceOptions::record_samples is set).
struct TraceSample {
  int manifold = 0;
  int branch = 0;
  double s = 0;  ///< arc length along the branch [rad]
  Eigen::VectorXd theta;
  double cond = kInf;
  /// min_i ρ_i there (ftk/measure/local.hpp); empty where J is singular, at the singular
  /// points and along the walks through singular sets.
  std::optional<double> rel_manipulability;
};

struct SingularPoint {
  Eigen::VectorXd theta;
  int rank_deficiency = 1;
  int branches = 0;              ///< branch directions found leaving it
  bool in_singular_set = false;  ///< some of its directions stay singular
  int manifold = 0;
};

/// Everything measured on the manifolds of one location.
struct TraceResult {
  std::vector<ArcSet> sets;  ///< A_i per joint
  int manifolds = 0;
  int branches = 0;
  std::vector<SingularPoint> singular_points;
  double arc_length = 0;
  double arc_below_threshold = 0;  ///< arc length where cond < threshold
  double min_cond = kInf;
  Eigen::VectorXd min_cond_theta;
  /// The largest min_i ρ_i over the samples (ftk/measure/local.hpp), and where.
  LocalBest local;
  long steps = 0;
  bool complete = true;      ///< false when a budget or a stop cut a branch
  bool interrupted = false;  ///< TraceOptions::stop ended the trace early
  std::vector<TraceSample> samples;
  /// One solution on each manifold traced: where its trace began. A nearby location's measure
  /// can start from them (ManifoldsOptions::starts; ftk/region/map.hpp).
  std::vector<Eigen::VectorXd> starts;

  double range(int i) const { return sets[i].measure(); }
  double size() const {
    double s = 0;
    for (const ArcSet& a : sets) s += a.measure();
    return s;
  }
  double frac_cond_below() const {
    return arc_length > 0 ? arc_below_threshold / arc_length : (min_cond < kInf ? 1.0 : 0.0);
  }
};

}  // namespace ftk
