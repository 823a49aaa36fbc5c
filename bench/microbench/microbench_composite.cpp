// Microbenchmarks of the composite-energy solve (issue 2, item 8), n = 5..20, 2D and 3D:
//  - cold: from fixed points and weights to control points (weight checks, Q_MM and Q_MF gathered
//    from the cached Q_k, Cholesky, solve); only the Q_k cache is warm.
//  - warm: the prepared operator K = −Q_MM⁻¹ Q_MF applied to new fixed points (one small product).
//  - solver: Solver::solve of the "composite" solver end to end, as the runner's timing pass calls
//    it (parameters resolved once, outside the loop): problem validation, Bézier template from the
//    poses, parameter lookup, the cold solve, the Result. Compare with cold at the same n and dim.
// Movable set: the paper's default, all but p0, p1, p_{n−1}, p_n. Weights w1 = 0.2, w2 = 0.8.
// Run: smoothbench_microbench --benchmark_filter=Composite
#include <benchmark/benchmark.h>

#include <random>

#include "solvers/composite_energy.hpp"
#include "solvers/composite_solver.hpp"
#include "solvers/energy_matrices.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {
namespace {

MovableMask defaultMovable(int n) {
  const MovableMask fixed = (MovableMask{1} << 0) | (MovableMask{1} << 1) |
                            (MovableMask{1} << (n - 1)) | (MovableMask{1} << n);
  return lowBits(n + 1) & ~fixed;
}

CompositeWeights benchmarkWeights() {
  CompositeWeights weights;
  weights.w = {0.2, 0.8, 0.0, 0.0};
  return weights;
}

ControlPoints randomFixedPoints(int n, int dim) {
  std::mt19937 rng(static_cast<unsigned>(n * 10 + dim));
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  ControlPoints points(n + 1, dim);
  for (int i = 0; i <= n; ++i) {
    for (int c = 0; c < dim; ++c) points(i, c) = coordinate(rng);
  }
  return points;
}

void warmEnergyMatrixCache() {
  benchmark::DoNotOptimize(energyMatrix(kMaxDegree, 1)(0, 0));
}

void BM_CompositeCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int dim = static_cast<int>(state.range(1));
  warmEnergyMatrixCache();
  ControlPoints points = randomFixedPoints(n, dim);
  const MovableMask movable = defaultMovable(n);
  CompositeWeights weights = benchmarkWeights();
  for (auto _ : state) {
    // The solver must not see the weights or the points as constants.
    benchmark::DoNotOptimize(weights);
    benchmark::DoNotOptimize(points.data());
    const Status status = solveCompositeInPlace(points, movable, weights);
    benchmark::DoNotOptimize(status.ok());
    benchmark::ClobberMemory();
  }
  if (!solveCompositeInPlace(points, movable, weights).ok()) state.SkipWithError("solve failed");
}

void BM_CompositeWarm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int dim = static_cast<int>(state.range(1));
  ControlPoints points = randomFixedPoints(n, dim);
  const auto prepared = PreparedComposite::prepare(n, defaultMovable(n), benchmarkWeights());
  if (!prepared.ok()) {
    state.SkipWithError(prepared.error().c_str());
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(points.data());
    prepared->apply(points);
    benchmark::ClobberMemory();
  }
}

void BM_CompositePrepare(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  warmEnergyMatrixCache();
  const MovableMask movable = defaultMovable(n);
  CompositeWeights weights = benchmarkWeights();
  for (auto _ : state) {
    benchmark::DoNotOptimize(weights);
    auto prepared = PreparedComposite::prepare(n, movable, weights);
    benchmark::DoNotOptimize(prepared);
  }
}

// A planning problem of degree n: start at the origin heading +x, goal at (10, 5[, 2]) heading
// 30° of yaw (pitch 0), speeds the chord length; the movable set is the paper's default, as in
// cold.
Problem solverProblem(int n, int dim) {
  Problem problem;
  problem.name = "microbench";
  problem.dim = dim;
  problem.degree = n;
  problem.start.position = Point::Zero(dim);
  problem.goal.position = Point::Zero(dim);
  problem.goal.position(0) = 10.0;
  problem.goal.position(1) = 5.0;
  if (dim == 3) problem.goal.position(2) = 2.0;
  problem.goal.yaw_deg = 30.0;
  return problem;
}

void BM_CompositeSolverSolve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int dim = static_cast<int>(state.range(1));
  warmEnergyMatrixCache();
  const auto solver = makeCompositeSolver();
  const Problem problem = solverProblem(n, dim);
  const auto params = resolveParams(solver->parameters(), {{"w1", 0.2}, {"w2", 0.8}});
  if (!params) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  if (const Result check = solver->solve(problem, *params); !check.ok()) {
    state.SkipWithError(check.message.c_str());
    return;
  }
  for (auto _ : state) {
    Result result = solver->solve(problem, *params);
    benchmark::DoNotOptimize(result.path.segments.data());
    benchmark::ClobberMemory();
  }
}

void degreesAndDimensions(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgNames({"n", "dim"});
  for (int dim : {2, 3}) {
    for (int n = 5; n <= 20; ++n) benchmark->Args({n, dim});
  }
}

BENCHMARK(BM_CompositeCold)->Apply(degreesAndDimensions);
BENCHMARK(BM_CompositeWarm)->Apply(degreesAndDimensions);
BENCHMARK(BM_CompositeSolverSolve)->Apply(degreesAndDimensions);
BENCHMARK(BM_CompositePrepare)->ArgName("n")->DenseRange(5, 20, 5);

}  // namespace
}  // namespace smoothbench
