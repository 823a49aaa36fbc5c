// The one way a solve becomes a result row, used by `run` (the quality pass) and by `solve`, so
// that both judge the same answer the same way.
#pragma once

#include <string>

#include "bench/results/results.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

/// A row with the run identity filled in (scenario, solver, params, setting label, dim, degree,
/// tags) and nothing else.
ResultRow identityRow(const Solver& solver, const Problem& problem, std::string params,
                      std::string setting_label);
/// The same for a path that no registered solver made (`smoothbench measure`): `solver_name` is
/// whatever names its origin.
ResultRow identityRow(std::string_view solver_name, const Problem& problem, std::string params,
                      std::string setting_label);

/// Why `path` cannot be measured as an answer to `problem` (no segment, a wrong dimension, fewer
/// than 2 control points or more than kMaxDegree + 1, a non-finite value, a radius <= 0), or ""
/// when it can.
std::string pathDefect(const Path& path, const Problem& problem);

/// Fills `row` from the solver's result: status, message, summary, diagnostics and path as
/// returned. When the status is ok the path is checked (pathDefect) and measured
/// (computeMetrics); a defect (the path is then dropped: path_kind none), a metric that the schema
/// says must not be NaN (failedMetric), or a metric computation that throws makes the row status
/// "error" with a message saying what happened, and the row then has no metrics. A measured path
/// that misses a constraint of the scenario (bench/measure/constraint_check.hpp: poses,
/// waypoints, explicit control points when `capabilities` says the solver honours them; what the
/// summary declares free is not checked) gets status "constraint_violation", its metrics kept and
/// the message listing the errors (then the solver's message). Otherwise a metric not computed to
/// its accuracy gives "inaccurate_metric". A constraint left unchecked because the answer
/// declares it free is stated at the end of the message. Never throws.
///
/// Until every solver fills Result::summary, a summary field it leaves empty is taken from the
/// diagnostics key of the same name ("iterations", "evaluations", "objective").
ResultRow measureResult(const Problem& problem, const SolverCapabilities& capabilities,
                        Result result, ResultRow row);
/// The same for a path of unknown origin: default capabilities (the poses are checked).
ResultRow measureResult(const Problem& problem, Result result, ResultRow row);

}  // namespace smoothbench
