// Microbenchmarks of the bounded-curvature baseline (issue 11): Solver::solve exactly as the
// runner calls it (parameters resolved once, outside the loop), with the scenario's own setting
// (kappa_max = 1 / turning_radius) and otherwise default parameters, on two corpus problems:
//  - PaperEx4: data/scenarios/paper-ex4.json (2D, degree 6; K = 1 1/m, one exchange round);
//  - Basic3D: data/scenarios/ex-basic-3d-deg7.json (3D, degree 7; K = 1/3 1/m, several rounds).
// Each benchmark first checks that the solve is ok (else it is skipped with the message) and
// reports the exchange rounds and Ipopt iterations of that solve as counters.
// Run: smoothbench_microbench --benchmark_filter=BoundedCurvature
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "bench/io/source_tree.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/solver.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

double diagnostic(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value) return 0.0;
  if (const auto* i = std::get_if<std::int64_t>(value)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(value)) return *d;
  return 0.0;
}

void BM_BoundedCurvature(benchmark::State& state, const char* scenario_file) {
  const Solver* solver = builtinSolvers().find("bounded-curvature");
  if (!solver) {
    state.SkipWithError("solver not registered");
    return;
  }
  const std::filesystem::path file = inSourceTree("data/scenarios") / scenario_file;
  const auto problem = loadScenarioFile(file);
  if (!problem) {
    state.SkipWithError(problem.error().c_str());
    return;
  }
  const auto params =
      resolveParams(solver->parameters(), solver->scenarioSettings(*problem).front());
  if (!params) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  const Result check = solver->solve(*problem, *params);
  if (!check.ok()) {
    state.SkipWithError(check.message.c_str());
    return;
  }
  for (auto _ : state) {
    Result result = solver->solve(*problem, *params);
    benchmark::DoNotOptimize(result.path.segments.data());
    benchmark::ClobberMemory();
  }
  state.counters["rounds"] = diagnostic(check, "exchange_rounds");
  state.counters["ipopt_iterations"] = static_cast<double>(check.summary.iterations.value_or(0));
}

BENCHMARK_CAPTURE(BM_BoundedCurvature, PaperEx4, "paper-ex4.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BoundedCurvature, Basic3D, "ex-basic-3d-deg7.json")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace smoothbench
