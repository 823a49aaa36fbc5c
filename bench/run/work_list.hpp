// The work list of a run (deterministic): for each scenario (sorted by name) in this shard, for
// each selected solver (registration order): one item per solver->scenarioSettings(problem)
// (setting label "scenario[i]"), then one item per value of each --sweep of that solver (label
// "sweep:PARAM=VALUE", see bench/run/param_overrides.hpp), then one item per row of every table
// that covers the scenario and uses that solver (label "<table id>:<row label>"; tables in the
// order given, those of kind "distance" last). Items are ordered
// by (scenario, solver, dependency level, creation order); a table row whose parameters derive from
// another row's result has a later level than the rows it depends on, and its setting is known only
// when they are done. Identical (scenario, solver, params) items give one row: the first keeps its
// label, later ones are dropped (claim()).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/run/run_options.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"
#include "solvers/parameters.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

struct WorkItem {
  std::size_t scenario = 0;  // index into WorkList::scenarios
  std::size_t solver = 0;    // index into WorkList::solvers
  int level = 0;             // dependency level: 0 = parameters known from the start
  std::size_t sequence = 0;  // creation order within (scenario, solver)
  std::string label;
  ParamSettings setting;  // level 0: the setting; derived rows: filled when resolved
  const TableDefinition* table = nullptr;  // derived rows only
  const TableRowDefinition* table_row = nullptr;
  bool dropped = false;  // a duplicate of an earlier item: gives no row
  /// False for a table row with "timed": false: the timing pass leaves its row untimed (of
  /// identical items the first one's flag counts, since it is the one that gives the row).
  bool timed = true;
  /// The row, once the item has run (or could not: an unresolved derived setting).
  std::optional<ResultRow> row;
  /// The resolved parameters the row was solved with (what the timing pass reuses).
  std::optional<ParamValues> values;
};

struct WorkList {
  std::vector<const Solver*> solvers;     // the registry's, in registration order
  std::vector<const Problem*> scenarios;  // in name order (the shard is taken on this order)
  std::vector<WorkItem> items;            // in work-list order
  /// Parallel to `scenarios` (or empty: none): why no solver may run on a scenario, e.g. its plan
  /// failed; "" where it may. Its items become rows with status "planning_failed".
  std::vector<std::string> scenario_errors;
  int max_level = 0;
  /// Things the user should know that are not errors (a table's scenario absent from the corpus,
  /// a table row not run because its solver is not selected).
  std::vector<std::string> notes;

  /// True the first time (instance, solver, params) is claimed (instance: instanceName);
  /// false for a duplicate.
  bool claim(const std::string& scenario, std::string_view solver, const std::string& params);
  /// Items that are not dropped (the rows the run will have, as far as known).
  std::size_t expectedRows() const;

 private:
  std::set<std::string> claimed_;
};

/// The key of a problem instance: its name, with its trial for a planned scenario (the trials
/// of one scenario are different instances).
std::string instanceName(const Problem& problem);

/// Rows of a resumed run (RunOptions::resumed) by (scenario, solver, setting label), the key that
/// names a work item before its derived parameters are known.
class ResumedRowIndex {
 public:
  /// `rows` (may be null: none) must outlive the index.
  explicit ResumedRowIndex(const std::vector<ResultRow>* rows);
  /// The row made for `item` before, or nullptr.
  const ResultRow* find(const WorkItem& item, const WorkList& work) const;

 private:
  std::map<std::string, const ResultRow*> rows_;
};

/// Builds the work list of `options` (solvers, shard, tables) over `scenarios`; level-0
/// duplicates are already dropped; the --set values are applied to the scenario settings and
/// sweep rows (not to table rows). Errors: an unknown solver name,
/// a --set or --sweep of a solver not selected, a table that fails validateTableDefinition.
Expected<WorkList> buildWorkList(const SolverRegistry& registry,
                                 const std::vector<Problem>& scenarios, const RunOptions& options);

}  // namespace smoothbench
