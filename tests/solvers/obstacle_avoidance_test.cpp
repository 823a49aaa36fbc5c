// Obstacle avoidance by splitting in the composite solver (section 6.2 of the paper, Figs. 10–12;
// solvers/obstacle_splitting.hpp): scenes whose plain path collides end collision-free with a
// brute-force clearance ≥ ε/2 and C2 at every join (position, first and second derivatives to
// 1e−9 relative), every inserted junction built as the paper says (at r + ε from the centre,
// tangent perpendicular to the radius, speed n·r/2, zero curvature, |p̄2 − p_{n−2}| = 2r);
// both joinings; 2D circles and 3D spheres; avoid=off and scenes without collision give the plain
// path bit for bit; degenerate scenes and exhausted limits give status `collision` with a message
// naming the obstacle; random scenes never give `ok` with a path closer than ε/2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "solvers/bezier_chain.hpp"
#include "solvers/clearance.hpp"
#include "solvers/composite_solver.hpp"
#include "solvers/obstacle_splitting.hpp"
#include "support/brute_force_clearance.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::bruteForceClearance;
using testing::point;

constexpr double kMargin = 0.1;  // the default clearance_margin

ParamValues params(const Solver& solver, ParamSettings settings) {
  auto values = resolveParams(solver.parameters(), settings);
  EXPECT_TRUE(values.ok()) << values.error();
  return values.ok() ? *values : ParamValues();
}

Result solve(const Problem& problem, ParamSettings settings = {}) {
  const auto solver = makeCompositeSolver();
  if (!settings.count("w1")) settings["w1"] = 0.1;
  if (!settings.count("w2")) settings["w2"] = 0.9;
  return solver->solve(problem, params(*solver, settings));
}

std::int64_t integerDiagnostic(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value || !std::holds_alternative<std::int64_t>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not an integer";
    return -1;
  }
  return std::get<std::int64_t>(*value);
}

const BezierCurve& curveOf(const Path& path, size_t s) {
  return std::get<BezierSegment>(path.segments.at(s)).curve;
}

// Largest control-point norm of the k-th hodograph of both curves: the scale of P^(k).
double derivativeScale(const BezierCurve& a, const BezierCurve& b, int k) {
  double scale = 0.0;
  for (const BezierCurve* curve : {&a, &b}) {
    const BezierCurve h = curve->hodograph(k);
    for (int i = 0; i <= h.degree(); ++i) scale = std::max(scale, h.controlPoint(i).norm());
  }
  return scale;
}

// P^(k)(1) = Q^(k)(0) for k = 0, 1, 2 at every join, to 1e−9 of that derivative's scale.
void expectC2(const Path& path, const std::string& label) {
  for (size_t s = 0; s + 1 < path.segments.size(); ++s) {
    const BezierCurve& p = curveOf(path, s);
    const BezierCurve& q = curveOf(path, s + 1);
    for (int k = 0; k <= 2; ++k) {
      const double gap = (p.derivative(1.0, k) - q.derivative(0.0, k)).norm();
      EXPECT_LE(gap, 1e-9 * derivativeScale(p, q, k))
          << label << ": join " << s << ", derivative " << k;
    }
  }
}

// The problem's start and goal poses are met: positions and unit tangents.
void expectEndPoses(const Problem& problem, const Path& path, const std::string& label) {
  const BezierCurve& first = curveOf(path, 0);
  const BezierCurve& last = curveOf(path, path.segments.size() - 1);
  EXPECT_LE((first.evaluate(0.0) - problem.start.position).norm(), 1e-12) << label;
  EXPECT_LE((last.evaluate(1.0) - problem.goal.position).norm(), 1e-12) << label;
  const Point u0 = headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim);
  const Point u1 = headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim);
  EXPECT_LE((first.startDerivative(1).normalized() - u0).norm(), 1e-12) << label;
  EXPECT_LE((last.endDerivative(1).normalized() - u1).norm(), 1e-12) << label;
  // Speeds not given default to the chord of the adjacent segment, also after splitting.
  const double first_chord = (first.evaluate(1.0) - first.evaluate(0.0)).norm();
  const double last_chord = (last.evaluate(1.0) - last.evaluate(0.0)).norm();
  const double start_speed = problem.start.speed.value_or(first_chord);
  const double goal_speed = problem.goal.speed.value_or(last_chord);
  EXPECT_NEAR(first.startDerivative(1).norm(), start_speed, 1e-12 * start_speed) << label;
  EXPECT_NEAR(last.endDerivative(1).norm(), goal_speed, 1e-12 * goal_speed) << label;
}

// Every segment end that is not one of the problem's own waypoints is an inserted junction; each
// must be built as the paper says for the obstacle it is r + ε from.
int checkInsertedJunctions(const Problem& problem, const Path& path, double margin,
                           const std::string& label) {
  const int n = problem.degree;
  int inserted = 0;
  size_t next_given = 0;
  for (size_t s = 0; s + 1 < path.segments.size(); ++s) {
    const BezierCurve& p = curveOf(path, s);
    const BezierCurve& q = curveOf(path, s + 1);
    const Point junction = p.evaluate(1.0);
    if (next_given < problem.waypoints.size() &&
        (junction - problem.waypoints[next_given].position).norm() <= 1e-12) {
      ++next_given;
      continue;
    }
    ++inserted;
    // The obstacle it was built for: the one whose surface is ε away.
    int found = -1;
    for (size_t k = 0; k < problem.obstacles.size(); ++k) {
      const Obstacle& o = problem.obstacles[k];
      if (std::abs((junction - o.center).norm() - (o.radius + margin)) <= 1e-12 * (1 + o.radius))
        found = static_cast<int>(k);
    }
    if (found < 0) {
      ADD_FAILURE() << label << ": junction " << s << " is r + ε from no obstacle";
      continue;
    }
    const Obstacle& o = problem.obstacles[static_cast<size_t>(found)];
    const Point radial = (junction - o.center).normalized();
    const Point d1 = p.endDerivative(1);
    EXPECT_LE(std::abs(d1.normalized().dot(radial)), 1e-12) << label << ": tangent ⟂ radius";
    EXPECT_NEAR(d1.norm(), n * 0.5 * o.radius, 1e-12 * n * o.radius) << label << ": speed n r/2";
    EXPECT_LE(p.endDerivative(2).norm(), 1e-9 * n * n * o.radius) << label << ": zero curvature";
    // p_{n−2}, p_{n−1}, p_n = q0, q1, q2 equally spaced on the tangent line, 2r end to end.
    const ControlPoints& pp = p.controlPoints();
    const ControlPoints& qq = q.controlPoints();
    EXPECT_NEAR((qq.row(2) - pp.row(n - 2)).norm(), 2.0 * o.radius, 1e-12 * (1 + o.radius))
        << label;
    for (const auto& step : {pp.row(n - 1) - pp.row(n - 2), pp.row(n) - pp.row(n - 1),
                             qq.row(1) - qq.row(0), qq.row(2) - qq.row(1)}) {
      EXPECT_NEAR(step.norm(), 0.5 * o.radius, 1e-12 * (1 + o.radius)) << label;
    }
  }
  EXPECT_EQ(next_given, problem.waypoints.size()) << label << ": every given waypoint is passed";
  return inserted;
}

// What every avoidance case must end with: ok, clearance ≥ ε/2 by brute force and by the
// solver's own report, C2, the poses, and the junctions as the paper builds them.
void expectAvoided(const Problem& problem, const Result& result, const std::string& label,
                   double margin = kMargin) {
  ASSERT_TRUE(result.ok()) << label << ": " << statusName(result.status) << ": " << result.message;
  const double brute = bruteForceClearance(result.path, problem.obstacles);
  EXPECT_GE(brute, 0.5 * margin) << label;
  const PathClearance own = pathClearance(result.path, problem.obstacles);
  EXPECT_NEAR(own.clearance, brute, 1e-9) << label;
  expectC2(result.path, label);
  expectEndPoses(problem, result.path, label);
  const int inserted = checkInsertedJunctions(problem, result.path, margin, label);
  EXPECT_EQ(integerDiagnostic(result, "splits"), inserted) << label;
  EXPECT_EQ(static_cast<int>(result.path.segments.size()),
            static_cast<int>(problem.waypoints.size()) + 1 + inserted)
      << label;
}

Problem straightScene() {
  Problem problem;
  problem.name = "straight";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = point(0, 0);
  problem.goal.position = point(10, 0);
  return problem;
}

// The plain path (no obstacles) of `problem` under `settings`.
Result plainPath(Problem problem, const ParamSettings& settings = {}) {
  problem.obstacles.clear();
  return solve(problem, settings);
}

// Precondition of an avoidance case: without avoidance the path does collide.
void expectPlainCollides(const Problem& problem, const ParamSettings& settings = {}) {
  const Result plain = plainPath(problem, settings);
  ASSERT_TRUE(plain.ok()) << plain.message;
  EXPECT_LT(bruteForceClearance(plain.path, problem.obstacles), 0.0) << "the scene is no test";
}

const char* const kJoinings[] = {"joint", "sequential"};

TEST(ObstacleAvoidance, OneObstacleOnTheStraightPath) {
  Problem problem = straightScene();
  problem.obstacles = {{point(5, 0.4), 1.0}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
    EXPECT_EQ(integerDiagnostic(result, "splits"), 1) << joining;
    // The junction: below the obstacle (the closest point of y = 0 to (5, 0.4) is (5, 0), so
    // v = (0, −0.4)), at (5, 0.4 − 1.1), heading +x.
    const BezierCurve& first = curveOf(result.path, 0);
    EXPECT_LE((first.evaluate(1.0) - point(5, 0.4 - 1.1)).norm(), 1e-12) << joining;
    EXPECT_LE((first.endDerivative(1).normalized() - point(1, 0)).norm(), 1e-12) << joining;
  }
}

TEST(ObstacleAvoidance, TwoObstacles) {
  Problem problem = straightScene();
  problem.obstacles = {{point(3.2, 0.3), 0.8}, {point(7.0, -0.25), 0.8}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
    EXPECT_GE(integerDiagnostic(result, "splits"), 2) << joining;
  }
}

TEST(ObstacleAvoidance, AnObstacleNearAWaypoint) {
  Problem problem = straightScene();
  problem.waypoints = {Waypoint{point(5, 2), std::nullopt, std::nullopt}};
  problem.obstacles = {{point(6.3, 1.2), 0.6}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
  }
}

TEST(ObstacleAvoidance, SphereIn3D) {
  Problem problem;
  problem.name = "sphere";
  problem.dim = 3;
  problem.degree = 8;
  problem.start.position = point(0, 0, 0);
  problem.start.yaw_deg = 10.0;
  problem.start.pitch_deg = 5.0;
  problem.goal.position = point(10, 1, 2);
  problem.goal.yaw_deg = 0.0;
  problem.obstacles = {{point(5, 0.8, 1.3), 1.0}, {point(2, -3, 0), 1.0}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
    ASSERT_EQ(integerDiagnostic(result, "splits"), 1) << joining;
    // 3D: the junction's tangent is parallel to the plain curve's tangent at its point closest
    // to the sphere's centre (found here by brute force).
    const Result plain = plainPath(problem, {{"joining", joining}});
    const Segment& hit = plain.path.segments.at(0);
    const auto closest = testing::bruteForceClosest(hit, problem.obstacles[0].center);
    const Point plain_tangent = segmentUnitTangent(hit, closest.parameter);
    const Point junction_tangent = curveOf(result.path, 0).endDerivative(1).normalized();
    EXPECT_LE((junction_tangent - plain_tangent).norm(), 1e-6) << joining;
  }
}

// Like Fig. 10: one curve between two poses bending through an obstacle, split once.
TEST(ObstacleAvoidance, SceneLikeFigure10) {
  Problem problem;
  problem.name = "fig10";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = point(0, 0);
  problem.start.yaw_deg = 60.0;
  problem.goal.position = point(10, 0);
  problem.goal.yaw_deg = -60.0;
  problem.obstacles = {{point(5.0, 2.2), 0.7}, {point(2.0, -1.5), 0.5}, {point(8.0, 4.5), 0.6}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
  }
}

// Like Fig. 11: the same poses among another, denser set of obstacles.
TEST(ObstacleAvoidance, SceneLikeFigure11) {
  Problem problem;
  problem.name = "fig11";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = point(0, 0);
  problem.start.yaw_deg = 60.0;
  problem.goal.position = point(10, 0);
  problem.goal.yaw_deg = -60.0;
  problem.obstacles = {{point(2.0, 1.9), 0.5},
                       {point(5.3, 2.8), 0.6},
                       {point(8.2, 1.6), 0.5},
                       {point(5.0, 0.0), 0.6},
                       {point(3.5, 4.5), 0.5}};
  for (const char* joining : kJoinings) {
    expectPlainCollides(problem, {{"joining", joining}});
    const Result result = solve(problem, {{"joining", joining}});
    expectAvoided(problem, result, joining);
  }
}

TEST(ObstacleAvoidance, AvoidOffGivesThePlainPath) {
  Problem problem = straightScene();
  problem.obstacles = {{point(5, 0.4), 1.0}};
  const Result off = solve(problem, {{"avoid", "off"}});
  ASSERT_TRUE(off.ok()) << off.message;
  const Result plain = plainPath(problem);
  ASSERT_EQ(off.path.segments.size(), 1u);
  EXPECT_EQ(curveOf(off.path, 0).controlPoints(), curveOf(plain.path, 0).controlPoints());
  EXPECT_EQ(off.diagnostics.find("splits"), nullptr);
  EXPECT_LT(pathClearance(off.path, problem.obstacles).clearance, 0.0) << "it does collide";
}

TEST(ObstacleAvoidance, ACollisionFreePathIsUnchanged) {
  Problem problem = straightScene();
  problem.waypoints = {Waypoint{point(5, 1), std::nullopt, std::nullopt}};
  problem.obstacles = {{point(5, -2), 1.0}, {point(9, 3), 0.5}};
  for (const char* joining : kJoinings) {
    const Result split = solve(problem, {{"joining", joining}});
    const Result plain = plainPath(problem, {{"joining", joining}});
    ASSERT_TRUE(split.ok()) << split.message;
    ASSERT_EQ(split.path.segments.size(), plain.path.segments.size());
    for (size_t s = 0; s < split.path.segments.size(); ++s) {
      EXPECT_EQ(curveOf(split.path, s).controlPoints(), curveOf(plain.path, s).controlPoints());
    }
    EXPECT_EQ(integerDiagnostic(split, "splits"), 0);
    const DiagnosticValue* clearance = split.diagnostics.find("clearance");
    ASSERT_NE(clearance, nullptr);
    EXPECT_NEAR(std::get<double>(*clearance), bruteForceClearance(plain.path, problem.obstacles),
                1e-9);
  }
}

// A path that clears the obstacle, but by less than clearance_margin/2, is not the answer: the
// straight plain path passes 0.03 m from the circle (ε/2 = 0.05 m), so it is split until the
// path keeps ε/2.
TEST(ObstacleAvoidance, APathClearingTheObstacleByLessThanHalfTheMarginIsSplit) {
  Problem problem = straightScene();
  problem.obstacles = {{point(5, 1.03), 1.0}};
  const Result plain = plainPath(problem);
  ASSERT_TRUE(plain.ok()) << plain.message;
  const double plain_clearance = bruteForceClearance(plain.path, problem.obstacles);
  ASSERT_NEAR(plain_clearance, 0.03, 1e-9) << "precondition: the plain path is the x axis";
  const Result split = solve(problem);
  ASSERT_TRUE(split.ok()) << split.message;
  EXPECT_GE(integerDiagnostic(split, "splits"), 1);
  EXPECT_GE(bruteForceClearance(split.path, problem.obstacles), 0.5 * kMargin);
}

void expectCollision(const Result& result, const std::vector<std::string>& words,
                     const std::string& label) {
  EXPECT_EQ(result.status, SolveStatus::kCollision) << label << ": " << result.message;
  EXPECT_EQ(statusName(result.status), "collision");
  for (const std::string& word : words) {
    EXPECT_NE(result.message.find(word), std::string::npos)
        << label << ": '" << word << "' not in: " << result.message;
  }
  EXPECT_EQ(result.summary.path_kind, PathKind::kLastIterate) << label;
}

TEST(ObstacleAvoidance, ThePathThroughTheCentreIsAClearFailure) {
  Problem problem = straightScene();
  problem.obstacles = {{point(5, 0), 1.0}};  // the straight path passes through its centre
  for (const char* joining : kJoinings) {
    expectCollision(solve(problem, {{"joining", joining}}), {"obstacles[0]", "centre", "-1"},
                    joining);
  }
}

TEST(ObstacleAvoidance, AJunctionInsideAnotherObstacleIsAClearFailure) {
  Problem problem = straightScene();
  // The junction for obstacles[0] would be (5, 0.4 − 1.1), inside obstacles[1]; the plain path
  // itself clears obstacles[1] by 0.5.
  problem.obstacles = {{point(5, 0.4), 1.0}, {point(5, -1.5), 1.0}};
  expectCollision(solve(problem), {"obstacles[0]", "inside obstacles[1]"}, "joint");
}

TEST(ObstacleAvoidance, TheSplitLimitIsReportedWithTheObstacleAndItsClearance) {
  Problem problem = straightScene();
  problem.obstacles = {{point(5, 0.4), 1.0}};
  const Result result = solve(problem, {{"max_splits", 0.0}});
  expectCollision(result,
                  {"obstacles[0] is hit", "clearance -0.6", "after 0 split(s)", "max_splits = 0"},
                  "max_splits 0");
  EXPECT_EQ(integerDiagnostic(result, "splits"), 0);
  EXPECT_EQ(integerDiagnostic(result, "clearance_obstacle"), 0);
}

TEST(ObstacleAvoidance, AGivenPointWithinHalfTheMarginIsAClearFailure) {
  Problem problem = straightScene();
  problem.obstacles = {{point(0, 1.02), 1.0}};  // the start is 0.02 from it, below ε/2 = 0.05
  expectCollision(solve(problem), {"start.position", "obstacles[0]", "clearance_margin"}, "start");
  // With a smaller margin the same scene is fine.
  const Result small = solve(problem, {{"clearance_margin", 0.02}});
  EXPECT_TRUE(small.ok()) << small.message;
}

TEST(ObstacleAvoidance, UnsplittableProblemsAreClearFailures) {
  Problem low = straightScene();
  low.degree = 4;
  low.obstacles = {{point(5, 0.4), 1.0}};
  expectCollision(solve(low), {"obstacles[0]", "degree 4"}, "degree 4");

  Problem given = straightScene();
  given.degree = 5;
  given.control_points = {point(0, 0),  point(2, 0), std::nullopt,
                          std::nullopt, point(8, 0), point(10, 0)};
  given.obstacles = {{point(5, 0.4), 1.0}};
  expectCollision(solve(given), {"obstacles[0]", "control_points"}, "control points");
}

TEST(ObstacleAvoidance, SplitJunctionRefusesAnUndefinedTangent) {
  Problem problem = straightScene();
  problem.obstacles = {{point(6, 0), 0.5}};
  // A straight segment heading at the centre, closest at its end: C'(1) ∥ v.
  ControlPoints heading(9, 2);
  for (int i = 0; i <= 8; ++i) heading.row(i) << 0.5 * i, 0.0;
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{BezierCurve(heading)});
  const auto straight = splitJunction(problem, path, PathClearance{1.5, 0, 1.0, 0}, kMargin);
  ASSERT_FALSE(straight.ok());
  EXPECT_NE(straight.error().find("heads straight at the centre"), std::string::npos)
      << straight.error();
  // A curve collapsed to one point: the speed vanishes.
  ControlPoints still = ControlPoints::Constant(9, 2, 1.0);
  path.segments[0] = BezierSegment{BezierCurve(still)};
  const auto stopped = splitJunction(problem, path, PathClearance{4.0, 0, 0.5, 0}, kMargin);
  ASSERT_FALSE(stopped.ok());
  EXPECT_NE(stopped.error().find("speed vanishes"), std::string::npos) << stopped.error();
  // A segment that is not a Bézier curve.
  path.segments[0] = LineSegment{point(0, 1), point(10, 1)};
  const auto line = splitJunction(problem, path, PathClearance{0.5, 0, 0.6, 0}, kMargin);
  ASSERT_FALSE(line.ok());
  EXPECT_NE(line.error().find("not a Bezier"), std::string::npos) << line.error();
}

TEST(ObstacleAvoidance, ZeroCurvatureWaypointsFixTheJoinsSecondDerivative) {
  // The chain parametrization's "fixed heading, speed and zero curvature" waypoint kind: with
  // it P''(1) = Q''(0) = 0 at the join; without it (same heading and speed) it is free.
  Problem problem = straightScene();
  Waypoint waypoint{point(5, 2), Heading{-20.0, 0.0}, 6.0};
  problem.waypoints = {waypoint};
  const Result free_curvature = solve(problem);
  ASSERT_TRUE(free_curvature.ok()) << free_curvature.message;
  EXPECT_GT(curveOf(free_curvature.path, 0).endDerivative(2).norm(), 1e-3);
  problem.waypoints[0].zero_curvature = true;
  const Result zero = solve(problem);
  ASSERT_TRUE(zero.ok()) << zero.message;
  EXPECT_LE(curveOf(zero.path, 0).endDerivative(2).norm(), 1e-12 * 8 * 7 * 10);
  expectC2(zero.path, "zero curvature");
  // One fewer free point than with free curvature.
  EXPECT_EQ(integerDiagnostic(zero, "movable_points") + 1,
            integerDiagnostic(free_curvature, "movable_points"));
  // Zero curvature without a heading is refused, naming the field.
  problem.waypoints[0].heading.reset();
  problem.waypoints[0].speed.reset();
  const auto valid = validateProblem(problem);
  ASSERT_FALSE(valid.ok());
  EXPECT_NE(valid.error().find("waypoints[0].zero_curvature"), std::string::npos) << valid.error();
}

// Random scenes: whatever happens, ok only with a path ≥ ε/2 clear (by brute force) and C2; any
// other status is `collision` with a message naming an obstacle or a reason, never a crash.
TEST(ObstacleAvoidance, RandomScenesNeverGiveAWrongOk) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int ok = 0;
  int failed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Problem problem;
    problem.name = "random";
    problem.dim = trial % 3 == 2 ? 3 : 2;
    problem.degree = 6 + trial % 4;
    problem.start.position = Point::Zero(problem.dim);
    problem.goal.position = Point::Zero(problem.dim);
    problem.goal.position[0] = 10.0;
    problem.start.yaw_deg = 80.0 * (unit(rng) - 0.5);
    problem.goal.yaw_deg = 80.0 * (unit(rng) - 0.5);
    if (trial % 4 == 1) {
      Point w = Point::Zero(problem.dim);
      w[0] = 5.0;
      w[1] = 4.0 * (unit(rng) - 0.5);
      problem.waypoints = {Waypoint{w, std::nullopt, std::nullopt}};
    }
    const int count = 1 + trial % 4;
    for (int k = 0; k < count; ++k) {
      Point c = Point::Zero(problem.dim);
      c[0] = 1.5 + 7.0 * unit(rng);
      c[1] = 3.0 * (unit(rng) - 0.5);
      if (problem.dim == 3) c[2] = 1.0 * (unit(rng) - 0.5);
      const double r = 0.3 + 0.7 * unit(rng);
      if (pointClearance(problem.start.position, std::vector<Obstacle>{{c, r}}) <= 0.2 ||
          pointClearance(problem.goal.position, std::vector<Obstacle>{{c, r}}) <= 0.2 ||
          (!problem.waypoints.empty() &&
           pointClearance(problem.waypoints[0].position, std::vector<Obstacle>{{c, r}}) <= 0.2)) {
        continue;
      }
      problem.obstacles.push_back({c, r});
    }
    for (const char* joining : kJoinings) {
      const std::string label = "trial " + std::to_string(trial) + " " + joining;
      const Result result = solve(problem, {{"joining", joining}});
      if (result.ok()) {
        ++ok;
        EXPECT_GE(bruteForceClearance(result.path, problem.obstacles), 0.5 * kMargin) << label;
        expectC2(result.path, label);
        expectEndPoses(problem, result.path, label);
      } else {
        ++failed;
        EXPECT_EQ(result.status, SolveStatus::kCollision) << label << ": " << result.message;
        EXPECT_NE(result.message.find("obstacles["), std::string::npos) << label << result.message;
      }
    }
  }
  EXPECT_GE(ok, 60) << "most random scenes should be solved (" << failed << " failed)";
}

}  // namespace
}  // namespace smoothbench
