// The rows a corpus-wide verdict compares, and how they are grouped: a *configuration* is a
// solver with its parameter setting (the results' `params`), a *problem instance* is a scenario
// (with its trial, for a scenario planned several times). Each instance has at most one row per
// configuration (the first one met; a run gives no duplicates).
//
// Rows whose parameters derive from another row's result (a table row with a "from_row"
// parameter, such as Dubins at ρ = 1/κmax of a composite row, and the rows of a table series,
// such as the frontier's sweep of bounded-curvature over K) are left out: they are experiments
// about another row, not configurations of their own. They stay in the tables that define them
// (the sweep, the distance to the frontier).
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"

namespace smoothbench {

struct Configuration {
  std::string solver;
  std::string params;
  auto operator<=>(const Configuration&) const = default;
};

/// "solver params", or the solver alone when params is empty.
std::string configurationLabel(const Configuration& configuration);

struct ProblemInstance {
  std::string scenario;
  std::optional<int> trial;
  auto operator<=>(const ProblemInstance&) const = default;
};

/// "scenario" or "scenario trial t".
std::string instanceLabel(const ProblemInstance& instance);

/// The setting labels ("<table id>:<row label>") of the table rows whose rows are derived (see
/// above).
std::set<std::string> derivedSettingLabels(const std::vector<TableDefinition>& tables);

struct ComparedRows {
  std::vector<Configuration> configurations;  // in the order first met
  std::vector<ProblemInstance> instances;     // sorted
  /// rows[i][c]: the row of configuration c on instance i, or nullptr.
  std::vector<std::vector<const ResultRow*>> rows;
  std::size_t derived_rows_left_out = 0;

  std::optional<std::size_t> indexOf(const Configuration& configuration) const;
};

/// The compared rows of `rows` (see above): derived rows left out.
ComparedRows comparedRows(const std::vector<ResultRow>& rows,
                          const std::set<std::string>& derived_settings);

/// The configurations that ran (a row that is not `unsupported`) on at least a quarter of the
/// instances, in order: the ones the report's matrices and figures show (the CSV files have
/// every configuration). When fewer than two qualify, the two that ran most.
std::vector<std::size_t> mainConfigurations(const ComparedRows& compared);

}  // namespace smoothbench
