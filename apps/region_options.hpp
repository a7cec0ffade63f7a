// The region options ftk_design shares with ftk_map (docs/theory.md §5, §6): where the locations
// of a region objective are (--around K --radius R [--angle DEG] about the design's singular
// location, or a --grid or --locations file fixed in the task space, --orientation for their
// orientation) and how each is measured (--region-tolerance, as ftk_map's --tolerance; the
// measure's other options are ftk_map's defaults, so that ftk_map re-measures a written design
// to the same figures).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "cli.hpp"
#include "ftk/design/types.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/math.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/region/map.hpp"

namespace ftk::app {

/// ftk_map's defaults for the measure at each location (its --ik-starts, --warm-starts).
inline constexpr int kMapIkStarts = 32;
inline constexpr int kMapWarmStarts = 8;

struct DesignRegionOptions {
  design::Objective objective = design::Objective::point;
  std::string grid_text, locations_path, orientation_degrees;
  int around = 0;
  double radius = 0, angle_deg = 0, tolerance = 0.01;

  bool given() const { return around > 0 || !grid_text.empty() || !locations_path.empty(); }

  void add_options(CLI::App& app) {
    add_choice(app, "--objective", objective,
               std::vector<std::pair<std::string, design::Objective>>{
                   {"point", design::Objective::point},
                   {"region", design::Objective::region},
                   {"region-ft", design::Objective::region_ft}},
               "What the design maximizes: point (the size at its singular location), region "
               "(the mean fraction size/optimum over a region, --around, --grid or "
               "--locations) or region-ft (the region's fault-tolerant share); unreachable "
               "locations count as 0")
        ->type_name("OBJECTIVE")
        ->default_str("point");
    CLI::App* where = app.add_option_group(
        "Region",
        "The region of --objective region and region-ft (with point: its figures "
        "of the final design are reported); at most one of");
    CLI::Option* around_option =
        where
            ->add_option("--around", around,
                         "K seeded locations within --radius (and --angle) of each design's "
                         "singular location, the same offsets for every design")
            ->check(CLI::Range(1, static_cast<int>(kMaxLocations)))
            ->type_name("K");
    where
        ->add_option("--grid", grid_text,
                     "A grid of positions X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ [m] fixed in the task space")
        ->type_name("GRID");
    where
        ->add_option("--locations", locations_path,
                     "A CSV file of rows x,y,z[,qw,qx,qy,qz] [m] fixed in the task space")
        ->type_name("FILE");
    where->require_option(0, 1);
    CLI::Option* radius_option = add_checked(
        app, "--radius", radius, "--around: the ball's radius [m]", CLI::NonNegativeNumber);
    CLI::Option* angle_option = add_checked(
        app, "--angle", angle_deg, "--around, pose and orientation tasks: the largest turn [deg]",
        CLI::Range(0.0, 180.0));
    radius_option->needs(around_option);
    around_option->needs(radius_option);
    angle_option->needs(around_option);
    app.add_option("--orientation", orientation_degrees,
                   "--grid, and --locations rows of three: the orientation ROLL,PITCH,YAW [deg] "
                   "(default: the baseline's tool orientation at its configuration)")
        ->type_name("R,P,Y")
        ->excludes(around_option);
    add_checked(app, "--region-tolerance", tolerance,
                "A region's location is fault tolerant where size >= (1 - tolerance) * optimum "
                "(ftk_map's --tolerance)",
                CLI::Range(0.0, 0.5));
  }

  /// The region objective of DesignOptions::region: `reference` is the baseline's configuration,
  /// whose tool orientation a grid or a file of positions takes by default. Throws UsageError
  /// for a region objective without a region and for a bad --grid or --orientation.
  design::RegionObjective objective_for(const DhTable& table, Task task,
                                        const Eigen::VectorXd& reference,
                                        const CommonOptions& common) const {
    if (objective != design::Objective::point && !given())
      throw UsageError(std::string("--objective ") + design::to_string(objective) +
                       " needs a region: --around K --radius R, --grid or --locations");
    design::RegionObjective r;
    r.kind = objective;
    r.map.tolerance = tolerance;
    r.map.seed = common.seed;
    r.map.size.limits = common.limits_on();
    r.map.size.manifolds.ik_starts = kMapIkStarts;
    r.map.size.manifolds.seed = r.map.size.locked.seed = r.map.size.eq7.seed = common.seed;
    r.map.warm_ik_starts = kMapWarmStarts;
    if (around > 0) {
      r.around = around;
      r.radius = radius;
      r.angle = deg_to_rad(angle_deg);
      return r;
    }
    if (!given()) return r;
    Eigen::Matrix3d R = tool_location(table, reference).linear();
    if (!orientation_degrees.empty()) {
      const Eigen::VectorXd rpy = parse_degrees("--orientation", orientation_degrees);
      if (rpy.size() != 3)
        throw UsageError("--orientation takes 3 angles ROLL,PITCH,YAW, got " +
                         std::to_string(rpy.size()));
      R = xyz_rpy(0, 0, 0, rpy[0], rpy[1], rpy[2]).linear();
    }
    if (!locations_path.empty()) {
      r.fixed = read_locations_csv(locations_path, R);
      return r;
    }
    try {
      r.fixed = grid_locations(parse_grid(grid_text), task, R);
    } catch (const InvalidArgument& e) {
      throw UsageError(std::string("--grid: ") + e.what());
    }
    return r;
  }
};

}  // namespace ftk::app
