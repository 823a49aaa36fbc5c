// Microbenchmarks of the dubins baseline (issue 3, item 9; target ≤ 2 µs per query):
//  - the bare planar geometry (all six words, the shortest picked), on the poses of
//    data/scenarios/ex-basic-2d-deg6.json and on 256 random pose pairs taken in turn,
//  - Solver::solve exactly as the runner calls it (parameters resolved once, outside the loop),
//    which adds the path (arcs and lines) and the diagnostics text, on ex-basic-2d-deg6 and on
//    ex-basic-3d-deg7 (low-altitude Dubins airplane, end_pitch=path since its end pitches differ),
//    and on ex-basic-3d-deg7 with the goal raised into the medium-altitude case (L_req = L_d + πρ:
//    the intermediate-arc search) and the high-altitude case (L_req = L_d + 5πρ: two helix turns).
// Problems are built in code with the scenario files' values.
// Run: smoothbench_microbench --benchmark_filter=Dubins
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "baselines/dubins_geometry.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makeDubinsSolver();  // baselines/dubins.cpp

namespace {

Point point(std::initializer_list<double> values) {
  Point p(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double v : values) p(i++) = v;
  return p;
}

Problem basicProblem(int dim) {
  Problem problem;
  problem.dim = dim;
  if (dim == 2) {  // ex-basic-2d-deg6
    problem.name = "ex-basic-2d-deg6";
    problem.start.position = point({0.0, 0.0});
    problem.goal.position = point({10.0, 6.0});
    problem.goal.yaw_deg = 90.0;
    problem.turning_radius = 2.0;
  } else {  // ex-basic-3d-deg7
    problem.name = "ex-basic-3d-deg7";
    problem.start.position = point({0.0, 0.0, 0.0});
    problem.start.pitch_deg = 10.0;
    problem.goal.position = point({20.0, 10.0, 5.0});
    problem.goal.yaw_deg = 90.0;
    problem.turning_radius = 3.0;
    problem.max_climb_deg = 20.0;
  }
  return problem;
}

void BM_DubinsGeometryBasic2D(benchmark::State& state) {
  PlanarPose start{0.0, 0.0, 0.0};
  PlanarPose goal{10.0, 6.0, std::numbers::pi / 2};
  double radius = 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(start);
    benchmark::DoNotOptimize(goal);
    benchmark::DoNotOptimize(radius);
    const DubinsPath2D path = shortestDubinsPath(start, goal, radius);
    benchmark::DoNotOptimize(path.length);
  }
}

void BM_DubinsGeometryRandom(benchmark::State& state) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  struct Query {
    PlanarPose start, goal;
  };
  std::vector<Query> queries(256);
  for (auto& q : queries) {
    q.start = {coordinate(rng), coordinate(rng), heading(rng)};
    q.goal = {coordinate(rng), coordinate(rng), heading(rng)};
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& q = queries[i++ & 255u];
    const DubinsPath2D path = shortestDubinsPath(q.start, q.goal, 1.5);
    benchmark::DoNotOptimize(path.length);
  }
}

// ex-basic-3d-deg7 with the goal height set so that L_req = |Δz| / tan γ̄ = L_d + extra·2πρ.
Problem raisedProblem(double extra_turns) {
  Problem problem = basicProblem(3);
  const Point& a = problem.start.position;
  const Point& b = problem.goal.position;
  const double planar_length =
      shortestDubinsPath({a(0), a(1), problem.start.yaw_deg * std::numbers::pi / 180},
                         {b(0), b(1), problem.goal.yaw_deg * std::numbers::pi / 180},
                         problem.turning_radius)
          .length;
  const double required =
      planar_length + extra_turns * 2 * std::numbers::pi * problem.turning_radius;
  problem.goal.position(2) = required * std::tan(problem.max_climb_deg * std::numbers::pi / 180);
  return problem;
}

void solveBenchmark(benchmark::State& state, int dim, double extra_turns = 0.0) {
  const auto solver = makeDubinsSolver();
  const Problem problem = extra_turns > 0.0 ? raisedProblem(extra_turns) : basicProblem(dim);
  ParamSettings settings = solver->scenarioSettings(problem).front();
  if (dim == 3) settings["end_pitch"] = std::string("path");
  const auto params = resolveParams(solver->parameters(), settings);
  if (!params.ok()) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  const Result check = solver->solve(problem, *params);
  if (!check.ok()) {
    state.SkipWithError(check.message.c_str());
    return;
  }
  for (auto _ : state) {
    Result result = solver->solve(problem, *params);
    benchmark::DoNotOptimize(result.path.segments.data());
    benchmark::ClobberMemory();
  }
}

void BM_DubinsSolveBasic2D(benchmark::State& state) {
  solveBenchmark(state, 2);
}
void BM_DubinsSolveBasic3D(benchmark::State& state) {
  solveBenchmark(state, 3);
}
void BM_DubinsSolveMedium3D(benchmark::State& state) {
  solveBenchmark(state, 3, 0.5);
}
void BM_DubinsSolveHigh3D(benchmark::State& state) {
  solveBenchmark(state, 3, 2.5);
}

BENCHMARK(BM_DubinsGeometryBasic2D);
BENCHMARK(BM_DubinsGeometryRandom);
BENCHMARK(BM_DubinsSolveBasic2D);
BENCHMARK(BM_DubinsSolveBasic3D);
BENCHMARK(BM_DubinsSolveMedium3D);
BENCHMARK(BM_DubinsSolveHigh3D);

}  // namespace
}  // namespace smoothbench
