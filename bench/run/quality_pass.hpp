// The quality pass: every item of the work list solved once and measured into its row
// (measureResult), level by level; a derived table row is resolved from the rows of earlier
// levels first (a setting that cannot be derived gives an "error" row with the reason).
//
// Up to `jobs` worker threads solve the items of a level; each worker writes only its own item,
// so the rows do not depend on `jobs`. Two solves of a solver that is not thread-safe
// (capabilities().thread_safe false) never run at the same time:
// a worker that finds such a solver busy defers the item, and deferred items run afterwards.
#pragma once

#include "bench/run/run_options.hpp"
#include "bench/run/work_list.hpp"

namespace smoothbench {

void runQualityPass(WorkList& work, int jobs, const RunProgress& progress);

}  // namespace smoothbench
