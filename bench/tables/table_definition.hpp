// Table definitions (data/tables/*.json): which scenarios a report table covers, its rows
// (solver + parameters), its columns, and the paper's own values to quote beside ours. A user
// adds a table by adding a file, no code. Format (see data/README.md, "Tables"):
//
// {
//   "id": "table1",                       // unique, [a-z0-9-]
//   "kind": "table",                      // "table" (default), "sweep" (weight sweep figure) or
//                                         // "distance" (length excess of rows over other rows)
//   "title": "Table 1. ...",
//   "paper_reference": "Cao et al. 2025, Table 1 (Example 4, Fig. 5)",
//   "notes": "free text shown under the table (e.g. which turning radius Dubins uses)",
//   "scenarios": ["paper-ex4"],          // scenario names from the corpus
//   "columns": ["max_curvature", "length", "time_median_us"],   // result CSV column names
//   "rows": [
//     {"label": "Exact bending energy", "solver": "exact-bending", "params": {},
//      "paper": {"max_curvature": 0.172, "length": 6.25, "time_s": 0.95}},
//     {"label": "Proposed, w1 = 0, w2 = 1", "solver": "composite", "params": {"w1": 0, "w2": 1}},
//     {"label": "Dubins, rho = 1/kappa_max(proposed)", "solver": "dubins",
//      "params": {"radius": {"from_row": "Proposed, w1 = 0, w2 = 1", "metric": "max_curvature",
//                            "transform": "reciprocal"}}}
//   ]
// }
//
// A parameter given as an object is derived per scenario from another row's result in the same
// table (transform "identity" or "reciprocal"); the runner runs rows in dependency order.
//
// Optional row fields (data/README.md, "Tables"):
//   "series": "frontier"   sweep: rows of one series are drawn as one line in the trade-off figure,
//                          ordered by their max curvature (the frontier traced by a sweep of K);
//   "timed": false         the row is solved and measured but not timed (its timing columns stay
//                          empty): rows that exist for their metrics, not their solve time;
//   "excess_over": [..]    distance: labels of other rows of the table; the report gives this
//                          row's length excess over each, 100 (L_row / L_other − 1) %.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"
#include "solvers/expected.hpp"
#include "solvers/parameters.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

struct DerivedParam {
  std::string from_row;   // label of another row of the same table
  std::string metric;     // result column, e.g. "max_curvature"
  std::string transform;  // "identity" or "reciprocal"
};

struct TableRowDefinition {
  std::string label;
  std::string solver;
  ParamSettings params;                         // fixed parameter values
  std::map<std::string, DerivedParam> derived;  // parameters taken from another row's result
  std::map<std::string, double> paper;          // the paper's values by column name ("time_s" too)
  std::string series;                           // "" = none; sweep: rows of one series form a line
  bool timed = true;                            // false: not timed by the run's timing pass
  std::vector<std::string> excess_over;  // distance: labels of the rows this one is measured over
};

struct TableDefinition {
  std::string id;
  std::string kind = "table";
  std::string title;
  std::string paper_reference;
  std::string notes;
  std::vector<std::string> scenarios;
  std::vector<std::string> columns;
  std::vector<TableRowDefinition> rows;
  std::string source;  // file it came from
};

/// Parses one definition; messages name the file, the field, the value and the rule.
Expected<TableDefinition> parseTableDefinition(std::string_view json_text,
                                               const std::string& source);
/// All *.json in `directory`, sorted by file name; the first error stops the load.
Expected<std::vector<TableDefinition>> loadTableDefinitions(const std::filesystem::path& directory);

/// Checks solvers exist, fixed params resolve against their specs, derived params name an
/// earlier-runnable row of the same table (no cycles), excess_over names other rows of the
/// table, and scenarios exist in `scenario_names`.
Status validateTableDefinition(const TableDefinition& table, const SolverRegistry& registry,
                               const std::vector<std::string>& scenario_names);

/// The setting of `row` for `scenario`: fixed params plus derived ones computed from `results`
/// (the row named by from_row must be present there, ok, for the same scenario). Errors say which
/// dependency is missing or failed.
Expected<ParamSettings> resolveRowSettings(const TableDefinition& table,
                                           const TableRowDefinition& row,
                                           const std::string& scenario,
                                           const std::vector<ResultRow>& results);

/// The result row that `row` produced for `scenario` (matched by solver and formatted params),
/// or nullptr.
const ResultRow* findRowResult(const TableDefinition& table, const TableRowDefinition& row,
                               const std::string& scenario, const std::vector<ResultRow>& results);

}  // namespace smoothbench
