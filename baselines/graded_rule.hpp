// The fixed quadrature rules of the optimizing baselines (exact-bending, exact-length).
//
// endGradedGaussLegendreRule: composite 16-point Gauss–Legendre on pieces graded geometrically
// towards both ends: on [0, ½] the breakpoints are 0, 2⁻⁷, 2⁻⁶, ..., 2⁻², then [¼, ½] in two equal
// pieces; mirrored on [½, 1] (16 pieces, 256 nodes). Why graded: away from the optimum (e.g. at
// the linear initial guess, or curves like the E1 minimizer of degree ≥ 12) the curvature of a
// high-degree Bézier curve peaks within ~1/n of the ends, where equal pieces resolve it poorly.
// Measured against the adaptive metrics on composite curves of degrees 5..20: ∫κ²ds within
// ~5e−14 (relative) near the bending optimum and ~2e−8 on the roughest E1 minimizers; arc length
// within ~2e−11.
//
// curveAdaptedGaussLegendreRule: the end-graded breakpoints, pieces then bisected while a
// piece's 16-point value and the sum over its two halves differ by more than `tolerance`
// (absolute). For integrands no fixed rule resolves: the speed |P'| of a length minimizer has a
// kink where it reaches zero, and high-degree minimizers can have wildly varying speed near
// the ends.
#pragma once

#include <functional>
#include <vector>

#include "solvers/quadrature.hpp"

namespace smoothbench {

/// Built once; nodes in (0, 1), weights sum to 1.
const QuadratureRule& endGradedGaussLegendreRule();

/// Rule adapted to f on [0, 1] (see above); at most `max_pieces` pieces (bisection stops there,
/// worst pieces first not guaranteed). Nodes in [0, 1], weights sum to 1.
QuadratureRule curveAdaptedGaussLegendreRule(const std::function<double(double)>& f,
                                             double tolerance, int max_pieces);

}  // namespace smoothbench
