// Microbenchmarks of the optimizing baselines against the composite solver (issue 3, items 9 and
// the target "composite ≥ 1000× faster than exact-bending and exact-length"): Solver::solve
// exactly as the runner calls it (parameters resolved once, outside the loop), default
// parameters (init=linear), on
//  - Basic2D: degree 6, start (0,0) yaw 0°, goal (10,5) yaw 30°;
//  - PaperEx4: data/scenarios/paper-ex4.json;
//  - Basic3D: data/scenarios/ex-basic-3d-deg7.json (degree 7).
// Composite runs with (w1, w2) = (0, 1) (the bending counterpart) and (1, 0) (the length one).
// Each benchmark first checks that the solve is ok (else it is skipped with the message).
// Run: smoothbench_microbench --benchmark_filter=Optim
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

enum class Scenario { kBasic2D, kPaperEx4, kBasic3D };

Expected<Problem> scenarioProblem(Scenario scenario) {
  const std::filesystem::path data = inSourceTree("data/scenarios");
  if (scenario == Scenario::kPaperEx4) return loadScenarioFile(data / "paper-ex4.json");
  if (scenario == Scenario::kBasic3D) return loadScenarioFile(data / "ex-basic-3d-deg7.json");
  Problem problem;
  problem.name = "basic-2d-deg6";
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = Point::Zero(2);
  problem.start.yaw_deg = 0.0;
  problem.goal.position = Point(2);
  problem.goal.position << 10.0, 5.0;
  problem.goal.yaw_deg = 30.0;
  return problem;
}

void solveBenchmark(benchmark::State& state, std::string_view solver_name, Scenario scenario,
                    const ParamSettings& settings) {
  const Solver* solver = builtinSolvers().find(solver_name);
  if (!solver) {
    state.SkipWithError("solver not registered");
    return;
  }
  const auto problem = scenarioProblem(scenario);
  if (!problem) {
    state.SkipWithError(problem.error().c_str());
    return;
  }
  const auto params = resolveParams(solver->parameters(), settings);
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
}

const ParamSettings kBendingWeights{{"w1", 0.0}, {"w2", 1.0}};
const ParamSettings kLengthWeights{{"w1", 1.0}, {"w2", 0.0}};

void BM_OptimExactBending(benchmark::State& state, Scenario scenario) {
  solveBenchmark(state, "exact-bending", scenario, {});
}
void BM_OptimExactLength(benchmark::State& state, Scenario scenario) {
  solveBenchmark(state, "exact-length", scenario, {});
}
void BM_OptimCompositeBending(benchmark::State& state, Scenario scenario) {
  solveBenchmark(state, "composite", scenario, kBendingWeights);
}
void BM_OptimCompositeLength(benchmark::State& state, Scenario scenario) {
  solveBenchmark(state, "composite", scenario, kLengthWeights);
}

BENCHMARK_CAPTURE(BM_OptimExactBending, Basic2D, Scenario::kBasic2D)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimExactBending, PaperEx4, Scenario::kPaperEx4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimExactBending, Basic3D, Scenario::kBasic3D)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimExactLength, Basic2D, Scenario::kBasic2D)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimExactLength, PaperEx4, Scenario::kPaperEx4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimExactLength, Basic3D, Scenario::kBasic3D)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeBending, Basic2D, Scenario::kBasic2D)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeBending, PaperEx4, Scenario::kPaperEx4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeBending, Basic3D, Scenario::kBasic3D)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeLength, Basic2D, Scenario::kBasic2D)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeLength, PaperEx4, Scenario::kPaperEx4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OptimCompositeLength, Basic3D, Scenario::kBasic3D)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smoothbench
