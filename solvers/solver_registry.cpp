#include "solvers/solver_registry.hpp"

#include <string>

namespace smoothbench {

Status SolverRegistry::add(std::unique_ptr<Solver> solver) {
  if (!solver) return Error{"solver registry: cannot add a null solver"};
  if (find(solver->name())) {
    return Error{"solver registry: a solver named '" + std::string(solver->name()) +
                 "' is already registered"};
  }
  solvers_.push_back(std::move(solver));
  return okStatus();
}

const Solver* SolverRegistry::find(std::string_view name) const {
  for (const auto& solver : solvers_) {
    if (solver->name() == name) return solver.get();
  }
  return nullptr;
}

std::vector<const Solver*> SolverRegistry::all() const {
  std::vector<const Solver*> out;
  out.reserve(solvers_.size());
  for (const auto& solver : solvers_) out.push_back(solver.get());
  return out;
}

std::vector<std::string_view> SolverRegistry::names() const {
  std::vector<std::string_view> out;
  for (const auto& solver : solvers_) out.push_back(solver->name());
  return out;
}

}  // namespace smoothbench
