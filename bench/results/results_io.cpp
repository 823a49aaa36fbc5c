#include "bench/results/results_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "bench/io/atomic_write.hpp"
#include "bench/io/csv.hpp"
#include "bench/io/json_output.hpp"
#include "bench/io/json_reader.hpp"
#include "bench/io/path_json.hpp"
#include "bench/io/solver_json.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

// A row from one cell per schema column (absent where the file has none). Metrics exist when any
// numeric metric cell has a value (a CSV cannot tell an empty text from an absent one, so text
// metrics do not count). The error is the rule a cell breaks, with the column's index.
struct CellError {
  std::size_t column;
  std::string rule;
};

// `present[c]` is false for a column the file does not have at all (written before the column
// was appended): the row keeps that field's default instead of reading it as absent.
std::optional<CellError> rowFromCells(const std::vector<CellValue>& cells,
                                      const std::vector<bool>& present, ResultRow& row) {
  const auto& columns = resultColumns();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].source == ColumnSource::kMetric && columns[c].type != ColumnType::kText &&
        !std::holds_alternative<std::monostate>(cells[c])) {
      row.metrics.emplace();
      break;
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    // An absent real reads as NaN (unknown) and an absent optional as empty; only a plain integer
    // metric has no "unknown" value, so a file without that column leaves the default.
    if (!present[c] && columns[c].type == ColumnType::kInteger) continue;
    if (auto status = columns[c].set(row, cells[c]); !status) return CellError{c, status.error()};
  }
  return std::nullopt;
}

// RunHeader fields by JSON key, in output order.
const std::vector<std::pair<const char*, std::string RunHeader::*>>& headerFields() {
  static const std::vector<std::pair<const char*, std::string RunHeader::*>> fields = {
      {"tool_version", &RunHeader::tool_version},
      {"git_revision", &RunHeader::git_revision},
      {"build_type", &RunHeader::build_type},
      {"compiler", &RunHeader::compiler},
      {"cpu", &RunHeader::cpu},
      {"date_utc", &RunHeader::date_utc},
      {"corpus_version", &RunHeader::corpus_version},
      {"command_line", &RunHeader::command_line},
      {"timing_method", &RunHeader::timing_method},
      {"shard", &RunHeader::shard},
      {"reference", &RunHeader::reference},
  };
  return fields;
}

OutputJson rowToJson(const ResultRow& row) {
  OutputJson object = OutputJson::object();
  for (const auto& column : resultColumns()) {
    object[std::string(column.name)] = cellJson(column.get(row));
  }
  object["diagnostics"] = diagnosticsToJson(row.diagnostics);
  object["path"] = pathToJson(row.path);
  object["path_kind"] = pathKindName(row.summary.path_kind);
  object["planned_path"] = pathToJson(row.planned_path);
  object["obstacles"] = obstaclesToJson(row.obstacles);
  return object;
}

Expected<CellValue> cellFromJson(const ResultColumn& column, const JsonCursor& value) {
  if (value.absent()) return CellValue{};
  switch (column.type) {
    case ColumnType::kText: {
      auto text = value.string("must be a string or null");
      if (!text) return Error{text.error()};
      return CellValue{std::move(*text)};
    }
    case ColumnType::kReal: {
      auto real = value.numberOrNonFinite();
      if (!real) return value.error("must be a number, \"nan\", \"inf\", \"-inf\" or null");
      return CellValue{*real};
    }
    case ColumnType::kInteger: {
      auto integer = value.integer("must be an integer or null");
      if (!integer) return Error{integer.error()};
      return CellValue{static_cast<long>(*integer)};
    }
  }
  return value.error("has an unknown type");
}

Status rowFromJson(const JsonCursor& object, ResultRow& row) {
  if (!object.isObject()) return object.error("must be an object");
  const auto& columns = resultColumns();
  std::vector<CellValue> cells;
  std::vector<bool> present;
  cells.reserve(columns.size());
  for (const auto& column : columns) {
    const JsonCursor member = object.member(column.name);
    auto cell = cellFromJson(column, member);
    if (!cell) return Error{cell.error()};
    cells.push_back(std::move(*cell));
    present.push_back(!member.missing());
  }
  if (const auto bad = rowFromCells(cells, present, row)) {
    return object.member(columns[bad->column].name).error(bad->rule);
  }
  auto diagnostics = readDiagnostics(object.member("diagnostics"));
  if (!diagnostics) return Error{diagnostics.error()};
  row.diagnostics = std::move(*diagnostics);
  auto path = readPath(object.member("path"));
  if (!path) return Error{path.error()};
  row.path = std::move(*path);
  auto kind = readPathKind(object.member("path_kind"));
  if (!kind) return Error{kind.error()};
  row.summary.path_kind = *kind;
  // Absent in files written before they were added.
  auto planned = readPath(object.member("planned_path"));
  if (!planned) return Error{planned.error()};
  row.planned_path = std::move(*planned);
  auto obstacles = readObstacles(object.member("obstacles"));
  if (!obstacles) return Error{obstacles.error()};
  row.obstacles = std::move(*obstacles);
  return okStatus();
}

}  // namespace

std::vector<std::string> resultCsvColumns() {
  std::vector<std::string> names;
  for (const auto& column : resultColumns()) names.emplace_back(column.name);
  return names;
}

std::string formatResultsCsv(const std::vector<ResultRow>& rows) {
  std::string out = csvLine(resultCsvColumns());
  std::vector<std::string> cells;
  for (const auto& row : rows) {
    cells.clear();
    for (const auto& column : resultColumns()) cells.push_back(cellText(column.get(row)));
    out += csvLine(cells);
  }
  return out;
}

Expected<ResultSet> parseResultsCsv(std::string_view text, const std::string& source) {
  auto records = splitCsv(text, source);
  if (!records) return Error{records.error()};
  if (records->empty()) return Error{source + ": empty file (expected a header line)"};
  const auto& header = records->front();
  const auto& columns = resultColumns();
  // Schema column index of each CSV column (columns.size() for an unknown one).
  std::vector<std::size_t> mapping;
  for (const auto& name : header) {
    const ResultColumn* column = findResultColumn(name);
    mapping.push_back(column ? static_cast<std::size_t>(column - columns.data()) : columns.size());
  }
  ResultSet results;
  std::vector<bool> present(columns.size(), true);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (std::find(header.begin(), header.end(), columns[c].name) == header.end()) {
      results.missing_columns.emplace_back(columns[c].name);
      present[c] = false;
    }
  }
  for (const char* required : {"scenario", "solver", "params", "status"}) {
    if (std::find(header.begin(), header.end(), required) == header.end()) {
      return Error{source + ": header has no column '" + required + "'"};
    }
  }
  for (std::size_t r = 1; r < records->size(); ++r) {
    const auto& record = (*records)[r];
    const std::string where = source + ": record " + std::to_string(r);
    if (record.size() != header.size()) {
      return Error{where + " has " + std::to_string(record.size()) + " fields, the header has " +
                   std::to_string(header.size())};
    }
    std::vector<CellValue> cells(columns.size());
    for (std::size_t c = 0; c < record.size(); ++c) {
      if (mapping[c] == columns.size()) continue;
      auto cell = cellFromText(columns[mapping[c]], record[c]);
      if (!cell) return Error{where + ": " + cell.error()};
      cells[mapping[c]] = std::move(*cell);
    }
    ResultRow row;
    if (const auto bad = rowFromCells(cells, present, row)) {
      return Error{fmt::format("{}: column '{}': {}", where, columns[bad->column].name, bad->rule)};
    }
    results.rows.push_back(std::move(row));
  }
  return results;
}

std::string formatResultsJson(const ResultSet& results) {
  OutputJson header = OutputJson::object();
  for (const auto& [key, member] : headerFields()) header[key] = results.header.*member;
  header["skipped_files"] = OutputJson::array();
  for (const auto& file : results.header.skipped_files) header["skipped_files"].push_back(file);
  header["solvers"] = OutputJson::array();
  for (const auto& solver : results.header.solvers) {
    OutputJson entry = OutputJson::object();
    entry["name"] = solver.name;
    entry["minimizes"] = solver.minimizes;
    header["solvers"].push_back(std::move(entry));
  }
  std::string out = "{\n\"header\": " + dumpCompact(header) +
                    ",\n\"schema\": " + dumpCompact(resultSchemaToJson()) + ",\n\"rows\": [";
  for (std::size_t i = 0; i < results.rows.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    out += dumpCompact(rowToJson(results.rows[i]));
  }
  out += results.rows.empty() ? "]\n}\n" : "\n]\n}\n";
  return out;
}

Expected<ResultSet> parseResultsJson(std::string_view text, const std::string& source) {
  auto document = parseJsonDocument(text, source);
  if (!document) return Error{document.error()};
  const JsonCursor root(*document, source);
  if (!root.isObject()) return root.error("must be a JSON object {\"header\", \"rows\"}");
  ResultSet results;
  const JsonCursor header = root.member("header");
  if (!header.isObject()) return header.error("must be an object");
  for (const auto& [key, member] : headerFields()) {
    const JsonCursor field = header.member(key);
    if (field.missing()) continue;
    auto value = field.string();
    if (!value) return Error{value.error()};
    results.header.*member = std::move(*value);
  }
  // Both lists are absent from files written before they were recorded.
  if (const JsonCursor skipped = header.member("skipped_files"); !skipped.missing()) {
    if (!skipped.isArray()) return skipped.error("must be an array of strings");
    for (std::size_t i = 0; i < skipped.size(); ++i) {
      auto file = skipped.element(i).string();
      if (!file) return Error{file.error()};
      results.header.skipped_files.push_back(std::move(*file));
    }
  }
  if (const JsonCursor solvers = header.member("solvers"); !solvers.missing()) {
    if (!solvers.isArray()) return solvers.error("must be an array of {\"name\", \"minimizes\"}");
    for (std::size_t i = 0; i < solvers.size(); ++i) {
      const JsonCursor entry = solvers.element(i);
      auto name = entry.member("name").string();
      if (!name) return Error{name.error()};
      auto minimizes = entry.member("minimizes").string();
      if (!minimizes) return Error{minimizes.error()};
      results.header.solvers.push_back({std::move(*name), std::move(*minimizes)});
    }
  }
  const JsonCursor rows = root.member("rows");
  if (!rows.isArray()) return rows.error("must be an array");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ResultRow row;
    if (auto status = rowFromJson(rows.element(i), row); !status) return Error{status.error()};
    results.rows.push_back(std::move(row));
  }
  for (const auto& column : resultColumns()) {
    bool present = false;
    for (std::size_t i = 0; i < rows.size() && !present; ++i) {
      present = !rows.element(i).member(column.name).missing();
    }
    if (!present) results.missing_columns.emplace_back(column.name);
  }
  return results;
}

std::string formatResultRowJson(const ResultRow& row) {
  return dumpCompact(rowToJson(row));
}

Expected<ResultRow> parseResultRowJson(std::string_view text, const std::string& source) {
  auto document = parseJsonDocument(text, source);
  if (!document) return Error{document.error()};
  return resultRowFromJson(JsonCursor(*document, source));
}

Expected<ResultRow> resultRowFromJson(const JsonCursor& object) {
  ResultRow row;
  if (auto status = rowFromJson(object, row); !status) return Error{status.error()};
  return row;
}

Status writeResultFiles(const std::filesystem::path& directory, const ResultSet& results) {
  if (auto status = writeFileAtomically(directory / "results.csv", formatResultsCsv(results.rows));
      !status) {
    return status;
  }
  return writeFileAtomically(directory / "results.json", formatResultsJson(results));
}

Expected<ResultSet> readResultSet(const std::filesystem::path& location) {
  const std::filesystem::path file =
      std::filesystem::is_directory(location) ? location / "results.json" : location;
  auto text = readWholeFile(file);
  if (!text) return Error{text.error()};
  return parseResultsJson(*text, file.string());
}

}  // namespace smoothbench
