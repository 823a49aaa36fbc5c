// Differential geometry of a single Bézier curve, exact where the math allows.
//   κ(t) = |P'×P''| / |P'|³  (2D: |x'y'' − y'x''| / |P'|³), speed |P'(t)|.
// The maximum of κ over [0, 1] is found from the roots of its derivative's numerator:
//   2D: 2N'S − 3NS' with N = x'y'' − y'x'', S = |P'|²   (Bernstein degree 4n − 6)
//   3D: C'S − 3CS'  with C = |P'×P''|²                  (Bernstein degree 6n − 9)
// built in Bernstein form and isolated by subdivision; κ is evaluated there and at both ends.
#pragma once

#include "solvers/bezier.hpp"

namespace smoothbench {

double curvatureAt(const BezierCurve& curve, double t);
double speedAt(const BezierCurve& curve, double t);

struct CurveExtremum {
  double value = 0.0;
  double t = 0.0;
};

/// True maximum of κ over [0, 1] and where it occurs. Where the speed vanishes κ is unbounded:
/// value is +inf and t that parameter.
CurveExtremum maxCurvature(const BezierCurve& curve);
/// Minimum of |P'| over [0, 1] (roots of S'), to flag degenerate curves.
CurveExtremum minSpeed(const BezierCurve& curve);

}  // namespace smoothbench
