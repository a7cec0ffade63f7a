// ftk_merge: joins the shards of an ftk_design campaign or an ftk_map region map (--shard K/N,
// docs/theory.md §5) into the file a single process writes: the shards must carry the same '#'
// metadata and header, every index must be there exactly once; the rows are sorted by index,
// near-duplicate designs dropped as a single ftk_design run drops them, and for a map the
// region's summary recomputed (--summary FILE). The output is written atomically.
#include "ftk/version.hpp"  // before cli.hpp: its tool_main names the version
//
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "cli.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/math.hpp"
#include "ftk/region/map.hpp"
#include "map_rows.hpp"

namespace {

using ftk::app::CampaignFile;

struct Cli {
  static constexpr const char* kUsageErrors =
      "bad option, no OUT or no shard, --summary for an ftk_design campaign, OUT that is one\n"
      "     of the shards";
  std::string out_path, summary_path;
  std::vector<std::string> shards;
  bool quiet = false;

  void add_options(CLI::App& app) {
    app.add_option("OUT", out_path, "The merged CSV (written atomically)")->required();
    app.add_option("SHARD", shards, "The shards' --out files (any order)")->required();
    app.add_option("--summary", summary_path,
                   "ftk_map shards: also write the region's figures, recomputed from the merged "
                   "rows, here (the row ftk_map --summary writes)")
        ->type_name("FILE");
    app.add_flag("--quiet", quiet, "No summary line on standard error");
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t at = 0;
  for (;;) {
    const std::size_t comma = line.find(',', at);
    cells.push_back(line.substr(at, comma - at));
    if (comma == std::string::npos) return cells;
    at = comma + 1;
  }
}

/// "3, 7-9, 12": the indices as ranges.
std::string ranges(const std::vector<long>& indices) {
  std::string s;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    s += (s.empty() ? "" : ", ") + std::to_string(indices[i]) +
         (j > i ? "-" + std::to_string(indices[j]) : "");
    i = j + 1;
  }
  return s;
}

/// The rows' cells by column name, with the file and line for messages.
struct Table {
  std::vector<std::string> columns;
  int column(const std::string& name, const CampaignFile& file) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return static_cast<int>(c);
    throw ftk::ParseError(file.path, file.header_line, 0, "no column " + name);
  }
};

struct Found {
  const CampaignFile* file;
  const CampaignFile::Row* row;
};

double number(const std::string& cell, const Found& f, const std::string& what) {
  const std::optional<double> x = ftk::io::parse_double(cell);
  if (!x)
    throw ftk::ParseError(f.file->path, f.row->line, 0, what + " '" + cell + "' is not a number");
  return *x;
}

std::optional<long> metadata_long(const CampaignFile& file, const std::string& key) {
  const std::optional<std::string> v = file.value(key);
  if (!v || v->empty() || v->find_first_not_of("0123456789") != std::string::npos)
    throw ftk::ParseError(file.path, 0, 0, "no '# " + key + ": N' line");
  return std::stol(*v);
}

/// ftk_design rows that a single run keeps: a design is dropped when an earlier kept one has the
/// same status and every a, d, alpha within 1e-3 (ftk::design::same_design, BatchOptions).
std::vector<Found> drop_duplicates(const std::vector<Found>& rows, const Table& t, int dof) {
  const CampaignFile& file = *rows.front().file;
  const int status = t.column("status", file);
  struct Design {
    std::string status;
    std::vector<double> a, d, alpha;  // empty: no table (not-redundant)
  };
  std::vector<Design> kept;
  std::vector<Found> out;
  for (const Found& f : rows) {
    const std::vector<std::string> cells = split(f.row->text);
    if (cells.size() != t.columns.size())
      throw ftk::ParseError(f.file->path, f.row->line, 0,
                            std::to_string(cells.size()) + " cells for " +
                                std::to_string(t.columns.size()) + " columns");
    Design d;
    d.status = cells[status];
    if (!cells[t.column("a_1_m", file)].empty())
      for (int i = 1; i <= dof; ++i) {
        const std::string j = std::to_string(i);
        d.a.push_back(number(cells[t.column("a_" + j + "_m", file)], f, "a_" + j + "_m"));
        d.d.push_back(number(cells[t.column("d_" + j + "_m", file)], f, "d_" + j + "_m"));
        d.alpha.push_back(ftk::deg_to_rad(
            number(cells[t.column("alpha_" + j + "_deg", file)], f, "alpha_" + j + "_deg")));
      }
    constexpr double kTolerance = 1e-3;  // BatchOptions::duplicate_tolerance
    bool dup = false;
    for (const Design& u : kept) {
      if (u.status != d.status || u.a.size() != d.a.size()) continue;
      bool same = true;
      for (std::size_t i = 0; i < d.a.size(); ++i)
        same = same && std::abs(u.a[i] - d.a[i]) <= kTolerance &&
               std::abs(u.d[i] - d.d[i]) <= kTolerance &&
               std::abs(ftk::angle_diff(u.alpha[i], d.alpha[i])) <= kTolerance;
      dup = dup || same;
    }
    if (dup) continue;
    kept.push_back(std::move(d));
    out.push_back(f);
  }
  return out;
}

/// The region's figures from the merged rows of an ftk_map region, as ftk_map computes them
/// (ftk::summarize_region): a location is fault tolerant for joint j where its range is at least
/// (1 - tolerance) times the joint's limit width (the '# limit_widths_rad' line).
ftk::MapResult summarize(const std::vector<Found>& rows, const Table& t, const CampaignFile& file,
                         long locations, int dof, double& tolerance) {
  const auto meta_number = [&](const std::string& key) -> std::optional<double> {
    const std::optional<std::string> v = file.value(key);
    if (!v) throw ftk::ParseError(file.path, 0, 0, "no '# " + key + ":' line");
    if (v->empty()) return std::nullopt;
    const std::optional<double> x = ftk::io::parse_double(*v);
    if (!x) throw ftk::ParseError(file.path, 0, 0, "'# " + key + ": " + *v + "' is not a number");
    return x;
  };
  tolerance = *meta_number("tolerance");
  std::vector<double> widths;
  for (const std::string& w : split(file.value("limit_widths_rad").value_or(""))) {
    const std::optional<double> x = ftk::io::parse_double(w);
    if (!x) throw ftk::ParseError(file.path, 0, 0, "a bad '# limit_widths_rad:' line");
    widths.push_back(*x);
  }
  if (static_cast<int>(widths.size()) != dof)
    throw ftk::ParseError(file.path, 0, 0, "'# limit_widths_rad:' does not have dof widths");
  ftk::MapResult map;
  map.dof = dof;
  map.locations.resize(static_cast<std::size_t>(locations));
  const int reachable = t.column("reachable", file), size = t.column("size_rad", file),
            optimal = t.column("optimal_size_rad", file), ft = t.column("fault_tolerant", file),
            rho = t.column("rel_manipulability", file);
  const double keep = 1 - tolerance;
  for (const Found& f : rows) {
    const std::vector<std::string> cells = split(f.row->text);
    ftk::LocationResult& r = map.locations[static_cast<std::size_t>(f.row->index)];
    r.measured = true;
    r.reachable = cells.at(reachable) == "1";
    r.size.optimal_size = number(cells.at(optimal), f, "optimal_size_rad");
    map.optimal_size = r.size.optimal_size;
    if (!r.reachable) continue;
    r.size.size = number(cells.at(size), f, "size_rad");
    r.fault_tolerant = cells.at(ft) == "1";
    if (!cells.at(rho).empty())
      r.size.local.rel_manipulability = number(cells.at(rho), f, "rel_manipulability");
    r.joint_fault_tolerant.resize(dof);
    for (int j = 0; j < dof; ++j) {
      const std::string name = "range_" + std::to_string(j + 1) + "_rad";
      r.joint_fault_tolerant[j] =
          number(cells.at(t.column(name, file)), f, name) >= keep * widths[j];
    }
  }
  ftk::Region region;
  region.cell_measure = meta_number("cell_measure");
  region.cell_dimension = static_cast<int>(*metadata_long(file, "cell_dimension"));
  const std::optional<ftk::Task> task = ftk::parse_task(file.value("task").value_or(""));
  if (!task) throw ftk::ParseError(file.path, 0, 0, "no valid '# task:' line");
  map.summary = ftk::summarize_region(map.locations, dof, region, ftk::task_dim(*task));
  return map;
}

int run(const Cli& cli, const char*) {
  for (const std::string& shard : cli.shards)
    ftk::app::check_output_path("OUT", cli.out_path, shard, false, "a shard");
  ftk::app::check_output_writable("OUT", cli.out_path);
  if (!cli.summary_path.empty()) ftk::app::check_output_writable("--summary", cli.summary_path);
  std::vector<CampaignFile> files;
  for (const std::string& path : cli.shards) {
    files.push_back(ftk::app::read_campaign_file(path));
    const CampaignFile& f = files.back();
    if (f.cut_last_line)
      throw ftk::ParseError(path, static_cast<int>(f.rows.size()) + f.header_line + 1, 0,
                            "the file ends inside a row: that shard was cut short (run it again "
                            "with --resume)");
  }
  const CampaignFile& first = files.front();
  for (const CampaignFile& f : files)
    ftk::app::check_same_run(f, first.metadata_text(), first.header, first.path);
  const std::string tool = first.metadata.empty() ? "" : first.metadata[0];
  const std::string version_line = std::string(" ") + FTK_VERSION_STRING;
  const bool design = tool == "# ftk_design" + version_line;
  const bool map = tool == "# ftk_map" + version_line;
  if (!design && !map)
    throw ftk::ParseError(first.path, 1, 0,
                          "not a CSV of this version's ftk_design or ftk_map --out (its first "
                          "line must be '# ftk_design " FTK_VERSION_STRING
                          "' or '# ftk_map " FTK_VERSION_STRING "')");
  if (design && !cli.summary_path.empty())
    throw ftk::app::UsageError("--summary: the shards are ftk_design's, not ftk_map's");
  const int dof = static_cast<int>(*metadata_long(first, "dof"));
  long lo = 0, hi = 0;  // the indices expected: lo .. hi - 1
  if (design) {
    const long restart = *metadata_long(first, "restart");
    lo = restart > 0 ? restart : 1;
    hi = restart > 0 ? restart + 1 : *metadata_long(first, "restarts") + 1;
  } else {
    hi = *metadata_long(first, "locations");
  }
  std::map<long, Found> rows;
  std::vector<std::string> duplicates;
  for (const CampaignFile& f : files)
    for (const CampaignFile::Row& row : f.rows) {
      if (row.index < lo || row.index >= hi)
        throw ftk::ParseError(f.path, row.line, 1,
                              "index " + std::to_string(row.index) + " is not in " +
                                  std::to_string(lo) + ".." + std::to_string(hi - 1));
      const auto [at, fresh] = rows.emplace(row.index, Found{&f, &row});
      if (!fresh)
        duplicates.push_back(std::to_string(row.index) + " (" + at->second.file->path + " line " +
                             std::to_string(at->second.row->line) + ", " + f.path + " line " +
                             std::to_string(row.line) + ")");
    }
  std::vector<long> missing;
  for (long i = lo; i < hi; ++i)
    if (!rows.count(i)) missing.push_back(i);
  if (!duplicates.empty() || !missing.empty()) {
    std::string s;
    for (const std::string& d : duplicates) s += (s.empty() ? "" : "; ") + d;
    if (!missing.empty())
      std::cerr << "ftk_merge: " << missing.size() << " index(es) missing: " << ranges(missing)
                << "\n";
    if (!duplicates.empty())
      std::cerr << "ftk_merge: " << duplicates.size() << " index(es) twice: " << s << "\n";
    std::cerr << "ftk_merge: nothing written\n";
    return ftk::app::kExitIncomplete;
  }
  Table table{split(first.header)};
  std::vector<Found> sorted;
  for (const auto& [index, found] : rows) sorted.push_back(found);
  if (design) sorted = drop_duplicates(sorted, table, dof);
  std::string text = first.metadata_text() + first.header + "\n";
  for (const Found& f : sorted) text += f.row->text + "\n";
  std::optional<std::string> summary;
  if (map && !cli.summary_path.empty()) {
    double tolerance = 0;
    const ftk::MapResult m = summarize(sorted, table, first, hi, dof, tolerance);
    summary = ftk::app::format_csv({ftk::app::summary_row(m, tolerance)});
  }
  ftk::app::write_output(cli.out_path, text);
  if (summary) ftk::app::write_output(cli.summary_path, *summary);
  if (!cli.quiet)
    std::cerr << "ftk_merge: " << files.size() << " shard(s), " << rows.size()
              << (design ? " restarts" : " locations") << " -> " << sorted.size() << " rows in "
              << cli.out_path << "\n";
  return ftk::app::kExitOk;
}

constexpr char kAbout[] =
    "Merges the shards of an ftk_design campaign or an ftk_map region map (their --shard K/N\n"
    "--out files) into the file one process writes: same '#' metadata and header required,\n"
    "every index exactly once, rows sorted by index; near-duplicate designs dropped as\n"
    "ftk_design drops them; for a map, --summary FILE recomputes the region's figures.\n"
    "Exit code 7 (besides those listed below): an index is missing or duplicated across the\n"
    "shards, named on standard error; nothing is written. Shards of other parameters, another\n"
    "header or a cut last row are input errors (3).";

}  // namespace

int main(int argc, char** argv) {
  return ftk::app::tool_main<Cli>("ftk_merge", kAbout, argc, argv, run);
}
