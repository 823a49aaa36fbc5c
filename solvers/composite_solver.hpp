// The "composite" solver: the paper's method behind the Solver interface.
// Parameters w1..w4 (weights of E1..E4, default 0; at least one must be > 0). Without explicit
// settings the runner and CLI use the scenario's `weights` entries (scenarioSettings()).
#pragma once

#include <memory>

#include "solvers/solver.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makeCompositeSolver();

}  // namespace smoothbench
