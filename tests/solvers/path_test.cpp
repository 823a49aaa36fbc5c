#include "solvers/path.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace smoothbench {
namespace {

constexpr double kPi = std::numbers::pi;

Point vec(std::initializer_list<double> values) {
  Point p(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) p(i++) = v;
  return p;
}

// Polyline length with n and 2n chords, Richardson-extrapolated (error O(h⁴)).
double chordLength(const Segment& segment, int chords) {
  auto sum = [&](int n) {
    double total = 0.0;
    for (int i = 0; i < n; ++i)
      total += (segmentPoint(segment, (i + 1.0) / n) - segmentPoint(segment, 1.0 * i / n)).norm();
    return total;
  };
  return (4.0 * sum(2 * chords) - sum(chords)) / 3.0;
}

// κ from central-difference derivatives of the positions.
double finiteDifferenceCurvature(const Segment& segment, double s) {
  const double h = 1e-4;
  const Point d1 = (segmentPoint(segment, s + h) - segmentPoint(segment, s - h)) / (2 * h);
  const Point d2 =
      (segmentPoint(segment, s + h) - 2 * segmentPoint(segment, s) + segmentPoint(segment, s - h)) /
      (h * h);
  const double cross = d1.size() == 2 ? std::abs(d1(0) * d2(1) - d1(1) * d2(0))
                                      : Eigen::Vector3d(d1).cross(Eigen::Vector3d(d2)).norm();
  return cross / std::pow(d1.norm(), 3);
}

TEST(Path, ArcPointsTangentsCurvatureLength2d) {
  // Right-hand quarter turn: centre (1, 2), radius 3, from angle π/2 down to 0.
  const Segment arc = ArcSegment{vec({1, 2}), 3.0, kPi / 2, -kPi / 2, 0.0};
  EXPECT_EQ(segmentTypeName(arc), "arc");
  EXPECT_EQ(segmentDim(arc), 2);
  EXPECT_LT((segmentPoint(arc, 0.0) - vec({1, 5})).norm(), 1e-15);
  EXPECT_LT((segmentPoint(arc, 1.0) - vec({4, 2})).norm(), 1e-15);
  EXPECT_LT((segmentPoint(arc, 0.5) - vec({1 + 3 / std::sqrt(2.0), 2 + 3 / std::sqrt(2.0)})).norm(),
            1e-15);
  EXPECT_LT((segmentUnitTangent(arc, 0.0) - vec({1, 0})).norm(), 1e-15);  // clockwise: +x
  EXPECT_LT((segmentUnitTangent(arc, 1.0) - vec({0, -1})).norm(), 1e-15);
  EXPECT_NEAR(segmentCurvature(arc, 0.3), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(segmentCurvature(arc, 0.3), finiteDifferenceCurvature(arc, 0.3), 1e-6);
  EXPECT_NEAR(segmentLength(arc), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(segmentLength(arc), chordLength(arc, 2000), 1e-11);
}

TEST(Path, HelixIn3d) {
  // Radius 2, one full left turn, climbing 5: κ = a/(a² + b²), b = 5/(2π).
  const Segment helix = ArcSegment{vec({0, 0, 1}), 2.0, 0.0, 2 * kPi, 5.0};
  EXPECT_EQ(segmentDim(helix), 3);
  EXPECT_LT((segmentPoint(helix, 0.0) - vec({2, 0, 1})).norm(), 1e-15);
  EXPECT_LT((segmentPoint(helix, 1.0) - vec({2, 0, 6})).norm(), 1e-14);
  EXPECT_LT((segmentPoint(helix, 0.25) - vec({0, 2, 2.25})).norm(), 1e-15);
  const double b = 5.0 / (2 * kPi);
  EXPECT_NEAR(segmentCurvature(helix, 0.7), 2.0 / (4.0 + b * b), 1e-15);
  EXPECT_NEAR(segmentCurvature(helix, 0.7), finiteDifferenceCurvature(helix, 0.7), 1e-6);
  EXPECT_NEAR(segmentLength(helix), std::hypot(4 * kPi, 5.0), 1e-14);
  EXPECT_NEAR(segmentLength(helix), chordLength(helix, 2000), 1e-10);
  const Point tangent = segmentUnitTangent(helix, 0.0);
  EXPECT_NEAR(tangent.norm(), 1.0, 1e-15);
  EXPECT_NEAR(tangent(2), 5.0 / std::hypot(4 * kPi, 5.0), 1e-15);
  EXPECT_NEAR(tangent(0), 0.0, 1e-15);
}

TEST(Path, Line) {
  const Segment line = LineSegment{vec({1, 1, 1}), vec({4, 5, 1})};
  EXPECT_EQ(segmentTypeName(line), "line");
  EXPECT_LT((segmentPoint(line, 0.5) - vec({2.5, 3, 1})).norm(), 1e-15);
  EXPECT_LT((segmentUnitTangent(line, 0.2) - vec({0.6, 0.8, 0})).norm(), 1e-15);
  EXPECT_EQ(segmentCurvature(line, 0.2), 0.0);
  EXPECT_NEAR(segmentLength(line), 5.0, 1e-15);
}

TEST(Path, BezierSegmentAndPathEnds) {
  ControlPoints p(4, 2);
  p << 0, 0, 1, 0, 2, 1, 2, 2;
  const BezierCurve curve(p);
  const Segment bezier = BezierSegment{curve};
  EXPECT_EQ(segmentTypeName(bezier), "bezier");
  EXPECT_LT((segmentPoint(bezier, 0.4) - curve.evaluate(0.4)).norm(), 1e-15);
  EXPECT_LT((segmentUnitTangent(bezier, 1.0) - vec({0, 1})).norm(), 1e-15);
  EXPECT_NEAR(segmentCurvature(bezier, 0.4), finiteDifferenceCurvature(bezier, 0.4), 1e-6);
  EXPECT_NEAR(segmentLength(bezier), chordLength(bezier, 4000), 1e-11);
  // A curve stopped at its start has no tangent there: returned as zero.
  ControlPoints stopped = p;
  stopped.row(1) = stopped.row(0);
  EXPECT_EQ(segmentUnitTangent(BezierSegment{BezierCurve(stopped)}, 0.0).norm(), 0.0);

  Path path;
  path.dim = 2;
  EXPECT_TRUE(path.empty());
  path.segments.push_back(LineSegment{vec({-1, 0}), vec({0, 0})});
  path.segments.push_back(bezier);
  EXPECT_FALSE(path.empty());
  EXPECT_LT((pathStartPoint(path) - vec({-1, 0})).norm(), 1e-15);
  EXPECT_LT((pathEndPoint(path) - vec({2, 2})).norm(), 1e-15);
  EXPECT_LT((pathStartTangent(path) - vec({1, 0})).norm(), 1e-15);
  EXPECT_LT((pathEndTangent(path) - vec({0, 1})).norm(), 1e-15);
}

}  // namespace
}  // namespace smoothbench
