// CSV text (RFC 4180), for results.csv and the report's table CSVs: a field is quoted when it
// holds a comma, a double quote, CR or LF (inner quotes doubled); lines end with LF, and CRLF is
// accepted when reading.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/expected.hpp"

namespace smoothbench {

/// The field as it appears in a CSV line (quoted only when it must be).
std::string quoteCsvField(std::string_view field);
/// The fields quoted and joined by commas, ending in LF.
std::string csvLine(const std::vector<std::string>& fields);
/// Splits CSV text into records of unquoted fields. Quoted fields may hold commas, doubled quotes
/// and line breaks; an empty last line is not a record. Errors name `source` and the line.
Expected<std::vector<std::vector<std::string>>> splitCsv(std::string_view text,
                                                         const std::string& source);

}  // namespace smoothbench
