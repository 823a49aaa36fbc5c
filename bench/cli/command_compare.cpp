// `smoothbench compare OLD NEW [--tolerance REL] [--time-tolerance REL]`: the changes between two
// result sets (bench/result_compare.hpp); exit 1 on a regression, 0 otherwise.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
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
  const Comparison comparison = compareResults(*old_results, *new_results, compare);
  std::fputs(formatComparison(comparison).c_str(), stdout);
  return comparison.hasRegression() ? 1 : kExitOk;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "List metric and status changes between two result sets; exit 1 on a regression");
  command->add_option("old", options->old_location, "Reference results directory or results.json")
      ->required();
  command->add_option("new", options->new_location, "New results directory or results.json")
      ->required();
  command
      ->add_option("--tolerance", options->tolerance,
                   "Relative tolerance on length, max_curvature, bending_energy, e1..e3 "
                   "(default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--time-tolerance", options->time_tolerance,
                   "Relative tolerance on time_median_us; timing is ignored without it")
      ->check(CLI::NonNegativeNumber);
  command->callback([options, &exit_code] { exit_code = runCompare(*options); });
}

}  // namespace smoothbench
