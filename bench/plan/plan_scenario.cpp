#include "bench/plan/plan_scenario.hpp"

#include <chrono>
#include <utility>

#include "bench/plan/rrtstar_planner.hpp"

namespace smoothbench {

std::optional<PlanOutcome> planScenario(Problem& problem) {
  if (!problem.plan) return std::nullopt;
  PlanOutcome outcome;
  const auto started = std::chrono::steady_clock::now();
  auto planned = planRrtStar(problem);
  const auto elapsed = std::chrono::steady_clock::now() - started;
  outcome.planning_time_us = std::chrono::duration<double, std::micro>(elapsed).count();
  if (!planned) {
    outcome.error = planned.error();
    return outcome;
  }
  const auto& vertices = planned->vertices;
  outcome.polyline.dim = problem.dim;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    outcome.polyline.segments.push_back(LineSegment{vertices[i - 1], vertices[i]});
  }
  problem.waypoints.clear();
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    Waypoint waypoint;
    waypoint.position = vertices[i];
    problem.waypoints.push_back(std::move(waypoint));
  }
  return outcome;
}

}  // namespace smoothbench
