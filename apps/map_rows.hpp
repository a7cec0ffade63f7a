// The --summary row of a region map (RegionSummary as CSV cells): written by ftk_map, and by
// ftk_merge, which recomputes it from the merged rows.
#pragma once

#include <optional>
#include <string>

#include "ftk/region/map.hpp"
#include "output_format.hpp"

namespace ftk::app {

/// The --summary row: the region's figures (RegionSummary); a share of nothing is empty.
inline CsvRow summary_row(const ftk::MapResult& map, double tolerance) {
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

}  // namespace ftk::app
