// Result rows for the verdict tests: feasible ones with chosen length, κmax and time, a row that
// is ok but collides, a kinked polyline, and failures.
#pragma once

#include <optional>
#include <string>

#include "support/result_rows.hpp"

namespace smoothbench::testing {

inline ResultRow verdictRow(const std::string& scenario, const std::string& solver,
                            const std::string& params, double length, double max_curvature,
                            std::optional<double> time_us = std::nullopt) {
  ResultRow row = okRow(scenario, solver, params, length, max_curvature);
  row.metrics->bending_energy = max_curvature * max_curvature * length;
  row.metrics->collision_free = true;
  row.time_median_us = time_us;
  return row;
}

inline ResultRow collidingRow(const std::string& scenario, const std::string& solver,
                              double length) {
  ResultRow row = verdictRow(scenario, solver, "", length, 0.1);
  row.metrics->clearance = -0.5;
  row.metrics->collision_free = false;
  return row;
}

/// A polyline: κ = 0 on its segments, a 30° kink at a vertex.
inline ResultRow kinkedRow(const std::string& scenario, const std::string& solver, double length) {
  ResultRow row = verdictRow(scenario, solver, "", length, 0.0);
  row.metrics->max_tangent_jump_deg = 30.0;
  row.metrics->discrete_max_curvature = 0.8;
  return row;
}

}  // namespace smoothbench::testing
