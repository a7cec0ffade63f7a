// The summary a person reads on stderr after a run (the CSV on stdout is for programs): which
// robot and chain, the configuration measured and why, whether it is singular and inside the
// joint limits, the size against its optimum and one line per joint with its coverage, and the
// joints that keep the arm from being optimally fault tolerant (docs/theory.md §1, §3); for a
// map, the region's figures (docs/theory.md §6).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ftk/analyze.hpp"
#include "ftk/design/batch.hpp"
#include "ftk/design/types.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/progress.hpp"
#include "ftk/region/map.hpp"
#include "pair_rows.hpp"

namespace ftk::app {

/// Where the configuration measured came from.
enum class ConfigurationSource {
  table,      ///< the DH table's theta_deg column
  q_option,   ///< --q
  urdf_zero,  ///< a URDF chain without --q: every joint at 0
  find_max,   ///< the largest location --find-max found
};

/// Below this σ_min/σ_1 a Jacobian counts as exactly singular: rounding of an exact
/// singularity leaves ~1e-16.
inline constexpr double kExactlySingular = 1e-12;
/// Below this σ_i/σ_1 a singular value counts as zero (the rank): above the tolerance 1e-10 to
/// which a configuration is driven to a singularity (SingularityOptions), so that the designer's
/// singular configurations count as singular.
inline constexpr double kSingular = 1e-9;
/// A joint covering less than this share of its range limits fault tolerance.
inline constexpr double kFullCoverage = 0.99;

namespace detail {

/// printf into a std::string.
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

/// An angle in degrees as a person reads it: at most 4 decimals, no trailing zeros.
inline std::string degrees(double radians) {
  std::string s = format("%.4f", rad_to_deg(radians));
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

/// "[#####---------------]": a share in [0, 1] as a bar of 20.
inline std::string bar(double share) {
  constexpr int kBar = 20;
  const int filled = static_cast<int>(std::lround(std::clamp(share, 0.0, 1.0) * kBar));
  return "[" + std::string(filled, '#') + std::string(kBar - filled, '-') + "]";
}

inline std::string joint_list(const std::vector<int>& joints) {
  std::string s;
  for (std::size_t k = 0; k < joints.size(); ++k)
    s += (k == 0 ? "" : k + 1 == joints.size() ? " and " : ", ") + std::to_string(joints[k] + 1);
  return s;
}

}  // namespace detail

/// "file, robot 'name', chain base → tip" and "n joints, task T (m = 3, redundancy 1),
/// standard DH".
inline std::string robot_summary(const Robot& robot, Task task, int dof) {
  std::string s = robot.file;
  if (robot.from_urdf())
    s += ", robot '" + robot.robot_name + "', chain " + robot.base_link + " \u2192 " +
         robot.tip_link;
  const int m = task_dim(task);
  s += detail::format("\n  %d joints, task %s (m = %d, redundancy %d), %s DH", dof, to_string(task),
                      m, dof - m, to_string(robot.table.convention));
  if (robot.from_urdf()) s += " (converted from the URDF)";
  return s + "\n";
}

/// Why the configuration was measured, as the summary says it.
inline std::string configuration_reason(ConfigurationSource source, int find_max_starts) {
  switch (source) {
    case ConfigurationSource::table:
      return "the table's theta_deg column";
    case ConfigurationSource::q_option:
      return "--q";
    case ConfigurationSource::urdf_zero:
      return "the URDF zero: every joint at 0; --q or --find-max measure elsewhere";
    case ConfigurationSource::find_max:
      return detail::format("the largest location --find-max found from %d starts",
                            find_max_starts);
  }
  return "";
}

/// "configuration [deg]: 0, 90, ... (reason)".
inline std::string configuration_summary(const Eigen::VectorXd& q, const std::string& label,
                                         const std::string& reason) {
  std::string s = "  " + label + " [deg]: ";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + detail::degrees(q[i]);
  return s + (reason.empty() ? "" : " (" + reason + ")") + "\n";
}

/// "task Jacobian: rank 3 of 6, σ_min/σ_1 = 1.2e-16: exactly singular". The rank counts the
/// singular values above kSingular·σ_1.
inline std::string singularity_summary(const Eigen::VectorXd& sigma, Task task) {
  const int m = task_dim(task);
  if (sigma.size() == 0 || !(sigma[0] > 0)) return "  task Jacobian: zero\n";
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma[i] > kSingular * sigma[0];
  const double ratio = sigma[sigma.size() - 1] / sigma[0];
  std::string s =
      detail::format("  task Jacobian: rank %d of %d, \u03c3_min/\u03c3_1 = %.3g", rank, m, ratio);
  if (sigma.size() < m)
    s += ": fewer joints than task dimensions";
  else if (ratio < kExactlySingular)
    s += ": exactly singular";
  else if (ratio < kSingular)
    s += ": singular";
  else
    s += ": not singular";
  return s + "\n";
}

/// Whether q is inside the table's joint limits, when it has any or they are applied.
inline std::string limits_summary(const DhTable& table, const Eigen::VectorXd& q, bool applied) {
  if (!applied && !table.has_limits()) return "";
  const JointLimits limits(Model<>(table), true);
  std::vector<int> outside;
  for (int i = 0; i < q.size(); ++i)
    if (!limits.inside(i, q[i])) outside.push_back(i);
  std::string s = "  joint limits: ";
  if (!limits.any())
    s += "none limits a joint";
  else if (outside.empty())
    s += "inside";
  else
    s += "OUTSIDE at joint" + std::string(outside.size() > 1 ? "s " : " ") +
         detail::joint_list(outside);
  s += applied ? " (applied)" : " (not applied; --limits applies them)";
  return s + "\n";
}

/// The size against its optimum, one line per joint with a bar of its coverage, and the joints
/// below kFullCoverage of their range.
inline std::string size_summary(const SizeResult& size, const DhTable& table) {
  if (size.interrupted) return "  size: not measured (interrupted)\n";
  const JointLimits limits(Model<>(table), size.limits);
  const double optimum = size.optimal_size;
  std::string s = detail::format("  size: %.2f of %.2f rad (%.1f %%)%s%s\n", size.size, optimum,
                                 optimum > 0 ? 100 * size.size / optimum : 0.0,
                                 size.limits ? " within the joint limits" : "",
                                 size.complete ? "" : ", a lower bound (a budget cut it short)");
  const int n = static_cast<int>(size.ranges.size());
  const int width = n >= 10 ? 2 : 1;
  std::vector<int> limiting;
  for (int i = 0; i < n; ++i) {
    const double range = size.ranges[i], full = limits.width(i);
    const double share = full > 0 ? std::clamp(range / full, 0.0, 1.0) : 0.0;
    if (share < kFullCoverage) limiting.push_back(i);
    s += detail::format("    joint %-*d  %s  %5.1f of %5.1f deg  %5.1f %%\n", width, i + 1,
                        detail::bar(share).c_str(), rad_to_deg(range), rad_to_deg(full),
                        100 * share);
  }
  if (n == 0) return s;
  if (limiting.empty())
    s += detail::format(
        "  every joint covers at least %.0f %% of its range: fault tolerant at "
        "this location\n",
        100 * kFullCoverage);
  else
    s += "  fault tolerance limited by joint" + std::string(limiting.size() > 1 ? "s " : " ") +
         detail::joint_list(limiting) +
         detail::format(" (below %.0f %% of the range)\n", 100 * kFullCoverage);
  return s;
}

/// The local fault tolerance (docs/theory.md §6.2): the best worst-case relative manipulability
/// against its bound, the joint of smallest ρ_i there, and the post-failure σ_min there.
inline std::string local_summary(const LocalFaultToleranceResult& l, bool interrupted) {
  if (interrupted) return "";
  if (!l.rel_manipulability)
    return "  local: no regular configuration visited (relative manipulability not computed)\n";
  const double bound = l.bound.value_or(0);
  std::string s = detail::format(
      "  local: best worst-case relative manipulability %.4g of the bound sqrt(r/n) = %.4g",
      *l.rel_manipulability, bound);
  if (bound > 0) s += detail::format(" (%.1f %%)", 100 * *l.rel_manipulability / bound);
  if (l.rho.size() > 0) {
    Eigen::Index worst = 0;
    l.rho.minCoeff(&worst);
    s += detail::format(", joint %d the worst there", static_cast<int>(worst) + 1);
  }
  s += "\n";
  if (l.theta.size() > 0) {
    Eigen::VectorXd wrapped = l.theta;
    for (int i = 0; i < wrapped.size(); ++i) wrapped[i] = wrap_angle(wrapped[i]);
    s += configuration_summary(wrapped, "  reached at", "");
  }
  if (l.post_failure_sigma_min)
    s += detail::format("    worst-case post-failure sigma_min there: %.4g\n",
                        *l.post_failure_sigma_min);
  return s;
}

/// ftk_analyze's summary of one measured robot. `limits`: --limits was given.
inline std::string analyze_summary(const char* tool, const Robot& robot, const AnalyzeResult& r,
                                   ConfigurationSource source, int find_max_starts, bool limits) {
  std::string s = std::string(tool) + ": " + robot_summary(robot, r.task, r.dof);
  s += configuration_summary(r.q, "configuration", configuration_reason(source, find_max_starts));
  s += singularity_summary(r.sigma, r.task);
  s += limits_summary(robot.table, r.q, limits);
  if (r.size) s += size_summary(*r.size, robot.table);
  if (r.size) s += local_summary(r.size->local, r.size->interrupted);
  return s;
}

/// ftk_design's summary: the restarts and their designs' statuses, then the best design (the
/// largest measured size) as ftk_analyze would summarize it at its singular configuration.
inline std::string design_summary(const char* tool, const Robot& robot, Task task,
                                  const std::vector<design::BatchDesign>& designs,
                                  const Progress& progress, bool limits) {
  std::string s = std::string(tool) + ": " + robot_summary(robot, task, robot.table.dof());
  const long done = progress.done.load(), total = progress.total.load();
  s += detail::format("  restarts: %ld of %ld run, %ld evaluations, %zu distinct design%s\n", done,
                      total, progress.evaluations.load(), designs.size(),
                      designs.size() == 1 ? "" : "s");
  std::map<std::string, int> statuses;
  for (const design::BatchDesign& d : designs) ++statuses[design::to_string(d.result.status)];
  for (const auto& [status, count] : statuses)
    s += detail::format("    %-15s %d design%s\n", (status + ":").c_str(), count,
                        count == 1 ? "" : "s");
  // The best by the objective: the size, or a region objective's figure.
  const auto score = [](const design::DesignResult& r) {
    return r.kind == design::Objective::point ? r.size : r.objective;
  };
  const design::BatchDesign* best = nullptr;
  for (const design::BatchDesign& d : designs)
    if (d.result.measured && (best == nullptr || score(d.result) > score(best->result))) best = &d;
  if (best == nullptr) return s + "  no design was measured\n";
  const design::DesignResult& r = best->result;
  const std::size_t k = static_cast<std::size_t>(best - designs.data());
  s += detail::format("  best design: design %zu (seed %llu, %s)\n", k + 1,
                      static_cast<unsigned long long>(best->seed), design::to_string(r.status));
  AnalyzeOptions kinematics;
  kinematics.task = task;
  kinematics.measure = false;
  const Eigen::VectorXd q = r.table.configuration();
  const AnalyzeResult at = analyze(r.table, q, kinematics);
  s += configuration_summary(q, "its singular configuration", "");
  s += singularity_summary(at.sigma, task);
  s += limits_summary(r.table, q, limits);
  s += size_summary(r.report, r.table);
  if (r.region && r.region->reachable > 0)
    s += detail::format(
        "  its region (%s): %d of %d locations reachable, %d fault tolerant (%.1f %%), mean "
        "fraction %.4f\n",
        design::to_string(r.kind), r.region->reachable, r.region->locations,
        r.region->fault_tolerant, 100 * r.region->fault_tolerant_fraction.value_or(0),
        r.region->mean_fraction.value_or(0));
  else if (r.region)
    s += detail::format("  its region: none of its %d locations is reachable\n",
                        r.region->locations);
  if (r.pairs) s += "  " + pairs_summary("its ", *r.pairs);
  return s;
}

/// The unit of a grid's fault-tolerant measure: m³ for a volume, m² for an area, m for a length.
inline const char* measure_unit(int dimension) {
  switch (dimension) {
    case 3:
      return "m\u00b3";
    case 2:
      return "m\u00b2";
    case 1:
      return "m";
  }
  return "points";
}

/// ftk_map's summary: the robot, the region, how much of it was measured and is reachable, the
/// fault-tolerant share of the reachable locations (a grid's volume, area or length too) and
/// each joint's, the mean fraction and the worst location.
inline std::string map_summary(const char* tool, const Robot& robot, const MapResult& map,
                               const std::string& region, double tolerance) {
  const RegionSummary& r = map.summary;
  std::string s = std::string(tool) + ": " + robot_summary(robot, map.task, map.dof);
  s += "  region: " + region + "\n";
  s += detail::format("  measured: %d of %d locations%s\n", r.measured, r.locations,
                      map.interrupted ? " (interrupted: the figures are the measured ones')" : "");
  if (r.measured == 0) return s;
  s += detail::format("  reachable: %d (%.1f %%)\n", r.reachable, 100 * r.reachability.value_or(0));
  if (r.reachable == 0) return s;
  s += detail::format("  fault tolerant (size >= %g %% of %.2f rad): %d of the reachable (%.1f %%)",
                      100 * (1 - tolerance), map.optimal_size, r.fault_tolerant,
                      100 * r.fault_tolerant_fraction.value_or(0));
  if (r.fault_tolerant_measure)
    s += detail::format(", %s %.4g %s",
                        r.cell_dimension == 3   ? "volume"
                        : r.cell_dimension == 2 ? "area"
                        : r.cell_dimension == 1 ? "length"
                                                : "count",
                        *r.fault_tolerant_measure, measure_unit(r.cell_dimension));
  s += "\n";
  const int width = map.dof >= 10 ? 2 : 1;
  for (int i = 0; i < map.dof; ++i)
    s += detail::format("    joint %-*d  %s  %5.1f %% of the reachable locations\n", width, i + 1,
                        detail::bar(r.joint_fractions[i]).c_str(), 100 * r.joint_fractions[i]);
  s += detail::format("  mean fraction (size / optimum): %.4f\n", r.mean_fraction.value_or(0));
  if (r.rel_manipulability_mean) {
    s += detail::format(
        "  local: best worst-case relative manipulability per location: mean %.4g, min %.4g at "
        "location %d (bound sqrt(r/n) = %.4g)\n",
        *r.rel_manipulability_mean, r.rel_manipulability_min.value_or(0),
        r.rel_manipulability_min_index, r.rel_manipulability_bound.value_or(0));
  } else if (r.reachable > 0) {
    s += "  local: no regular configuration visited at any location\n";
  }
  const LocationResult& worst = map.locations[r.worst];
  const Eigen::Vector3d p = worst.location.translation();
  s += detail::format(
      "  worst: location %d at (%.4g, %.4g, %.4g) m, size %.2f of %.2f rad (%.1f %%)\n", r.worst,
      p.x(), p.y(), p.z(), worst.size.size, map.optimal_size, 100 * worst.fraction());
  return s;
}

}  // namespace ftk::app
