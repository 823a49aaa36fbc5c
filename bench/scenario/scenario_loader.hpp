// Loading and validating scenario files (format: data/README.md).
// Every error message names the file, the field, the value and the rule, e.g.
//   "data/scenarios/x.json: field 'degree' = 2: must be an integer in [3, 20]".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "solvers/expected.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

/// Parses and validates one scenario from JSON text; `source` names it in messages.
Expected<Problem> parseScenario(std::string_view json_text, const std::string& source);
/// Reads and parses one file.
Expected<Problem> loadScenarioFile(const std::filesystem::path& file);

}  // namespace smoothbench
