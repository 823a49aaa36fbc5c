// SolverRegistry: the solvers a harness run can use, by name.
//
// builtinSolvers() and registerBuiltinSolvers() are declared here and defined in
// baselines/solver_list.cpp, the one place where every solver is registered (one line each). solvers/ and bench/ never include baselines/: the
// list joins them when an executable links smoothbench_baselines.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "solvers/solver.hpp"

namespace smoothbench {

class SolverRegistry {
 public:
  /// Adds a solver; a second solver with the same name is refused (returns an error).
  Status add(std::unique_ptr<Solver> solver);
  /// nullptr when absent.
  const Solver* find(std::string_view name) const;
  /// Solvers in registration order.
  std::vector<const Solver*> all() const;
  std::vector<std::string_view> names() const;

 private:
  std::vector<std::unique_ptr<Solver>> solvers_;
};

/// Every solver shipped with smoothbench (composite first, then the baselines).
const SolverRegistry& builtinSolvers();

/// Appends the built-in solvers to `registry` (for registries that add test-only solvers).
void registerBuiltinSolvers(SolverRegistry& registry);

}  // namespace smoothbench
