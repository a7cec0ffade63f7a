// The objective every design backend maximizes (DESIGN.md §3): drive the arm with design p to
// a singular configuration from a given start, then measure the size of the manifolds of
// the location it reached.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "ftk/angle_set.hpp"
#include "ftk/design/design_space.hpp"
#include "ftk/dh_table.hpp"
#include "ftk/model.hpp"
#include "ftk/singularity.hpp"
#include "ftk/size_measure.hpp"
#include "ftk/task.hpp"

namespace ftk::design {

template <int N>
struct Evaluation {
  bool ok = false;   ///< a singularity was reached and measured
  double size = 0;   ///< [rad]
  Eigen::Matrix<double, N, 1> q;  ///< the singular configuration (joints wrapped to [-π, π))
  Eigen::VectorXd p;              ///< the design measured (clamped)
  SizeReport report;
};

template <Task T, int N>
class SizeObjective {
 public:
  using JointVector = Eigen::Matrix<double, N, 1>;

  SizeObjective(const DhTable& baseline, const DesignSpace& space, const SizeOptions& measure,
                const SingularityOptions& singular)
      : baseline_(&baseline), space_(&space), measure_(measure), singular_(singular) {}

  /// Measures design p from start configuration q_start; false if no singularity was reached.
  bool evaluate(Eigen::VectorXd p, const JointVector& q_start, Evaluation<N>& out) const {
    out.ok = false;
    space_->clamp(p);
    const DhTable table = space_->apply(*baseline_, p);
    const Model<N> model(table);
    SingularityFinder<T, N> finder(model, singular_);
    JointVector q = q_start;
    if (!q.allFinite() || !finder.drive(q).converged()) return false;
    for (int i = 0; i < q.size(); ++i) q[i] = wrap_angle(q[i]);
    out.report = measure_size<T, N>(model, q, measure_);
    out.size = out.report.size;
    out.q = q;
    out.p = p;
    out.ok = std::isfinite(out.size);
    return out.ok;
  }

  const DesignSpace& space() const { return *space_; }
  const DhTable& baseline() const { return *baseline_; }

 private:
  const DhTable* baseline_;
  const DesignSpace* space_;
  SizeOptions measure_;
  SingularityOptions singular_;
};

}  // namespace ftk::design
