// The optimization variables of the Bézier baselines: the movable control points of a
// BezierTemplate, flattened point by point, x[k·dim + c] = coordinate c of the k-th movable point
// (in index order). Fixed rows are never written, so a result keeps the fixed points bit for bit.
#pragma once

#include <vector>

#include "solvers/problem.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

class MovableCoordinates {
 public:
  MovableCoordinates(int degree, int dim, MovableMask movable);

  int size() const { return static_cast<int>(indices_.size()) * dim_; }
  int dim() const { return dim_; }
  /// Control-point indices of the movable points, ascending.
  const std::vector<int>& indices() const { return indices_; }

  /// The movable rows of `points`, flattened.
  std::vector<double> gather(const ControlPoints& points) const;
  /// Writes `x` (size() values) into the movable rows of `points`.
  void scatter(const double* x, ControlPoints& points) const;
  /// The movable rows of a full gradient (same shape as the points), flattened into `out`.
  void gatherGradient(const ControlPoints& gradient, double* out) const;

 private:
  int dim_ = 2;
  std::vector<int> indices_;
};

/// Length scale of a template: the largest distance between two fixed points (1 when there are
/// fewer than two distinct fixed points). Makes gradient norms dimensionless in messages/tests.
double fixedPointScale(const BezierTemplate& bezier);

}  // namespace smoothbench
