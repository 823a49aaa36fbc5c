#include "bench/results/results_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench/io/atomic_write.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

// ordered_json keeps keys in column order and diagnostics in the solver's insertion order.
using json = nlohmann::ordered_json;

enum class CellKind { kText, kReal, kInteger };

// One column: how to read it from a row and write it back. Getters return the cell text; setters
// parse it (text already unquoted) and may fail with a message naming the column and value.
struct Column {
  std::string name;
  CellKind kind;
  std::function<std::string(const ResultRow&)> get;
  std::function<Status(ResultRow&, const std::string&)> set;
  std::function<std::optional<double>(const ResultRow&)> number;  // numeric columns only
};

std::optional<double> parseReal(const std::string& text) {
  if (text == "nan") return std::nan("");
  if (text == "inf") return HUGE_VAL;
  if (text == "-inf") return -HUGE_VAL;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<long> parseInteger(const std::string& text) {
  long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

Error badCell(const std::string& column, const std::string& text, const char* rule) {
  return Error{"column '" + column + "' = '" + text + "': " + rule};
}

Column textColumn(std::string name, std::string ResultRow::*member) {
  Column column{name, CellKind::kText, nullptr, nullptr, nullptr};
  column.get = [member](const ResultRow& row) { return row.*member; };
  column.set = [member](ResultRow& row, const std::string& text) -> Status {
    row.*member = text;
    return okStatus();
  };
  return column;
}

Column realColumn(std::string name, std::optional<double> ResultRow::*member) {
  Column column{name, CellKind::kReal, nullptr, nullptr, nullptr};
  column.get = [member](const ResultRow& row) {
    return (row.*member) ? formatNumber(*(row.*member)) : std::string();
  };
  column.set = [member, name](ResultRow& row, const std::string& text) -> Status {
    if (text.empty()) {
      row.*member = std::nullopt;
      return okStatus();
    }
    const auto value = parseReal(text);
    if (!value) return badCell(name, text, "must be a number or empty");
    row.*member = *value;
    return okStatus();
  };
  column.number = [member](const ResultRow& row) { return row.*member; };
  return column;
}

template <class Int>
Column optionalIntegerColumn(std::string name, std::optional<Int> ResultRow::*member) {
  Column column{name, CellKind::kInteger, nullptr, nullptr, nullptr};
  column.get = [member](const ResultRow& row) {
    return (row.*member) ? std::to_string(*(row.*member)) : std::string();
  };
  column.set = [member, name](ResultRow& row, const std::string& text) -> Status {
    if (text.empty()) {
      row.*member = std::nullopt;
      return okStatus();
    }
    const auto value = parseInteger(text);
    if (!value) return badCell(name, text, "must be an integer or empty");
    row.*member = static_cast<Int>(*value);
    return okStatus();
  };
  column.number = [member](const ResultRow& row) -> std::optional<double> {
    if (!(row.*member)) return std::nullopt;
    return static_cast<double>(*(row.*member));
  };
  return column;
}

Column integerColumn(std::string name, int ResultRow::*member) {
  Column column{name, CellKind::kInteger, nullptr, nullptr, nullptr};
  column.get = [member](const ResultRow& row) { return std::to_string(row.*member); };
  column.set = [member, name](ResultRow& row, const std::string& text) -> Status {
    if (text.empty()) {
      row.*member = 0;
      return okStatus();
    }
    const auto value = parseInteger(text);
    if (!value) return badCell(name, text, "must be an integer");
    row.*member = static_cast<int>(*value);
    return okStatus();
  };
  column.number = [member](const ResultRow& row) -> std::optional<double> {
    return static_cast<double>(row.*member);
  };
  return column;
}

// The order of results.hpp's header comment: the contract columns, then the extensions.
const std::vector<Column>& columns() {
  static const std::vector<Column> table = {
      textColumn("scenario", &ResultRow::scenario),
      textColumn("solver", &ResultRow::solver),
      textColumn("params", &ResultRow::params),
      textColumn("status", &ResultRow::status),
      textColumn("message", &ResultRow::message),
      realColumn("length", &ResultRow::length),
      realColumn("max_curvature", &ResultRow::max_curvature),
      realColumn("bending_energy", &ResultRow::bending_energy),
      realColumn("e1", &ResultRow::e1),
      realColumn("e2", &ResultRow::e2),
      realColumn("e3", &ResultRow::e3),
      optionalIntegerColumn("curvature_jumps", &ResultRow::curvature_jumps),
      optionalIntegerColumn("iterations", &ResultRow::iterations),
      realColumn("time_median_us", &ResultRow::time_median_us),
      realColumn("time_min_us", &ResultRow::time_min_us),
      realColumn("time_max_us", &ResultRow::time_max_us),
      integerColumn("repetitions", &ResultRow::repetitions),
      textColumn("setting", &ResultRow::setting),
      realColumn("max_curvature_t", &ResultRow::max_curvature_t),
      realColumn("total_curvature", &ResultRow::total_curvature),
      realColumn("min_speed", &ResultRow::min_speed),
      realColumn("max_curvature_jump", &ResultRow::max_curvature_jump),
      realColumn("max_tangent_jump_deg", &ResultRow::max_tangent_jump_deg),
      realColumn("max_join_gap", &ResultRow::max_join_gap),
      realColumn("start_position_error", &ResultRow::start_position_error),
      realColumn("goal_position_error", &ResultRow::goal_position_error),
      realColumn("start_heading_error_deg", &ResultRow::start_heading_error_deg),
      realColumn("goal_heading_error_deg", &ResultRow::goal_heading_error_deg),
      integerColumn("dim", &ResultRow::dim),
      integerColumn("degree", &ResultRow::degree),
      textColumn("tags", &ResultRow::tags),
  };
  return table;
}

const Column* findColumn(std::string_view name) {
  for (const auto& column : columns()) {
    if (column.name == name) return &column;
  }
  return nullptr;
}

std::string quoteCsv(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char ch : field) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

// Splits CSV text into records of fields (RFC 4180: quoted fields may hold commas, quotes
// doubled, and line breaks).
Expected<std::vector<std::vector<std::string>>> splitCsv(std::string_view text,
                                                         const std::string& source) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false;
  bool field_started = false;  // distinguishes an empty last line from a record with one empty cell
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_quotes) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
      continue;
    }
    if (ch == '"') {
      if (!field.empty()) {
        return Error{source + ": line " + std::to_string(line) +
                     ": a quote inside an unquoted field (RFC 4180 requires the field quoted)"};
      }
      in_quotes = true;
      field_started = true;
    } else if (ch == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = true;
    } else if (ch == '\n' || ch == '\r') {
      if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (field_started || !field.empty() || !record.empty()) {
        record.push_back(std::move(field));
        records.push_back(std::move(record));
      }
      record.clear();
      field.clear();
      field_started = false;
      ++line;
    } else {
      field += ch;
      field_started = true;
    }
  }
  if (in_quotes) return Error{source + ": a quoted field is not closed at the end of the file"};
  if (field_started || !field.empty() || !record.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

json numberToJson(double value) {
  if (std::isfinite(value)) return value;
  return formatNumber(value);  // "nan", "inf", "-inf"
}

// An embedded JSON value: the parsed text, or the text itself as a JSON string when it is not
// JSON (never lose it).
json embeddedJson(const std::string& text) {
  if (text.empty()) return nullptr;
  json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return text;
  return value;
}

std::string dumpJson(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

json rowToJson(const ResultRow& row) {
  json object = json::object();
  for (const auto& column : columns()) {
    if (column.kind == CellKind::kText) {
      object[column.name] = column.get(row);
      continue;
    }
    const auto value = column.number(row);
    if (!value) {
      object[column.name] = nullptr;
    } else if (column.kind == CellKind::kInteger) {
      object[column.name] = static_cast<long>(*value);
    } else {
      object[column.name] = numberToJson(*value);
    }
  }
  object["diagnostics"] = embeddedJson(row.diagnostics_json);
  object["path"] = embeddedJson(row.path_json);
  return object;
}

Status rowFromJson(const json& object, ResultRow& row, const std::string& where) {
  if (!object.is_object()) return Error{where + ": must be an object"};
  for (const auto& column : columns()) {
    const auto it = object.find(column.name);
    if (it == object.end() || it->is_null()) {
      if (auto status = column.set(row, ""); !status) return Error{where + ": " + status.error()};
      continue;
    }
    std::string text;
    if (it->is_string()) {
      text = it->get<std::string>();
    } else if (it->is_number_integer()) {
      text = std::to_string(it->get<long>());
    } else if (it->is_number()) {
      text = formatNumber(it->get<double>());
    } else {
      return Error{where + ": field '" + column.name + "' = " + dumpJson(*it) +
                   ": must be a string, a number or null"};
    }
    if (column.kind == CellKind::kInteger && it->is_number_float()) {
      return Error{where + ": field '" + column.name + "' = " + text + ": must be an integer"};
    }
    if (auto status = column.set(row, text); !status) return Error{where + ": " + status.error()};
  }
  const auto embedded = [&](const char* key) -> std::string {
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return "";
    if (it->is_string()) return it->get<std::string>();
    return dumpJson(*it);
  };
  row.diagnostics_json = embedded("diagnostics");
  row.path_json = embedded("path");
  return okStatus();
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
  };
  return fields;
}

}  // namespace

const std::vector<std::string>& resultCsvColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& column : columns()) out.push_back(column.name);
    return out;
  }();
  return names;
}

Expected<std::string> resultCellText(const ResultRow& row, std::string_view column) {
  const Column* found = findColumn(column);
  if (!found) return Error{"result column '" + std::string(column) + "': no such column"};
  return found->get(row);
}

std::optional<double> resultNumber(const ResultRow& row, std::string_view column) {
  const Column* found = findColumn(column);
  if (!found || !found->number) return std::nullopt;
  return found->number(row);
}

std::string formatResultsCsv(const std::vector<ResultRow>& rows) {
  std::string out;
  for (const auto& column : columns()) {
    if (&column != &columns().front()) out += ',';
    out += column.name;
  }
  out += '\n';
  for (const auto& row : rows) {
    bool first = true;
    for (const auto& column : columns()) {
      if (!first) out += ',';
      first = false;
      out += quoteCsv(column.get(row));
    }
    out += '\n';
  }
  return out;
}

Expected<std::vector<ResultRow>> parseResultsCsv(std::string_view text, const std::string& source) {
  auto records = splitCsv(text, source);
  if (!records) return Error{records.error()};
  if (records->empty()) return Error{source + ": empty file (expected a header line)"};
  const auto& header = records->front();
  std::vector<const Column*> mapping;
  for (const auto& name : header) mapping.push_back(findColumn(name));
  for (const char* required : {"scenario", "solver", "params", "status"}) {
    bool present = false;
    for (const auto& name : header) present = present || name == required;
    if (!present) return Error{source + ": header has no column '" + required + "'"};
  }
  std::vector<ResultRow> rows;
  for (std::size_t r = 1; r < records->size(); ++r) {
    const auto& record = (*records)[r];
    if (record.size() != header.size()) {
      return Error{source + ": record " + std::to_string(r) + " has " +
                   std::to_string(record.size()) + " fields, the header has " +
                   std::to_string(header.size())};
    }
    ResultRow row;
    for (std::size_t c = 0; c < record.size(); ++c) {
      if (!mapping[c]) continue;
      if (auto status = mapping[c]->set(row, record[c]); !status) {
        return Error{source + ": record " + std::to_string(r) + ": " + status.error()};
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string formatResultsJson(const ResultSet& results) {
  json header = json::object();
  for (const auto& [key, member] : headerFields()) header[key] = results.header.*member;
  std::string out = "{\n\"header\": " + dumpJson(header) + ",\n\"rows\": [";
  for (std::size_t i = 0; i < results.rows.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    out += dumpJson(rowToJson(results.rows[i]));
  }
  out += results.rows.empty() ? "]\n}\n" : "\n]\n}\n";
  return out;
}

Expected<ResultSet> parseResultsJson(std::string_view text, const std::string& source) {
  const json document = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) return Error{source + ": not valid JSON"};
  if (!document.is_object()) return Error{source + ": must be a JSON object"};
  ResultSet results;
  const auto header = document.find("header");
  if (header == document.end() || !header->is_object()) {
    return Error{source + ": field 'header' must be an object"};
  }
  for (const auto& [key, member] : headerFields()) {
    const auto it = header->find(key);
    if (it == header->end()) continue;
    if (!it->is_string()) return Error{source + ": field 'header." + key + "' must be a string"};
    results.header.*member = it->get<std::string>();
  }
  const auto rows = document.find("rows");
  if (rows == document.end() || !rows->is_array()) {
    return Error{source + ": field 'rows' must be an array"};
  }
  for (std::size_t i = 0; i < rows->size(); ++i) {
    ResultRow row;
    if (auto status = rowFromJson((*rows)[i], row, source + ": rows[" + std::to_string(i) + "]");
        !status) {
      return Error{status.error()};
    }
    results.rows.push_back(std::move(row));
  }
  return results;
}

std::string normalizeJsonText(const std::string& json_text) {
  if (json_text.empty()) return json_text;
  const json value = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return json_text;
  return dumpJson(value);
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
