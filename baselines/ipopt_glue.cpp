#include "baselines/ipopt_glue.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <new>

namespace smoothbench {

Ipopt::ApplicationReturnStatus runIpopt(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                        const IpoptSettings& settings) {
  const std::lock_guard<std::mutex> lock(ipoptMutex());
  try {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    // Ipopt checks each option against its registered name, type and range, and a rejected one
    // would otherwise be ignored silently.
    Ipopt::SmartPtr<Ipopt::OptionsList> options = app->Options();
    bool accepted = options->SetIntegerValue("print_level", 0);
    accepted = options->SetStringValue("sb", "yes") && accepted;
    accepted = options->SetNumericValue("tol", settings.tolerance) && accepted;
    accepted =
        options->SetIntegerValue("max_iter", static_cast<Ipopt::Index>(settings.max_iterations)) &&
        accepted;
    accepted = options->SetStringValue("hessian_approximation", settings.hessian_approximation) &&
               accepted;
    for (const auto& [name, value] : settings.numeric_options) {
      accepted = options->SetNumericValue(name, value) && accepted;
    }
    for (const auto& [name, value] : settings.string_options) {
      accepted = options->SetStringValue(name, value) && accepted;
    }
    if (!accepted) return Ipopt::Invalid_Option;
    // An empty file name: do not read an "ipopt.opt" from the working directory.
    if (const auto status = app->Initialize(""); status != Ipopt::Solve_Succeeded) {
      return status;
    }
    return app->OptimizeTNLP(nlp);
  } catch (...) {
    return ipoptStatusOfCurrentException();
  }
}

std::mutex& ipoptMutex() {
  static std::mutex mutex;
  return mutex;
}

Ipopt::ApplicationReturnStatus ipoptStatusOfCurrentException() noexcept {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return Ipopt::Insufficient_Memory;
  } catch (...) {
    return Ipopt::NonIpopt_Exception_Thrown;
  }
}

std::string ipoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown(" + std::to_string(static_cast<int>(status)) + ")";
}

bool ipoptConverged(Ipopt::ApplicationReturnStatus status) {
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

SolveStatus solveStatusOf(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kOk;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kIterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kTimeLimit;
    case Ipopt::Diverging_Iterates:
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::kNumericalFailure;
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::User_Requested_Stop:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::kNotConverged;
    default:
      return SolveStatus::kInternalError;
  }
}

}  // namespace smoothbench
