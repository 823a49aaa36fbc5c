// What every section of the report reads (bench/report/report_sections.hpp): the results, the
// table definitions and claims, the options, and what is derived from them once: the scenarios,
// the run's solvers, the reference solver with the reason it was chosen, the rows the verdicts
// compare (bench/verdicts/compared_rows.hpp), and the tables whose scenarios are present.
#pragma once

#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/report/report_options.hpp"
#include "bench/report/scenario_section.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "bench/verdicts/compared_rows.hpp"

namespace smoothbench {

/// A table definition whose scenarios are (partly) in the results, with those scenarios.
struct PresentTable {
  const TableDefinition* table;
  std::vector<std::string> scenarios;
};

struct ReportContext {
  const ResultSet& results;
  const std::vector<TableDefinition>& tables;
  const ReportOptions& options;
  const std::vector<ClaimDefinition>& claims;

  std::vector<ScenarioRows> corpus;             // scenariosOf(results.rows)
  std::vector<RunHeader::SolverEntry> solvers;  // recorded, then any met only in the rows
  /// The solver comparisons are made against, and why it is the one (a sentence part: "chosen
  /// with --reference", "the run's reference", "the default: composite", ...). Empty without
  /// solvers.
  std::string reference;
  std::string reference_reason;
  ComparedRows compared;  // derived rows left out
  std::vector<PresentTable> paper_tables, sweeps, distances;
  std::vector<std::string> tables_left_out;  // "<id> (why)"
  FigureStyles styles;                       // figureStylesOf(results.rows)
};

/// The context of a report. The reference: options.reference when given; else the results
/// header's (recorded by `run`); else composite when it is among the solvers; else the first.
ReportContext makeReportContext(const ResultSet& results,
                                const std::vector<TableDefinition>& tables,
                                const ReportOptions& options,
                                const std::vector<ClaimDefinition>& claims);

/// The solvers of `results` (header, then rows), for checking a --reference value.
std::vector<std::string> solverNamesOf(const ResultSet& results);

}  // namespace smoothbench
