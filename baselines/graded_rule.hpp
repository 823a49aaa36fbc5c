// The fixed quadrature rule of the optimizing baselines (exact-bending, exact-length).
//
// Composite 16-point Gauss–Legendre on pieces graded geometrically towards both ends: on [0, ½]
// the breakpoints are 0, 2⁻⁷, 2⁻⁶, ..., 2⁻², then [¼, ½] in two equal pieces; mirrored on
// [½, 1] (16 pieces, 256 nodes). Why graded: away from the optimum (e.g. at the linear initial
// guess, or curves like the E1 minimizer of degree ≥ 12) the curvature of a high-degree Bézier
// curve peaks within ~1/n of the ends, where equal pieces resolve it poorly. Measured against the
// adaptive metrics on composite curves of degrees 5..20: ∫κ²ds within ~5e−14 (relative) near the
// bending optimum and ~2e−8 on the roughest E1 minimizers; arc length within ~2e−11.
#pragma once

#include "solvers/quadrature.hpp"

namespace smoothbench {

/// Built once; nodes in (0, 1), weights sum to 1.
const QuadratureRule& endGradedGaussLegendreRule();

}  // namespace smoothbench
