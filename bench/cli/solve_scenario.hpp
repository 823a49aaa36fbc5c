// What `smoothbench solve` does between reading the scenario and printing the result, for the
// command and for the Python module's solve() (bench/python), so that both give the same row:
// the planning stage (a `plan` block's waypoints), the scenario's first setting with the
// `name=value` assignments of --set applied, one timed Solver::solve, and the measuring of the
// answer exactly as `run` measures a row (bench/run/measure_result.hpp).
#pragma once

#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "solvers/expected.hpp"
#include "solvers/parameters.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

struct SolvedScenario {
  /// Why the scenario's plan block found no path; then no solver ran and `row` is empty.
  std::string plan_error;
  ResultRow row;
  /// The setting as given (the scenario's first, then the assignments) and with every default.
  ParamSettings setting;
  ParamSettings resolved;
  /// Wall time of the single solve() call, microseconds (steady clock; cold).
  double time_us = 0.0;
};

/// Errors (nothing was solved): an unknown solver (the message lists the known ones), an
/// assignment that is malformed or names an unknown parameter, a value of the wrong type or out
/// of range, each named as `solve --set` names them.
Expected<SolvedScenario> solveScenario(Problem problem, const SolverRegistry& registry,
                                       const std::string& solver_name,
                                       const std::vector<std::string>& assignments);

}  // namespace smoothbench
