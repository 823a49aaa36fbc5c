// A free consistency check between solvers: any planar curve whose curvature never exceeds κ*
// is at least as long as the Dubins path between the same poses with radius ρ = 1/κ*
// (Dubins 1957). Run over every registered curve solver, so new baselines are checked too.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/measure/metrics.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

std::vector<Problem> planarProblems() {
  std::vector<Problem> problems;
  const struct {
    double gx, gy, start_yaw, goal_yaw;
    int degree;
  } cases[] = {{5, 3, 0, 60, 6},    {6, 2, 0, 0, 7},     {0, 4, 0, 180, 8},
               {4, -3, 30, -80, 6}, {7, 1, -20, 45, 10}, {3, 3, 90, 0, 5}};
  int index = 0;
  for (const auto& c : cases) {
    Problem problem;
    problem.name = "dubins-optimality-" + std::to_string(index++);
    problem.dim = 2;
    problem.degree = c.degree;
    problem.start.position = point(0, 0);
    problem.start.yaw_deg = c.start_yaw;
    problem.goal.position = point(c.gx, c.gy);
    problem.goal.yaw_deg = c.goal_yaw;
    problem.weights = {{1.0, 0.0}, {0.5, 0.5}, {0.0, 1.0}};
    problems.push_back(problem);
  }
  return problems;
}

Result solveWith(const Solver& solver, const Problem& problem, const ParamSettings& settings) {
  auto params = resolveParams(solver.parameters(), settings);
  if (!params.ok()) return Result::failure(SolveStatus::kInvalidInput, params.error());
  return solver.solve(problem, *params);
}

TEST(DubinsOptimality, EveryCurveIsAtLeastAsLongAsDubinsAtItsPeakCurvature) {
  const Solver* dubins = builtinSolvers().find("dubins");
  ASSERT_NE(dubins, nullptr);
  int compared = 0;
  for (const Solver* solver : builtinSolvers().all()) {
    if (solver == dubins) continue;
    for (const Problem& problem : planarProblems()) {
      for (const ParamSettings& settings : solver->scenarioSettings(problem)) {
        SCOPED_TRACE(std::string(solver->name()) + " " + problem.name + " " +
                     formatParams(settings));
        const Result curve = solveWith(*solver, problem, settings);
        if (!curve.ok()) continue;
        const PathMetrics metrics = computeMetrics(curve.path, problem);
        // The bound holds for G1 curves; a polyline's kinks have unbounded curvature (its
        // max_curvature, 0 on the segments, does not bound it).
        if (metrics.max_tangent_jump_deg > 1e-6) continue;
        ASSERT_GT(metrics.max_curvature, 0.0);
        ParamSettings dubins_settings = dubins->scenarioSettings(problem).front();
        dubins_settings["radius"] = 1.0 / metrics.max_curvature;
        const Result shortest = solveWith(*dubins, problem, dubins_settings);
        ASSERT_TRUE(shortest.ok()) << shortest.message;
        const double dubins_length = computeMetrics(shortest.path, problem).length;
        EXPECT_GE(metrics.length, dubins_length * (1.0 - 1e-9));
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 12) << "too few solver results to compare";
}

}  // namespace
}  // namespace smoothbench
