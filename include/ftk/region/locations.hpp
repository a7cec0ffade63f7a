// The locations of a task region, where a map measures fault tolerance (docs/theory.md §6,
// "Regions"). A location is a task-space target x_d, held as a full pose (Eigen::Isometry3d) of
// which a task reads its own part: the position (position), its x and y (planar), the
// orientation (orientation), both (pose). Four ways to make a region:
//   grid_locations      a grid X0:X1:NX,Y0:Y1:NY[,Z0:Z1:NZ] of positions (parse_grid), one
//                       orientation for all; the region knows its cell volume (or area);
//   read_locations_csv  a CSV file of rows x,y,z[,qw,qx,qy,qz];
//   around_locations    K seeded locations within a distance (and an angle) of a centre;
//   sample_locations    the tool locations of K seeded random configurations, which reach them.
// Each generator is a pure function of its inputs and seed, location k drawn from a random
// stream of its own, so that any part of a region can be made again on its own.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ftk/error.hpp"
#include "ftk/io/dh_csv.hpp"
#include "ftk/io/number_format.hpp"
#include "ftk/io/text_file.hpp"
#include "ftk/kinematics/data.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/forward_kinematics.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/joint_limits.hpp"
#include "ftk/random.hpp"

namespace ftk {

/// The most locations a generator makes: a million PA-10 locations are more than an hour on two
/// cores; a larger campaign runs in parts.
inline constexpr long long kMaxLocations = 1'000'000;

/// A set of locations and what the region figures need to know about it.
struct Region {
  std::vector<Eigen::Isometry3d> locations;
  /// Empty, or one per location: a configuration known to reach it (sample_locations), the
  /// first IK start there.
  std::vector<Eigen::VectorXd> configurations;
  /// A grid's cell: the product of the spacings of the axes with more than one point
  /// [m^cell_dimension], so that count × cell_measure is a volume (3 such axes), an area (2) or
  /// a length (1). Empty for any other region.
  std::optional<double> cell_measure;
  int cell_dimension = 0;

  std::size_t size() const { return locations.size(); }
};

/// One axis of a grid: `count` evenly spaced values from lo to hi [m], both included.
struct GridAxis {
  double lo = 0, hi = 0;
  int count = 1;  ///< 1: the single value lo (= hi), a plane or a line of the grid

  double spacing() const { return count > 1 ? (hi - lo) / (count - 1) : 0.0; }
  double value(int k) const {
    if (count == 1) return lo;
    return k == count - 1 ? hi : lo + (hi - lo) * k / (count - 1);
  }
};

/// A grid of positions: axes x, y and, unless the task is planar, z.
struct Grid {
  std::vector<GridAxis> axes;

  long long count() const {
    long long c = 1;
    for (const GridAxis& a : axes) c *= a.count;
    return c;
  }
};

namespace detail {

inline std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(io::detail::trim(text.substr(start, end - start)));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

inline GridAxis parse_grid_axis(std::string_view text, char name) {
  const std::string axis = std::string("axis ") + name;
  const std::vector<std::string_view> parts = split(text, ':');
  if (parts.size() != 3)
    throw InvalidArgument(axis + " '" + printable(text) + "' is not LO:HI:COUNT");
  GridAxis a;
  double* ends[2] = {&a.lo, &a.hi};
  for (int k = 0; k < 2; ++k) {
    const std::optional<double> x = io::parse_double(parts[k]);
    if (!x || !std::isfinite(*x))
      throw InvalidArgument(axis + ": " + (k == 0 ? "LO" : "HI") + " '" + printable(parts[k]) +
                            "' is not a finite number of metres");
    if (const std::string p = io::detail::length_problem(*x); !p.empty())
      throw InvalidArgument(axis + ": " + (k == 0 ? "LO" : "HI") + " " + p);
    *ends[k] = *x;
  }
  const std::optional<double> c = io::parse_double(parts[2]);
  if (!c || !(*c >= 1) || *c != std::floor(*c) || *c > static_cast<double>(kMaxLocations))
    throw InvalidArgument(axis + ": COUNT '" + printable(parts[2]) +
                          "' is not a whole number from 1 to " + std::to_string(kMaxLocations));
  a.count = static_cast<int>(*c);
  if (a.lo > a.hi)
    throw InvalidArgument(axis + ": LO " + io::format_double(a.lo) + " is above HI " +
                          io::format_double(a.hi));
  if (a.count == 1 && a.lo != a.hi)
    throw InvalidArgument(axis + ": a COUNT of 1 is the single value LO; give LO = HI");
  if (a.count > 1 && a.lo == a.hi)
    throw InvalidArgument(axis + ": LO = HI gives a single value; give COUNT 1");
  return a;
}

}  // namespace detail

/// Parses X0:X1:NX,Y0:Y1:NY[,Z0:Z1:NZ] (metres; blanks around the numbers allowed). Throws
/// InvalidArgument saying which axis and which part is wrong.
inline Grid parse_grid(std::string_view text) {
  const std::vector<std::string_view> parts = detail::split(text, ',');
  if (parts.size() != 2 && parts.size() != 3)
    throw InvalidArgument(
        "expected X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ (metres; two axes for a planar "
        "task), got " +
        std::to_string(parts.size()) + (parts.size() == 1 ? " axis" : " axes") + " in '" +
        printable(text) + "'");
  Grid grid;
  for (std::size_t k = 0; k < parts.size(); ++k)
    grid.axes.push_back(detail::parse_grid_axis(parts[k], "xyz"[k]));
  if (grid.count() > kMaxLocations)
    throw InvalidArgument("the grid has " + std::to_string(grid.count()) + " points; at most " +
                          std::to_string(kMaxLocations));
  return grid;
}

/// The grid's points in task `task`, every one with the orientation R, x fastest, then y, then
/// z: location ix + NX·(iy + NY·iz). A planar task takes two axes (z = 0), or three with a
/// single z; the other tasks with a position take three; the orientation task has no position
/// to lay a grid in. Throws InvalidArgument otherwise.
inline Region grid_locations(const Grid& grid, Task task, const Eigen::Matrix3d& R) {
  const int axes = static_cast<int>(grid.axes.size());
  if (task == Task::orientation)
    throw InvalidArgument("the orientation task has no position to lay a grid in");
  if (task == Task::planar && axes == 3 && grid.axes[2].count != 1)
    throw InvalidArgument("the planar task has no z: give two axes, or a z axis of count 1");
  if (task != Task::planar && axes != 3)
    throw InvalidArgument(std::string("the ") + to_string(task) +
                          " task needs three axes X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ");
  Region region;
  const GridAxis none;
  const GridAxis& ax = grid.axes[0];
  const GridAxis& ay = grid.axes[1];
  const GridAxis& az = axes == 3 ? grid.axes[2] : none;
  region.locations.reserve(static_cast<std::size_t>(grid.count()));
  for (int iz = 0; iz < az.count; ++iz)
    for (int iy = 0; iy < ay.count; ++iy)
      for (int ix = 0; ix < ax.count; ++ix) {
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        x.linear() = R;
        x.translation() = Eigen::Vector3d(ax.value(ix), ay.value(iy), az.value(iz));
        region.locations.push_back(x);
      }
  double cell = 1;
  for (const GridAxis& a : grid.axes)
    if (a.count > 1) {
      cell *= a.spacing();
      ++region.cell_dimension;
    }
  region.cell_measure = cell;
  return region;
}

namespace detail {

/// Reads the rows of a locations CSV (read_locations_csv).
class LocationsCsvReader {
 public:
  LocationsCsvReader(const std::string& file, const Eigen::Matrix3d& R) : file_(file), R_(R) {}

  void line(std::string_view line, int line_no) {
    line = line.substr(0, line.find('#'));
    if (io::detail::trim(line).empty()) return;
    const std::vector<io::detail::Cell> cells = io::detail::split_cells(line);
    if (!seen_row_ && !io::parse_double(cells[0].text)) {
      header(cells, line_no);
      return;
    }
    seen_row_ = true;
    row(cells, line_no);
  }

  Region finish(int line_no) {
    if (region_.locations.empty())
      throw ParseError(file_, line_no, 0, "no locations (rows x,y,z[,qw,qx,qy,qz])");
    return std::move(region_);
  }

 private:
  static constexpr const char* kNames[2][7] = {{"x", "y", "z", "qw", "qx", "qy", "qz"},
                                               {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}};

  void header(const std::vector<io::detail::Cell>& cells, int line_no) {
    if (cells.size() == 3 || cells.size() == 7)
      for (const auto& names : kNames) {
        bool same = true;
        for (std::size_t c = 0; c < cells.size(); ++c) same = same && cells[c].text == names[c];
        if (same) {
          columns_ = static_cast<int>(cells.size());
          return;
        }
      }
    throw ParseError(file_, line_no, cells[0].column,
                     "expected a header x,y,z[,qw,qx,qy,qz] (or x_m,y_m,z_m,...) or a row of "
                     "numbers, got '" +
                         printable(io::detail::trim(std::string_view(cells[0].text))) + "'");
  }

  void row(const std::vector<io::detail::Cell>& cells, int line_no) {
    const int n = static_cast<int>(cells.size());
    if ((columns_ > 0 && n != columns_) || (n != 3 && n != 7))
      throw ParseError(file_, line_no, 0,
                       "expected " +
                           std::string(columns_ == 3   ? "3 numbers x,y,z"
                                       : columns_ == 7 ? "7 numbers x,y,z,qw,qx,qy,qz"
                                                       : "3 numbers x,y,z or 7 x,y,z,qw,qx,qy,qz") +
                           ", got " + std::to_string(n) + " cell" + (n == 1 ? "" : "s"));
    double v[7];
    for (int c = 0; c < n; ++c) {
      const std::optional<double> x = io::parse_double(cells[c].text);
      if (!x || !std::isfinite(*x))
        throw ParseError(file_, line_no, cells[c].column,
                         std::string(kNames[0][c]) + " '" + printable(cells[c].text) + "' " +
                             (x ? "is not finite" : io::detail::not_a_number(cells[c].text)));
      if (c < 3)
        if (const std::string p = io::detail::length_problem(*x); !p.empty())
          throw ParseError(file_, line_no, cells[c].column, std::string(kNames[0][c]) + " " + p);
      v[c] = *x;
    }
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    x.linear() = R_;
    if (n == 7) {
      Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      const double norm = q.norm();
      // A quaternion typed with four decimals is off by 1e-4; one far from 1 is a mistake.
      if (!(std::abs(norm - 1) <= 1e-3))
        throw ParseError(
            file_, line_no, cells[3].column,
            "the quaternion qw,qx,qy,qz has norm " + io::format_double(norm) + ", not 1");
      x.linear() = q.normalized().toRotationMatrix();
    }
    region_.locations.push_back(x);
    if (region_.locations.size() > static_cast<std::size_t>(kMaxLocations))
      throw ParseError(file_, line_no, 0,
                       "more than " + std::to_string(kMaxLocations) + " locations");
  }

  std::string file_;
  Eigen::Matrix3d R_;
  Region region_;
  int columns_ = 0;  ///< from the header; 0: none, rows of 3 or 7
  bool seen_row_ = false;
};

}  // namespace detail

/// Parses a locations CSV: one location a row, `x,y,z` [m] or `x,y,z,qw,qx,qy,qz` (the
/// orientation as a unit quaternion, normalized if its norm is within 1e-3 of 1); a row of three
/// takes the orientation R. An optional header `x,y,z[,qw,qx,qy,qz]` (or `x_m,y_m,z_m,...`)
/// fixes the column count; `#` starts a comment; blank lines, blanks around cells and CRLF are
/// accepted. Anything else is a ParseError `file:line:column: error: ...`.
inline Region parse_locations_csv(std::string_view text, const std::string& file,
                                  const Eigen::Matrix3d& R) {
  io::check_text_limits(text, file, "a locations CSV file");
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  detail::LocationsCsvReader reader(file, R);
  int line_no = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t eol = text.find('\n', start);
    if (eol == std::string_view::npos) eol = text.size();
    reader.line(text.substr(start, eol - start), line_no);
    start = eol + 1;
    ++line_no;
  }
  return reader.finish(line_no - 1);
}

/// The locations CSV at `path` (parse_locations_csv).
inline Region read_locations_csv(const std::string& path, const Eigen::Matrix3d& R) {
  return parse_locations_csv(io::read_text_file(path, "a locations CSV file"), path, R);
}

/// The tool pose of the table at configuration q: the centre of around_locations, and the
/// orientation of a grid's points by default.
inline Eigen::Isometry3d tool_location(const DhTable& table, const Eigen::VectorXd& q) {
  const Model<> model(table);
  Data<> data(model);
  forward_kinematics(model, data, q);
  return data.tool;
}

/// `count` locations around `centre`, each drawn from its own seeded stream: for a task with a
/// position, uniform in the ball of radius `radius` [m] about the centre's (the disc in x, y for
/// planar); for a task with an orientation, the centre's turned by a rotation vector uniform in
/// the ball of radius `angle` [rad] (so at most `angle` away). The parts a task does not have
/// stay the centre's.
inline Region around_locations(const Eigen::Isometry3d& centre, Task task, int count, double radius,
                               double angle, std::uint64_t seed) {
  if (count < 0 || count > kMaxLocations || !(radius >= 0) || !(angle >= 0) ||
      !std::isfinite(radius) || !std::isfinite(angle))
    throw InvalidArgument("around_locations: count, radius and angle must be finite and >= 0");
  const bool position = task != Task::orientation;
  const bool orientation = task == Task::pose || task == Task::orientation;
  const std::uint64_t stream = Random::derive(seed, 0xA40D);
  // A point uniform in the unit ball of dimension `dim`: a normal direction, radius u^(1/dim).
  const auto in_ball = [](Random& rng, int dim) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    double norm = 0;
    while (!(norm > 1e-12)) {
      for (int k = 0; k < dim; ++k) v[k] = rng.normal();
      norm = v.norm();
    }
    return Eigen::Vector3d(v / norm * std::pow(rng.uniform(), 1.0 / dim));
  };
  Region region;
  region.locations.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    Random rng(Random::derive(stream, static_cast<std::uint64_t>(k)));
    Eigen::Isometry3d x = centre;
    if (position) x.translation() += radius * in_ball(rng, task == Task::planar ? 2 : 3);
    if (orientation) {
      const Eigen::Vector3d w = angle * in_ball(rng, 3);
      if (w.norm() > 0)
        x.linear() =
            Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * centre.linear();
    }
    region.locations.push_back(x);
  }
  return region;
}

/// The tool locations of `count` seeded random configurations (each joint uniform on its
/// circle, or within its limits when `limits`), which reach them by construction: they are the
/// region's configurations too.
inline Region sample_locations(const DhTable& table, int count, std::uint64_t seed, bool limits) {
  if (count < 0 || count > kMaxLocations)
    throw InvalidArgument("sample_locations: count must be from 0 to " +
                          std::to_string(kMaxLocations));
  const Model<> model(table);
  Data<> data(model);
  const JointLimits arcs(model, limits);
  const std::uint64_t stream = Random::derive(seed, 0x5A3F);
  Region region;
  for (int k = 0; k < count; ++k) {
    Random rng(Random::derive(stream, static_cast<std::uint64_t>(k)));
    const Eigen::VectorXd q = arcs.random_configuration<Eigen::Dynamic>(rng, model.dof());
    forward_kinematics(model, data, q);
    region.locations.push_back(data.tool);
    region.configurations.push_back(q);
  }
  return region;
}

}  // namespace ftk
