// Readable names of NLopt's result codes, for diagnostics and messages of the NLopt baselines.
#pragma once

#include <nlopt.hpp>
#include <string>

namespace smoothbench {

/// "XTOL_REACHED", "MAXEVAL_REACHED", ...; "UNKNOWN(<code>)" for a code NLopt 2.7 does not define.
std::string nloptResultName(nlopt::result code);

}  // namespace smoothbench
