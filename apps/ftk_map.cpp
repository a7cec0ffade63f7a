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
#include <algorithm>
#include <atomic>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "cli.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"
#include "map_rows.hpp"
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
      "     an output path that is an input file, a bad --shard K/N (1 <= K <= N),\n"
      "     --resume without --out or with --format other than csv, --summary that is --out";
  ftk::app::CommonOptions common;
  std::string q_degrees, orientation_degrees, grid_text, locations_path, out_path, summary_path;
  int around = 0, sample = 0;
  double radius = 0, angle_deg = 0, tolerance = 0.01;
  int ik_starts = 32, warm_starts = 8, threads = 1;
  bool no_warm = false, quiet = false, resume = false;
  std::string shard_text;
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
    app.add_option("--shard", shard_text,
                   "Measure only shard K of N: the chunks c of 16 locations (indices 16c .. "
                   "16c+15) with c mod N = K-1; with --out the rows are written as chunks end")
        ->type_name("K/N");
    app.add_flag("--resume", resume,
                 "With --out FILE: keep the rows FILE holds (same '#' metadata and header "
                 "required), measure only the chunks it lacks and append them");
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

  /// The '#' metadata of an --out CSV: the options that determine the rows, and what ftk_merge
  /// needs to recompute the summary (locations, chunk, the limit widths, a grid's cell).
  std::vector<std::pair<std::string, std::string>> metadata(const ftk::DhTable& table,
                                                            const Eigen::VectorXd& reference,
                                                            const ftk::Region& region,
                                                            const ftk::MapOptions& o) const {
    const auto number = [](double x) { return ftk::io::format_double(x); };
    const std::string robot = common.robot_metadata();
    std::string where = !grid_text.empty()        ? "grid " + grid_text
                        : !locations_path.empty() ? "locations " + locations_path
                        : sample > 0              ? "sample " + std::to_string(sample)
                                     : "around " + std::to_string(around) + " radius " +
                                           number(radius) + " angle_deg " + number(angle_deg);
    std::string q, widths;
    const ftk::JointLimits limits(ftk::Model<>(table), common.limits_on());
    for (int i = 0; i < table.dof(); ++i) {
      q += (i ? "," : "") + ftk::io::format_angle_deg(reference[i]);
      widths += (i ? "," : "") + number(limits.width(i));
    }
    return {{"robot", robot},
            {"dof", std::to_string(table.dof())},
            {"task", ftk::to_string(ftk::detail::resolve_task(table, common.task))},
            {"seed", std::to_string(common.seed)},
            {"limits", common.limits_on() ? "on" : "off"},
            {"q_deg", q},
            {"region", where},
            {"orientation_deg", orientation_degrees},
            {"tolerance", number(tolerance)},
            {"ik_starts", std::to_string(ik_starts)},
            {"warm_starts", std::to_string(warm_starts)},
            {"warm", no_warm ? "off" : "on"},
            {"locations", std::to_string(region.size())},
            {"chunk", std::to_string(o.chunk)},
            {"limit_widths_rad", widths},
            {"cell_measure", region.cell_measure ? number(*region.cell_measure) : ""},
            {"cell_dimension", std::to_string(region.cell_dimension)}};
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

/// --shard, --resume: the map of this shard's chunks (ftk/region/map.hpp: a location's row
/// depends only on its chunk), measured a few chunks at a time as regions of their own; with
/// --out (CSV) each batch of whole chunks is appended to the file as it ends, and the chunks the
/// file already holds whole (--resume) are not measured again. The result has the region's
/// every location, measured = false where another shard's (or the file's) it is.
ftk::MapResult map_shard(const ftk::DhTable& table, const ftk::Region& region,
                         ftk::MapOptions options, const ftk::app::Shard& shard, bool csv_out,
                         const std::string& metadata, const Cli& cli,
                         std::optional<ftk::app::CampaignWriter>& writer) {
  const std::size_t count = region.size();
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, options.chunk));
  const std::size_t chunks = (count + chunk - 1) / chunk;
  const auto end_of = [&](std::size_t c) { return std::min(count, (c + 1) * chunk); };
  ftk::MapResult map;
  map.task = ftk::detail::resolve_task(table, options.task);
  map.dof = table.dof();
  map.redundancy = map.dof - ftk::task_dim(map.task);
  map.limits = options.size.limits;
  map.optimal_size = ftk::JointLimits(ftk::Model<>(table), map.limits).optimum(map.dof);
  // The rows carry the bound of the local figures before the summary is made.
  map.summary = ftk::summarize_region({}, map.dof, ftk::Region(), map.dof - map.redundancy);
  map.locations.resize(count);
  if (csv_out)
    writer.emplace(
        cli.out_path, metadata, ftk::app::header_of(location_row(0, ftk::LocationResult(), map)),
        cli.resume,
        [&](long i) {
          return i >= 0 && static_cast<std::size_t>(i) < count && shard.owns(i / chunk);
        },
        [&](std::map<long, std::string>& rows) {  // a chunk counts only when written whole
          for (auto it = rows.begin(); it != rows.end();) {
            const std::size_t c = static_cast<std::size_t>(it->first) / chunk;
            bool whole = true;
            for (std::size_t i = c * chunk; i < end_of(c); ++i) whole = whole && rows.count(i);
            it = whole ? std::next(it) : rows.erase(it);
          }
        });
  std::vector<std::size_t> todo;
  long ours = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    if (!shard.owns(static_cast<long>(c))) continue;
    ours += static_cast<long>(end_of(c) - c * chunk);
    if (!(writer && writer->has(static_cast<long>(c * chunk)))) todo.push_back(c);
  }
  if (writer && cli.resume && !cli.quiet)
    std::cerr << "ftk_map: --resume: " << writer->found() << " row(s) in " << cli.out_path << ", "
              << todo.size() << " chunk(s) of " << chunk << " locations to measure\n";
  ftk::Progress* const watcher = options.progress;
  options.progress = nullptr;
  if (watcher != nullptr) watcher->total.store(ours);
  if (writer && watcher != nullptr) watcher->done.store(static_cast<long>(writer->found()));
  const std::size_t per_batch = static_cast<std::size_t>(std::max(1, 2 * options.threads));
  for (std::size_t b = 0; b < todo.size() && !ftk::app::stop_requested(); b += per_batch) {
    ftk::Region part;
    std::vector<std::size_t> index;  // of part's locations in the region
    for (std::size_t t = b; t < std::min(todo.size(), b + per_batch); ++t)
      for (std::size_t i = todo[t] * chunk; i < end_of(todo[t]); ++i) {
        index.push_back(i);
        part.locations.push_back(region.locations[i]);
        if (!region.configurations.empty()) part.configurations.push_back(region.configurations[i]);
      }
    ftk::MapResult m = ftk::map_region(table, part, options);
    std::vector<std::pair<long, std::string>> lines;
    for (std::size_t j = 0; j < index.size(); ++j) {
      const std::size_t i = index[j];
      const std::size_t c = i / chunk;
      // A chunk cut short by a stop is left out whole: --resume measures it again from its start.
      const std::size_t last = j + (end_of(c) - 1 - i);
      if (!m.locations[last].measured) continue;
      map.locations[i] = std::move(m.locations[j]);
      if (watcher != nullptr) {
        watcher->done.fetch_add(1);
        if (map.locations[i].reachable) watcher->offer_best(map.locations[i].size.size);
      }
      if (writer)
        lines.emplace_back(static_cast<long>(i),
                           ftk::app::line_of(location_row(i, map.locations[i], map)));
    }
    if (writer) writer->append(lines);
    if (m.interrupted) map.interrupted = true;
  }
  if (ftk::app::stop_requested()) map.interrupted = true;
  for (std::size_t i = 0; i < count; ++i) map.locations[i].location = region.locations[i];
  map.summary = ftk::summarize_region(map.locations, map.dof, region, map.dof - map.redundancy);
  return map;
}

int run(const Cli& cli, const char* argv0) {
  const std::atomic<bool>& stop = ftk::app::install_stop_handler("ftk_map");
  if (cli.resume && cli.out_path.empty()) throw ftk::app::UsageError("--resume needs --out FILE");
  if (cli.resume && cli.format != ftk::app::OutputFormat::csv)
    throw ftk::app::UsageError("--resume appends CSV rows: not with --format json or table");
  ftk::app::Robot robot = cli.common.load(argv0, "ftk_map");
  for (const char* option : {"--out", "--summary"}) {
    const std::string& path = std::string(option) == "--out" ? cli.out_path : cli.summary_path;
    ftk::app::check_output_path(option, path, robot.file);
    ftk::app::check_output_path(option, path, cli.locations_path, false, "the locations file");
    ftk::app::check_output_writable(option, path);
  }
  if (!cli.summary_path.empty() && !cli.out_path.empty() &&
      ftk::app::same_file(cli.summary_path, cli.out_path))
    throw ftk::app::UsageError("--summary: " + cli.summary_path + " is also --out " + cli.out_path +
                               "; name two files");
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
  const ftk::app::Shard shard =
      cli.shard_text.empty() ? ftk::app::Shard{} : ftk::app::parse_shard(cli.shard_text);
  const bool campaign = shard.given || cli.resume;
  const bool csv_out = !cli.out_path.empty() && cli.format == ftk::app::OutputFormat::csv;
  const std::string metadata =
      ftk::app::metadata_text("ftk_map", cli.metadata(table, reference, region, options));
  ftk::MapResult map;
  std::optional<ftk::app::CampaignWriter> writer;
  {
    const double optimum =
        ftk::JointLimits(ftk::Model<>(table), cli.common.limits_on()).optimum(table.dof());
    ftk::app::Heartbeat heartbeat(!cli.quiet, ftk::app::map_beat("ftk_map", progress, optimum));
    if (!campaign)
      map = ftk::map_region(table, region, options);
    else
      map = map_shard(table, region, options, shard, csv_out, metadata, cli, writer);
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
        ftk::app::format_rows(cli.format, {ftk::app::summary_row(map, cli.tolerance)}, true));
  if (writer)
    writer->finish();
  else
    ftk::app::write_output(cli.out_path, (csv_out ? metadata : std::string()) + text);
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
