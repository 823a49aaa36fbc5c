// discrete_max_curvature: the three-point circle fit against known circles, straight lines, a
// reversal, and its scope (polylines only).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "bench/measure/discrete_curvature.hpp"
#include "bench/measure/metrics.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

Path polyline(const std::vector<Point>& vertices) {
  Path path;
  path.dim = static_cast<int>(vertices.front().size());
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    path.segments.push_back(LineSegment{vertices[i - 1], vertices[i]});
  }
  return path;
}

TEST(DiscreteCurvature, PointsOnACircleGiveItsCurvature) {
  // Unequally spaced points on a circle of radius 2.5 about (1, -2): every triple gives 1/2.5.
  std::vector<Point> vertices;
  for (double angle : {0.1, 0.5, 0.7, 1.6, 2.0, 3.0}) {
    vertices.push_back(point(1 + 2.5 * std::cos(angle), -2 + 2.5 * std::sin(angle)));
  }
  const auto kappa = discreteMaxCurvature(polyline(vertices));
  ASSERT_TRUE(kappa);
  EXPECT_NEAR(*kappa, 0.4, 1e-12);
  // The same in 3D, on a tilted circle: radius 3 in the plane spanned by e1, e2.
  const Eigen::Vector3d e1 = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d e2 = Eigen::Vector3d(-1, 1, 2).normalized();
  std::vector<Point> spatial;
  for (double angle : {0.0, 0.3, 1.1, 1.2}) {
    const Eigen::Vector3d p = 3.0 * (std::cos(angle) * e1 + std::sin(angle) * e2);
    spatial.push_back(point(p.x(), p.y(), p.z()));
  }
  EXPECT_NEAR(*discreteMaxCurvature(polyline(spatial)), 1.0 / 3.0, 1e-12);
}

TEST(DiscreteCurvature, RightAngleAndMaximumAndStraight) {
  // (0,0), (1,0), (1,1): circle through them has diameter √2 (right angle at the vertex).
  EXPECT_NEAR(*threePointCurvature(point(0, 0), point(1, 0), point(1, 1)), std::sqrt(2.0), 1e-14);
  // The maximum over vertices: a gentle bend then the right angle.
  const auto kappa =
      discreteMaxCurvature(polyline({point(-10, 0.1), point(0, 0), point(1, 0), point(1, 1)}));
  EXPECT_NEAR(*kappa, std::sqrt(2.0), 1e-14);
  EXPECT_EQ(*discreteMaxCurvature(polyline({point(0, 0), point(1, 1), point(3, 3)})), 0.0);
  EXPECT_EQ(*discreteMaxCurvature(polyline({point(0, 0), point(4, 1)})), 0.0);
  EXPECT_EQ(*threePointCurvature(point(0, 0), point(1, 0), point(0, 0)),
            std::numeric_limits<double>::infinity());
  EXPECT_FALSE(threePointCurvature(point(0, 0), point(0, 0), point(1, 0)));
}

TEST(DiscreteCurvature, OnlyForPolylines) {
  Path mixed = polyline({point(0, 0), point(1, 0)});
  ControlPoints control(3, 2);
  control << 1, 0, 2, 0, 2, 1;
  mixed.segments.push_back(BezierSegment{BezierCurve(control)});
  EXPECT_FALSE(discreteMaxCurvature(mixed));
  EXPECT_FALSE(discreteMaxCurvature(Path{}));
  // computeMetrics reports it for a polyline and not for a curve.
  Problem problem;
  problem.dim = 2;
  problem.start.position = point(0, 0);
  problem.goal.position = point(1, 1);
  const PathMetrics metrics =
      computeMetrics(polyline({point(0, 0), point(1, 0), point(1, 1)}), problem);
  ASSERT_TRUE(metrics.discrete_max_curvature);
  EXPECT_NEAR(*metrics.discrete_max_curvature, std::sqrt(2.0), 1e-14);
  EXPECT_EQ(metrics.max_curvature, 0.0);
  EXPECT_FALSE(computeMetrics(mixed, problem).discrete_max_curvature);
}

}  // namespace
}  // namespace smoothbench
