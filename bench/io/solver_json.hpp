// The JSON forms of the solver interface's values (solvers/solver.hpp, solvers/parameters.hpp):
// diagnostics, parameter settings and the kind of a result's path. Numbers follow
// bench/io/json_output.hpp.
#pragma once

#include <string_view>

#include "bench/io/json_output.hpp"
#include "bench/io/json_reader.hpp"
#include "solvers/expected.hpp"
#include "solvers/parameters.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

/// Diagnostics as an object, in insertion order: integers, numbers and strings as they are.
OutputJson diagnosticsToJson(const Diagnostics& diagnostics);
/// Reads that object back (null or missing: no diagnostics). Integers stay integers, other
/// numbers (and "nan", "inf", "-inf", or null as older files wrote NaN) are doubles.
Expected<Diagnostics> readDiagnostics(const JsonCursor& object);

/// Parameter settings as an object: numbers as numbers, choices as strings (names sorted).
OutputJson paramsToJson(const ParamSettings& settings);

/// "none", "answer", "last_iterate".
std::string_view pathKindName(PathKind kind);
/// Inverse of pathKindName; the error names the field and the accepted names.
Expected<PathKind> readPathKind(const JsonCursor& value);

}  // namespace smoothbench
