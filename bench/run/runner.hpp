// The bench runner: runs solvers over a corpus and measures every answer the same way, in three
// named steps:
//   1. the work list (bench/run/work_list.hpp): which (scenario, solver, setting) rows, in a fixed
//      order, duplicates dropped;
//   2. the quality pass (bench/run/quality_pass.hpp): each row solved once, possibly on several
//      threads, and measured into its row (bench/run/measure_result.hpp);
//   3. the timing pass (bench/run/timing_pass.hpp, repetitions > 0): the ok rows timed, one solve
//      at a time, interleaved.
// Nothing is lost: a solver that throws (caught by Solver::solve) gives its internal_error row;
// one that returns a non-finite or malformed path, or a metric computation that throws, gives a
// row with status "error" and a message saying what happened; the run goes on. An ok path with a
// metric that could not be computed to its stated accuracy (PathMetrics::inaccuracy) gets the
// status "inaccurate_metric", its metric values kept, and that explanation as message.
// With options.isolate, solves and their measurement run in worker processes
// (bench/run/worker_pool.hpp): a solver that crashes the process (any signal, abort), runs past
// options.solve_timeout_s or over options.solve_memory_mb gives a row with status crashed,
// time_limit or memory_limit and the run goes on with a fresh worker; every other row is the one
// an in-process run makes. In process (isolate false), a solver that crashes or never returns
// stops the run, and only each solver's own limits (max_time, max_iterations) bound a solve.
#pragma once

#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/results/shard.hpp"
#include "bench/run/run_options.hpp"
#include "bench/run/timing_pass.hpp"
#include "solvers/expected.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

struct RunOutput {
  std::vector<ResultRow> rows;
  /// Things the user should know that are not errors (e.g. a table's scenario absent from this
  /// corpus, so the table's rows were not run for it).
  std::vector<std::string> notes;
  /// The run stopped early (RunOptions::stop): `rows` holds the rows finished by then only, and
  /// the timing columns may be missing from some; the journal has them all.
  bool interrupted = false;
};

/// Runs the work list. Errors (before anything runs): bad options (shard, jobs, repetitions), an
/// unknown solver name, a table that fails validateTableDefinition.
Expected<RunOutput> runBench(const SolverRegistry& registry, const std::vector<Problem>& scenarios,
                             const RunOptions& options, const RunProgress& progress = {},
                             const RowFinished& row_finished = {});

}  // namespace smoothbench
