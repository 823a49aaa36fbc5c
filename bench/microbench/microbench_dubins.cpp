// Microbenchmarks of the dubins baseline (issue 24: ≤ 0.5× OMPL's BM_OmplDubinsRandom2D in the same
// run), through Solver::solve exactly
// as the runner calls it (parameters resolved once, outside the loop), which includes building the
// path (arcs and lines) and the diagnostics: on 256 random planar pose pairs taken in turn, on
// ex-basic-2d-deg6 and on ex-basic-3d-deg7 (Dubins airplane, end_pitch=path since its end pitches
// differ), and on ex-basic-3d-deg7 with the goal raised into the medium-altitude case
// (L_req = L_d + πρ: the intermediate-arc search) and the high-altitude case (L_req = L_d + 5πρ:
// two helix turns). Microbenchmarks see only the solvers' public interface
// (baselines/builtin_solvers.hpp).
// Problems are built in code with the scenario files' values.
// Run: smoothbench_microbench --benchmark_filter=Dubins
#include <benchmark/benchmark.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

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

// 256 random planar pose pairs (every word occurs), radius 1.5: the inputs of both
// BM_DubinsSolveRandom2D and BM_OmplDubinsRandom2D.
std::vector<Problem> randomPlanarProblems() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-180.0, 180.0);
  std::vector<Problem> problems(256);
  for (auto& problem : problems) {
    problem.dim = 2;
    problem.start.position = point({coordinate(rng), coordinate(rng)});
    problem.start.yaw_deg = heading(rng);
    problem.goal.position = point({coordinate(rng), coordinate(rng)});
    problem.goal.yaw_deg = heading(rng);
    problem.turning_radius = 1.5;
  }
  return problems;
}

// Solver::solve on the random planar pose pairs taken in turn.
void BM_DubinsSolveRandom2D(benchmark::State& state) {
  const auto solver = makeDubinsSolver();
  const std::vector<Problem> problems = randomPlanarProblems();
  const auto params = resolveParams(solver->parameters(), solver->scenarioSettings(problems[0])[0]);
  if (!params.ok()) {
    state.SkipWithError(params.error().c_str());
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    Result result = solver->solve(problems[i++ & 255u], *params);
    benchmark::DoNotOptimize(result.path.segments.data());
    benchmark::ClobberMemory();
  }
}

// OMPL's path computation, ompl::base::DubinsStateSpace::dubins (the six words, the shortest
// kept), on the same pose pairs in the same order: the states are allocated and set outside the
// loop, the yaw converted as our solver does (degrees · π/180).
void BM_OmplDubinsRandom2D(benchmark::State& state) {
  const std::vector<Problem> problems = randomPlanarProblems();
  const ompl::base::DubinsStateSpace space(problems[0].turning_radius);
  std::vector<ompl::base::State*> starts, goals;
  const auto make = [&](const Pose& pose) {
    ompl::base::State* s = space.allocState();
    auto* se2 = s->as<ompl::base::SE2StateSpace::StateType>();
    se2->setXY(pose.position(0), pose.position(1));
    se2->setYaw(pose.yaw_deg * (std::numbers::pi / 180.0));
    return s;
  };
  for (const Problem& problem : problems) {
    starts.push_back(make(problem.start));
    goals.push_back(make(problem.goal));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 255u;
    const ompl::base::DubinsStateSpace::DubinsPath path = space.dubins(starts[k], goals[k]);
    benchmark::DoNotOptimize(path.length());
    benchmark::ClobberMemory();
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    space.freeState(starts[k]);
    space.freeState(goals[k]);
  }
}

// ex-basic-3d-deg7 with the goal height set so that L_req = |Δz| / tan γ̄ = L_d + extra·2πρ, L_d
// the planar Dubins length (from the planar solve, through the public interface).
Problem raisedProblem(double extra_turns) {
  Problem problem = basicProblem(3);
  Problem planar = problem;
  planar.dim = 2;
  planar.start.position = problem.start.position.head(2);
  planar.goal.position = problem.goal.position.head(2);
  planar.start.pitch_deg = planar.goal.pitch_deg = 0.0;
  const auto solver = makeDubinsSolver();
  const auto params = resolveParams(solver->parameters(), solver->scenarioSettings(planar).front());
  double planar_length = 0.0;
  if (params.ok()) {
    for (const Segment& segment : solver->solve(planar, *params).path.segments) {
      planar_length += segmentLength(segment);
    }
  }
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

BENCHMARK(BM_DubinsSolveRandom2D);
BENCHMARK(BM_OmplDubinsRandom2D);
BENCHMARK(BM_DubinsSolveBasic2D);
BENCHMARK(BM_DubinsSolveBasic3D);
BENCHMARK(BM_DubinsSolveMedium3D);
BENCHMARK(BM_DubinsSolveHigh3D);

}  // namespace
}  // namespace smoothbench
