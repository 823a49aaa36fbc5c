// `smoothbench export` end to end through the binary, on a small real run (three scenarios: one
// planned in 8 trials, one without obstacles (clearance inf), one with explicit control points,
// where cubic-spline is `unsupported`, so its row has no metrics; composite and cubic-spline):
//  - the log is checked by a reader of OMPL's benchmark-log grammar written here, independent of
//    the writer: one experiment, the planners (one per solver and params), the run properties and
//    their types, the run counts, and the missing fields (empty between "; ");
//  - OMPL's own ompl_benchmark_statistics reads the log into a database (skipped when the program
//    is absent), whose tables and row counts are checked with SQLite;
//  - `--format ompl-db` writes a database checked the same way, and equal to the script's;
//  - values no run gives here (−inf, NaN, a kinked path, a status the schema does not list) are
//    written as the mapping says;
//  - errors name the flag or file, the value and the rule.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/export/ompl_benchmark.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"
#include "support/cli_fixture.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// An independent reader of OMPL's benchmark log (OMPL's doc/markdown/benchmark.md, as
// ompl_benchmark_statistics parses it). It throws std::runtime_error naming the line it expected.

struct LogPlanner {
  std::string name;
  std::vector<std::string> common;                          // "name = value" lines
  std::vector<std::pair<std::string, std::string>> fields;  // (name, TYPE) per run property
  std::vector<std::vector<std::string>> runs;               // the fields of each run, "" missing
};

struct LogExperiment {
  std::string library, version, name, host, date, setup, cpuinfo;
  std::map<std::string, std::string> properties;  // "name TYPE" -> value
  std::string seed, time_limit, memory_limit, total_time;
  std::optional<int> runs_per_planner;
  std::map<std::string, std::vector<std::string>> enums;
  std::vector<LogPlanner> planners;
};

class LogReader {
 public:
  explicit LogReader(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }

  LogExperiment read() {
    LogExperiment e;
    {
      const auto words = split(next("<library> version <version>"));
      expect(words.size() == 3 && words[1] == "version", "<library> version <version>");
      e.library = words[0];
      e.version = words[2];
    }
    e.name = after(next("Experiment <name>"), "Experiment ");
    expect(!e.name.empty() && e.name.find(' ') == std::string::npos, "a one-word name");
    if (endsWith(peek(), " experiment properties")) {
      const int count = leadingCount(next(""));
      for (int i = 0; i < count; ++i) {
        const std::string line = next("<name> <TYPE> = <value>");
        const auto eq = line.find(" = ");
        expect(eq != std::string::npos, "<name> <TYPE> = <value>");
        e.properties[line.substr(0, eq)] = line.substr(eq + 3);
      }
    }
    e.host = after(next("Running on <host>"), "Running on ");
    e.date = after(next("Starting at <date>"), "Starting at ");
    e.setup = block();
    if (peek() == "<<<|") e.cpuinfo = block();
    e.seed = before(next("<seed> is the random seed"), " is the random seed");
    e.time_limit = before(next("<t> seconds per run"), " seconds per run");
    e.memory_limit = before(next("<m> MB per run"), " MB per run");
    if (endsWith(peek(), " runs per planner")) e.runs_per_planner = leadingCount(next(""));
    e.total_time =
        before(next("<t> seconds spent to collect the data"), " seconds spent to collect the data");
    if (endsWith(peek(), " enum types") || endsWith(peek(), " enum type")) {
      const int count = leadingCount(next(""));
      for (int i = 0; i < count; ++i) {
        std::vector<std::string> parts;
        std::stringstream line(next("<enum>|<value>|..."));
        std::string part;
        while (std::getline(line, part, '|')) parts.push_back(part);
        expect(parts.size() >= 2, "an enum with values");
        e.enums[parts[0]] = std::vector<std::string>(parts.begin() + 1, parts.end());
      }
    }
    const std::string planners_line = next("<n> planners");
    expect(endsWith(planners_line, " planners"), "<n> planners");
    const int planners = leadingCount(planners_line);
    for (int p = 0; p < planners; ++p) e.planners.push_back(planner());
    expect(at_ == lines_.size(), "the end of the log after the last planner");
    return e;
  }

 private:
  LogPlanner planner() {
    LogPlanner planner;
    planner.name = next("<planner name>");
    expect(!planner.name.empty(), "a planner name");
    const std::string common = next("<n> common properties");
    expect(endsWith(common, " common properties"), "<n> common properties");
    for (int i = leadingCount(common); i > 0; --i) planner.common.push_back(next("<setting>"));
    const std::string properties = next("<n> properties for each run");
    expect(endsWith(properties, " properties for each run"), "<n> properties for each run");
    for (int i = leadingCount(properties); i > 0; --i) {
      const auto words = split(next("<name> <TYPE>"));
      expect(words.size() >= 2, "<name> <TYPE>");
      std::string name = words[0];
      for (std::size_t w = 1; w + 1 < words.size(); ++w) name += "_" + words[w];
      planner.fields.emplace_back(name, words.back());
    }
    const std::string runs = next("<n> runs");
    expect(endsWith(runs, " runs"), "<n> runs");
    for (int i = leadingCount(runs); i > 0; --i) {
      const std::string line = next("<value>; <value>; ...");
      // Every field, the last one too, is followed by "; ".
      std::vector<std::string> values;
      std::size_t start = 0;
      for (auto sep = line.find("; "); sep != std::string::npos; sep = line.find("; ", start)) {
        values.push_back(line.substr(start, sep - start));
        start = sep + 2;
      }
      expect(start == line.size(), "a run line ending in \"; \"");
      expect(values.size() == planner.fields.size(), "one field per run property");
      planner.runs.push_back(std::move(values));
    }
    expect(next(".") == ".", "'.' ending the planner (no progress properties)");
    return planner;
  }

  std::string block() {
    expect(next("<<<|") == "<<<|", "<<<|");
    std::string text;
    for (std::string line = next("|>>>"); line.rfind("|>>>", 0) != 0; line = next("|>>>")) {
      text += line + "\n";
    }
    return text;
  }

  const std::string& peek() const {
    static const std::string end;
    return at_ < lines_.size() ? lines_[at_] : end;
  }
  std::string next(const std::string& what) {
    if (at_ >= lines_.size()) throw std::runtime_error("log ends where " + what + " was expected");
    return lines_[at_++];
  }
  void expect(bool ok, const std::string& what) const {
    if (!ok) {
      throw std::runtime_error("line " + std::to_string(at_) + " ('" +
                               (at_ > 0 ? lines_[at_ - 1] : std::string()) + "'): expected " +
                               what);
    }
  }
  int leadingCount(const std::string& line) const {
    std::size_t used = 0;
    int count = -1;
    try {
      count = std::stoi(line, &used);
    } catch (const std::exception&) {
    }
    expect(count >= 0 && used > 0 && used < line.size() && line[used] == ' ', "a leading count");
    return count;
  }
  std::string after(const std::string& line, const std::string& prefix) const {
    expect(line.rfind(prefix, 0) == 0, "'" + prefix + "...'");
    return line.substr(prefix.size());
  }
  std::string before(const std::string& line, const std::string& suffix) const {
    expect(endsWith(line, suffix), "'..." + suffix + "'");
    return line.substr(0, line.size() - suffix.size());
  }
  static bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  static std::vector<std::string> split(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    return words;
  }

  std::vector<std::string> lines_;
  std::size_t at_ = 0;
};

// ---------------------------------------------------------------------------------------------
// SQLite, read only.

class Db {
 public:
  explicit Db(const fs::path& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << file << ": " << sqlite3_errmsg(db_);
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // Every row of `sql`, each value as text ("NULL" for NULL) prefixed with its storage type.
  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    std::vector<std::vector<std::string>> out;
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(statement) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(statement); ++i) {
        switch (sqlite3_column_type(statement, i)) {
          case SQLITE_NULL:
            row.emplace_back("NULL");
            break;
          case SQLITE_INTEGER:
            row.push_back("i:" + std::to_string(sqlite3_column_int64(statement, i)));
            break;
          case SQLITE_FLOAT: {
            // SQLite's own text-to-real conversion (the script inserts text) may differ from
            // the exact double in the last bit: compare to 12 digits.
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "r:%.12g", sqlite3_column_double(statement, i));
            row.emplace_back(buffer);
            break;
          }
          default:
            row.push_back("t:" + std::string(reinterpret_cast<const char*>(
                                     sqlite3_column_text(statement, i))));
        }
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(statement);
    return out;
  }
  long count(const std::string& sql) const {
    const auto result = rows(sql);
    if (result.size() != 1 || result[0].size() != 1 || result[0][0].rfind("i:", 0) != 0) return -1;
    return std::stol(result[0][0].substr(2));
  }
  std::set<std::string> objects(const std::string& type) const {
    std::set<std::string> names;
    for (const auto& row : rows("SELECT name FROM sqlite_master WHERE type = '" + type + "'")) {
      names.insert(row[0].substr(2));
    }
    return names;
  }
  // (name, declared type) of each column of `table`.
  std::vector<std::pair<std::string, std::string>> columns(const std::string& table) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& row : rows("PRAGMA table_info(" + table + ")")) {
      out.emplace_back(row[1].substr(2), row[2].substr(2));
    }
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

std::string plannerName(const ResultRow& row) {
  return row.params.empty() ? row.solver : row.solver + "[" + row.params + "]";
}

std::optional<std::string> findProgram(const std::string& name) {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
    const fs::path candidate = fs::path(dir) / name;
    if (fs::exists(candidate)) return candidate.string();
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------

class OmplExportTest : public testing::CliFixture {
 protected:
  OmplExportTest() : CliFixture("ompl-export") {}

  void SetUp() override {
    const std::string data = std::string(SMOOTHBENCH_SOURCE_DIR) + "/data/scenarios/";
    run_ = (temp_ / "run").string();
    ASSERT_EQ(smoothbench("run --corpus " + data + "rrt-trials-2d.json --corpus " + data +
                          "ex-control-points-2d-deg5.json --corpus " + data +
                          "ex-basic-2d-deg6.json --solvers composite,cubic-spline "
                          "--no-tables --no-report --repetitions 1 --min-time-ms 0 --isolate off "
                          "--progress never --out " +
                          run_),
              0)
        << err();
    auto results = readResultSet(run_);
    ASSERT_TRUE(results.ok()) << results.error();
    results_ = std::move(*results);
    for (const auto& row : results_.rows) {
      const std::string name =
          row.params.empty() ? row.solver : row.solver + "[" + row.params + "]";
      if (std::find(planner_names_.begin(), planner_names_.end(), name) == planner_names_.end()) {
        planner_names_.push_back(name);
      }
      ++runs_of_[name];
      if (!row.metrics) ++rows_without_metrics_;
    }
    ASSERT_GE(results_.rows.size(), 20u);
    ASSERT_EQ(rows_without_metrics_, 1);  // cubic-spline on explicit control points
  }

  LogExperiment readLog(const fs::path& file) {
    const auto text = readWholeFile(file);
    EXPECT_TRUE(text.ok());
    try {
      return LogReader(text.value()).read();
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << e.what();
      return {};
    }
  }

  // The tables and row counts of a database made of the run's export (issue 20, item 3).
  void checkDatabase(const fs::path& file) {
    ASSERT_TRUE(fs::exists(file)) << file;
    const Db db(file);
    const std::set<std::string> tables = db.objects("table");
    for (const char* table : {"experiments", "plannerConfigs", "enums", "runs", "progress"}) {
      EXPECT_TRUE(tables.count(table)) << table << " missing from " << file;
    }
    const long rows = static_cast<long>(results_.rows.size());
    EXPECT_EQ(db.count("SELECT count(*) FROM experiments"), 1);
    EXPECT_EQ(db.count("SELECT count(*) FROM plannerConfigs"),
              static_cast<long>(planner_names_.size()));
    EXPECT_EQ(db.count("SELECT count(*) FROM runs"), rows);
    EXPECT_EQ(db.count("SELECT count(*) FROM progress"), 0);
    EXPECT_EQ(db.count("SELECT count(*) FROM enums WHERE name = 'status'"),
              static_cast<long>(resultStatuses().size()));
    EXPECT_EQ(db.count("SELECT count(*) FROM enums WHERE name = 'scenario'"), 3);
    // The run properties are columns after id, experimentid and plannerid, with their types.
    const auto columns = db.columns("runs");
    ASSERT_GT(columns.size(), 10u);
    EXPECT_EQ(columns[3], (std::pair<std::string, std::string>{"time", "REAL"}));
    EXPECT_EQ(columns[4], (std::pair<std::string, std::string>{"solved", "BOOLEAN"}));
    EXPECT_EQ(columns[5], (std::pair<std::string, std::string>{"status", "ENUM"}));
    // Per planner, its rows; solved = feasible; failed rows count as missing data.
    for (const auto& name : planner_names_) {
      EXPECT_EQ(db.count("SELECT count(*) FROM runs JOIN plannerConfigs ON plannerid = "
                         "plannerConfigs.id WHERE plannerConfigs.name = '" +
                         name + "'"),
                runs_of_[name])
          << name;
    }
    long feasible = 0;
    for (const auto& row : results_.rows) feasible += isFeasible(row) ? 1 : 0;
    EXPECT_EQ(db.count("SELECT sum(solved) FROM runs"), feasible);
    EXPECT_EQ(db.count("SELECT count(*) FROM runs WHERE length IS NULL"), rows_without_metrics_);
    EXPECT_EQ(db.count("SELECT count(*) FROM runs WHERE time IS NULL"), rows_without_metrics_);
    EXPECT_EQ(db.count("SELECT count(*) FROM runs r JOIN enums e ON e.name = 'status' AND "
                       "e.value = r.status WHERE e.description = 'unsupported'"),
              1);
    EXPECT_EQ(db.count("SELECT count(*) FROM experiments WHERE version LIKE 'smoothbench %'"), 1);
  }

  std::string run_;
  ResultSet results_;
  std::vector<std::string> planner_names_;
  std::map<std::string, long> runs_of_;
  long rows_without_metrics_ = 0;
};

TEST_F(OmplExportTest, LogFollowsOmplsGrammar) {
  const fs::path log = temp_ / "bench.log";
  ASSERT_EQ(smoothbench("export --format ompl-log " + run_ + " --out " + log.string()), 0) << err();
  EXPECT_NE(out().find(std::to_string(results_.rows.size()) + " runs"), std::string::npos) << out();
  const LogExperiment e = readLog(log);

  EXPECT_EQ(e.library, "smoothbench");
  EXPECT_EQ(e.name, "smoothbench-corpus-" + results_.header.corpus_version.substr(7));
  EXPECT_EQ(e.date, results_.header.date_utc);
  EXPECT_NE(e.setup.find(results_.header.corpus_version), std::string::npos) << e.setup;
  EXPECT_EQ(e.cpuinfo, results_.header.cpu + "\n");
  EXPECT_EQ(e.seed, "0");
  EXPECT_EQ(e.time_limit, "0");
  EXPECT_EQ(e.memory_limit, "0");
  EXPECT_FALSE(e.runs_per_planner.has_value());  // planners of 9 runs and of 1: no common count

  // Enums: our statuses, in schema order; the scenarios.
  ASSERT_TRUE(e.enums.count("status"));
  ASSERT_EQ(e.enums.at("status").size(), resultStatuses().size());
  for (std::size_t i = 0; i < resultStatuses().size(); ++i) {
    EXPECT_EQ(e.enums.at("status")[i], resultStatuses()[i].name);
  }
  ASSERT_TRUE(e.enums.count("scenario"));
  const std::vector<std::string>& scenarios = e.enums.at("scenario");
  EXPECT_EQ(
      std::set<std::string>(scenarios.begin(), scenarios.end()),
      (std::set<std::string>{"rrt-trials-2d", "ex-control-points-2d-deg5", "ex-basic-2d-deg6"}));

  // Planners: one per (solver, params), with the params as settings.
  std::vector<std::string> names;
  for (const auto& planner : e.planners) names.push_back(planner.name);
  EXPECT_EQ(names, planner_names_);
  std::size_t total_runs = 0;
  long infinite_clearances = 0, failed = 0;
  for (const auto& planner : e.planners) {
    SCOPED_TRACE(planner.name);
    total_runs += planner.runs.size();
    EXPECT_EQ(static_cast<long>(planner.runs.size()), runs_of_[planner.name]);
    if (planner.name == "composite[w1=0;w2=1]") {
      EXPECT_EQ(planner.common, (std::vector<std::string>{"w1 = 0", "w2 = 1"}));
    }
    if (planner.name == "cubic-spline") {
      EXPECT_TRUE(planner.common.empty());
    }

    // Properties: time, solved, status first; the metrics with their types; OMPL's types only.
    ASSERT_GE(planner.fields.size(), 3u);
    EXPECT_EQ(planner.fields[0], (std::pair<std::string, std::string>{"time", "REAL"}));
    EXPECT_EQ(planner.fields[1], (std::pair<std::string, std::string>{"solved", "BOOLEAN"}));
    EXPECT_EQ(planner.fields[2], (std::pair<std::string, std::string>{"status", "ENUM"}));
    std::map<std::string, std::string> type_of;
    for (const auto& [name, type] : planner.fields) {
      EXPECT_TRUE(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" || type == "ENUM")
          << name << " " << type;
      EXPECT_TRUE(type_of.emplace(name, type).second) << name << " twice";
    }
    EXPECT_EQ(type_of["scenario"], "ENUM");
    EXPECT_EQ(type_of["trial"], "INTEGER");
    EXPECT_EQ(type_of["length"], "REAL");
    EXPECT_EQ(type_of["bending_energy"], "REAL");
    EXPECT_EQ(type_of["curvature_jumps"], "INTEGER");
    EXPECT_EQ(type_of["collision_free"], "BOOLEAN");
    EXPECT_EQ(type_of.count("feasible"), 0u);  // it is `solved`
    EXPECT_EQ(type_of.count("message"), 0u);   // text

    const auto index = [&planner](const std::string& name) {
      for (std::size_t i = 0; i < planner.fields.size(); ++i) {
        if (planner.fields[i].first == name) return i;
      }
      return planner.fields.size();
    };
    const std::size_t time = index("time"), solved = index("solved"), status = index("status"),
                      length = index("length"), scenario = index("scenario"),
                      trial = index("trial"), clearance = index("clearance");
    ASSERT_LT(clearance, planner.fields.size());
    // The planner's runs are its rows, in row order.
    std::vector<const ResultRow*> rows;
    for (const auto& row : results_.rows) {
      if (plannerName(row) == planner.name) rows.push_back(&row);
    }
    ASSERT_EQ(rows.size(), planner.runs.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const ResultRow& row = *rows[r];
      const std::vector<std::string>& run = planner.runs[r];
      SCOPED_TRACE(row.scenario + " " + row.status);
      EXPECT_EQ(e.enums.at("status").at(std::stoul(run[status])), row.status);
      EXPECT_EQ(scenarios.at(std::stoul(run[scenario])), row.scenario);
      EXPECT_EQ(run[solved], isFeasible(row) ? "1" : "0");
      EXPECT_EQ(run[trial], row.trial ? std::to_string(*row.trial) : "");
      if (row.status == "ok") {
        ASSERT_FALSE(run[length].empty());
        EXPECT_DOUBLE_EQ(std::stod(run[length]), row.metrics->length);
        ASSERT_FALSE(run[time].empty());  // seconds, timed once
        EXPECT_DOUBLE_EQ(std::stod(run[time]), *row.time_median_us / 1e6);
        EXPECT_LT(std::stod(run[time]), 1.0);
        // Clearance inf (no obstacles) is missing data, as OMPL's parser stores it.
        if (std::isfinite(row.metrics->clearance)) {
          EXPECT_DOUBLE_EQ(std::stod(run[clearance]), row.metrics->clearance);
        } else {
          EXPECT_EQ(run[clearance], "");
          ++infinite_clearances;
        }
      } else {
        // A failed row: no metric, not timed; missing fields are empty.
        EXPECT_FALSE(row.metrics.has_value());
        EXPECT_EQ(run[length], "");
        EXPECT_EQ(run[clearance], "");
        EXPECT_EQ(run[time], "");
        ++failed;
      }
    }
  }
  EXPECT_GT(infinite_clearances, 0);
  EXPECT_EQ(failed, rows_without_metrics_);
  EXPECT_EQ(total_runs, results_.rows.size());
}

TEST_F(OmplExportTest, OmplsScriptReadsTheLogIntoPlannerArenasDatabase) {
  const auto script = findProgram("ompl_benchmark_statistics");
  if (!script) {
    GTEST_SKIP() << "ompl_benchmark_statistics is not installed (Debian package ompl-demos; "
                    "bash .ci/install-deps installs it)";
  }
  const fs::path log = temp_ / "bench.log";
  const fs::path db = temp_ / "bench.db";
  ASSERT_EQ(smoothbench("export --format ompl-log " + run_ + " --out " + log.string()), 0) << err();
  const std::string command = *script + " " + log.string() + " -d " + db.string() + " > " +
                              (temp_ / "script.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(command.c_str())), 0)
      << readWholeFile(temp_ / "script.txt").value();
  checkDatabase(db);
}

TEST_F(OmplExportTest, DatabaseHasTheScriptsTablesAndRows) {
  const fs::path db = temp_ / "direct.db";
  ASSERT_EQ(smoothbench("export --format ompl-db " + run_ + " --out " + db.string()), 0) << err();
  checkDatabase(db);
  const Db direct(db);
  EXPECT_EQ(direct.objects("view"),
            (std::set<std::string>{"bestPlannerConfigs", "bestPlannerConfigsPerExperiment"}));

  // Where OMPL's script is installed: its database of our log has the same tables, columns
  // (names, declared types, order) and rows (values and storage types).
  const auto script = findProgram("ompl_benchmark_statistics");
  if (!script) {
    GTEST_SKIP() << "ompl_benchmark_statistics is not installed (Debian package ompl-demos): "
                    "not compared with the script's database";
  }
  const fs::path log = temp_ / "bench.log";
  const fs::path made = temp_ / "script.db";
  ASSERT_EQ(smoothbench("export --format ompl-log " + run_ + " --out " + log.string()), 0) << err();
  const std::string command = *script + " " + log.string() + " -d " + made.string() + " > " +
                              (temp_ / "script.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(command.c_str())), 0);
  const Db theirs(made);
  EXPECT_EQ(direct.objects("table"), theirs.objects("table"));
  EXPECT_EQ(direct.objects("view"), theirs.objects("view"));
  for (const std::string table : {"experiments", "plannerConfigs", "enums", "runs", "progress",
                                  "bestPlannerConfigs", "bestPlannerConfigsPerExperiment"}) {
    SCOPED_TRACE(table);
    EXPECT_EQ(direct.columns(table), theirs.columns(table));
    EXPECT_EQ(direct.rows("SELECT * FROM " + table), theirs.rows("SELECT * FROM " + table));
  }
}

TEST_F(OmplExportTest, ErrorsNameTheFlagTheValueAndTheRule) {
  const std::string missing = (temp_ / "no-such-run").string();
  EXPECT_EQ(smoothbench("export --format ompl-log " + missing + " --out x.log"), 1);
  EXPECT_NE(err().find("RESULTS_DIR '" + missing + "' does not exist"), std::string::npos) << err();

  fs::create_directories(temp_ / "empty");
  EXPECT_EQ(smoothbench("export --format ompl-db " + (temp_ / "empty").string() + " --out " +
                        (temp_ / "x.db").string()),
            1);
  EXPECT_NE(err().find("cannot be read"), std::string::npos) << err();
  EXPECT_NE(err().find("results.json"), std::string::npos) << err();

  EXPECT_EQ(smoothbench("export --format csv " + run_ + " --out " + (temp_ / "x").string()), 1);
  EXPECT_NE(err().find("--format 'csv'"), std::string::npos) << err();
  EXPECT_NE(err().find("ompl-log"), std::string::npos) << err();
  EXPECT_NE(err().find("ompl-db"), std::string::npos) << err();

  // --out: a directory; a file under a regular file (its folder cannot exist).
  for (const std::string format : {"ompl-log", "ompl-db"}) {
    SCOPED_TRACE(format);
    EXPECT_EQ(
        smoothbench("export --format " + format + " " + run_ + " --out " + temp_.path().string()),
        1);
    EXPECT_NE(err().find("--out '" + temp_.path().string() + "' is a directory"), std::string::npos)
        << err();
    const std::string under_file = (fs::path(run_) / "results.csv" / "x.out").string();
    EXPECT_EQ(smoothbench("export --format " + format + " " + run_ + " --out " + under_file), 1);
    EXPECT_NE(err().find("--out '" + under_file + "' cannot be written"), std::string::npos)
        << err();
  }

  EXPECT_EQ(smoothbench("export --format ompl-log " + run_ + " --experiment 'two words' --out " +
                        (temp_ / "x.log").string()),
            1);
  EXPECT_NE(err().find("--experiment 'two words'"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(temp_ / "x.log"));
  EXPECT_FALSE(fs::exists(temp_ / "x.db"));
}

TEST_F(OmplExportTest, ExperimentNameCanBeGiven) {
  const fs::path log = temp_ / "named.log";
  ASSERT_EQ(smoothbench("export --format ompl-log " + run_ + " --experiment rrt-smoothing --out " +
                        log.string()),
            0)
      << err();
  EXPECT_EQ(readLog(log).name, "rrt-smoothing");
}

TEST_F(OmplExportTest, NonFiniteUndefinedAndUnknownValues) {
  ResultSet results = results_;
  ResultRow* measured = nullptr;
  for (auto& row : results.rows) {
    if (row.status == "ok" && row.metrics && row.scenario == "ex-basic-2d-deg6") {
      measured = &row;
      break;
    }
  }
  ASSERT_NE(measured, nullptr);
  measured->metrics->e1 = -std::numeric_limits<double>::infinity();
  measured->metrics->e2 = std::numeric_limits<double>::quiet_NaN();
  measured->metrics->max_tangent_jump_deg = 30.0;  // a kink: κmax and ∫κ²ds are not defined
  results.rows.back().status = "from_the_future";  // a status this schema does not list

  const LogExperiment e = LogReader(formatOmplLog(omplExperimentFromResults(results, "x"))).read();
  ASSERT_TRUE(e.enums.count("status"));
  EXPECT_EQ(e.enums.at("status").size(), resultStatuses().size() + 1);
  EXPECT_EQ(e.enums.at("status").back(), "from_the_future");
  bool found = false;
  for (const auto& planner : e.planners) {
    std::vector<const ResultRow*> rows;
    for (const auto& row : results.rows) {
      if (plannerName(row) == planner.name) rows.push_back(&row);
    }
    ASSERT_EQ(rows.size(), planner.runs.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::map<std::string, std::string> field;
      for (std::size_t i = 0; i < planner.fields.size(); ++i) {
        field[planner.fields[i].first] = planner.runs[r][i];
      }
      if (rows[r] == &results.rows.back()) {
        EXPECT_EQ(field["status"], std::to_string(resultStatuses().size()));
      }
      if (rows[r] != measured) continue;
      found = true;
      EXPECT_EQ(field["e1"], "");              // −inf
      EXPECT_EQ(field["e2"], "");              // NaN
      EXPECT_EQ(field["max_curvature"], "");   // not defined on a kinked path
      EXPECT_EQ(field["bending_energy"], "");  // not defined on a kinked path
      EXPECT_EQ(field["max_tangent_jump_deg"], "30");
      EXPECT_FALSE(field["length"].empty());
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace smoothbench
