// What a bench run is asked to do, and how it reports progress.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bench/tables/table_definition.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {

/// `--sweep SOLVER.PARAM=a,b,c` (bench/run/param_overrides.hpp): one extra row per value.
struct ParamSweep {
  std::string solver;
  std::string param;
  std::vector<ParamValue> values;  // typed as the parameter's spec says, in the order given
};

/// `--set SOLVER.PARAM=VALUE` values by solver name.
using ParamOverrides = std::map<std::string, ParamSettings, std::less<>>;

struct RunOptions {
  /// Solver names to run; empty means every solver of the registry.
  std::vector<std::string> solvers;
  /// Minimum number of timing samples per row; 0 means quality only (no timing columns).
  int repetitions = 5;
  /// Minimum measured time per row, milliseconds.
  double min_time_ms = 2.0;
  /// Worker threads of the quality pass (>= 1).
  int jobs = 1;
  /// Shard K of N (1 <= K <= N): only scenarios whose index in name order is ≡ K−1 (mod N).
  int shard_index = 1;
  int shard_count = 1;
  /// Table definitions whose rows are added to the work list.
  std::vector<TableDefinition> tables;
  /// `--set SOLVER.PARAM=VALUE`, by solver name: values that replace the scenario's in every
  /// scenario-setting and sweep row of that solver, not in table rows
  /// (bench/run/param_overrides.hpp).
  ParamOverrides overrides;
  /// `--sweep`: extra rows, in the order given.
  std::vector<ParamSweep> sweeps;
};

/// Called as rows finish; `phase` is "quality" or "timing", `done` and `total` count result rows
/// (quality: every row of the run, `total` shrinking when a derived table row turns out to be a
/// duplicate; timing: the ok rows). Calls are serialized.
using RunProgress =
    std::function<void(std::string_view phase, std::size_t done, std::size_t total)>;

}  // namespace smoothbench
