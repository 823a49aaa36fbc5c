// Bézier curves of degree 0..kMaxDegree in 2D or 3D.
//
// P(t) = Σ_i p_i B_{i,n}(t), B_{i,n}(t) = C(n,i) t^i (1−t)^(n−i), t ∈ [0, 1].
// The k-th derivative is again a Bézier curve (the hodograph):
//   P^(k)(t) = n!/(n−k)! · Σ_i (Δ^k p)_i B_{i,n−k}(t),  Δ the forward difference.
// End properties: P(0) = p0, P'(0) = n(p1 − p0), P''(0) = n(n−1)(p2 − 2p1 + p0), mirrored at t = 1.
#pragma once

#include <utility>

#include "solvers/types.hpp"

namespace smoothbench {

class BezierCurve {
 public:
  BezierCurve() = default;
  /// Takes ownership of `points` (rows = degree + 1 ≥ 1, cols = dimension 2 or 3). The caller
  /// guarantees the sizes (checked by debug assertions); problem loading validates user input.
  explicit BezierCurve(const ControlPoints& points);
  explicit BezierCurve(ControlPoints&& points);  // one copy fewer (the storage is inline)

  int degree() const { return static_cast<int>(points_.rows()) - 1; }
  int dim() const { return static_cast<int>(points_.cols()); }
  const ControlPoints& controlPoints() const { return points_; }
  Point controlPoint(int i) const { return points_.row(i).transpose(); }

  /// P(t) by de Casteljau (numerically stable for t in [0, 1]; extrapolates outside).
  Point evaluate(double t) const;
  /// P^(order)(t); order 0 is evaluate(t); order > degree gives the zero vector.
  Point derivative(double t, int order) const;
  /// The k-th hodograph as a curve of degree max(n − k, 0); order > degree gives a zero curve.
  BezierCurve hodograph(int order = 1) const;
  /// de Casteljau subdivision at t: the pieces over [0, t] and [t, 1], each of the same degree.
  std::pair<BezierCurve, BezierCurve> split(double t) const;
  /// The same curve written with degree + 1 (degree < kMaxDegree).
  BezierCurve elevated() const;

  Point startPoint() const { return controlPoint(0); }
  Point endPoint() const { return controlPoint(degree()); }
  /// P^(k)(0) and P^(k)(1) from the end control points only (end properties).
  Point startDerivative(int order) const;
  Point endDerivative(int order) const;

 private:
  ControlPoints points_;
};

/// Falling factorial n!/(n−k)! as a double (exact for the sizes used here).
double fallingFactorial(int n, int k);
/// Binomial coefficient C(n, k) as a double (exact up to n ≈ 60).
double binomial(int n, int k);

}  // namespace smoothbench
