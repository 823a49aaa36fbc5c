// Differential geometry of a single Bézier curve, exact where the math allows.
//   κ(t) = |P'×P''| / |P'|³  (2D: |x'y'' − y'x''| / |P'|³), speed |P'(t)|.
// The maximum of κ over [0, 1] is found from the roots of its derivative's numerator:
//   2D: 2N'S − 3NS' with N = x'y'' − y'x'', S = |P'|²   (Bernstein degree 4n − 6)
//   3D: C'S − 3CS'  with C = |P'×P''|²                  (Bernstein degree 6n − 9)
// built in Bernstein form and isolated by subdivision; κ is evaluated there and at both ends.
//
// Near-cusps. Where the speed dips to a small fraction r of the speed scale H = max_i |h_i|
// (h_i = n(p_{i+1} − p_i)), κ has a spike of height ~|P''|/|P'|² and parameter width |P'|/|P''|,
// and the expanded numerator above cancels to noise there (relative noise ~ε/r² in 2D, ε/r⁴ in
// 3D). So every local minimum of the speed below kSlowSpeedRelative·H is located in long double
// (solvers/precise_derivatives.hpp) and the curvature around it is scanned on a geometric grid
// and maximized by golden section, κ evaluated directly in long double. Thresholds on r (the
// documented decision, since "P' = 0" cannot be decided exactly from double control points):
//   r ≤ kCuspSpeedRelative      P' = 0 to working precision: a stop. κ = +inf there when the curve
//                               turns at it (P''×P''' ≠ 0); with P'' ∥ P''' κ may stay bounded
//                               and the +inf is marked inaccurate.
//   r < kResolvedSpeedRelative  a near-cusp narrower than long double resolves: the value is the
//                               best estimate and is marked inaccurate.
//   otherwise                   κmax to ≤ 1e−6 relative (in practice a few ulps on ordinary
//   curves).
// A curve whose control points are collinear to 1e−13 of its hodograph (relative cross product)
// counts as straight: κ ≡ 0.
#pragma once

#include <string>
#include <vector>

#include "solvers/bezier.hpp"

namespace smoothbench {

/// Relative accuracy promised for κmax and the curvature integrals unless marked inaccurate.
inline constexpr double kMetricRelativeAccuracy = 1e-6;
/// Minimum speed / H at or below which P' counts as zero (a cusp or a stop). The long double
/// evaluation error of P' is ≤ (2n + 2)·2^−64·H ≈ 2.3e−18·H (n = 20), fifty times below.
inline constexpr double kCuspSpeedRelative = 1e-16;
/// Minimum speed / H below which a near-cusp's curvature spike is not resolved to 1e−6: κ and
/// ∫κ² ds there scale like 1/|P'|², so the relative error is ~4·2.3e−18/r (≤ 1e−7 above this).
inline constexpr double kResolvedSpeedRelative = 1e-10;
/// Speed minima below this fraction of H get the local treatment described above.
inline constexpr double kSlowSpeedRelative = 0.05;

double curvatureAt(const BezierCurve& curve, double t);
double speedAt(const BezierCurve& curve, double t);

struct CurveExtremum {
  double value = 0.0;
  double t = 0.0;
  /// Empty when `value` meets kMetricRelativeAccuracy; else why not, in words.
  std::string inaccuracy;
};

/// A local minimum of the speed on [0, 1] (an end counts when the speed grows away from it).
struct SpeedMinimum {
  long double t = 0.0L;       // located in long double (the root of P'·P'')
  double speed = 0.0;         // |P'(t)|
  double relative = 0.0;      // speed / H (0 for a curve collapsed to a point)
  double acceleration = 0.0;  // |P''(t)|
  double width = 0.0;  // speed / |P''(t)|: parameter width of the curvature spike (+inf if P'' = 0)
  bool stop = false;   // relative ≤ kCuspSpeedRelative
  /// At a stop: κ → ∞ there (P''×P''' clearly non-zero), so ∫κ² ds diverges too.
  bool curvature_unbounded = false;
};

/// Every local minimum of the speed, ascending in t; empty for degree 0.
std::vector<SpeedMinimum> speedMinima(const BezierCurve& curve);
/// The minima below kSlowSpeedRelative·H only; a cheap bound (the hodograph's control points
/// projected on their mean direction) skips the search when the speed cannot get that low.
std::vector<SpeedMinimum> slowSpeedMinima(const BezierCurve& curve);
/// True when the control points are collinear (relative cross products ≤ 1e−13): κ ≡ 0.
bool isStraight(const BezierCurve& curve);
/// The sentence explaining an inaccurate near-cusp or degenerate stop, "" when `slow` has none.
std::string nearCuspInaccuracy(const std::vector<SpeedMinimum>& slow);

/// True maximum of κ over [0, 1] and where it occurs. At a cusp or stop (see above) value is
/// +inf and t that parameter; straight curves give 0.
CurveExtremum maxCurvature(const BezierCurve& curve);
/// Minimum of |P'| over [0, 1] (roots of S', refined in long double), to flag degenerate curves.
CurveExtremum minSpeed(const BezierCurve& curve);

}  // namespace smoothbench
