#include "solvers/curve_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace smoothbench {
namespace {

BezierCurve elevatedTo(BezierCurve curve, int degree) {
  while (curve.degree() < degree) curve = curve.elevated();
  return curve;
}

// y = a x², x ∈ [x0, x1], as a quadratic Bézier with x linear in t.
BezierCurve parabola(double a, double x0, double x1) {
  ControlPoints p(3, 2);
  p << x0, a * x0 * x0, 0.5 * (x0 + x1), a * x0 * x1, x1, a * x1 * x1;
  return BezierCurve(p);
}

BezierCurve to3d(const BezierCurve& planar, const Eigen::Matrix3d& rotation) {
  ControlPoints p(planar.degree() + 1, 3);
  for (int i = 0; i <= planar.degree(); ++i) {
    const Eigen::Vector3d v(planar.controlPoint(i)(0), planar.controlPoint(i)(1), 0.0);
    p.row(i) = (rotation * v + Eigen::Vector3d(1, 2, 3)).transpose();
  }
  return BezierCurve(p);
}

// Independent κ from the derivatives (no hodograph polynomials).
double sampledCurvature(const BezierCurve& c, double t) {
  const Point d1 = c.derivative(t, 1), d2 = c.derivative(t, 2);
  const double cross = c.dim() == 2 ? std::abs(d1(0) * d2(1) - d1(1) * d2(0))
                                    : Eigen::Vector3d(d1).cross(Eigen::Vector3d(d2)).norm();
  return cross / std::pow(d1.norm(), 3);
}

// Maximum of f on [0, 1] by dense sampling and Brent's parabolic/golden refinement around every
// sampled local maximum.
template <typename F>
double denseMaximum(F f, int samples = 3000) {
  std::vector<double> values(static_cast<size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) values[i] = f(static_cast<double>(i) / samples);
  double best = std::max(values.front(), values.back());
  for (int i = 1; i < samples; ++i) {
    if (!(values[i] >= values[i - 1] && values[i] >= values[i + 1])) continue;
    // Brent's method for a minimum of −f on [t_{i−1}, t_{i+1}].
    const double golden = 0.3819660112501051;
    double a = (i - 1.0) / samples, b = (i + 1.0) / samples;
    double x = static_cast<double>(i) / samples, w = x, v = x;
    double fx = -values[i], fw = fx, fv = fx, d = 0.0, e = 0.0;
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double m = 0.5 * (a + b), tol = 1e-12 * std::abs(x) + 1e-15;
      if (std::abs(x - m) <= 2 * tol - 0.5 * (b - a)) break;
      bool parabolic = false;
      if (std::abs(e) > tol) {
        double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
        q = 2 * (q - r);
        if (q > 0) p = -p;
        q = std::abs(q);
        if (std::abs(p) < std::abs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
          e = d;
          d = p / q;
          parabolic = true;
        }
      }
      if (!parabolic) {
        e = (x < m ? b : a) - x;
        d = golden * e;
      }
      const double u = std::abs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
      const double fu = -f(u);
      if (fu <= fx) {
        (u < x ? b : a) = x;
        v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
      } else {
        (u < x ? a : b) = u;
        if (fu <= fw || w == x) {
          v = w, fv = fw, w = u, fw = fu;
        } else if (fu <= fv || v == x || v == w) {
          v = u, fv = fu;
        }
      }
    }
    best = std::max(best, -fx);
  }
  return best;
}

TEST(CurveGeometry, StraightLinesHaveZeroCurvature) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int dim : {2, 3}) {
    for (int degree : {1, 3, 6, 20}) {
      std::vector<double> s(static_cast<size_t>(degree) + 1);
      for (double& v : s) v = u(rng);
      std::sort(s.begin(), s.end());
      ControlPoints p(degree + 1, dim);
      for (int i = 0; i <= degree; ++i)
        for (int c = 0; c < dim; ++c) p(i, c) = 0.3 + s[i] * (c + 1.7);
      const BezierCurve line(p);
      EXPECT_EQ(maxCurvature(line).value, 0.0) << dim << " " << degree;
      EXPECT_LT(curvatureAt(line, 0.4), 1e-12);
    }
  }
}

TEST(CurveGeometry, ParabolaClosedForms) {
  // κ(x) = 2a / (1 + 4a²x²)^(3/2), largest (2a) at the vertex x = 0, i.e. t = −x0/(x1 − x0).
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  for (double a : {0.2, 1.0, 7.0}) {
    const double x0 = -0.5, x1 = 1.0;
    for (int degree : {2, 3, 9}) {
      const BezierCurve planar = elevatedTo(parabola(a, x0, x1), degree);
      for (const BezierCurve& curve : {planar, to3d(planar, rotation)}) {
        const CurveExtremum peak = maxCurvature(curve);
        EXPECT_NEAR(peak.value, 2 * a, 1e-12 * 2 * a) << a << " " << degree << " " << curve.dim();
        EXPECT_NEAR(peak.t, 1.0 / 3.0, 1e-9);
        for (double t : {0.0, 0.2, 0.7, 1.0}) {
          const double x = x0 + t * (x1 - x0);
          EXPECT_NEAR(curvatureAt(curve, t), 2 * a / std::pow(1 + 4 * a * a * x * x, 1.5),
                      1e-12 * 2 * a);
          EXPECT_NEAR(speedAt(curve, t), (x1 - x0) * std::sqrt(1 + 4 * a * a * x * x), 1e-12);
        }
        const CurveExtremum slowest = minSpeed(curve);
        EXPECT_NEAR(slowest.value, x1 - x0, 1e-12);
        EXPECT_NEAR(slowest.t, 1.0 / 3.0, 1e-7);
      }
    }
  }
}

TEST(CurveGeometry, CuspHasInfiniteCurvatureAndZeroSpeed) {
  // (x, y) = ((t − ½)², (t − ½)³): a semicubical cusp at t = ½, written as a cubic Bézier.
  ControlPoints p(4, 2);
  p << 0.25, -0.125, -1.0 / 12, 0.125, -1.0 / 12, -0.125, 0.25, 0.125;
  const BezierCurve cusp(p);
  EXPECT_NEAR(cusp.evaluate(0.5).norm(), 0.0, 1e-15);
  const CurveExtremum peak = maxCurvature(cusp);
  EXPECT_TRUE(std::isinf(peak.value));
  EXPECT_NEAR(peak.t, 0.5, 1e-7);
  const CurveExtremum slowest = minSpeed(cusp);
  EXPECT_NEAR(slowest.value, 0.0, 1e-12);
  EXPECT_NEAR(slowest.t, 0.5, 1e-7);
  // p0 = p1 stops the curve at its start: κ → ∞ as t → 0.
  ControlPoints stop(4, 3);
  stop << 0, 0, 0, 0, 0, 0, 1, 1, 0, 2, 0, 1;
  const CurveExtremum at_start = maxCurvature(BezierCurve(stop));
  EXPECT_TRUE(std::isinf(at_start.value));
  EXPECT_EQ(at_start.t, 0.0);
}

TEST(CurveGeometry, SymmetricCurvePeaksSymmetrically) {
  // A mirror-symmetric cubic: κ(t) = κ(1 − t); the reversed curve has the same peak at 1 − t.
  ControlPoints p(4, 2);
  p << 0, 0, 1, 2, 2, 2, 3, 0;
  const BezierCurve arch(p);
  const ControlPoints reversed_points = p.colwise().reverse();
  const BezierCurve reversed(reversed_points);
  const CurveExtremum peak = maxCurvature(arch);
  const CurveExtremum reversed_peak = maxCurvature(reversed);
  EXPECT_NEAR(peak.value, reversed_peak.value, 1e-13 * peak.value);
  EXPECT_NEAR(sampledCurvature(arch, 1.0 - peak.t), peak.value, 1e-12 * peak.value);
  EXPECT_NEAR(peak.value, denseMaximum([&](double t) { return sampledCurvature(arch, t); }),
              1e-10 * peak.value);
  // Middle of the arch in closed form: P'(½) = (3, 0), P''(½) = (0, −12), κ = 36/27 = 4/3; it is
  // the peak (dense sampling agrees above).
  EXPECT_NEAR(curvatureAt(arch, 0.5), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(peak.value, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(peak.t, 0.5, 1e-12);
}

TEST(CurveGeometry, RandomCurvesAgreeWithDenseSamplingAndBrent) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 36; ++trial) {
    const int degree = 3 + trial % 18;
    const int dim = 2 + (trial / 18);
    ControlPoints p(degree + 1, dim);
    for (int i = 0; i <= degree; ++i)
      for (int c = 0; c < dim; ++c) p(i, c) = u(rng) + (c == 0 ? 1.2 * i : 0.0);
    const BezierCurve curve(p);
    const CurveExtremum peak = maxCurvature(curve);
    const double reference = denseMaximum([&](double t) { return sampledCurvature(curve, t); });
    EXPECT_NEAR(peak.value, reference, 1e-9 * reference) << "degree " << degree << " dim " << dim;
    EXPECT_NEAR(sampledCurvature(curve, peak.t), peak.value, 1e-12 * peak.value);
    const CurveExtremum slowest = minSpeed(curve);
    const double slowest_reference =
        -denseMaximum([&](double t) { return -curve.derivative(t, 1).norm(); });
    EXPECT_NEAR(slowest.value, slowest_reference, 1e-10 * slowest_reference) << degree;
  }
}

// A barely bent curve is not a line: y = a x² on [−1, 1] has κ = 2a at its vertex however small a
// is, down to a relative bend of ~1e−13 (below it, round-off of a line's points could be taken
// for a bend).
TEST(CurveGeometry, ABarelyBentParabolaHasItsVertexCurvature) {
  for (const double a : {1e-6, 1e-9, 1e-11}) {
    const BezierCurve curve = parabola(a, -1.0, 1.0);
    EXPECT_FALSE(isStraight(curve)) << a;
    const CurveExtremum peak = maxCurvature(curve);
    EXPECT_NEAR(peak.value, 2.0 * a, 1e-9 * 2.0 * a) << a;
    // κ = 2a/(1 + 4a²x²)^{3/2} is flat to ~a² relative: t is the vertex only where that shows.
    if (a >= 1e-6) {
      EXPECT_NEAR(peak.t, 0.5, 1e-9) << a;
    }
    EXPECT_NEAR(peak.value, sampledCurvature(curve, 0.5), 1e-9 * 2.0 * a) << a;
  }
}

}  // namespace
}  // namespace smoothbench
