#include "bench/run/quality_pass.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "bench/run/measure_result.hpp"
#include "bench/run/pass_progress.hpp"

namespace smoothbench {
namespace {

// Runs `count` tasks on up to `jobs` threads; task(i) must only touch slot i of its output.
void runParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) task(i);
    });
  }
  for (auto& thread : threads) thread.join();
}

bool mayRunConcurrently(const Solver& solver) {
  return solver.capabilities().thread_safe;
}

// Every row of the work list made so far (for derived parameters).
std::vector<ResultRow> finishedRows(const WorkList& work) {
  std::vector<ResultRow> rows;
  for (const auto& item : work.items) {
    if (item.row) rows.push_back(*item.row);
  }
  return rows;
}

// Resolves the setting of a derived item; false (with the item's error row made) when a
// parameter cannot be derived.
bool resolveDerived(WorkItem& item, const WorkList& work, const std::vector<ResultRow>& finished) {
  const Solver& solver = *work.solvers[item.solver];
  const Problem& problem = *work.scenarios[item.scenario];
  auto setting = resolveRowSettings(*item.table, *item.table_row, problem.name, finished);
  if (setting) {
    item.setting = std::move(*setting);
    return true;
  }
  // Keep the row, marking the parameters that could not be derived.
  ParamSettings shown = item.table_row->params;
  for (const auto& [name, derived] : item.table_row->derived)
    shown[name] = std::string("unresolved");
  item.row = identityRow(solver, problem, formatParams(shown), item.label);
  item.row->status = "error";
  item.row->message = setting.error();
  return false;
}

void solveItem(WorkItem& item, const WorkList& work) {
  const Solver& solver = *work.solvers[item.solver];
  const Problem& problem = *work.scenarios[item.scenario];
  ResultRow row = identityRow(solver, problem, formatParams(item.setting), item.label);
  auto values = resolveParams(solver.parameters(), item.setting);
  if (!values) {
    row.status = std::string(statusName(SolveStatus::kInvalidInput));
    row.message = values.error();
    item.row = std::move(row);
    return;
  }
  item.row =
      measureResult(problem, solver.capabilities(), solver.solve(problem, *values), std::move(row));
  item.values = std::move(*values);
}

}  // namespace

void runQualityPass(WorkList& work, int jobs, const RunProgress& progress) {
  PassProgress counter(progress, "quality", work.expectedRows());
  std::vector<std::mutex> solver_locks(work.solvers.size());
  for (int level = 0; level <= work.max_level; ++level) {
    const std::vector<ResultRow> finished =
        level == 0 ? std::vector<ResultRow>{} : finishedRows(work);
    std::vector<std::size_t> batch;
    for (std::size_t i = 0; i < work.items.size(); ++i) {
      WorkItem& item = work.items[i];
      if (item.level != level || item.dropped) continue;
      if (item.table_row) {
        const bool resolved = resolveDerived(item, work, finished);
        const std::string params = resolved ? formatParams(item.setting) : item.row->params;
        if (!work.claim(work.scenarios[item.scenario]->name, work.solvers[item.solver]->name(),
                        params)) {
          item.dropped = true;
          item.row.reset();
          counter.rowDropped();
          continue;
        }
        if (!resolved) {
          counter.rowDone();
          continue;
        }
      }
      batch.push_back(i);
    }
    // A solver that may not run concurrently has its own lock. A worker that finds it taken
    // defers the item instead of waiting, and the deferred items run afterwards.
    std::vector<std::size_t> deferred;
    std::mutex deferred_mutex;
    const auto run = [&](std::size_t i, bool may_defer) {
      WorkItem& item = work.items[i];
      std::unique_lock<std::mutex> exclusive;
      if (jobs > 1 && !mayRunConcurrently(*work.solvers[item.solver])) {
        exclusive = may_defer
                        ? std::unique_lock<std::mutex>(solver_locks[item.solver], std::try_to_lock)
                        : std::unique_lock<std::mutex>(solver_locks[item.solver]);
        if (!exclusive.owns_lock()) {
          std::lock_guard<std::mutex> lock(deferred_mutex);
          deferred.push_back(i);
          return;
        }
      }
      solveItem(item, work);
      counter.rowDone();
    };
    runParallel(batch.size(), jobs, [&](std::size_t b) { run(batch[b], true); });
    std::sort(deferred.begin(), deferred.end());
    const std::vector<std::size_t> waiting = std::move(deferred);
    runParallel(waiting.size(), jobs, [&](std::size_t b) { run(waiting[b], false); });
  }
}

}  // namespace smoothbench
