// Structured redundancy-1 arms at exactly singular configurations, and the comparison of the two
// measures on them (docs/theory.md §3: the measure is taken at a singular configuration).
//
// Real arms are built of special links: twists α ∈ {0, ±90°, 180°, 45°}, many a = d = 0, joint
// angles in multiples of 30° or 90°. Axes are then parallel, intersecting or coaxial, and the
// configuration can be singular exactly (σ_m/σ_1 at rounding level), not just nearly: the case
// where the tracer must branch at its start and the locked-joint sweep must solve IK problems
// whose reduced arm reaches x_d only at a singular configuration of its own. The generator is
// seeded by ftk::Random, so a case is the same on every platform.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/jacobian_svd.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/locked_joint.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/random.hpp"

namespace ftk_test {

/// σ_m/σ_1 at or below which a configuration is exactly singular (rounding level).
inline constexpr double kExactlySingular = 1e-12;

/// One structured arm at one exactly singular configuration.
struct StructuredCase {
  ftk::DhTable table;  ///< its theta column is the singular configuration
  std::uint64_t index = 0;
  std::string label() const { return "case " + std::to_string(index); }
};

namespace detail {

inline double pick(ftk::Random& rng, std::initializer_list<double> values) {
  const int k = static_cast<int>(rng.uniform() * static_cast<double>(values.size()));
  return values.begin()[std::min<int>(k, static_cast<int>(values.size()) - 1)];
}

// A structured table of n rows: about half the lengths and offsets zero.
inline ftk::DhTable structured_table(ftk::Random& rng, int n) {
  ftk::DhTable t;
  t.rows.resize(n);
  for (ftk::DhRow& r : t.rows) {
    r.alpha = ftk::deg_to_rad(pick(rng, {0, 90, -90, 180, 45, 90, -90}));
    r.a = pick(rng, {0, 0, 0, 0.5, 1.0});
    r.d = pick(rng, {0, 0, 0, 0.4, 1.0});
  }
  // A tool point off the last axis, or the position of the last joints would not matter.
  if (t.rows.back().a == 0 && t.rows.back().d == 0) t.rows.back().a = 0.5;
  return t;
}

inline double angle_multiple(ftk::Random& rng) {
  return rng.uniform() < 0.5 ? ftk::deg_to_rad(30.0 * std::floor(rng.uniform(0, 12)))
                             : ftk::deg_to_rad(90.0 * std::floor(rng.uniform(0, 4)));
}

template <ftk::Task T, int N>
double sigma_ratio(const ftk::Model<N>& model, const Eigen::Matrix<double, N, 1>& q) {
  constexpr int m = ftk::TaskTraits<T>::m;
  ftk::Data<N> data(model);
  ftk::compute_kinematics(model, data, q);
  ftk::JacobianSvd<T, N> svd(model.dof());
  svd.compute(data);
  const double s1 = svd.sigma()[0];
  return s1 > 0 ? svd.sigma()[m - 1] / s1 : 0.0;
}

}  // namespace detail

/// The `index`-th structured case of N = m + 1 joints for task T from base seed `seed`: an arm
/// whose task Jacobian has full rank somewhere (at one of 8 random configurations σ_m/σ_1 >
/// 1e-3) at a configuration of angle multiples where σ_m/σ_1 ≤ kExactlySingular. Arms and
/// angles are drawn until one fits; the index makes every case independent of the others.
template <ftk::Task T, int N>
StructuredCase structured_case(std::uint64_t seed, std::uint64_t index) {
  ftk::Random rng(ftk::Random::derive(seed, index));
  for (;;) {
    ftk::DhTable table = detail::structured_table(rng, N);
    const ftk::Model<N> model(table);
    double best = 0;
    for (int k = 0; k < 8; ++k)
      best = std::max(best, detail::sigma_ratio<T, N>(model, rng.configuration<N>(N)));
    if (best < 1e-3) continue;  // rank-deficient everywhere (or nearly)
    for (int tries = 0; tries < 64; ++tries) {
      Eigen::Matrix<double, N, 1> q;
      for (int i = 0; i < N; ++i) q[i] = detail::angle_multiple(rng);
      if (detail::sigma_ratio<T, N>(model, q) > kExactlySingular) continue;
      for (int i = 0; i < N; ++i) table.rows[i].theta = q[i];
      return {table, index};
    }
  }
}

/// Both measures of one case, per joint, each on its own (neither is given the other's result).
struct CaseComparison {
  Eigen::VectorXd traced, locked;
  bool traced_complete = false, locked_complete = false;
  double worst = 0;  ///< largest per-joint difference [rad]
};

template <ftk::Task T, int N>
CaseComparison compare_measures(const ftk::DhTable& table) {
  const ftk::Model<N> model(table);
  const Eigen::Matrix<double, N, 1> q = table.configuration();
  CaseComparison c;
  ftk::SizeOptions options;  // SizeMethod::standard: traced for r = 1
  const ftk::SizeResult traced = ftk::measure_size<T, N>(model, q, options);
  c.traced = traced.ranges;
  c.traced_complete = traced.complete;
  const ftk::LockedJointResult<N> locked = ftk::locked_joint_measure<T, N>(model, q);
  c.locked = locked.ranges;
  c.locked_complete = locked.complete();
  c.worst = (c.traced - c.locked).cwiseAbs().maxCoeff();
  return c;
}

/// One line per case: the table (α°, a, d, θ° per row) and both measures' ranges.
inline std::string describe(const StructuredCase& s, const CaseComparison& c) {
  std::string out = s.label() + ": ";
  char buf[160];
  for (const ftk::DhRow& r : s.table.rows) {
    std::snprintf(buf, sizeof buf, "[%g %g %g %g] ", ftk::rad_to_deg(r.alpha), r.a, r.d,
                  ftk::rad_to_deg(r.theta));
    out += buf;
  }
  out += "traced";
  for (int i = 0; i < c.traced.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %.4f", c.traced[i]);
    out += buf;
  }
  out += c.traced_complete ? "" : " (incomplete)";
  out += " locked";
  for (int i = 0; i < c.locked.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %.4f", c.locked[i]);
    out += buf;
  }
  out += c.locked_complete ? "" : " (incomplete)";
  std::snprintf(buf, sizeof buf, " worst %.3g", c.worst);
  return out + buf;
}

}  // namespace ftk_test
