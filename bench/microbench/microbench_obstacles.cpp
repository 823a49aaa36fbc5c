// Microbenchmarks of obstacles (issue 8): clearance and the composite solve with avoidance.
// The scene: 2D, degree 8, w1 = 0.2, w2 = 0.8, a zig-zag chain through W waypoints (W + 1
// segments), and 10 circles of radius 0.6 beside every other segment, 0.3 m off its middle point
// (alternating sides), so the avoidance check passes without a split. Every circle is equally
// close to the path: the worst case for pruning (each circle needs one root-found pair).
//  - BM_ObstacleClearance: pathClearance of the solved 20-segment chain (W = 19) against the 10
//    circles (the harness's metric and the solver's check).
//  - BM_ObstacleClearanceEveryPair: the same minimum without pruning, closestPointOnSegment on
//    all 200 segment–circle pairs (what the pruning saves).
//  - BM_ObstacleCompositeSolve: Solver::solve of "composite" through W = 20 waypoints among the
//    obstacles, avoid=split (the solve plus the check, no split needed: the "≤ 100 µs"
//    smoothing case).
//  - BM_ObstacleCompositeSolveAvoidOff: the same solve with avoid=off (the check's overhead is
//    the difference).
// Run: smoothbench_microbench --benchmark_filter=Obstacle
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "solvers/clearance.hpp"
#include "solvers/composite_solver.hpp"
#include "solvers/energy_matrices.hpp"

namespace smoothbench {
namespace {

constexpr int kDegree = 8;
constexpr int kClearanceWaypoints = 19;  // 20 segments
constexpr int kSolveWaypoints = 20;
constexpr int kObstacles = 10;
constexpr double kRadius = 0.6;
constexpr double kOffset = 0.3;  // gap between the circle and the segment's middle point

Point planar(double x, double y) {
  Point p(2);
  p << x, y;
  return p;
}

Problem zigZagProblem(int waypoints) {
  Problem problem;
  problem.name = "microbench-obstacles";
  problem.dim = 2;
  problem.degree = kDegree;
  problem.start.position = planar(0.0, 0.0);
  problem.start.yaw_deg = 20.0;
  for (int j = 1; j <= waypoints; ++j) {
    Waypoint waypoint;
    waypoint.position = planar(4.0 * j, 3.0 * std::sin(1.3 * j) + 0.5 * std::cos(2.7 * j));
    problem.waypoints.push_back(waypoint);
  }
  problem.goal.position = planar(4.0 * (waypoints + 1), 0.0);
  problem.goal.yaw_deg = -10.0;
  return problem;
}

ParamValues benchmarkParams(const Solver& solver, const char* avoid) {
  auto params =
      resolveParams(solver.parameters(), {{"w1", 0.2}, {"w2", 0.8}, {"avoid", std::string(avoid)}});
  return params ? *params : ParamValues();
}

// The zig-zag problem with circles beside its plain path, and that path.
struct Scene {
  Problem problem;
  Path path;
};

Scene makeScene(int waypoints) {
  Scene scene{zigZagProblem(waypoints), {}};
  const auto solver = makeCompositeSolver();
  const Result plain = solver->solve(scene.problem, benchmarkParams(*solver, "off"));
  scene.path = plain.path;
  for (int k = 0; k < kObstacles && plain.ok(); ++k) {
    const Segment& segment = scene.path.segments[static_cast<size_t>(2 * k + 1)];
    const Point middle = segmentPoint(segment, 0.5);
    const Point tangent = segmentUnitTangent(segment, 0.5);
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    const Point normal = side * planar(-tangent[1], tangent[0]);
    scene.problem.obstacles.push_back({middle + (kRadius + kOffset) * normal, kRadius});
  }
  return scene;
}

void BM_ObstacleClearance(benchmark::State& state) {
  const Scene scene = makeScene(kClearanceWaypoints);
  for (auto _ : state) {
    PathClearance clearance = pathClearance(scene.path, scene.problem.obstacles);
    benchmark::DoNotOptimize(clearance);
  }
  const PathClearance clearance = pathClearance(scene.path, scene.problem.obstacles);
  if (!(clearance.clearance > 0.05)) state.SkipWithError("the scene collides");
  state.counters["clearance_m"] = clearance.clearance;
}

void BM_ObstacleClearanceEveryPair(benchmark::State& state) {
  const Scene scene = makeScene(kClearanceWaypoints);
  for (auto _ : state) {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& segment : scene.path.segments) {
      for (const Obstacle& obstacle : scene.problem.obstacles) {
        best = std::min(best,
                        closestPointOnSegment(segment, obstacle.center).distance - obstacle.radius);
      }
    }
    benchmark::DoNotOptimize(best);
  }
}

void runCompositeSolve(benchmark::State& state, const char* avoid) {
  benchmark::DoNotOptimize(energyMatrix(kDegree, 1)(0, 0));  // warm the matrix cache
  const Scene scene = makeScene(kSolveWaypoints);
  const auto solver = makeCompositeSolver();
  const ParamValues params = benchmarkParams(*solver, avoid);
  for (auto _ : state) {
    Result result = solver->solve(scene.problem, params);
    benchmark::DoNotOptimize(result);
  }
  const Result result = solver->solve(scene.problem, params);
  if (!result.ok()) {
    state.SkipWithError(result.message.c_str());
    return;
  }
  if (result.path.segments.size() != static_cast<size_t>(kSolveWaypoints + 1)) {
    state.SkipWithError("a split was needed: the benchmark measures the check only");
  }
}

void BM_ObstacleCompositeSolve(benchmark::State& state) {
  runCompositeSolve(state, "split");
}

void BM_ObstacleCompositeSolveAvoidOff(benchmark::State& state) {
  runCompositeSolve(state, "off");
}

BENCHMARK(BM_ObstacleClearance);
BENCHMARK(BM_ObstacleClearanceEveryPair);
BENCHMARK(BM_ObstacleCompositeSolve);
BENCHMARK(BM_ObstacleCompositeSolveAvoidOff);

}  // namespace
}  // namespace smoothbench
