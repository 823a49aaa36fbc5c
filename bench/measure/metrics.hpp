// PathMetrics: what the harness measures on every solver's path, the same way for all.
//
// Definitions (a path is a sequence of segments, see solvers/path.hpp):
//  length            Σ segment lengths: arcs and lines exact, Bézier by adaptive Gauss–Kronrod
//                    (length_error_estimate is the summed quadrature error estimate).
//  max_curvature     true maximum of κ over the whole path (Bézier: roots of the curvature
//                    derivative's numerator, plus a long double search around every slow speed
//                    minimum; arc: radius/(radius²+b²); line: 0). +inf at a cusp.
//  max_curvature_t   where it occurs, as segment index + local parameter: a one-curve path gives
//                    t ∈ [0, 1], a path of k segments t ∈ [0, k].
//  bending_energy    ∫κ² ds (Bézier adaptive quadrature, split at the speed minima; arc
//                    κ²·length, line 0). +inf at a cusp.
//  total_curvature   ∫|κ| ds.
//  e1, e2, e3        Σ over Bézier segments of E_k = ∫0^1 |P^(k)(t)|² dt on each segment's own
//                    parameter, exact (a sum of squares of the k-th differences of the control
//                    points, see solvers/energy_matrices.hpp); absent when the path has a
//                    non-Bézier segment (E_k depends on the parametrization and is not defined for
//                    arcs and lines).
//  min_speed         min |P'(t)| over Bézier segments (absent when there are none).
//  curvature_jumps   number of joins where |Δ(κN)| = |κ_left·N_left − κ_right·N_right| exceeds
//                    kCurvatureJumpTolerance·max(κ_left, κ_right, kCurvatureJumpFloorRelative·K)
//                    (a G2 break), K = max over the two sides of |P''|/|P'|² (what κ would be
//                    with P'' normal to P'; arcs: K = κ, lines: 0), where a Bézier side's |P''|
//                    counts as at least n(n−1)·max_i |p_{i+1} − p_i| (its control polygon's scale;
//                    a zero-curvature end has P'' = 0 up to rounding of that size). So the
//                    threshold is relative to κ however small κ is (a 100 % jump of 5e−7 1/m
//                    counts), down to a floor of 1e−3 of the pieces' own second-derivative scale,
//                    far above the rounding of κN (~1e−16·K), which keeps near-straight joins
//                    (κ ≈ 0, P'' along P' or vanishing) from counting noise; no floor in metres. max_curvature_jump is the largest
//                    |Δ(κN)|. κN is the curvature vector (N the principal normal), so a reversal
//                    of the turning direction at equal |κ| (an S-join) counts as well.
//                    Joins are between pieces of non-zero length (see zero-length pieces below).
//  max_tangent_jump_deg  largest angle between unit tangents across a join (a G1 break); at an
//                    end where P' = 0 the tangent is the first non-vanishing derivative's
//                    direction.
//  max_join_gap      largest position gap between a segment's end and the next one's start.
//  zero-length pieces (solvers/path.hpp's isZeroLengthSegment: a line with coinciding ends, an
//                    arc with radius·sweep = 0 and no climb, a Bézier curve collapsed to a point)
//                    have no direction and no curvature: the tangent and curvature jumps are taken
//                    between the pieces of non-zero length on either side, the end headings from
//                    the first and last pieces of non-zero length, and discrete_max_curvature
//                    leaves them out (lines and zero-length pieces make a polyline). They still
//                    count for max_join_gap and min_speed. An arc of sweep 0 with a climb is a
//                    vertical line: κ = 0.
//  start/goal errors position error |P − pose| (metres) and heading error (degrees) at both ends;
//                    NaN when the problem's pose has no position of the path's dimension.
//  inaccuracy        empty when every metric meets its stated accuracy, else one clause per
//                    metric that does not: "<metric> = <value> on segment <i>: <reason>", joined
//                    by "; ". The runner then gives the row status `inaccurate_metric` (values
//                    kept, message = this text) and `solve` exits with code 2.
//
// Accuracy (never a silently wrong number): length, max_curvature, bending_energy and
// total_curvature to 1e−6 relative or better (ordinary curves: a few ulps), e1..e3 ≥ 0 and
// translation invariant, to ~1e−16 of their scale (n!/(n−k)!)² max|Δ^k p|². The exceptions are
// decided on the minimum speed relative to the hodograph scale H = max|n(p_{i+1} − p_i)|
// (solvers/curve_geometry.hpp):
//   ≤ 1e−16 (kCuspSpeedRelative)  P' = 0, a cusp or stop: max_curvature and bending_energy are
//                                 +inf (JSON/CSV: null); flagged only when P'' ∥ P''' there
//                                 leaves the divergence undecided.
//   < 1e−10 (kResolvedSpeedRelative)  a near-cusp spike too narrow for long double evaluation:
//                                 max_curvature, bending_energy and total_curvature are
//                                 best estimates and flagged.
// and, for the integrals, an adaptive quadrature whose error estimate exceeds 1e−7 of the value
// (flagged). Curvature below ~1e−13 of the curve's own scale (control points collinear to
// rounding) is reported as 0.
//  clearance         true minimum over the path of |P − c| − r over the problem's obstacles
//                    (circles in 2D, spheres in 3D), metres: negative inside, 0 touching; +inf
//                    without obstacles. Computed by solvers/clearance.hpp's pathClearance, the
//                    function the composite solver's avoidance uses (roots of (P − c)·P' for
//                    Bézier segments, closed forms for lines and arcs, a complete bracketing for
//                    helix arcs).
//  collision_free    clearance > 0: touching an obstacle counts as a collision; true without
//                    obstacles.
//  discrete_max_curvature  for a path made only of line segments (a polyline, where κ is 0 on
//                    every segment and undefined at the vertices; zero-length pieces of any type
//                    are left out, at least one line must remain): the largest curvature of the
//                    circle through three consecutive vertices (discrete_curvature.hpp), 1/m;
//                    empty for any other path. A different quantity from max_curvature,
//                    labelled as such: never compared with a curve's κmax as if it were one.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

inline constexpr double kCurvatureJumpTolerance = 1e-6;
/// Floor of the curvature-jump threshold, relative to the joins' K (see curvature_jumps above).
inline constexpr double kCurvatureJumpFloorRelative = 1e-3;

/// The size of |Δ(κN)| above which a join counts as a curvature jump (see curvature_jumps).
double curvatureJumpThreshold(double kappa_left, double kappa_right, double scale);

struct PathMetrics {
  double length = 0.0;
  double length_error_estimate = 0.0;
  double max_curvature = 0.0;
  double max_curvature_t = 0.0;
  double bending_energy = 0.0;
  double total_curvature = 0.0;
  std::optional<double> e1, e2, e3;
  std::optional<double> min_speed;
  int curvature_jumps = 0;
  double max_curvature_jump = 0.0;
  double max_tangent_jump_deg = 0.0;
  double max_join_gap = 0.0;
  double start_position_error = 0.0;
  double goal_position_error = 0.0;
  double start_heading_error_deg = 0.0;
  double goal_heading_error_deg = 0.0;
  std::string inaccuracy;  // see above; empty when all metrics are accurate
  double clearance = std::numeric_limits<double>::infinity();
  /// Always set by computeMetrics; empty only when read from a file written before the column.
  std::optional<bool> collision_free;
  std::optional<double> discrete_max_curvature;
};

/// Measures a non-empty path against the problem's poses.
PathMetrics computeMetrics(const Path& path, const Problem& problem);

}  // namespace smoothbench
