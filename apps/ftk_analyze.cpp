// ftk_analyze: measures a robot from a DH CSV or a URDF chain at the table's configuration (or
// --q) and prints one row (CSV, JSON or a table: --format): dof, task, tool position [m], tool
// orientation as a unit quaternion (qw ≥ 0) and the singular values of the task Jacobian,
// descending (docs/theory.md §5), then the size of its self-motion manifolds. `--to-dh` prints the
// robot's DH CSV instead, so a URDF chain becomes a table `--dh` reads.
//
// ftk::analyze (ftk/analyze.hpp) measures; this file maps options to AnalyzeOptions and the
// result to columns. A new column is one more add(row, ...) in format_row.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ftk/analyze.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/version.hpp"
#include "pair_rows.hpp"
#include "progress.hpp"
#include "summary.hpp"

namespace {

using ftk::app::add;
using ftk::app::CsvRow;

/// The columns of the result, for --help and README.md (the names say the unit: radians for the
/// sizes and ranges, as the source's figures are, degrees for the angles of a configuration).
const std::vector<ftk::app::ColumnDoc> kColumns = {
    {"dof", "-", "number of joints n"},
    {"task", "-", "position, pose, orientation or planar (m = 3, 6, 3, 2 task coordinates)"},
    {"x_m, y_m, z_m", "m", "tool position in the base frame"},
    {"qw, qx, qy, qz", "-", "tool orientation as a unit quaternion, qw >= 0"},
    {"sigma_j", "-", "singular values of the task Jacobian, descending, j = 1..min(m, n)"},
    {"size_rad", "rad", "size of the self-motion manifolds: the sum of the ranges"},
    {"optimal_size_rad", "rad", "its optimum: n*2*pi, or the sum of the limit widths (--limits)"},
    {"limits", "-", "on with --limits, else off"},
    {"fraction", "-", "size_rad / optimal_size_rad"},
    {"manifolds", "-", "self-motion manifolds found through the location"},
    {"singular_points", "-", "singular points met on them"},
    {"min_cond", "-", "smallest condition number met on them (empty: no regular point)"},
    {"frac_cond_below", "-", "share of the manifolds with cond < --cond-threshold (README)"},
    {"range_i_rad", "rad", "joint i's range: the part of its circle the manifolds cover"},
    {"size_locked_rad", "rad", "the locked-joint measure (--verify-locked, redundancy >= 2)"},
    {"size_eq7_rad", "rad", "the eq. 7 estimate (redundancy >= 2)"},
    {"theta_i_deg", "deg", "the configuration measured"},
    {"rel_manipulability", "-",
     "best worst-case relative manipulability max over visited theta of min_i rho_i (theory 6.2)"},
    {"rel_manipulability_bound", "-", "its bound sqrt(r/n), r = n - m"},
    {"post_failure_sigma_min", "-", "min_i sigma_m of J without column i, there"},
    {"rel_manipulability_theta_i_deg", "deg", "the configuration where rel_manipulability is met"},
    {"pair_i_j", "-",
     "--failures 2: share of (theta_i, theta_j) locked pairs still reaching (i < j)"},
    {"pair_mean", "-", "--failures 2: their mean, the two-failure size (0 for redundancy < 2)"},
    {"pair_worst", "-", "--failures 2: the smallest pair_i_j"},
    {"pair_worst_pair", "-", "--failures 2: its joints, as i-j"},
    {"pair_step_deg", "deg", "--failures 2: grid step of the locked angles (--pair-step)"},
    {"pair_status", "-", "--failures 2: complete, budget, interrupted, no_solution, not_redundant"},
};

/// The columns of --trace-pairs.
const std::vector<ftk::app::ColumnDoc> kPairTraceColumns = {
    {"i, j", "-", "the locked joints (1-based, i < j)"},
    {"phi_i_deg, phi_j_deg", "deg", "their locked angles, a grid cell"},
    {"reachable", "-", "1 if a configuration with those angles reaches the location, else 0"},
    {"theta_k_deg", "deg", "that configuration (empty when not reachable)"},
};

/// The columns of --trace.
const std::vector<ftk::app::ColumnDoc> kTraceColumns = {
    {"manifold, branch", "-", "which manifold (1..manifolds) and which branch (traced rows)"},
    {"s_rad", "rad", "arc length along the branch in joint space (traced rows)"},
    {"theta_i_deg", "deg", "the sample's configuration"},
    {"cond", "-", "its condition number (empty where the Jacobian is singular)"},
    {"source", "-", "traced (tracer), locked (locked-joint sweep) or eq7 (eq. 7 walk)"},
    {"joint", "-", "locked: the joint held; eq7: the joint walked (empty at a start)"},
    {"rel_manipulability", "-", "min_i rho_i there (empty where the Jacobian is singular)"},
};

/// The --help footer: the columns of the result and of --trace.
std::string columns_footer() {
  return ftk::app::columns_help(
             "Columns (CSV header = JSON keys; i = 1..n; empty cell / JSON null: not computed):",
             kColumns) +
         ftk::app::columns_help("Columns of --trace FILE (CSV):", kTraceColumns) +
         ftk::app::columns_help("Columns of --trace-pairs FILE (CSV):", kPairTraceColumns);
}

/// The configurations the measure visited as CSV: manifold,branch,s_rad,theta_1_deg..theta_n_deg,
/// cond,source,joint,rel_manipulability. `traced` rows are the tracer's samples (r = 1); `locked`
/// rows the locked-joint sweep's solutions at its grid angles (joint: the one held), `eq7` rows eq.
/// 7's starts and accepted steps (joint: the one walked, empty for a start), with manifold, branch
/// and s empty. cond is empty where the Jacobian is singular and the condition number infinite;
/// rel_manipulability (min_i ρ_i, ftk/measure/local.hpp) where J is singular (σ_m ≤ 1e-9·σ_1),
/// and on the tracer's singular points and walks through singular sets.
std::string format_trace(const ftk::SizeResult& r, int n) {
  std::string s = "manifold,branch,s_rad";
  for (int i = 0; i < n; ++i) s += ",theta_" + std::to_string(i + 1) + "_deg";
  s += ",cond,source,joint,rel_manipulability\n";
  const auto angles = [n](const Eigen::VectorXd& theta) {
    std::string a;
    for (int i = 0; i < n; ++i) a += "," + ftk::io::format_angle_deg(ftk::wrap_angle(theta[i]));
    return a;
  };
  const auto rho = [](const std::optional<double>& x) {
    return x ? ftk::app::number_cell(*x) : std::string();
  };
  for (const ftk::TraceSample& t : r.traced.samples)
    s += std::to_string(t.manifold + 1) + "," + std::to_string(t.branch + 1) + "," +
         ftk::app::number_cell(t.s) + angles(t.theta) + "," + ftk::app::number_cell(t.cond) +
         ",traced,," + rho(t.rel_manipulability) + "\n";
  const auto visits = [&](const ftk::Visits& v, const char* source) {
    for (const ftk::Visit& x : v.samples)
      s += ",," + angles(x.theta) + "," + ftk::app::number_cell(x.cond) + "," + source + "," +
           (x.joint >= 0 ? std::to_string(x.joint + 1) : std::string()) + "," +
           rho(x.rel_manipulability) + "\n";
  };
  visits(r.visited_locked, "locked");
  visits(r.visited_eq7, "eq7");
  return s;
}

/// The two-failure grid as CSV: i,j,phi_i_deg,phi_j_deg,reachable,theta_1_deg..theta_n_deg,
/// one row per cell of every pair (with limits, the cells outside them as unreachable).
std::string format_pair_trace(const ftk::TwoFailureResult& r, int n) {
  std::string s = "i,j,phi_i_deg,phi_j_deg,reachable";
  for (int k = 0; k < n; ++k) s += ",theta_" + std::to_string(k + 1) + "_deg";
  s += '\n';
  const int K = r.grid;
  for (const ftk::PairArea& p : r.pairs) {
    if (p.cells_found.size() != static_cast<std::size_t>(K) * K) continue;
    const std::string ij = std::to_string(p.i + 1) + "," + std::to_string(p.j + 1) + ",";
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) {
        const ftk::PairCell& c = p.cells_found[static_cast<std::size_t>(a) * K + b];
        s += ij + ftk::io::format_angle_deg(-ftk::kPi + a * r.step) + "," +
             ftk::io::format_angle_deg(-ftk::kPi + b * r.step) + (c.reachable ? ",1" : ",0");
        for (int k = 0; k < n; ++k)
          s += "," + (c.reachable ? ftk::io::format_angle_deg(c.theta[k]) : std::string());
        s += '\n';
      }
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
  bool quiet = false;
  double locked_step_deg = 1.0, cond_threshold = 10;
  int ik_starts = 32, find_max_starts = 2000;
  int failures = 1, threads = 1;
  double pair_step_deg = 5.0;
  std::string trace_path, trace_pairs_path;
  ftk::app::OutputFormat format = ftk::app::OutputFormat::csv;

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
                     "Only the columns dof to sigma_j (pose and singular values), no manifold "
                     "measure"));
    ftk::app::add_checked(app, "--ik-starts", ik_starts,
                          "Random IK starts looking for further manifolds of the location",
                          CLI::Range(0, 1000000));
    measure_only.push_back(
        app.add_flag("--verify-locked", verify_locked,
                     "Redundancy 1: also run the locked-joint measure (column size_locked_rad)"));
    ftk::app::add_checked(app, "--locked-step", locked_step_deg,
                          "Resolution of the locked-joint sweep [deg]", CLI::Range(0.01, 45.0));
    ftk::app::add_checked(app, "--cond-threshold", cond_threshold,
                          "Condition number below which frac_cond_below counts (redundancy 1: arc "
                          "length, >= 2: visited configurations)",
                          CLI::PositiveNumber);
    measure_only.push_back(
        app.add_option("--trace", trace_path, "Write every traced sample as CSV (columns below)")
            ->type_name("FILE"));
    measure_only.push_back(app.add_flag(
        "--find-max", find_max,
        "Search the workspace for the largest manifold (drive to singularities from "
        "--find-max-starts seeded random starts, measure each) and report that location"));
    ftk::app::add_checked(app, "--find-max-starts", find_max_starts, "Random starts of --find-max",
                          CLI::Range(1, 10000000));
    ftk::app::add_choice(app, "--format", format, ftk::app::output_format_choices(),
                         "The result as csv (one header line, one row), json (one object, the "
                         "columns as keys) or table (one aligned 'column  value' line each)")
        ->type_name("FORMAT")
        ->default_str("csv");
    measure_only.push_back(ftk::app::add_checked(
        app, "--failures", failures,
        "1: the size (default); 2: also the two-failure measure, every pair of joints locked "
        "(columns pair_*)",
        CLI::Range(1, 2)));
    ftk::app::add_checked(app, "--pair-step", pair_step_deg,
                          "Grid step of the two locked angles of --failures 2 [deg]",
                          CLI::Range(0.25, 45.0));
    measure_only.push_back(
        app.add_option("--trace-pairs", trace_pairs_path,
                       "--failures 2: write the grid of every pair as CSV (columns below)")
            ->type_name("FILE"));
    ftk::app::add_checked(app, "--threads", threads,
                          "Worker threads for the pairs of --failures 2 (the row does not depend "
                          "on it)",
                          CLI::Range(1, 1024));
    for (CLI::Option* o : measure_only) to_dh_flag->excludes(o);
    app.footer(columns_footer);
    app.add_flag("--quiet", quiet,
                 "No summary and no progress lines on standard error (warnings stay)");
  }

  /// Where the configuration measured comes from (--find-max moves it only for a redundant task).
  ftk::app::ConfigurationSource source(const ftk::app::Robot& robot,
                                       const ftk::AnalyzeResult& r) const {
    if (find_max && !kinematics_only && r.redundancy > 0)
      return ftk::app::ConfigurationSource::find_max;
    if (!CLI::detail::trim_copy(q_degrees).empty()) return ftk::app::ConfigurationSource::q_option;
    return robot.from_urdf() ? ftk::app::ConfigurationSource::urdf_zero
                             : ftk::app::ConfigurationSource::table;
  }

  /// The configuration to measure [rad]: --q, else the table's.
  Eigen::VectorXd configuration(const ftk::DhTable& table) const {
    return common.configuration(q_degrees, table);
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
    o.failures = failures;
    o.pairs.step = ftk::deg_to_rad(pair_step_deg);
    o.pairs.seed = common.seed;
    o.pairs.threads = threads;
    o.pairs.record_cells = !trace_pairs_path.empty();
    return o;
  }
};

/// The kinematics columns: dof, task, tool position and quaternion, σ_1 … σ_k.
void add_kinematics(CsvRow& row, const ftk::AnalyzeResult& r) {
  add(row, "dof", std::to_string(r.dof));
  add(row, "task", ftk::to_string(r.task));
  const Eigen::Vector3d p = r.tool.translation();
  add(row, "x_m", p.x());
  add(row, "y_m", p.y());
  add(row, "z_m", p.z());
  const Eigen::Quaterniond quat = ftk::app::canonical_quaternion(r.tool.linear());
  add(row, "qw", quat.w());
  add(row, "qx", quat.x());
  add(row, "qy", quat.y());
  add(row, "qz", quat.z());
  for (int j = 0; j < r.sigma.size(); ++j) add(row, "sigma_" + std::to_string(j + 1), r.sigma[j]);
}

/// The local columns (docs/theory.md §6.2): the best worst-case relative manipulability over the
/// configurations the measure visited, its bound √(r/n), the worst-case post-failure σ_min there
/// and where [deg]; empty where not computed (no regular configuration visited, or interrupted).
void add_local(CsvRow& row, const ftk::LocalFaultToleranceResult& l, int n, bool interrupted) {
  const bool have = l.rel_manipulability && !interrupted;
  add(row, "rel_manipulability", have ? l.rel_manipulability : std::nullopt);
  add(row, "rel_manipulability_bound", l.bound);
  add(row, "post_failure_sigma_min", have ? l.post_failure_sigma_min : std::nullopt);
  for (int i = 0; i < n; ++i)
    add(row, "rel_manipulability_theta_" + std::to_string(i + 1) + "_deg",
        have && l.theta.size() == n ? ftk::io::format_angle_deg(ftk::wrap_angle(l.theta[i]))
                                    : std::string());
}

/// The measure columns: size, optimum, limits, fraction, the manifolds' counts and conditioning,
/// the ranges, the cross-checks and the configuration measured [deg]. A measure a signal cut
/// short has no figures: its cells are empty (a joint it had not reached yet would read 0).
void add_measure(CsvRow& row, const ftk::AnalyzeResult& r) {
  const ftk::SizeResult& s = *r.size;
  const auto figure = [&s](double x) { return s.interrupted ? std::nullopt : std::optional(x); };
  add(row, "size_rad", figure(s.size));
  add(row, "optimal_size_rad", s.optimal_size);
  add(row, "limits", s.limits ? "on" : "off");
  add(row, "fraction", figure(s.fraction()));
  add(row, "manifolds", std::to_string(s.manifolds));
  add(row, "singular_points", std::to_string(s.singular_points));
  add(row, "min_cond", figure(s.min_cond));  // empty too when no traced point was regular
  add(row, "frac_cond_below", s.interrupted ? std::nullopt : s.frac_cond_below);
  for (int i = 0; i < r.dof; ++i)
    add(row, "range_" + std::to_string(i + 1) + "_rad", figure(s.ranges[i]));
  if (s.size_locked) add(row, "size_locked_rad", figure(*s.size_locked));
  if (s.size_eq7) add(row, "size_eq7_rad", figure(*s.size_eq7));
  for (int i = 0; i < r.dof; ++i)
    add(row, "theta_" + std::to_string(i + 1) + "_deg", ftk::io::format_angle_deg(r.q[i]));
  add_local(row, s.local, r.dof, s.interrupted);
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
  if (r.two_failures) ftk::app::warn_pairs("ftk_analyze", *r.two_failures);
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
  ftk::app::check_output_path("--trace-pairs", cli.trace_pairs_path, robot.file);
  ftk::app::check_output_writable("--trace-pairs", cli.trace_pairs_path);
  if (!cli.trace_pairs_path.empty() && cli.failures < 2)
    throw ftk::app::UsageError("--trace-pairs needs --failures 2");
  const Eigen::VectorXd q = cli.configuration(robot.table);
  if (cli.to_dh) return print_dh(robot, q, cli);
  cli.common.describe_robot("ftk_analyze", robot);
  cli.common.warn_unlimited("ftk_analyze", robot.table);
  ftk::Progress progress;
  ftk::AnalyzeOptions options = cli.options(&stop);
  options.progress = &progress;
  ftk::AnalyzeResult result;
  {
    const double optimum = ftk::JointLimits(ftk::Model<>(robot.table), cli.common.limits_on())
                               .optimum(robot.table.dof());
    ftk::app::Heartbeat heartbeat(!cli.quiet,
                                  ftk::app::analyze_beat("ftk_analyze", progress, optimum));
    result = ftk::analyze(robot.table, q, options);
  }
  warn(result);
  CsvRow row;
  add_kinematics(row, result);
  if (result.size) add_measure(row, result);
  if (result.two_failures) ftk::app::add_pair_columns(row, &*result.two_failures, result.dof);
  if (result.size && !cli.trace_path.empty())
    ftk::app::write_output(cli.trace_path, format_trace(*result.size, result.dof));
  if (result.two_failures && !cli.trace_pairs_path.empty())
    ftk::app::write_output(cli.trace_pairs_path,
                           format_pair_trace(*result.two_failures, result.dof));
  ftk::app::write_output("", ftk::app::format_rows(cli.format, {row}, true));
  if (!cli.quiet)
    std::cerr << ftk::app::analyze_summary("ftk_analyze", robot, result, cli.source(robot, result),
                                           cli.find_max_starts, cli.common.limits_on());
  if (!cli.quiet && result.two_failures)
    std::cerr << ftk::app::pairs_summary("ftk_analyze: ", *result.two_failures);
  return ftk::app::finished_exit_code();
}

constexpr char kAbout[] =
    "Measures a robot given as a DH CSV file or a URDF chain at one configuration and prints\n"
    "one row (CSV by default, --format): its tool pose and the singular values of its task\n"
    "Jacobian, then the size of its self-motion manifolds (the columns are listed below).\n"
    "Numbers have round-trip precision.";

}  // namespace

int main(int argc, char** argv) {
  return ftk::app::tool_main<Cli>("ftk_analyze", kAbout, argc, argv, run);
}
