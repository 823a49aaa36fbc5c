// Whether a result row counts as an answer in a comparison, and which of its metrics it defines.
// Every verdict of the report (paired outcomes, ranks, performance profiles, paired tests,
// success rates; bench/verdicts) stands on these two rules, so that a colliding, failed or
// incomparable answer never wins:
//
//  feasible          status "ok" and the path is collision-free (results column collision_free =
//                    1; always 1 without obstacles). Every other status (constraint_violation,
//                    inaccurate_metric, collision, unsupported, a failure of the solver or the
//                    harness) is not feasible: a comparison counts it as a failure of that solver.
//  defined metrics   a feasible row's length and time are always defined. Its max_curvature and
//                    bending_energy are defined only when the path is G1 at every join (the
//                    largest tangent jump ≤ kHeadingToleranceRad, the constraint check's heading
//                    tolerance): at a kink κ is a Dirac spike, so a polyline's per-segment κ = 0
//                    says nothing about its curvature. Such a row is reported with "—" for them
//                    (its discrete_max_curvature beside it) and its comparisons are
//                    `not_comparable`.
#pragma once

#include <optional>
#include <string_view>

#include "bench/results/results.hpp"

namespace smoothbench {

/// Status ok and collision-free (see above). A row read from a file written before the
/// collision_free column counts as collision-free when it is ok.
bool isFeasible(const ResultRow& row);

/// True when `metric` (a numeric results column) means what it says on this row's path: false
/// for max_curvature and bending_energy of a path with a kink (see above), true for every other
/// column. Rows without metrics define no metric column.
bool definesMetric(const ResultRow& row, std::string_view metric);

/// The value of `metric` on a feasible row that defines it; empty otherwise (not feasible, not
/// defined, or absent, e.g. the time of a row that was not timed).
std::optional<double> comparableValue(const ResultRow& row, std::string_view metric);

}  // namespace smoothbench
