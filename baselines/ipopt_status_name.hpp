// Readable names of Ipopt's return codes, for diagnostics and messages of the Ipopt baselines.
#pragma once

#include <coin/IpReturnCodes.hpp>
#include <string>

namespace smoothbench {

/// "Solve_Succeeded", "Infeasible_Problem_Detected", ...; "Unknown(<code>)" for a code Ipopt 3.11
/// does not define.
std::string ipoptStatusName(Ipopt::ApplicationReturnStatus status);

}  // namespace smoothbench
