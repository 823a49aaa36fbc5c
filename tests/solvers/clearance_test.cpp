// Clearance of paths from circles and spheres (solvers/clearance.hpp): Bézier segments against
// brute force (dense sampling, then golden-section refinement around every sampled local
// minimum), lines and flat arcs against hand-computed closed forms (interior closest points, ends,
// tangent obstacles, centres on the axis), helix arcs against brute force and known cases, the
// pruned path minimum against the unpruned one, and the sign and edge conventions.
#include "solvers/clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "support/brute_force_clearance.hpp"
#include "support/points.hpp"
#include "support/sanitizers.hpp"

namespace smoothbench {
namespace {

using testing::bruteForceClearance;
using testing::bruteForceClosest;
using testing::point;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

BezierSegment randomBezier(std::mt19937& rng, int degree, int dim) {
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  ControlPoints points(degree + 1, dim);
  for (int i = 0; i <= degree; ++i) {
    for (int c = 0; c < dim; ++c) points(i, c) = coordinate(rng);
  }
  return BezierSegment{BezierCurve(points)};
}

Point randomPoint(std::mt19937& rng, int dim, double half_width) {
  std::uniform_real_distribution<double> coordinate(-half_width, half_width);
  Point p(dim);
  for (int c = 0; c < dim; ++c) p[c] = coordinate(rng);
  return p;
}

// The reported parameter must give the reported distance.
void expectConsistent(const Segment& segment, const Point& target, const SegmentClosestPoint& got) {
  EXPECT_GE(got.parameter, 0.0);
  EXPECT_LE(got.parameter, 1.0);
  EXPECT_NEAR((segmentPoint(segment, got.parameter) - target).norm(), got.distance,
              1e-14 * (1.0 + got.distance));
}

TEST(Clearance, BezierClosestPointsMatchBruteForceInTwoAndThreeDimensions) {
  std::mt19937 rng(20250818);
  int cases = 0;
  for (int dim : {2, 3}) {
    for (int degree = 3; degree <= 12; ++degree) {
      for (int trial = 0; trial < 12; ++trial) {
        const Segment segment = randomBezier(rng, degree, dim);
        // Targets near the curve (a perturbed curve point) and anywhere in the box.
        Point target =
            trial % 2 == 0
                ? Point(segmentPoint(segment, double(trial) / 12.0) + randomPoint(rng, dim, 0.5))
                : randomPoint(rng, dim, 6.0);
        const SegmentClosestPoint got = closestPointOnSegment(segment, target);
        const auto brute = bruteForceClosest(segment, target);
        // Never above brute force (it is a true minimum), and brute force finds it too.
        EXPECT_LE(got.distance, brute.distance + 1e-12)
            << "dim " << dim << " degree " << degree << " trial " << trial;
        EXPECT_NEAR(got.distance, brute.distance, 1e-9 * (1.0 + brute.distance))
            << "dim " << dim << " degree " << degree << " trial " << trial;
        expectConsistent(segment, target, got);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 240);
}

TEST(Clearance, BezierThroughTheTargetHasDistanceZero) {
  // A cubic passing through (1, 0.75) at t = 0.5: distance 0, found at t = 0.5.
  ControlPoints points(4, 2);
  points << 0, 0, 0, 1, 2, 1, 2, 0;
  const Segment segment = BezierSegment{BezierCurve(points)};
  const SegmentClosestPoint got = closestPointOnSegment(segment, point(1.0, 0.75));
  EXPECT_NEAR(got.distance, 0.0, 1e-15);
  EXPECT_NEAR(got.parameter, 0.5, 1e-12);
}

TEST(Clearance, BezierClosestPointAtAnEnd) {
  // Straight cubic from (0,0) to (3,0) with equally spaced control points; target behind the
  // start: closest point p0, distance |(−1, 1)|.
  ControlPoints points(4, 2);
  points << 0, 0, 1, 0, 2, 0, 3, 0;
  const Segment segment = BezierSegment{BezierCurve(points)};
  const SegmentClosestPoint got = closestPointOnSegment(segment, point(-1.0, 1.0));
  EXPECT_NEAR(got.distance, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(got.parameter, 0.0);
  // Beside the middle: perpendicular distance 2 at t = 0.5 (P(t) = (3t, 0)).
  const SegmentClosestPoint middle = closestPointOnSegment(segment, point(1.5, -2.0));
  EXPECT_NEAR(middle.distance, 2.0, 1e-15);
  EXPECT_NEAR(middle.parameter, 0.5, 1e-14);
}

TEST(Clearance, LinesHaveTheProjectionClampedToTheirEnds) {
  const Segment line = LineSegment{point(0, 0), point(4, 0)};
  const SegmentClosestPoint inside = closestPointOnSegment(line, point(1, 3));
  EXPECT_DOUBLE_EQ(inside.distance, 3.0);
  EXPECT_DOUBLE_EQ(inside.parameter, 0.25);
  const SegmentClosestPoint before = closestPointOnSegment(line, point(-2, 1));
  EXPECT_DOUBLE_EQ(before.distance, std::sqrt(5.0));
  EXPECT_EQ(before.parameter, 0.0);
  const SegmentClosestPoint after = closestPointOnSegment(line, point(7, -4));
  EXPECT_DOUBLE_EQ(after.distance, 5.0);
  EXPECT_EQ(after.parameter, 1.0);
  // 3D: line along (1, 1, 1); the target (1, 0, 2) projects to (1, 1, 1), distance √2.
  const Segment spatial = LineSegment{point(0, 0, 0), point(3, 3, 3)};
  const SegmentClosestPoint p = closestPointOnSegment(spatial, point(1, 0, 2));
  EXPECT_NEAR(p.distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p.parameter, 1.0 / 3.0, 1e-15);
  // A degenerate line (one point).
  const Segment dot = LineSegment{point(1, 1), point(1, 1)};
  EXPECT_DOUBLE_EQ(closestPointOnSegment(dot, point(4, 5)).distance, 5.0);
}

TEST(Clearance, FlatArcsHaveClosedForms) {
  // Quarter circle, centre (0,0), radius 2, from angle 0 counter-clockwise to π/2.
  const Segment arc = ArcSegment{point(0, 0), 2.0, 0.0, kPi / 2, 0.0};
  // Direction π/4 lies in the sweep: distance 3√2 − 2 at s = ½.
  const SegmentClosestPoint outside = closestPointOnSegment(arc, point(3, 3));
  EXPECT_NEAR(outside.distance, 3.0 * std::sqrt(2.0) - 2.0, 1e-15);
  EXPECT_NEAR(outside.parameter, 0.5, 1e-15);
  // Inside the circle, same direction: 2 − √2/2... target (0.5, 0.5): distance 2 − √0.5.
  const SegmentClosestPoint inside = closestPointOnSegment(arc, point(0.5, 0.5));
  EXPECT_NEAR(inside.distance, 2.0 - std::sqrt(0.5), 1e-15);
  // Direction −π/4 lies outside the sweep: the nearer end (2, 0), distance √10.
  const SegmentClosestPoint end = closestPointOnSegment(arc, point(3, -3));
  EXPECT_NEAR(end.distance, std::sqrt(10.0), 1e-15);
  EXPECT_EQ(end.parameter, 0.0);
  // The arc's centre: every point at distance 2.
  EXPECT_NEAR(closestPointOnSegment(arc, point(0, 0)).distance, 2.0, 1e-15);
  // Clockwise arc (sweep < 0) from angle π/2 to 0, same points: s runs the other way.
  const Segment clockwise = ArcSegment{point(0, 0), 2.0, kPi / 2, -kPi / 2, 0.0};
  const SegmentClosestPoint cw = closestPointOnSegment(clockwise, point(2, 2 * std::sqrt(3.0)));
  EXPECT_NEAR(cw.distance, 2.0, 1e-14);         // direction π/3, |target| = 4
  EXPECT_NEAR(cw.parameter, 1.0 / 3.0, 1e-14);  // π/2 − π/3 = π/6 of π/2
  // A full turn and more (sweep 3π) reaches every direction.
  const Segment loop = ArcSegment{point(1, 1), 1.0, 0.0, 3 * kPi, 0.0};
  EXPECT_NEAR(closestPointOnSegment(loop, point(1, -2)).distance, 2.0, 1e-14);
  // 3D arc without climb: the horizontal closed form plus the constant height offset.
  const Segment flat3 = ArcSegment{point(0, 0, 1), 2.0, 0.0, kPi / 2, 0.0};
  EXPECT_NEAR(closestPointOnSegment(flat3, point(3, 3, 5)).distance,
              std::hypot(3.0 * std::sqrt(2.0) - 2.0, 4.0), 1e-14);
}

// Fuzzer finding (tests/fuzz/dubins_solver_fuzz): a Dubins path from a pose with a finite but
// huge yaw has arcs with a start angle of that size, and the closest-point search looped forever
// (its turn counter started near 1e298, where k += 1 changes nothing). Any start angle must give
// the brute-force answer, and an arc whose start angle is a multiple of 2π away from another's is
// the same arc to the precision the angle carries.
TEST(Clearance, ArcsWithHugeStartAnglesAreSearchedInBoundedTime) {
  for (const double start : {1e300, -3e200, 1e17, 12345.678}) {
    for (const double sweep : {kPi / 3, -2.5, 7.0}) {
      const Segment arc = ArcSegment{point(1, -1), 2.0, start, sweep, 0.0};
      for (const Point& target : {point(4, 1), point(0.5, -0.5), point(-3, 2)}) {
        const SegmentClosestPoint got = closestPointOnSegment(arc, target);
        const testing::BruteForceClosest expected = testing::bruteForceClosest(arc, target);
        EXPECT_NEAR(got.distance, expected.distance, 1e-9)
            << "start " << start << ", sweep " << sweep;
      }
    }
  }
  // Where the angle is still precise: 1000 turns away from angle 0.3, the same closest point.
  const double turns = 2.0 * kPi * 1000.0;
  const Segment near = ArcSegment{point(0, 0), 2.0, 0.3, 1.0, 0.0};
  const Segment far = ArcSegment{point(0, 0), 2.0, 0.3 + turns, 1.0, 0.0};
  const SegmentClosestPoint a = closestPointOnSegment(near, point(3, 3));
  const SegmentClosestPoint b = closestPointOnSegment(far, point(3, 3));
  EXPECT_NEAR(a.distance, b.distance, 1e-11);
  EXPECT_NEAR(a.parameter, b.parameter, 1e-9);
}

TEST(Clearance, TangentObstaclesHaveClearanceZero) {
  // Circle of radius 1 at (2, 1) touches the line y = 0 at (2, 0).
  const std::vector<Obstacle> touching{{point(2, 1), 1.0}};
  Path line;
  line.dim = 2;
  line.segments.push_back(LineSegment{point(0, 0), point(4, 0)});
  const PathClearance c = pathClearance(line, touching);
  EXPECT_EQ(c.clearance, 0.0);
  EXPECT_FALSE(isCollisionFree(c.clearance)) << "touching counts as a collision";
  // Circle of radius 1 at (0, 3) touches the half circle of radius 2 about the origin at (0, 2).
  Path arc;
  arc.dim = 2;
  arc.segments.push_back(ArcSegment{point(0, 0), 2.0, 0.0, kPi, 0.0});
  const PathClearance a = pathClearance(arc, std::vector<Obstacle>{{point(0, 3), 1.0}});
  EXPECT_NEAR(a.clearance, 0.0, 1e-15);
  EXPECT_NEAR(a.parameter, 0.5, 1e-15);
}

TEST(Clearance, HelixArcsMatchBruteForceAndKnownCases) {
  // Target on the axis at height 1: every horizontal offset is R, so the minimum is R where the
  // helix passes height 1 (s = ¼ for climb 4 from z0 = 0).
  const Segment axis_case = ArcSegment{point(0, 0, 0), 2.0, 0.3, 3 * kPi, 4.0};
  const SegmentClosestPoint on_axis = closestPointOnSegment(axis_case, point(0, 0, 1));
  EXPECT_NEAR(on_axis.distance, 2.0, 1e-14);
  EXPECT_NEAR(on_axis.parameter, 0.25, 1e-12);
  // A point of the helix itself: distance 0 there.
  const Segment helix = ArcSegment{point(1, -1, 2), 1.5, -0.4, -5.0, 3.0};
  const Point on = segmentPoint(helix, 0.37);
  const SegmentClosestPoint zero = closestPointOnSegment(helix, on);
  EXPECT_NEAR(zero.distance, 0.0, 1e-12);
  EXPECT_NEAR(zero.parameter, 0.37, 1e-9);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double radius = 0.5 + 3.0 * unit(rng);
    const double sweep = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.2 + 4.0 * kPi * unit(rng));
    const double climb = (unit(rng) - 0.5) * (trial % 4 == 0 ? 0.2 : 8.0);
    const Segment arc =
        ArcSegment{randomPoint(rng, 3, 2.0), radius, 2 * kPi * unit(rng), sweep, climb};
    const Point target = randomPoint(rng, 3, 4.0);
    const SegmentClosestPoint got = closestPointOnSegment(arc, target);
    const auto brute = bruteForceClosest(arc, target, 20000);
    EXPECT_LE(got.distance, brute.distance + 1e-12) << "trial " << trial;
    EXPECT_NEAR(got.distance, brute.distance, 1e-9 * (1.0 + brute.distance)) << "trial " << trial;
    expectConsistent(arc, target, got);
  }
}

TEST(Clearance, PathMinimumMatchesBruteForceAndTheUnprunedMinimumOverEveryPair) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int trials = testing::casesToCheck(60, 20);  // support/sanitizers.hpp
  for (int trial = 0; trial < trials; ++trial) {
    const int dim = trial % 2 == 0 ? 2 : 3;
    Path path;
    path.dim = dim;
    for (int s = 0; s < 6; ++s) {
      if (s % 3 == 2) {
        path.segments.push_back(
            LineSegment{randomPoint(rng, dim, 5.0), randomPoint(rng, dim, 5.0)});
      } else if (s % 3 == 1) {
        path.segments.push_back(ArcSegment{randomPoint(rng, dim, 4.0), 0.5 + 2.0 * unit(rng),
                                           6.0 * unit(rng), 4.0 * (unit(rng) - 0.5),
                                           dim == 3 ? 2.0 * (unit(rng) - 0.5) : 0.0});
      } else {
        path.segments.push_back(randomBezier(rng, 3 + trial % 10, dim));
      }
    }
    std::vector<Obstacle> obstacles;
    for (int k = 0; k < 8; ++k) {
      obstacles.push_back({randomPoint(rng, dim, 7.0), 0.1 + 1.5 * unit(rng)});
    }
    const double expected = bruteForceClearance(path, obstacles);
    double unpruned = kInf;
    for (const Segment& segment : path.segments) {
      for (const Obstacle& obstacle : obstacles) {
        unpruned = std::min(
            unpruned, closestPointOnSegment(segment, obstacle.center).distance - obstacle.radius);
      }
    }
    const PathClearance got = pathClearance(path, obstacles);
    EXPECT_LE(got.clearance, expected + 1e-12) << "trial " << trial;
    EXPECT_NEAR(got.clearance, expected, 1e-9 * (1.0 + std::abs(expected))) << "trial " << trial;
    EXPECT_EQ(got.clearance, unpruned) << "pruning must not change the minimum, trial " << trial;
    // Where it occurs: that point is clearance + r from that obstacle's centre.
    ASSERT_GE(got.segment, 0);
    ASSERT_GE(got.obstacle, 0);
    const Obstacle& hit = obstacles[static_cast<size_t>(got.obstacle)];
    const Point where =
        segmentPoint(path.segments[static_cast<size_t>(got.segment)], got.parameter);
    EXPECT_NEAR((where - hit.center).norm() - hit.radius, got.clearance, 1e-12);
  }
}

TEST(Clearance, SignConventionsAndEdgeCases) {
  Path path;
  path.dim = 2;
  path.segments.push_back(LineSegment{point(0, 0), point(10, 0)});
  // Inside: the line passes 0.25 from the centre of a circle of radius 1: clearance −0.75.
  const PathClearance inside = pathClearance(path, std::vector<Obstacle>{{point(5, 0.25), 1.0}});
  EXPECT_DOUBLE_EQ(inside.clearance, -0.75);
  EXPECT_FALSE(isCollisionFree(inside.clearance));
  EXPECT_EQ(inside.segment, 0);
  EXPECT_DOUBLE_EQ(inside.parameter, 0.5);
  // Outside: 2 from the centre of a circle of radius 0.5, the nearer of two obstacles.
  const PathClearance outside =
      pathClearance(path, std::vector<Obstacle>{{point(3, 5), 1.0}, {point(7, -2), 0.5}});
  EXPECT_DOUBLE_EQ(outside.clearance, 1.5);
  EXPECT_EQ(outside.obstacle, 1);
  EXPECT_TRUE(isCollisionFree(outside.clearance));
  // No obstacles: +inf (nothing to hit), collision-free.
  const PathClearance none = pathClearance(path, {});
  EXPECT_EQ(none.clearance, kInf);
  EXPECT_EQ(none.segment, -1);
  EXPECT_EQ(none.obstacle, -1);
  EXPECT_TRUE(isCollisionFree(none.clearance));
  // Dimension mismatch or non-finite coordinates: NaN, never a number.
  EXPECT_TRUE(
      std::isnan(pathClearance(path, std::vector<Obstacle>{{point(1, 1, 1), 1.0}}).clearance));
  Path broken = path;
  broken.segments[0] = LineSegment{point(0, std::nan("")), point(1, 1)};
  EXPECT_TRUE(
      std::isnan(pathClearance(broken, std::vector<Obstacle>{{point(1, 1), 1.0}}).clearance));
  EXPECT_FALSE(isCollisionFree(std::nan("")));
  // Points.
  int which = -2;
  EXPECT_DOUBLE_EQ(pointClearance(point(0, 0), std::vector<Obstacle>{{point(3, 4), 2.0}}, &which),
                   3.0);
  EXPECT_EQ(which, 0);
  EXPECT_EQ(pointClearance(point(0, 0), {}, &which), kInf);
  EXPECT_EQ(which, -1);
}

}  // namespace
}  // namespace smoothbench
