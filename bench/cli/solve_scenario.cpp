#include "bench/cli/solve_scenario.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <utility>

#include "bench/plan/plan_scenario.hpp"
#include "bench/run/measure_result.hpp"

namespace smoothbench {

Expected<SolvedScenario> solveScenario(Problem problem, const SolverRegistry& registry,
                                       const std::string& solver_name,
                                       const std::vector<std::string>& assignments) {
  SolvedScenario solved;
  // The planning stage, as in `run`: the plan's polyline gives the waypoints.
  const std::optional<PlanOutcome> plan = planScenario(problem);
  if (plan && !plan->ok()) {
    solved.plan_error = plan->error;
    return solved;
  }
  const Solver* solver = registry.find(solver_name);
  if (!solver) {
    return Error{"--solver '" + solver_name + "': unknown solver; known solvers: " +
                 fmt::format("{}", fmt::join(registry.names(), ", "))};
  }

  // The scenario's first setting (for composite: its first weights entry), then the assignments.
  const std::vector<ParamSettings> scenario_settings = solver->scenarioSettings(problem);
  solved.setting = scenario_settings.empty() ? ParamSettings{} : scenario_settings.front();
  for (const auto& assignment : assignments) {
    if (auto status = parseParamAssignment(solver->parameters(), assignment, solved.setting);
        !status) {
      return Error{status.error()};
    }
  }
  auto resolved = resolveParams(solver->parameters(), solved.setting);
  if (!resolved) return Error{"solver '" + solver_name + "': " + resolved.error()};
  solved.resolved = resolved->all();

  const auto start = std::chrono::steady_clock::now();
  Result result = solver->solve(problem, *resolved);
  const auto stop = std::chrono::steady_clock::now();
  solved.time_us = std::chrono::duration<double, std::micro>(stop - start).count();

  // Measured exactly as `run` measures a row (path checks, NaN checks, metrics).
  solved.row = measureResult(problem, solver->capabilities(), std::move(result),
                             identityRow(*solver, problem, formatParams(solved.setting), ""));
  if (plan) {
    solved.row.planning_time_us = plan->planning_time_us;
    solved.row.planned_path = plan->polyline;
  }
  return solved;
}

}  // namespace smoothbench
