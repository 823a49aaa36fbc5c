// A result set as an OMPL benchmark (the data of ompl::tools::Benchmark), for Planner Arena: the
// model, its text form (OMPL's benchmark log, the grammar of OMPL's doc/markdown/benchmark.md as
// ompl_benchmark_statistics parses it) and, in bench/export/ompl_database.hpp, the SQLite database
// that ompl_benchmark_statistics makes of that log.
//
// The mapping (one result set = one OMPL experiment):
//  - experiment  the whole run. OMPL's log holds one experiment (ompl::tools::Benchmark writes one
//                file per problem; ompl_benchmark_statistics reads one experiment per file), and
//                `export` writes one file, so the run is the experiment and the scenarios are a
//                property of each run. Its name is "smoothbench-corpus-<hex of corpus_version>"
//                unless given (one word: the parser keeps the line's last word). Planner
//                Arena's "problem" is then the run: its plots compare the configurations over
//                every row, as OMPL's compare planners over repeated runs. One scenario alone:
//                export a run of that scenario, or select on the runs' `scenario` column. Several
//                runs go into one database as several problems (`ompl_benchmark_statistics -a`).
//                No experiment properties (Planner Arena would offer them as problem parameters).
//  - planners    the configurations: one per (solver, params) met in the rows, in order of first
//                appearance, named "<solver>" or "<solver>[<params>]" (e.g.
//                "composite[w1=0;w2=1]"); their common properties (Planner Arena's "settings")
//                are the parameters, one "name = value" line each, in params order.
//  - runs        every result row is one run of its configuration, in row order: the same
//                configuration on several scenarios (and each trial of a planned scenario) has
//                one run per row.
//  - run properties, the same list for every planner:
//      time REAL        solve time in seconds (time_median_us / 1e6); missing when not timed
//      solved BOOLEAN   feasible (bench/results/feasibility.hpp): status ok and collision-free
//      status ENUM      the row's status, an index into the enum "status" (resultStatuses()
//                       order, then any other status met in the rows)
//      scenario ENUM    the row's scenario, an index into the enum "scenario" (order of first
//                       appearance in the rows)
//      trial INTEGER    the trial of a planned scenario; missing without a plan
//      dim INTEGER, degree INTEGER   the scenario's dimension and Bezier degree
//      then every numeric results column that is not run identity, in schema order, under its
//      own name (units as in bench/results/result_schema.cpp: time_median_us is µs): real
//      columns REAL, integer ones INTEGER, collision_free BOOLEAN; `feasible` is `solved` and
//      is not repeated; text columns (message, params, setting, tags, inaccuracy) are left out.
//    A missing value is an empty field (OMPL writes nothing between the "; " separators, and the
//    parser stores NULL, which Planner Arena counts as missing data): every metric of a row
//    without metrics (a failed solve), a metric the row does not define (definesMetric: κmax and
//    ∫κ²ds of a path with a kink), an untimed row's timings, and every NaN or ±inf (the parser
//    would store "nan" and "inf" as NULL too, but "-inf" as text).
//  - header keys the results do not have are placeholders: host name "unknown", random seed 0,
//    0 seconds and 0 MB per run (no limit recorded); "runs per planner" only when every planner
//    has the same number of runs; "seconds spent to collect the data" is the sum of the runs'
//    time. The version is "smoothbench <tool_version>+<git_revision>", the date the run's
//    date_utc, the CPU information the header's cpu, and the setup text the run header's facts
//    (command line, corpus version, build, timing method, shard, reference, solvers).
//  - no progress properties: every planner block ends with ".".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/results/results.hpp"

namespace smoothbench {

/// A run property: its name and its type, "REAL", "INTEGER", "BOOLEAN" or "ENUM".
struct OmplProperty {
  std::string name;
  std::string type;
};

/// An enum type: its name and its values' descriptions (value i is the i-th).
struct OmplEnum {
  std::string name;
  std::vector<std::string> values;
};

/// A value of a run property, absent when missing. Reals, integers, booleans (0/1) and enum
/// indices; `text` is the field as the log writes it.
struct OmplValue {
  enum class Kind { kReal, kInteger };
  Kind kind = Kind::kReal;
  double real = 0.0;
  long integer = 0;
  std::string text;
};

struct OmplPlanner {
  std::string name;
  /// Common properties, "name = value" each (the log's lines, without the newline).
  std::vector<std::string> settings;
  /// One entry per run, one value per run property of the experiment.
  std::vector<std::vector<std::optional<OmplValue>>> runs;
};

struct OmplExperiment {
  std::string library = "smoothbench";  // the first word of the log's "<library> version <v>"
  std::string version;                  // its last word
  std::string name;                     // one word
  std::string hostname = "unknown";
  std::string date;
  std::string setup;    // multi-line, every line ending in '\n'
  std::string cpuinfo;  // multi-line, every line ending in '\n'
  long seed = 0;
  double time_limit_s = 0.0;
  double memory_limit_mb = 0.0;
  std::optional<long> runs_per_planner;
  double total_time_s = 0.0;
  std::vector<OmplEnum> enums;
  std::vector<OmplProperty> run_properties;
  std::vector<OmplPlanner> planners;
};

/// The default experiment name of a result set: "smoothbench-corpus-<hex>" from its corpus
/// version ("sha256:<hex>"), "smoothbench" when it has none.
std::string defaultOmplExperimentName(const ResultSet& results);

/// The result set as one experiment (the mapping above). `name` must be one word (no white
/// space); the caller checks it (isOmplWord).
OmplExperiment omplExperimentFromResults(const ResultSet& results, const std::string& name);

/// True when `text` is one word: not empty, no white space or control character.
bool isOmplWord(const std::string& text);

/// OMPL's benchmark log text of the experiment.
std::string formatOmplLog(const OmplExperiment& experiment);

}  // namespace smoothbench
