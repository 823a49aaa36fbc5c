// Clearance of a path from circular (2D) or spherical (3D) obstacles: the true minimum over the
// path of (distance to the obstacle's centre − its radius), over all obstacles, and where it is.
//
// One function serves both the harness's `clearance` metric (bench/measure/metrics.hpp) and the
// composite solver's obstacle avoidance (obstacle_splitting.hpp), so they can never disagree.
//
// How the minimum of |P(s) − c| over a segment is found (each method is complete: it cannot miss
// the global minimum on the segment):
//  - Bézier: the stationary points of f(t) = |P(t) − c|² are the roots of
//    f'(t)/2 = (P(t) − c)·P'(t), a polynomial of degree 2n − 1 built in Bernstein form and
//    isolated by subdivision (bernstein_polynomial.hpp); |P − c| is evaluated at every root and at
//    both ends. Segment–obstacle pairs are visited in increasing order of a lower bound (the
//    distance from c to the bounding box of the control points, which contains the curve by the
//    convex hull property) and skipped once that bound cannot beat the best value found: the
//    result is the same as visiting every pair.
//  - line: the projection of c on the segment, clamped to its ends (closed form).
//  - arc (2D, or 3D without climb): the point of the circle in the direction of c from the arc's
//    centre if the sweep contains that angle, else the nearer end (closed form). A centre on the
//    arc's axis is equidistant from every point: s = 0 is reported.
//  - helix arc (3D with climb; no closed form): with θ = θ0 + s·w,
//      f(s) = R² + d² − 2Rd cos(θ − φ) + (z0 + s·climb − c_z)²
//    (d, φ: horizontal distance and angle of c from the axis). f''(s) = 2Rd w² cos(θ − φ) +
//    2 climb² vanishes only where cos(θ − φ) = −climb²/(R d w²), found in closed form; between
//    consecutive zeros f' is monotone, so it has at most one root there, found by bisection on a
//    sign change (to ~1 ulp of s). f is evaluated at those roots and at every interval end.
//
// Units: metres. Sign: negative inside an obstacle, zero on its boundary, positive outside.
#pragma once

#include <limits>
#include <span>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

/// The point of a segment closest to `target`: its distance and parameter s ∈ [0, 1] (the
/// segment's own parameter, solvers/path.hpp). `target` must have the segment's dimension.
struct SegmentClosestPoint {
  double distance = 0.0;
  double parameter = 0.0;
};
SegmentClosestPoint closestPointOnSegment(const Segment& segment, const Point& target);

/// The clearance of a path from a set of obstacles and where it occurs.
struct PathClearance {
  /// min over segments and obstacles of |P(s) − c| − r, metres. +inf when there are no
  /// obstacles or the path is empty (nothing to hit). NaN when an obstacle's centre does not have
  /// the path's dimension (a caller error; validated problems never have it).
  double clearance = std::numeric_limits<double>::infinity();
  /// Where: segment index, its parameter s, and the obstacle's index; -1 when clearance is not
  /// finite.
  int segment = -1;
  double parameter = 0.0;
  int obstacle = -1;
};
PathClearance pathClearance(const Path& path, std::span<const Obstacle> obstacles);

/// The clearance of one point: min over obstacles of |p − c| − r (+inf without obstacles), with
/// the obstacle's index in `obstacle` (-1 without obstacles).
double pointClearance(const Point& p, std::span<const Obstacle> obstacles, int* obstacle = nullptr);

/// The harness's rule: a path is collision-free when its clearance is > 0. Touching an obstacle
/// (clearance exactly 0) counts as a collision; no obstacles (+inf) is collision-free; NaN is not.
inline bool isCollisionFree(double clearance) {
  return clearance > 0.0;
}

}  // namespace smoothbench
