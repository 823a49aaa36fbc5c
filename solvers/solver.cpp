#include "solvers/solver.hpp"

#include <exception>
#include <string>

namespace smoothbench {

std::string_view statusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOk:
      return "ok";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
    case SolveStatus::kSingular:
      return "singular";
    case SolveStatus::kNotConverged:
      return "not_converged";
    case SolveStatus::kIterationLimit:
      return "iteration_limit";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kUnsupported:
      return "unsupported";
    case SolveStatus::kNumericalFailure:
      return "numerical_failure";
    case SolveStatus::kInternalError:
      return "internal_error";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kCollision:
      return "collision";
  }
  return "internal_error";
}

void Diagnostics::set(std::string key, DiagnosticValue value) {
  for (auto& entry : entries_) {
    if (entry.first == key) {
      entry.second = std::move(value);
      return;
    }
  }
  if (entries_.empty()) entries_.reserve(8);  // one allocation for a typical solver's entries
  entries_.emplace_back(std::move(key), std::move(value));
}

const DiagnosticValue* Diagnostics::find(std::string_view key) const {
  for (const auto& entry : entries_) {
    if (entry.first == key) return &entry.second;
  }
  return nullptr;
}

Result Result::failure(SolveStatus status, std::string message) {
  Result result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

std::vector<ParamSettings> Solver::scenarioSettings(const Problem&) const {
  return {{}};
}

namespace {

// Built only on failure, so that a solve that goes ahead allocates nothing here.
Result unsupportedDimension(std::string_view solver, int dim) {
  return Result::failure(SolveStatus::kUnsupported,
                         std::string(solver) + " does not take " + std::to_string(dim) +
                             "D problems (its capabilities: " + (dim == 2 ? "3D" : "2D") +
                             " only)");
}

}  // namespace

Result Solver::solve(const Problem& problem, const ParamValues& params) const noexcept {
  try {
    if (auto valid = validateProblem(problem); !valid) {
      return Result::failure(SolveStatus::kInvalidInput, valid.error());
    }
    const SolverCapabilities can = capabilities();
    if (!(problem.dim == 2 ? can.planar : can.spatial)) {
      return unsupportedDimension(name(), problem.dim);
    }
    if (!problem.waypoints.empty() && !can.waypoints) {
      return Result::failure(SolveStatus::kUnsupported,
                             std::string(name()) + " does not take waypoints (the problem has " +
                                 std::to_string(problem.waypoints.size()) + ")");
    }
    return checkedSolveImpl(problem, params);  // constructed in place: no Result is moved
  } catch (const std::exception& e) {
    try {
      return Result::failure(SolveStatus::kInternalError,
                             std::string(name()) + " threw: " + e.what());
    } catch (...) {
      return Result{};
    }
  } catch (...) {
    return Result::failure(SolveStatus::kInternalError,
                           std::string(name()) + " threw an unknown exception");
  }
}

Result Solver::checkedSolveImpl(const Problem& problem, const ParamValues& params) const {
  // One named result and one return, so that it is built in the caller's place.
  Result result = solveImpl(problem, params);
  if (result.ok() && result.path.empty()) {
    result.status = SolveStatus::kInternalError;
    result.message = std::string(name()) + " reported ok but returned no path";
    result.summary = SolveSummary{};
  }
  if (result.ok()) {
    result.summary.path_kind = PathKind::kAnswer;
  } else if (result.path.empty()) {
    result.summary.path_kind = PathKind::kNone;
  }
  return result;
}

}  // namespace smoothbench
