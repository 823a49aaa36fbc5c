// The ompl-smoothing baseline on a planned RRT* scene: a collision-free polyline (checked by the
// closed-form clearance of its lines) from the start pose to the goal pose, along the end
// headings, no longer than the polyline it started from (shortcuts and corner cutting only
// shorten), reproducible per seed; an input polyline through an obstacle gives status collision.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/plan/plan_scenario.hpp"
#include "solvers/clearance.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

Problem plannedScene() {
  Problem problem;
  problem.name = "ompl-smoothing-scene";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = point(0.5, 0.5);
  problem.start.yaw_deg = 0;
  problem.goal.position = point(9.5, 9.5);
  problem.goal.yaw_deg = 90;
  problem.obstacles = {Obstacle{point(3, 3), 1.2}, Obstacle{point(6, 6.5), 1.5},
                       Obstacle{point(7.5, 2.5), 1.0}};
  PlanRequest plan;
  plan.bounds_min = point(0, 0);
  plan.bounds_max = point(10, 10);
  plan.seed = 5;
  plan.iterations = 1500;
  plan.range = 1.0;
  plan.margin = 0.2;
  problem.plan = plan;
  planScenario(problem);
  return problem;
}

double polylineLength(const std::vector<Point>& vertices) {
  double length = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i)
    length += (vertices[i] - vertices[i - 1]).norm();
  return length;
}

Result solve(const Problem& problem, const ParamSettings& settings = {}) {
  const Solver& solver = *builtinSolvers().find("ompl-smoothing");
  return solver.solve(problem, *resolveParams(solver.parameters(), settings));
}

TEST(OmplSmoothing, CollisionFreeShorterPolylineMeetingThePoses) {
  const Problem problem = plannedScene();
  ASSERT_GE(problem.waypoints.size(), 3u);
  const Result result = solve(problem);
  ASSERT_TRUE(result.ok()) << result.message;
  for (const Segment& segment : result.path.segments) {
    ASSERT_TRUE(std::holds_alternative<LineSegment>(segment));
  }
  EXPECT_GT(pathClearance(result.path, problem.obstacles).clearance, 0.0);
  EXPECT_EQ(pathStartPoint(result.path), problem.start.position);
  EXPECT_EQ(pathEndPoint(result.path), problem.goal.position);
  EXPECT_LE((pathStartTangent(result.path) - point(1, 0)).norm(), 1e-12);
  EXPECT_LE((pathEndTangent(result.path) - point(0, 1)).norm(), 1e-12);
  // The input: start, the stub end along the heading (0.1 of the first leg), the waypoints, the
  // stub end before the goal, the goal.
  std::vector<Point> input{problem.start.position};
  const double first_leg = (problem.waypoints.front().position - problem.start.position).norm();
  const double last_leg = (problem.goal.position - problem.waypoints.back().position).norm();
  input.push_back(problem.start.position + 0.1 * first_leg * point(1, 0));
  for (const Waypoint& w : problem.waypoints) input.push_back(w.position);
  input.push_back(problem.goal.position - 0.1 * last_leg * point(0, 1));
  input.push_back(problem.goal.position);
  double length = 0.0;
  for (const Segment& segment : result.path.segments) length += segmentLength(segment);
  EXPECT_LE(length, polylineLength(input) + 1e-9);
  // Reproducible per seed.
  const Result again = solve(problem);
  ASSERT_EQ(again.path.segments.size(), result.path.segments.size());
  for (std::size_t i = 0; i < result.path.segments.size(); ++i) {
    EXPECT_EQ(std::get<LineSegment>(again.path.segments[i]).end,
              std::get<LineSegment>(result.path.segments[i]).end);
  }
}

TEST(OmplSmoothing, InputThroughAnObstacleIsACollision) {
  Problem problem;
  problem.name = "through";
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(0, 0);
  problem.goal.position = point(10, 0);
  problem.obstacles = {Obstacle{point(5, 0.2), 1.0}};
  const Result result = solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kCollision);
  EXPECT_NE(result.message.find("obstacles[0]"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace smoothbench
