// Self-motion circles that follow from the geometry of the axes alone (docs/theory.md §3.2
// "Trace the manifold"), exact for every angle t:
//   - a coaxial pair i < j: turning joint i by t and joint j by −t rotates the links between
//     them about the common line and leaves every frame from j on in place, so the circle
//     q + t(e_i − e_j) reaches x_d (q + t(e_i + e_j) when the axes point opposite ways); for the
//     orientation task parallel axes suffice; three or more joints on one line turn together
//     (add_exact_sets), which reaches further within joint limits than any pair;
//   - position tasks (position, planar): a joint whose axis passes through the tool point turns
//     everything after it about a line through that point, which stays put: q + t·e_i.
// Both are whole circles of the manifold through q. When they consist of singular points (the
// arm minus one of the pair is singular there, as happens at an exactly singular table
// configuration) Newton cannot follow them, because a correction at a fold converges only
// linearly; the tracer adds them where it meets them instead, at its starts and at every
// singular point, where such circles branch off a traced curve: where axes i and j become
// coaxial, e_i − e_j joins the curve's tangent in the null space of J.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/arc_set.hpp"
#include "ftk/measure/joint_limits.hpp"

namespace ftk::tracer {

/// One exact circle q + t·(e_i + sign·e_j) (j = −1: q + t·e_i).
struct ExactCircle {
  int i = 0;
  int j = -1;
  int sign = -1;  ///< −1: the axes point the same way, +1: opposite ways
};

/// The arm's size, the scale of the coaxiality tests: the sum of its lengths and offsets and of
/// the base and tool offsets (at least 1).
template <int N>
double arm_scale(const Model<N>& model) {
  double s = model.base().translation().norm() + model.tool().translation().norm();
  for (int i = 0; i < model.dof(); ++i) s += std::abs(model.a()[i]) + std::abs(model.d()[i]);
  return std::max(s, 1.0);
}

/// The exact circles through the configuration the kinematics in `data` were computed at.
/// Axes count as coaxial (or parallel, or through the point) to `tolerance` in direction and
/// distance, relative to the arm's size `scale`.
template <Task T, int N>
std::vector<ExactCircle> exact_circles(const Model<N>& model, const Data<N>& data, double scale,
                                       double tolerance = 1e-9) {
  std::vector<ExactCircle> circles;
  const int n = model.dof();
  const double far = tolerance * std::max(scale, 1e-300);
  const auto revolute = [&](int i) { return model.type(i) == JointType::revolute; };
  const auto off_line = [&](int i, const Eigen::Vector3d& p) {
    const Eigen::Vector3d r = p - data.origins.col(i);
    return (r - r.dot(data.axes.col(i)) * data.axes.col(i)).norm();
  };
  if constexpr (T == Task::position || T == Task::planar) {
    const Eigen::Vector3d p = data.tool.translation();
    for (int i = 0; i < n; ++i)
      if (revolute(i) && off_line(i, p) <= far) circles.push_back({i, -1});
  }
  for (int i = 0; i < n; ++i) {
    if (!revolute(i)) continue;
    for (int j = i + 1; j < n; ++j) {
      if (!revolute(j)) continue;
      const double same = (data.axes.col(i) - data.axes.col(j)).norm();
      const double opposite = (data.axes.col(i) + data.axes.col(j)).norm();
      if (std::min(same, opposite) > tolerance) continue;
      if (T != Task::orientation && off_line(i, data.origins.col(j)) > far) continue;
      circles.push_back({i, j, same <= tolerance ? -1 : 1});
    }
  }
  return circles;
}

/// Adds what the exact circles through q cover to the angle sets, within the joint limits and
/// reachable from q without leaving them. An axis through the tool point: its joint's arc. The
/// coaxial pairs that share joint k are a group on one line (parallel axes for the orientation
/// task): turning each member j by t_j with Σ ±t_j = 0 (+ where an axis points k's way) moves
/// the links between members about that line and leaves every frame after the last in place,
/// so joint k takes every t_k that its partners can balance — t_k within its own limits and
/// within −Σ ±[the partners' spans]. For a pair that is the circle's arc; three or more
/// coaxial joints (the iiwa stretched out: 1, 3, 5 and 7) reach further than any pair.
template <int N>
void add_exact_sets(const std::vector<ExactCircle>& circles, const Eigen::Matrix<double, N, 1>& q,
                    const JointLimits& limits, std::vector<ArcSet>& sets) {
  const auto span = [&](int i) -> std::pair<double, double> {  // of t_i
    if (!limits.limited(i)) return {-kPi, kPi};
    const double u = limits.unwrap(i, q[i]);
    return {limits.lower(i) - u, limits.upper(i) - u};
  };
  for (int k = 0; k < static_cast<int>(q.size()); ++k) {
    bool through_point = false, coaxial = false;
    double lo = 0, hi = 0;  // of t_k = −Σ ±t_j over the partners j
    for (const ExactCircle& c : circles) {
      if (c.j < 0) {
        through_point = through_point || c.i == k;
        continue;
      }
      if (c.i != k && c.j != k) continue;
      const auto [a, b] = span(c.i == k ? c.j : c.i);
      if (c.sign < 0) {  // the same direction: t_k = −t_j
        lo -= b;
        hi -= a;
      } else {  // opposite directions: t_k = t_j
        lo += a;
        hi += b;
      }
      coaxial = true;
    }
    if (!through_point && !coaxial) continue;
    const auto [a, b] = span(k);
    if (through_point) {
      lo = a;
      hi = b;
    } else {
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    if (hi >= lo) sets[k].add_interval(q[k] + lo, q[k] + hi);
  }
}

/// 65 points of circle c through q, evenly spaced, those inside the limits: the polyline the
/// tracer keeps, so that a later start on the circle is known as traced.
template <int N>
std::vector<Eigen::Matrix<double, N, 1>> exact_circle_points(const ExactCircle& c,
                                                             const Eigen::Matrix<double, N, 1>& q,
                                                             const JointLimits& limits) {
  std::vector<Eigen::Matrix<double, N, 1>> points;
  for (int k = 0; k <= 64; ++k) {
    Eigen::Matrix<double, N, 1> p = q;
    const double t = -kPi + kTwoPi * k / 64;
    p[c.i] += t;
    if (c.j >= 0) p[c.j] += c.sign * t;
    if (limits.inside(p)) points.push_back(p);
  }
  return points;
}

}  // namespace ftk::tracer
