// The list of every solver smoothbench ships. Adding a baseline: write baselines/<name>.cpp
// defining its factory, then add one line below (declaration and registration together).
#include <cstdio>
#include <cstdlib>

#include "solvers/composite_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makeExactBendingSolver();      // baselines/exact_bending.cpp
std::unique_ptr<Solver> makeExactLengthSolver();       // baselines/exact_length.cpp
std::unique_ptr<Solver> makeDubinsSolver();            // baselines/dubins.cpp
std::unique_ptr<Solver> makePhQuinticSolver();         // baselines/ph_quintic.cpp
std::unique_ptr<Solver> makeBoundedCurvatureSolver();  // baselines/bounded_curvature.cpp

void registerBuiltinSolvers(SolverRegistry& registry) {
  for (auto* make : {&makeCompositeSolver, &makeExactBendingSolver, &makeExactLengthSolver,
                     &makeDubinsSolver, &makePhQuinticSolver, &makeBoundedCurvatureSolver}) {
    if (auto status = registry.add(make()); !status) {
      // Two built-in solvers with one name is a programming error caught by every test run.
      std::fprintf(stderr, "smoothbench: %s\n", status.error().c_str());
      std::abort();
    }
  }
}

const SolverRegistry& builtinSolvers() {
  static const SolverRegistry registry = [] {
    SolverRegistry r;
    registerBuiltinSolvers(r);
    return r;
  }();
  return registry;
}

}  // namespace smoothbench
