#include "bench/run/runner.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "bench/measure/metrics.hpp"
#include "bench/results/json_writer.hpp"
#include "bench/results/results_io.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

struct WorkItem {
  std::size_t scenario = 0;  // index into the name-sorted scenario list
  std::size_t solver = 0;    // registration index
  int level = 0;             // dependency level: 0 = known parameters
  std::size_t sequence = 0;  // creation order within (scenario, solver)
  std::string label;
  ParamSettings setting;  // level 0: the setting; derived rows: filled when resolved
  const TableDefinition* table = nullptr;  // derived rows only
  const TableRowDefinition* table_row = nullptr;
  std::optional<ResultRow> row;
};

bool finite(const Point& point) {
  return point.allFinite();
}

// Why `path` cannot be measured as an answer to `problem`, or "" when it can.
std::string pathDefect(const Path& path, const Problem& problem) {
  if (path.empty()) return "the path has no segment";
  if (path.dim != problem.dim) {
    return "the path has dim " + std::to_string(path.dim) + ", the scenario " +
           std::to_string(problem.dim);
  }
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const Segment& segment = path.segments[i];
    const std::string where =
        "segment " + std::to_string(i) + " (" + std::string(segmentTypeName(segment)) + ")";
    if (segmentDim(segment) != problem.dim) {
      return where + " has dim " + std::to_string(segmentDim(segment));
    }
    if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
      const auto& points = bezier->curve.controlPoints();
      if (points.rows() < 2) return where + " has fewer than 2 control points";
      if (!points.allFinite()) return where + " has a non-finite control point";
    } else if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      if (!finite(arc->center) || !std::isfinite(arc->radius) || !std::isfinite(arc->start_angle) ||
          !std::isfinite(arc->sweep) || !std::isfinite(arc->climb)) {
        return where + " has a non-finite value";
      }
      if (!(arc->radius > 0.0)) return where + " has radius " + formatNumber(arc->radius);
    } else if (const auto* line = std::get_if<LineSegment>(&segment)) {
      if (!finite(line->start) || !finite(line->end)) return where + " has a non-finite end";
    }
  }
  return "";
}

std::optional<long> iterationsOf(const Result& result) {
  return result.summary.iterations;
}

std::string joinTags(const std::vector<std::string>& tags) {
  std::string out;
  for (const auto& tag : tags) out += (out.empty() ? "" : " ") + tag;
  return out;
}

void fillMetrics(ResultRow& row, const PathMetrics& metrics) {
  row.length = metrics.length;
  row.max_curvature = metrics.max_curvature;
  row.max_curvature_t = metrics.max_curvature_t;
  row.bending_energy = metrics.bending_energy;
  row.total_curvature = metrics.total_curvature;
  row.e1 = metrics.e1;
  row.e2 = metrics.e2;
  row.e3 = metrics.e3;
  row.min_speed = metrics.min_speed;
  row.curvature_jumps = metrics.curvature_jumps;
  row.max_curvature_jump = metrics.max_curvature_jump;
  row.max_tangent_jump_deg = metrics.max_tangent_jump_deg;
  row.max_join_gap = metrics.max_join_gap;
  row.start_position_error = metrics.start_position_error;
  row.goal_position_error = metrics.goal_position_error;
  row.start_heading_error_deg = metrics.start_heading_error_deg;
  row.goal_heading_error_deg = metrics.goal_heading_error_deg;
}

// The first metric that is NaN (a measurement that went wrong), or "".
std::string nanMetric(const PathMetrics& metrics) {
  const std::pair<const char*, double> values[] = {
      {"length", metrics.length},
      {"max_curvature", metrics.max_curvature},
      {"bending_energy", metrics.bending_energy},
      {"total_curvature", metrics.total_curvature},
      {"max_join_gap", metrics.max_join_gap},
      {"start_position_error", metrics.start_position_error},
      {"goal_position_error", metrics.goal_position_error}};
  for (const auto& [name, value] : values) {
    if (std::isnan(value)) return name;
  }
  return "";
}

void clearMetrics(ResultRow& row) {
  ResultRow empty;
  empty.scenario = std::move(row.scenario);
  empty.solver = std::move(row.solver);
  empty.params = std::move(row.params);
  empty.setting = std::move(row.setting);
  empty.status = std::move(row.status);
  empty.message = std::move(row.message);
  empty.iterations = row.iterations;
  empty.dim = row.dim;
  empty.degree = row.degree;
  empty.tags = std::move(row.tags);
  empty.diagnostics_json = std::move(row.diagnostics_json);
  empty.path_json = std::move(row.path_json);
  row = std::move(empty);
}

ResultRow baseRow(const Solver& solver, const Problem& problem, std::string params,
                  std::string label) {
  ResultRow row;
  row.scenario = problem.name;
  row.solver = std::string(solver.name());
  row.params = std::move(params);
  row.setting = std::move(label);
  row.dim = problem.dim;
  row.degree = problem.degree;
  row.tags = joinTags(problem.tags);
  return row;
}

ResultRow measureResolved(const Solver& solver, const Problem& problem, const ParamValues& values,
                          ResultRow row) {
  const Result result = solver.solve(problem, values);
  try {
    row.status = std::string(statusName(result.status));
    row.message = result.message;
    row.iterations = iterationsOf(result);
    row.diagnostics_json = normalizeJsonText(
        diagnosticsToJson(result.diagnostics)
            .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
    row.path_json = normalizeJsonText(
        pathToJson(result.path)
            .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = std::string("recording the result failed: ") + e.what();
    return row;
  }
  if (!result.ok()) return row;
  const std::string defect = pathDefect(result.path, problem);
  if (!defect.empty()) {
    row.status = "error";
    row.message = std::string(solver.name()) + " reported ok but " + defect +
                  (result.message.empty() ? "" : " (solver message: " + result.message + ")");
    return row;
  }
  try {
    const PathMetrics metrics = computeMetrics(result.path, problem);
    if (const std::string bad = nanMetric(metrics); !bad.empty()) {
      row.status = "error";
      row.message = "metric '" + bad + "' of the " + std::string(solver.name()) + " path is NaN";
      return row;
    }
    fillMetrics(row, metrics);
  } catch (const std::exception& e) {
    clearMetrics(row);
    row.status = "error";
    row.message = std::string("computing the metrics failed: ") + e.what();
  } catch (...) {
    clearMetrics(row);
    row.status = "error";
    row.message = "computing the metrics failed with an unknown exception";
  }
  return row;
}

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

std::string workKey(const std::string& scenario, std::string_view solver,
                    const std::string& params) {
  return scenario + '\x1f' + std::string(solver) + '\x1f' + params;
}

}  // namespace

ResultRow measureSolve(const Solver& solver, const Problem& problem, const ParamSettings& setting,
                       const std::string& setting_label) {
  ResultRow row = baseRow(solver, problem, formatParams(setting), setting_label);
  const auto values = resolveParams(solver.parameters(), setting);
  if (!values) {
    row.status = std::string(statusName(SolveStatus::kInvalidInput));
    row.message = values.error();
    return row;
  }
  return measureResolved(solver, problem, *values, std::move(row));
}

SolveTiming timeSolve(const Solver& solver, const Problem& problem, const ParamValues& params,
                      int repetitions, double min_time_ms) {
  using Clock = std::chrono::steady_clock;
  const auto batchSeconds = [&](long batch) {
    const auto start = Clock::now();
    for (long i = 0; i < batch; ++i) {
      const Result result = solver.solve(problem, params);
      // Keep the optimizer from dropping a solve whose result is unused.
      asm volatile("" : : "r"(&result) : "memory");
    }
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  constexpr double kMinSampleSeconds = 20e-6;
  long batch = 1;
  // Warm-up and calibration in one: double the batch until a batch is long enough to time.
  while (batchSeconds(batch) < kMinSampleSeconds && batch < (1L << 30)) batch *= 2;
  std::vector<double> per_solve_us;
  double measured_seconds = 0.0;
  const double min_seconds = std::max(0.0, min_time_ms) * 1e-3;
  while (static_cast<int>(per_solve_us.size()) < std::max(repetitions, 1) ||
         measured_seconds < min_seconds) {
    const double seconds = batchSeconds(batch);
    measured_seconds += seconds;
    per_solve_us.push_back(seconds * 1e6 / static_cast<double>(batch));
  }
  std::sort(per_solve_us.begin(), per_solve_us.end());
  SolveTiming timing;
  const std::size_t n = per_solve_us.size();
  timing.median_us =
      n % 2 == 1 ? per_solve_us[n / 2] : 0.5 * (per_solve_us[n / 2 - 1] + per_solve_us[n / 2]);
  timing.min_us = per_solve_us.front();
  timing.max_us = per_solve_us.back();
  timing.samples = static_cast<int>(n);
  return timing;
}

Expected<RunOutput> runBench(const SolverRegistry& registry, const std::vector<Problem>& scenarios,
                             const RunOptions& options, const RunProgress& progress) {
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    return Error{"shard " + std::to_string(options.shard_index) + "/" +
                 std::to_string(options.shard_count) + ": must be K/N with 1 <= K <= N"};
  }
  if (options.jobs < 1) return Error{"--jobs " + std::to_string(options.jobs) + ": must be >= 1"};
  if (options.repetitions < 0) {
    return Error{"--repetitions " + std::to_string(options.repetitions) + ": must be >= 0"};
  }
  const std::vector<const Solver*> all_solvers = registry.all();
  std::vector<bool> selected(all_solvers.size(), options.solvers.empty());
  for (const auto& name : options.solvers) {
    bool found = false;
    for (std::size_t s = 0; s < all_solvers.size(); ++s) {
      if (all_solvers[s]->name() == name) selected[s] = found = true;
    }
    if (!found) {
      std::string known;
      for (const auto solver_name : registry.names()) {
        known += (known.empty() ? "" : ", ") + std::string(solver_name);
      }
      return Error{"solver '" + name + "': unknown, the solvers are: " + known};
    }
  }
  const auto solverIndex = [&](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t s = 0; s < all_solvers.size(); ++s) {
      if (all_solvers[s]->name() == name && selected[s]) return s;
    }
    return std::nullopt;
  };

  // Scenarios in name order; the shard is taken on this order.
  std::vector<const Problem*> sorted;
  for (const auto& problem : scenarios) sorted.push_back(&problem);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Problem* a, const Problem* b) { return a->name < b->name; });
  std::set<std::string> corpus_names;
  for (const auto* problem : sorted) corpus_names.insert(problem->name);

  RunOutput output;
  // Tables: validated against the registry; scenarios absent from this corpus are noted and
  // skipped (a generated corpus has none of the paper's scenarios).
  struct TablePlan {
    const TableDefinition* table;
    std::vector<int> level;  // per row; -1 = not run (solver not selected or dependency not run)
  };
  std::vector<TablePlan> plans;
  for (const auto& table : options.tables) {
    std::vector<std::string> names(corpus_names.begin(), corpus_names.end());
    names.insert(names.end(), table.scenarios.begin(), table.scenarios.end());
    if (auto status = validateTableDefinition(table, registry, names); !status) {
      return Error{status.error()};
    }
    for (const auto& scenario : table.scenarios) {
      if (!corpus_names.count(scenario)) {
        output.notes.push_back("table '" + table.id + "': scenario '" + scenario +
                               "' is not in this corpus; its rows are not run for it");
      }
    }
    TablePlan plan{&table, std::vector<int>(table.rows.size(), -2)};
    // Levels by depth-first search; validation has excluded cycles and unknown rows.
    std::function<int(std::size_t)> levelOf = [&](std::size_t r) -> int {
      if (plan.level[r] != -2) return plan.level[r];
      const auto& row = table.rows[r];
      int level = solverIndex(row.solver) ? 0 : -1;
      for (const auto& [param, derived] : row.derived) {
        if (level < 0) break;
        for (std::size_t d = 0; d < table.rows.size(); ++d) {
          if (table.rows[d].label != derived.from_row) continue;
          const int dependency = levelOf(d);
          level = dependency < 0 ? -1 : std::max(level, dependency + 1);
        }
      }
      return plan.level[r] = level;
    };
    for (std::size_t r = 0; r < table.rows.size(); ++r) levelOf(r);
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      if (plan.level[r] < 0) {
        output.notes.push_back("table '" + table.id + "': row '" + table.rows[r].label +
                               "' is not run (its solver or a row it depends on is not selected)");
      }
    }
    plans.push_back(std::move(plan));
  }

  // The work list of this shard.
  std::vector<WorkItem> items;
  int max_level = 0;
  for (std::size_t p = 0; p < sorted.size(); ++p) {
    if (static_cast<int>(p % static_cast<std::size_t>(options.shard_count)) !=
        options.shard_index - 1) {
      continue;
    }
    const Problem& problem = *sorted[p];
    std::map<std::size_t, std::size_t> sequence;  // per solver
    for (std::size_t s = 0; s < all_solvers.size(); ++s) {
      if (!selected[s]) continue;
      const auto settings = all_solvers[s]->scenarioSettings(problem);
      for (std::size_t i = 0; i < settings.size(); ++i) {
        WorkItem item;
        item.scenario = p;
        item.solver = s;
        item.sequence = sequence[s]++;
        item.label = "scenario[" + std::to_string(i) + "]";
        item.setting = settings[i];
        items.push_back(std::move(item));
      }
    }
    for (const auto& plan : plans) {
      const auto& table = *plan.table;
      if (std::find(table.scenarios.begin(), table.scenarios.end(), problem.name) ==
          table.scenarios.end()) {
        continue;
      }
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        if (plan.level[r] < 0) continue;
        const auto& row = table.rows[r];
        WorkItem item;
        item.scenario = p;
        item.solver = *solverIndex(row.solver);
        item.sequence = sequence[item.solver]++;
        item.level = plan.level[r];
        item.label = table.id + ":" + row.label;
        item.setting = row.params;
        if (!row.derived.empty()) {
          item.table = &table;
          item.table_row = &row;
        }
        max_level = std::max(max_level, item.level);
        items.push_back(std::move(item));
      }
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const WorkItem& a, const WorkItem& b) {
    return std::tie(a.scenario, a.solver, a.level, a.sequence) <
           std::tie(b.scenario, b.solver, b.level, b.sequence);
  });

  // Quality pass, level by level; a derived row is resolved from the rows of earlier levels.
  std::set<std::string> seen_keys;
  std::mutex progress_mutex;
  std::size_t done = 0;
  const std::size_t total = items.size();
  const auto report = [&](std::string_view phase, std::size_t count, std::size_t of) {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(phase, count, of);
  };
  std::vector<ParamValues> resolved(items.size());
  std::vector<bool> timed(items.size(), false);
  std::vector<std::mutex> solver_locks(all_solvers.size());
  for (int level = 0; level <= max_level; ++level) {
    std::vector<ResultRow> finished;  // rows of earlier levels, for derived parameters
    for (const auto& item : items) {
      if (item.row) finished.push_back(*item.row);
    }
    std::vector<std::size_t> batch;
    for (std::size_t i = 0; i < items.size(); ++i) {
      WorkItem& item = items[i];
      if (item.level != level) continue;
      const Solver& solver = *all_solvers[item.solver];
      const Problem& problem = *sorted[item.scenario];
      std::optional<ResultRow> unresolved;
      if (item.table_row) {
        auto setting = resolveRowSettings(*item.table, *item.table_row, problem.name, finished);
        if (setting) {
          item.setting = std::move(*setting);
        } else {
          // Keep the row, marking the parameters that could not be derived.
          ParamSettings shown = item.table_row->params;
          for (const auto& [name, derived] : item.table_row->derived) {
            shown[name] = std::string("unresolved");
          }
          unresolved = baseRow(solver, problem, formatParams(shown), item.label);
          unresolved->status = "error";
          unresolved->message = setting.error();
        }
      }
      const std::string params = unresolved ? unresolved->params : formatParams(item.setting);
      if (!seen_keys.insert(workKey(problem.name, solver.name(), params)).second) {
        item.level = -1;  // a duplicate of an earlier item: dropped
        ++done;           // no worker is running yet: no lock needed
        continue;
      }
      if (unresolved) {
        item.row = std::move(*unresolved);
        ++done;
        continue;
      }
      batch.push_back(i);
    }
    // A solver that does not allow concurrent solves has its own lock. A worker that finds it
    // taken defers the item instead of waiting, and the deferred items run afterwards.
    std::vector<std::size_t> deferred;
    std::mutex deferred_mutex;
    const auto solveItem = [&](std::size_t i, bool may_defer) {
      WorkItem& item = items[i];
      const Solver& solver = *all_solvers[item.solver];
      const Problem& problem = *sorted[item.scenario];
      std::unique_lock<std::mutex> exclusive;
      if (options.jobs > 1 && !solver.capabilities().thread_safe) {
        exclusive = may_defer
                        ? std::unique_lock<std::mutex>(solver_locks[item.solver], std::try_to_lock)
                        : std::unique_lock<std::mutex>(solver_locks[item.solver]);
        if (!exclusive.owns_lock()) {
          std::lock_guard<std::mutex> lock(deferred_mutex);
          deferred.push_back(i);
          return;
        }
      }
      ResultRow row = baseRow(solver, problem, formatParams(item.setting), item.label);
      auto values = resolveParams(solver.parameters(), item.setting);
      if (!values) {
        row.status = std::string(statusName(SolveStatus::kInvalidInput));
        row.message = values.error();
      } else {
        row = measureResolved(solver, problem, *values, std::move(row));
        resolved[i] = std::move(*values);
        timed[i] = row.status == "ok";
      }
      item.row = std::move(row);
      std::size_t count = 0;
      {
        std::lock_guard<std::mutex> lock(progress_mutex);
        count = ++done;
      }
      report("quality", count, total);
    };
    runParallel(batch.size(), options.jobs, [&](std::size_t b) { solveItem(batch[b], true); });
    std::sort(deferred.begin(), deferred.end());
    const std::vector<std::size_t> waiting = std::move(deferred);
    runParallel(waiting.size(), options.jobs, [&](std::size_t b) { solveItem(waiting[b], false); });
  }

  // Timing pass: one solve at a time, nothing else running.
  if (options.repetitions > 0) {
    const std::size_t to_time =
        static_cast<std::size_t>(std::count(timed.begin(), timed.end(), true));
    std::size_t timed_count = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!timed[i]) continue;
      WorkItem& item = items[i];
      const SolveTiming timing = timeSolve(*all_solvers[item.solver], *sorted[item.scenario],
                                           resolved[i], options.repetitions, options.min_time_ms);
      item.row->time_median_us = timing.median_us;
      item.row->time_min_us = timing.min_us;
      item.row->time_max_us = timing.max_us;
      item.row->repetitions = timing.samples;
      report("timing", ++timed_count, to_time);
    }
  }
  for (auto& item : items) {
    if (item.row) output.rows.push_back(std::move(*item.row));
  }
  return output;
}

}  // namespace smoothbench
