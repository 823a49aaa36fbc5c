// SolverRegistry: the solvers a harness run can use, by name, in registration order.
//
// The built-in list (builtinSolvers()) is declared in baselines/builtin_solvers.hpp; bench/'s
// libraries never see it: they take a registry from the executable that calls them.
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

}  // namespace smoothbench
