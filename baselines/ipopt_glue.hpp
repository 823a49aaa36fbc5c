// The glue between Ipopt 3.11 and every baseline that solves with it (exact-length,
// bounded-curvature): the options they all set, the process-wide lock, Ipopt's return codes in
// words and as solve statuses, and exceptions turned into return codes, so that nothing throws out
// of a solve.
//
// The lock: Ipopt 3.11's MUMPS linear solver keeps global state, and two Ipopt solves at once
// crash ("PB allocation in DMUMPS_LOAD_INIT", then a segmentation fault), whichever solvers run
// them. capabilities().thread_safe == false only keeps the runner from running one solver's solves
// at the same time; exact-length and bounded-curvature are two solvers, so runIpopt holds one lock
// for every Ipopt solve in the process.
#pragma once

#include <coin/IpReturnCodes.hpp>
#include <coin/IpTNLP.hpp>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "solvers/solver.hpp"

namespace smoothbench {

/// The options of one Ipopt solve. Console output is always off (print_level 0, no banner: the
/// CLI's stdout must stay pure JSON) and no options file is read.
struct IpoptSettings {
  double tolerance = 1e-8;                      // 'tol'
  long max_iterations = 3000;                   // 'max_iter'
  std::string hessian_approximation = "exact";  // or "limited-memory"
  /// Further options by Ipopt's name, set after the ones above (e.g. constr_viol_tol, mu_init,
  /// warm_start_init_point).
  std::vector<std::pair<std::string, double>> numeric_options;
  std::vector<std::pair<std::string, std::string>> string_options;
};

/// One Ipopt solve of `nlp` (held by the caller's SmartPtr as well) under ipoptMutex().
/// Invalid_Option, without a solve, when Ipopt rejects one of the settings (an unknown name, a
/// value of the wrong type or out of its range). Never throws: an exception out of Ipopt or out
/// of nlp's callbacks that Ipopt does not turn into a return code itself becomes
/// ipoptStatusOfCurrentException()'s code.
Ipopt::ApplicationReturnStatus runIpopt(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                        const IpoptSettings& settings);

/// The lock runIpopt holds around every Ipopt solve in the process.
std::mutex& ipoptMutex();

/// The return code for the exception being handled; call it inside a catch block only.
/// std::bad_alloc → Insufficient_Memory, anything else → NonIpopt_Exception_Thrown.
Ipopt::ApplicationReturnStatus ipoptStatusOfCurrentException() noexcept;

/// "Solve_Succeeded", "Infeasible_Problem_Detected", ...; "Unknown(<code>)" for a code Ipopt 3.11
/// does not define.
std::string ipoptStatusName(Ipopt::ApplicationReturnStatus status);

/// Solve_Succeeded or Solved_To_Acceptable_Level.
bool ipoptConverged(Ipopt::ApplicationReturnStatus status);

/// What an Ipopt stop means for a solve: converged → kOk; Maximum_Iterations_Exceeded →
/// kIterationLimit; Maximum_CpuTime_Exceeded → kTimeLimit; Diverging_Iterates,
/// Restoration_Failed, Error_In_Step_Computation, Invalid_Number_Detected → kNumericalFailure;
/// Search_Direction_Becomes_Too_Small, Infeasible_Problem_Detected, User_Requested_Stop,
/// Feasible_Point_Found → kNotConverged (a caller with a test of its own, e.g. on the gradient,
/// may accept a too-small search direction); every error code (Invalid_Option, Internal_Error,
/// the exceptions, ...) → kInternalError. A caller that stops Ipopt at its own deadline reports
/// kTimeLimit for that User_Requested_Stop itself.
SolveStatus solveStatusOf(Ipopt::ApplicationReturnStatus status);

}  // namespace smoothbench
