// `run --set SOLVER.PARAM=VALUE` and `run --sweep SOLVER.PARAM=a,b,c`: parameter values for a
// whole run, given on the command line instead of in a table definition.
//
//  --set    replaces PARAM in every row of SOLVER that the scenarios ask for (its scenario
//           settings) and in its sweep rows. Table rows keep their table's parameters: a table
//           is a fixed experiment (the paper's Tables 1-4; --no-tables runs none).
//  --sweep  adds, for every scenario, one row of SOLVER per value: the scenario's first setting
//           (as `solve` uses it), the --set values, then PARAM = the value; setting label
//           "sweep:PARAM=VALUE". Each --sweep adds its own rows (no grid of two sweeps); a row
//           equal to another one of the run is run once, like every duplicate. The values are
//           a,b,c or a range START:STOP:STEP (START, START + STEP, ... up to STOP inclusive).
//  --complement SOLVER.PARAM2 (with one --sweep of SOLVER.PARAM): PARAM2 = 1 − PARAM at each
//           point (a sweep along w1 + w2 = 1). Such a sweep is run as a table file's sweep is
//           (complementedSweepTables): a table "cli-sweep" of kind "sweep" over every scenario of
//           the corpus, one row per point with parameters {PARAM, PARAM2, the --set values of
//           SOLVER}, the solver's defaults for the rest (as a table row: not the scenario's
//           setting), the frontier rows (bounded-curvature at each point's κmax, when that solver
//           runs) and the distance table "cli-frontier"; the report gives the trade-off figure.
//
// Both are checked when parsed, against the registry, with the messages of the parameter
// resolution (unknown solver, unknown parameter, a value of the wrong type or out of range).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bench/run/run_options.hpp"
#include "solvers/expected.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

/// Parses one --set text into options.overrides. Error, e.g.
///   "--set 'composite.w1=-1': parameter 'w1' = -1: must be in [0, 1e+06]".
Status addParamOverride(const SolverRegistry& registry, std::string_view text, RunOptions& options);

/// Parses one --sweep text (values separated by commas, at least one) into options.sweeps.
Status addParamSweep(const SolverRegistry& registry, std::string_view text, RunOptions& options);

/// Parses one --complement text ("SOLVER.PARAM") into the --sweep of SOLVER already in
/// options.sweeps. Errors name the flag, the value and the rule: no --sweep of that solver (or
/// more than one), an unknown solver or parameter, the swept parameter itself, a point where
/// 1 − value is outside the parameter's range.
Status addSweepComplement(const SolverRegistry& registry, std::string_view text,
                          RunOptions& options);

/// The tables of options' complemented sweeps, over `scenarios`: per sweep, "cli-sweep" (kind
/// sweep: the points, then, with `with_frontier`, their frontier rows: bounded-curvature with
/// kappa_max = that point's max curvature, series "frontier", not timed) and, with
/// `with_frontier`, "cli-frontier" (kind distance: each point's length excess over its frontier
/// row). A second complemented sweep's tables get the suffix "-2", and so on.
std::vector<TableDefinition> complementedSweepTables(const RunOptions& options,
                                                     const std::vector<std::string>& scenarios,
                                                     bool with_frontier);

/// The setting `base` with the --set values of `solver` applied.
ParamSettings withOverrides(const ParamOverrides& overrides, std::string_view solver,
                            ParamSettings base);

}  // namespace smoothbench
