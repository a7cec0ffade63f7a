// The two-failure figures (docs/theory.md §6.3) in a row and in the summary: ftk_analyze
// --failures 2 reports them of the location it measures, ftk_design --failures 2 of each design.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "ftk/io/number_format.hpp"
#include "ftk/math.hpp"
#include "ftk/measure/pair/two_failure_result.hpp"
#include "output_format.hpp"

namespace ftk::app {

/// The grid step in degrees, 360/K: 15 for K = 24, where rad_to_deg(2π/24) would print
/// 14.999999999999998.
inline double step_deg(const TwoFailureResult& t) { return t.grid > 0 ? 360.0 / t.grid : 0.0; }

/// The pair columns: pair_i_j per pair (i < j, 1-based), their mean and the worst pair, the grid
/// step and the status. Redundancy < 2: every figure 0 by definition. No result (`t` empty, as
/// for a design that was not measured) or a measure a signal cut short: empty figures.
inline void add_pair_columns(CsvRow& row, const TwoFailureResult* t, int dof) {
  const bool none = t == nullptr || t->status == TwoFailureStatus::interrupted;
  const auto figure = [none](double x) { return none ? std::nullopt : std::optional(x); };
  for (int i = 0; i < dof; ++i)
    for (int j = i + 1; j < dof; ++j) {
      std::optional<double> f = figure(0.0);  // not_redundant: 0 by definition
      if (t != nullptr)
        for (const PairArea& p : t->pairs)
          if (p.i == i && p.j == j) f = figure(p.fraction);
      add(row, "pair_" + std::to_string(i + 1) + "_" + std::to_string(j + 1), f);
    }
  add(row, "pair_mean", figure(t != nullptr ? t->mean : 0.0));
  add(row, "pair_worst", figure(t != nullptr ? t->worst_fraction() : 0.0));
  add(row, "pair_worst_pair",
      !none && t->worst >= 0 ? std::to_string(t->pairs[t->worst].i + 1) + "-" +
                                   std::to_string(t->pairs[t->worst].j + 1)
                             : std::string());
  add(row, "pair_step_deg", t != nullptr ? std::optional(step_deg(*t)) : std::nullopt);
  add(row, "pair_status", t != nullptr ? to_string(t->status) : "");
}

/// The summary line of the two-failure figures, after `lead`.
inline std::string pairs_summary(const std::string& lead, const TwoFailureResult& t) {
  std::string s = lead + "two failures (" + std::to_string(t.pairs.size()) + " pairs, " +
                  std::to_string(t.grid) + "x" + std::to_string(t.grid) + " grid, " +
                  io::format_double(step_deg(t)) + " deg): ";
  if (t.status == TwoFailureStatus::not_redundant) return s + "0 by definition (redundancy < 2)\n";
  if (t.status == TwoFailureStatus::interrupted) return s + "interrupted\n";
  s += "mean " + io::format_double(t.mean);
  if (t.worst >= 0)
    s += ", worst pair " + std::to_string(t.pairs[t.worst].i + 1) + "-" +
         std::to_string(t.pairs[t.worst].j + 1) + " " + io::format_double(t.worst_fraction());
  return s + " (" + to_string(t.status) + ", " + std::to_string(t.solves) + " IK solves)\n";
}

/// What a reader of the pair figures should know about how they were measured.
inline void warn_pairs(const char* tool, const TwoFailureResult& t) {
  switch (t.status) {
    case TwoFailureStatus::not_redundant:
      std::cerr << tool << ": --failures 2: redundancy " << t.redundancy
                << " < 2: two locked joints leave fewer joints than the task needs, so every "
                   "pair_i_j is 0 by definition (not computed)\n";
      break;
    case TwoFailureStatus::budget:
    case TwoFailureStatus::time_limit:
      std::cerr << tool
                << ": --failures 2: a budget cut the pair measure short; the pair figures are "
                   "lower bounds\n";
      break;
    case TwoFailureStatus::interrupted:
      std::cerr << tool
                << ": interrupted: the pair measure stopped early; its figures are left empty\n";
      break;
    default:
      break;
  }
}

}  // namespace ftk::app
