// The composite-energy method on a chain of Bézier segments through waypoints (section 6.1 of
// Cao et al. 2025), with two ways of joining the segments. Both give chains that are C2 at every
// waypoint (eq. 11) and meet the start and goal poses as one curve does.
//
//  - joint: the global minimizer of Σ_s E[X_s], E = Σ_k w_k E_k, over the free points z of the
//    chain parametrization (bezier_chain.hpp): waypoint positions fixed, headings fixed only where
//    given. With Q = Σ_k w_k Q_k (energy_matrices.hpp) and X_s = C_s z + B_s the normal equations
//      (Σ_s C_sᵀ Q C_s) z = −Σ_s C_sᵀ Q B_s
//    are banded (half-bandwidth ≤ n), factored by a banded Cholesky: cost linear in S.
//  - sequential: the paper's construction (Fig. 9). At each waypoint w the incoming segment's last
//    three control points are fixed from its pose, with the tangent u = waypointTangent (the given
//    heading, or the unit bisector of the adjacent legs) and the speed v = waypointSpeed (the given
//    speed, or the mean of the two adjacent chord lengths):
//      p_n = w,  p_{n−1} = w − (v/n) u,  p_{n−2} = 2 p_{n−1} − p_n   (zero curvature at the join);
//    the next segment's q0, q1, q2 follow by eq. 11, and each segment's remaining points are its
//    one-curve composite minimizer (the movable set p3..p_{n−3} of the middle segments repeats:
//    one PreparedComposite serves them all; a set used once gets the cold one-curve solve). The
//    sequential chain is one of the chains the joint solve ranges over, so its energy is never
//    lower.
#pragma once

#include <vector>

#include "solvers/banded_cholesky.hpp"
#include "solvers/bezier_chain.hpp"
#include "solvers/composite_energy.hpp"
#include "solvers/expected.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

/// What a chain solve found, for diagnostics and for mapping a failure to a solver status.
struct ChainSolveInfo {
  enum class Failure { kNone, kInvalidInput, kSingular, kNumericalFailure };
  Failure failure = Failure::kNone;
  /// joint: the free points of the chain (rows of z); sequential: the movable points summed over
  /// the segments' one-curve solves.
  int free_points = 0;
  /// min over the Cholesky pivots of d_j / A_jj (≥ 1/cond of the solved system; for sequential
  /// the minimum over the segments' systems). 1 when nothing is free.
  double min_pivot_ratio = 1.0;
};

/// The normal equations of the joint solve: hessian · z = rhs.
struct ChainNormalEquations {
  BandedMatrix hessian;  // Σ_s C_sᵀ Q C_s, m × m, half-bandwidth chain.bandwidth()
  FreePoints rhs;        // −Σ_s C_sᵀ Q B_s, m × dim
};

/// Assembles the normal equations for `weights` (assumed valid: see validateWeights).
ChainNormalEquations assembleChainNormalEquations(const ChainParametrization& chain,
                                                  const CompositeWeights& weights);

/// Joint solve: the minimizing z (freePointCount() × dim). Fails for invalid weights
/// (kInvalidInput) or a numerically singular system (pivot ratio below kMinCholeskyPivotRatio:
/// the minimizer is not unique or not trustworthy; kSingular), with a message saying which and
/// where. `info` may be null.
Expected<FreePoints> solveChainJoint(const ChainParametrization& chain,
                                     const CompositeWeights& weights, ChainSolveInfo* info);

/// Sequential solve: the control points of every segment. Without waypoints it is the one-curve
/// composite solve of bezierTemplate. Fails (kInvalidInput) for an invalid problem or weights, a
/// degree below 5 with waypoints (p2 and p_{n−2} of a middle segment must be distinct), an
/// undefined free heading (the path reverses at a waypoint), or (kSingular) a singular segment.
Expected<std::vector<ControlPoints>> solveChainSequential(const Problem& problem,
                                                          const CompositeWeights& weights,
                                                          ChainSolveInfo* info);

}  // namespace smoothbench
