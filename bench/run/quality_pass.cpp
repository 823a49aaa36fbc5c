#include "bench/run/quality_pass.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>

#include "bench/results/results_io.hpp"
#include "bench/run/measure_result.hpp"
#include "bench/run/pass_progress.hpp"
#include "bench/run/worker_pool.hpp"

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
  // A planned scenario's trials are instances of their own: derive from the same trial's rows.
  std::vector<ResultRow> same_trial;
  if (problem.plan) {
    for (const auto& row : finished) {
      if (row.trial == problem.plan->trial) same_trial.push_back(row);
    }
  }
  auto setting = resolveRowSettings(*item.table, *item.table_row, problem.name,
                                    problem.plan ? same_trial : finished);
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

// Resolves the parameters of an item about to be solved into item.values; false (with the item's
// invalid_input row made) when they break a rule of the solver.
bool prepareItem(WorkItem& item, const WorkList& work) {
  const Solver& solver = *work.solvers[item.solver];
  auto values = resolveParams(solver.parameters(), item.setting);
  if (values) {
    item.values = std::move(*values);
    return true;
  }
  const Problem& problem = *work.scenarios[item.scenario];
  item.row = identityRow(solver, problem, formatParams(item.setting), item.label);
  item.row->status = std::string(statusName(SolveStatus::kInvalidInput));
  item.row->message = values.error();
  return false;
}

// Solves a prepared item and measures the answer into its row (in this process).
void solveItem(WorkItem& item, const WorkList& work) {
  const Solver& solver = *work.solvers[item.solver];
  const Problem& problem = *work.scenarios[item.scenario];
  ResultRow row = identityRow(solver, problem, formatParams(item.setting), item.label);
  if (!work.scenario_errors.empty() && !work.scenario_errors[item.scenario].empty()) {
    row.status = "planning_failed";
    row.message = work.scenario_errors[item.scenario];
    item.row = std::move(row);
    return;
  }
  item.row = measureResult(problem, solver.capabilities(), solver.solve(problem, *item.values),
                           std::move(row));
}

// Tells options.activity that `item` is being solved.
void tellActivity(const RunOptions& options, const WorkList& work, const WorkItem& item) {
  if (options.activity) {
    options.activity(
        {"quality", work.scenarios[item.scenario]->name, work.solvers[item.solver]->name(), -1.0});
  }
}

bool stopRequested(const RunOptions& options) {
  return options.stop != nullptr && options.stop->load();
}

// The items solved in this process, on up to options.jobs threads. A solver that may not run
// concurrently has its own lock: a worker that finds it taken defers the item instead of
// waiting, and the deferred items run afterwards.
void solveInProcess(WorkList& work, const std::vector<std::size_t>& items,
                    const RunOptions& options, PassProgress& counter,
                    std::vector<std::mutex>& solver_locks, const RowFinished& row_finished) {
  std::vector<std::size_t> deferred;
  std::mutex deferred_mutex;
  std::mutex finished_mutex;
  // The item started last, told to options.activity ten times a second by a thread of its own (a
  // solve may take long; isolation is off, so threads are allowed).
  std::atomic<long> current{-1};
  std::atomic<bool> solving{true};
  std::thread teller;
  if (options.activity) {
    teller = std::thread([&] {
      while (solving.load()) {
        if (const long i = current.load(); i >= 0)
          tellActivity(options, work, work.items[static_cast<std::size_t>(i)]);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  const auto run = [&](std::size_t i, bool may_defer) {
    if (stopRequested(options)) return;
    WorkItem& item = work.items[i];
    std::unique_lock<std::mutex> exclusive;
    if (options.jobs > 1 && !mayRunConcurrently(*work.solvers[item.solver])) {
      exclusive = may_defer
                      ? std::unique_lock<std::mutex>(solver_locks[item.solver], std::try_to_lock)
                      : std::unique_lock<std::mutex>(solver_locks[item.solver]);
      if (!exclusive.owns_lock()) {
        std::lock_guard<std::mutex> lock(deferred_mutex);
        deferred.push_back(i);
        return;
      }
    }
    current.store(static_cast<long>(i));
    solveItem(item, work);
    counter.rowDone();
    if (row_finished) {
      std::lock_guard<std::mutex> lock(finished_mutex);
      row_finished("quality", *item.row);
    }
  };
  runParallel(items.size(), options.jobs, [&](std::size_t b) { run(items[b], true); });
  std::sort(deferred.begin(), deferred.end());
  const std::vector<std::size_t> waiting = std::move(deferred);
  runParallel(waiting.size(), options.jobs, [&](std::size_t b) { run(waiting[b], false); });
  solving.store(false);
  if (teller.joinable()) teller.join();
}

// The items solved in worker processes, up to options.jobs at a time. The pool is made for this
// call, so its workers are forked after the items' settings are known.
void solveIsolated(WorkList& work, const std::vector<std::size_t>& items, const RunOptions& options,
                   PassProgress& counter, const RowFinished& row_finished) {
  WorkerPool pool(options.jobs, {options.solve_timeout_s, options.solve_memory_mb},
                  [&work](std::string_view request) {
                    WorkItem& item = work.items[std::stoul(std::string(request))];
                    solveItem(item, work);
                    return formatResultRowJson(*item.row);
                  });
  std::size_t next = 0;
  while ((next < items.size() || pool.busyWorkers() > 0) && !stopRequested(options)) {
    for (; next < items.size() && pool.hasIdleWorker(); ++next) {
      pool.submit(items[next], std::to_string(items[next]));
    }
    // The item submitted last (the pool waits at most 0.1 s below).
    if (next > 0) tellActivity(options, work, work.items[items[next - 1]]);
    for (const Completion& done : pool.wait(std::chrono::milliseconds(100))) {
      WorkItem& item = work.items[done.task];
      const Solver& solver = *work.solvers[item.solver];
      const Problem& problem = *work.scenarios[item.scenario];
      if (done.status.empty()) {
        auto row = parseResultRowJson(done.reply, "the worker's answer");
        if (row) {
          item.row = std::move(*row);
        } else {
          item.row = identityRow(solver, problem, formatParams(item.setting), item.label);
          item.row->status = "error";
          item.row->message = "the worker's answer could not be read: " + row.error();
        }
      } else {
        item.row = identityRow(solver, problem, formatParams(item.setting), item.label);
        item.row->status = done.status;
        item.row->message = done.message + " while solving and measuring";
      }
      counter.rowDone();
      if (row_finished) row_finished("quality", *item.row);
    }
  }
}

}  // namespace

void runQualityPass(WorkList& work, const RunOptions& options, const RunProgress& progress,
                    const RowFinished& row_finished) {
  PassProgress counter(progress, "quality", work.expectedRows());
  const ResumedRowIndex resumed(options.resumed ? &options.resumed->quality : nullptr);
  std::vector<std::mutex> solver_locks(work.solvers.size());
  for (int level = 0; level <= work.max_level && !stopRequested(options); ++level) {
    const std::vector<ResultRow> finished =
        level == 0 ? std::vector<ResultRow>{} : finishedRows(work);
    std::vector<std::size_t> batch;
    for (std::size_t i = 0; i < work.items.size(); ++i) {
      WorkItem& item = work.items[i];
      if (item.level != level || item.dropped) continue;
      bool resolved = true;
      if (item.table_row) {
        resolved = resolveDerived(item, work, finished);
        const std::string params = resolved ? formatParams(item.setting) : item.row->params;
        if (!work.claim(instanceName(*work.scenarios[item.scenario]),
                        work.solvers[item.solver]->name(), params)) {
          item.dropped = true;
          item.row.reset();
          counter.rowDropped();
          continue;
        }
      }
      if (const ResultRow* done = resumed.find(item, work)) {
        item.row = *done;
        if (resolved) {
          auto values = resolveParams(work.solvers[item.solver]->parameters(), item.setting);
          if (values) item.values = std::move(*values);
        }
        counter.rowDone();
        continue;
      }
      if (!resolved) {
        counter.rowDone();
        if (row_finished) row_finished("quality", *item.row);
        continue;
      }
      if (!prepareItem(item, work)) {
        counter.rowDone();
        if (row_finished) row_finished("quality", *item.row);
        continue;
      }
      batch.push_back(i);
    }
    if (options.isolate) {
      solveIsolated(work, batch, options, counter, row_finished);
    } else {
      solveInProcess(work, batch, options, counter, solver_locks, row_finished);
    }
  }
}

}  // namespace smoothbench
