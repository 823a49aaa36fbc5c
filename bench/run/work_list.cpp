#include "bench/run/work_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

#include "bench/run/param_overrides.hpp"

namespace smoothbench {
namespace {

// Which solvers run: all when none is named; an unknown name is an error.
Expected<std::vector<bool>> selectSolvers(const SolverRegistry& registry,
                                          const std::vector<const Solver*>& solvers,
                                          const std::vector<std::string>& names) {
  std::vector<bool> selected(solvers.size(), names.empty());
  for (const auto& name : names) {
    bool found = false;
    for (std::size_t s = 0; s < solvers.size(); ++s) {
      if (solvers[s]->name() == name) selected[s] = found = true;
    }
    if (!found) {
      return Error{fmt::format("solver '{}': unknown, the solvers are: {}", name,
                               fmt::join(registry.names(), ", "))};
    }
  }
  return selected;
}

// A table with the dependency level of each row; -1 = not run (its solver is not selected, or
// a row it depends on is not run).
struct TablePlan {
  const TableDefinition* table;
  std::vector<int> level;
};

TablePlan planTable(const TableDefinition& table,
                    const std::function<bool(std::string_view)>& solver_selected) {
  TablePlan plan{&table, std::vector<int>(table.rows.size(), -2)};
  // Levels by depth-first search; validation has excluded cycles and unknown rows.
  std::function<int(std::size_t)> levelOf = [&](std::size_t r) -> int {
    if (plan.level[r] != -2) return plan.level[r];
    const auto& row = table.rows[r];
    int level = solver_selected(row.solver) ? 0 : -1;
    for (const auto& [param, derived] : row.derived) {
      if (level < 0) break;
      for (std::size_t d = 0; d < table.rows.size(); ++d) {
        if (table.rows[d].label != derived.from_row) continue;
        const int dependency = levelOf(d);
        level = dependency < 0 ? -1 : std::max(level, dependency + 1);
      }
    }
    return plan.level[r] = level;
  };
  for (std::size_t r = 0; r < table.rows.size(); ++r) levelOf(r);
  return plan;
}

std::string workKey(const std::string& scenario, std::string_view solver,
                    const std::string& params) {
  return scenario + '\x1f' + std::string(solver) + '\x1f' + params;
}

std::string resumeKey(std::string_view scenario, std::string_view solver, std::string_view label) {
  return std::string(scenario) + '\x1f' + std::string(solver) + '\x1f' + std::string(label);
}

std::string instanceName(const std::string& scenario, std::optional<int> trial) {
  return trial ? scenario + '\x1e' + std::to_string(*trial) : scenario;
}

}  // namespace

std::string instanceName(const Problem& problem) {
  return instanceName(problem.name,
                      problem.plan ? std::optional<int>(problem.plan->trial) : std::nullopt);
}

ResumedRowIndex::ResumedRowIndex(const std::vector<ResultRow>* rows) {
  if (!rows) return;
  for (const auto& row : *rows) {
    rows_[resumeKey(instanceName(row.scenario, row.trial), row.solver, row.setting)] = &row;
  }
}

const ResultRow* ResumedRowIndex::find(const WorkItem& item, const WorkList& work) const {
  const auto found = rows_.find(resumeKey(instanceName(*work.scenarios[item.scenario]),
                                          work.solvers[item.solver]->name(), item.label));
  return found == rows_.end() ? nullptr : found->second;
}

bool WorkList::claim(const std::string& scenario, std::string_view solver,
                     const std::string& params) {
  return claimed_.insert(workKey(scenario, solver, params)).second;
}

std::size_t WorkList::expectedRows() const {
  return static_cast<std::size_t>(std::count_if(
      items.begin(), items.end(), [](const WorkItem& item) { return !item.dropped; }));
}

Expected<WorkList> buildWorkList(const SolverRegistry& registry,
                                 const std::vector<Problem>& scenarios, const RunOptions& options) {
  WorkList work;
  work.solvers = registry.all();
  auto selected = selectSolvers(registry, work.solvers, options.solvers);
  if (!selected) return Error{selected.error()};
  const auto solverIndex = [&](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t s = 0; s < work.solvers.size(); ++s) {
      if (work.solvers[s]->name() == name && (*selected)[s]) return s;
    }
    return std::nullopt;
  };

  const auto checkSelected = [&](const std::string& solver, std::string_view option) -> Status {
    if (solverIndex(solver)) return okStatus();
    return Error{
        fmt::format("{} for solver '{}': that solver is not selected (--solvers)", option, solver)};
  };
  for (const auto& [solver, setting] : options.overrides) {
    if (auto status = checkSelected(solver, "--set"); !status) return Error{status.error()};
  }
  for (const auto& sweep : options.sweeps) {
    if (auto status = checkSelected(sweep.solver, "--sweep"); !status) {
      return Error{status.error()};
    }
  }

  for (const auto& problem : scenarios) work.scenarios.push_back(&problem);
  std::stable_sort(work.scenarios.begin(), work.scenarios.end(),
                   [](const Problem* a, const Problem* b) { return a->name < b->name; });
  std::set<std::string> corpus_names;
  for (const auto* problem : work.scenarios) corpus_names.insert(problem->name);

  // Tables: validated against the registry; scenarios absent from this corpus are noted and
  // skipped (a generated corpus has none of the paper's scenarios).
  std::vector<TablePlan> plans;
  std::vector<std::string> skipped_tables;  // "id: scenario, ...": none of its scenarios here
  std::vector<std::string> partial_tables;  // some of its scenarios here, these not
  for (const auto& table : options.tables) {
    std::vector<std::string> names(corpus_names.begin(), corpus_names.end());
    names.insert(names.end(), table.scenarios.begin(), table.scenarios.end());
    if (auto status = validateTableDefinition(table, registry, names); !status) {
      return Error{status.error()};
    }
    std::vector<std::string> absent;
    for (const auto& scenario : table.scenarios) {
      if (!corpus_names.count(scenario)) absent.push_back(scenario);
    }
    if (!absent.empty()) {
      const bool whole = absent.size() == table.scenarios.size();
      (whole ? skipped_tables : partial_tables)
          .push_back(fmt::format("{}: {}", table.id, fmt::join(absent, ", ")));
    }
    TablePlan plan =
        planTable(table, [&](std::string_view solver) { return solverIndex(solver).has_value(); });
    // (A table none of whose scenarios is here runs no row anyway: no note per row.)
    const bool runs = absent.empty() || absent.size() < table.scenarios.size();
    for (std::size_t r = 0; r < table.rows.size() && runs; ++r) {
      if (plan.level[r] < 0) {
        work.notes.push_back("table '" + table.id + "': row '" + table.rows[r].label +
                             "' is not run (its solver or a row it depends on is not selected)");
      }
    }
    plans.push_back(std::move(plan));
  }

  // One note for all the tables whose scenarios are absent (a user corpus has none of the paper's:
  // a note per table and scenario would bury the other notes).
  if (!skipped_tables.empty() || !partial_tables.empty()) {
    std::vector<std::string> parts;
    if (!skipped_tables.empty()) {
      parts.push_back(fmt::format("{} table{} skipped: {} scenarios are not in this corpus ({})",
                                  skipped_tables.size(), skipped_tables.size() == 1 ? "" : "s",
                                  skipped_tables.size() == 1 ? "its" : "their",
                                  fmt::join(skipped_tables, "; ")));
    }
    if (!partial_tables.empty()) {
      parts.push_back(
          fmt::format("{} table{} run in part: not run for scenarios that are not in "
                      "this corpus ({})",
                      partial_tables.size(), partial_tables.size() == 1 ? "" : "s",
                      fmt::join(partial_tables, "; ")));
    }
    work.notes.insert(work.notes.begin(), fmt::format("{}", fmt::join(parts, "; ")));
  }

  // Distance tables measure rows that other tables (or the scenario settings) also have: their
  // items come last, so that a shared row keeps the label of the table it belongs to.
  std::stable_partition(plans.begin(), plans.end(),
                        [](const TablePlan& plan) { return plan.table->kind != "distance"; });

  // The items of this shard.
  const auto shard_count = static_cast<std::size_t>(options.shard_count);
  const auto shard_index = static_cast<std::size_t>(options.shard_index - 1);
  for (std::size_t p = 0; p < work.scenarios.size(); ++p) {
    if (p % shard_count != shard_index) continue;
    const Problem& problem = *work.scenarios[p];
    std::map<std::size_t, std::size_t> sequence;  // per solver
    for (std::size_t s = 0; s < work.solvers.size(); ++s) {
      if (!(*selected)[s]) continue;
      const auto settings = work.solvers[s]->scenarioSettings(problem);
      for (std::size_t i = 0; i < settings.size(); ++i) {
        WorkItem item;
        item.scenario = p;
        item.solver = s;
        item.sequence = sequence[s]++;
        item.label = "scenario[" + std::to_string(i) + "]";
        item.setting = withOverrides(options.overrides, work.solvers[s]->name(), settings[i]);
        work.items.push_back(std::move(item));
      }
      for (const auto& sweep : options.sweeps) {
        if (sweep.solver != work.solvers[s]->name()) continue;
        if (!sweep.complement.empty()) continue;  // run as tables (complementedSweepTables)
        const ParamSettings base = withOverrides(options.overrides, sweep.solver,
                                                 settings.empty() ? ParamSettings{} : settings[0]);
        for (const auto& value : sweep.values) {
          WorkItem item;
          item.scenario = p;
          item.solver = s;
          item.sequence = sequence[s]++;
          item.setting = base;
          item.setting[sweep.param] = value;
          item.label = "sweep:" + formatParams({{sweep.param, value}});
          work.items.push_back(std::move(item));
        }
      }
    }
    for (const auto& plan : plans) {
      const auto& table = *plan.table;
      if (std::find(table.scenarios.begin(), table.scenarios.end(), problem.name) ==
          table.scenarios.end()) {
        continue;
      }
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        if (plan.level[r] < 0) continue;
        const auto& row = table.rows[r];
        WorkItem item;
        item.scenario = p;
        item.solver = *solverIndex(row.solver);
        item.sequence = sequence[item.solver]++;
        item.level = plan.level[r];
        item.label = table.id + ":" + row.label;
        item.setting = row.params;  // a table is a fixed experiment: --set does not touch it
        item.timed = row.timed;
        if (!row.derived.empty()) {
          item.table = &table;
          item.table_row = &row;
        }
        work.max_level = std::max(work.max_level, item.level);
        work.items.push_back(std::move(item));
      }
    }
  }
  std::stable_sort(work.items.begin(), work.items.end(), [](const WorkItem& a, const WorkItem& b) {
    return std::tie(a.scenario, a.solver, a.level, a.sequence) <
           std::tie(b.scenario, b.solver, b.level, b.sequence);
  });
  // Level-0 settings are known now: drop their duplicates (derived ones wait for their level).
  for (auto& item : work.items) {
    if (item.table_row) continue;
    item.dropped = !work.claim(instanceName(*work.scenarios[item.scenario]),
                               work.solvers[item.solver]->name(), formatParams(item.setting));
  }
  return work;
}

}  // namespace smoothbench
