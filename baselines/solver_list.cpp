// The list of every solver smoothbench ships, in registration order (factories declared in
// baselines/builtin_solvers.hpp). Adding a baseline adds its factory to the list below.
#include <cstdio>
#include <cstdlib>

#include "baselines/builtin_solvers.hpp"
#include "solvers/composite_solver.hpp"

namespace smoothbench {

void registerBuiltinSolvers(SolverRegistry& registry) {
  for (auto* make : {&makeCompositeSolver, &makeExactBendingSolver, &makeExactLengthSolver,
                     &makeDubinsSolver, &makePhQuinticSolver, &makeBoundedCurvatureSolver,
                     &makeCubicSplineSolver, &makeOmplSmoothingSolver}) {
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
