// Microbenchmarks of the composite chain through waypoints (issue 8), 2D, degree 8, w1 = 0.2,
// w2 = 0.8, on a zig-zag path whose every third waypoint has a given heading (the rest free):
//  - BM_ChainJointSolve: the joint solve with the parametrization built once: assemble the banded
//    normal equations, banded Cholesky, solve, apply z ↦ control points of every segment; 10 to
//    10⁶ segments, items = segments (so items_per_second is segments per second), counter
//    bytes_per_segment = peak heap of one solve (heap_peak.hpp) / segments.
//  - BM_ChainBuild: ChainParametrization::build from the problem (validation included).
//  - BM_ChainJointBuildAndSolve: both, i.e. from the problem to control points.
//  - BM_ChainCompositeSolver: Solver::solve of "composite" end to end (Result with one path
//    segment per leg, diagnostics).
//  - BM_ChainBandedFactorSolve / BM_ChainEigenSparseFactorSolve: factor and solve of the same
//    assembled normal equations by our banded Cholesky and by Eigen's SimplicialLLT.
//  - BM_ChainSequential: the paper's sequential construction from the problem (bisectors, fixed
//    points, three PreparedComposite operators, one small product per segment).
// Run: smoothbench_microbench --benchmark_filter=Chain
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <vector>

#include "heap_peak.hpp"
#include "solvers/bezier_chain.hpp"
#include "solvers/chain_composite.hpp"
#include "solvers/composite_solver.hpp"
#include "solvers/energy_matrices.hpp"

namespace smoothbench {
namespace {

constexpr int kDegree = 8;

Point planar(double x, double y) {
  Point p(2);
  p << x, y;
  return p;
}

Problem zigZagProblem(int segments) {
  Problem problem;
  problem.name = "microbench-chain";
  problem.dim = 2;
  problem.degree = kDegree;
  problem.start.position = planar(0.0, 0.0);
  problem.start.yaw_deg = 20.0;
  for (int j = 1; j < segments; ++j) {
    Waypoint waypoint;
    waypoint.position = planar(4.0 * j, 3.0 * std::sin(1.3 * j) + 0.5 * std::cos(2.7 * j));
    if (j % 3 == 0) waypoint.heading = Heading{10.0 * std::sin(0.7 * j), 0.0};
    problem.waypoints.push_back(waypoint);
  }
  problem.goal.position = planar(4.0 * segments, 0.0);
  problem.goal.yaw_deg = -10.0;
  return problem;
}

CompositeWeights benchmarkWeights() {
  CompositeWeights weights;
  weights.w = {0.2, 0.8, 0.0, 0.0};
  return weights;
}

void warmEnergyMatrixCache() {
  benchmark::DoNotOptimize(energyMatrix(kDegree, 1)(0, 0));
}

void BM_ChainJointSolve(benchmark::State& state) {
  warmEnergyMatrixCache();
  const auto chain = ChainParametrization::build(zigZagProblem(static_cast<int>(state.range(0))));
  if (!chain) {
    state.SkipWithError(chain.error().c_str());
    return;
  }
  CompositeWeights weights = benchmarkWeights();
  std::vector<ControlPoints> segments;
  // One solve before timing, so that `segments` has its storage (at 10⁶ segments its first touch,
  // 520 MB, would otherwise be timed in the one iteration Google Benchmark runs).
  if (auto z = solveChainJoint(*chain, weights, nullptr)) chain->apply(*z, segments);
  for (auto _ : state) {
    benchmark::DoNotOptimize(weights);
    auto z = solveChainJoint(*chain, weights, nullptr);
    if (!z) {
      state.SkipWithError(z.error().c_str());
      return;
    }
    chain->apply(*z, segments);
    benchmark::DoNotOptimize(segments.data());
    benchmark::ClobberMemory();
  }
  const double segment_count = static_cast<double>(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));  // items = segments
  state.counters["free_points"] = chain->freePointCount();
  // Peak heap of one more solve, into fresh storage: the normal equations, their factor, z and
  // the control points of every segment (std::vector<ControlPoints>, 520 bytes each, what the
  // composite solver returns), per segment.
  std::size_t peak = 0;
  {
    const HeapPeak measuring;
    std::vector<ControlPoints> fresh;
    auto z = solveChainJoint(*chain, weights, nullptr);
    if (z) chain->apply(*z, fresh);
    peak = measuring.bytes();
  }
  state.counters["bytes_per_segment"] = static_cast<double>(peak) / segment_count;
}

void BM_ChainBuild(benchmark::State& state) {
  const Problem problem = zigZagProblem(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto chain = ChainParametrization::build(problem);
    benchmark::DoNotOptimize(chain);
  }
}

void BM_ChainJointBuildAndSolve(benchmark::State& state) {
  warmEnergyMatrixCache();
  const Problem problem = zigZagProblem(static_cast<int>(state.range(0)));
  CompositeWeights weights = benchmarkWeights();
  std::vector<ControlPoints> segments;
  for (auto _ : state) {
    benchmark::DoNotOptimize(weights);
    auto chain = ChainParametrization::build(problem);
    auto z = solveChainJoint(*chain, weights, nullptr);
    chain->apply(*z, segments);
    benchmark::DoNotOptimize(segments.data());
    benchmark::ClobberMemory();
  }
}

void BM_ChainCompositeSolver(benchmark::State& state) {
  warmEnergyMatrixCache();
  const Problem problem = zigZagProblem(static_cast<int>(state.range(0)));
  const auto solver = makeCompositeSolver();
  auto params = resolveParams(solver->parameters(), {{"w1", 0.2}, {"w2", 0.8}});
  if (!params) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  for (auto _ : state) {
    Result result = solver->solve(problem, *params);
    benchmark::DoNotOptimize(result);
  }
  if (!solver->solve(problem, *params).ok()) state.SkipWithError("solve failed");
}

void BM_ChainBandedFactorSolve(benchmark::State& state) {
  warmEnergyMatrixCache();
  const auto chain = ChainParametrization::build(zigZagProblem(static_cast<int>(state.range(0))));
  const ChainNormalEquations equations = assembleChainNormalEquations(*chain, benchmarkWeights());
  FreePoints z;
  for (auto _ : state) {
    const BandedCholesky cholesky = factorBandedCholesky(equations.hessian, 1e-14);
    z = equations.rhs;
    solveBandedCholesky(cholesky, z.data(), 2);
    benchmark::DoNotOptimize(z.data());
    benchmark::ClobberMemory();
  }
}

void BM_ChainEigenSparseFactorSolve(benchmark::State& state) {
  warmEnergyMatrixCache();
  const auto chain = ChainParametrization::build(zigZagProblem(static_cast<int>(state.range(0))));
  const ChainNormalEquations equations = assembleChainNormalEquations(*chain, benchmarkWeights());
  const int m = equations.hessian.size();
  const int band = equations.hessian.bandwidth();
  std::vector<Eigen::Triplet<double>> triplets;
  for (int i = 0; i < m; ++i) {
    for (int j = std::max(0, i - band); j <= i; ++j) {
      triplets.emplace_back(i, j, equations.hessian.lower(i, j));
    }
  }
  Eigen::SparseMatrix<double> lower(m, m);
  lower.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::MatrixXd rhs = equations.rhs;
  Eigen::MatrixXd z;
  for (auto _ : state) {
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
        cholesky(lower);
    z = cholesky.solve(rhs);
    benchmark::DoNotOptimize(z.data());
    benchmark::ClobberMemory();
  }
}

void BM_ChainSequential(benchmark::State& state) {
  warmEnergyMatrixCache();
  const Problem problem = zigZagProblem(static_cast<int>(state.range(0)));
  CompositeWeights weights = benchmarkWeights();
  for (auto _ : state) {
    benchmark::DoNotOptimize(weights);
    auto segments = solveChainSequential(problem, weights, nullptr);
    benchmark::DoNotOptimize(segments);
  }
  if (!solveChainSequential(problem, weights, nullptr).ok()) state.SkipWithError("solve failed");
}

void segmentCounts(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgName("segments");
  for (int segments : {10, 20, 100, 1000}) benchmark->Arg(segments);
}

// The joint solve also at 10⁴ … 10⁶ segments (issue 24: linear cost and memory to a million).
void jointSegmentCounts(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgName("segments");
  for (int segments : {10, 20, 100, 1000, 10000, 100000, 1000000}) benchmark->Arg(segments);
}

BENCHMARK(BM_ChainJointSolve)->Apply(jointSegmentCounts);
BENCHMARK(BM_ChainBuild)->Apply(segmentCounts);
BENCHMARK(BM_ChainJointBuildAndSolve)->Apply(segmentCounts);
BENCHMARK(BM_ChainCompositeSolver)->Apply(segmentCounts);
BENCHMARK(BM_ChainBandedFactorSolve)->Apply(segmentCounts);
BENCHMARK(BM_ChainEigenSparseFactorSolve)->Apply(segmentCounts);
BENCHMARK(BM_ChainSequential)->Apply(segmentCounts);

}  // namespace
}  // namespace smoothbench
