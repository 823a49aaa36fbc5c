// `run --set SOLVER.PARAM=VALUE` and `run --sweep SOLVER.PARAM=a,b,c`: parameter values for a
// whole run, given on the command line instead of in a table definition.
//
//  --set    replaces PARAM in every row of SOLVER that the scenarios ask for (its scenario
//           settings) and in its sweep rows. Table rows keep their table's parameters: a table
//           is a fixed experiment (the paper's Tables 1-4; --no-tables runs none).
//  --sweep  adds, for every scenario, one row of SOLVER per value: the scenario's first setting
//           (as `solve` uses it), the --set values, then PARAM = the value; setting label
//           "sweep:PARAM=VALUE". Each --sweep adds its own rows (no grid of two sweeps); a row
//           equal to another one of the run is run once, like every duplicate.
//
// Both are checked when parsed, against the registry, with the messages of the parameter
// resolution (unknown solver, unknown parameter, a value of the wrong type or out of range).
#pragma once

#include <string_view>

#include "bench/run/run_options.hpp"
#include "solvers/expected.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

/// Parses one --set text into options.overrides. Error, e.g.
///   "--set 'composite.w1=-1': parameter 'w1' = -1: must be in [0, 1e+06]".
Status addParamOverride(const SolverRegistry& registry, std::string_view text, RunOptions& options);

/// Parses one --sweep text (values separated by commas, at least one) into options.sweeps.
Status addParamSweep(const SolverRegistry& registry, std::string_view text, RunOptions& options);

/// The setting `base` with the --set values of `solver` applied.
ParamSettings withOverrides(const ParamOverrides& overrides, std::string_view solver,
                            ParamSettings base);

}  // namespace smoothbench
