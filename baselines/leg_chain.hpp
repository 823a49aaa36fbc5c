// Chains a one-curve method through a problem's waypoints, leg by leg: what `dubins` and
// `ph-quintic` do with waypoints (issue 8, item 3), and what any method that joins poses can do.
//
// Leg k goes from junction k to junction k + 1 (start, waypoints, goal). Its end poses: the
// problem's start and goal where they are ends of the path; at a waypoint its position, its given
// heading, or for a free heading the unit bisector of the adjacent legs (waypointTangent), and
// its speed or the mean of the adjacent chords (waypointSpeed). The legs are therefore G1 at
// every waypoint (same position and tangent direction) but not C2 — the harness's jump metrics
// show it. Each leg is solved as a problem without waypoints; the chain is ok only when every
// leg is, and a failed leg fails the chain with "leg k (from … to …): <its message>".
#pragma once

#include <functional>
#include <vector>

#include "solvers/expected.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

/// The one-curve problems of the legs of `problem` (one problem, unchanged, without waypoints).
/// Fails, naming the waypoint, when a free heading's bisector is undefined (the path reverses).
Expected<std::vector<Problem>> legProblems(const Problem& problem);

/// Solves every leg with `solve_leg` and joins the paths. The result's path is every leg's
/// segments in order; summary: evaluations, iterations and objective summed over the legs (empty
/// when no leg has them), free_end_pitch / free_end_speed when any leg declares them; diagnostics:
/// `legs` (count) and, for each key a leg reports, the legs' values joined by ';' under `leg_<key>`
/// (e.g. leg_word = "LSL;RSR"), and the declared end-pitch errors `start_pitch_error_deg` of the
/// first leg and `goal_pitch_error_deg` of the last. The message: the first leg's message if there
/// is one leg, else "chain of N legs through the waypoints (G1 joins; free headings: bisectors of
/// the adjacent legs)" followed by the distinct leg messages.
Result solveLegByLeg(const Problem& problem,
                     const std::function<Result(const Problem& leg)>& solve_leg);

}  // namespace smoothbench
