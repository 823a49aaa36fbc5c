#include "bench/tables/table_definition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "bench/io/atomic_write.hpp"
#include "bench/io/json_reader.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

Expected<std::string> readString(const JsonCursor& value, bool required) {
  if (value.missing()) {
    if (required) return value.missingError("a string");
    return std::string();
  }
  return value.string();
}

Expected<std::vector<std::string>> readStringList(const JsonCursor& list) {
  if (list.missing()) return list.missingError("a non-empty list of strings");
  if (!list.isArray() || list.size() == 0) return list.error("must be a non-empty list of strings");
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonCursor item = list.element(i);
    auto text = item.string("must be a non-empty string");
    if (!text || text->empty()) return item.error("must be a non-empty string");
    if (!seen.insert(*text).second) return item.error("appears twice in '" + list.path() + "'");
    out.push_back(std::move(*text));
  }
  return out;
}

Expected<DerivedParam> parseDerived(const JsonCursor& object) {
  if (auto status = object.checkKeys({"from_row", "metric", "transform"}); !status) {
    return Error{status.error()};
  }
  DerivedParam derived;
  auto from_row = readString(object.member("from_row"), true);
  if (!from_row) return Error{from_row.error()};
  auto metric = readString(object.member("metric"), true);
  if (!metric) return Error{metric.error()};
  auto transform = readString(object.member("transform"), false);
  if (!transform) return Error{transform.error()};
  derived.from_row = *from_row;
  derived.metric = *metric;
  derived.transform = transform->empty() ? "identity" : *transform;
  if (derived.from_row.empty()) {
    return object.member("from_row").error("must name another row of this table");
  }
  if (!isNumericResultColumn(derived.metric)) {
    return object.member("metric").error(
        "must be a numeric result column (e.g. max_curvature, length)");
  }
  if (derived.transform != "identity" && derived.transform != "reciprocal") {
    return object.member("transform").error("must be \"identity\" or \"reciprocal\"");
  }
  return derived;
}

Expected<TableRowDefinition> parseRow(const JsonCursor& object) {
  if (!object.isObject()) return object.error("must be an object");
  if (auto status = object.checkKeys(
          {"label", "solver", "params", "paper", "series", "timed", "excess_over"});
      !status) {
    return Error{status.error()};
  }
  TableRowDefinition row;
  auto label = readString(object.member("label"), true);
  if (!label) return Error{label.error()};
  if (label->empty()) return object.member("label").error("must not be empty");
  row.label = *label;
  auto solver = readString(object.member("solver"), true);
  if (!solver) return Error{solver.error()};
  row.solver = *solver;

  if (const JsonCursor params = object.member("params"); !params.missing()) {
    if (!params.isObject()) return params.error("must be an object");
    for (const auto& [name, value] : params.value().items()) {
      const JsonCursor param = params.member(name);
      if (value.is_object()) {
        auto derived = parseDerived(param);
        if (!derived) return Error{derived.error()};
        row.derived[name] = *derived;
      } else if (value.is_string()) {
        row.params[name] = value.get<std::string>();
      } else if (value.is_number()) {
        auto number = param.finiteNumber();
        if (!number) return Error{number.error()};
        row.params[name] = *number;
      } else {
        return param.error("must be a number, a string, or a derived-parameter object");
      }
    }
  }

  auto series = readString(object.member("series"), false);
  if (!series) return Error{series.error()};
  row.series = *series;
  if (const JsonCursor timed = object.member("timed"); !timed.missing()) {
    auto value = timed.boolean();
    if (!value) return Error{value.error()};
    row.timed = *value;
  }
  if (const JsonCursor excess = object.member("excess_over"); !excess.missing()) {
    auto labels = readStringList(excess);
    if (!labels) return Error{labels.error()};
    row.excess_over = *labels;
  }

  if (const JsonCursor paper = object.member("paper"); !paper.missing()) {
    if (!paper.isObject()) return paper.error("must be an object of numbers");
    for (const auto& [name, value] : paper.value().items()) {
      auto number = paper.member(name).finiteNumber();
      if (!number) return Error{number.error()};
      row.paper[name] = *number;
    }
  }
  return row;
}

// The table column a paper value is quoted beside: "time_s" (the paper's Matlab seconds) goes
// beside our time_median_us; any other key is a column name itself.
std::string paperColumn(const std::string& paper_key) {
  return paper_key == "time_s" ? "time_median_us" : paper_key;
}

const TableRowDefinition* findRow(const TableDefinition& table, const std::string& label) {
  for (const auto& row : table.rows) {
    if (row.label == label) return &row;
  }
  return nullptr;
}

std::string tableName(const TableDefinition& table) {
  return (table.source.empty() ? std::string() : table.source + ": ") + "table '" + table.id + "'";
}

const ResultRow* findRowResultAtDepth(const TableDefinition& table, const TableRowDefinition& row,
                                      const std::string& scenario,
                                      const std::vector<ResultRow>& results, int depth);

Expected<ParamSettings> resolveAtDepth(const TableDefinition& table, const TableRowDefinition& row,
                                       const std::string& scenario,
                                       const std::vector<ResultRow>& results, int depth) {
  // A validated table has no cycles; the bound keeps an unvalidated one from recursing forever.
  if (depth > static_cast<int>(table.rows.size())) {
    return Error{tableName(table) + " row '" + row.label + "': derived parameters form a cycle"};
  }
  ParamSettings settings = row.params;
  for (const auto& [name, derived] : row.derived) {
    const std::string what = tableName(table) + " row '" + row.label + "' parameter '" + name +
                             "' for scenario '" + scenario + "'";
    const TableRowDefinition* source_row = findRow(table, derived.from_row);
    if (!source_row) {
      return Error{what + ": from_row '" + derived.from_row + "' is not a row of this table"};
    }
    const ResultRow* source_result =
        findRowResultAtDepth(table, *source_row, scenario, results, depth + 1);
    if (!source_result) {
      return Error{what + ": row '" + derived.from_row + "' has no result for this scenario"};
    }
    if (source_result->status != "ok") {
      return Error{what + ": row '" + derived.from_row + "' failed (" + source_result->status +
                   (source_result->message.empty() ? "" : ": " + source_result->message) + ")"};
    }
    const auto value = resultNumber(*source_result, derived.metric);
    if (!value) {
      return Error{what + ": row '" + derived.from_row + "' has no value for '" + derived.metric +
                   "'"};
    }
    double number = *value;
    if (derived.transform == "reciprocal") {
      if (number == 0.0 || !std::isfinite(number)) {
        return Error{what + ": reciprocal of " + derived.metric + " = " + formatNumber(number) +
                     " is not a finite number"};
      }
      number = 1.0 / number;
    }
    settings[name] = number;
  }
  return settings;
}

bool settingNamesRow(const TableDefinition& table, const TableRowDefinition& row,
                     const std::string& setting) {
  return setting == row.label || setting == table.id + "/" + row.label ||
         setting == table.id + ":" + row.label;
}

const ResultRow* findRowResultAtDepth(const TableDefinition& table, const TableRowDefinition& row,
                                      const std::string& scenario,
                                      const std::vector<ResultRow>& results, int depth) {
  const auto settings = resolveAtDepth(table, row, scenario, results, depth);
  if (settings) {
    const std::string params = formatParams(*settings);
    for (const auto& result : results) {
      if (result.scenario == scenario && result.solver == row.solver && result.params == params) {
        return &result;
      }
    }
  }
  // A row whose derived parameters could not be computed (its dependency failed) is still
  // recorded by the runner, as a failure labelled with the row; find it by that label.
  for (const auto& result : results) {
    if (result.scenario == scenario && result.solver == row.solver &&
        settingNamesRow(table, row, result.setting)) {
      return &result;
    }
  }
  return nullptr;
}

// Depth-first search for a cycle through derived parameters starting at `label`.
bool reachesCycle(const TableDefinition& table, const std::string& label,
                  std::set<std::string>& on_stack, std::set<std::string>& done) {
  if (done.count(label)) return false;
  if (on_stack.count(label)) return true;
  on_stack.insert(label);
  if (const TableRowDefinition* row = findRow(table, label)) {
    for (const auto& [name, derived] : row->derived) {
      if (reachesCycle(table, derived.from_row, on_stack, done)) return true;
    }
  }
  on_stack.erase(label);
  done.insert(label);
  return false;
}

}  // namespace

Expected<TableDefinition> parseTableDefinition(std::string_view json_text,
                                               const std::string& source) {
  auto document = parseJsonDocument(json_text, source);
  if (!document) return Error{document.error()};
  const JsonCursor root(*document, source);
  if (!root.isObject()) return root.error("must be a JSON object (one table per file)");
  if (auto status = root.checkKeys(
          {"id", "kind", "title", "paper_reference", "notes", "scenarios", "columns", "rows"});
      !status) {
    return Error{status.error()};
  }

  TableDefinition table;
  table.source = source;
  auto id = readString(root.member("id"), true);
  if (!id) return Error{id.error()};
  static const std::regex id_pattern("[a-z0-9-]+");
  if (!std::regex_match(*id, id_pattern)) {
    return root.member("id").error("must be non-empty and use only [a-z0-9-]");
  }
  table.id = *id;
  auto kind = readString(root.member("kind"), false);
  if (!kind) return Error{kind.error()};
  table.kind = kind->empty() ? "table" : *kind;
  if (table.kind != "table" && table.kind != "sweep" && table.kind != "distance") {
    return root.member("kind").error("must be \"table\", \"sweep\" or \"distance\"");
  }
  for (auto [key, target] :
       {std::pair{"title", &table.title}, std::pair{"paper_reference", &table.paper_reference},
        std::pair{"notes", &table.notes}}) {
    auto text = readString(root.member(key), false);
    if (!text) return Error{text.error()};
    *target = *text;
  }
  if (table.title.empty()) table.title = table.id;

  auto scenarios = readStringList(root.member("scenarios"));
  if (!scenarios) return Error{scenarios.error()};
  table.scenarios = *scenarios;
  auto columns = readStringList(root.member("columns"));
  if (!columns) return Error{columns.error()};
  table.columns = *columns;
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    if (!isNumericResultColumn(table.columns[i])) {
      return root.member("columns").element(i).error(fmt::format(
          "must be a numeric result column ({})", fmt::join(numericResultColumnNames(), ", ")));
    }
  }

  const JsonCursor rows = root.member("rows");
  if (rows.missing()) return rows.missingError("a non-empty list of rows");
  if (!rows.isArray() || rows.size() == 0) return rows.error("must be a non-empty list of rows");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const JsonCursor item = rows.element(i);
    auto row = parseRow(item);
    if (!row) return Error{row.error()};
    if (!labels.insert(row->label).second) {
      return item.member("label").error("two rows have this label");
    }
    for (const auto& [key, value] : row->paper) {
      const std::string column = paperColumn(key);
      if (std::find(table.columns.begin(), table.columns.end(), column) == table.columns.end()) {
        return item.member("paper").member(key).error("quotes a column the table does not have ('" +
                                                      column +
                                                      "'); \"time_s\" goes beside time_median_us");
      }
    }
    table.rows.push_back(std::move(*row));
  }
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    if (!row.series.empty() && table.kind != "sweep") {
      return rows.element(i).member("series").error(
          "is for tables of kind \"sweep\" only (a line of the trade-off figure)");
    }
    for (std::size_t k = 0; k < row.excess_over.size(); ++k) {
      const JsonCursor field = rows.element(i).member("excess_over").element(k);
      if (table.kind != "distance") {
        return field.error("is for tables of kind \"distance\" only");
      }
      if (row.excess_over[k] == row.label) {
        return field.error("a row cannot be measured over itself");
      }
      if (!findRow(table, row.excess_over[k]))
        return field.error("no row of this table has that label");
    }
  }
  return table;
}

Expected<std::vector<TableDefinition>> loadTableDefinitions(
    const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    return Error{directory.string() + ": not a directory of table definitions"};
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") {
      files.push_back(entry.path());
    }
  }
  if (ec) return Error{directory.string() + ": cannot list: " + ec.message()};
  std::sort(files.begin(), files.end());

  std::vector<TableDefinition> tables;
  std::set<std::string> ids;
  for (const auto& file : files) {
    auto text = readWholeFile(file);
    if (!text) return Error{text.error()};
    auto table = parseTableDefinition(*text, file.string());
    if (!table) return Error{table.error()};
    if (!ids.insert(table->id).second) {
      return Error{file.string() + ": field 'id' = \"" + table->id +
                   "\": another table file in this folder has the same id"};
    }
    tables.push_back(std::move(*table));
  }
  return tables;
}

Status validateTableDefinition(const TableDefinition& table, const SolverRegistry& registry,
                               const std::vector<std::string>& scenario_names) {
  const std::string where = tableName(table);
  for (std::size_t i = 0; i < table.scenarios.size(); ++i) {
    const auto& name = table.scenarios[i];
    if (std::find(scenario_names.begin(), scenario_names.end(), name) == scenario_names.end()) {
      return Error{where + ": field 'scenarios[" + std::to_string(i) + "]' = \"" + name +
                   "\": no scenario of that name in the corpus"};
    }
  }
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    const std::string field = "rows[" + std::to_string(i) + "]";
    const Solver* solver = registry.find(row.solver);
    if (!solver) {
      return Error{fmt::format("{}: field '{}.solver' = \"{}\": unknown solver (known: {})", where,
                               field, row.solver, fmt::join(registry.names(), ", "))};
    }
    const auto& specs = solver->parameters();
    if (auto resolved = resolveParams(specs, row.params); !resolved) {
      return Error{where + ": field '" + field + ".params': " + resolved.error()};
    }
    for (const auto& [name, derived] : row.derived) {
      const std::string param_field = field + ".params." + name;
      const auto spec = std::find_if(specs.begin(), specs.end(),
                                     [&name = name](const ParamSpec& s) { return s.name == name; });
      if (spec == specs.end()) {
        return Error{where + ": field '" + param_field + "': solver '" + row.solver +
                     "' has no parameter '" + name + "'"};
      }
      if (spec->type == ParamType::kChoice) {
        return Error{where + ": field '" + param_field + "': parameter '" + name +
                     "' is a choice and cannot be derived from a number"};
      }
      if (row.params.count(name)) {
        return Error{where + ": field '" + param_field + "': parameter '" + name +
                     "' is both fixed and derived"};
      }
      if (derived.from_row == row.label) {
        return Error{where + ": field '" + param_field + ".from_row' = \"" + derived.from_row +
                     "\": a row cannot derive a parameter from itself"};
      }
      if (!findRow(table, derived.from_row)) {
        return Error{where + ": field '" + param_field + ".from_row' = \"" + derived.from_row +
                     "\": no row of this table has that label"};
      }
    }
  }
  std::set<std::string> done;
  for (const auto& row : table.rows) {
    std::set<std::string> on_stack;
    if (reachesCycle(table, row.label, on_stack, done)) {
      return Error{where + ": row '" + row.label +
                   "': its derived parameters depend on themselves through a cycle of rows"};
    }
  }
  return okStatus();
}

Expected<ParamSettings> resolveRowSettings(const TableDefinition& table,
                                           const TableRowDefinition& row,
                                           const std::string& scenario,
                                           const std::vector<ResultRow>& results) {
  return resolveAtDepth(table, row, scenario, results, 0);
}

const ResultRow* findRowResult(const TableDefinition& table, const TableRowDefinition& row,
                               const std::string& scenario, const std::vector<ResultRow>& results) {
  return findRowResultAtDepth(table, row, scenario, results, 0);
}

}  // namespace smoothbench
