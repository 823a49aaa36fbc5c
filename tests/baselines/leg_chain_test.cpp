// Dubins and PH quintics through waypoints, leg by leg (baselines/leg_chain.hpp): every waypoint
// met at a segment boundary with the tangent its pose asks for (given heading, or the bisector of
// the adjacent legs), the chain's length the sum of independently computed leg lengths, G1 at
// the joins, and a failing leg named in the message.
#include "baselines/leg_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "baselines/builtin_solvers.hpp"
#include "baselines/dubins_geometry.hpp"
#include "bench/measure/metrics.hpp"
#include "solvers/solver_registry.hpp"
#include "support/conformance_checks.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;
constexpr double kDeg = std::numbers::pi / 180.0;

Problem threeLegProblem(int dim) {
  Problem problem;
  problem.name = "three-legs";
  problem.dim = dim;
  problem.degree = 6;
  problem.turning_radius = 1.0;
  if (dim == 2) {
    problem.start = Pose{point(0, 0), 0.0, 0.0, std::nullopt};
    problem.waypoints = {Waypoint{point(5, 3), std::nullopt, std::nullopt},
                         Waypoint{point(9, -1), Heading{-30.0, 0.0}, std::nullopt}};
    problem.goal = Pose{point(14, 0), 20.0, 0.0, std::nullopt};
  } else {
    problem.start = Pose{point(0, 0, 0), 0.0, 0.0, std::nullopt};
    problem.waypoints = {Waypoint{point(5, 3, 1), std::nullopt, std::nullopt},
                         Waypoint{point(9, -1, 1.5), Heading{-30.0, 0.0}, std::nullopt}};
    problem.goal = Pose{point(14, 0, 1), 20.0, 0.0, std::nullopt};
  }
  return problem;
}

// The tangent the chain must have at waypoint i.
Point expectedTangent(const Problem& problem, int i) {
  return waypointTangent(problem, i).value();
}

void expectThroughWaypointsWithTangents(const Problem& problem, const Result& result) {
  ASSERT_TRUE(result.ok()) << result.message;
  std::size_t next = 0;
  for (std::size_t s = 0; s + 1 < result.path.segments.size(); ++s) {
    const Point end = segmentPoint(result.path.segments[s], 1.0);
    if (next < problem.waypoints.size() &&
        (end - problem.waypoints[next].position).norm() <= 1e-9) {
      const Point in = segmentUnitTangent(result.path.segments[s], 1.0);
      const Point out = segmentUnitTangent(result.path.segments[s + 1], 0.0);
      const Point want = expectedTangent(problem, static_cast<int>(next));
      if (problem.dim == 2) {
        EXPECT_LE(testing::angleBetweenRad(in, want), 1e-9) << "waypoint " << next;
        EXPECT_LE(testing::angleBetweenRad(out, want), 1e-9) << "waypoint " << next;
      } else {  // the Dubins airplane keeps the yaw; its pitch is each leg's climb angle
        const auto yaw = [](const Point& t) { return std::atan2(t(1), t(0)); };
        EXPECT_NEAR(yaw(in), yaw(want), 1e-9) << "waypoint " << next;
        EXPECT_NEAR(yaw(out), yaw(want), 1e-9) << "waypoint " << next;
      }
      ++next;
    }
  }
  EXPECT_EQ(next, problem.waypoints.size());
  EXPECT_EQ(std::get<std::int64_t>(*result.diagnostics.find("legs")),
            static_cast<std::int64_t>(problem.waypoints.size() + 1));
}

TEST(LegChain, LegsUseGivenHeadingsBisectorsAndWaypointSpeeds) {
  const Problem problem = threeLegProblem(2);
  const auto legs = legProblems(problem).value();
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_EQ(legs[0].start.position, problem.start.position);
  EXPECT_EQ(legs[2].goal.position, problem.goal.position);
  // Waypoint 0 is free: the bisector of (5,3) and (4,-4) directions.
  const Point e_in = point(5, 3).normalized(), e_out = point(4, -4).normalized();
  const Point bisector = (e_in + e_out).normalized();
  EXPECT_NEAR(legs[0].goal.yaw_deg, std::atan2(bisector(1), bisector(0)) / kDeg, 1e-12);
  EXPECT_EQ(legs[1].start.yaw_deg, legs[0].goal.yaw_deg);
  EXPECT_EQ(legs[1].goal.yaw_deg, -30.0);  // given
  EXPECT_NEAR(*legs[0].goal.speed, 0.5 * (std::sqrt(34.0) + std::sqrt(32.0)), 1e-12);
  for (const auto& leg : legs) EXPECT_TRUE(leg.waypoints.empty());
}

TEST(LegChain, DubinsChainIsTheSumOfItsLegs) {
  const Problem problem = threeLegProblem(2);
  const Result result = testing::solveWith(testing::builtinSolver("dubins"), problem);
  expectThroughWaypointsWithTangents(problem, result);
  double expected = 0.0;
  const std::vector<Problem> legs = legProblems(problem).value();
  for (const Problem& leg : legs) {
    const Point& a = leg.start.position;
    const Point& b = leg.goal.position;
    expected += shortestDubinsPath({a(0), a(1), leg.start.yaw_deg * kDeg},
                                   {b(0), b(1), leg.goal.yaw_deg * kDeg}, problem.turning_radius)
                    .length;
  }
  const PathMetrics metrics = computeMetrics(result.path, problem);
  EXPECT_NEAR(metrics.length, expected, 1e-9 * expected);
  EXPECT_NEAR(result.summary.objective.value_or(0.0), metrics.length, 1e-9 * expected)
      << "objective: the summed leg lengths";
  EXPECT_LT(metrics.max_join_gap, 1e-9);
  EXPECT_LT(metrics.max_tangent_jump_deg, 1e-7);
}

TEST(LegChain, DubinsAirplaneChainCarriesTheDeclaredEndPitches) {
  const Problem problem = threeLegProblem(3);
  const Solver& dubins = testing::builtinSolver("dubins");
  const Result result =
      testing::solveWith(dubins, problem, dubins.scenarioSettings(problem).front());
  expectThroughWaypointsWithTangents(problem, result);
  testing::expectPosesMetAndFiniteMetrics(problem, result);
  EXPECT_NE(result.diagnostics.find("goal_pitch_error_deg"), nullptr);
}

TEST(LegChain, PhQuinticChainIsG1AtEveryWaypoint) {
  for (int dim : {2, 3}) {
    const Problem problem = threeLegProblem(dim);
    const Result result = testing::solveWith(testing::builtinSolver("ph-quintic"), problem);
    SCOPED_TRACE(dim);
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_EQ(result.path.segments.size(), 3u);
    for (std::size_t s = 0; s < 2; ++s) {
      const Point in = segmentUnitTangent(result.path.segments[s], 1.0);
      const Point out = segmentUnitTangent(result.path.segments[s + 1], 0.0);
      EXPECT_LE(testing::angleBetweenRad(in, expectedTangent(problem, static_cast<int>(s))), 1e-9);
      EXPECT_LE(testing::angleBetweenRad(out, expectedTangent(problem, static_cast<int>(s))), 1e-9);
      EXPECT_LE((segmentPoint(result.path.segments[s], 1.0) - problem.waypoints[s].position).norm(),
                1e-9);
    }
    testing::expectPosesMetAndFiniteMetrics(problem, result);
    // Summed over the legs: the evaluations of each leg's optimization.
    EXPECT_GT(result.summary.evaluations.value_or(0), 2);
  }
}

TEST(LegChain, AFailingLegIsNamed) {
  Problem problem = threeLegProblem(2);
  const Result result = solveLegByLeg(problem, [](const Problem& leg) {
    if (leg.name.ends_with("leg 1")) return Result::failure(SolveStatus::kNotConverged, "stuck");
    Result ok;
    ok.status = SolveStatus::kOk;
    ok.path.dim = 2;
    ok.path.segments.push_back(LineSegment{leg.start.position, leg.goal.position});
    return ok;
  });
  EXPECT_EQ(result.status, SolveStatus::kNotConverged);
  EXPECT_EQ(result.message, "leg 1 of 3 (junction 1 to 2): stuck");
  EXPECT_TRUE(result.path.empty());

  // A free heading where the path reverses has no bisector: the waypoint is named.
  problem.waypoints[0].position = point(5, 0);
  problem.waypoints[1].position = point(1, 0);
  problem.waypoints[1].heading.reset();
  const Result reversing = testing::solveWith(testing::builtinSolver("dubins"), problem);
  EXPECT_EQ(reversing.status, SolveStatus::kInvalidInput);
  EXPECT_NE(reversing.message.find("waypoints[0]"), std::string::npos) << reversing.message;
}

// Legs with known summaries and diagnostics, different on every leg: the chain's summary is their
// sum (iterations, evaluations, objective), a free end speed declared by one leg only is the
// chain's, and the declared end-pitch errors are the first leg's start and the last leg's goal.
TEST(LegChain, SummaryAndEndPitchErrorsComeFromTheRightLegs) {
  const Problem problem = threeLegProblem(2);
  int leg_index = 0;
  const Result result = solveLegByLeg(problem, [&leg_index](const Problem& leg) {
    const int k = leg_index++;
    Result ok;
    ok.status = SolveStatus::kOk;
    ok.message.clear();
    ok.path.dim = 2;
    ok.path.segments.push_back(LineSegment{leg.start.position, leg.goal.position});
    ok.summary.iterations = 10 + k;        // 10, 11, 12
    ok.summary.evaluations = 100 * (k + 1);  // 100, 200, 300
    ok.summary.objective = 0.5 + k;         // 0.5, 1.5, 2.5
    ok.summary.free_end_speed = k == 1;     // the middle leg only
    ok.diagnostics.set("start_pitch_error_deg", 1.0 + k);
    ok.diagnostics.set("goal_pitch_error_deg", 7.0 + k);
    return ok;
  });
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(leg_index, 3);
  EXPECT_EQ(result.summary.iterations, std::optional<long>(33));
  EXPECT_EQ(result.summary.evaluations, std::optional<long>(600));
  ASSERT_TRUE(result.summary.objective.has_value());
  EXPECT_DOUBLE_EQ(*result.summary.objective, 4.5);
  EXPECT_TRUE(result.summary.free_end_speed);
  EXPECT_FALSE(result.summary.free_end_pitch);
  const DiagnosticValue* start = result.diagnostics.find("start_pitch_error_deg");
  const DiagnosticValue* goal = result.diagnostics.find("goal_pitch_error_deg");
  ASSERT_NE(start, nullptr);
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(std::get<double>(*start), 1.0);  // the first leg's start
  EXPECT_EQ(std::get<double>(*goal), 9.0);   // the last leg's goal
  const DiagnosticValue* legs = result.diagnostics.find("legs");
  ASSERT_NE(legs, nullptr);
  EXPECT_EQ(std::get<std::int64_t>(*legs), 3);
}

}  // namespace
}  // namespace smoothbench
