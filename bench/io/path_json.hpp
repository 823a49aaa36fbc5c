// The JSON form of paths, both ways: results.json's "path", `solve`'s "segments" and
// "control_points", and what the reporter draws. Numbers follow bench/io/json_output.hpp.
//
// A point is an array [x, y] or [x, y, z] (metres). Segment shapes (angles in radians, like
// ArcSegment in solvers/path.hpp):
//   {"type": "bezier", "control_points": [[x, y], ...]}
//   {"type": "arc", "center": [..], "radius": r, "start_angle": a, "sweep": s, "climb": c}
//   {"type": "line", "start": [..], "end": [..]}
#pragma once

#include <string_view>
#include <vector>

#include "bench/io/json_output.hpp"
#include "bench/io/json_reader.hpp"
#include "solvers/expected.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// [x, y] or [x, y, z].
OutputJson pointToJson(const Point& point);
/// [[x, y], ...], one entry per row (control point p_i).
OutputJson controlPointsToJson(const ControlPoints& points);
/// One segment in the shapes above.
OutputJson segmentToJson(const Segment& segment);
/// The path's segments as an array (empty array for an empty path).
OutputJson pathToJson(const Path& path);
/// The Bézier control points when the path is exactly one Bézier segment, else null.
OutputJson singleCurveControlPointsToJson(const Path& path);

/// Obstacles as [{"center": [..], "radius": r}, ...].
OutputJson obstaclesToJson(const std::vector<Obstacle>& obstacles);
/// Reads that form (null or missing: none). Values are read as written; no rule is checked.
Expected<std::vector<Obstacle>> readObstacles(const JsonCursor& obstacles);

/// Reads an array of segments (null or missing: an empty path). Coordinates and values may be
/// non-finite ("nan", "inf", "-inf", or null as older files wrote NaN): a path is recorded as the
/// solver returned it, and the harness judges it elsewhere. The error names the field and rule.
Expected<Path> readPath(const JsonCursor& segments);
/// readPath of a JSON text: an array of segments, or an object with a "segments" array.
Expected<Path> parsePathJson(std::string_view json_text);

}  // namespace smoothbench
