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

#include "solvers/bezier.hpp"
#include "solvers/quadrature.hpp"

namespace smoothbench {

QuadratureEstimate arcLength(const BezierCurve& curve);
QuadratureEstimate bendingEnergy(const BezierCurve& curve);
QuadratureEstimate totalCurvature(const BezierCurve& curve);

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
