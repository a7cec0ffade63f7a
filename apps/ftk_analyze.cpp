// ftk_analyze: measures a robot from a DH CSV or a URDF chain at the table's configuration (or
// --q) and prints one CSV row: dof, task, tool position [m], tool orientation as a unit
// quaternion (qw ≥ 0) and the singular values of the task Jacobian, descending (docs/theory.md
// §5), then the size of its self-motion manifolds. `--to-dh` prints the robot's DH CSV instead,
// so a URDF chain becomes a table `--dh` reads.
//
// ftk::analyze (ftk/analyze.hpp) measures; this file maps options to AnalyzeOptions and the
// result to columns. A new column is one more add(row, ...) in format_row.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ftk/analyze.hpp"
#include "ftk/version.hpp"

namespace {

using ftk::app::add;
using ftk::app::CsvRow;

/// The unit quaternion of R with the sign fixed (qw ≥ 0; at qw = 0 the first non-zero of
/// qx, qy, qz positive) so that the output is unique.
Eigen::Quaterniond canonical_quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  const Eigen::Vector4d c(q.w(), q.x(), q.y(), q.z());
  for (int k = 0; k < 4; ++k) {
    if (c[k] == 0) continue;
    if (c[k] < 0) q.coeffs() = -q.coeffs();
    break;
  }
  return q;
}

/// Samples of a traced manifold as CSV: manifold,branch,s,theta_1..theta_n [deg],cond (empty
/// where the Jacobian is singular and the condition number infinite).
std::string format_trace(const ftk::TraceResult& m, int n) {
  std::string s = "manifold,branch,s";
  for (int i = 0; i < n; ++i) s += ",theta_" + std::to_string(i + 1);
  s += ",cond\n";
  for (const ftk::TraceSample& t : m.samples) {
    s += std::to_string(t.manifold + 1) + "," + std::to_string(t.branch + 1) + "," +
         ftk::app::number_cell(t.s);
    for (int i = 0; i < n; ++i) s += "," + ftk::io::format_angle_deg(ftk::wrap_angle(t.theta[i]));
    s += "," + ftk::app::number_cell(t.cond);
    s += "\n";
  }
  return s;
}

/// The command line of ftk_analyze.
struct Cli {
  static constexpr const char* kUsageErrors =
      "bad option, no --dh or --urdf, bad --q (count, number)\n"
      "     or --task, --convention with --urdf, an output path that is the input file";
  ftk::app::CommonOptions common;
  std::string q_degrees;  // split in configuration(), where an empty angle is an error
  bool kinematics_only = false, verify_locked = false, to_dh = false, find_max = false;
  double locked_step_deg = 1.0, cond_threshold = 10;
  int ik_starts = 32, find_max_starts = 2000;
  std::string trace_path;

  void add_options(CLI::App& app) {
    common.add_robot(app, "Robot");
    app.add_option("--q", q_degrees,
                   "Joint configuration in degrees, one per joint, comma-separated (default: "
                   "the table's theta_deg column); negative first angle: --q=-90,0,...")
        ->type_name("DEG,DEG,...");
    common.add_run(app, "Seed of every random choice (same input and seed: same row)",
                   ": the manifolds are cut where a joint reaches a limit, A_i lies inside joint "
                   "i's limits and the optimum is the sum of the limit widths. Off by default, "
                   "also with --urdf (ftk_design applies a URDF's limits by default)");
    CLI::Option* to_dh_flag = app.add_flag(
        "--to-dh", to_dh,
        "Print the robot's DH CSV instead of measuring it (with base/tool placements, offsets "
        "and limits; theta_deg from --q, else the table's or the URDF zero; '# task:' from "
        "--task): --dh reads it back as the same robot. With --dh: that table as ftk reads it");
    std::vector<CLI::Option*> measure_only;
    measure_only.push_back(
        app.add_flag("--kinematics-only", kinematics_only,
                     "Only the first form's columns (pose and singular values), no manifold "
                     "measure"));
    ftk::app::add_checked(app, "--ik-starts", ik_starts,
                          "Random IK starts looking for further manifolds of the location",
                          CLI::Range(0, 1000000));
    measure_only.push_back(
        app.add_flag("--verify-locked", verify_locked,
                     "Redundancy 1: also run the locked-joint measure (column size_locked)"));
    ftk::app::add_checked(app, "--locked-step", locked_step_deg,
                          "Resolution of the locked-joint sweep [deg]", CLI::Range(0.01, 45.0));
    ftk::app::add_checked(app, "--cond-threshold", cond_threshold,
                          "Condition number below which arc length counts in frac_cond_below",
                          CLI::PositiveNumber);
    measure_only.push_back(
        app.add_option("--trace", trace_path,
                       "Write every traced sample as CSV (manifold,branch,s,theta_1..n [deg],cond)")
            ->type_name("FILE"));
    measure_only.push_back(app.add_flag(
        "--find-max", find_max,
        "Search the workspace for the largest manifold (drive to singularities from "
        "--find-max-starts seeded random starts, measure each) and report that location"));
    ftk::app::add_checked(app, "--find-max-starts", find_max_starts, "Random starts of --find-max",
                          CLI::Range(1, 10000000));
    for (CLI::Option* o : measure_only) to_dh_flag->excludes(o);
  }

  /// The configuration to measure [rad]: --q, else the table's.
  Eigen::VectorXd configuration(const ftk::DhTable& table) const {
    if (CLI::detail::trim_copy(q_degrees).empty()) return table.configuration();
    // CLI11's own splitter, which keeps empty items (its list options drop them, and an angle
    // dropped from `--q 10,,20` would shift the ones after it to the wrong joints).
    std::vector<std::string> angles = CLI::detail::split(q_degrees, ',');
    Eigen::VectorXd q(static_cast<Eigen::Index>(angles.size()));
    for (std::size_t i = 0; i < angles.size(); ++i) {
      CLI::detail::trim(angles[i]);
      const std::optional<double> x = ftk::io::parse_double(angles[i]);
      if (!x || !std::isfinite(*x))
        throw ftk::app::UsageError("--q: angle " + std::to_string(i + 1) + " '" + angles[i] +
                                   "' is not a finite number of degrees");
      q[static_cast<Eigen::Index>(i)] = ftk::deg_to_rad(*x);
    }
    if (q.size() != table.dof())
      throw ftk::app::UsageError("--q has " + std::to_string(q.size()) + " angles, but " +
                                 common.given() + " has " + std::to_string(table.dof()) +
                                 " joints");
    return q;
  }

  ftk::AnalyzeOptions options(const std::atomic<bool>* stop) const {
    ftk::AnalyzeOptions o;
    o.stop = stop;
    o.task = common.task;
    o.measure = !kinematics_only;
    o.seed = common.seed;
    o.find_max = find_max ? find_max_starts : 0;
    o.size.verify_locked = verify_locked;
    o.size.limits = common.limits_on();
    o.size.manifolds.ik_starts = ik_starts;
    o.size.manifolds.seed = common.seed;
    o.size.manifolds.trace.cond_threshold = cond_threshold;
    o.size.manifolds.trace.record_samples = !trace_path.empty();
    o.size.locked.step = ftk::deg_to_rad(locked_step_deg);
    o.size.locked.seed = common.seed;
    o.size.eq7.seed = common.seed;
    return o;
  }
};

/// The kinematics columns: dof, task, tool position and quaternion, σ_1 … σ_k.
void add_kinematics(CsvRow& row, const ftk::AnalyzeResult& r) {
  add(row, "dof", std::to_string(r.dof));
  add(row, "task", ftk::to_string(r.task));
  const Eigen::Vector3d p = r.tool.translation();
  add(row, "x", p.x());
  add(row, "y", p.y());
  add(row, "z", p.z());
  const Eigen::Quaterniond quat = canonical_quaternion(r.tool.linear());
  add(row, "qw", quat.w());
  add(row, "qx", quat.x());
  add(row, "qy", quat.y());
  add(row, "qz", quat.z());
  for (int j = 0; j < r.sigma.size(); ++j) add(row, "sigma_" + std::to_string(j + 1), r.sigma[j]);
}

/// The measure columns: size, optimum, limits, fraction, the manifolds' counts and conditioning,
/// the ranges, the cross-checks and the configuration measured [deg]. A measure a signal cut
/// short has no figures: its cells are empty (a joint it had not reached yet would read 0).
void add_measure(CsvRow& row, const ftk::AnalyzeResult& r) {
  const ftk::SizeResult& s = *r.size;
  const auto figure = [&s](double x) { return s.interrupted ? std::nullopt : std::optional(x); };
  add(row, "size", figure(s.size));
  add(row, "optimal_size", s.optimal_size);
  add(row, "limits", s.limits ? "on" : "off");
  add(row, "fraction", figure(s.fraction()));
  add(row, "manifolds", std::to_string(s.manifolds));
  add(row, "singular_points", std::to_string(s.singular_points));
  add(row, "min_cond", figure(s.min_cond));  // empty too when no traced point was regular
  add(row, "frac_cond_below", figure(s.frac_cond_below));
  for (int i = 0; i < r.dof; ++i) add(row, "range_" + std::to_string(i + 1), figure(s.ranges[i]));
  if (s.size_locked) add(row, "size_locked", figure(*s.size_locked));
  if (s.size_eq7) add(row, "size_eq7", figure(*s.size_eq7));
  for (int i = 0; i < r.dof; ++i)
    add(row, "theta_" + std::to_string(i + 1), ftk::io::format_angle_deg(r.q[i]));
}

/// What a reader of the row should know about how it was measured.
void warn(const ftk::AnalyzeResult& r) {
  if (!r.size) return;
  if (r.outside_limits)
    std::cerr << "ftk_analyze: the configuration is outside the joint limits; the measure "
                 "looks for the manifolds' parts inside them from its random IK starts\n";
  if (r.redundancy <= 0)
    std::cerr << "ftk_analyze: the task is not redundant (n = " << r.dof
              << " <= m = " << r.dof - r.redundancy
              << "): its manifolds are isolated points, so the ranges and the size are 0\n";
  if (r.size->interrupted)
    std::cerr << "ftk_analyze: interrupted: the measure stopped early; its figures are left "
                 "empty\n";
  else if (r.interrupted)
    std::cerr << "ftk_analyze: interrupted: --find-max stopped early; the row is the largest "
                 "location found so far, as its search measured it (redundancy >= 2: the eq. 7 "
                 "estimate)\n";
  if (!r.size->complete && !r.size->interrupted)
    std::cerr << "ftk_analyze: a budget cut the measure short; the size is a lower bound\n";
}

/// --to-dh: the table with theta from --q and the task from --task.
int print_dh(ftk::app::Robot& robot, const Eigen::VectorXd& q, const Cli& cli) {
  ftk::DhTable& table = robot.table;
  for (int i = 0; i < table.dof(); ++i) table.rows[i].theta = q[i];
  if (cli.common.task) table.task = cli.common.task;
  ftk::app::write_output(
      "", ftk::io::format_dh_csv(
              table, "ftk_analyze " FTK_VERSION_STRING ": the DH table of " + robot.description));
  return ftk::app::kExitOk;
}

int run(const Cli& cli, const char* argv0) {
  const std::atomic<bool>& stop = ftk::app::install_stop_handler("ftk_analyze");
  ftk::app::Robot robot = cli.common.load(argv0, "ftk_analyze");
  ftk::app::check_output_path("--trace", cli.trace_path, robot.file);
  ftk::app::check_output_writable("--trace", cli.trace_path);
  const Eigen::VectorXd q = cli.configuration(robot.table);
  if (cli.to_dh) return print_dh(robot, q, cli);
  cli.common.describe_robot("ftk_analyze", robot);
  cli.common.warn_unlimited("ftk_analyze", robot.table);
  const ftk::AnalyzeResult result = ftk::analyze(robot.table, q, cli.options(&stop));
  warn(result);
  CsvRow row;
  add_kinematics(row, result);
  if (result.size) add_measure(row, result);
  if (result.size && !cli.trace_path.empty())
    ftk::app::write_output(cli.trace_path, format_trace(result.size->traced, result.dof));
  ftk::app::write_output("", ftk::app::format_csv({row}));
  return ftk::app::finished_exit_code();
}

constexpr char kAbout[] =
    "Measures a robot given as a DH CSV file or a URDF chain at one configuration and prints\n"
    "one CSV row: dof,task,x,y,z,qw,qx,qy,qz,sigma_1,...,sigma_k (tool position [m], tool\n"
    "orientation as a unit quaternion with qw >= 0, singular values of the task Jacobian,\n"
    "descending, k = min(m, dof)), then the size of its self-motion manifolds. Numbers have\n"
    "round-trip precision.";

}  // namespace

int main(int argc, char** argv) {
  return ftk::app::tool_main<Cli>("ftk_analyze", kAbout, argc, argv, run);
}
