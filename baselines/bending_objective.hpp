// exact-bending's objective as NLopt sees it (baselines/exact_bending.cpp): Σ over the segments
// of ∫κ²ds on a fixed rule, with the near-cusp, runaway and (for a chain) trust-radius rules of
// that file's top comment; and the measurements of a point the restarts are decided by.
#pragma once

#include <limits>
#include <vector>

#include "baselines/bezier_variables.hpp"
#include "solvers/quadrature.hpp"

namespace smoothbench {

// The objective NLopt calls, in dimensionless units: NLopt sees x̃ = x / x_scale and
// f̃ = f · value_scale (value_scale ≈ 1 / f at the start of a run), so that its internal absolute
// tolerances (e.g. LBFGS's gradient test) act like relative ones whatever the problem's size.
// Remembers the best finite point (true units) so that any stop, including an exception out of
// optimize(), can report it.
struct BendingObjective {
  // A stop is checked against the adaptive bendingEnergy; if the fixed rule disagrees by more than
  // this (relative), the run continues on a fine uniform rule (16 × 128 = 2048 nodes).
  static constexpr double kRuleAgreement = 1e-9;
  // After this many non-finite objective values the run is stopped (numerical failure).
  static constexpr long kMaxNonFiniteEvaluations = 20;
  // Value reported to NLopt in place of a non-finite objective, so that line searches back off.
  static constexpr double kNonFiniteSubstitute = 1e300;
  // A candidate whose exact minimum speed is below this fraction of its mean speed (= L) is a
  // near-cusp: its curvature spike can fall between the fixed rule's nodes (the rule then sees a
  // tiny ∫κ²ds where the true value is huge), so its value is the adaptive bendingEnergy.
  static constexpr double kNearCuspSpeedRelative = 0.1;
  // ∫κ²ds scales like 1/size: on some problems (e.g. a U-turn) it decreases towards 0 as the curve
  // grows without bound, and has no minimizer. A candidate whose control points reach farther than
  // this many fixed-point scales from the first point stops the run (status not_converged).
  static constexpr double kRunawayExtent = 1e3;
  // A chain's start can have near-cusps (uneven RRT* legs), whose huge gradients send the first
  // line-search trials far out although the descent itself does not run away. So in a chain a
  // candidate beyond kRunawayExtent is valued kNonFiniteSubstitute (the line search backs off), and
  // the run stops as a runaway only when a point that lowered the best value lies beyond
  // kRunawayBestExtent fixed-point scales. (One curve keeps the rule above.)
  static constexpr double kRunawayBestExtent = 1e2;
  // In a chain a candidate farther than this many fixed-point scales from the best point so far
  // (Euclidean norm over z) is rejected the same way: a trust radius, so that the huge first steps
  // out of a near-cusp start are cut back by the line search instead of leaping to a far region.
  static constexpr double kChainTrialRadius = 1.0;

  const BezierVariables* variables = nullptr;
  const QuadratureRule* rule = nullptr;
  const QuadratureRule* fine_rule = nullptr;  // gradient of a near-cusp candidate
  double x_scale = 1.0;
  double value_scale = 1.0;
  std::vector<ControlPoints> segments;  // overwritten per evaluation
  std::vector<ControlPoints> gradients;
  std::vector<double> x;  // true units
  long evaluations = 0;
  long non_finite = 0;
  long near_cusp = 0;    // segment evaluations valued by the adaptive bendingEnergy
  bool runaway = false;  // a candidate reached kRunawayExtent (chain: kRunawayBestExtent)
  // A chain: far trials are rejected (kRunawayBestExtent, kChainTrialRadius) and slow segments
  // are valued on the fine rule (chainSegmentValue).
  bool chain = false;
  long far_trials = 0;  // chain: candidates rejected (kRunawayExtent, kChainTrialRadius)
  std::vector<double> best_x;
  double best_value = std::numeric_limits<double>::infinity();

  double evaluate(const double* scaled_x, double* scaled_grad);

  // One segment's ∫κ²ds on the rule, or on the adaptive quadrature for a near-cusp.
  double segmentValue(const ControlPoints& points, ControlPoints* gradient);

  // A segment of a chain: on the rule, or if it is slow (the near-cusp test above) on the fine
  // rule, value and gradient alike. Why not the adaptive value as for one curve: the minimizer of
  // a chain can have a genuinely slow segment (a near-stop on a nearly straight stretch, where
  // ∫κ²ds stays small; C2 in the segments' own parameters ties their speeds), and there a value
  // from one rule and a gradient from another keep the optimizer from converging. The adaptive
  // value (so that line searches back off) only where even the fine rule misses the spike.
  double chainSegmentValue(const ControlPoints& points, ControlPoints* gradient);

  static double call(unsigned, const double* x, double* grad, void* data) {
    return static_cast<BendingObjective*>(data)->evaluate(x, grad);
  }
};

struct Stationarity {
  double value = 0.0;
  double gradient_norm = 0.0;      // Euclidean, over the movable coordinates
  double relative_gradient = 0.0;  // gradient_norm · scale / max(value, 1/scale)
};

// At x on the objective's rule; for a chain on the objective itself (slow segments on the fine
// rule), so that the stationarity test judges the function that was minimized.
Stationarity measure(const BezierVariables& variables, BendingObjective& objective,
                     const std::vector<double>& x, double scale);

// Σ_s ∫κ²ds by the adaptive quadrature (the harness's value), and on a fixed rule.
double adaptiveBending(const std::vector<ControlPoints>& segments);
double fixedRuleBending(const std::vector<ControlPoints>& segments, const QuadratureRule& rule);
// The objective's value at `segments` without a gradient (a chain: chainSegmentValue).
double objectiveBending(const std::vector<ControlPoints>& segments, BendingObjective& objective);

}  // namespace smoothbench
