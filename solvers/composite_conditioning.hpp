// The conditioning of the composite system Q_MM X_M = −Q_MF P_F (composite_energy.hpp), as the
// composite solver reports it: the diagnostic "rcond" behind the paper's claim that the method
// "solves well-conditioned linear equations" (section 8; data/claims.json, claim
// well-conditioned).
#pragma once

#include "solvers/composite_energy.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// Reciprocal condition number of Q_MM in the 1-norm, 1 / (‖Q_MM‖₁ ‖Q_MM⁻¹‖₁), from the exact
/// inverse (PreparedComposite::rcond). It depends only on (degree, movable set, weights), not on
/// the fixed points, so it is remembered per thread for the last key: repeated solves of one
/// problem (the harness's timing pass) do not pay for this diagnostic, which is not part of the
/// method. 1 when nothing is movable; 0 when Q_MM is singular or the input is invalid (the solve
/// itself reports why).
double compositeReciprocalCondition(int degree, MovableMask movable,
                                    const CompositeWeights& weights);

}  // namespace smoothbench
