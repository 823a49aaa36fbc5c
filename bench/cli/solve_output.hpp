// The printed forms of one measured result, shared by `solve` and `measure` (defined in
// command_solve.cpp): the JSON object documented in data/README.md ("solve --format json") and
// the readable text summary.
#pragma once

#include <optional>

#include "bench/results/results.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {

/// One JSON object on stdout: scenario, solver, params (`setting`), status, message,
/// control_points (one Bézier curve only), segments, metrics, diagnostics, time_us (null when
/// empty: nothing was timed), summary.
void printSolveJson(const ResultRow& row, const ParamSettings& setting,
                    std::optional<double> time_us);
/// The same as text; `resolved` is every parameter's value (the setting with its defaults).
void printSolveText(const ResultRow& row, const ParamSettings& setting,
                    const ParamSettings& resolved, std::optional<double> time_us);

}  // namespace smoothbench
