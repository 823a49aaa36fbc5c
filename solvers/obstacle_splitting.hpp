// Obstacle avoidance by splitting (section 6.2 of Cao et al. 2025, Figs. 10–12): when a path of
// C2 Bézier chains meets an obstacle, a new junction is put beside the obstacle and the chain is
// solved again through it, until the path keeps clear or a split limit is reached.
//
// The construction, for obstacle (c, r) and the point C(t) of the offending segment closest to c
// (the point where pathClearance, clearance.hpp, finds the path's clearance):
//  - v = C(t) − c; the junction is p_n = p̄0 = c + (r + ε) v/|v| (ε the clearance margin);
//  - its unit tangent u: 2D, perpendicular to v, oriented along the direction of travel C'(t);
//    3D, parallel to the tangent C'(t). At a closest point inside a segment C'(t) ⟂ v already, so
//    both are the component of C'(t) perpendicular to v, normalized; that is what is computed, so
//    at a closest point at a segment's end (where C'(t) need not be ⟂ v) the junction's tangent is
//    still tangent to the circle or sphere of radius r + ε;
//  - p_{n−2}, p_{n−1}, p_n = p̄0, p̄1, p̄2 equally spaced on the tangent line with
//    |p̄2 − p_{n−2}| = 2r: spacing h = r/2, speed |P'| = n·h at the junction, zero curvature (the
//    paper's choice; eq. 11 then holds, so the chain stays C2).
// The junction goes into the problem as a waypoint with that heading and speed and zero_curvature
// (problem.hpp), between the offending segment's ends, and the chain is solved again by the same
// method. The split problem is the problem with one more waypoint: what depends on the chords
// (start and goal speeds default to the adjacent segment's chord, a waypoint's to the mean of its
// two chords, the sequential joining's free headings to the bisector of the adjacent legs) follows
// the new polyline, as it would for a scenario given with that waypoint. (Keeping the unsplit
// values was tried and is worse: a start speed of the whole chord on a short first segment makes
// it overshoot, and further splits chase the overshoot.) So an accepted split answer whose start
// or goal speed was a default declares summary.free_end_speed (the harness then does not hold it
// to the unsplit chord).
//
// Acceptance: a path is accepted when its clearance is at least ε/2 (half the margin: the junction
// itself has ε, the curve between junctions may come somewhat closer). Obstacles are split one at
// a time, the one with the smallest clearance first.
#pragma once

#include <functional>
#include <vector>

#include "solvers/clearance.hpp"
#include "solvers/expected.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

struct SplitSettings {
  /// ε, metres, > 0: the junction's distance from the obstacle's surface; a path is accepted
  /// with clearance ≥ ε/2.
  double clearance_margin = 0.1;
  /// At most this many junctions are inserted (0: check only).
  int max_splits = 8;
};

/// One inserted junction.
struct SplitJunction {
  Point position;      // c + (r + ε) v/|v|
  Point tangent;       // unit
  double speed = 0.0;  // |P'| there: degree · r/2
  int obstacle = -1;   // index into problem.obstacles
};

/// The junction for the closest point `hit` (from pathClearance) of Bézier segment hit.segment.
/// Fails, saying why, when the construction is undefined: the closest point is at the centre
/// (|v| ≤ 1e−9 r), the tangent is undefined (C'(t) = 0, or C'(t) ∥ v), the segment is not a
/// Bézier curve, or the junction would lie closer than ε/2 to another obstacle (or inside it).
Expected<SplitJunction> splitJunction(const Problem& problem, const Path& path,
                                      const PathClearance& hit, double clearance_margin);

/// `problem` with the junction inserted as waypoints[segment] (between junctions segment and
/// segment + 1 of the path: 0 is the start).
Problem withSplitJunction(const Problem& problem, int segment, const SplitJunction& junction);

/// A chain solver: the plain method (no avoidance) on a problem.
using ChainSolver = std::function<Result(const Problem&)>;

/// Solves `problem` with `solve`, then splits as described above until the path's clearance is
/// at least ε/2. Without obstacles it returns solve(problem) untouched. Statuses:
///  - kOk: the path keeps at least ε/2 from every obstacle (so it is collision-free);
///  - kCollision: it does not, and no (further) split is possible: max_splits reached, a given
///    point (start, goal, waypoint) lies within ε/2 of an obstacle, explicit control_points or a
///    degree below 5 (a chain needs 5), or a degenerate construction (see splitJunction). The
///    message names the obstacle, the clearance and the number of splits; `path` holds the last
///    path (summary.path_kind = kLastIterate, not measured);
///  - a failure of `solve` on a split problem, unchanged in status (singular, ...); the message
///    says after how many splits and for which obstacle the last junction was.
/// Diagnostics added to the solver's own: "splits" (junctions inserted), "split_junctions"
/// (their positions, "[[x, y], ...]" in insertion order), "split_obstacles" ("[k, ...]", the
/// obstacle each was for), "clearance" (the final path's, metres) and "clearance_obstacle".
Result solveAvoidingObstacles(const Problem& problem, const SplitSettings& settings,
                              const ChainSolver& solve);

}  // namespace smoothbench
