// Reading and writing results.csv and results.json (the ResultSet of bench/results/results.hpp),
// both driven by the results schema (bench/results/result_schema.hpp).
//
// results.csv: one header line with the schema's column names, in order, then one line per row
// (RFC 4180, bench/io/csv.hpp). Reals are written in the shortest text that reads back exactly
// ("0.1", "1e-07", "nan", "inf", "-inf"); an absent value is an empty cell. Reading finds columns
// by header name: unknown ones are ignored, missing ones are absent (and listed in
// ResultSet::missing_columns); "scenario", "solver", "params" and "status" are required.
//
// results.json: {"header": {...RunHeader fields...}, "schema": {...}, "rows": [{...}, ...]}, one
// row per line. The header's text fields are strings; "skipped_files" is an array of strings and
// "solvers" an array of {"name", "minimizes"} (both absent from files written before them). "schema" is resultSchemaToJson() (columns with type, unit and source, the JSON-only
// fields, the statuses); readers may ignore it. Each row has every column as a key (absent values
// are null; NaN and ±inf are the strings "nan", "inf", "-inf"), then "diagnostics", "path" and
// "path_kind". Reading gives back the exact ResultSet that was written.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bench/io/json_reader.hpp"
#include "bench/results/results.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// The CSV column names, in file order (the schema's).
std::vector<std::string> resultCsvColumns();

std::string formatResultsCsv(const std::vector<ResultRow>& rows);
Expected<ResultSet> parseResultsCsv(std::string_view text, const std::string& source);

std::string formatResultsJson(const ResultSet& results);
Expected<ResultSet> parseResultsJson(std::string_view text, const std::string& source);

/// One row as a line of results.json (no newline), and back: parsing gives the exact row again
/// (what the worker processes of an isolated run send to the runner, and the run journal holds).
std::string formatResultRowJson(const ResultRow& row);
Expected<ResultRow> parseResultRowJson(std::string_view text, const std::string& source);
/// The same, from a row object inside a larger document (errors name the cursor's path).
Expected<ResultRow> resultRowFromJson(const JsonCursor& object);

/// Writes <directory>/results.csv and <directory>/results.json, each atomically.
Status writeResultFiles(const std::filesystem::path& directory, const ResultSet& results);
/// Reads <directory>/results.json (or the file itself when `location` is a file).
Expected<ResultSet> readResultSet(const std::filesystem::path& location);

}  // namespace smoothbench
