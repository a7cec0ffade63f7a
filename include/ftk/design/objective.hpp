// The objective every design backend maximizes (docs/theory.md §3, §6.3): drive the arm with
// design p to a singular configuration from a given start, then measure the size of the
// manifolds of the location it reached — and, for a region objective, the region's figures
// there (DesignOptions::region): the locations around that singular location, or a fixed region;
// for the two-failure objective (DesignOptions::two_failures), the two-failure size there.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <utility>

#include "ftk/design/design_space.hpp"
#include "ftk/design/types.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/singularity.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/measure/two_failures.hpp"
#include "ftk/random.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"

namespace ftk::design {

template <int N>
struct Evaluation {
  bool ok = false;          ///< a singularity was reached and measured
  bool degenerate = false;  ///< rejected: the task Jacobian is rank-deficient everywhere
  double size = 0;          ///< [rad]
  double score = 0;  ///< what the backends maximize: `size`, the region's figure (score_of) or
                     ///< the two-failure size
  Eigen::Matrix<double, N, 1> q;  ///< the singular configuration (joints wrapped to [-π, π))
  Eigen::VectorXd p;              ///< the design measured (clamped)
  SizeResult report;
  std::optional<RegionSummary> region;  ///< a region objective's figures
};

template <Task T, int N>
class SizeObjective {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  /// `stop` ends a measure early (SizeOptions::stop); a measure it cut short is not an
  /// evaluation.
  /// A region or two-failure objective measures the point as ftk_analyze reports it
  /// (SizeMethod::standard), whatever `measure.method`: the point's size is then a figure of the
  /// result, not a search objective.
  SizeObjective(const DhTable& baseline, const DesignSpace& space, const SizeOptions& measure,
                const SingularityOptions& singular, StopFlag stop = nullptr,
                RegionObjective region = {}, TwoFailureObjective pairs = {})
      : baseline_(&baseline),
        space_(&space),
        measure_(with_stop(measure, stop, region.kind != Objective::point || pairs.on, pairs.on)),
        singular_(singular),
        limits_(Model<N>(baseline), measure.limits),
        region_(std::move(region)),
        pairs_(std::move(pairs)) {
    pairs_.search.stop = stop;
    pairs_.search.limits = measure.limits;
    pairs_.search.threads = 1;  // the restarts run in parallel
    region_.map.task = T;
    region_.map.threads = 1;
    region_.map.stop = stop;
    region_.map.progress = nullptr;
  }

  /// The size of an optimal design: n·2π, or the sum of the joints' limit widths when the
  /// measure applies the limits (the design parameters a, d, α never change the limits).
  double optimal_size() const { return limits_.optimum(baseline_->dof()); }

  /// A random start configuration, inside the joint limits when the measure applies them.
  JointVector random_start(Random& rng) const {
    return limits_.template random_configuration<N>(rng, baseline_->dof());
  }

  /// Measures design p from start configuration q_start; false if no singularity was reached
  /// (inside the joint limits, when the measure applies them). `exact_angles`: the singular
  /// configuration is first moved (by a rounding error) to angles a DH CSV holds exactly
  /// (io::snap_angle), for a design that is written with it.
  bool evaluate(Eigen::VectorXd p, const JointVector& q_start, Evaluation<N>& out,
                bool exact_angles = false) const {
    out.ok = false;
    space_->clamp(p);
    const DhTable table = space_->apply(*baseline_, p);
    const Model<N> model(table);
    out.degenerate = !full_generic_rank(model);
    if (out.degenerate) return false;
    JointVector q = q_start;
    if (!q.allFinite() || !drive_to_singularity<T, N>(model, q, singular_).converged())
      return false;
    for (int i = 0; i < q.size(); ++i) q[i] = wrap_angle(q[i]);
    if (exact_angles)
      for (int i = 0; i < q.size(); ++i) q[i] = io::snap_angle(q[i]);
    // With the limits applied, a singularity the arm cannot reach inside them is no design
    // location: its manifolds would be scored from outside the workspace the joints allow.
    if (!limits_.inside(q)) return false;
    out.report = measure_size<T, N>(model, q, measure_);
    out.size = out.score = out.report.size;
    out.q = q;
    out.p = p;
    out.ok = std::isfinite(out.size) && !out.report.interrupted;
    if (out.ok && pairs_.on) {
      const std::optional<TwoFailureResult> pairs =
          pair_figures(model, q, out.report, pairs_.search.step);
      out.ok = pairs.has_value();  // a stop cut the measure short: no evaluation
      if (out.ok) out.score = pairs->mean;
      out.report.traced.samples.clear();  // the seeds: not kept with the design
      out.report.visited_locked.samples.clear();
      out.report.visited_eq7.samples.clear();
    }
    if (out.ok && region_.kind != Objective::point) {
      DhTable at = table;
      for (int i = 0; i < q.size(); ++i) at.rows[i].theta = q[i];
      out.region = region_figures(at);
      out.ok = out.region.has_value();  // a stop cut the map short: no evaluation
      if (out.ok) out.score = score_of(*out.region);
    }
    return out.ok;
  }

  /// The region's figures of `design` at its theta column (its singular configuration), mapped
  /// as ftk_map maps that table: the `around` locations about its tool location there, or the
  /// fixed region. Empty when a stop cut the map short.
  std::optional<RegionSummary> region_figures(const DhTable& design) const {
    const Eigen::VectorXd q = design.configuration();
    Region around;
    if (!region_.fixed)
      around = around_locations(tool_location(design, q), T, region_.around, region_.radius,
                                region_.angle, region_.map.seed);
    const Region& region = region_.fixed ? *region_.fixed : around;
    MapOptions o = region_.map;
    o.reference = q;
    const MapResult map = map_locations<T, N>(Model<N>(design), q, region, o);
    if (map.interrupted) return std::nullopt;
    return map.summary;
  }

  /// The region objective's figure of a summary. Unreachable locations count as 0, so that a
  /// design cannot raise it by losing reach: with every location reachable it is the mean
  /// fraction (Objective::region) or the fault-tolerant fraction (region_ft).
  double score_of(const RegionSummary& s) const {
    if (s.measured == 0) return 0;
    if (region_.kind == Objective::region_ft)
      return static_cast<double>(s.fault_tolerant) / s.measured;
    return s.mean_fraction.value_or(0) * s.reachable / s.measured;
  }

  /// The two-failure measure at q of `model`, seeded by the configurations the size measure
  /// `size` visited (recorded: the two-failure objective records them), on a grid of `step`
  /// [rad]. Empty when a stop cut it short.
  std::optional<TwoFailureResult> pair_figures(const Model<N>& model, const JointVector& q,
                                               const SizeResult& size, double step) const {
    TwoFailureOptions o = pairs_.search;
    o.step = step;
    Data<N> data(model);
    forward_kinematics(model, data, q);
    TwoFailureResult r =
        two_failure_measure<T, N>(model, data.tool, visited_configurations<N>(q, size), o);
    if (r.status == TwoFailureStatus::interrupted) return std::nullopt;
    return r;
  }

  /// The two-failure figures of `design` at its theta column on the final grid
  /// (TwoFailureObjective::final_step), measured as ftk_analyze --failures 2 measures that
  /// table: the size as reported, then the pairs seeded by its configurations. Empty when a stop
  /// cut either short.
  std::optional<TwoFailureResult> pair_figures(const DhTable& design) const {
    const JointVector q = design.configuration();
    const Model<N> model(design);
    const SizeResult size = measure_size<T, N>(model, q, measure_);
    if (size.interrupted) return std::nullopt;
    return pair_figures(model, q, size, pairs_.final_step);
  }

  /// What the design maximizes.
  Objective kind() const { return pairs_.on ? Objective::two_failures : region_.kind; }

  /// The best figure an objective can have: the optimal size, or 1 for a region or two-failure
  /// objective.
  double best_score() const { return kind() == Objective::point ? optimal_size() : 1.0; }

  const RegionObjective& region() const { return region_; }
  const TwoFailureObjective& two_failures() const { return pairs_; }

  /// Whether the arm's task Jacobian reaches rank m anywhere. A design that loses rank
  /// everywhere (all joint axes parallel, say: a planar arm asked for a spatial task) has
  /// singular configurations only, and the size measure of such a "singularity" is meaningless:
  /// its manifolds can cover every joint's circle without the arm being fault tolerant at all.
  /// The generic rank is the rank at a random configuration (with probability 1); three fixed
  /// pseudo-random configurations make a wrong answer practically impossible.
  static bool full_generic_rank(const Model<N>& model, double relative_tol = 1e-8) {
    Data<N> data(model);
    JacobianSvd<T, N> svd(model.dof());
    Random rng(0x5EED);
    for (int k = 0; k < 3; ++k) {
      compute_kinematics(model, data, rng.configuration<N>(model.dof()));
      svd.compute(data);
      if (svd.rank_deficiency(relative_tol) == 0) return true;
    }
    return false;
  }

  /// Whether the objective is a lower bound on the design's size rather than the size itself:
  /// the eq. 7 estimate, the default for redundancy ≥ 2 (see best_design.hpp). A region
  /// objective is its own figure.
  bool objective_is_bound() const {
    return kind() == Objective::point && baseline_->dof() - TaskTraits<T>::m >= 2 &&
           measure_.method == SizeMethod::eq7;
  }

  /// The size of a design at its singular configuration (its θ column) as ftk_analyze reports
  /// it (SizeMethod::standard): for redundancy ≥ 2 the union of the locked-joint measure and
  /// eq. 7, each figure also on its own.
  SizeResult reported(const DhTable& design) const {
    SizeOptions o = measure_;
    o.method = SizeMethod::standard;
    const JointVector q = design.configuration();
    return measure_size<T, N>(Model<N>(design), q, o);
  }

  const SizeOptions& measure() const { return measure_; }
  const DesignSpace& space() const { return *space_; }
  const DhTable& baseline() const { return *baseline_; }

 private:
  static SizeOptions with_stop(SizeOptions o, StopFlag stop, bool standard, bool record) {
    o.stop = stop;
    if (standard) o.method = SizeMethod::standard;
    if (record) o.manifolds.trace.record_samples = true;  // the two-failure measure's seeds
    return o;
  }

  const DhTable* baseline_;
  const DesignSpace* space_;
  SizeOptions measure_;
  SingularityOptions singular_;
  JointLimits limits_;
  RegionObjective region_;
  TwoFailureObjective pairs_;
};

}  // namespace ftk::design
