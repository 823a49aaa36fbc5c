// Reading a path back from its JSON form (the segment shapes written by bench/json_writer.hpp,
// as stored in results.json's "path"), so that the reporter can draw what a solver returned.
#pragma once

#include <string_view>

#include "solvers/expected.hpp"
#include "solvers/path.hpp"

namespace smoothbench {

/// Parses an array of segments, or an object with a "segments" array. Each segment is
/// {"type": "bezier", "control_points": [[x, y], ...]}, {"type": "arc", "center", "radius",
/// "start_angle", "sweep", "climb"} or {"type": "line", "start", "end"} (metres, radians). The
/// error names the segment index, the field and the rule; an empty array gives an empty path.
Expected<Path> parsePathJson(std::string_view json_text);

}  // namespace smoothbench
