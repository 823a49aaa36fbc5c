#include "bench/run/runner.hpp"

#include <cstdint>
#include <optional>

#include "bench/plan/plan_scenario.hpp"
#include "bench/run/quality_pass.hpp"
#include "bench/run/timing_pass.hpp"
#include "bench/run/work_list.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

Status checkOptions(const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    return Error{"shard " + std::to_string(options.shard_index) + "/" +
                 std::to_string(options.shard_count) + ": must be K/N with 1 <= K <= N"};
  }
  if (options.jobs < 1) return Error{"--jobs " + std::to_string(options.jobs) + ": must be >= 1"};
  if (options.repetitions < 0) {
    return Error{"--repetitions " + std::to_string(options.repetitions) + ": must be >= 0"};
  }
  if (!(options.solve_timeout_s > 0.0)) {
    return Error{"--solve-timeout " + formatNumber(options.solve_timeout_s) + ": must be > 0"};
  }
  if (options.solve_memory_mb < 0) {
    return Error{"--solve-memory-mb " + std::to_string(options.solve_memory_mb) +
                 ": must be >= 0 (0: no limit)"};
  }
  return okStatus();
}

}  // namespace

Expected<RunOutput> runBench(const SolverRegistry& registry, const std::vector<Problem>& scenarios,
                             const RunOptions& options, const RunProgress& progress,
                             const RowFinished& row_finished) {
  if (auto status = checkOptions(options); !status) return Error{status.error()};
  // One problem per trial of a plan block: trial t plans with seed + t, and is a problem
  // instance of its own for every solver.
  std::vector<Problem> planned;
  for (const auto& problem : scenarios) {
    const int trials = problem.plan ? problem.plan->trials : 1;
    for (int t = 0; t < trials; ++t) {
      Problem instance = problem;
      if (instance.plan) {
        instance.plan->trial = t;
        instance.plan->seed += static_cast<std::uint32_t>(t);  // the loader keeps it in range
      }
      planned.push_back(std::move(instance));
    }
  }
  auto work = buildWorkList(registry, planned, options);
  if (!work) return Error{work.error()};
  const auto indexOf = [&](std::size_t scenario) {
    return static_cast<std::size_t>(work->scenarios[scenario] - planned.data());
  };
  // The planning stage: once per scenario of this shard, before any solver runs, so that every
  // solver gets the same waypoints. (The work list does not depend on the waypoints: settings
  // come from weights, dimension and tables.)
  std::vector<std::optional<PlanOutcome>> plans(planned.size());
  std::vector<bool> in_shard(planned.size(), false);
  for (const auto& item : work->items) in_shard[indexOf(item.scenario)] = true;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    if (in_shard[i]) plans[i] = planScenario(planned[i]);
  }
  const auto planOf = [&](std::size_t scenario) -> const std::optional<PlanOutcome>& {
    return plans[indexOf(scenario)];
  };
  work->scenario_errors.resize(work->scenarios.size());
  for (std::size_t s = 0; s < work->scenarios.size(); ++s) {
    if (const auto& plan = planOf(s); plan && !plan->ok()) work->scenario_errors[s] = plan->error;
  }
  runQualityPass(*work, options, progress, row_finished);
  if (options.resumed) {
    // Rows the timing pass finished before the interruption: their timing (or changed status).
    const ResumedRowIndex timed(&options.resumed->timed);
    for (auto& item : work->items) {
      if (item.dropped || !item.row) continue;
      if (const ResultRow* done = timed.find(item, *work)) item.row = *done;
    }
  }
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  if (options.repetitions > 0 && !stopped()) {
    runTimingPass(*work, options, progress, row_finished);
  }
  RunOutput output;
  output.interrupted = stopped();
  output.notes = std::move(work->notes);
  for (auto& item : work->items) {
    if (!item.row || item.dropped) continue;
    if (const auto& plan = planOf(item.scenario)) {
      item.row->planning_time_us = plan->planning_time_us;
      item.row->planned_path = plan->polyline;
    }
    output.rows.push_back(std::move(*item.row));
  }
  return output;
}

}  // namespace smoothbench
