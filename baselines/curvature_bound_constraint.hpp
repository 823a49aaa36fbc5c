// The curvature bound κ(t) ≤ K at one parameter t, with exact derivatives with respect to the
// movable control points (the constraints of bounded-curvature).
//
// With a = P'(t), c = P''(t) (both linear in the control points), the bound in polynomial form is
//   |a×c|² − K²|a|⁶ ≤ 0,
// a polynomial of degree 6 in the control points. It is κ(t) ≤ K wherever a ≠ 0, but it also
// holds (0 ≤ 0) where the speed vanishes, and near a cusp the violation at nearby parameters is
// tiny (~(t − t*)⁴): a length minimizer drives the curve into cusps between and at the sampled
// parameters, where the polynomial form is degenerate (zero gradient) and Ipopt stalls or
// reports a false local infeasibility (seen on the default corpus). So the constraint used is the
// polynomial form divided by K²|a|⁶ (positive wherever it is defined):
//   h = N / (K² A³) − 1 = κ(t)²/K² − 1 ≤ 0,   N = |a×c|² = A C − D²,  A = |a|², C = |c|², D = a·c
// (Lagrange identity; valid in 2D, where a×c is the scalar a_x c_y − a_y c_x, and in 3D). It is
// O(1) near the bound, the same set where a ≠ 0, and unbounded as the speed vanishes, so zero speed
// is excluded instead of admitted. The value uses the cross product itself (no cancellation in
// A C − D²). Derivatives, with w = A⁻³:
//   ∇_a N = 2C a − 2D c,  ∇_c N = 2A c − 2D a,
//   N_aa = 2C I − 2 c cᵀ,  N_ac = 4 a cᵀ − 2 c aᵀ − 2D I,  N_cc = 2A I − 2 a aᵀ,
//   ∇_a w = −6A⁻⁴ a,  w_aa = −6A⁻⁴ I + 48A⁻⁵ a aᵀ,
//   K² ∇_a h = w ∇_a N + N ∇_a w,  K² ∇_c h = w ∇_c N,
//   K² h_aa = w N_aa + ∇_a N ∇_a wᵀ + ∇_a w ∇_a Nᵀ + N w_aa,
//   K² h_ac = w N_ac + ∇_a w ∇_c Nᵀ,  K² h_cc = w N_cc,
// and by the chain rule, for movable points k, l with b'_k = B'_{k,n}(t), b''_k = B''_{k,n}(t),
// the (k, l) block of the Hessian is b'_k b'_l h_aa + b'_k b''_l h_ac + b''_k b'_l h_acᵀ +
// b''_k b''_l h_cc. h is dimensionless.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "baselines/movable_coordinates.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// Second derivatives of the Bernstein basis,
/// B''_{i,n}(t) = n(n−1) (B_{i−2,n−2}(t) − 2 B_{i−1,n−2}(t) + B_{i,n−2}(t)), i = 0..n (zero for
/// n < 2). Exact zeros where the basis is structurally zero (e.g. i ≥ 3 at t = 0).
std::vector<double> bernsteinBasisSecondDerivatives(int degree, double t);

class CurvatureBoundConstraint {
 public:
  /// Caches B'_{i,n}(t) and B''_{i,n}(t), t in [0, 1].
  CurvatureBoundConstraint(int degree, double t);

  double t() const { return t_; }

  /// True when h does not depend on any movable point of `layout` (e.g. at t = 0 with p0, p1 and
  /// p2 fixed): κ(t) is then decided by the fixed points alone.
  bool isConstant(const MovableCoordinates& layout) const;

  /// h = κ(t)²/K² − 1 at `points` (all rows, degree + 1) for the bound K (kappa_squared = K²,
  /// 1/m²); +inf where P'(t) = 0 (then gradient and Hessian are not written). When non-null,
  /// `gradient` receives ∂h/∂x over the coordinates of `layout` (size() values) and `hessian`
  /// the full symmetric ∂²h/∂x² (size() × size()).
  double evaluate(const ControlPoints& points, const MovableCoordinates& layout,
                  double kappa_squared, double* gradient, Eigen::MatrixXd* hessian) const;

  /// P'(t) at `points`.
  Point velocity(const ControlPoints& points) const;

 private:
  double t_ = 0.0;
  std::vector<double> first_;   // B'_{i,n}(t)
  std::vector<double> second_;  // B''_{i,n}(t)
};

}  // namespace smoothbench
