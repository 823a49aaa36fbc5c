// JSON forms of the harness's values: paths, segments, metrics, diagnostics, parameter settings.
// Used by `smoothbench solve` and by the runner's results.json, so every tool writes the same
// shapes.
//
// Conventions:
//  - Output objects are nlohmann::ordered_json, so keys appear in the documented order (assign one
//  to
//    a plain nlohmann::json when sorted keys are wanted; the values are the same).
//  - Numbers: nlohmann writes a double in its shortest round-trip form (parsing the text gives back
//    the identical double). NaN and ±inf are not JSON: they are written as null.
//  - A point is an array [x, y] or [x, y, z] (metres). Angles in segment JSON are radians, like
//    ArcSegment (solvers/path.hpp).
//
// Segment shapes:
//   {"type": "bezier", "control_points": [[x, y], ...]}
//   {"type": "arc", "center": [..], "radius": r, "start_angle": a, "sweep": s, "climb": c}
//   {"type": "line", "start": [..], "end": [..]}
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bench/measure/metrics.hpp"
#include "solvers/parameters.hpp"
#include "solvers/path.hpp"
#include "solvers/solver.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

using OutputJson = nlohmann::ordered_json;

/// A finite double as a JSON number, anything else as null.
OutputJson numberToJson(double value);
/// An optional double: null when empty (or non-finite).
OutputJson numberToJson(const std::optional<double>& value);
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
/// Every PathMetrics field under its own name (optional fields absent → null).
OutputJson metricsToJson(const PathMetrics& metrics);
/// Diagnostics as an object, in insertion order.
OutputJson diagnosticsToJson(const Diagnostics& diagnostics);
/// Parameter settings as an object: numbers as numbers, choices as strings (names sorted).
OutputJson paramsToJson(const ParamSettings& settings);

/// Text of `value` with each top-level member of an object on its own line and every value
/// compact, e.g. {\n  "a": [[0.0,1.0]],\n  "b": 2\n} — readable yet short (dump(2) would put every
/// coordinate on its own line). Non-objects are dumped compactly. No trailing newline.
std::string dumpOneMemberPerLine(const OutputJson& value);

}  // namespace smoothbench
