// The golden reader test (issue 25): the COMMITTED reports/reference/results.json and results.csv,
// read with independent parsers (nlohmann::json; an RFC 4180 splitter written here), compared
// field by field with what the harness's reader makes of them and with what the writer's schema
// declares. A round trip (write, then read) cannot see a key or a column renamed in writer and
// reader together; the committed files were written before the rename, so this test does.
//  - header: every key of the committed header is read into its field and written back under the
//    same key with the same value;
//  - schema: the committed column list (name, type, unit, source) is a prefix of the schema's
//    (columns are appended at the end, never renamed or reordered; columns added after the
//    reference was written are allowed and read as missing), its json-only fields a prefix of
//    the schema's, its statuses among the schema's;
//  - rows: every cell of every committed JSON row is the value the reader stores in that column;
//    every CSV record has the committed JSON row's values, and the reader of results.csv stores
//    them too.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/io/solver_json.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {
namespace {

using Json = nlohmann::json;

const std::filesystem::path kReference =
    std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "reports" / "reference";

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const Json& committedJson() {
  static const Json json = Json::parse(readFile(kReference / "results.json"));
  return json;
}

// RFC 4180, independent of bench/io/csv: quoted fields may hold commas, quotes ("") and line
// breaks; records end at \n or \r\n outside quotes.
std::vector<std::vector<std::string>> splitRecords(const std::string& text) {
  std::vector<std::vector<std::string>> records(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      records.back().push_back(field);
      field.clear();
    } else if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (c == '\r') ++i;
      records.back().push_back(field);
      field.clear();
      records.emplace_back();
    } else {
      field += c;
    }
  }
  if (!field.empty() || !records.back().empty()) {
    records.back().push_back(field);
  } else {
    records.pop_back();  // the file ends with a line break
  }
  return records;
}

// The committed schema's column names, in order.
std::vector<std::string> committedColumns() {
  std::vector<std::string> names;
  for (const Json& column : committedJson().at("schema").at("columns")) {
    names.push_back(column.at("name").get<std::string>());
  }
  return names;
}

// A committed JSON cell against the reader's value of its column: text as text, numbers exactly
// (the non-finite ones as the strings "nan", "inf", "-inf"), null as absent.
::testing::AssertionResult sameCell(const Json& committed, const CellValue& read) {
  if (committed.is_null()) {
    if (std::holds_alternative<std::monostate>(read)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "committed null, read " << cellText(read);
  }
  if (const auto* text = std::get_if<std::string>(&read)) {
    if (committed.is_string() && committed.get<std::string>() == *text) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "committed " << committed.dump() << ", read \"" << *text << "\"";
  }
  if (const auto* integer = std::get_if<long>(&read)) {
    if (committed.is_number_integer() && committed.get<long>() == *integer) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "committed " << committed.dump() << ", read " << *integer;
  }
  if (const auto* real = std::get_if<double>(&read)) {
    if (committed.is_number() && committed.get<double>() == *real) {
      return ::testing::AssertionSuccess();
    }
    if (committed.is_string()) {
      const std::string s = committed.get<std::string>();
      if ((s == "nan" && std::isnan(*real)) || (s == "inf" && *real == HUGE_VAL) ||
          (s == "-inf" && *real == -HUGE_VAL)) {
        return ::testing::AssertionSuccess();
      }
    }
    return ::testing::AssertionFailure()
           << "committed " << committed.dump() << ", read " << formatNumber(*real);
  }
  return ::testing::AssertionFailure() << "committed " << committed.dump() << ", read absent";
}

// A CSV field against the committed JSON cell of the same row and column.
::testing::AssertionResult sameAsJson(const std::string& field, const Json& committed) {
  if (committed.is_null()) {
    if (field.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "CSV '" << field << "', JSON null";
  }
  if (committed.is_string()) {
    if (committed.get<std::string>() == field) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "CSV '" << field << "', JSON " << committed.dump();
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error == std::errc() && end == field.data() + field.size() &&
      value == committed.get<double>()) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "CSV '" << field << "', JSON " << committed.dump();
}

TEST(CommittedReference, EveryHeaderKeyIsReadIntoItsFieldAndWrittenBackUnderTheSameKey) {
  const Json& header = committedJson().at("header");
  ASSERT_TRUE(header.is_object());
  ASSERT_GE(header.size(), 10u);
  const auto read = readResultSet(kReference);
  ASSERT_TRUE(read.ok()) << read.error();
  const Json written = Json::parse(formatResultsJson(*read)).at("header");
  for (const auto& [key, value] : header.items()) {
    ASSERT_TRUE(written.contains(key))
        << "the committed header key '" << key << "' is not written by the writer (renamed?)";
    EXPECT_EQ(written.at(key), value) << "header key '" << key << "' was not read back";
    if (value.is_string()) {
      EXPECT_FALSE(value.get<std::string>().empty() && key != "shard") << key << " is empty";
    }
  }
  // The fields a run always records are present in the committed file (so the loop above saw
  // them): a reader that silently reads a renamed key as empty is caught field by field.
  for (const char* key :
       {"tool_version", "git_revision", "build_type", "compiler", "cpu", "date_utc",
        "corpus_version", "command_line", "timing_method", "shard", "skipped_files", "solvers"}) {
    EXPECT_TRUE(header.contains(key)) << key;
  }
  EXPECT_EQ(read->header.corpus_version, header.at("corpus_version").get<std::string>());
  EXPECT_EQ(read->header.git_revision, header.at("git_revision").get<std::string>());
  EXPECT_EQ(read->header.timing_method, header.at("timing_method").get<std::string>());
  ASSERT_EQ(read->header.solvers.size(), header.at("solvers").size());
}

TEST(CommittedReference, TheCommittedSchemaIsAPrefixOfTheWritersSchema) {
  const Json& committed = committedJson().at("schema");
  const Json current = resultSchemaToJson();
  const Json& committed_columns = committed.at("columns");
  const Json& current_columns = current.at("columns");
  ASSERT_LE(committed_columns.size(), current_columns.size())
      << "columns are appended, never removed";
  ASSERT_GE(committed_columns.size(), 39u);
  for (std::size_t c = 0; c < committed_columns.size(); ++c) {
    for (const char* field : {"name", "type", "unit", "source"}) {
      EXPECT_EQ(committed_columns[c].at(field), current_columns[c].at(field))
          << "column " << c << " (" << committed_columns[c].at("name") << "): " << field;
    }
  }
  // The same columns, in the same order, are the writer's CSV header.
  const std::vector<std::string> csv = resultCsvColumns();
  const std::vector<std::string> names = committedColumns();
  ASSERT_LE(names.size(), csv.size());
  EXPECT_EQ(std::vector<std::string>(csv.begin(), csv.begin() + static_cast<long>(names.size())),
            names);

  std::vector<std::string> committed_json_only, current_json_only;
  for (const Json& f : committed.at("json_only_fields")) {
    committed_json_only.push_back(f.at("name").get<std::string>());
  }
  for (const Json& f : current.at("json_only_fields")) {
    current_json_only.push_back(f.at("name").get<std::string>());
  }
  ASSERT_LE(committed_json_only.size(), current_json_only.size());
  EXPECT_EQ(std::vector<std::string>(
                current_json_only.begin(),
                current_json_only.begin() + static_cast<long>(committed_json_only.size())),
            committed_json_only)
      << "json-only fields are appended, never renamed";
  std::vector<std::string> current_statuses;
  for (const Json& s : current.at("statuses")) current_statuses.push_back(s.at("name"));
  for (const Json& s : committed.at("statuses")) {
    EXPECT_NE(std::find(current_statuses.begin(), current_statuses.end(),
                        s.at("name").get<std::string>()),
              current_statuses.end())
        << s.at("name");
  }
}

TEST(CommittedReference, EveryCellOfEveryJsonRowIsReadIntoItsColumn) {
  const Json& rows = committedJson().at("rows");
  const auto read = readResultSet(kReference);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->rows.size(), rows.size());
  ASSERT_GE(rows.size(), 100u);
  const std::vector<std::string> names = committedColumns();
  // Columns appended after the reference was written are missing from it, and only those.
  const auto& columns = resultColumns();
  std::vector<std::string> appended;
  for (std::size_t c = names.size(); c < columns.size(); ++c) {
    appended.emplace_back(columns[c].name);
  }
  EXPECT_EQ(read->missing_columns, appended);
  std::vector<std::string> json_only;
  for (const Json& f : committedJson().at("schema").at("json_only_fields")) {
    json_only.push_back(f.at("name").get<std::string>());
  }
  std::size_t compared = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Json& row = rows[r];
    // Every key of a row is a schema column or a json-only field, and every column is written.
    for (const auto& [key, value] : row.items()) {
      EXPECT_TRUE(std::find(names.begin(), names.end(), key) != names.end() ||
                  std::find(json_only.begin(), json_only.end(), key) != json_only.end())
          << "row " << r << ": key '" << key << "' is neither a column nor a json-only field";
    }
    for (std::size_t c = 0; c < names.size(); ++c) {
      ASSERT_TRUE(row.contains(names[c])) << "row " << r << " has no '" << names[c] << "'";
      const ResultColumn* column = findResultColumn(names[c]);
      ASSERT_NE(column, nullptr) << names[c];
      EXPECT_TRUE(sameCell(row.at(names[c]), column->get(read->rows[r])))
          << "row " << r << " (" << row.at("scenario") << ", " << row.at("solver") << ", "
          << row.at("params") << "), column '" << names[c] << "'";
      ++compared;
    }
    EXPECT_EQ(pathKindName(read->rows[r].summary.path_kind), row.at("path_kind").get<std::string>())
        << "row " << r;
    EXPECT_EQ(read->rows[r].path.segments.size(), row.at("path").size()) << "row " << r;
  }
  EXPECT_EQ(compared, rows.size() * names.size());
}

TEST(CommittedReference, EveryCsvFieldIsTheJsonRowsValueAndIsReadIntoItsColumn) {
  const std::string text = readFile(kReference / "results.csv");
  const auto records = splitRecords(text);
  const Json& rows = committedJson().at("rows");
  const std::vector<std::string> names = committedColumns();
  ASSERT_EQ(records.size(), rows.size() + 1);
  EXPECT_EQ(records.front(), names) << "results.csv's header is the committed schema's columns";
  const auto read = parseResultsCsv(text, "results.csv");
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->rows.size(), rows.size());
  const auto& columns = resultColumns();
  std::vector<std::string> appended;
  for (std::size_t c = names.size(); c < columns.size(); ++c) {
    appended.emplace_back(columns[c].name);
  }
  EXPECT_EQ(read->missing_columns, appended);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& record = records[r + 1];
    ASSERT_EQ(record.size(), names.size()) << "record " << r + 1;
    for (std::size_t c = 0; c < names.size(); ++c) {
      const Json& committed = rows[r].at(names[c]);
      EXPECT_TRUE(sameAsJson(record[c], committed))
          << "record " << r + 1 << ", column '" << names[c] << "'";
      const ResultColumn* column = findResultColumn(names[c]);
      ASSERT_NE(column, nullptr) << names[c];
      const CellValue cell = column->get(read->rows[r]);
      // A CSV cannot tell an empty text from an absent one: both read as "".
      if (committed.is_null() && column->type == ColumnType::kText) {
        EXPECT_EQ(cellText(cell), "") << "record " << r + 1 << ", column '" << names[c] << "'";
      } else {
        EXPECT_TRUE(sameCell(committed, cell))
            << "record " << r + 1 << ", column '" << names[c] << "'";
      }
    }
  }
}

}  // namespace
}  // namespace smoothbench
