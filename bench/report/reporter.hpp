// The report of a bench run: report.md with the paper's Tables 1–4 mirrored (our numbers beside
// the paper's), the composite solver's speed-up over exact-bending and exact-length measured in
// the same run, a corpus-wide paired comparison, the weight sweep and a list of failure rows;
// CSV files of every table; SVG figures (bench/report/svg_figure.hpp) under figures/.
//
// Files written into out_dir: report.md, <table id>.csv for every table definition (the sweep
// too), paired.csv, failures.csv, figures/*.svg; with claims, claims.csv and
// claim_evaluations.csv (bench/report/claims_section.hpp). Every file is written atomically
// (temporary file
// + rename), report.md last, so an interrupted report never replaces a good one half-written.
//
// Output is deterministic: the same ResultSet and tables give byte-identical files. The only date
// is the run header's recorded date. Numbers: 4 significant digits in report.md, full round-trip
// precision (formatNumber) in the CSV files.
//
// Paired comparison: on each scenario, every composite result row is paired with every row of each
// other solver. A pair is a length (or max-curvature) win for the composite solver when its value
// is smaller by more than a relative 1e-6, a loss when larger, else a tie. Failures are counted,
// never dropped: a pair where only the composite solver failed is a loss, only the baseline a
// win, both a "both failed". Time ratio = baseline time_median_us / composite time_median_us.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// `claims` (data/claims.json) give the claims section (bench/report/claims_section.hpp).
Status writeReport(const ResultSet& results, const std::vector<TableDefinition>& tables,
                   const std::filesystem::path& out_dir,
                   const std::vector<ClaimDefinition>& claims = {});

/// Number as shown in report.md: 4 significant digits ("6.303", "0.1797", "1.2e+05"), "—" when
/// absent or not finite.
std::string formatReportNumber(const std::optional<double>& value);

}  // namespace smoothbench
