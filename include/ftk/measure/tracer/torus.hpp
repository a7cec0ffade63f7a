// Differences of joint vectors on the torus (every joint angle mod 2π) and the point–segment
// distance the tracer's on-traced and closing tests share.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "ftk/math.hpp"

namespace ftk::tracer {

/// d with every component wrapped to [-π, π): the shortest difference on the torus when d is a
/// difference of two configurations.
template <int N>
Eigen::Matrix<double, N, 1> wrapped(Eigen::Matrix<double, N, 1> d) {
  for (int i = 0; i < d.size(); ++i) d[i] = wrap_angle(d[i]);
  return d;
}

/// Distance from p to the segment [a, b], given pa = p − a and ab = b − a.
template <int N>
double distance_to_segment(const Eigen::Matrix<double, N, 1>& pa,
                           const Eigen::Matrix<double, N, 1>& ab) {
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp(pa.dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (pa - t * ab).norm();
}

/// Whether the step q → next passes `start`, once the path has been further than `away` from it
/// (far: that distance so far, updated): a branch from a regular start closes on it.
template <int N>
bool closes_on(const Eigen::Matrix<double, N, 1>& start, const Eigen::Matrix<double, N, 1>& q,
               const Eigen::Matrix<double, N, 1>& next, double ds, double away, double& far) {
  far = std::max(far, wrapped<N>(next - start).norm());
  return far > away &&
         distance_to_segment<N>(wrapped<N>(start - q), Eigen::Matrix<double, N, 1>(next - q)) <
             std::max(1e-5, 0.3 * ds);
}

}  // namespace ftk::tracer
