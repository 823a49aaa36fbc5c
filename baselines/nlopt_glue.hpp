// The glue between NLopt 2.7 and every baseline that minimizes with it (exact-bending,
// ph-quintic): NLopt runs whose failure codes come back as codes, not exceptions (the C++
// interface throws on FAILURE, INVALID_ARGS, OUT_OF_MEMORY, ROUNDOFF_LIMITED and FORCED_STOP),
// result codes in words, and what a code means for a solve.
#pragma once

#include <nlopt.hpp>
#include <string>

#include "solvers/solver.hpp"

namespace smoothbench {

/// How one NLopt run stopped. After an exception the code is the one NLopt's C interface would
/// have returned, and `library_message` holds the exception's text ("out of memory" for
/// std::bad_alloc); empty when NLopt returned normally.
struct NloptStop {
  nlopt::result code = nlopt::FAILURE;
  std::string library_message;
};

/// The stop for the exception being handled; call it inside a catch block only.
/// nlopt::roundoff_limited → ROUNDOFF_LIMITED, nlopt::forced_stop → FORCED_STOP, std::bad_alloc →
/// OUT_OF_MEMORY, std::invalid_argument → INVALID_ARGS, any other exception → FAILURE.
NloptStop nloptStopOfCurrentException();

/// Calls `run` (it sets up an nlopt::opt and returns its optimize()'s code) with every exception
/// out of it turned into a stop (nloptStopOfCurrentException): set-up calls throw too (e.g.
/// std::invalid_argument for a bad bound). On an exception the point NLopt left may be a rejected
/// trial: callers keep their own best point.
template <typename Run>
NloptStop runNlopt(Run&& run) {
  try {
    return {run(), std::string()};
  } catch (...) {
    return nloptStopOfCurrentException();
  }
}

/// "XTOL_REACHED", "MAXEVAL_REACHED", ...; "UNKNOWN(<code>)" for a code NLopt 2.7 does not define.
std::string nloptResultName(nlopt::result code);

/// What an NLopt stop means for a solve: the tolerance stops (SUCCESS, STOPVAL_REACHED,
/// FTOL_REACHED, XTOL_REACHED) → kOk (a caller with a test of its own, e.g. on the gradient,
/// applies it to these); ROUNDOFF_LIMITED → kNotConverged; MAXEVAL_REACHED → kIterationLimit;
/// MAXTIME_REACHED → kTimeLimit; FAILURE (an algorithm that can make no progress, e.g. a failed
/// line search) and FORCED_STOP (the baselines' objectives stop NLopt on non-finite values) →
/// kNumericalFailure; INVALID_ARGS, OUT_OF_MEMORY and unknown codes → kInternalError.
SolveStatus solveStatusOf(nlopt::result code);

}  // namespace smoothbench
