// The exact (intrinsic) functionals of a Bézier curve, as distinct from the internal energies E_k:
//   arc length       L      = ∫0^1 |P'| dt
//   bending energy   ∫κ² ds = ∫0^1 |P'×P''|² / |P'|⁵ dt
//   total curvature  ∫|κ| ds = ∫0^1 |P'×P''| / |P'|² dt
// E_2 equals ∫κ² ds only for arc-length parametrized curves: the names are kept apart.
//
// Two flavours: adaptive (accurate, with an error estimate; used by the harness's metrics) and
// fixed-rule with gradients with respect to the control points (used by the optimizing
// baselines, which must minimize exactly what the harness measures).
#pragma once

#include <string>

#include "solvers/bezier.hpp"
#include "solvers/quadrature.hpp"

namespace smoothbench {

/// An adaptive functional's value with its quadrature error estimate and an accuracy verdict.
struct CurveIntegral {
  double value = 0.0;
  double error_estimate = 0.0;  // summed |G7 − K15| over the final subintervals
  int evaluations = 0;
  /// Empty when `value` meets kMetricRelativeAccuracy (solvers/curve_geometry.hpp); else why not.
  std::string inaccuracy;
};

/// Near-cusps (see solvers/curve_geometry.hpp for the thresholds on the minimum speed): the
/// pieces around every slow speed minimum are geometric panels integrated in long double, so a
/// spike of any width above kResolvedSpeedRelative is resolved. At a stop (P' = 0 to working
/// precision) ∫κ² ds is +inf (κ ~ 1/|t − t0| there), marked inaccurate when P'' ∥ P''' leaves its
/// divergence undecided; length and ∫|κ| ds stay finite (the integrands are bounded; ∫|κ| ds
/// leaves out the tangent's jump at a cusp). Straight curves give exactly 0 for both integrals
/// of κ. A value is marked inaccurate for an unresolved near-cusp or when the quadrature's error
/// estimate exceeds 1e−7 of it.
CurveIntegral arcLength(const BezierCurve& curve);
CurveIntegral bendingEnergy(const BezierCurve& curve);
CurveIntegral totalCurvature(const BezierCurve& curve);

/// The three above of one curve, as the harness measures them: the same definitions, rules and
/// tolerances, but the slow speed minima found once and, for a curve without them, one adaptive
/// pass whose every node evaluates P' and P'' once for all three integrands (each functional's
/// error estimate within 1e−13 of its value; the panels split where ∫|κ| ds needs it).
struct CurveFunctionals {
  CurveIntegral length;
  CurveIntegral bending_energy;
  CurveIntegral total_curvature;
};
CurveFunctionals curveFunctionals(const BezierCurve& curve);

/// Speed floor of the fixed-rule functionals, relative to the control-polygon length: they use
/// √(|P'|² + floor²) for |P'|, smooth and finite (values and gradients) as |P'| → 0, and a
/// relative change of ~floor²/|P'|² (≈ 1e−18) elsewhere. A curve collapsed to one point gives 0.
inline constexpr double kSpeedFloorRelative = 1e-9;

/// L on a fixed rule; when `gradient` is non-null it receives ∂L/∂p_i (same shape as the points).
double arcLengthFixed(const ControlPoints& points, const QuadratureRule& rule,
                      ControlPoints* gradient);
/// ∫κ² ds on a fixed rule; gradient as above.
double bendingEnergyFixed(const ControlPoints& points, const QuadratureRule& rule,
                          ControlPoints* gradient);

}  // namespace smoothbench
