#include "solvers/exact_functionals.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace smoothbench {
namespace {

ControlPoints points2(std::initializer_list<std::pair<double, double>> list) {
  ControlPoints p(static_cast<int>(list.size()), 2);
  int i = 0;
  for (const auto& [x, y] : list) p.row(i++) << x, y;
  return p;
}

BezierCurve elevatedTo(BezierCurve curve, int degree) {
  while (curve.degree() < degree) curve = curve.elevated();
  return curve;
}

ControlPoints randomPoints(std::mt19937& rng, int degree, int dim) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ControlPoints p(degree + 1, dim);
  for (int i = 0; i <= degree; ++i) {
    for (int c = 0; c < dim; ++c) p(i, c) = u(rng) + (c == 0 ? 1.5 * i : 0.0);
  }
  return p;
}

// Parabola y = a x², x ∈ [0, 1], as the quadratic Bézier (0,0), (½,0), (1,a); P'(t) = (1, 2at).
double parabolaLength(double a) {
  const double u = 2.0 * a;
  return (u * std::sqrt(1 + u * u) + std::asinh(u)) / (4.0 * a);
}
// ∫κ² ds = ∫0^1 4a² (1+4a²x²)^(−5/2) dx; ∫(1+u²)^(−5/2) du = u(2u²+3) / (3(1+u²)^(3/2)).
double parabolaBending(double a) {
  const double u = 2.0 * a;
  return 2.0 * a * u * (2 * u * u + 3) / (3.0 * std::pow(1 + u * u, 1.5));
}

// Independent reference: κ from BezierCurve::derivative, composite Gauss–Legendre 24×32 on each
// piece between local minima of |P'×P''| (where it touches zero, at an inflection, |κ| has a
// kink); the minima are found by sampling and golden-section search (t to ~1e−8, which moves
// the integral by ~1e−16 only).
double crossNorm(const BezierCurve& curve, double t) {
  const Point d1 = curve.derivative(t, 1);
  const Point d2 = curve.derivative(t, 2);
  if (curve.dim() == 2) return std::abs(d1(0) * d2(1) - d1(1) * d2(0));
  return Eigen::Vector3d(d1).cross(Eigen::Vector3d(d2)).norm();
}

double referenceIntegral(const BezierCurve& curve, int which) {
  std::vector<double> breaks{0.0};
  const int samples = 2000;
  for (int i = 1; i + 1 < samples; ++i) {
    const double h = 1.0 / samples;
    if (!(crossNorm(curve, i * h) < crossNorm(curve, (i - 1) * h) &&
          crossNorm(curve, i * h) <= crossNorm(curve, (i + 1) * h)))
      continue;
    double a = (i - 1) * h, b = (i + 1) * h;
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int k = 0; k < 80; ++k) {
      const double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
      (crossNorm(curve, x1) < crossNorm(curve, x2) ? b : a) =
          (crossNorm(curve, x1) < crossNorm(curve, x2) ? x2 : x1);
    }
    breaks.push_back(0.5 * (a + b));
  }
  breaks.push_back(1.0);
  const QuadratureRule& rule = gaussLegendreRule(24, 32);
  double sum = 0.0;
  for (size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    const double lo = breaks[piece], width = breaks[piece + 1] - breaks[piece];
    for (size_t q = 0; q < rule.nodes.size(); ++q) {
      const double t = lo + width * rule.nodes[q];
      const double speed = curve.derivative(t, 1).norm();
      const double kappa = crossNorm(curve, t) / (speed * speed * speed);
      const double values[3] = {speed, kappa * kappa * speed, kappa * speed};
      sum += width * rule.weights[q] * values[which];
    }
  }
  return sum;
}

TEST(ExactFunctionals, StraightLineWithUnevenSpacing) {
  for (int dim : {2, 3}) {
    ControlPoints p(6, dim);
    const double s[6] = {0.0, 0.05, 0.6, 0.61, 0.9, 1.0};
    Point direction(dim);
    if (dim == 2)
      direction << 3.0, -4.0;
    else
      direction << 2.0, -1.0, 2.0;
    for (int i = 0; i < 6; ++i) p.row(i) = (s[i] * direction).transpose();
    const BezierCurve line(p);
    const auto length = arcLength(line);
    EXPECT_NEAR(length.value, direction.norm(), 1e-13 * direction.norm());
    EXPECT_LT(length.error_estimate, 1e-12);
    EXPECT_NEAR(bendingEnergy(line).value, 0.0, 1e-20);
    EXPECT_NEAR(totalCurvature(line).value, 0.0, 1e-12);
    EXPECT_NEAR(arcLengthFixed(p, gaussLegendreRule(20, 4), nullptr), direction.norm(), 1e-12);
  }
}

TEST(ExactFunctionals, ParabolaClosedForms) {
  for (double a : {0.1, 0.5, 1.0, 3.0, 10.0}) {
    const BezierCurve quadratic(points2({{0, 0}, {0.5, 0}, {1, a}}));
    for (int degree : {2, 3, 7, 15}) {
      const BezierCurve curve = elevatedTo(quadratic, degree);
      const auto length = arcLength(curve);
      EXPECT_NEAR(length.value, parabolaLength(a), 1e-12 * parabolaLength(a)) << a << " " << degree;
      EXPECT_LE(length.error_estimate, 1e-12 * length.value);
      EXPECT_NEAR(bendingEnergy(curve).value, parabolaBending(a), 1e-12 * parabolaBending(a))
          << a << " " << degree;
      // Total curvature of a planar curve without inflection = angle turned = atan(2a).
      EXPECT_NEAR(totalCurvature(curve).value, std::atan(2 * a), 1e-12) << a << " " << degree;
    }
  }
}

TEST(ExactFunctionals, InvariantUnderRigidMotionAndScaling) {
  std::mt19937 rng(7);
  const ControlPoints p = randomPoints(rng, 7, 3);
  const BezierCurve curve(p);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const double scale = 2.5;
  ControlPoints moved(p.rows(), 3);
  for (int i = 0; i < p.rows(); ++i)
    moved.row(i) =
        (scale * rotation * p.row(i).transpose() + Eigen::Vector3d(4, -1, 9)).transpose();
  const BezierCurve moved_curve(moved);
  EXPECT_NEAR(arcLength(moved_curve).value, scale * arcLength(curve).value,
              1e-13 * scale * arcLength(curve).value);
  EXPECT_NEAR(bendingEnergy(moved_curve).value, bendingEnergy(curve).value / scale,
              1e-12 * bendingEnergy(curve).value);
  EXPECT_NEAR(totalCurvature(moved_curve).value, totalCurvature(curve).value,
              1e-12 * totalCurvature(curve).value);
}

TEST(ExactFunctionals, AdaptiveAgreesWithIndependentQuadratureOnRandomCurves) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 24; ++trial) {
    const int degree = 3 + trial % 18;
    const int dim = 2 + trial % 2;
    const BezierCurve curve(randomPoints(rng, degree, dim));
    const double length = referenceIntegral(curve, 0);
    const double bending = referenceIntegral(curve, 1);
    const double total = referenceIntegral(curve, 2);
    EXPECT_NEAR(arcLength(curve).value, length, 1e-12 * length) << trial;
    EXPECT_NEAR(bendingEnergy(curve).value, bending, 1e-10 * bending) << trial;
    EXPECT_NEAR(totalCurvature(curve).value, total, 1e-11 * total) << trial;
    // The fixed rule converges to the same values.
    const QuadratureRule& fine = gaussLegendreRule(20, 64);
    EXPECT_NEAR(arcLengthFixed(curve.controlPoints(), fine, nullptr), length, 1e-12 * length);
    EXPECT_NEAR(bendingEnergyFixed(curve.controlPoints(), fine, nullptr), bending, 1e-9 * bending);
  }
}

using FixedFunctional = double (*)(const ControlPoints&, const QuadratureRule&, ControlPoints*);

void expectGradientMatchesCentralDifferences(FixedFunctional functional, const ControlPoints& p,
                                             const QuadratureRule& rule, double tolerance) {
  ControlPoints gradient;
  const double value = functional(p, rule, &gradient);
  EXPECT_EQ(value, functional(p, rule, nullptr));
  ASSERT_EQ(gradient.rows(), p.rows());
  ASSERT_EQ(gradient.cols(), p.cols());
  const double h = 1e-6;
  double max_norm = 0.0;
  for (int i = 0; i < p.rows(); ++i)
    for (int c = 0; c < p.cols(); ++c) max_norm = std::max(max_norm, std::abs(gradient(i, c)));
  for (int i = 0; i < p.rows(); ++i) {
    for (int c = 0; c < p.cols(); ++c) {
      ControlPoints plus = p, minus = p;
      plus(i, c) += h;
      minus(i, c) -= h;
      const double numeric =
          (functional(plus, rule, nullptr) - functional(minus, rule, nullptr)) / (2 * h);
      EXPECT_NEAR(gradient(i, c), numeric, tolerance * std::max(1.0, max_norm))
          << "point " << i << " coordinate " << c;
    }
  }
}

TEST(ExactFunctionals, FixedRuleGradientsMatchFiniteDifferences) {
  std::mt19937 rng(3);
  const QuadratureRule& rule = gaussLegendreRule(16, 4);
  for (int trial = 0; trial < 12; ++trial) {
    const int degree = 2 + trial;
    const ControlPoints p = randomPoints(rng, degree, 2 + trial % 2);
    expectGradientMatchesCentralDifferences(arcLengthFixed, p, rule, 1e-6);
    expectGradientMatchesCentralDifferences(bendingEnergyFixed, p, rule, 1e-6);
  }
}

TEST(ExactFunctionals, ZeroSpeedStaysFinite) {
  // p0 = p1 makes P'(0) = 0; all points equal makes P' ≡ 0.
  ControlPoints cusp = points2({{0, 0}, {0, 0}, {1, 1}, {2, 0}});
  ControlPoints point = points2({{1, 1}, {1, 1}, {1, 1}, {1, 1}});
  const QuadratureRule& rule = gaussLegendreRule(16, 2);
  for (const ControlPoints* p : {&cusp, &point}) {
    ControlPoints g_length, g_bending;
    const double length = arcLengthFixed(*p, rule, &g_length);
    const double bending = bendingEnergyFixed(*p, rule, &g_bending);
    EXPECT_TRUE(std::isfinite(length));
    EXPECT_TRUE(std::isfinite(bending));
    EXPECT_TRUE(g_length.allFinite());
    EXPECT_TRUE(g_bending.allFinite());
  }
  EXPECT_EQ(arcLengthFixed(point, rule, nullptr), 0.0);
  EXPECT_EQ(bendingEnergyFixed(point, rule, nullptr), 0.0);
  // The cusp at t = 0 itself is integrable for the length.
  EXPECT_NEAR(arcLength(BezierCurve(cusp)).value, referenceIntegral(BezierCurve(cusp), 0), 1e-10);
}

}  // namespace
}  // namespace smoothbench
