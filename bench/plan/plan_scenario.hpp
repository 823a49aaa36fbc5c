// The planning stage of the harness: a scenario with a `plan` block gets its waypoints from the
// planner, once, before any solver runs, so that every solver is given the same waypoints.
#pragma once

#include <optional>
#include <string>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

struct PlanOutcome {
  /// The planned polyline start → goal as line segments (empty when planning failed).
  Path polyline;
  /// Wall-clock time of the planning (OMPL set-up and RRT*), microseconds, steady clock.
  double planning_time_us = 0.0;
  /// Why planning failed, in words; empty on success.
  std::string error;

  bool ok() const { return error.empty(); }
};

/// Nothing for a problem without a plan. Otherwise plans it (bench/plan/rrtstar_planner.hpp); on
/// success `problem.waypoints` become the polyline's interior vertices with free headings (a
/// problem that already had waypoints has them replaced). On failure the problem is unchanged and
/// the outcome's error says why (no solver should then run on it: its waypoints are missing).
std::optional<PlanOutcome> planScenario(Problem& problem);

}  // namespace smoothbench
