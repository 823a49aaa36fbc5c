// The printed forms of one measured result, shared by `solve` and `measure` (defined in
// command_solve.cpp): the JSON object documented in data/README.md ("solve output") and
// the readable text summary.
#pragma once

#include <optional>

#include "bench/io/json_output.hpp"
#include "bench/results/results.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {

/// The JSON object of `solve --format json` (and `measure`): scenario, solver, params (`setting`),
/// status, message, control_points (one Bézier curve only), segments, metrics, diagnostics,
/// time_us (null when empty), summary, and planning_time_us with planned_path after a plan.
OutputJson solveResultJson(const ResultRow& row, const ParamSettings& setting,
                           std::optional<double> time_us);
/// solveResultJson on stdout, one member per line: scenario, solver, params (`setting`), status,
/// message, control_points (one Bézier curve only), segments, metrics, diagnostics, time_us (null
/// when empty: nothing was timed), summary.
void printSolveJson(const ResultRow& row, const ParamSettings& setting,
                    std::optional<double> time_us);
/// The same as text; `resolved` is every parameter's value (the setting with its defaults).
void printSolveText(const ResultRow& row, const ParamSettings& setting,
                    const ParamSettings& resolved, std::optional<double> time_us);

}  // namespace smoothbench
