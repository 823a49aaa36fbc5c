// Every registered solver either follows a problem's waypoints or says it does not (status
// unsupported): none may return a path that skips them.
#include <gtest/gtest.h>

#include "baselines/builtin_solvers.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

TEST(WaypointSupport, EverySolverFollowsWaypointsOrAnswersUnsupported) {
  Problem problem;
  problem.name = "waypoints";
  problem.dim = 2;
  problem.degree = 6;
  problem.start = Pose{point(0, 0), 0.0, 0.0, std::nullopt};
  problem.waypoints = {Waypoint{point(4, 3), std::nullopt, std::nullopt},
                       Waypoint{point(8, -1), Heading{0.0, 0.0}, std::nullopt}};
  problem.goal = Pose{point(12, 0), 0.0, 0.0, std::nullopt};
  for (const Solver* solver : builtinSolvers().all()) {
    SCOPED_TRACE(std::string(solver->name()));
    const auto settings = solver->scenarioSettings(problem);
    auto params = resolveParams(solver->parameters(), settings.front());
    ASSERT_TRUE(params.ok()) << params.error();
    const Result result = solver->solve(problem, *params);
    if (result.status == SolveStatus::kUnsupported) {
      EXPECT_NE(result.message.find("waypoints"), std::string::npos) << result.message;
      continue;
    }
    ASSERT_TRUE(result.ok()) << result.message;
    // The path passes through every waypoint, in order, at a segment boundary.
    size_t next = 0;
    for (size_t s = 0; s + 1 < result.path.segments.size() && next < problem.waypoints.size();
         ++s) {
      const Point end = segmentPoint(result.path.segments[s], 1.0);
      if ((end - problem.waypoints[next].position).norm() <= 1e-9) ++next;
    }
    EXPECT_EQ(next, problem.waypoints.size());
  }
}

}  // namespace
}  // namespace smoothbench
