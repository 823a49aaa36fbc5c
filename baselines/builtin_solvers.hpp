// The solvers smoothbench ships, declared once. This is the one public header of baselines/: the
// executables (the CLI, the microbenchmarks) and the tests include it; nothing in bench/'s
// libraries does (they take a SolverRegistry from their caller).
//
// Adding a baseline: write baselines/<name>.cpp with its factory, declare the factory below, and
// add it to the list in baselines/solver_list.cpp (one line each).
#pragma once

#include <memory>

#include "solvers/solver.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makeExactBendingSolver();      // baselines/exact_bending.cpp
std::unique_ptr<Solver> makeExactLengthSolver();       // baselines/exact_length.cpp
std::unique_ptr<Solver> makeDubinsSolver();            // baselines/dubins.cpp
std::unique_ptr<Solver> makePhQuinticSolver();         // baselines/ph_quintic.cpp
std::unique_ptr<Solver> makeBoundedCurvatureSolver();  // baselines/bounded_curvature.cpp
std::unique_ptr<Solver> makeCubicSplineSolver();       // baselines/cubic_spline.cpp
std::unique_ptr<Solver> makeOmplSmoothingSolver();     // baselines/ompl_smoothing.cpp

/// Every solver shipped with smoothbench, in registration order (composite first, then the
/// baselines), built once on first use.
const SolverRegistry& builtinSolvers();

/// Appends the built-in solvers to `registry` (for registries that add test-only solvers).
void registerBuiltinSolvers(SolverRegistry& registry);

}  // namespace smoothbench
