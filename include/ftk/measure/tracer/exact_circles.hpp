// Self-motion circles that follow from the geometry of the axes alone (docs/theory.md §3.2
// "Trace the manifold"), exact for every angle t:
//   - a coaxial pair i < j: turning joint i by t and joint j by −t rotates the links between
//     them about the common line and leaves every frame from j on in place, so the circle
//     q + t(e_i − e_j) reaches x_d (q + t(e_i + e_j) when the axes point opposite ways); for the
//     orientation task parallel axes suffice;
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

/// Adds the arc of circle c through q to the angle sets: the whole circle, or within the joint
/// limits the part that is reachable from q without leaving them.
template <int N>
void add_exact_circle(const ExactCircle& c, const Eigen::Matrix<double, N, 1>& q,
                      const JointLimits& limits, std::vector<ArcSet>& sets) {
  double lo = -kPi, hi = kPi;  // of t
  if (limits.limited(c.i)) {
    const double u = limits.unwrap(c.i, q[c.i]);
    lo = std::max(lo, limits.lower(c.i) - u);
    hi = std::min(hi, limits.upper(c.i) - u);
  }
  if (c.j >= 0 && limits.limited(c.j)) {  // q_j + sign·t within [lower, upper]
    const double u = limits.unwrap(c.j, q[c.j]);
    const double a = (limits.lower(c.j) - u) * c.sign, b = (limits.upper(c.j) - u) * c.sign;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  if (!(hi >= lo)) return;
  sets[c.i].add_interval(q[c.i] + lo, q[c.i] + hi);
  if (c.j >= 0) sets[c.j].add_interval(q[c.j] + c.sign * lo, q[c.j] + c.sign * hi);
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
