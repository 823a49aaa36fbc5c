// The cubic-spline baseline against independent computations: C2 in the chord-length parameter at
// every join, interpolation and clamped ends; a closed form (equally spaced collinear points: the
// straight line at unit speed); and a dense solve of the spline's defining conditions in monomial
// form (Eigen's LU), which shares nothing with the tridiagonal solve.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "baselines/cubic_spline.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

const BezierCurve& curveOf(const Path& path, std::size_t i) {
  return std::get<BezierSegment>(path.segments[i]).curve;
}

std::vector<double> chords(const std::vector<Point>& points) {
  std::vector<double> h;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    h.push_back((points[i + 1] - points[i]).norm());
  return h;
}

void expectSplineConditions(const std::vector<Point>& points, const Point& d0, const Point& d1) {
  const Path path = clampedCubicSpline(points, d0, d1);
  const std::vector<double> h = chords(points);
  ASSERT_EQ(path.segments.size(), points.size() - 1);
  double scale = 1.0;
  for (const Point& p : points) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const BezierCurve& curve = curveOf(path, i);
    EXPECT_EQ(curve.degree(), 3);
    EXPECT_LE((curve.evaluate(0.0) - points[i]).norm(), 1e-12 * scale);
    EXPECT_LE((curve.evaluate(1.0) - points[i + 1]).norm(), 1e-12 * scale);
  }
  // S'(u) = P'(t)/h, S''(u) = P''(t)/h² on each segment.
  EXPECT_LE((curveOf(path, 0).derivative(0.0, 1) / h[0] - d0).norm(), 1e-12);
  const std::size_t last = path.segments.size() - 1;
  EXPECT_LE((curveOf(path, last).derivative(1.0, 1) / h[last] - d1).norm(), 1e-12);
  for (std::size_t i = 0; i + 1 < path.segments.size(); ++i) {
    const BezierCurve& left = curveOf(path, i);
    const BezierCurve& right = curveOf(path, i + 1);
    EXPECT_LE((left.evaluate(1.0) - right.evaluate(0.0)).norm(), 1e-9);
    EXPECT_LE((left.derivative(1.0, 1) / h[i] - right.derivative(0.0, 1) / h[i + 1]).norm(), 1e-9)
        << "S' jumps at join " << i;
    EXPECT_LE(
        (left.derivative(1.0, 2) / (h[i] * h[i]) - right.derivative(0.0, 2) / (h[i + 1] * h[i + 1]))
            .norm(),
        1e-9)
        << "S'' jumps at join " << i;
  }
}

TEST(CubicSpline, C2InterpolatingAndClampedIn2DAnd3D) {
  expectSplineConditions({point(0, 0), point(2, 1), point(3, 4), point(6, 3), point(8, 5)},
                         point(1, 0), point(0, 1));
  expectSplineConditions({point(0, 0, 0), point(1, 2, 0.5), point(3, 2, 1), point(5, 0, 2)},
                         point(0.6, 0.8, 0), point(1, 0, 0));
  expectSplineConditions({point(0, 0), point(5, 1)}, point(1, 0), point(0, -1));
}

TEST(CubicSpline, EquallySpacedCollinearPointsGiveTheStraightLineAtUnitSpeed) {
  const std::vector<Point> points = {point(0, 0), point(3, 4), point(6, 8), point(9, 12)};
  const Point u = point(0.6, 0.8);
  const Path path = clampedCubicSpline(points, u, u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& control = curveOf(path, i).controlPoints();
    for (int k = 0; k < 4; ++k) {
      const Point expected = points[i] + (5.0 * k / 3.0) * u;  // chord 5, thirds
      EXPECT_LE((control.row(k).transpose() - expected).norm(), 1e-12) << i << " " << k;
    }
  }
}

// The spline from its defining conditions: on segment i, S(u) = a + b s + c s² + d s³ with
// s = u − u_i ∈ [0, h_i]; 4m unknowns per coordinate, one dense solve.
TEST(CubicSpline, MatchesADenseSolveOfItsDefiningConditions) {
  const std::vector<Point> points = {point(0, 0),   point(1, 3), point(4, 3.5),
                                     point(5, 0.5), point(8, 1), point(9, 4)};
  const Point d0 = point(0, 1), d1 = point(0.8, 0.6);
  const std::vector<double> h = chords(points);
  const int m = static_cast<int>(h.size());
  const Path path = clampedCubicSpline(points, d0, d1);
  for (int c = 0; c < 2; ++c) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4 * m, 4 * m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4 * m);
    int row = 0;
    for (int i = 0; i < m; ++i) {
      const double s = h[i];
      A(row, 4 * i) = 1;
      rhs(row++) = points[i][c];
      A.block(row, 4 * i, 1, 4) << 1, s, s * s, s * s * s;
      rhs(row++) = points[i + 1][c];
    }
    for (int i = 0; i + 1 < m; ++i) {
      const double s = h[i];
      A.block(row, 4 * i, 1, 4) << 0, 1, 2 * s, 3 * s * s;
      A(row++, 4 * (i + 1) + 1) = -1;
      A.block(row, 4 * i, 1, 4) << 0, 0, 2, 6 * s;
      A(row++, 4 * (i + 1) + 2) = -2;
    }
    A(row, 1) = 1;
    rhs(row++) = d0[c];
    const double s = h[m - 1];
    A.block(row, 4 * (m - 1), 1, 4) << 0, 1, 2 * s, 3 * s * s;
    rhs(row++) = d1[c];
    ASSERT_EQ(row, 4 * m);
    const Eigen::VectorXd coefficients = A.fullPivLu().solve(rhs);
    for (int i = 0; i < m; ++i) {
      for (double t : {0.2, 0.5, 0.9}) {
        const double u = t * h[i];
        const double expected = coefficients(4 * i) + coefficients(4 * i + 1) * u +
                                coefficients(4 * i + 2) * u * u +
                                coefficients(4 * i + 3) * u * u * u;
        EXPECT_NEAR(curveOf(path, static_cast<std::size_t>(i)).evaluate(t)[c], expected, 1e-11);
      }
    }
  }
}

TEST(CubicSpline, SolverMeetsPosesAndSpeedsThroughWaypoints) {
  Problem problem;
  problem.name = "spline";
  problem.dim = 2;
  problem.degree = 8;
  problem.start.position = point(0, 0);
  problem.start.yaw_deg = 90;
  problem.start.speed = 2.0;
  problem.goal.position = point(6, 0);
  problem.goal.yaw_deg = -90;
  problem.waypoints = {Waypoint{point(2, 2), {}, {}, false}, Waypoint{point(4, 2), {}, {}, false}};
  const Solver& solver = *builtinSolvers().find("cubic-spline");
  const Result result = solver.solve(problem, *resolveParams(solver.parameters(), {}));
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.path.segments.size(), 3u);
  // P'(0) = v_s u_s in the first segment's own parameter (the scenario's speed convention).
  EXPECT_LE((curveOf(result.path, 0).derivative(0.0, 1) - point(0, 2)).norm(), 1e-12);
  EXPECT_LE((curveOf(result.path, 1).evaluate(0.0) - point(2, 2)).norm(), 1e-12);
  // A fixed waypoint heading is not part of the textbook spline.
  problem.waypoints[0].heading = Heading{0.0, 0.0};
  EXPECT_EQ(solver.solve(problem, *resolveParams(solver.parameters(), {})).status,
            SolveStatus::kUnsupported);
}

}  // namespace
}  // namespace smoothbench
