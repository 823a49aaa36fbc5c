// The "composite" Solver on problems with waypoints: one Bézier segment per leg, the parameter
// joining (joint, sequential; ignored without waypoints), diagnostics, the paper's Example 8
// (two degree-8 segments, Fig. 9) and bad input. The chain mathematics is tested against
// independent computations in bezier_chain_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "solvers/composite_solver.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

ParamValues params(const Solver& solver, ParamSettings settings) {
  auto values = resolveParams(solver.parameters(), settings);
  EXPECT_TRUE(values.ok()) << values.error();
  return values.ok() ? *values : ParamValues();
}

std::int64_t integerDiagnostic(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value || !std::holds_alternative<std::int64_t>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not an integer";
    return -1;
  }
  return std::get<std::int64_t>(*value);
}

const ControlPoints& segmentPoints(const Result& result, size_t s) {
  return std::get<BezierSegment>(result.path.segments.at(s)).curve.controlPoints();
}

/// Example 8 of the paper: two degree-8 segments through one waypoint, the first segment's
/// p0, p1, p2 and the second's q6, q7, q8 fixed by the poses (zero curvature at the ends).
Problem example8() {
  Problem problem;
  problem.name = "example-8";
  problem.dim = 2;
  problem.degree = 8;
  problem.end_curvature_zero = true;
  problem.start.position = point(0, 0);
  problem.start.yaw_deg = 45.0;
  problem.waypoints = {Waypoint{point(5, 2), std::nullopt, std::nullopt}};
  problem.goal.position = point(10, 0);
  problem.goal.yaw_deg = -30.0;
  return problem;
}

TEST(CompositeChainSolver, Example8SequentialHasThePapersSixMovablePoints) {
  const auto solver = makeCompositeSolver();
  const Result result = solver->solve(
      example8(), params(*solver, {{"w1", 0.2}, {"w2", 0.8}, {"joining", "sequential"}}));
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.path.segments.size(), 2u);
  // "the control points whose positions are unknown are {p_i} i=3..5, {q_i} i=3..5"
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 6);
  EXPECT_EQ(integerDiagnostic(result, "movable_unknowns"), 12);
  EXPECT_EQ(integerDiagnostic(result, "segments"), 2);
  EXPECT_EQ(integerDiagnostic(result, "degree"), 8);
  EXPECT_NE(result.diagnostics.find("min_pivot_ratio"), nullptr);
  // q0, q1, q2 by eq. 11 from p8, p7, p6.
  const ControlPoints& p = segmentPoints(result, 0);
  const ControlPoints& q = segmentPoints(result, 1);
  EXPECT_EQ(q.row(0), p.row(8));
  EXPECT_LE((q.row(1) - (2.0 * p.row(8) - p.row(7))).norm(), 1e-14 * 10);
  EXPECT_LE((q.row(2) - (4.0 * p.row(8) - 4.0 * p.row(7) + p.row(6))).norm(), 1e-13 * 10);
  EXPECT_EQ(p.row(8), point(5, 2).transpose());
}

TEST(CompositeChainSolver, Example8JointFreesTheWaypointsHeadingAndCurvature) {
  const auto solver = makeCompositeSolver();
  const Result result = solver->solve(example8(), params(*solver, {{"w1", 0.2}, {"w2", 0.8}}));
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.path.segments.size(), 2u);
  // Segment 0: p3..p7 (p6, p7 free at a free-heading waypoint); segment 1: q3..q5.
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 8);
  EXPECT_EQ(integerDiagnostic(result, "movable_unknowns"), 16);
}

TEST(CompositeChainSolver, JoiningIsIgnoredWithoutWaypoints) {
  const auto solver = makeCompositeSolver();
  Problem problem = example8();
  problem.waypoints.clear();
  const Result plain = solver->solve(problem, params(*solver, {{"w1", 0.2}, {"w2", 0.8}}));
  ASSERT_TRUE(plain.ok()) << plain.message;
  for (const char* joining : {"joint", "sequential"}) {
    const Result result =
        solver->solve(problem, params(*solver, {{"w1", 0.2}, {"w2", 0.8}, {"joining", joining}}));
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_EQ(result.path.segments.size(), 1u);
    EXPECT_EQ(segmentPoints(result, 0), segmentPoints(plain, 0)) << joining;
    EXPECT_EQ(result.diagnostics.find("segments"), nullptr) << "one-curve diagnostics unchanged";
  }
}

TEST(CompositeChainSolver, SpatialChainsPassThroughEveryWaypointWithBothJoinings) {
  Problem problem;
  problem.dim = 3;
  problem.degree = 7;
  problem.start = Pose{point(0, 0, 0), 0.0, 10.0, std::nullopt};
  problem.waypoints = {Waypoint{point(4, 1, 1), std::nullopt, std::nullopt},
                       Waypoint{point(8, -1, 2), Heading{-20.0, 5.0}, 6.0},
                       Waypoint{point(12, 2, 2), std::nullopt, std::nullopt}};
  problem.goal = Pose{point(16, 0, 3), 0.0, 0.0, std::nullopt};
  const auto solver = makeCompositeSolver();
  for (const char* joining : {"joint", "sequential"}) {
    const Result result =
        solver->solve(problem, params(*solver, {{"w1", 0.1}, {"w2", 0.9}, {"joining", joining}}));
    ASSERT_TRUE(result.ok()) << joining << ": " << result.message;
    EXPECT_EQ(result.path.dim, 3);
    ASSERT_EQ(result.path.segments.size(), 4u);
    for (size_t s = 0; s < 3; ++s) {
      const BezierCurve curve(segmentPoints(result, s));
      EXPECT_LE((curve.evaluate(1.0) - problem.waypoints[s].position).norm(), 1e-12) << joining;
    }
    // The given heading and speed at waypoint 1: P'(1) = 6 u(−20°, 5°).
    const double yaw = -20.0 * std::numbers::pi / 180.0;
    const double pitch = 5.0 * std::numbers::pi / 180.0;
    const Point u =
        point(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
    EXPECT_LE((BezierCurve(segmentPoints(result, 1)).derivative(1.0, 1) - 6.0 * u).norm(), 1e-11)
        << joining;
    EXPECT_LE((BezierCurve(segmentPoints(result, 2)).derivative(0.0, 1) - 6.0 * u).norm(), 1e-11)
        << joining;
  }
}

TEST(CompositeChainSolver, BadChainsGiveClearFailures) {
  const auto solver = makeCompositeSolver();
  const ParamValues joint = params(*solver, {{"w2", 1.0}});
  const ParamValues sequential = params(*solver, {{"w2", 1.0}, {"joining", "sequential"}});

  Problem problem = example8();
  problem.control_points.assign(9, std::nullopt);
  Result result = solver->solve(problem, joint);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("control_points"), std::string::npos) << result.message;

  problem = example8();
  problem.end_curvature_zero = false;
  problem.degree = 4;
  for (const ParamValues* p : {&joint, &sequential}) {
    result = solver->solve(problem, *p);
    EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
    EXPECT_NE(result.message.find("'degree' = 4"), std::string::npos) << result.message;
  }

  problem = example8();
  problem.goal.position = point(1, 0);
  problem.waypoints[0].position = point(6, 0);  // the path turns straight back at the waypoint
  problem.start.yaw_deg = 0.0;
  result = solver->solve(problem, sequential);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("reverses"), std::string::npos) << result.message;
  EXPECT_TRUE(solver->solve(problem, joint).ok()) << "joint optimizes the free heading";

  problem = example8();
  problem.waypoints[0].position = point(5, std::nan(""));
  result = solver->solve(problem, joint);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("waypoints[0].position"), std::string::npos) << result.message;

  result = solver->solve(example8(), params(*solver, {}));  // every weight 0
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("at least one weight"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace smoothbench
