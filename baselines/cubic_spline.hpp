// The textbook C2 interpolating cubic spline through a sequence of points, chord-length
// parametrized and clamped at both ends (de Boor, "A Practical Guide to Splines", ch. IV).
//
// Points x_0 … x_m (m ≥ 1, consecutive points distinct), chords h_i = |x_{i+1} − x_i|, knots
// u_0 = 0, u_{i+1} = u_i + h_i. S is a cubic on each [u_i, u_{i+1}], S(u_i) = x_i, C2 at the
// interior knots, S'(u_0) and S'(u_m) given. The knot derivatives m_i = S'(u_i) solve the
// tridiagonal system (i = 1 … m − 1)
//   h_i m_{i−1} + 2 (h_{i−1} + h_i) m_i + h_{i−1} m_{i+1} = 3 (h_i δ_{i−1} + h_{i−1} δ_i),
//   δ_i = (x_{i+1} − x_i) / h_i,
// (strictly diagonally dominant: the Thomas algorithm needs no pivoting). Segment i as a cubic
// Bézier curve in its own parameter t = (u − u_i)/h_i:
//   b0 = x_i, b1 = x_i + h_i m_i / 3, b2 = x_{i+1} − h_i m_{i+1} / 3, b3 = x_{i+1},
// so P_i'(t) = h_i S'(u) and P_i''(t) = h_i² S''(u): C2 in u, in general not in each segment's own
// t.
#pragma once

#include <vector>

#include "solvers/path.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// The spline's segments as cubic Bézier curves. `start_derivative` = S'(u_0) and
/// `end_derivative` = S'(u_m), in metres per metre of chord length (a unit vector is unit speed).
/// The caller guarantees ≥ 2 points of one dimension with distinct consecutive points.
Path clampedCubicSpline(const std::vector<Point>& points, const Point& start_derivative,
                        const Point& end_derivative);

}  // namespace smoothbench
