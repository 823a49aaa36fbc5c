// `smoothbench compare OLD NEW [--tolerance REL] [--time-tolerance REL] [--all-columns]
// [--report]`: the changes between two result sets (bench/results/result_compare.hpp) and, with
// --report, between their reports (bench/report/report_compare.hpp). Exit 4 on a regression, 1 on
// bad input, 0 otherwise.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/report/report_compare.hpp"
#include "bench/results/result_compare.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "compare";

struct CompareCommandOptions {
  std::string old_location;
  std::string new_location;
  double tolerance = 1e-6;
  std::optional<double> time_tolerance;
  bool all_columns = false;
  bool report = false;
};

int runCompare(const CompareCommandOptions& options) {
  auto old_results = readResultSet(options.old_location);
  if (!old_results) {
    reportError(kCommand, old_results.error());
    return kExitInputError;
  }
  auto new_results = readResultSet(options.new_location);
  if (!new_results) {
    reportError(kCommand, new_results.error());
    return kExitInputError;
  }
  CompareOptions compare;
  compare.tolerance = options.tolerance;
  compare.time_tolerance = options.time_tolerance;
  compare.all_columns = options.all_columns;
  Comparison comparison = compareResults(*old_results, *new_results, compare);
  if (options.report) {
    const std::filesystem::path old_dir = options.old_location, new_dir = options.new_location;
    if (!std::filesystem::is_directory(old_dir) || !std::filesystem::is_directory(new_dir)) {
      reportError(kCommand, "--report: OLD and NEW must be run directories (with report.md)");
      return kExitInputError;
    }
    auto report_changes = compareReports(old_dir, new_dir, options.tolerance);
    if (!report_changes) {
      reportError(kCommand, report_changes.error());
      return kExitInputError;
    }
    comparison.changes.insert(comparison.changes.end(), report_changes->begin(),
                              report_changes->end());
  }
  std::fputs(formatComparison(comparison).c_str(), stdout);
  return comparison.hasRegression() ? kExitRegression : kExitOk;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "List metric and status changes between two result sets; exit 4 on a regression");
  command->footer(
      "Rows are matched by (scenario, trial, solver, params). A status that is no longer ok, a row "
      "missing from NEW, and a compared value that changed beyond --tolerance (relative, with an "
      "absolute floor of 1e-12; a value that appears, disappears, becomes NaN or stops being NaN "
      "counts) are regressions.\n"
      "Exit codes: 0 no regression; 1 bad input (unreadable or invalid results, missing report); "
      "4 a regression (listed on stdout).");
  command->add_option("old", options->old_location, "Reference results directory or results.json")
      ->required();
  command->add_option("new", options->new_location, "New results directory or results.json")
      ->required();
  command
      ->add_option("--tolerance", options->tolerance,
                   "Relative tolerance on numbers (default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--time-tolerance", options->time_tolerance,
                   "Relative tolerance on time_median_us; timing is ignored without it")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--all-columns", options->all_columns,
                    "Compare every column except the timing ones (default: length, "
                    "max_curvature, bending_energy, e1, e2, e3 of ok rows)");
  command->add_flag("--report", options->report,
                    "Also compare report.md and the report's CSV files (timing and the run "
                    "header left out); OLD and NEW must be directories");
  command->callback([options, &exit_code] { exit_code = runCompare(*options); });
}

}  // namespace smoothbench
