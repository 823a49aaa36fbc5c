// Exact Hessian of the fixed-rule arc length with respect to the movable control points.
//
// L = Σ_q w_q |v_q|, v_q = P'(t_q) = Σ_i b_i'(t_q) p_i, u_q = v_q / |v_q|, so
//   ∂²L / ∂p_i ∂p_j = Σ_q w_q b_i'(t_q) b_j'(t_q) (I − u_q u_qᵀ) / |v_q|,
// a positive semi-definite matrix (L is convex in the control points). |v_q| is floored at
// `speed_floor` (the caller passes kSpeedFloorRelative · scale, as in exact_functionals) and
// u_q is taken as zero where v_q = 0, so the result stays finite as |P'| → 0.
//
// smoothedLength: the smoothed length L_ε = Σ_q w_q s_q, s_q = √(|v_q|² + ε²), which exact-length
// minimizes in a continuation ε → 0 (L ≤ L_ε ≤ L + ε, and L_ε is smooth and convex with a
// Hessian bounded by 1/ε, while L has a kink wherever the speed reaches zero). Its derivatives
// are exact: ∂L_ε/∂p_i = Σ_q w_q b_i'(t_q) v_q / s_q and
//   ∂²L_ε / ∂p_i ∂p_j = Σ_q w_q b_i'(t_q) b_j'(t_q) (I / s_q − v_q v_qᵀ / s_q³).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "baselines/movable_coordinates.hpp"
#include "solvers/quadrature.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// Derivatives of the Bernstein basis, B'_{i,n}(t) = n (B_{i−1,n−1}(t) − B_{i,n−1}(t)), i = 0..n.
std::vector<double> bernsteinBasisDerivatives(int degree, double t);

class ArcLengthHessian {
 public:
  /// Caches B'_{i,n} at the rule's nodes.
  ArcLengthHessian(int degree, const QuadratureRule& rule);

  /// The Hessian over the coordinates of `layout` (size() × size(), ordering as in
  /// MovableCoordinates), at the control points `points` (all rows, degree + 1).
  Eigen::MatrixXd movableHessian(const ControlPoints& points, const MovableCoordinates& layout,
                                 double speed_floor) const;

  /// L_ε at `points` (metres); when non-null, `gradient` receives its gradient over the
  /// coordinates of `layout` (size() values) and `hessian` its Hessian (size() × size()).
  double smoothedLength(const ControlPoints& points, const MovableCoordinates& layout,
                        double epsilon, double* gradient, Eigen::MatrixXd* hessian) const;

 private:
  const QuadratureRule* rule_;
  std::vector<std::vector<double>> basis_derivative_;  // [node][control point]
};

}  // namespace smoothbench
