// Singular points on a traced manifold (docs/theory.md §3 "Trace the manifold"): finding one
// ahead of the tracer, and finding the branches that leave it.
//
// At a singular point the null space of J grows to k ≥ 2 dimensions. The branches leaving it
// are found by probing the unit sphere of that null space at a small radius ρ, projecting every
// probe back onto f(θ) = x_d and clustering the directions from the point to the projections
// (a rank-1 crossing of two curves gives 4 branches). Probes whose projections are singular
// too lie in a positive-dimensional singular set (the PA-10's torus); they form clusters of
// their own, which the tracer walks last.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ftk/math.hpp"
#include "ftk/measure/tracer/corrector.hpp"
#include "ftk/measure/tracer/torus.hpp"
#include "ftk/random.hpp"

namespace ftk::tracer {

/// Finds the singular point ahead of q along the unit tangent t by Newton on σ_m along the
/// curve, never further than 2·reach from q. σ_m vanishes linearly at a rank-1 point but
/// quadratically at a rank-2 one, where Newton only halves the distance per step: iterate until
/// the steps, not just σ, are negligible. The corrector's SVD must be at q on entry; on success
/// q is the singular point (σ_m/σ_1 ≤ singular_tolerance).
template <Task T, int N>
bool locate_singular(Corrector<T, N>& corrector, Eigen::Matrix<double, N, 1>& q,
                     Eigen::Matrix<double, N, 1> t, double reach, double singular_tolerance) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  const JointVector q0 = q;
  for (int it = 0; it < 80; ++it) {
    const double slope = corrector.sigma_slope(t);
    if (!(slope < 0)) return corrector.sigma_ratio() <= singular_tolerance;
    const double ds = std::min(-corrector.sigma_min() / slope, reach);
    if (ds < 1e-10 && corrector.sigma_ratio() <= singular_tolerance) return true;
    JointVector trial = q + ds * t;
    if (!corrector.correct(trial, 2 * reach)) return false;
    if (wrapped<N>(trial - q0).norm() > 2 * reach) return false;
    const JointVector d = trial - q;
    if (d.norm() > 0) t = d.normalized();
    q = trial;
  }
  return corrector.sigma_ratio() <= singular_tolerance;
}

/// The branches leaving a singular point, one per cluster of probe directions.
template <int N>
struct BranchProbe {
  using JointVector = Eigen::Matrix<double, N, 1>;
  int rank_deficiency = 1;
  std::vector<JointVector> dirs;    ///< unit direction from the point to the branch
  std::vector<JointVector> starts;  ///< the first probe of the cluster, on f(θ) = x_d
  std::vector<bool> singular_set;   ///< the cluster's probes are singular too
};

/// The unit vectors the probes start along, in coordinates of a k-dimensional null space: 72
/// evenly spaced on the circle for k = 2, seeded random ones on the sphere for k ≥ 3.
inline std::vector<Eigen::VectorXd> probe_directions(int k, std::uint64_t seed) {
  std::vector<Eigen::VectorXd> probes;
  if (k == 2) {
    for (int j = 0; j < 72; ++j) {
      Eigen::VectorXd d(2);
      d << std::cos(kTwoPi * j / 72), std::sin(kTwoPi * j / 72);
      probes.push_back(d);
    }
  } else {
    Random rng(seed);
    const int count = k == 3 ? 400 : 150 * k;
    for (int j = 0; j < count; ++j) {
      Eigen::VectorXd d(k);
      for (int i = 0; i < k; ++i) d[i] = rng.normal();
      probes.push_back(d.normalized());
    }
  }
  return probes;
}

/// Probes the branches of the singular point s_point at radius rho (`seed` fixes the random
/// probes of a null space of dimension ≥ 3). Directions within 15° of each other, both regular
/// or both in a singular set, form one cluster; a probe that collapses onto the point is
/// dropped. The rank deficiency counts the singular values ≤ 1e-6·σ_1 (at least 1).
template <Task T, int N>
BranchProbe<N> probe_branches(Corrector<T, N>& corrector,
                              const Eigen::Matrix<double, N, 1>& s_point, double rho,
                              std::uint64_t seed) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  constexpr int m = TaskTraits<T>::m;
  BranchProbe<N> probe;
  corrector.evaluate(s_point);
  const auto& sigma = corrector.svd().sigma();
  int deficiency = 0;
  for (int j = 0; j < m; ++j)
    if (sigma[j] <= 1e-6 * sigma[0]) ++deficiency;
  probe.rank_deficiency = std::max(deficiency, 1);
  const int k = std::min(static_cast<int>(s_point.size()), 1 + probe.rank_deficiency);
  const Eigen::MatrixXd W = corrector.svd().V().rightCols(k);  // null-space basis
  const double cos_merge = std::cos(deg_to_rad(15));
  for (const Eigen::VectorXd& d : probe_directions(k, seed)) {
    JointVector q = s_point + rho * (W * d);
    if (!corrector.correct(q, rho, false)) continue;
    const JointVector off = q - s_point;
    const double dist = off.norm();
    if (dist < 0.3 * rho) continue;  // collapsed onto the point itself
    const JointVector dir = off / dist;
    const bool singular = corrector.in_singular_set();
    bool known = false;
    for (std::size_t c = 0; c < probe.dirs.size() && !known; ++c)
      known = probe.dirs[c].dot(dir) > cos_merge && probe.singular_set[c] == singular;
    if (known) continue;
    probe.dirs.push_back(dir);
    probe.starts.push_back(q);
    probe.singular_set.push_back(singular);
  }
  return probe;
}

/// Whether no step of eq. 6 leaves a nearly singular start q either way. IK converges to a
/// degenerate singular solution (one where the task error grows with the third or higher power
/// of the distance) only to a few 1e-7 of σ_m/σ_1, above the singular tolerance, and there the
/// null vector is no tangent: such a start is a singular point, whose probes find the
/// branches, or none when the manifold is that one point. The corrector's SVD must be at q on
/// entry and is left there.
template <Task T, int N>
bool cannot_step(Corrector<T, N>& corrector, const Eigen::Matrix<double, N, 1>& q,
                 const TraceOptions& options) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  if (!(corrector.sigma_ratio() < options.watch_ratio)) return false;
  const JointVector v = corrector.svd().null_vector(0);
  const double cos_turn = std::cos(deg_to_rad(options.max_turn_deg));
  bool stepped = false;
  for (const double sign : {1.0, -1.0}) {
    double gamma = options.step_initial;
    JointVector next, tangent;
    stepped = corrector.predict_correct(q, JointVector(sign * v), gamma, options.step_min, cos_turn,
                                        next, tangent);
    corrector.evaluate(q);
    if (stepped) break;
  }
  return !stepped;
}

/// Whether q0 is joined to `target` inside a singular set: walking straight towards it in
/// steps of at most step_max, each corrected onto f(θ) = x_d, stays singular and keeps closing
/// in until within 1e-4.
template <Task T, int N>
bool joined_in_singular_set(Corrector<T, N>& corrector, const Eigen::Matrix<double, N, 1>& q0,
                            const Eigen::Matrix<double, N, 1>& target, double step_max) {
  using JointVector = Eigen::Matrix<double, N, 1>;
  JointVector q = q0;
  for (int it = 0; it < 400; ++it) {
    const JointVector d = wrapped<N>(target - q);
    const double dist = d.norm();
    if (dist < 1e-4) return true;
    JointVector next = q + std::min(dist, step_max) / dist * d;
    if (!corrector.correct(next, step_max, false) || !corrector.in_singular_set()) return false;
    if (wrapped<N>(target - next).norm() > dist - 0.25 * std::min(dist, step_max))
      return false;  // no progress
    q = next;
  }
  return false;
}

}  // namespace ftk::tracer
