// Fault tolerance over a region (docs/theory.md §6, "Regions"): the size of the self-motion
// manifolds at every location of a Region (ftk/region/locations.hpp) and the region's figures,
// with no template argument in user code:
//   const ftk::MapResult map = ftk::map_region(table, ftk::around_locations(...), options);
// At each location: IK from seeds reaches it (an unreachable location is a result with
// reachable = false, not an error), measure_size there (ftk/measure/size.hpp, as ftk_analyze
// measures), and the location is fault tolerant when size ≥ (1 − τ)·optimal.
//
// Neighbour reuse. Consecutive locations of a grid or a small ball are close, and so are their
// manifolds: a location measured right after a nearby one starts its IK from that one's
// solutions (one per manifold, TraceResult::starts), which reach this location's counterparts in
// a few iterations, and so needs fewer random IK starts (MapOptions::warm_ik_starts instead of
// size.manifolds.ik_starts). To keep every result a pure function of the inputs, the seed and
// its index — whatever the number of threads, and for shards of a region — the locations are
// taken in fixed chunks of MapOptions::chunk consecutive indices: the first of a chunk is
// measured cold, exactly as ftk_analyze would, each later one from its predecessor in the chunk.
//
// The task and joint count are dispatched as in ftk/analyze.hpp; map_locations<T, N> is the
// templated call for code that wants other fixed sizes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "ftk/detail/shapes.hpp"
#include "ftk/kinematics/dh_table.hpp"
#include "ftk/kinematics/model.hpp"
#include "ftk/kinematics/task.hpp"
#include "ftk/measure/local.hpp"
#include "ftk/measure/size.hpp"
#include "ftk/progress.hpp"
#include "ftk/region/locations.hpp"
#include "ftk/stop_flag.hpp"

namespace ftk {

struct MapOptions {
  std::optional<Task> task;  ///< default: the table's '# task:' line, else pose
  /// The measure at each location, as AnalyzeOptions::size (its stop is MapOptions::stop).
  SizeOptions size;
  double tolerance = 0.01;  ///< τ: fault tolerant when size ≥ (1 − τ)·optimal
  /// The configuration tried first at every location (default: the table's theta column).
  std::optional<Eigen::VectorXd> reference;
  int reach_starts = 16;   ///< seeded random IK starts looking for a solution, after the seeds
  std::uint64_t seed = 1;  ///< of those starts (the measure's seeds are in `size`)
  /// Measure a location from the solutions of its predecessor in the chunk when that one is
  /// within warm_distance (task_distance, docs/theory.md (2.4)).
  bool warm_start = true;
  int chunk = 16;              ///< locations per warm-start chain: results do not depend on threads
  int warm_ik_starts = 8;      ///< random IK starts of a warm location's measure (r = 1)
  double warm_distance = 0.2;  ///< [m, and ‖R − R'‖_F for orientations]
  int threads = 1;
  /// Set (e.g. from SIGINT) to end the map early: no further location starts, the one under way
  /// stops, and every location not measured whole has measured = false.
  StopFlag stop = nullptr;
  /// Counters for a watcher (ftk/progress.hpp): locations done of total, the largest size.
  Progress* progress = nullptr;
};

struct LocationResult {
  Eigen::Isometry3d location = Eigen::Isometry3d::Identity();
  bool measured = false;   ///< false: a stop came before it was measured whole (no figures)
  bool reachable = false;  ///< an IK start reached it (within the limits when they apply)
  bool warm = false;       ///< it was measured from its predecessor's solutions
  Eigen::VectorXd q;       ///< the solution the measure started from (when reachable)
  /// The measure there (when reachable). Its `traced` part (the tracer's arcs, singular points
  /// and starts) is kept only with size.manifolds.trace.record_samples: a map of many
  /// locations would hold every trace.
  SizeResult size;
  bool fault_tolerant = false;             ///< size ≥ (1 − τ)·optimal
  std::vector<bool> joint_fault_tolerant;  ///< range_i ≥ (1 − τ)·(2π or joint i's limit width)

  double fraction() const { return reachable ? size.fraction() : 0.0; }
};

/// The region's figures over its measured locations. A share of nothing is empty.
struct RegionSummary {
  int locations = 0;  ///< in the region
  int measured = 0;   ///< measured whole (all of them unless a stop came first)
  int reachable = 0;
  int fault_tolerant = 0;
  std::vector<int> joint_fault_tolerant;          ///< per joint: reachable locations where it is
  std::optional<double> reachability;             ///< reachable / measured
  std::optional<double> fault_tolerant_fraction;  ///< fault_tolerant / reachable
  std::vector<double> joint_fractions;  ///< joint_fault_tolerant / reachable (empty: none)
  std::optional<double> mean_fraction;  ///< mean of size/optimal over the reachable locations
  int worst = -1;  ///< the reachable location of smallest fraction (lowest index of a tie)
  /// A grid's fault-tolerant volume (area, length): fault_tolerant × Region::cell_measure
  /// [m^cell_dimension].
  std::optional<double> fault_tolerant_measure;
  int cell_dimension = 0;
  /// Local fault tolerance (ftk/measure/local.hpp) over the reachable locations where it was
  /// computed: the mean and the minimum of each location's best worst-case relative
  /// manipulability (LocationResult::size.local), the location of the minimum (lowest index of
  /// a tie; -1: none), and the bound √(r/n) (map_locations sets it; empty for r < 0).
  std::optional<double> rel_manipulability_mean;
  std::optional<double> rel_manipulability_min;
  int rel_manipulability_min_index = -1;
  std::optional<double> rel_manipulability_bound;
  int rel_manipulability_locations = 0;  ///< reachable locations where it was computed
};

struct MapResult {
  Task task = Task::pose;
  int dof = 0;
  int redundancy = 0;
  double optimal_size = 0;  ///< n·2π, or Σ limit widths with size.limits
  bool limits = false;      ///< the joint limits were applied (MapOptions::size.limits)
  std::vector<LocationResult> locations;  ///< one per location of the region, in its order
  RegionSummary summary;
  bool interrupted = false;  ///< options.stop left locations unmeasured
};

/// The figures of `locations` (results of map_locations) for a region with `dof` joints;
/// `task_dim` (m) gives the bound √(r/n) of the local figures (none for n < m).
inline RegionSummary summarize_region(const std::vector<LocationResult>& locations, int dof,
                                      const Region& region,
                                      std::optional<int> task_dim = std::nullopt) {
  RegionSummary s;
  s.locations = static_cast<int>(locations.size());
  s.joint_fault_tolerant.assign(dof, 0);
  double fractions = 0, rho_sum = 0;
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const LocationResult& r = locations[i];
    if (!r.measured) continue;
    ++s.measured;
    if (!r.reachable) continue;
    ++s.reachable;
    if (const std::optional<double>& rho = r.size.local.rel_manipulability) {
      ++s.rel_manipulability_locations;
      rho_sum += *rho;
      if (!s.rel_manipulability_min || *rho < *s.rel_manipulability_min) {
        s.rel_manipulability_min = rho;
        s.rel_manipulability_min_index = static_cast<int>(i);
      }
    }
    s.fault_tolerant += r.fault_tolerant;
    for (int j = 0; j < dof; ++j) s.joint_fault_tolerant[j] += r.joint_fault_tolerant[j];
    fractions += r.fraction();
    if (s.worst < 0 || r.fraction() < locations[s.worst].fraction()) s.worst = static_cast<int>(i);
  }
  if (s.measured > 0) s.reachability = static_cast<double>(s.reachable) / s.measured;
  if (s.reachable > 0) {
    s.fault_tolerant_fraction = static_cast<double>(s.fault_tolerant) / s.reachable;
    for (int j = 0; j < dof; ++j)
      s.joint_fractions.push_back(static_cast<double>(s.joint_fault_tolerant[j]) / s.reachable);
    s.mean_fraction = fractions / s.reachable;
  }
  if (s.rel_manipulability_locations > 0)
    s.rel_manipulability_mean = rho_sum / s.rel_manipulability_locations;
  if (region.cell_measure) s.fault_tolerant_measure = s.fault_tolerant * *region.cell_measure;
  s.cell_dimension = region.cell_dimension;
  if (task_dim && dof >= *task_dim)
    s.rel_manipulability_bound = rel_manipulability_bound(dof, *task_dim);
  return s;
}

/// Maps `region` for the model in task T: every location measured (MapOptions), `reference`
/// the configuration tried first at each. Throws InvalidArgument for a location that is not
/// finite or configurations of the wrong count or size.
template <Task T, int N>
MapResult map_locations(const Model<N>& model, const Eigen::VectorXd& reference,
                        const Region& region, const MapOptions& options = {});

/// Maps the table over `region` (map_locations in the table's shape; ftk/detail/shapes.hpp).
template <int Defer = 0>  // a template so that only a program calling it instantiates the shapes
MapResult map_region(const DhTable& table, const Region& region, const MapOptions& options = {}) {
  const Eigen::VectorXd reference = options.reference.value_or(table.configuration());
  detail::check_configuration("map_region", table, reference);
  return detail::dispatch_shape(table, options.task, [&](auto t, auto n) {
    constexpr int N = decltype(n)::value;
    const Model<N> model(table);
    return map_locations<decltype(t)::value, N>(model, reference, region, options);
  });
}

}  // namespace ftk

#include "ftk/region/detail/map_locations.hpp"

// The map of one shape: EXTERN is `extern` for the declaration a program sees, empty for the
// definition ftk::precompiled compiles.
#define FTK_DETAIL_MAP_INSTANCES(EXTERN, task, N)                        \
  EXTERN template ftk::MapResult ftk::map_locations<ftk::Task::task, N>( \
      const ftk::Model<N>&, const Eigen::VectorXd&, const ftk::Region&, const ftk::MapOptions&);

#ifdef FTK_PRECOMPILED
#define FTK_DETAIL_EXTERN_MAP(task, N) FTK_DETAIL_MAP_INSTANCES(extern, task, N)
FTK_SHAPES(FTK_DETAIL_EXTERN_MAP)
#undef FTK_DETAIL_EXTERN_MAP
#endif
