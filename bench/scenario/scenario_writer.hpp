// A Problem written back in the scenario file format (data/README.md), e.g. for an external
// solver's request (bench/external/), which must work for problems built in code as well as for
// loaded files. parseScenario(dump(scenarioToJson(p))) gives p back for every problem that passes
// validateProblem and has a valid name: every field is written explicitly (defaults included, so
// the reader needs no knowledge of them), numbers in shortest round-trip form. Not written: `x-`
// keys of the file it came from (a Problem does not keep them) and Waypoint::zero_curvature (not a
// scenario field).
#pragma once

#include "bench/io/json_output.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

OutputJson scenarioToJson(const Problem& problem);

}  // namespace smoothbench
