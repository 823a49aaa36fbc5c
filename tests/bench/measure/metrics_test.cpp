#include "bench/measure/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "solvers/clearance.hpp"
#include "solvers/quadrature.hpp"
#include "support/brute_force_clearance.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

constexpr double kPi = std::numbers::pi;

Problem problem2(Point start, double start_yaw, Point goal, double goal_yaw) {
  Problem problem;
  problem.dim = 2;
  problem.start.position = start;
  problem.start.yaw_deg = start_yaw;
  problem.goal.position = goal;
  problem.goal.yaw_deg = goal_yaw;
  return problem;
}

ArcSegment arc2(double cx, double cy, double radius, double start_angle, double sweep) {
  return ArcSegment{point(cx, cy), radius, start_angle, sweep, 0.0};
}

// Left quarter turn (radius 2) from (0,0) heading +x, straight 3 north, right quarter turn
// (radius 1) to (3,6) heading +x.
Path arcLineArc() {
  Path path;
  path.dim = 2;
  path.segments.push_back(arc2(0, 2, 2, -kPi / 2, kPi / 2));
  path.segments.push_back(LineSegment{point(2, 2), point(2, 5)});
  path.segments.push_back(arc2(3, 5, 1, kPi, -kPi / 2));
  return path;
}

TEST(Metrics, ArcLineArcKnownAnswers) {
  const PathMetrics m = computeMetrics(arcLineArc(), problem2(point(0, 0), 0, point(3, 6), 0));
  EXPECT_NEAR(m.length, 1.5 * kPi + 3.0, 1e-14);
  EXPECT_EQ(m.length_error_estimate, 0.0);
  EXPECT_NEAR(m.max_curvature, 1.0, 1e-15);
  EXPECT_NEAR(m.max_curvature_t, 2.0, 1e-15);
  EXPECT_NEAR(m.bending_energy, 0.25 * kPi + 0.5 * kPi, 1e-14);
  EXPECT_NEAR(m.total_curvature, kPi, 1e-14);
  EXPECT_FALSE(m.e1.has_value());
  EXPECT_FALSE(m.e2.has_value());
  EXPECT_FALSE(m.e3.has_value());
  EXPECT_FALSE(m.min_speed.has_value());
  EXPECT_EQ(m.curvature_jumps, 2);  // ½ → 0 and 0 → 1: both G2 breaks
  EXPECT_NEAR(m.max_curvature_jump, 1.0, 1e-14);
  EXPECT_NEAR(m.max_tangent_jump_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.max_join_gap, 0.0, 1e-15);
  EXPECT_NEAR(m.start_position_error, 0.0, 1e-15);
  EXPECT_NEAR(m.goal_position_error, 0.0, 1e-15);
  EXPECT_NEAR(m.start_heading_error_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.goal_heading_error_deg, 0.0, 1e-12);
}

TEST(Metrics, EndPoseErrors) {
  // Goal 0.5 m off in y and 10° off in heading; start heading 90° off.
  const PathMetrics m = computeMetrics(arcLineArc(), problem2(point(0, 0), 90, point(3, 6.5), -10));
  EXPECT_NEAR(m.start_position_error, 0.0, 1e-15);
  EXPECT_NEAR(m.goal_position_error, 0.5, 1e-15);
  EXPECT_NEAR(m.start_heading_error_deg, 90.0, 1e-12);
  EXPECT_NEAR(m.goal_heading_error_deg, 10.0, 1e-12);
}

TEST(Metrics, SJoinOfEqualRadiiIsACurvatureJump) {
  // Left half-turn then right half-turn of the same radius: |κ| is continuous, κ·N is not.
  Path path;
  path.dim = 2;
  path.segments.push_back(arc2(0, 1, 1, -kPi / 2, kPi / 2));  // (0,0) → (1,1) heading +y
  path.segments.push_back(arc2(2, 1, 1, kPi, -kPi / 2));      // (1,1) → (2,2) heading +x
  const PathMetrics m = computeMetrics(path, problem2(point(0, 0), 0, point(2, 2), 0));
  EXPECT_EQ(m.curvature_jumps, 1);
  EXPECT_NEAR(m.max_curvature_jump, 2.0, 1e-14);
  EXPECT_NEAR(m.max_tangent_jump_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.length, kPi, 1e-14);
}

TEST(Metrics, CornerAndGap) {
  Path path;
  path.dim = 2;
  path.segments.push_back(LineSegment{point(0, 0), point(1, 0)});
  path.segments.push_back(LineSegment{point(1, 0.25), point(1, 2)});
  const PathMetrics m = computeMetrics(path, problem2(point(0, 0), 0, point(1, 2), 90));
  EXPECT_NEAR(m.max_tangent_jump_deg, 90.0, 1e-12);
  EXPECT_NEAR(m.max_join_gap, 0.25, 1e-15);
  EXPECT_EQ(m.curvature_jumps, 0);
  EXPECT_EQ(m.max_curvature, 0.0);
  EXPECT_NEAR(m.length, 2.75, 1e-15);
}

TEST(Metrics, HelixArcIn3d) {
  // Radius 2, half a turn, climbing 3: κ = a/(a² + b²) with b = 3/π, length √((2π)² + 3²).
  ArcSegment helix{Point::Zero(3), 2.0, 0.0, kPi, 3.0};
  Path path;
  path.dim = 3;
  path.segments.push_back(helix);
  Problem problem;
  problem.dim = 3;
  problem.start.position = Point::Zero(3);
  problem.start.position(0) = 2.0;
  problem.start.yaw_deg = 90.0;
  problem.start.pitch_deg = std::atan2(3.0, 2.0 * kPi) * 180.0 / kPi;
  problem.goal.position = Point::Zero(3);
  problem.goal.position << -2.0, 0.0, 3.0;
  problem.goal.yaw_deg = -90.0;
  problem.goal.pitch_deg = problem.start.pitch_deg;
  const PathMetrics m = computeMetrics(path, problem);
  const double b = 3.0 / kPi;
  const double kappa = 2.0 / (4.0 + b * b);
  const double length = std::hypot(2 * kPi, 3.0);
  EXPECT_NEAR(m.max_curvature, kappa, 1e-15);
  EXPECT_NEAR(m.length, length, 1e-14);
  EXPECT_NEAR(m.bending_energy, kappa * kappa * length, 1e-14);
  EXPECT_NEAR(m.start_position_error, 0.0, 1e-15);
  EXPECT_NEAR(m.goal_position_error, 0.0, 1e-14);
  EXPECT_NEAR(m.start_heading_error_deg, 0.0, 1e-10);
  EXPECT_NEAR(m.goal_heading_error_deg, 0.0, 1e-10);
}

// y = a x² on [−0.5, 1] as a quadratic Bézier, elevated to degree 6.
BezierCurve parabolaDegree6(double a) {
  const double x0 = -0.5, x1 = 1.0;
  ControlPoints p(3, 2);
  p << x0, a * x0 * x0, 0.5 * (x0 + x1), a * x0 * x1, x1, a * x1 * x1;
  BezierCurve curve(p);
  while (curve.degree() < 6) curve = curve.elevated();
  return curve;
}

TEST(Metrics, SingleBezierKnownAnswersAndInternalEnergies) {
  const double a = 1.5;
  const BezierCurve curve = parabolaDegree6(a);
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{curve});
  const PathMetrics m = computeMetrics(
      path, problem2(point(-0.5, a * 0.25), std::atan2(-a, 1.0) * 180.0 / kPi,  // slope 2ax
                     point(1.0, a), std::atan2(2 * a, 1.0) * 180.0 / kPi));
  // Length: 1.5 · ∫ √(1 + 4a²x²) dx over [−0.5, 1] / 1.5 = F(1) − F(−0.5), F the antiderivative.
  auto antiderivative = [a](double x) {
    const double u = 2 * a * x;
    return (u * std::sqrt(1 + u * u) + std::asinh(u)) / (4 * a);
  };
  const double length = antiderivative(1.0) - antiderivative(-0.5);
  EXPECT_NEAR(m.length, length, 1e-12 * length);
  EXPECT_LT(m.length_error_estimate, 1e-12 * length);
  EXPECT_NEAR(m.max_curvature, 2 * a, 1e-12);
  EXPECT_NEAR(m.max_curvature_t, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.total_curvature, std::atan(2 * a) + std::atan(a), 1e-12);
  EXPECT_NEAR(*m.min_speed, 1.5, 1e-12);
  EXPECT_NEAR(m.start_heading_error_deg, 0.0, 1e-10);
  EXPECT_NEAR(m.goal_heading_error_deg, 0.0, 1e-10);
  EXPECT_EQ(m.curvature_jumps, 0);
  // E_k = ∫0^1 |P^(k)|² dt by Gauss–Legendre (exact for these polynomial integrands).
  const QuadratureRule& rule = gaussLegendreRule(10, 1);
  double e[3] = {0, 0, 0};
  for (size_t q = 0; q < rule.nodes.size(); ++q)
    for (int k = 1; k <= 3; ++k)
      e[k - 1] += rule.weights[q] * curve.derivative(rule.nodes[q], k).squaredNorm();
  ASSERT_TRUE(m.e1 && m.e2 && m.e3);
  EXPECT_NEAR(*m.e1, e[0], 1e-12 * e[0]);
  EXPECT_NEAR(*m.e2, e[1], 1e-12 * e[1]);
  EXPECT_NEAR(*m.e3, e[2], 1e-12 * std::max(1.0, e[2]));
  // The parabola's P'' is constant and P''' vanishes (up to elevation rounding).
  EXPECT_NEAR(*m.e2, std::pow(2 * a * 1.5 * 1.5, 2), 1e-11);  // y'' = 2a·1.5²
  EXPECT_NEAR(*m.e3, 0.0, 1e-10);
}

TEST(Metrics, C2JoinedBeziersHaveNoJumpsAndG1OnlyHasOne) {
  ControlPoints p(6, 2);
  p << 0, 0, 1, 0, 2, 1, 3, 1, 4, 0.5, 5, 0;
  const int n = 5;
  // eq. 11 of the paper: q0 = p_n, q1 = 2p_n − p_{n−1}, q2 = 4p_n − 4p_{n−1} + p_{n−2}.
  ControlPoints q(6, 2);
  q.row(0) = p.row(n);
  q.row(1) = 2 * p.row(n) - p.row(n - 1);
  q.row(2) = 4 * p.row(n) - 4 * p.row(n - 1) + p.row(n - 2);
  q.row(3) << 8, 1;
  q.row(4) << 9, 2;
  q.row(5) << 10, 2;
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{BezierCurve(p)});
  path.segments.push_back(BezierSegment{BezierCurve(q)});
  const Problem problem = problem2(point(0, 0), 0, point(10, 2), 0);
  const PathMetrics smooth = computeMetrics(path, problem);
  EXPECT_EQ(smooth.curvature_jumps, 0);
  EXPECT_LT(smooth.max_curvature_jump, 1e-12);
  EXPECT_LT(smooth.max_tangent_jump_deg, 1e-12);
  EXPECT_GE(smooth.max_curvature_t, 0.0);
  EXPECT_LE(smooth.max_curvature_t, 2.0);
  EXPECT_TRUE(smooth.e1.has_value());
  EXPECT_NEAR(smooth.length,
              computeMetrics(Path{2, {path.segments[0]}}, problem).length +
                  computeMetrics(Path{2, {path.segments[1]}}, problem).length,
              1e-13);

  q.row(2) << 6.5, -1.5;  // q0, q1 unchanged (G1 kept), P''(0) moved: a G2 break
  path.segments[1] = BezierSegment{BezierCurve(q)};
  const PathMetrics g1 = computeMetrics(path, problem);
  EXPECT_EQ(g1.curvature_jumps, 1);
  EXPECT_LT(g1.max_tangent_jump_deg, 1e-12);
  EXPECT_GT(g1.max_curvature_jump, 1e-3);
}

// Two Bézier segments on one tilted line, with uneven control-point spacing: κ = 0 on both sides
// except for rounding (the points are not exactly collinear in binary), so the jump threshold's
// absolute part, tol·(1 + κ), is what keeps a rounding-sized difference from counting as a jump;
// a purely relative threshold tol·κ would count it. Lines (P'' = 0) cannot show this.
TEST(Metrics, CollinearBeziersWithUnevenSpacingHaveNoCurvatureJump) {
  const Point origin = point(0.1, 0.7);
  const Point direction = point(std::cos(0.3), std::sin(0.3));
  const auto along = [&](std::initializer_list<double> offsets) {
    ControlPoints points(static_cast<Eigen::Index>(offsets.size()), 2);
    Eigen::Index row = 0;
    for (const double s : offsets) points.row(row++) = (origin + s * direction).transpose();
    return BezierCurve(points);
  };
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{along({0.0, 0.13, 0.71, 1.0})});
  path.segments.push_back(BezierSegment{along({1.0, 1.37, 1.41, 2.9})});
  const Problem problem =
      problem2(origin, 0.3 * 180 / kPi, origin + 2.9 * direction, 0.3 * 180 / kPi);
  const PathMetrics metrics = computeMetrics(path, problem);
  // The construction is meaningful only if rounding leaves a nonzero curvature at the join.
  ASSERT_GT(metrics.max_curvature_jump, 0.0) << "the points came out exactly collinear";
  EXPECT_LT(metrics.max_curvature_jump, 1e-12);
  EXPECT_EQ(metrics.curvature_jumps, 0);
  EXPECT_LT(metrics.max_tangent_jump_deg, 1e-9);
  EXPECT_LT(metrics.max_curvature, 1e-12);
}

TEST(Metrics, StoppedStartUsesFirstNonVanishingDerivative) {
  // p0 = p1: P'(0) = 0; the curve still leaves along p2 − p0 = (1, 1), i.e. 45°.
  ControlPoints p(4, 2);
  p << 0, 0, 0, 0, 1, 1, 3, 1;
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{BezierCurve(p)});
  const PathMetrics m = computeMetrics(path, problem2(point(0, 0), 45, point(3, 1), 0));
  EXPECT_NEAR(m.start_heading_error_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.goal_heading_error_deg, 0.0, 1e-12);
  EXPECT_NEAR(*m.min_speed, 0.0, 1e-15);
  // κ ~ 1/t near the stop (P''(0) × P'''(0) ≠ 0), so ∫κ² ds = ∫ dt/t diverges: both +inf, exactly.
  EXPECT_TRUE(std::isinf(m.max_curvature));
  EXPECT_TRUE(std::isinf(m.bending_energy));
  EXPECT_TRUE(std::isfinite(m.total_curvature));
  EXPECT_EQ(m.inaccuracy, "");
}

TEST(Metrics, InaccuracyNamesTheMetricTheSegmentAndTheReason) {
  // Segment 0 ordinary, segment 1 a near-cusp whose speed dips to 1.8e−13 of its hodograph scale
  // (below the 1e−10 the metrics resolve).
  ControlPoints ordinary(4, 2), near_cusp(4, 2);
  ordinary << -3, 0, -2, 0.5, -1, 0.5, 0, 0;
  near_cusp << 0, 0, 1, 1, 0, 1, 1 + 1e-12, 0;
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{BezierCurve(ordinary)});
  const Problem problem = problem2(point(-3, 0), 0, point(1, 0), 0);
  EXPECT_EQ(computeMetrics(path, problem).inaccuracy, "");
  EXPECT_EQ(computeMetrics(arcLineArc(), problem).inaccuracy, "");
  path.segments.push_back(BezierSegment{BezierCurve(near_cusp)});
  const PathMetrics m = computeMetrics(path, problem);
  for (const char* metric : {"max_curvature = ", "bending_energy = ", "total_curvature = "}) {
    EXPECT_NE(m.inaccuracy.find(metric), std::string::npos) << metric << " in " << m.inaccuracy;
  }
  EXPECT_EQ(m.inaccuracy.find("length"), std::string::npos) << m.inaccuracy;
  EXPECT_NE(m.inaccuracy.find("on segment 1: near-cusp at t = 0.5"), std::string::npos)
      << m.inaccuracy;
  EXPECT_EQ(m.inaccuracy.find("segment 0"), std::string::npos) << m.inaccuracy;
  EXPECT_GT(m.max_curvature, 1e24);
  EXPECT_NEAR(m.max_curvature_t, 1.5, 1e-9);
}

// Clearance and collision_free (obstacles): closed forms on lines and arcs, touching counts as a
// collision, +inf and collision-free without obstacles.
TEST(Metrics, ClearanceOfLinesAndArcsHasClosedForms) {
  Problem problem = problem2(point(0, 0), 0, point(3, 6), 0);
  const Path path = arcLineArc();  // quarter turn about (0, 2), line x = 2 from y 2 to 5, ...
  // Metrics without obstacles: nothing to hit.
  const PathMetrics none = computeMetrics(path, problem);
  EXPECT_EQ(none.clearance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(none.collision_free, true);
  // A circle about (2.5, 3.5) of radius 0.25: 0.5 − 0.25 from the line x = 2.
  problem.obstacles = {{point(2.5, 3.5), 0.25}};
  const PathMetrics clear = computeMetrics(path, problem);
  EXPECT_DOUBLE_EQ(clear.clearance, 0.25);
  EXPECT_EQ(clear.collision_free, true);
  // Radius 0.5: it touches the line, which counts as a collision.
  problem.obstacles = {{point(2.5, 3.5), 0.5}};
  const PathMetrics touching = computeMetrics(path, problem);
  EXPECT_DOUBLE_EQ(touching.clearance, 0.0);
  EXPECT_EQ(touching.collision_free, false);
  // A circle about the first arc's centre (0, 2), radius 1.5: 2 − 1.5 = 0.5 from the arc; another
  // about (3, 5.4), radius 0.8, overlapping the last arc (centre (3, 5), radius 1) by 0.2.
  problem.obstacles = {{point(0, 2), 1.5}, {point(3, 5.4), 0.8}};
  const PathMetrics inside = computeMetrics(path, problem);
  EXPECT_NEAR(inside.clearance, -0.2, 1e-15);
  EXPECT_EQ(inside.collision_free, false);
}

// Solver-independent: on random Bézier chains among random obstacles collision_free is exactly
// the sign of clearance, and clearance is the brute-force minimum.
TEST(Metrics, CollisionFreeIsTheSignOfClearance) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int collisions = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int dim = trial % 2 == 0 ? 2 : 3;
    Problem problem;
    problem.dim = dim;
    problem.start.position = Point::Zero(dim);
    problem.goal.position = Point::Constant(dim, 6.0);
    Path path;
    path.dim = dim;
    for (int s = 0; s < 3; ++s) {
      ControlPoints points(7, dim);
      for (int i = 0; i <= 6; ++i) {
        for (int c = 0; c < dim; ++c) points(i, c) = 2.0 * s + (i / 3.0) + (unit(rng) - 0.5);
      }
      path.segments.push_back(BezierSegment{BezierCurve(points)});
    }
    for (int k = 0; k < 3; ++k) {
      Point c(dim);
      for (int j = 0; j < dim; ++j) c[j] = 7.0 * unit(rng) - 0.5;
      problem.obstacles.push_back({c, 0.2 + 0.8 * unit(rng)});
    }
    const PathMetrics m = computeMetrics(path, problem);
    EXPECT_EQ(m.collision_free, std::optional<bool>(m.clearance > 0.0)) << "trial " << trial;
    EXPECT_EQ(m.clearance, pathClearance(path, problem.obstacles).clearance) << "trial " << trial;
    EXPECT_NEAR(m.clearance, testing::bruteForceClearance(path, problem.obstacles), 1e-9)
        << "trial " << trial;
    collisions += m.collision_free.value_or(true) ? 0 : 1;
  }
  EXPECT_GT(collisions, 5) << "the random scenes should include collisions";
  EXPECT_LT(collisions, 35) << "and collision-free paths";
}

// The three zero-length cases of issue 24 (found by a 50-digit audit), against their true values.
// An arc of sweep 0 with a climb is a vertical line: κ = 0, not 1/radius.
TEST(Metrics, ArcOfSweepZeroWithAClimbIsStraight) {
  Path path;
  path.dim = 3;
  path.segments.push_back(ArcSegment{point(0, 0, 0), 1.0, 0.3, 0.0, 5.0});
  Problem problem;
  problem.dim = 3;
  problem.start.position = point(1.0 * std::cos(0.3), 1.0 * std::sin(0.3), 0.0);
  problem.start.pitch_deg = 90.0;
  problem.goal.position = point(1.0 * std::cos(0.3), 1.0 * std::sin(0.3), 5.0);
  problem.goal.pitch_deg = 90.0;
  const PathMetrics m = computeMetrics(path, problem);
  EXPECT_EQ(m.max_curvature, 0.0);
  EXPECT_EQ(m.bending_energy, 0.0);
  EXPECT_EQ(m.total_curvature, 0.0);
  EXPECT_NEAR(m.length, 5.0, 1e-15);
  EXPECT_NEAR(m.goal_position_error, 0.0, 1e-15);
}

// line (0,0)→(1,0), a zero-length piece at (1,0), line (1,0)→(1,1): the corner is 90° and its
// three-point curvature √2 (the circle through (0,0), (1,0), (1,1)), whatever the middle piece is.
TEST(Metrics, ZeroLengthPieceDoesNotHideACorner) {
  ControlPoints still(5, 2);
  still.rowwise() = point(1, 0).transpose();
  const Segment middles[] = {LineSegment{point(1, 0), point(1, 0)},
                             BezierSegment{BezierCurve(still)}, arc2(1, 0.5, 0.5, -kPi / 2, 0.0)};
  for (const Segment& middle : middles) {
    SCOPED_TRACE(std::string(segmentTypeName(middle)));
    ASSERT_TRUE(isZeroLengthSegment(middle));
    Path path;
    path.dim = 2;
    path.segments.push_back(LineSegment{point(0, 0), point(1, 0)});
    path.segments.push_back(middle);
    path.segments.push_back(LineSegment{point(1, 0), point(1, 1)});
    const PathMetrics m = computeMetrics(path, problem2(point(0, 0), 0, point(1, 1), 90));
    EXPECT_NEAR(m.max_tangent_jump_deg, 90.0, 1e-12);
    ASSERT_TRUE(m.discrete_max_curvature);
    EXPECT_NEAR(*m.discrete_max_curvature, std::sqrt(2.0), 1e-14);
    EXPECT_EQ(m.max_curvature, 0.0);
    EXPECT_EQ(m.curvature_jumps, 0);
    EXPECT_NEAR(m.length, 2.0, 1e-15);
    EXPECT_LT(m.max_join_gap, 1e-15);  // the arc's ends are at (1, 0) to rounding
  }
}

// line, arc of sweep 0 (radius 0.5), line, all along one straight: κ = 0 everywhere, no jumps, no
// kink; a zero-length piece at either end leaves the end headings to its neighbour.
TEST(Metrics, ArcOfSweepZeroOnAStraightHasNoCurvature) {
  Path path;
  path.dim = 2;
  path.segments.push_back(LineSegment{point(0, 0), point(1, 0)});
  path.segments.push_back(arc2(1, 0.5, 0.5, -kPi / 2, 0.0));
  path.segments.push_back(LineSegment{point(1, 0), point(3, 0)});
  path.segments.push_back(LineSegment{point(3, 0), point(3, 0)});
  const PathMetrics m = computeMetrics(path, problem2(point(0, 0), 0, point(3, 0), 0));
  EXPECT_EQ(m.max_curvature, 0.0);
  EXPECT_EQ(m.bending_energy, 0.0);
  EXPECT_EQ(m.curvature_jumps, 0);
  EXPECT_EQ(m.max_curvature_jump, 0.0);
  EXPECT_EQ(m.max_tangent_jump_deg, 0.0);
  EXPECT_NEAR(m.goal_heading_error_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.length, 3.0, 1e-15);
}

// Curvatures of order 1e−6 1/m (radii of 1e6 m and more): a 100 % jump counts however small κ is.
TEST(Metrics, CurvatureJumpThresholdIsRelativeForSmallCurvature) {
  const double radius = 2e6;  // κ = 5e−7 1/m
  Path line_arc;
  line_arc.dim = 2;
  line_arc.segments.push_back(LineSegment{point(-1, 0), point(0, 0)});
  line_arc.segments.push_back(arc2(0, radius, radius, -kPi / 2, 1e-6));
  const PathMetrics a = computeMetrics(line_arc, problem2(point(-1, 0), 0, point(2, 1e-6), 0));
  EXPECT_EQ(a.curvature_jumps, 1);
  EXPECT_NEAR(a.max_curvature_jump, 5e-7, 1e-20);
  EXPECT_LT(a.max_tangent_jump_deg, 1e-12);

  // Radius 1e6 into 2e6, tangent at (0, 0): κ 1e−6 → 5e−7, a jump of 5e−7 (100 % of the smaller).
  Path arc_arc;
  arc_arc.dim = 2;
  arc_arc.segments.push_back(arc2(0, 1e6, 1e6, -kPi / 2 - 1e-6, 1e-6));
  arc_arc.segments.push_back(arc2(0, radius, radius, -kPi / 2, 1e-6));
  const PathMetrics b = computeMetrics(arc_arc, problem2(point(-1, 0), 0, point(2, 1e-6), 0));
  EXPECT_EQ(b.curvature_jumps, 1);
  EXPECT_NEAR(b.max_curvature_jump, 5e-7, 1e-19);
  // The same radius on both sides: no jump (only rounding, ~1e−16 of κ).
  arc_arc.segments[0] = arc2(0, radius, radius, -kPi / 2 - 1e-6, 1e-6);
  const PathMetrics c = computeMetrics(arc_arc, problem2(point(-1, 0), 0, point(2, 1e-6), 0));
  EXPECT_EQ(c.curvature_jumps, 0);
  EXPECT_LT(c.max_curvature_jump, 1e-18);
  // The rule itself: relative to the larger κ, floored at 1e−3 of the sides' |P''|/|P'|².
  EXPECT_DOUBLE_EQ(curvatureJumpThreshold(5e-7, 0.0, 5e-7), 5e-13);
  EXPECT_DOUBLE_EQ(curvatureJumpThreshold(0.0, 0.0, 2.0), 2e-9);
  EXPECT_EQ(curvatureJumpThreshold(0.0, 0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace smoothbench

namespace smoothbench {
namespace {

// A path's additive metrics are the sums of its segments' own (each measured as a one-segment
// path), its minimum speed the least of theirs: checked on three Bézier segments of different
// lengths, so a metric that keeps only one segment's value (the last, the first, the largest)
// differs.
TEST(Metrics, AdditiveMetricsAreSumsOverTheSegments) {
  std::vector<ControlPoints> pieces(3, ControlPoints(4, 2));
  pieces[0] << 0.0, 0.0, 1.0, 0.5, 2.0, -0.5, 3.0, 0.0;
  pieces[1] << 3.0, 0.0, 4.0, 0.5, 6.0, 3.0, 7.0, 2.0;
  pieces[2] << 7.0, 2.0, 7.5, 1.5, 8.0, 1.8, 8.2, 2.4;
  Path path;
  path.dim = 2;
  Problem problem;
  problem.dim = 2;
  problem.start.position = testing::point(0.0, 0.0);
  problem.goal.position = testing::point(8.2, 2.4);
  double length = 0.0, error = 0.0, bending = 0.0, turning = 0.0, e1 = 0.0, e2 = 0.0, e3 = 0.0;
  double min_speed = std::numeric_limits<double>::infinity();
  std::vector<double> errors;
  for (const ControlPoints& points : pieces) {
    Path one;
    one.dim = 2;
    one.segments.push_back(BezierSegment{BezierCurve(points)});
    path.segments.push_back(BezierSegment{BezierCurve(points)});
    const PathMetrics m = computeMetrics(one, problem);
    length += m.length;
    error += m.length_error_estimate;
    errors.push_back(m.length_error_estimate);
    bending += m.bending_energy;
    turning += m.total_curvature;
    e1 += *m.e1;
    e2 += *m.e2;
    e3 += *m.e3;
    min_speed = std::min(min_speed, *m.min_speed);
  }
  // The error estimates differ, so a sum is not any one of them.
  ASSERT_GT(errors[0], 0.0);
  ASSERT_NE(errors[0], errors[2]);
  const PathMetrics all = computeMetrics(path, problem);
  EXPECT_NEAR(all.length, length, 1e-12 * length);
  EXPECT_NEAR(all.length_error_estimate, error, 1e-6 * error);
  EXPECT_NEAR(all.bending_energy, bending, 1e-12 * bending);
  EXPECT_NEAR(all.total_curvature, turning, 1e-12 * turning);
  EXPECT_NEAR(*all.e1, e1, 1e-12 * e1);
  EXPECT_NEAR(*all.e2, e2, 1e-12 * e2);
  EXPECT_NEAR(*all.e3, e3, 1e-12 * e3);
  EXPECT_EQ(*all.min_speed, min_speed);
}

}  // namespace
}  // namespace smoothbench
