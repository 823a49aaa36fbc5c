#include "bench/report/report_context.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace smoothbench {
namespace {

std::vector<RunHeader::SolverEntry> runSolvers(const ResultSet& results) {
  std::vector<RunHeader::SolverEntry> solvers = results.header.solvers;
  for (const auto& row : results.rows) {
    const bool known = std::any_of(solvers.begin(), solvers.end(),
                                   [&](const auto& entry) { return entry.name == row.solver; });
    if (!known) solvers.push_back({row.solver, ""});
  }
  return solvers;
}

std::vector<PresentTable> presentTables(const std::vector<TableDefinition>& tables,
                                        const std::string& kind,
                                        const std::vector<ScenarioRows>& corpus,
                                        std::vector<std::string>& left_out) {
  std::vector<PresentTable> present;
  for (const auto& table : tables) {
    if (table.kind != kind) continue;
    PresentTable entry{&table, {}};
    std::vector<std::string> missing;
    for (const auto& scenario : table.scenarios) {
      const bool found = std::any_of(corpus.begin(), corpus.end(),
                                     [&](const auto& s) { return s.name == scenario; });
      (found ? entry.scenarios : missing).push_back(scenario);
    }
    if (entry.scenarios.empty()) {
      left_out.push_back(fmt::format("{} (its scenario{} {} not in the results)", table.id,
                                     missing.size() == 1 ? "" : "s", fmt::join(missing, ", ")));
      continue;
    }
    if (!missing.empty()) {
      left_out.push_back(
          fmt::format("{} on {} (not in the results)", table.id, fmt::join(missing, ", ")));
    }
    present.push_back(std::move(entry));
  }
  return present;
}

}  // namespace

std::vector<std::string> solverNamesOf(const ResultSet& results) {
  std::vector<std::string> names;
  for (const auto& entry : runSolvers(results)) names.push_back(entry.name);
  return names;
}

ReportContext makeReportContext(const ResultSet& results,
                                const std::vector<TableDefinition>& tables,
                                const ReportOptions& options,
                                const std::vector<ClaimDefinition>& claims) {
  ReportContext context{results, tables, options, claims, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  context.corpus = scenariosOf(results.rows);
  context.styles = figureStylesOf(results.rows);
  context.solvers = runSolvers(results);
  const auto has = [&](const std::string& name) {
    return std::any_of(context.solvers.begin(), context.solvers.end(),
                       [&](const auto& entry) { return entry.name == name; });
  };
  if (!options.reference.empty()) {
    context.reference = options.reference;
    context.reference_reason = "chosen with `--reference`";
  } else if (!results.header.reference.empty() && has(results.header.reference)) {
    context.reference = results.header.reference;
    context.reference_reason =
        "recorded by the run: its `--reference`, by default the first of `--solvers`, else "
        "composite";
  } else if (has("composite")) {
    context.reference = "composite";
    context.reference_reason = "the default: composite, when it is in the run";
  } else if (!context.solvers.empty()) {
    context.reference = context.solvers.front().name;
    context.reference_reason = "the run's first solver, composite not being in the run";
  }
  context.compared = comparedRows(results.rows, derivedSettingLabels(tables));
  context.paper_tables = presentTables(tables, "table", context.corpus, context.tables_left_out);
  context.sweeps = presentTables(tables, "sweep", context.corpus, context.tables_left_out);
  context.distances = presentTables(tables, "distance", context.corpus, context.tables_left_out);
  return context;
}

}  // namespace smoothbench
