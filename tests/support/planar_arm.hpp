// A planar arm of revolute joints in closed form, composed here with no ftk code, and the
// reachability of a target with two of its joints locked (docs/theory.md §6.3): the tests of the
// two-failure measure and of two-failure designs compare against it.
//
// Standard DH with every α = 0 and d = 0: frame k is reached by the planar transforms
// Rot(θ_k + offset_k)·Trans(a_k, 0), and joint k turns about the point O_k (O_0 the base, O_n
// the tool point). With joints i and j of a 4-joint arm locked, the free joints p < q turn about
// O_p and O_q; everything before p is locked, so O_p is fixed, and the locked joints between p
// and q and after q make the links O_p→O_q and O_q→O_n rigid, of lengths l1 = |O_q − O_p| and
// l2 = |O_n − O_q| (independent of the free angles). The target x is reachable iff
// |l1 − l2| ≤ |x − O_p| ≤ l1 + l2.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

#include "ftk/kinematics/dh_table.hpp"
#include "ftk/math.hpp"

namespace ftk_test {

using Point = std::complex<double>;

/// A planar 4-joint arm: link lengths a_k and joint offsets.
struct PlanarArm {
  std::vector<double> a, offset;

  ftk::DhTable table() const {
    ftk::DhTable t;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ftk::DhRow r;
      r.a = a[k];
      r.offset = offset[k];
      t.rows.push_back(r);
    }
    return t;
  }

  /// O_0 … O_n for the joint angles q (the planar transforms composed).
  std::vector<Point> origins(const std::vector<double>& q) const {
    std::vector<Point> o{Point(0, 0)};
    double heading = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      heading += q[k] + offset[k];
      o.push_back(o.back() + std::polar(a[k], heading));
    }
    return o;
  }

  /// The closed-form margin of cell (φ_i, φ_j): ≥ 0 iff reachable (see the file comment).
  double margin(int i, int j, double phi_i, double phi_j, Point x) const {
    std::vector<double> q(a.size(), 0.0);
    q[i] = phi_i;
    q[j] = phi_j;
    int free[2], f = 0;
    for (int k = 0; k < static_cast<int>(a.size()); ++k)
      if (k != i && k != j) free[f++] = k;
    const std::vector<Point> o = origins(q);
    const double l1 = std::abs(o[free[1]] - o[free[0]]);
    const double l2 = std::abs(o.back() - o[free[1]]);
    const double d = std::abs(x - o[free[0]]);
    return std::min(d - std::abs(l1 - l2), l1 + l2 - d);
  }
};

/// The arm of a planar DH table (every α and d 0): its lengths and offsets.
inline PlanarArm planar_arm_of(const ftk::DhTable& t) {
  PlanarArm arm;
  for (const ftk::DhRow& r : t.rows) {
    arm.a.push_back(r.a);
    arm.offset.push_back(r.offset);
  }
  return arm;
}

/// The closed-form share of reachable cells of pair (i, j) on the K × K grid of locked angles
/// (φ_i, φ_j) = (−π + aΔ, −π + bΔ), Δ = 2π/K, and the cells within `tol` of the boundary
/// (where a measure may go either way).
struct ClosedFormPair {
  double fraction = 0;
  long boundary = 0;
};

inline ClosedFormPair closed_form_pair(const PlanarArm& arm, int i, int j, int K, Point x,
                                       double tol = 1e-3) {
  const double delta = ftk::kTwoPi / K;
  long reachable = 0;
  ClosedFormPair c;
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) {
      const double m = arm.margin(i, j, -ftk::kPi + a * delta, -ftk::kPi + b * delta, x);
      reachable += m > 0;
      c.boundary += std::abs(m) < tol;
    }
  c.fraction = static_cast<double>(reachable) / (static_cast<double>(K) * K);
  return c;
}

}  // namespace ftk_test
