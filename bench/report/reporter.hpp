// The report of a bench run, for any corpus: report.md with an index, the run header and the
// skipped corpus files, the solvers with what each minimizes (recorded in the results from their
// capabilities: the reporter names no solver), one section per scenario (every row's numbers and
// figures, bench/report/scenario_section.hpp), the paper's Tables 1–4, the weight sweep (with
// the frontier: a table row's "series" is a line of the trade-off figure) and the distance to the
// frontier (tables of kind "distance", bench/report/distance_table.hpp) only for the table
// definitions whose scenarios are in the results (one line names the others and why), a
// corpus-wide paired comparison, and the failure rows; CSV files of every table shown;
// SVG figures (bench/report/svg_figure.hpp) under figures/, as many as ReportOptions says.
//
// Files: report.md, <table id>.csv for every table shown (the sweep too), paired.csv (with two
// solvers or more), failures.csv, figures/*.svg; with claims, claims.csv and
// claim_evaluations.csv (bench/report/claims_section.hpp). writeReport writes each atomically
// (temporary file + rename), report.md last, so an interrupted report never replaces a good one
// half-written; `run` writes them through bench/io/output_directory.hpp instead, so that the
// files of an earlier report do not linger.
//
// Output is deterministic: the same ResultSet, tables and options give byte-identical files. The
// only date is the run header's recorded date. Numbers: 4 significant digits in report.md, full
// round-trip precision (formatNumber) in the CSV files.
//
// Reference solver: the run's first solver (registration order; recorded in the header, else
// the first met in the rows). Paired comparison: on each scenario, every result row of the
// reference is paired with every row of each other solver. A pair is a length (or max-curvature)
// win for the reference when its value is smaller by more than a relative 1e-6, a loss when
// larger, else a tie. Failures are counted, never dropped: a pair where only the reference failed
// is a loss, only the baseline a win, both a "both failed". Time ratio = baseline time_median_us
// / reference time_median_us. In a paper table, a line gives the same ratio for each reference
// row against each other solver's row of the table.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/io/output_directory.hpp"
#include "bench/report/report_options.hpp"
#include "bench/report/report_text.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// The report's files (relative paths; report.md last). `claims` (data/claims.json) give the
/// claims section (bench/report/claims_section.hpp); none, no section.
std::vector<OutputFile> renderReport(const ResultSet& results,
                                     const std::vector<TableDefinition>& tables,
                                     const ReportOptions& options = {},
                                     const std::vector<ClaimDefinition>& claims = {});

/// renderReport written into `out_dir`, file by file, atomically.
Status writeReport(const ResultSet& results, const std::vector<TableDefinition>& tables,
                   const std::filesystem::path& out_dir, const ReportOptions& options = {},
                   const std::vector<ClaimDefinition>& claims = {});

}  // namespace smoothbench
