#include "baselines/nlopt_glue.hpp"

#include <exception>
#include <new>
#include <stdexcept>

namespace smoothbench {

NloptStop nloptStopOfCurrentException() {
  try {
    throw;
  } catch (const nlopt::roundoff_limited& e) {
    return {nlopt::ROUNDOFF_LIMITED, e.what()};
  } catch (const nlopt::forced_stop& e) {
    return {nlopt::FORCED_STOP, e.what()};
  } catch (const std::bad_alloc&) {
    return {nlopt::OUT_OF_MEMORY, "out of memory"};
  } catch (const std::invalid_argument& e) {
    return {nlopt::INVALID_ARGS, e.what()};
  } catch (const std::exception& e) {
    return {nlopt::FAILURE, e.what()};
  } catch (...) {
    return {nlopt::FAILURE, "an exception that is not a std::exception"};
  }
}

std::string nloptResultName(nlopt::result code) {
  switch (code) {
    case nlopt::FAILURE:
      return "FAILURE";
    case nlopt::INVALID_ARGS:
      return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "FORCED_STOP";
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    default:
      return "UNKNOWN(" + std::to_string(static_cast<int>(code)) + ")";
  }
}

SolveStatus solveStatusOf(nlopt::result code) {
  switch (code) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return SolveStatus::kOk;
    case nlopt::ROUNDOFF_LIMITED:
      return SolveStatus::kNotConverged;
    case nlopt::MAXEVAL_REACHED:
      return SolveStatus::kIterationLimit;
    case nlopt::MAXTIME_REACHED:
      return SolveStatus::kTimeLimit;
    case nlopt::FAILURE:
    case nlopt::FORCED_STOP:
      return SolveStatus::kNumericalFailure;
    default:
      return SolveStatus::kInternalError;
  }
}

}  // namespace smoothbench
