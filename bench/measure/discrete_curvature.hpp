// Discrete curvature of a polyline, for paths where the curvature of the curve itself says nothing
// (a polyline has κ = 0 on its segments and is not even G1 at its vertices).
//
// At each interior vertex p_i of the polyline p_0 … p_m (the segments' starts, then the last end)
// the circle through p_{i−1}, p_i, p_{i+1} has curvature
//   κ_i = 2 |a × b| / (|a| |b| |a + b|),  a = p_i − p_{i−1}, b = p_{i+1} − p_i
// (= 4 · triangle area / product of its sides). Units 1/m. Zero-length pieces of any type
// (solvers/path.hpp's isZeroLengthSegment) are left out, so the vertices on either side of one
// are consecutive; a full reversal (a + b = 0) gives +inf.
#pragma once

#include <optional>

#include "solvers/path.hpp"

namespace smoothbench {

/// max_i κ_i over the interior vertices (0 for one segment, or when every vertex is skipped), for
/// a non-empty path made only of line segments and zero-length pieces; empty otherwise (arcs or
/// Bézier segments of non-zero length: the curve's own curvature applies).
std::optional<double> discreteMaxCurvature(const Path& path);

/// κ of the circle through three points (the formula above); +inf for a reversal, empty when two
/// consecutive points coincide.
std::optional<double> threePointCurvature(const Point& previous, const Point& vertex,
                                          const Point& next);

}  // namespace smoothbench
