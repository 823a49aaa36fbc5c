// The solvers the conformance tests run over: every built-in one, then the shipped example of an
// external solver (baselines/external/hermite-cubic.json, answered by its Python process), so
// a solver in another language meets the same checks as a C++ one.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "baselines/builtin_solvers.hpp"
#include "bench/external/external_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench::testing {

inline const SolverRegistry& conformanceRegistry() {
  static const SolverRegistry registry = [] {
    SolverRegistry r;
    registerBuiltinSolvers(r);
    const Status status = registerExternalSolvers(
        {std::string(SMOOTHBENCH_SOURCE_DIR) + "/baselines/external/hermite-cubic.json"}, r);
    EXPECT_TRUE(status.ok()) << status.error();
    return r;
  }();
  return registry;
}

}  // namespace smoothbench::testing
