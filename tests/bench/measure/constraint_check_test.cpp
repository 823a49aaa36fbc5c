// The constraints an ok answer must meet (bench/measure/constraint_check.hpp), on paths whose
// errors are known by construction.
#include "bench/measure/constraint_check.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace smoothbench {
namespace {

Point point2(double x, double y) {
  Point p(2);
  p << x, y;
  return p;
}

Path bezierPath(const std::vector<Point>& points) {
  ControlPoints cp(static_cast<Eigen::Index>(points.size()), points.front().size());
  for (std::size_t i = 0; i < points.size(); ++i) cp.row(static_cast<Eigen::Index>(i)) = points[i];
  return Path{static_cast<int>(points.front().size()), {BezierSegment{BezierCurve(cp)}}};
}

// From (0, 0) to (4, 0), both headings along +x, default speeds (the chord, 4 m).
Problem straightProblem() {
  Problem problem;
  problem.dim = 2;
  problem.degree = 5;
  problem.start.position = point2(0, 0);
  problem.goal.position = point2(4, 0);
  return problem;
}

// The quintic with equally spaced control points: |P'| = 5 · 0.8 = 4 at both ends.
std::vector<Point> straightPoints() {
  std::vector<Point> points;
  for (int i = 0; i <= 5; ++i) points.push_back(point2(0.8 * i, 0));
  return points;
}

TEST(ConstraintCheck, AnExactAnswerMeetsEveryConstraint) {
  EXPECT_DOUBLE_EQ(scenarioScale(straightProblem()), 4.0);
  EXPECT_TRUE(constraintViolations(bezierPath(straightPoints()), straightProblem(), {}).empty());
}

TEST(ConstraintCheck, PositionHeadingAndSpeedAreCheckedToTheirTolerances) {
  const Problem problem = straightProblem();
  // The goal 1e−3 m off (tolerance 4e−9 m plus the rounding of coordinates of norm 4.0000001,
  // 8 ε × 4.0000001): its position, and its heading (p4 → p5 turns by atan(1e−3 / 0.8)); p1
  // untouched, so the start is exact.
  auto points = straightPoints();
  points[5] = point2(4, 1e-3);
  auto errors = constraintViolations(bezierPath(points), problem, {});
  ASSERT_EQ(errors.size(), 3u);
  const double rounding = 8 * std::numeric_limits<double>::epsilon() * std::hypot(4.0, 1e-3);
  EXPECT_EQ(errors[0], fmt::format("goal position misses by 0.001 m (tolerance {:.6g} m)",
                                   4e-9 + rounding));
  EXPECT_EQ(errors[0], "goal position misses by 0.001 m (tolerance 4.00001e-09 m)");
  EXPECT_EQ(errors[1], "goal heading misses by " +
                           fmt::format("{:.6g}", std::atan(1e-3 / 0.8) * 180 / M_PI) +
                           " deg (tolerance 1e-06 rad)");
  EXPECT_NE(errors[2].find("goal speed |P'| is"), std::string::npos) << errors[2];

  // 1e−9 m off: within the position tolerance (4e−9 m); the heading turns by 1.25e−9 rad and
  // the speed changes by ~1e−19 relative, both within theirs.
  points = straightPoints();
  points[5] = point2(4, 1e-9);
  EXPECT_TRUE(constraintViolations(bezierPath(points), problem, {}).empty());

  // The start speed 1e−6 relative too fast (p1 moved along the tangent): only the speed.
  points = straightPoints();
  points[1] = point2(0.8 * (1 + 1e-6), 0);
  errors = constraintViolations(bezierPath(points), problem, {});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("start speed |P'| is 4.000004", 0), 0u) << errors[0];
  // ... unless the answer declares its end speeds free.
  EXPECT_TRUE(constraintViolations(bezierPath(points), problem, {false, false, true}).empty());
}

TEST(ConstraintCheck, AFreeEndPitchLeavesTheYawChecked) {
  Problem problem;
  problem.dim = 3;
  problem.degree = 3;
  problem.start.position = Point::Zero(3);
  problem.start.pitch_deg = 10;
  problem.goal.position = Point::Zero(3);
  problem.goal.position[0] = 3;
  ControlPoints cp(4, 3);
  cp << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;  // level, along +x: the start pitch is 10° off
  const Path path{3, {BezierSegment{BezierCurve(cp)}}};
  auto errors = constraintViolations(path, problem, {});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "start heading misses by 10 deg (tolerance 1e-06 rad)");
  EXPECT_TRUE(constraintViolations(path, problem, {false, true, false}).empty());
  problem.start.yaw_deg = 1;  // a yaw error is still one
  errors = constraintViolations(path, problem, {false, true, false});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "start yaw misses by 1 deg (tolerance 1e-06 rad)");
}

TEST(ConstraintCheck, WaypointsMustBeJoinsInOrder) {
  Problem problem = straightProblem();
  problem.degree = 3;
  Waypoint waypoint;
  waypoint.position = point2(2, 0);
  problem.waypoints.push_back(waypoint);
  // Two straight cubics joined at (2, 0), each with speed 3 · 2/3 = 2 = its chord.
  const auto leg = [](double x0) {
    return bezierPath(
        {point2(x0, 0), point2(x0 + 2.0 / 3, 0), point2(x0 + 4.0 / 3, 0), point2(x0 + 2, 0)});
  };
  Path path{2, {leg(0).segments[0], leg(2).segments[0]}};
  EXPECT_TRUE(constraintViolations(path, problem, {false, false, false}).empty());
  // The waypoint moved off the join.
  problem.waypoints[0].position = point2(2, 0.1);
  auto errors = constraintViolations(path, problem, {false, false, true});
  ASSERT_EQ(errors.size(), 1u);
  // (The waypoint widens the bounding box to (0, 0)–(4, 0.1).)
  EXPECT_EQ(errors[0],
            fmt::format("waypoint 0 is not a join of the path (within {:.6g} m, in order)",
                        1e-9 * std::sqrt(16.01)));
  // A given heading at the waypoint is checked on both sides.
  problem.waypoints[0].position = point2(2, 0);
  problem.waypoints[0].heading = Heading{90, 0};
  errors = constraintViolations(path, problem, {false, false, true});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "waypoint 0 incoming heading misses by 90 deg (tolerance 1e-06 rad)");
  EXPECT_EQ(errors[1], "waypoint 0 outgoing heading misses by 90 deg (tolerance 1e-06 rad)");
}

// Only the segment after the waypoint leaves it at 30°: only the outgoing side is reported, and
// the incoming side (along +x, as asked) is not.
TEST(ConstraintCheck, EachSideOfAWaypointIsCheckedOnItsOwnSegment) {
  Problem problem = straightProblem();
  problem.degree = 3;
  Waypoint waypoint;
  waypoint.position = point2(2, 0);
  waypoint.heading = Heading{0, 0};
  problem.waypoints.push_back(waypoint);
  const auto leg = [](double x0) {
    return bezierPath(
        {point2(x0, 0), point2(x0 + 2.0 / 3, 0), point2(x0 + 4.0 / 3, 0), point2(x0 + 2, 0)});
  };
  const double third = 2.0 / 3;
  const Path turned{
      2,
      {leg(0).segments[0],
       bezierPath({point2(2, 0), point2(2 + third * std::cos(M_PI / 6), third * std::sin(M_PI / 6)),
                   point2(2 + 2 * third, 0), point2(4, 0)})
           .segments[0]}};
  const auto errors = constraintViolations(turned, problem, {false, false, true});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "waypoint 0 outgoing heading misses by 30 deg (tolerance 1e-06 rad)");
}

// A waypoint's given speed on each side: straight cubic legs along +x with |P'| = 3 × the control
// step; the waypoint asks for 2. Only the side whose speed differs is reported, as that side.
TEST(ConstraintCheck, EachSideOfAWaypointHasItsSpeedCheckedOnItsOwnSegment) {
  Problem problem = straightProblem();
  problem.degree = 3;
  Waypoint waypoint;
  waypoint.position = point2(2, 0);
  waypoint.heading = Heading{0, 0};
  waypoint.speed = 2.0;
  problem.waypoints.push_back(waypoint);
  // Cubic from x0 to x0 + 2 along +x with P'(0) = start_speed, P'(1) = end_speed.
  const auto leg = [](double x0, double start_speed, double end_speed) {
    return bezierPath({point2(x0, 0), point2(x0 + start_speed / 3, 0),
                       point2(x0 + 2 - end_speed / 3, 0), point2(x0 + 2, 0)})
        .segments[0];
  };
  const ConstraintChecks all_checked{false, false, false};
  // The end speeds (the chords, 2) met; only the waypoint's sides vary.
  const Path outgoing_off{2, {leg(0, 2, 2), leg(2, 3, 2)}};
  const auto outgoing = constraintViolations(outgoing_off, problem, all_checked);
  ASSERT_EQ(outgoing.size(), 1u);
  EXPECT_EQ(outgoing[0].rfind("waypoint 0 outgoing speed |P'| is 3, the scenario's 2", 0), 0u)
      << outgoing[0];
  const Path incoming_off{2, {leg(0, 2, 3), leg(2, 2, 2)}};
  const auto incoming = constraintViolations(incoming_off, problem, all_checked);
  ASSERT_EQ(incoming.size(), 1u);
  EXPECT_EQ(incoming[0].rfind("waypoint 0 incoming speed |P'| is 3, the scenario's 2", 0), 0u)
      << incoming[0];
  const Path both_met{2, {leg(0, 2, 2), leg(2, 2, 2)}};
  EXPECT_TRUE(constraintViolations(both_met, problem, all_checked).empty());
}

TEST(ConstraintCheck, FixedControlPointsReplaceThePosesForASolverThatHonoursThem) {
  Problem problem = straightProblem();
  problem.control_points.assign(6, std::nullopt);
  problem.control_points[0] = point2(0, 0);
  problem.control_points[2] = point2(1.6, 0.5);  // not on the straight quintic
  problem.control_points[5] = point2(4, 0);
  const Path path = bezierPath(straightPoints());
  auto errors = constraintViolations(path, problem, {true, false, false});
  ASSERT_EQ(errors.size(), 1u);
  // The scale is the bounding box of start, goal and the fixed points: (0, 0) to (4, 0.5).
  EXPECT_EQ(errors[0], fmt::format("control point p2 misses by 0.5 m (tolerance {:.6g} m)",
                                   1e-9 * std::sqrt(16.25)));
  // A solver that does not honour them is held to the poses, which this path meets.
  EXPECT_TRUE(constraintViolations(path, problem, {false, false, false}).empty());
}

}  // namespace
}  // namespace smoothbench
