#include "bench/export/ompl_database.hpp"

#include <fmt/format.h>
#include <sqlite3.h>
#include <unistd.h>

#include <string>
#include <system_error>
#include <vector>

namespace smoothbench {
namespace {

// The tables as ompl_benchmark_statistics creates them (OMPL 1.5); the runs table gets one column
// per run property afterwards.
constexpr const char* kTables = R"sql(
CREATE TABLE experiments (
  id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL,
  memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
  date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE plannerConfigs (
  id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE enums (
  name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
  FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
  FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE progress (
  runid INTEGER, time REAL, PRIMARY KEY (runid, time),
  FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
)sql";

// The views the script adds: each planner configuration's success rate and mean time per
// experiment and overall, the best configuration of each planner name first.
constexpr const char* kViews = R"sql(
CREATE VIEW bestPlannerConfigsPerExperiment AS
  SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
  FROM (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
               AVG(total_time) AS avg_total_time
        FROM (SELECT runs.plannerid AS plannerid, plannerConfigs.name AS plannerName,
                     runs.experimentid AS experimentid, runs.solved AS solved,
                     runs.time AS total_time
              FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
              ON plannerConfigs.id = runs.plannerid AND experiments.id = runs.experimentid)
        GROUP BY plannerid, experimentid)
  GROUP BY plannerName, experimentid ORDER BY avg_solved DESC, avg_total_time ASC;
CREATE VIEW bestPlannerConfigs AS
  SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
  FROM (SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
               AVG(total_time) AS avg_total_time
        FROM (SELECT runs.plannerid AS plannerid, plannerConfigs.name AS plannerName,
                     runs.solved AS solved, runs.time AS total_time
              FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
              ON plannerConfigs.id = runs.plannerid AND experiments.id = runs.experimentid)
        GROUP BY plannerid)
  GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC;
)sql";

// An open database, closed on destruction.
class Database {
 public:
  explicit Database(const std::filesystem::path& file) : file_(file) {
    open_code_ =
        sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  Status opened() const {
    if (open_code_ == SQLITE_OK) return okStatus();
    return failure("cannot create the database");
  }
  Status execute(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) == SQLITE_OK) {
      return okStatus();
    }
    std::string text = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    return Error{fmt::format("cannot write '{}': SQLite: {}", file_.string(), text)};
  }
  Error failure(const std::string& what) const {
    return Error{fmt::format("{} '{}': SQLite: {}", what, file_.string(),
                             db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(open_code_))};
  }
  sqlite3* handle() const { return db_; }

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  int open_code_ = SQLITE_OK;
};

// A prepared statement, reset for each row.
class Statement {
 public:
  Statement(Database& db, const std::string& sql) : db_(db) {
    code_ = sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &statement_, nullptr);
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool ok() const { return code_ == SQLITE_OK; }
  void text(int index, const std::string& value) {
    sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()),
                      SQLITE_TRANSIENT);
  }
  void real(int index, double value) { sqlite3_bind_double(statement_, index, value); }
  void integer(int index, long value) {
    sqlite3_bind_int64(statement_, index, static_cast<sqlite3_int64>(value));
  }
  void null(int index) { sqlite3_bind_null(statement_, index); }
  /// Runs the statement; the row id it inserted.
  Expected<long> run() {
    const int code = sqlite3_step(statement_);
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
    if (code != SQLITE_DONE) return db_.failure("cannot write");
    return static_cast<long>(sqlite3_last_insert_rowid(db_.handle()));
  }

 private:
  Database& db_;
  sqlite3_stmt* statement_ = nullptr;
  int code_ = SQLITE_OK;
};

Status fill(Database& db, const OmplExperiment& experiment) {
  if (auto status = db.execute("PRAGMA foreign_keys = ON; BEGIN;"); !status) return status;
  if (auto status = db.execute(kTables); !status) return status;
  for (const auto& property : experiment.run_properties) {
    // Names and types are the exporter's own (letters, digits, '_'): no quoting needed.
    if (auto status =
            db.execute(fmt::format("ALTER TABLE runs ADD {} {}", property.name, property.type));
        !status) {
      return status;
    }
  }

  Statement enums(db, "INSERT INTO enums VALUES (?, ?, ?)");
  if (!enums.ok()) return db.failure("cannot write");
  for (const auto& type : experiment.enums) {
    for (std::size_t i = 0; i < type.values.size(); ++i) {
      enums.text(1, type.name);
      enums.integer(2, static_cast<long>(i));
      enums.text(3, type.values[i]);
      if (auto id = enums.run(); !id) return Error{id.error()};
    }
  }

  Statement experiments(db,
                        "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, "
                        "runcount, version, hostname, cpuinfo, date, seed, setup) VALUES "
                        "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!experiments.ok()) return db.failure("cannot write");
  experiments.text(1, experiment.name);
  experiments.real(2, experiment.total_time_s);
  experiments.real(3, experiment.time_limit_s);
  experiments.real(4, experiment.memory_limit_mb);
  experiments.integer(5, experiment.runs_per_planner.value_or(-1));
  experiments.text(6, fmt::format("{} {}", experiment.library, experiment.version));
  experiments.text(7, experiment.hostname);
  experiments.text(8, experiment.cpuinfo);
  experiments.text(9, experiment.date);
  experiments.text(10, std::to_string(experiment.seed));
  experiments.text(11, experiment.setup);
  const auto experiment_id = experiments.run();
  if (!experiment_id) return Error{experiment_id.error()};

  Statement configs(db, "INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)");
  std::string columns = "experimentid, plannerid";
  std::string placeholders = "?, ?";
  for (const auto& property : experiment.run_properties) {
    columns += ", " + property.name;
    placeholders += ", ?";
  }
  Statement runs(db, fmt::format("INSERT INTO runs ({}) VALUES ({})", columns, placeholders));
  if (!configs.ok() || !runs.ok()) return db.failure("cannot write");
  for (const auto& planner : experiment.planners) {
    std::string settings;
    for (const auto& line : planner.settings) settings += line + "\n;";
    configs.text(1, planner.name);
    configs.text(2, settings);
    const auto planner_id = configs.run();
    if (!planner_id) return Error{planner_id.error()};
    for (const auto& run : planner.runs) {
      runs.integer(1, *experiment_id);
      runs.integer(2, *planner_id);
      for (std::size_t i = 0; i < run.size(); ++i) {
        const int index = static_cast<int>(i) + 3;
        if (!run[i]) {
          runs.null(index);
        } else if (run[i]->kind == OmplValue::Kind::kReal) {
          runs.real(index, run[i]->real);
        } else {
          runs.integer(index, run[i]->integer);
        }
      }
      if (auto id = runs.run(); !id) return Error{id.error()};
    }
  }
  if (auto status = db.execute(kViews); !status) return status;
  return db.execute("COMMIT;");
}

}  // namespace

Status writeOmplDatabase(const OmplExperiment& experiment, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(file, error)) {
    return Error{fmt::format("'{}' is a directory; it must name a database file", file.string())};
  }
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  fs::create_directories(parent, error);
  if (error) {
    return Error{fmt::format("cannot create directory '{}': {}", parent.string(), error.message())};
  }
  // Built by appending (GCC 12 gives a false -Wrestrict on "." + std::string at -O2).
  std::string temporary_name = ".";
  temporary_name.append(file.filename().string());
  temporary_name.append(".tmp-");
  temporary_name.append(std::to_string(::getpid()));
  const fs::path temporary = parent / temporary_name;
  fs::remove(temporary, error);
  Status written = okStatus();
  {
    Database db(temporary);
    written = db.opened();
    if (written) written = fill(db, experiment);
  }
  if (written) {
    fs::rename(temporary, file, error);
    if (error) {
      written = Error{fmt::format("cannot rename '{}' to '{}': {}", temporary.string(),
                                  file.string(), error.message())};
    }
  }
  if (!written) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    // The messages name the temporary file; the user gave the target.
    std::string message = written.error();
    const std::string temp_text = temporary.string();
    for (auto at = message.find(temp_text); at != std::string::npos;
         at = message.find(temp_text, at + file.string().size())) {
      message.replace(at, temp_text.size(), file.string());
    }
    return Error{message};
  }
  return okStatus();
}

}  // namespace smoothbench
