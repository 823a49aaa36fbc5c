// The solvers the conformance tests run over: every built-in one, then the shipped example of an
// external solver (baselines/external/hermite-cubic.json, answered by its Python process), so
// a solver in another language meets the same checks as a C++ one.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/external/external_solver.hpp"
#include "solvers/solver_registry.hpp"
#include "support/optimizing_baselines.hpp"

namespace smoothbench::testing {

inline const SolverRegistry& conformanceRegistry() {
  static const SolverRegistry registry = [] {
    SolverRegistry r;
    registerBuiltinSolvers(r);
    // Appended, not `std::string(...) + "..."`: GCC 12 reports a false -Warray-bounds on that.
    std::string manifest = SMOOTHBENCH_SOURCE_DIR;
    manifest += "/baselines/external/hermite-cubic.json";
    const Status status = registerExternalSolvers({manifest}, r);
    EXPECT_TRUE(status.ok()) << status.error();
    return r;
  }();
  return registry;
}

/// The names of conformanceRegistry(), in registration order (the parameters of the suites).
inline std::vector<std::string> conformanceSolverNames() {
  std::vector<std::string> names;
  for (auto name : conformanceRegistry().names()) names.emplace_back(name);
  return names;
}

/// A test-name suffix for a solver name ('-' is not allowed in gtest names).
inline std::string solverTestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

/// Solves `problem` with the scenario's first setting for `solver`, without a time limit
/// (withoutTimeLimit); a setting the solver rejects is an invalid_input result.
inline Result solveWithScenarioSetting(const Solver& solver, const Problem& problem) {
  const auto settings = solver.scenarioSettings(problem);
  if (settings.empty()) return Result::failure(SolveStatus::kInvalidInput, "no settings");
  auto params = resolveParams(solver.parameters(), withoutTimeLimit(solver, settings.front()));
  if (!params.ok()) return Result::failure(SolveStatus::kInvalidInput, params.error());
  return solver.solve(problem, *params);
}

}  // namespace smoothbench::testing
