// Microbenchmarks of the exact geometry: max curvature + arc length of one degree-6 curve (target
// ≤ 20 µs together), full path metrics (issue 24: BM_ComputeMetricsDegree6Path/2 ≤ 55× the cold
// composite solve BM_CompositeCold/n:6/dim:2 of the same run), and the fixed-rule bending energy
// with its gradient.
#include <benchmark/benchmark.h>

#include "bench/measure/metrics.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"

namespace smoothbench {
namespace {

ControlPoints degree6Points(int dim) {
  ControlPoints p(7, dim);
  if (dim == 2) {
    p << 0, 0, 1, 0.2, 2, 1.1, 3, 1.4, 4, 0.6, 5, -0.3, 6, 0;
  } else {
    p << 0, 0, 0, 1, 0.2, 0.3, 2, 1.1, 0.9, 3, 1.4, 1.2, 4, 0.6, 0.8, 5, -0.3, 0.4, 6, 0, 0;
  }
  return p;
}

void BM_MaxCurvaturePlusLength(benchmark::State& state) {
  const BezierCurve curve(degree6Points(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    benchmark::DoNotOptimize(maxCurvature(curve));
    benchmark::DoNotOptimize(arcLength(curve));
  }
}
BENCHMARK(BM_MaxCurvaturePlusLength)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_MaxCurvature(benchmark::State& state) {
  const BezierCurve curve(degree6Points(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(maxCurvature(curve));
}
BENCHMARK(BM_MaxCurvature)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_ArcLength(benchmark::State& state) {
  const BezierCurve curve(degree6Points(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(arcLength(curve));
}
BENCHMARK(BM_ArcLength)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_ComputeMetricsDegree6Path(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const ControlPoints p = degree6Points(dim);
  Path path;
  path.dim = dim;
  path.segments.push_back(BezierSegment{BezierCurve(p)});
  Problem problem;
  problem.dim = dim;
  problem.start.position = p.row(0).transpose();
  problem.goal.position = p.row(6).transpose();
  for (auto _ : state) benchmark::DoNotOptimize(computeMetrics(path, problem));
}
BENCHMARK(BM_ComputeMetricsDegree6Path)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_BendingEnergyFixedWithGradient(benchmark::State& state) {
  const ControlPoints p = degree6Points(static_cast<int>(state.range(0)));
  const QuadratureRule& rule = gaussLegendreRule(20, 4);
  ControlPoints gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bendingEnergyFixed(p, rule, &gradient));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BendingEnergyFixedWithGradient)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_ArcLengthFixedWithGradient(benchmark::State& state) {
  const ControlPoints p = degree6Points(static_cast<int>(state.range(0)));
  const QuadratureRule& rule = gaussLegendreRule(20, 4);
  ControlPoints gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arcLengthFixed(p, rule, &gradient));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ArcLengthFixedWithGradient)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smoothbench
