// Microbenchmarks of RRT* smoothing (issue 8, item 6): a 2D scene of 10 circles (those of
// data/scenarios/paper-fig13.json) planned by the harness's RRT* front end (bench/plan) into a
// polyline with 20 interior vertices (the first seed from 1 up that gives exactly 20 and a
// composite path that needs no split), then smoothed through those 20 waypoints:
//  - BM_RrtSmoothComposite: Solver::solve of "composite", degree 8, w = (0, 1), avoid=split: the
//    joint solve plus the avoidance check (no split needed), the "≤ 100 µs" case (the
//    paper: 1.53 s and 1.77 s in Matlab for its Fig. 14).
//  - BM_RrtSmoothCubicSpline, BM_RrtSmoothOmpl: the two peer smoothers on the same waypoints.
//  - BM_RrtPlan: the planning itself (2000 iterations), for scale.
// Run: smoothbench_microbench --benchmark_filter=Rrt
#include <benchmark/benchmark.h>

#include <optional>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/plan/plan_scenario.hpp"
#include "solvers/clearance.hpp"

namespace smoothbench {
namespace {

constexpr int kWaypoints = 20;

Point planar(double x, double y) {
  Point p(2);
  p << x, y;
  return p;
}

Problem sceneProblem(std::uint32_t seed) {
  Problem problem;
  problem.name = "microbench-rrt";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = planar(1, 1);
  problem.start.yaw_deg = 45;
  problem.goal.position = planar(19, 19);
  problem.goal.yaw_deg = 45;
  const double circles[10][3] = {{4, 3, 1.5},   {9, 2, 1.2},   {14, 4, 1.6}, {3, 9, 1.4},
                                 {8, 8, 1.8},   {13, 10, 1.3}, {17, 8, 1.2}, {5, 15, 1.6},
                                 {10, 14, 1.4}, {15, 16, 1.5}};
  for (const auto& c : circles) problem.obstacles.push_back(Obstacle{planar(c[0], c[1]), c[2]});
  PlanRequest plan;
  plan.bounds_min = planar(0, 0);
  plan.bounds_max = planar(20, 20);
  plan.seed = seed;
  plan.iterations = 2000;
  plan.range = 1.6;
  plan.margin = 0.4;
  problem.plan = plan;
  return problem;
}

ParamValues compositeParams(const Solver& solver) {
  auto params = resolveParams(solver.parameters(), {{"w1", 0.0}, {"w2", 1.0}});
  return params ? *params : ParamValues();
}

// The planned scene, found once.
const std::optional<Problem>& plannedScene() {
  static const std::optional<Problem> scene = []() -> std::optional<Problem> {
    const Solver& composite = *builtinSolvers().find("composite");
    for (std::uint32_t seed = 1; seed <= 50; ++seed) {
      Problem problem = sceneProblem(seed);
      const auto outcome = planScenario(problem);
      if (!outcome || !outcome->ok() || problem.waypoints.size() != kWaypoints) continue;
      const Result result = composite.solve(problem, compositeParams(composite));
      if (result.ok() && result.path.segments.size() == kWaypoints + 1) return problem;
    }
    return std::nullopt;
  }();
  return scene;
}

void smooth(benchmark::State& state, const char* solver_name) {
  const auto& scene = plannedScene();
  if (!scene) {
    state.SkipWithError("no seed gave a 20-waypoint plan that needs no split");
    return;
  }
  const Solver& solver = *builtinSolvers().find(solver_name);
  const ParamValues params = std::string(solver_name) == "composite"
                                 ? compositeParams(solver)
                                 : *resolveParams(solver.parameters(), {});
  const Result check = solver.solve(*scene, params);
  if (!check.ok()) {
    state.SkipWithError(("the solve failed: " + check.message).c_str());
    return;
  }
  for (auto _ : state) {
    Result result = solver.solve(*scene, params);
    benchmark::DoNotOptimize(result);
  }
  state.counters["waypoints"] = static_cast<double>(scene->waypoints.size());
  state.counters["obstacles"] = static_cast<double>(scene->obstacles.size());
  state.counters["segments"] = static_cast<double>(check.path.segments.size());
  state.counters["clearance_m"] = pathClearance(check.path, scene->obstacles).clearance;
}

void BM_RrtSmoothComposite(benchmark::State& state) {
  smooth(state, "composite");
}
BENCHMARK(BM_RrtSmoothComposite)->Unit(benchmark::kMicrosecond);

void BM_RrtSmoothCubicSpline(benchmark::State& state) {
  smooth(state, "cubic-spline");
}
BENCHMARK(BM_RrtSmoothCubicSpline)->Unit(benchmark::kMicrosecond);

void BM_RrtSmoothOmpl(benchmark::State& state) {
  smooth(state, "ompl-smoothing");
}
BENCHMARK(BM_RrtSmoothOmpl)->Unit(benchmark::kMicrosecond);

void BM_RrtPlan(benchmark::State& state) {
  const auto& scene = plannedScene();
  if (!scene) {
    state.SkipWithError("no seed gave a 20-waypoint plan that needs no split");
    return;
  }
  for (auto _ : state) {
    Problem problem = *scene;
    auto outcome = planScenario(problem);
    benchmark::DoNotOptimize(outcome);
  }
}
BENCHMARK(BM_RrtPlan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace smoothbench
