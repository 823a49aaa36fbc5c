// Microbenchmarks of the ph-quintic baseline (issue 3, item 9), through Solver::solve exactly as
// the runner calls it (parameters resolved once, outside the loop):
//  - mode=hermite: closed-form candidates + least bending energy (target ≤ 5 µs),
//  - mode=optimized: NLopt over the end speeds (2D) or speeds and two angles (3D).
// Problems: the poses of data/scenarios/ex-basic-2d-deg6.json and ex-basic-3d-deg7.json, built in
// code (the PH quintic is degree 5 whatever the scenario degree).
// Run: smoothbench_microbench --benchmark_filter=PhQuintic
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

namespace {

Problem basicProblem(int dim) {
  Problem problem;
  problem.dim = dim;
  if (dim == 2) {  // ex-basic-2d-deg6
    problem.name = "ex-basic-2d-deg6";
    problem.degree = 6;
    problem.start.position = Point::Zero(2);
    problem.start.yaw_deg = 0.0;
    problem.start.speed = 12.0;
    problem.goal.position = Point(2);
    problem.goal.position << 10.0, 6.0;
    problem.goal.yaw_deg = 90.0;
    problem.goal.speed = 12.0;
  } else {  // ex-basic-3d-deg7
    problem.name = "ex-basic-3d-deg7";
    problem.degree = 7;
    problem.start.position = Point::Zero(3);
    problem.start.pitch_deg = 10.0;
    problem.goal.position = Point(3);
    problem.goal.position << 20.0, 10.0, 5.0;
    problem.goal.yaw_deg = 90.0;
  }
  return problem;
}

void BM_PhQuintic(benchmark::State& state, const std::string& mode) {
  const int dim = static_cast<int>(state.range(0));
  const auto solver = makePhQuinticSolver();
  const auto params = resolveParams(solver->parameters(), {{"mode", mode}});
  if (!params.ok()) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  Problem problem = basicProblem(dim);
  {
    const Result check = solver->solve(problem, *params);
    if (!check.ok()) {
      state.SkipWithError(check.message.c_str());
      return;
    }
    if (check.summary.evaluations) {
      state.counters["evaluations"] = static_cast<double>(*check.summary.evaluations);
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.start.position.data());
    Result result = solver->solve(problem, *params);
    benchmark::DoNotOptimize(result.status);
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_PhQuintic, hermite, std::string("hermite"))->ArgName("dim")->Arg(2)->Arg(3);
BENCHMARK_CAPTURE(BM_PhQuintic, optimized, std::string("optimized"))
    ->ArgName("dim")
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smoothbench
