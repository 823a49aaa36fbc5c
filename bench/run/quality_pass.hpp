// The quality pass: every item of the work list solved once and measured into its row
// (measureResult), level by level; a derived table row is resolved from the rows of earlier
// levels first (a setting that cannot be derived gives an "error" row with the reason).
//
// In process (options.isolate false), up to `jobs` worker threads solve the items of a level; each
// worker writes only its own item, so the rows do not depend on `jobs`. Two solves of a solver that
// is not thread-safe (capabilities().thread_safe false) never run at the same time: a worker that
// finds such a solver busy defers the item, and deferred items run afterwards. Isolated, up to
// `jobs` worker processes (bench/run/worker_pool.hpp, forked afresh for each level) solve and
// measure the items and send back their rows (the exact row, as results.json holds it); a worker
// that dies or passes a limit gives a row with status crashed, time_limit or memory_limit. Separate
// processes share nothing, so thread safety does not restrict them.
#pragma once

#include "bench/run/run_options.hpp"
#include "bench/run/work_list.hpp"

namespace smoothbench {

void runQualityPass(WorkList& work, const RunOptions& options, const RunProgress& progress,
                    const RowFinished& row_finished);

}  // namespace smoothbench
