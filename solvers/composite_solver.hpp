// The "composite" solver: the paper's method behind the Solver interface.
// Parameters w1..w4 (weights of E1..E4, default 0; at least one must be > 0). Without explicit
// settings the runner and CLI use the scenario's `weights` entries (scenarioSettings()): one
// setting per entry, with w1 and w2 always and w3, w4 only when the entry has them.
// Result: one BezierSegment (the template's fixed points plus the minimizer). Failures:
// kInvalidInput (bad weights, degree or template; the message names the field), kSingular
// (minimizer not unique). Summary: iterations and evaluations empty (one direct linear solve),
// objective empty (computing the energy would cost a good part of the solve; the harness measures
// E1–E3 of the path). Diagnostics: "degree", "movable_points" (integers), "min_pivot_ratio"
// (≥ 1/cond(Q_MM)), "rcond" (1 / (‖Q_MM‖₁ ‖Q_MM⁻¹‖₁), solvers/composite_conditioning.hpp; one
// curve only: the chains below do not report it).
//
// With waypoints the path is a chain of one BezierSegment per segment, C2 at every waypoint
// (solvers/chain_composite.hpp), and the parameter "joining" chooses how: "joint" (default, the
// global minimizer over the chain's free points) or "sequential" (the paper's Fig. 9). Without
// waypoints "joining" is ignored and the result is the one-curve solve above, unchanged.
// Extra failures: explicit control_points with waypoints, degree < 5 (kInvalidInput); sequential:
// a free heading where the path reverses (kInvalidInput). Diagnostics: "degree", "segments",
// "movable_points" (free points: joint, rows of z; sequential, summed over segments),
// "movable_unknowns" (movable_points · dim: the dimension of z), "min_pivot_ratio".
//
// Obstacles (section 6.2, solvers/obstacle_splitting.hpp): with problem.obstacles and
// avoid = split (default), a path that comes closer than clearance_margin/2 (ε/2, default ε =
// 0.1 m) to an obstacle is split: a C2 junction is inserted r + ε from the obstacle's centre and
// the chain is solved again with the same joining, at most max_splits (default 8) times. Status
// kOk only if the final path keeps ε/2 from every obstacle; otherwise kCollision, the message
// naming the obstacle, its clearance and the number of splits (also for degenerate cases: the
// path through an obstacle's centre, a junction inside another obstacle, an undefined tangent, a
// given point within ε/2 of an obstacle, explicit control_points, degree < 5). Extra diagnostics
// with obstacles: "splits", "split_junctions", "split_obstacles", "clearance",
// "clearance_obstacle". avoid = off, or no obstacles: the plain path, as above, bit for bit.
#pragma once

#include <memory>

#include "solvers/solver.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makeCompositeSolver();

}  // namespace smoothbench
