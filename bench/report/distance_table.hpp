// Tables of kind "distance" (data/tables, e.g. frontier.json): how much longer a row's curve is
// than another row's of the same scenario, typically a composite setting against the frontier
// (bounded-curvature with kappa_max derived from that setting's κmax) and both against the Dubins
// path of radius 1/κmax (the shortest of all curves with that curvature bound).
//
// Each row's "excess_over" names the rows it is measured over; every (row, reference) pair is one
// line of the table: both rows' κmax and length, and the excess length
//   100 · (L_row / L_reference − 1) %,
// defined when both rows are ok and both lengths finite and > 0 (else "—" and the status says
// why). Rows are found as in every table (findRowResult: solver and resolved parameters), so a
// derived row's result is the one run for this scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/io/output_directory.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"

namespace smoothbench {

struct ExcessLine {
  std::string scenario;
  const TableRowDefinition* row = nullptr;        // the row measured
  const TableRowDefinition* reference = nullptr;  // the row it is measured over
  const ResultRow* row_result = nullptr;          // nullptr: no result for this scenario
  const ResultRow* reference_result = nullptr;
  std::optional<double> excess_pct;  // 100 (L_row / L_reference − 1); absent when undefined
};

/// The lines of `table` on `scenario`, in row order, then excess_over order.
std::vector<ExcessLine> excessLines(const TableDefinition& table, const std::string& scenario,
                                    const std::vector<ResultRow>& rows);

/// Appends the table (a "### title" subsection, one Markdown table per scenario, the notes and a
/// link to <table id>.csv) to `md` and the CSV to `files`. Deterministic. CSV columns: table,
/// scenario, row, solver, params, status, over_row, over_solver, over_params, over_status,
/// max_curvature, over_max_curvature, length, over_length, excess_length_pct (round-trip
/// numbers; empty where absent).
void writeDistanceTable(const TableDefinition& table, const std::vector<std::string>& scenarios,
                        const std::vector<ResultRow>& rows, std::vector<OutputFile>& files,
                        std::string& md);

}  // namespace smoothbench
