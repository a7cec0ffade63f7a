// ftk_design: designs optimally fault-tolerant variants of a baseline arm (docs/theory.md §3,
// §5). One row per design found (CSV, JSON or a table: --format): how it was found, its size
// at the singular location where its optimal manifold lies, the per-joint ranges, that
// configuration and the DH table.
//
// ftk::design::run (ftk/design/run.hpp) designs; this file maps options to RunOptions and the
// designs to rows and files.
#include <CLI/CLI.hpp>
#include <atomic>
#include <exception>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "campaign.hpp"
#include "cli.hpp"
#include "ftk/design/run.hpp"
#include "ftk/io/urdf_writer.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/version.hpp"
#include "pair_rows.hpp"
#include "progress.hpp"
#include "region_options.hpp"
#include "summary.hpp"
#ifdef FTK_HAVE_NLOPT
#include "ftk/design/nlopt/run.hpp"
#endif

namespace {

using ftk::app::add;
using ftk::app::CsvRow;

/// The columns of the result, for --help and README.md (the names say the unit: radians for the
/// sizes and ranges, as the source's figures are, degrees for angles, metres for lengths).
const std::vector<ftk::app::ColumnDoc> kColumns = {
    {"design", "-", "1..restarts"},
    {"seed", "-", "the seed of this restart (from --seed and the restart)"},
    {"backend", "-", "coordinate or nlopt:ALG"},
    {"status", "-", "optimal, budget, no-improvement, interrupted, failed or not-redundant"},
    {"size_rad", "rad", "the design's size, as ftk_analyze measures the written design"},
    {"optimal_size_rad", "rad", "its optimum: n*2*pi, or the sum of the limit widths (--limits)"},
    {"fraction", "-", "size_rad / optimal_size_rad"},
    {"evaluations", "-", "size evaluations of the restart"},
    {"time_s", "s", "wall time of the restart"},
    {"min_cond", "-", "smallest condition number met on its manifolds"},
    {"size_locked_rad", "rad", "the locked-joint measure (empty where not taken)"},
    {"size_eq7_rad", "rad", "the eq. 7 estimate (redundancy >= 2)"},
    {"range_i_rad", "rad", "joint i's range: the part of its circle the manifolds cover"},
    {"theta_i_deg", "deg", "the singular configuration measured"},
    {"alpha_i_deg", "deg", "DH twist of joint i"},
    {"a_i_m", "m", "DH length of joint i"},
    {"d_i_m", "m", "DH offset of joint i"},
    {"limits", "-", "on with --limits, or --urdf without --no-limits; else off"},
    {"objective", "-",
     "with a region (--around, --grid, --locations) or --failures 2: point, region, region-ft, "
     "two-failures"},
    {"objective_value", "-",
     "what the design maximized: the size [rad] (r >= 2: the --measure figure), the region's "
     "figure, or the two-failure size on the --search-pair-step grid"},
    {"region_locations, region_reachable", "-", "the region's locations, reachable ones"},
    {"region_fault_tolerant_fraction", "-", "fault-tolerant share of the reachable locations"},
    {"region_mean_fraction", "-", "mean size / optimum over the reachable locations"},
    {"pair_i_j", "-",
     "--failures 2: share of (theta_i, theta_j) locked pairs still reaching, on the --pair-step "
     "grid (i < j)"},
    {"pair_mean", "-", "--failures 2: their mean, the design's two-failure size"},
    {"pair_worst, pair_worst_pair", "-", "--failures 2: the smallest pair_i_j and its joints"},
    {"pair_step_deg", "deg", "--failures 2: grid step of the locked angles (--pair-step)"},
    {"pair_status", "-", "--failures 2: complete, budget, interrupted, no_solution"},
};

/// The columns of --history. The value is what the designer maximizes: the size (eq. 7's
/// estimate for redundancy >= 2 with --measure eq7), named once here.
constexpr const char* kHistoryValue = "size_rad";
constexpr const char* kHistoryBest = "best_size_rad";
const std::vector<ftk::app::ColumnDoc> kHistoryColumns = {
    {"design", "-", "1..restarts, as in the result"},
    {"evaluation", "-", "1..evaluations of that design's restart, in the order made"},
    {kHistoryValue, "rad",
     "the objective measured (the size; --measure eq7: the eq. 7 estimate); empty: no "
     "singularity reached"},
    {kHistoryBest, "rad", "the best objective of the restart after it; empty: none yet"},
    {"objective_value, best_objective_value", "-",
     "instead of those two with --objective region or region-ft, or --failures 2: the region's "
     "figure, or the two-failure size on the --search-pair-step grid"},
};

/// The --help footer: the columns of the result and of --history.
std::string columns_footer() {
  return ftk::app::columns_help(
             "Columns (one row per design; CSV header = JSON keys; i = 1..n; empty / null: not "
             "computed):",
             kColumns) +
         ftk::app::columns_help("Columns of --history FILE (CSV, one row per evaluation):",
                                kHistoryColumns);
}

/// --history: every evaluation of every design's restart, in design order (docs/theory.md
/// §3.7, "History").
std::string format_history(const std::vector<ftk::design::BatchDesign>& designs,
                           ftk::design::Objective objective) {
  const bool point = objective == ftk::design::Objective::point;
  std::string s = std::string("design,evaluation,") + (point ? kHistoryValue : "objective_value") +
                  "," + (point ? kHistoryBest : "best_objective_value") + "\n";
  const auto cell = [](const std::optional<double>& x) {
    return x ? ftk::app::number_cell(*x) : std::string();
  };
  for (const ftk::design::BatchDesign& d : designs) {
    const std::string design = std::to_string(d.restart + 1) + ",";
    for (const ftk::design::HistoryEntry& h : d.result.history)
      s += design + std::to_string(h.evaluation) + "," + cell(h.value) + "," + cell(h.best) + "\n";
  }
  return s;
}

/// The --backend names: coordinate, then the NLopt algorithms of this build, in that order.
std::vector<std::pair<std::string, int>> backend_choices() {
  std::vector<std::pair<std::string, int>> choices{{"coordinate", 0}};
#ifdef FTK_HAVE_NLOPT
  for (ftk::design::NloptAlgorithm a : ftk::design::kAllNloptAlgorithms)
    choices.emplace_back(std::string("nlopt:") + ftk::design::to_string(a),
                         static_cast<int>(choices.size()));
#endif
  return choices;
}

/// The command line of ftk_design.
struct Cli {
  static constexpr const char* kUsageErrors =
      "bad option, no --dh or --urdf, bad --task, --free/--fix\n"
      "     that leave nothing to change, --restart beyond --restarts, --convention with\n"
      "     --urdf, --limits with --no-limits, an output path that is the input file\n"
      "     (or --history that is --out), a region objective without a region, a bad\n"
      "     --grid or --orientation, a bad --shard K/N (1 <= K <= N), --resume without\n"
      "     --out or with --format other than csv, --shard/--resume with --restart or --out-dir,\n"
      "     --failures 2 with a region objective";
  ftk::app::CommonOptions common;
  std::string out_path, out_dir, history_path, shard_text;
  bool resume = false;
  int backend = -1;  ///< index into backend_choices(); -1: default_backend()
  std::vector<std::string> free{"a", "d", "alpha"}, fix;
  ftk::SizeMethod measure = ftk::SizeMethod::eq7;
  int restarts = 1, threads = 1, max_sweeps = 400, ik_starts = 16;
  int restart = 0;  ///< --restart K: only restart K (1-based); 0 = all of --restarts
  long max_evaluations = 20000;
  double time_limit = 0, max_length = 2.0, tolerance = 1e-3, beta = 0.2, snap = 1e-9;
  int failures = 1;
  double pair_step_deg = 5.0, search_pair_step_deg = 15.0;
  bool quiet = false;
  ftk::app::OutputFormat format = ftk::app::OutputFormat::csv;
  ftk::app::DesignRegionOptions region;

  void add_options(CLI::App& app) {
    common.add_robot(app, "Baseline robot");
    common.add_run(app, "Seed of every random choice; restart k uses a seed derived from it and k",
                   " in the measure: the optimum is the sum of the limit widths (with --urdf "
                   "the default; ftk_analyze applies limits only with --limits)");
    common.add_no_limits(app);
    restarts_option = ftk::app::add_checked(app, "--restarts", restarts, "Independent seeded runs",
                                            CLI::Range(1, 100000));
    app.add_option("--restart", restart,
                   "Run only restart K of the batch (same --seed): its row, design column K, "
                   "is the one a run of K or more restarts prints for design K")
        ->check(CLI::Range(1, 100000))
        ->type_name("K");
    ftk::app::add_checked(app, "--threads", threads,
                          "Worker threads for the restarts (the CSV does not depend on it)",
                          CLI::Range(1, 1024));
    ftk::app::add_checked(app, "--time-limit", time_limit,
                          "Seconds per restart; 0 = none (a cut run depends on timing)",
                          CLI::NonNegativeNumber);
    ftk::app::add_checked(app, "--max-evaluations", max_evaluations, "Size evaluations per restart",
                          CLI::PositiveNumber);
    ftk::app::add_checked(app, "--max-sweeps", max_sweeps, "Sweeps over the parameters per restart",
                          CLI::PositiveNumber);
    ftk::app::add_checked(app, "--tolerance", tolerance,
                          "Optimal when size >= (1 - tolerance) * n * 2pi", CLI::Range(0.0, 0.5));
    ftk::app::add_checked(app, "--beta", beta, "Initial relative step of the coordinate ascent",
                          CLI::Range(1e-6, 10.0));
    ftk::app::add_checked(app, "--max-length", max_length, "Upper bound on |a_i| and |d_i| [m]",
                          CLI::PositiveNumber);
    ftk::app::add_list(app, "--free", free, "Which kinds of parameter may change: any of a,d,alpha")
        ->check(CLI::IsMember({"a", "d", "alpha"}))
        ->capture_default_str();
    ftk::app::add_list(app, "--fix", fix, "Parameters kept fixed, e.g. alpha_1,d_4");
    ftk::app::add_choice(
        app, "--measure", measure,
        std::vector<std::pair<std::string, ftk::SizeMethod>>{{"eq7", ftk::SizeMethod::eq7},
                                                             {"locked", ftk::SizeMethod::locked},
                                                             {"union", ftk::SizeMethod::standard}},
        "Objective for redundancy >= 2: eq7 (fast lower bound), locked, or union "
        "(both, as ftk_analyze reports the size)")
        ->capture_default_str();
    ftk::app::add_checked(
        app, "--ik-starts", ik_starts,
        "Random IK starts looking for more manifolds per evaluation (redundancy 1)",
        CLI::Range(0, 100000));
    ftk::app::add_checked(app, "--snap", snap,
                          "Grid of the written design's a, d [m] and alpha [deg], applied before "
                          "its final measure so that the table prints short and is what was "
                          "measured; 0 = full precision",
                          CLI::NonNegativeNumber);
    add_backend_option(app);
    region.add_options(app);
    ftk::app::add_checked(app, "--failures", failures,
                          "1: design for one locked joint (the source's objective, default); 2: "
                          "maximize the two-failure size at the singular location (columns "
                          "pair_*; redundancy >= 2)",
                          CLI::Range(1, 2));
    ftk::app::add_checked(app, "--pair-step", pair_step_deg,
                          "--failures 2: grid step of the locked angles in the final design's "
                          "measure, as ftk_analyze --failures 2 --pair-step [deg]",
                          CLI::Range(0.25, 45.0));
    ftk::app::add_checked(app, "--search-pair-step", search_pair_step_deg,
                          "--failures 2: the grid step of every evaluation during the search "
                          "[deg] (coarse: a measure costs (360/step)^2 IK solves per pair)",
                          CLI::Range(0.25, 45.0));
    app.add_option("--out", out_path,
                   "Write the result here (atomically) instead of standard output")
        ->type_name("FILE");
    app.add_option("--history", history_path,
                   "Write every evaluation's objective and the best so far as CSV (columns "
                   "below; atomically): the convergence of each design")
        ->type_name("FILE");
    app.add_option("--out-dir", out_dir,
                   "Also write each design as design_K.csv and design_K.urdf here")
        ->type_name("DIR");
    ftk::app::add_choice(app, "--format", format, ftk::app::output_format_choices(),
                         "The result as csv (a header line, one row per design), json (an "
                         "array of objects, the columns as keys) or table (aligned columns; a "
                         "single design as one 'column  value' line each)")
        ->type_name("FORMAT")
        ->default_str("csv");
    app.add_flag("--quiet", quiet,
                 "No progress lines and no summary on standard error (warnings stay)");
    app.add_option("--shard", shard_text,
                   "Run only shard K of N: the restarts i (from 0) with i mod N = K-1, every "
                   "one kept (ftk_merge drops near-duplicates as a single run does); with --out "
                   "the rows are written as they finish")
        ->type_name("K/N");
    app.add_flag("--resume", resume,
                 "With --out FILE: keep the rows FILE holds (same '#' metadata and header "
                 "required), run only the restarts it lacks and append them");
    app.footer(columns_footer);
  }

  void add_backend_option(CLI::App& app) {
    CLI::Option* option = ftk::app::add_choice(
        app, "--backend", backend, backend_choices(),
        "coordinate (Algorithm 1) or nlopt:bobyqa|cobyla|neldermead|sbplx|direct|crs2 "
        "(default: coordinate for redundancy 1; nlopt:neldermead for redundancy >= 2 where "
        "this ftk_design has NLopt, else coordinate)");
#ifndef FTK_HAVE_NLOPT
    // Added last, so it runs before the membership check.
    option->transform(CLI::Validator(
        [](std::string& name) {
          return std::string(
              name.rfind("nlopt:", 0) == 0 ? "this ftk_design was built without NLopt" : "");
        },
        ""));
#endif
    static_cast<void>(option);
  }

  CLI::Option* restarts_option = nullptr;

  /// --backend, else by redundancy r: Nelder–Mead for r ≥ 2 where this build has NLopt (it
  /// reaches the optimum in far fewer evaluations there; README.md, "Benchmarks"), else the
  /// coordinate ascent.
  int backend_index(int redundancy) const {
    if (backend >= 0) return backend;
#ifdef FTK_HAVE_NLOPT
    if (redundancy >= 2)
      for (std::size_t i = 1; i < std::size(ftk::design::kAllNloptAlgorithms) + 1; ++i)
        if (ftk::design::kAllNloptAlgorithms[i - 1] == ftk::design::NloptAlgorithm::neldermead)
          return static_cast<int>(i);
#endif
    static_cast<void>(redundancy);
    return 0;
  }
  std::string backend_name(int redundancy) const {
    return backend_choices()[backend_index(redundancy)].first;
  }
  static int redundancy(const ftk::DhTable& table, std::optional<ftk::Task> task) {
    return table.dof() - ftk::task_dim(ftk::detail::resolve_task(table, task));
  }

  /// The entries --free and --fix leave free, lengths up to --max-length.
  ftk::design::DesignSpace space(int dof) const {
    ftk::design::DesignSpace s(dof, max_length);
    const auto has = [&](const char* kind) {
      for (const std::string& k : free)
        if (k == kind) return true;
      return false;
    };
    s.set_free_kinds(has("a"), has("d"), has("alpha"));
    try {
      for (const std::string& f : fix) s.fix(f);
    } catch (const ftk::InvalidArgument& e) {
      throw ftk::app::UsageError(std::string("--fix: ") + e.what());
    }
    if (s.free_count() == 0)
      throw ftk::app::UsageError("--free/--fix leave no parameter to change");
    return s;
  }

  /// The '#' metadata of an --out CSV: the options that determine the rows.
  std::vector<std::pair<std::string, std::string>> metadata(const ftk::DhTable& table) const {
    const auto join = [](const std::vector<std::string>& items) {
      std::string s;
      for (const std::string& i : items) s += (s.empty() ? "" : ",") + i;
      return s;
    };
    const auto number = [](double x) { return ftk::io::format_double(x); };
    static constexpr const char* kMeasure[] = {"union", "locked", "eq7"};
    const std::string robot = common.robot_metadata();
    return {{"robot", robot},
            {"dof", std::to_string(table.dof())},
            {"task", ftk::to_string(ftk::detail::resolve_task(table, common.task))},
            {"seed", std::to_string(common.seed)},
            {"limits", common.limits_on() ? "on" : "off"},
            {"restarts", std::to_string(restarts)},
            {"restart", std::to_string(restart)},
            {"backend", backend_name(redundancy(table, common.task))},
            {"time_limit_s", number(time_limit)},
            {"max_evaluations", std::to_string(max_evaluations)},
            {"max_sweeps", std::to_string(max_sweeps)},
            {"tolerance", number(tolerance)},
            {"beta", number(beta)},
            {"max_length_m", number(max_length)},
            {"free", join(free)},
            {"fix", join(fix)},
            {"measure", kMeasure[measure == ftk::SizeMethod::standard ? 0
                                 : measure == ftk::SizeMethod::locked ? 1
                                                                      : 2]},
            {"ik_starts", std::to_string(ik_starts)},
            {"snap", number(snap)},
            {"objective", ftk::design::to_string(region.objective)},
            {"around", std::to_string(region.around)},
            {"radius_m", number(region.radius)},
            {"angle_deg", number(region.angle_deg)},
            {"grid", region.grid_text},
            {"locations", region.locations_path},
            {"orientation_deg", region.orientation_degrees},
            {"region_tolerance", number(region.tolerance)},
            {"failures", std::to_string(failures)},
            {"pair_step_deg", number(pair_step_deg)},
            {"search_pair_step_deg", number(search_pair_step_deg)}};
  }

  /// What the designs maximize.
  ftk::design::Objective objective() const {
    return failures == 2 ? ftk::design::Objective::two_failures : region.objective;
  }

  ftk::design::RunOptions run_options(const ftk::DhTable& table,
                                      const std::atomic<bool>* stop) const {
    ftk::design::RunOptions r;
    r.task = common.task;
    r.space = space(table.dof());
    ftk::design::DesignOptions& o = r.design;
    o.seed = common.seed;
    o.time_limit = time_limit;
    o.max_evaluations = max_evaluations;
    o.max_sweeps = max_sweeps;
    o.tolerance = tolerance;
    o.beta_initial = beta;
    o.snap = snap;
    o.measure.method = measure;
    o.measure.manifolds.ik_starts = ik_starts;
    o.measure.manifolds.seed = common.seed;
    o.measure.limits = common.limits_on();
    o.region = region.objective_for(table, ftk::detail::resolve_task(table, common.task),
                                    table.configuration(), common);
    if (failures == 2 && region.objective != ftk::design::Objective::point)
      throw ftk::app::UsageError(
          "--failures 2 maximizes the two-failure size: not with --objective " +
          std::string(ftk::design::to_string(region.objective)));
    o.two_failures.on = failures == 2;
    o.two_failures.search.step = ftk::deg_to_rad(search_pair_step_deg);
    o.two_failures.search.seed = common.seed;
    o.two_failures.final_step = ftk::deg_to_rad(pair_step_deg);
    o.stop = stop;
    o.record_history = !history_path.empty();
    if (restart > 0 && restarts_option->count() > 0 && restart > restarts)
      throw ftk::app::UsageError("--restart " + std::to_string(restart) + " is beyond --restarts " +
                                 std::to_string(restarts));
    r.batch.restarts = restart > 0 ? 1 : restarts;
    r.batch.first = restart > 0 ? restart - 1 : 0;
    r.batch.threads = threads;
#ifdef FTK_HAVE_NLOPT
    if (const int b = backend_index(redundancy(table, common.task)); b > 0)
      r.backend = ftk::design::nlopt_backend(ftk::design::kAllNloptAlgorithms[b - 1]);
#endif
    return r;
  }
};

/// One design's row: how it was found (design K is restart K), its size, ranges, singular
/// configuration and table. A run that measured no design (failed, or stopped during its first
/// measure) has empty figures.
CsvRow design_row(const ftk::design::BatchDesign& design, int n, const std::string& backend,
                  const Cli& cli) {
  const ftk::design::DesignResult& r = design.result;
  const auto figure = [&r](double x) { return r.measured ? std::optional(x) : std::nullopt; };
  CsvRow row;
  add(row, "design", std::to_string(design.restart + 1));
  add(row, "seed", std::to_string(design.seed));
  add(row, "backend", backend);
  add(row, "status", ftk::design::to_string(r.status));
  add(row, "size_rad", figure(r.size));
  add(row, "optimal_size_rad", r.optimal_size);
  add(row, "fraction", figure(r.fraction()));
  add(row, "evaluations", std::to_string(r.evaluations));
  add(row, "time_s", r.seconds);
  add(row, "min_cond", figure(r.report.min_cond));
  add(row, "size_locked_rad", r.report.size_locked);
  add(row, "size_eq7_rad", r.report.size_eq7);
  for (int i = 0; i < n; ++i)
    add(row, "range_" + std::to_string(i + 1) + "_rad",
        r.report.ranges.size() > i ? figure(r.report.ranges[i]) : std::nullopt);
  // No table (status not-redundant): empty cells, not the zeros of a default row.
  const bool table = r.table.dof() == n;
  const auto angle = [&](double rad) { return table ? ftk::io::format_angle_deg(rad) : ""; };
  const auto length = [&](double m) { return table ? std::optional(m) : std::nullopt; };
  const auto dh = [&](int i) { return table ? r.table.rows[i] : ftk::DhRow{}; };
  for (int i = 0; i < n; ++i)
    add(row, "theta_" + std::to_string(i + 1) + "_deg", angle(dh(i).theta));
  for (int i = 0; i < n; ++i) {
    const std::string j = std::to_string(i + 1);
    add(row, "alpha_" + j + "_deg", angle(dh(i).alpha));
    add(row, "a_" + j + "_m", length(dh(i).a));
    add(row, "d_" + j + "_m", length(dh(i).d));
  }
  add(row, "limits", cli.common.limits_on() ? "on" : "off");
  if (cli.region.given() || cli.failures == 2) {
    add(row, "objective", ftk::design::to_string(cli.objective()));
    add(row, "objective_value", figure(r.objective));
  }
  if (cli.region.given()) {
    const std::optional<ftk::RegionSummary>& s = r.region;
    add(row, "region_locations", s ? std::to_string(s->locations) : "");
    add(row, "region_reachable", s ? std::to_string(s->reachable) : "");
    add(row, "region_fault_tolerant_fraction", s ? s->fault_tolerant_fraction : std::nullopt);
    add(row, "region_mean_fraction", s ? s->mean_fraction : std::nullopt);
  }
  if (cli.failures == 2) ftk::app::add_pair_columns(row, r.pairs ? &*r.pairs : nullptr, n);
  return row;
}

void write_designs_into(const std::string& dir,
                        const std::vector<ftk::design::BatchDesign>& designs,
                        const ftk::app::Robot& robot) {
  for (const ftk::design::BatchDesign& design : designs) {
    const ftk::design::DesignResult& r = design.result;
    if (r.table.dof() == 0) continue;
    const std::string number = std::to_string(design.restart + 1);
    const std::string name = "design_" + number;
    const std::string note = "ftk_design " FTK_VERSION_STRING " from " + robot.description +
                             ", design " + number + " (" + ftk::design::to_string(r.status) +
                             "), size " + ftk::io::format_double(r.size) + " of " +
                             ftk::io::format_double(r.optimal_size) +
                             "; theta_deg is the singular configuration measured";
    ftk::io::write_file_atomically(dir + "/" + name + ".csv",
                                   ftk::io::format_dh_csv(r.table, note));
    ftk::io::write_urdf(dir + "/" + name + ".urdf", r.table, name);
  }
}

/// --out-dir: each design as design_K.csv (its DH table, theta the configuration measured) and
/// design_K.urdf, written into a staging directory beside `dir` that then takes its place
/// (io::StagedDirectory): all the files or, when any cannot be written, none.
void write_design_files(const std::string& dir,
                        const std::vector<ftk::design::BatchDesign>& designs,
                        const ftk::app::Robot& robot) {
  try {
    ftk::io::StagedDirectory staged(dir);
    write_designs_into(staged.path(), designs, robot);
    staged.commit();
  } catch (const ftk::ParseError& e) {
    throw ftk::app::OutputError(e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    throw ftk::app::OutputError(e.what());
  }
}

int run(const Cli& cli, const char* argv0) {
  const std::atomic<bool>& stop = ftk::app::install_stop_handler("ftk_design");
  const ftk::app::Shard shard =
      cli.shard_text.empty() ? ftk::app::Shard{} : ftk::app::parse_shard(cli.shard_text);
  const bool campaign = shard.given || cli.resume;
  if (cli.resume && cli.out_path.empty()) throw ftk::app::UsageError("--resume needs --out FILE");
  if (cli.resume && cli.format != ftk::app::OutputFormat::csv)
    throw ftk::app::UsageError("--resume appends CSV rows: not with --format json or table");
  if (campaign && cli.restart > 0)
    throw ftk::app::UsageError("--restart is one restart: not with --shard or --resume");
  if (campaign && !cli.out_dir.empty())
    throw ftk::app::UsageError("--out-dir is not written by --shard or --resume runs");
  ftk::app::Robot robot = cli.common.load(argv0, "ftk_design");
  ftk::app::check_output_path("--out", cli.out_path, robot.file);
  ftk::app::check_output_path("--out-dir", cli.out_dir, robot.file, true);
  ftk::app::check_output_writable("--out", cli.out_path);
  ftk::app::check_output_writable("--out-dir", cli.out_dir, true);
  ftk::app::check_output_path("--history", cli.history_path, robot.file);
  if (!cli.history_path.empty() && !cli.out_path.empty() &&
      ftk::app::same_file(cli.history_path, cli.out_path))
    throw ftk::app::UsageError("--history: " + cli.history_path + " is also --out " + cli.out_path +
                               "; name two files");
  ftk::app::check_output_writable("--history", cli.history_path);
  ftk::DhTable& table = robot.table;
  if (!ftk::Model<>(table).all_revolute())
    throw ftk::InvalidArgument(robot.file + ": ftk_design needs revolute joints only");
  ftk::design::RunOptions options = cli.run_options(table, &stop);
  cli.common.describe_robot("ftk_design", robot);  // even with --quiet: which chain, limits
  cli.common.warn_unlimited("ftk_design", table);
  const ftk::Task task = ftk::detail::resolve_task(table, cli.common.task);
  if (table.dof() <= ftk::task_dim(task))
    std::cerr << "ftk_design: the task is not redundant (n = " << table.dof()
              << " <= m = " << ftk::task_dim(task)
              << "): its manifolds are isolated points, so there is nothing to design (status "
                 "not-redundant, exit code 6)\n";
  else if (cli.failures == 2 && table.dof() - ftk::task_dim(task) < 2)
    std::cerr << "ftk_design: --failures 2: redundancy " << table.dof() - ftk::task_dim(task)
              << " < 2 (n = " << table.dof() << ", m = " << ftk::task_dim(task)
              << "): two locked joints leave fewer joints than the task needs, so the "
                 "two-failure size of every design is 0 by definition and there is nothing to "
                 "design (status not-redundant, exit code 6)\n";
  ftk::Progress progress;
  options.design.progress = &progress;
  const std::string backend = cli.backend_name(Cli::redundancy(table, cli.common.task));
  const bool csv_out = !cli.out_path.empty() && cli.format == ftk::app::OutputFormat::csv;
  const std::string metadata = ftk::app::metadata_text("ftk_design", cli.metadata(table));
  // --shard, --resume: the restarts of this shard that the --out file lacks, written as they end.
  std::optional<ftk::app::CampaignWriter> writer;
  std::exception_ptr write_error;
  bool nothing_to_run = false;
  if (campaign) {
    const int restarts = cli.restarts;
    if (csv_out)
      writer.emplace(
          cli.out_path, metadata,
          ftk::app::header_of(design_row(ftk::design::BatchDesign(), table.dof(), backend, cli)),
          cli.resume, [&](long d) { return d >= 1 && d <= restarts && shard.owns(d - 1); },
          [](auto&) {});
    std::vector<int>& indices = options.batch.indices;
    for (int i = 0; i < restarts; ++i)
      if (shard.owns(i) && !(writer && writer->has(i + 1))) indices.push_back(i);
    options.batch.keep_duplicates = true;
    nothing_to_run = indices.empty();
    if (writer && !cli.quiet && cli.resume)
      std::cerr << "ftk_design: --resume: " << writer->found() << " row(s) in " << cli.out_path
                << ", " << indices.size() << " restart(s) to run\n";
    if (writer)
      options.batch.on_result = [&](const ftk::design::BatchDesign& d) {
        if (d.result.status == ftk::design::DesignStatus::interrupted || write_error) return;
        try {
          writer->append(
              {{d.restart + 1, ftk::app::line_of(design_row(d, table.dof(), backend, cli))}});
        } catch (...) {
          write_error = std::current_exception();
        }
      };
  }
  std::vector<ftk::design::BatchDesign> designs;
  if (!nothing_to_run) {
    const double optimum =
        ftk::JointLimits(ftk::Model<>(table), cli.common.limits_on()).optimum(table.dof());
    const ftk::design::Objective kind = cli.objective();
    ftk::app::Heartbeat heartbeat(
        !cli.quiet,
        ftk::app::design_beat("ftk_design", progress, optimum, cli.time_limit, cli.threads,
                              kind == ftk::design::Objective::point ? nullptr : to_string(kind)));
    designs = ftk::design::run(table, options);
  }

  if (write_error) std::rethrow_exception(write_error);
  std::vector<CsvRow> rows;
  for (const ftk::design::BatchDesign& design : designs)
    if (!campaign || design.result.status != ftk::design::DesignStatus::interrupted)
      rows.push_back(design_row(design, table.dof(), backend, cli));
  if (!cli.out_dir.empty()) write_design_files(cli.out_dir, designs, robot);
  if (!cli.history_path.empty())
    ftk::app::write_output(cli.history_path, format_history(designs, cli.objective()));
  if (writer)
    writer->finish();
  else
    ftk::app::write_output(cli.out_path, (csv_out ? metadata : std::string()) +
                                             ftk::app::format_rows(cli.format, rows, false));
  if (!cli.quiet)
    std::cerr << ftk::app::design_summary("ftk_design", robot,
                                          ftk::detail::resolve_task(table, cli.common.task),
                                          designs, progress, cli.common.limits_on());
  if (!designs.empty() && designs[0].result.status == ftk::design::DesignStatus::not_redundant)
    return ftk::app::kExitNotRedundant;
  return ftk::app::finished_exit_code();
}

constexpr char kAbout[] =
    "Designs optimally fault-tolerant variants of a baseline arm: drives it to a singular\n"
    "configuration, measures the size of the self-motion manifolds there and changes the DH\n"
    "parameters a, d, alpha until every joint's range spans 2*pi (size n*2*pi). Writes one row\n"
    "per design (CSV by default, --format; the columns are listed below).";

}  // namespace

int main(int argc, char** argv) {
  return ftk::app::tool_main<Cli>("ftk_design", kAbout, argc, argv, run);
}
