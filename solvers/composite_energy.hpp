// The composite-energy method (Cao et al. 2025, sections 3–4): the movable control points of a
// Bézier curve minimize
//   E = w1·E1 + w2·E2 + w3·E3 + w4·E4,   E_k = ∫0^1 |P^(k)(t)|² dt,
// a quadratic in the control points. Splitting indices into movable M and fixed F, the unique
// minimizer solves Q_MM X_M = −Q_MF P_F (one matrix, one right-hand side per coordinate), where
// Q = Σ w_k Q_k (energy_matrices.hpp). Q_MM is positive definite iff the minimizer is unique.
//
// With (n, M, w) fixed the solution is linear in the fixed points, X_M = K P_F with
// K = −Q_MM⁻¹ Q_MF, so PreparedComposite caches K and a repeated solve is one small product.
#pragma once

#include <array>

#include "solvers/expected.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// Smallest accepted Cholesky pivot ratio d_j / A_jj (≥ 1/cond(A) for an SPD A): below it the
/// system counts as singular (cond > 1e14, no trustworthy digits left). Shared by the one-curve
/// and the chain solves.
inline constexpr double kMinCholeskyPivotRatio = 1e-14;

/// weights[k-1] multiplies E_k. All ≥ 0 and finite, at least one > 0.
struct CompositeWeights {
  std::array<double, 4> w{0.0, 0.0, 0.0, 0.0};
};

/// Checks the weights; the error names the weight, its value and the rule.
Status validateWeights(const CompositeWeights& weights);

/// Cold solve: assemble Q from the cached Q_k, factor Q_MM (Cholesky), solve. `points` holds
/// degree+1 rows; its fixed rows are read and its movable rows are overwritten with the minimizer.
/// Fails (and leaves `points` unchanged) for invalid weights, degree outside [1, kMaxDegree], or a
/// singular Q_MM (minimizer not unique), with a message saying which. An empty movable set is valid
/// (nothing to do). Uniqueness is decided exactly first: Q_MM is positive definite iff at least
/// k_min control points are fixed, k_min the lowest order k ≤ n with w_k > 0 (E vanishes exactly on
/// the polynomials of degree < k_min); then numerically, by the Cholesky pivot ratio.
/// Accuracy (measured against exact rational arithmetic): ~2e-13 relative at n = 12, ~1e-8 at
/// n = 20 (relative to the largest control-point coordinate).
Status solveCompositeInPlace(ControlPoints& points, MovableMask movable,
                             const CompositeWeights& weights);

/// What a cold solve found, for diagnostics and for mapping a failure to a solver status.
struct CompositeSolveInfo {
  enum class Failure { kNone, kInvalidWeights, kInvalidDegreeOrMask, kSingular, kNonFiniteInput };
  Failure failure = Failure::kNone;
  int movable_count = 0;
  /// min over the Cholesky pivots of d_j / (Q_MM)_jj; it is ≥ 1/cond(Q_MM), and the system is
  /// treated as singular below 1e-14. 1 when nothing is movable.
  double min_pivot_ratio = 1.0;
};

/// As above, also filling `info` (which may be null).
Status solveCompositeInPlace(ControlPoints& points, MovableMask movable,
                             const CompositeWeights& weights, CompositeSolveInfo* info);

/// Reusable operator for many solves with the same (degree, movable set, weights).
class PreparedComposite {
 public:
  static Expected<PreparedComposite> prepare(int degree, MovableMask movable,
                                             const CompositeWeights& weights);

  /// Overwrites the movable rows of `points` (degree+1 rows, any dimension) with K · P_F.
  void apply(ControlPoints& points) const;

  int degree() const { return degree_; }
  MovableMask movable() const { return movable_; }
  /// Reciprocal condition estimate of Q_MM (1-norm), computed once in prepare().
  double rcond() const { return rcond_; }
  /// min over the Cholesky pivots of d_j / (Q_MM)_jj, as CompositeSolveInfo (1 when nothing moves).
  double minPivotRatio() const { return min_pivot_ratio_; }

 private:
  using Gain = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                             kMaxDegree + 1, kMaxDegree + 1>;
  int degree_ = 0;
  MovableMask movable_ = 0;
  double rcond_ = 0.0;
  double min_pivot_ratio_ = 1.0;
  std::array<int, kMaxDegree + 1> movable_index_{};
  std::array<int, kMaxDegree + 1> fixed_index_{};
  int movable_count_ = 0;
  int fixed_count_ = 0;
  Gain gain_;  // K: movable_count × fixed_count
};

}  // namespace smoothbench
