// The optimization variables of the optimizing Bézier baselines (exact-bending, exact-length): a
// flat vector x of metres mapped to the control points of every segment of the path.
//  - One curve (no waypoints): the movable coordinates of the problem's BezierTemplate
//    (MovableCoordinates: x[k·dim + c] = coordinate c of the k-th movable point); the fixed rows
//    are never written, so they stay the template's bit for bit.
//  - A chain through waypoints: the free points z of the chain parametrization
//    (solvers/bezier_chain.hpp), the same unknowns the composite solver's joint solve ranges over,
//    flattened point by point (x[k·dim + c] = z(k, c)). Every x is a chain that is C2 at every
//    waypoint, passes through it and meets every fixed heading, start and goal.
// A functional F = Σ_s F_s(X_s) of the segments' control points has the gradient
// gatherGradient({∂F_s/∂X_s}) over x (for a chain the chain rule Σ_s C_sᵀ ∂F_s/∂X_s).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "baselines/movable_coordinates.hpp"
#include "solvers/bezier_chain.hpp"
#include "solvers/composite_energy.hpp"
#include "solvers/expected.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

class BezierVariables {
 public:
  /// One curve; the movable rows of `bezier.points` are the start.
  static BezierVariables curve(BezierTemplate bezier);
  /// A chain through waypoints, starting at `start` (freePointCount() × dim).
  static BezierVariables chain(ChainParametrization chain, const FreePoints& start);

  bool isChain() const { return chain_.has_value(); }
  /// Number of scalar unknowns.
  int size() const;
  int dim() const { return dim_; }
  int degree() const { return degree_; }
  int segmentCount() const { return chain_ ? chain_->segmentCount() : 1; }
  /// x at the start.
  const std::vector<double>& start() const { return start_; }
  /// Length scale in metres: the largest distance between two fixed control points of the same
  /// segment, over the segments (1 with fewer than two distinct ones); for one curve
  /// fixedPointScale. For a chain about its longest leg, not the extent of the whole path (a
  /// control point moves within its segment). Makes gradient norms dimensionless and sets the
  /// optimizers' variable scaling, smoothing and runaway extent.
  double scale() const { return scale_; }

  /// Every segment's control points at `x` (size() values).
  std::vector<ControlPoints> segmentsAt(const double* x) const;
  /// The same into `segments`, which must be segmentsAt(...) output or empty (one curve: only
  /// the movable rows are written).
  void scatter(const double* x, std::vector<ControlPoints>& segments) const;
  /// ∂F/∂x (size() values into `out`) of F = Σ_s F_s from the per-segment gradients ∂F_s/∂X_s
  /// (each (degree + 1) × dim).
  void gatherGradient(const std::vector<ControlPoints>& gradients, double* out) const;

  /// One curve: its movable coordinates; null for a chain.
  const MovableCoordinates* movable() const { return movable_ ? &*movable_ : nullptr; }
  /// A chain: its parametrization; null for one curve.
  const ChainParametrization* chainMap() const { return chain_ ? &*chain_ : nullptr; }

 private:
  int degree_ = 0;
  int dim_ = 2;
  double scale_ = 1.0;
  std::vector<double> start_;
  std::optional<MovableCoordinates> movable_;
  ControlPoints template_points_;  // one curve: the fixed rows (and the start)
  std::optional<ChainParametrization> chain_;
};

/// The variables of `problem` with the start chosen by the "init" parameter (initial_guess.hpp):
/// one curve: startingTemplate; a chain: kInitLinear = the chain's startingPoint() (free points
/// on the chords of their segments), kInitComposite = the composite joint solve with
/// `composite_weights`. Errors are the template's, the chain's (e.g. degree below 5 with
/// waypoints) or the start's ("init = composite: ..." when that system is singular).
Expected<BezierVariables> startingVariables(const Problem& problem, std::string_view init,
                                            const CompositeWeights& composite_weights);

}  // namespace smoothbench
