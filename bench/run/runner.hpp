// The bench runner: runs solvers over a corpus and measures every answer the same way.
//
// Work list (deterministic): for each scenario (sorted by name) in this shard, for each selected
// solver (registration order): one item per solver->scenarioSettings(problem) (setting label
// "scenario[i]"), then one item per row of every table that covers the scenario and uses that
// solver (label "<table id>:<row label>"). Items are ordered by (scenario, solver, dependency
// level, creation order); a row whose parameters derive from another row's result runs in a later
// level, after the rows it depends on. Identical (scenario, solver, params) items run once (the
// first keeps its label).
//
// Quality pass: every item is solved once, with up to `jobs` worker threads; results go back into
// work-list order, so the rows do not depend on `jobs`. Two solves of a solver whose
// capabilities().thread_safe is false never run at the same time (other solvers run beside it).
// Each row gets the status and message of the solver's Result; when the status is ok, the path
// is checked (segment dimensions, finite coordinates) and measured with computeMetrics(). Nothing
// is lost: a solver that throws (caught by Solver::solve) gives its internal_error row; one that
// returns a non-finite or malformed path, or a metric computation that throws, gives a row with
// status "error" and a message saying what happened; the run goes on.
// There is no process isolation: a solver that crashes the process or never returns stops the
// run; each solver's own limits (max_time, max_iterations parameters) bound a solve.
//
// Timing pass (repetitions > 0): afterwards, on one thread, with nothing else running, for each
// row with status ok: see kTimingMethod.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/results/shard.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

inline constexpr std::string_view kTimingMethod =
    "std::chrono::steady_clock around solve() only, one solve at a time on one thread after the "
    "quality pass; warm-up: solves in batches of 1, 2, 4, ... until one batch takes >= 20 us (that "
    "batch size b is then kept, so a sample is never shorter than ~20 us, far above the clock's "
    "resolution and read cost); then samples of b solves until at least `repetitions` samples and "
    "at least min_time of measured time; time_median_us/min/max are per-solve times (sample / b) "
    "over the samples, repetitions = number of samples; rows that are not ok are not timed";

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
};

/// Called after each item of a pass; `phase` is "quality" or "timing". Calls are serialized.
using RunProgress =
    std::function<void(std::string_view phase, std::size_t done, std::size_t total)>;

struct RunOutput {
  std::vector<ResultRow> rows;
  /// Things the user should know that are not errors (e.g. a table's scenario absent from this
  /// corpus, so the table's rows were not run for it).
  std::vector<std::string> notes;
};

/// Runs the work list. Errors (before anything runs): an unknown solver name, bad options, a table
/// that fails validateTableDefinition.
Expected<RunOutput> runBench(const SolverRegistry& registry, const std::vector<Problem>& scenarios,
                             const RunOptions& options, const RunProgress& progress = {});

/// One solve measured into a row (scenario, solver, params, setting, dim, degree, tags filled
/// from the arguments; status, message, metrics, iterations, diagnostics and path from the solve).
/// Never throws.
ResultRow measureSolve(const Solver& solver, const Problem& problem, const ParamSettings& setting,
                       const std::string& setting_label);

struct SolveTiming {
  double median_us = 0.0;
  double min_us = 0.0;
  double max_us = 0.0;
  int samples = 0;
};

/// Times `solver` on `problem` as described by kTimingMethod.
SolveTiming timeSolve(const Solver& solver, const Problem& problem, const ParamValues& params,
                      int repetitions, double min_time_ms);

}  // namespace smoothbench
