// Numerical integration on an interval.
//  - Fixed Gauss–Legendre rules (for optimizers: smooth, differentiable, fast).
//  - Adaptive Gauss–Kronrod 7–15 with an error estimate (for metrics: accurate to ~1e−13 relative).
#pragma once

#include <functional>
#include <vector>

namespace smoothbench {

struct QuadratureRule {
  std::vector<double> nodes;    // in [0, 1]
  std::vector<double> weights;  // sum to 1
};

/// Composite Gauss–Legendre rule on [0, 1]: `points` nodes on each of `intervals` equal pieces.
/// Nodes computed once per (points, intervals) by Newton on Legendre polynomials.
const QuadratureRule& gaussLegendreRule(int points, int intervals);

struct QuadratureEstimate {
  double value = 0.0;
  double error_estimate = 0.0;  // |G7 − K15| summed over final subintervals
  int evaluations = 0;
};

/// The Gauss–Kronrod 7–15 pair on [−1, 1] that integrateAdaptive uses: the 15 Kronrod nodes in
/// ascending order with their Kronrod weights, and the Gauss weights of the same nodes (0 at the
/// 8 nodes that are not Gauss nodes). For integrators of several functions at once.
struct GaussKronrod15 {
  double nodes[15];
  double kronrod[15];
  double gauss[15];
};
const GaussKronrod15& gaussKronrod15();

/// ∫a^b f, adaptive Gauss–Kronrod 7–15, bisecting the worst subinterval until the estimated error
/// ≤ max(absolute_tolerance, relative_tolerance·|value|) or max_subintervals is reached.
QuadratureEstimate integrateAdaptive(const std::function<double(double)>& f, double a, double b,
                                     double relative_tolerance = 1e-14,
                                     double absolute_tolerance = 0.0, int max_subintervals = 400);

}  // namespace smoothbench
