// ftk_map: where in a task region a robot is fault tolerant (docs/theory.md §5, §6). Measures
// the size of the self-motion manifolds at every location of a grid, a CSV file, a ball around
// the location at the table's configuration (or --q), or the tool locations of random
// configurations, and writes one row per location (CSV, JSON or a table: --format); the region's
// figures go to stderr and, with --summary FILE, to a file of one row.
//
// ftk::map_region (ftk/region/map.hpp) measures; this file maps options to the region and
// MapOptions, and the results to rows.
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"
#include "progress.hpp"
#include "summary.hpp"

namespace {

using ftk::app::add;
using ftk::app::CsvRow;

/// The columns of a location's row, for --help and README.md.
const std::vector<ftk::app::ColumnDoc> kColumns = {
    {"index", "-", "the location's place in the region, from 0 (grid: ix + NX*(iy + NY*iz))"},
    {"x_m, y_m, z_m", "m", "the location's position in the base frame"},
    {"qw, qx, qy, qz", "-", "its orientation as a unit quaternion, qw >= 0 (pose, orientation)"},
    {"reachable", "-", "1 when an IK start reached it (within the limits when applied), else 0"},
    {"size_rad", "rad", "size of the self-motion manifolds there (empty: not reachable)"},
    {"optimal_size_rad", "rad", "its optimum: n*2*pi, or the sum of the limit widths (--limits)"},
    {"fraction", "-", "size_rad / optimal_size_rad"},
    {"fault_tolerant", "-", "1 when size_rad >= (1 - --tolerance) * optimal_size_rad, else 0"},
    {"range_i_rad", "rad", "joint i's range: the part of its circle the manifolds cover"},
    {"manifolds", "-", "self-motion manifolds found through the location"},
    {"complete", "-", "0 when a budget cut the measure short (the size is a lower bound)"},
    {"min_cond", "-", "smallest condition number met on them (empty: no regular point)"},
    {"theta_i_deg", "deg", "the configuration the location was reached at, where it was measured"},
    {"limits", "-", "on with --limits, else off"},
    {"rel_manipulability", "-",
     "local: best worst-case relative manipulability max_theta min_i rho_i on the manifolds"},
    {"rel_manipulability_bound", "-", "its bound sqrt(r/n), r = n - m"},
    {"post_failure_sigma_min", "-", "min_i sigma_m of J without column i, where it is met"},
};

/// The columns of --summary FILE.
const std::vector<ftk::app::ColumnDoc> kSummaryColumns = {
    {"locations, measured, reachable", "-", "counts: in the region, measured, reachable"},
    {"reachability", "-", "reachable / measured"},
    {"fault_tolerant", "-", "reachable locations that are fault tolerant"},
    {"fault_tolerant_fraction", "-", "fault_tolerant / reachable"},
    {"joint_i_fraction", "-", "share of the reachable locations where joint i is fault tolerant"},
    {"mean_fraction", "-", "mean of size / optimum over the reachable locations"},
    {"worst_index, worst_fraction", "-", "the reachable location of smallest fraction"},
    {"tolerance", "-", "--tolerance"},
    {"fault_tolerant_volume_m3", "m^3",
     "--grid: fault_tolerant * cell volume (_area_m2, _length_m for 2, 1 axes of count > 1)"},
    {"rel_manipulability_mean, _min", "-",
     "mean and minimum of the locations' rel_manipulability (where computed)"},
    {"rel_manipulability_min_index", "-", "the location of the minimum"},
    {"rel_manipulability_bound", "-", "sqrt(r/n)"},
};

std::string columns_footer() {
  return ftk::app::columns_help(
             "Columns (one row per location; CSV header = JSON keys; i = 1..n; empty / null: not "
             "computed):",
             kColumns) +
         ftk::app::columns_help("Columns of --summary FILE (one row):", kSummaryColumns);
}

/// The command line of ftk_map.
struct Cli {
  static constexpr const char* kUsageErrors =
      "bad option, no --dh or --urdf, not exactly one of --grid, --locations,\n"
      "     --around, --sample, bad --grid, --q or --orientation, --convention with --urdf,\n"
      "     an output path that is an input file";
  ftk::app::CommonOptions common;
  std::string q_degrees, orientation_degrees, grid_text, locations_path, out_path, summary_path;
  int around = 0, sample = 0;
  double radius = 0, angle_deg = 0, tolerance = 0.01;
  int ik_starts = 32, warm_starts = 8, threads = 1;
  bool no_warm = false, quiet = false;
  ftk::app::OutputFormat format = ftk::app::OutputFormat::csv;

  void add_options(CLI::App& app) {
    common.add_robot(app, "Robot");
    common.add_run(app,
                   "Seed of every random choice (same input and seed: same rows, whatever "
                   "--threads)",
                   ": a location counts as reachable only within them, the manifolds are cut at "
                   "a limit and the optimum is the sum of the limit widths");
    app.add_option("--q", q_degrees,
                   "Reference configuration in degrees, comma-separated (default: the table's "
                   "theta_deg column): the first IK start at every location, the centre of "
                   "--around, the orientation of --grid")
        ->type_name("DEG,DEG,...");
    CLI::App* where = app.add_option_group("Locations", "Where to measure: exactly one of");
    where
        ->add_option("--grid", grid_text,
                     "A grid of positions X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ [m] (a count of 1: a "
                     "plane or a line; planar: two axes)")
        ->type_name("GRID");
    where
        ->add_option("--locations", locations_path,
                     "A CSV file of rows x,y,z[,qw,qx,qy,qz] [m] (optional header, # comments)")
        ->type_name("FILE");
    CLI::Option* around_option =
        where
            ->add_option("--around", around,
                         "K seeded locations within --radius (and --angle) of the tool location "
                         "at the reference configuration")
            ->check(CLI::Range(1, static_cast<int>(ftk::kMaxLocations)))
            ->type_name("K");
    CLI::Option* sample_option =
        where
            ->add_option("--sample", sample,
                         "The tool locations of K seeded random configurations (reachable)")
            ->check(CLI::Range(1, static_cast<int>(ftk::kMaxLocations)))
            ->type_name("K");
    where->require_option(1);
    CLI::Option* radius_option = ftk::app::add_checked(
        app, "--radius", radius, "--around: the ball's radius [m]", CLI::NonNegativeNumber);
    CLI::Option* angle_option = ftk::app::add_checked(
        app, "--angle", angle_deg, "--around, pose and orientation tasks: the largest turn [deg]",
        CLI::Range(0.0, 180.0));
    radius_option->needs(around_option);
    around_option->needs(radius_option);
    angle_option->needs(around_option);
    app.add_option("--orientation", orientation_degrees,
                   "--grid, and --locations rows of three: the orientation ROLL,PITCH,YAW [deg] "
                   "(URDF's fixed-axis roll-pitch-yaw; default: the tool's at the reference "
                   "configuration)")
        ->type_name("R,P,Y")
        ->excludes(around_option)
        ->excludes(sample_option);
    ftk::app::add_checked(app, "--tolerance", tolerance,
                          "Fault tolerant where size >= (1 - tolerance) * optimum",
                          CLI::Range(0.0, 0.5));
    ftk::app::add_checked(app, "--ik-starts", ik_starts,
                          "Random IK starts looking for further manifolds at a location, as in "
                          "ftk_analyze",
                          CLI::Range(0, 1000000));
    ftk::app::add_checked(app, "--warm-starts", warm_starts,
                          "Random IK starts instead at a location measured from the solutions of "
                          "the one before it (within 0.2 m, in chunks of 16)",
                          CLI::Range(0, 1000000));
    app.add_flag("--no-warm", no_warm,
                 "Measure every location cold, as ftk_analyze would there (slower)");
    ftk::app::add_checked(app, "--threads", threads,
                          "Worker threads (the rows do not depend on it)", CLI::Range(1, 1024));
    app.add_option("--out", out_path, "Write the rows here (atomically) instead of standard output")
        ->type_name("FILE");
    app.add_option("--summary", summary_path,
                   "Also write the region's figures here, one row (atomically)")
        ->type_name("FILE");
    ftk::app::add_choice(app, "--format", format, ftk::app::output_format_choices(),
                         "The rows (and --summary) as csv, json (an array of objects) or table")
        ->type_name("FORMAT")
        ->default_str("csv");
    app.add_flag("--quiet", quiet, "No progress lines and no summary on standard error");
    app.footer(columns_footer);
  }

  ftk::MapOptions options(const Eigen::VectorXd& reference, const std::atomic<bool>* stop) const {
    ftk::MapOptions o;
    o.task = common.task;
    o.reference = reference;
    o.tolerance = tolerance;
    o.seed = common.seed;
    o.threads = threads;
    o.warm_start = !no_warm;
    o.warm_ik_starts = warm_starts;
    o.size.limits = common.limits_on();
    o.size.manifolds.ik_starts = ik_starts;
    o.size.manifolds.seed = o.size.locked.seed = o.size.eq7.seed = common.seed;
    o.stop = stop;
    return o;
  }

  /// The region and how the summary names it.
  ftk::Region region(const ftk::DhTable& table, ftk::Task task, const Eigen::VectorXd& reference,
                     std::string& description) const {
    const Eigen::Isometry3d at = ftk::tool_location(table, reference);
    Eigen::Matrix3d R = at.linear();
    if (!orientation_degrees.empty()) {
      const Eigen::VectorXd rpy = ftk::app::parse_degrees("--orientation", orientation_degrees);
      if (rpy.size() != 3)
        throw ftk::app::UsageError("--orientation takes 3 angles ROLL,PITCH,YAW, got " +
                                   std::to_string(rpy.size()));
      R = ftk::xyz_rpy(0, 0, 0, rpy[0], rpy[1], rpy[2]).linear();
    }
    if (!grid_text.empty()) {
      try {
        const ftk::Grid grid = ftk::parse_grid(grid_text);
        description = "grid " + grid_text + " (" + std::to_string(grid.count()) + " locations)";
        return ftk::grid_locations(grid, task, R);
      } catch (const ftk::InvalidArgument& e) {
        throw ftk::app::UsageError(std::string("--grid: ") + e.what());
      }
    }
    if (!locations_path.empty()) {
      ftk::Region r = ftk::read_locations_csv(locations_path, R);
      description = locations_path + " (" + std::to_string(r.size()) + " locations)";
      return r;
    }
    if (sample > 0) {
      description = "the tool locations of " + std::to_string(sample) + " random configurations";
      return ftk::sample_locations(table, sample, common.seed, common.limits_on());
    }
    description = std::to_string(around) + " locations within " + ftk::io::format_double(radius) +
                  " m" +
                  (angle_deg > 0 ? " and " + ftk::io::format_double(angle_deg) + " deg" : "") +
                  " of the tool location at the reference configuration";
    return ftk::around_locations(at, task, around, radius, ftk::deg_to_rad(angle_deg), common.seed);
  }
};

/// A location's row. The figures of an unreachable location are empty: nothing was measured.
CsvRow location_row(std::size_t index, const ftk::LocationResult& r, const ftk::MapResult& map) {
  const bool turned = map.task == ftk::Task::pose || map.task == ftk::Task::orientation;
  const auto figure = [&r](double x) { return r.reachable ? std::optional(x) : std::nullopt; };
  const auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  CsvRow row;
  add(row, "index", std::to_string(index));
  const Eigen::Vector3d p = r.location.translation();
  add(row, "x_m", p.x());
  add(row, "y_m", p.y());
  add(row, "z_m", p.z());
  if (turned) {
    const Eigen::Quaterniond quat = ftk::app::canonical_quaternion(r.location.linear());
    add(row, "qw", quat.w());
    add(row, "qx", quat.x());
    add(row, "qy", quat.y());
    add(row, "qz", quat.z());
  }
  add(row, "reachable", flag(r.reachable));
  add(row, "size_rad", figure(r.size.size));
  add(row, "optimal_size_rad", map.optimal_size);
  add(row, "fraction", figure(r.fraction()));
  add(row, "fault_tolerant", flag(r.fault_tolerant));
  for (int i = 0; i < map.dof; ++i)
    add(row, "range_" + std::to_string(i + 1) + "_rad",
        r.reachable ? std::optional(r.size.ranges[i]) : std::nullopt);
  add(row, "manifolds", r.reachable ? std::to_string(r.size.manifolds) : "");
  add(row, "complete", r.reachable ? flag(r.size.complete) : "");
  add(row, "min_cond", figure(r.size.min_cond));  // empty too where no point was regular
  for (int i = 0; i < map.dof; ++i)
    add(row, "theta_" + std::to_string(i + 1) + "_deg",
        r.reachable ? ftk::io::format_angle_deg(r.q[i]) : "");
  add(row, "limits", map.limits ? "on" : "off");
  const ftk::LocalFaultToleranceResult& local = r.size.local;
  add(row, "rel_manipulability", r.reachable ? local.rel_manipulability : std::nullopt);
  add(row, "rel_manipulability_bound", map.summary.rel_manipulability_bound);
  add(row, "post_failure_sigma_min", r.reachable ? local.post_failure_sigma_min : std::nullopt);
  return row;
}

/// The --summary row: the region's figures (RegionSummary); a share of nothing is empty.
CsvRow summary_row(const ftk::MapResult& map, double tolerance) {
  const ftk::RegionSummary& s = map.summary;
  CsvRow row;
  add(row, "locations", std::to_string(s.locations));
  add(row, "measured", std::to_string(s.measured));
  add(row, "reachable", std::to_string(s.reachable));
  add(row, "reachability", s.reachability);
  add(row, "fault_tolerant", std::to_string(s.fault_tolerant));
  add(row, "fault_tolerant_fraction", s.fault_tolerant_fraction);
  for (int i = 0; i < map.dof; ++i)
    add(row, "joint_" + std::to_string(i + 1) + "_fraction",
        s.joint_fractions.empty() ? std::nullopt : std::optional(s.joint_fractions[i]));
  add(row, "mean_fraction", s.mean_fraction);
  add(row, "worst_index", s.worst >= 0 ? std::to_string(s.worst) : "");
  add(row, "worst_fraction",
      s.worst >= 0 ? std::optional(map.locations[s.worst].fraction()) : std::nullopt);
  add(row, "tolerance", tolerance);
  static constexpr const char* kMeasure[] = {"", "fault_tolerant_length_m",
                                             "fault_tolerant_area_m2", "fault_tolerant_volume_m3"};
  if (s.fault_tolerant_measure && s.cell_dimension > 0)
    add(row, kMeasure[s.cell_dimension], s.fault_tolerant_measure);
  add(row, "rel_manipulability_mean", s.rel_manipulability_mean);
  add(row, "rel_manipulability_min", s.rel_manipulability_min);
  add(row, "rel_manipulability_min_index",
      s.rel_manipulability_min_index >= 0 ? std::to_string(s.rel_manipulability_min_index)
                                          : std::string());
  add(row, "rel_manipulability_bound", s.rel_manipulability_bound);
  return row;
}

/// What a reader of the rows should know about how they were measured.
void warn(const ftk::MapResult& map) {
  if (map.redundancy <= 0)
    std::cerr << "ftk_map: the task is not redundant (n = " << map.dof
              << " <= m = " << map.dof - map.redundancy
              << "): its manifolds are isolated points, so every size is 0\n";
  if (map.interrupted)
    std::cerr << "ftk_map: interrupted: the rows are the locations measured so far ("
              << map.summary.measured << " of " << map.summary.locations << ")\n";
  int cut = 0;
  for (const ftk::LocationResult& r : map.locations) cut += r.reachable && !r.size.complete;
  if (cut > 0)
    std::cerr << "ftk_map: a budget cut the measure short at " << cut
              << " location(s) (complete = 0); their sizes are lower bounds\n";
}

int run(const Cli& cli, const char* argv0) {
  const std::atomic<bool>& stop = ftk::app::install_stop_handler("ftk_map");
  ftk::app::Robot robot = cli.common.load(argv0, "ftk_map");
  for (const char* option : {"--out", "--summary"}) {
    const std::string& path = std::string(option) == "--out" ? cli.out_path : cli.summary_path;
    ftk::app::check_output_path(option, path, robot.file);
    ftk::app::check_output_path(option, path, cli.locations_path, false, "the locations file");
    ftk::app::check_output_writable(option, path);
  }
  const ftk::DhTable& table = robot.table;
  const Eigen::VectorXd reference = cli.common.configuration(cli.q_degrees, table);
  const ftk::Task task = ftk::detail::resolve_task(table, cli.common.task);
  std::string description;
  const ftk::Region region = cli.region(table, task, reference, description);
  cli.common.describe_robot("ftk_map", robot);
  cli.common.warn_unlimited("ftk_map", table);
  ftk::Progress progress;
  ftk::MapOptions options = cli.options(reference, &stop);
  options.progress = &progress;
  ftk::MapResult map;
  {
    const double optimum =
        ftk::JointLimits(ftk::Model<>(table), cli.common.limits_on()).optimum(table.dof());
    ftk::app::Heartbeat heartbeat(!cli.quiet, ftk::app::map_beat("ftk_map", progress, optimum));
    map = ftk::map_region(table, region, options);
  }
  warn(map);
  std::vector<CsvRow> rows;
  for (std::size_t i = 0; i < map.locations.size(); ++i)
    if (map.locations[i].measured) rows.push_back(location_row(i, map.locations[i], map));
  std::string text = ftk::app::format_rows(cli.format, rows, false);
  if (rows.empty() && cli.format == ftk::app::OutputFormat::csv) {  // the header all the same
    const std::string blank = ftk::app::format_csv({location_row(0, ftk::LocationResult(), map)});
    text = blank.substr(0, blank.find('\n') + 1);
  }
  if (!cli.summary_path.empty())
    ftk::app::write_output(
        cli.summary_path,
        ftk::app::format_rows(cli.format, {summary_row(map, cli.tolerance)}, true));
  ftk::app::write_output(cli.out_path, text);
  if (!cli.quiet)
    std::cerr << ftk::app::map_summary("ftk_map", robot, map, description, cli.tolerance);
  return ftk::app::finished_exit_code();
}

constexpr char kAbout[] =
    "Maps fault tolerance over a task region: measures the size of the self-motion manifolds\n"
    "at every location of a grid, a CSV file, a ball around the reference location or the tool\n"
    "locations of random configurations, and writes one row per location (CSV by default,\n"
    "--format; the columns are listed below). The region's figures (the fault-tolerant share of\n"
    "the reachable locations, per joint, the mean fraction, the worst location, a grid's\n"
    "fault-tolerant volume) go to standard error and --summary FILE.";

}  // namespace

int main(int argc, char** argv) {
  return ftk::app::tool_main<Cli>("ftk_map", kAbout, argc, argv, run);
}
