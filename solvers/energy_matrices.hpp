// Energy matrices Q_k of the internal energies E_k[P] = ∫0^1 |P^(k)(t)|² dt of a degree-n Bézier
// curve, in closed form (no quadrature):
//   E_k = Σ_ij (p_i · p_j) Q_k[i][j],   Q_k = (n!/(n−k)!)² · D_kᵀ G_{n−k} D_k,
// (internalEnergy evaluates the same form factored, on the differences D_k p; see below)
// with D_k the k-th forward-difference matrix ((n−k+1)×(n+1)) and G_m the Bernstein Gram matrix
//   G_m[i][j] = ∫0^1 B_{i,m} B_{j,m} dt = C(m,i) C(m,j) / ((2m+1) C(2m,i+j)).
// k = 1 stretching, 2 bending, 3 jerk, 4 snap.
#pragma once

#include <Eigen/Core>

#include "solvers/types.hpp"

namespace smoothbench {

inline constexpr int kMaxEnergyOrder = 4;

using EnergyMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   kMaxDegree + 1, kMaxDegree + 1>;

/// Q_k for degree n, 1 ≤ n ≤ kMaxDegree, 1 ≤ k ≤ kMaxEnergyOrder. For k > n the matrix is zero.
/// Computed once for all (n, k) on first use (thread-safe) and returned by reference. Assembled
/// in long double, so each entry is within a few ulps of the exact rational value. n = 0 gives
/// a 1×1 zero matrix; any other argument out of range is a programming error and throws
/// std::out_of_range.
const EnergyMatrix& energyMatrix(int degree, int order);

/// E_k of a curve given by its control points (rows = degree + 1), 1 ≤ k ≤ kMaxEnergyOrder,
/// not from Q_k (whose quadratic form in the raw points cancels: ~7 digits lost 1e4 from the
/// origin, and negative values on lines) but as the sum of squares
///   E_k = (n!/(n−k)!)² Σ_c |L_mᵀ (Δ^k p)_c|²,  G_{n−k} = L_m L_mᵀ (Cholesky, long double),
/// so E_k ≥ 0 and translation invariant by construction, with an error ≤ ~1e−16 of its scale
/// (n!/(n−k)!)² max_i |Δ^k p_i|² (an upper bound of E_k). k > n gives 0; a degree or order out of
/// range throws std::out_of_range.
double internalEnergy(const ControlPoints& points, int order);

}  // namespace smoothbench
