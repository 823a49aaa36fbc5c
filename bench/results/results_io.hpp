// Reading and writing results.csv and results.json (the ResultSet of bench/results.hpp).
//
// results.csv: one header line with the column names of results.hpp, in that order, then one line
// per row. Fields are quoted per RFC 4180 when they hold a comma, a double quote, CR or LF (quotes
// doubled); lines end with LF (CRLF is accepted when reading). Numbers are written in the shortest
// text that reads back exactly (formatNumber: "0.1", "1e-07", "nan", "inf"); an absent value is an
// empty cell. diagnostics_json and path_json are not in the CSV.
//
// results.json: {"header": {...RunHeader fields...}, "rows": [{...}, ...]}, one row per line. Each
// row has every CSV column as a key (absent numbers are null; NaN and ±inf, which JSON cannot
// hold, are the strings "nan", "inf", "-inf"), plus "diagnostics" and "path" embedded as JSON
// values (null when empty). Reading gives back the exact ResultSet that was written, provided
// diagnostics_json / path_json hold compact JSON as produced by normalizeJsonText().
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// The CSV column names, in file order (the contract of results.hpp).
const std::vector<std::string>& resultCsvColumns();

/// A row's value for a CSV column as the CSV cell text (unquoted; "" when absent), or an error
/// for an unknown column. Other tools (compare, reporter) use it to read a column by name.
Expected<std::string> resultCellText(const ResultRow& row, std::string_view column);
/// A numeric column's value, empty when absent or when the column is not numeric.
std::optional<double> resultNumber(const ResultRow& row, std::string_view column);

std::string formatResultsCsv(const std::vector<ResultRow>& rows);
/// Columns are found by header name (unknown columns are ignored, missing ones stay absent;
/// "scenario", "solver", "params" and "status" are required).
Expected<std::vector<ResultRow>> parseResultsCsv(std::string_view text, const std::string& source);

std::string formatResultsJson(const ResultSet& results);
Expected<ResultSet> parseResultsJson(std::string_view text, const std::string& source);

/// Compact canonical text of a JSON value (what results.json reads back); "" stays "", text that
/// is not JSON is returned unchanged.
std::string normalizeJsonText(const std::string& json_text);

/// Writes <directory>/results.csv and <directory>/results.json, each atomically.
Status writeResultFiles(const std::filesystem::path& directory, const ResultSet& results);
/// Reads <directory>/results.json (or the file itself when `location` is a file).
Expected<ResultSet> readResultSet(const std::filesystem::path& location);

}  // namespace smoothbench
