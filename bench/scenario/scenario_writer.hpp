// A Problem written back in the scenario file format (data/README.md), e.g. for an external
// solver's request (bench/external/), which must work for problems built in code as well as for
// loaded files. parseScenario(dump(scenarioToJson(p))) gives p back for every problem that passes
// validateProblem and has a valid name: every field with a fixed default is written explicitly
// (yaw_deg, pitch_deg, end_curvature_zero, weights, turning_radius, max_climb_deg, obstacles,
// tags), numbers in shortest round-trip form. Written only when the Problem has them: a pose's or
// waypoint's speed (a defaulted speed, the chord, is left out: the reader applies the default),
// a waypoint's heading, waypoints, control_points. Not written: `x-` keys of the file it came from
// (a Problem does not keep them), `plan` (planned waypoints are waypoints by then) and
// Waypoint::zero_curvature (not a scenario field). The protocol: baselines/README.md.
#pragma once

#include "bench/io/json_output.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

OutputJson scenarioToJson(const Problem& problem);

}  // namespace smoothbench
