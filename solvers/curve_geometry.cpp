#include "solvers/curve_geometry.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "solvers/bernstein_polynomial.hpp"

namespace smoothbench {
namespace {

// Speeds at or below this fraction of max |hodograph control point| count as zero (a cusp or a
// stop): the rounding noise of P' itself is ~1e−16 of that scale.
constexpr double kZeroSpeedRelative = 1e-12;

// One coordinate of a hodograph as a scalar Bernstein polynomial.
BernsteinPolynomial coordinate(const BezierCurve& curve, int c) {
  const ControlPoints& p = curve.controlPoints();
  std::vector<double> coefficients(static_cast<size_t>(p.rows()));
  for (int i = 0; i < p.rows(); ++i) coefficients[i] = p(i, c);
  return BernsteinPolynomial(std::move(coefficients));
}

double maxControlPointNorm(const BezierCurve& curve) {
  double result = 0.0;
  for (int i = 0; i <= curve.degree(); ++i) result = std::max(result, curve.controlPoint(i).norm());
  return result;
}

double curvatureFromDerivatives(const Point& d1, const Point& d2) {
  const double speed = d1.norm();
  double cross;
  if (d1.size() == 2) {
    cross = std::abs(d1(0) * d2(1) - d1(1) * d2(0));
  } else {
    cross = Eigen::Vector3d(d1).cross(Eigen::Vector3d(d2)).norm();
  }
  if (cross == 0.0) return 0.0;  // straight there (also where the speed vanishes on a line)
  return cross / (speed * speed * speed);
}

// S = |P'|² from the first hodograph's coordinates.
BernsteinPolynomial speedSquared(const std::vector<BernsteinPolynomial>& d1) {
  BernsteinPolynomial s = d1[0] * d1[0];
  for (size_t c = 1; c < d1.size(); ++c) s = s + d1[c] * d1[c];
  return s;
}

// Minimum of S over [0, 1] among its stationary points and the ends.
CurveExtremum minimumOfSpeedSquared(const BernsteinPolynomial& s) {
  CurveExtremum best{s.evaluate(0.0), 0.0};
  auto consider = [&](double t) {
    const double value = s.evaluate(t);
    if (value < best.value) best = {value, t};
  };
  consider(1.0);
  for (double t : s.derivative().rootsInUnitInterval()) consider(t);
  return best;
}

}  // namespace

double curvatureAt(const BezierCurve& curve, double t) {
  if (curve.degree() < 2) return 0.0;
  return curvatureFromDerivatives(curve.derivative(t, 1), curve.derivative(t, 2));
}

double speedAt(const BezierCurve& curve, double t) {
  return curve.derivative(t, 1).norm();
}

CurveExtremum maxCurvature(const BezierCurve& curve) {
  const int n = curve.degree();
  const int dim = curve.dim();
  if (n < 2) return {0.0, 0.0};
  const BezierCurve first = curve.hodograph(1);
  const BezierCurve second = curve.hodograph(2);
  std::vector<BernsteinPolynomial> d1;
  std::vector<BernsteinPolynomial> d2;
  for (int c = 0; c < dim; ++c) {
    d1.push_back(coordinate(first, c));
    d2.push_back(coordinate(second, c));
  }
  // P'×P'' (one component in 2D, three in 3D). Collinear control points give pure cancellation:
  // κ ≡ 0, reported as exactly 0.
  std::vector<BernsteinPolynomial> cross;
  if (dim == 2) {
    cross.push_back(d1[0] * d2[1] - d1[1] * d2[0]);
  } else {
    cross.push_back(d1[1] * d2[2] - d1[2] * d2[1]);
    cross.push_back(d1[2] * d2[0] - d1[0] * d2[2]);
    cross.push_back(d1[0] * d2[1] - d1[1] * d2[0]);
  }
  const double cross_scale = maxControlPointNorm(first) * maxControlPointNorm(second);
  double cross_size = 0.0;
  for (const auto& component : cross)
    for (double v : component.coefficients()) cross_size = std::max(cross_size, std::abs(v));
  if (cross_size <= BernsteinPolynomial::kZeroTolerance * cross_scale) return {0.0, 0.0};

  const BernsteinPolynomial s = speedSquared(d1);
  // Where the speed vanishes on a curved curve κ is unbounded. |P'| is evaluated directly: S
  // itself carries rounding noise of ~ε·scale² near its zero.
  const double speed_scale = maxControlPointNorm(first);
  const CurveExtremum slowest = minimumOfSpeedSquared(s);
  if (first.evaluate(slowest.t).norm() <= kZeroSpeedRelative * speed_scale) {
    return {std::numeric_limits<double>::infinity(), slowest.t};
  }

  // Stationary points of κ (2D, N = x'y'' − y'x'') or κ² (3D, C = |P'×P''|²).
  BernsteinPolynomial numerator;
  if (dim == 2) {
    numerator = 2.0 * (cross[0].derivative() * s) - 3.0 * (cross[0] * s.derivative());
  } else {
    const BernsteinPolynomial c = cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2];
    numerator = c.derivative() * s - 3.0 * (c * s.derivative());
  }
  CurveExtremum best{-1.0, 0.0};
  auto consider = [&](double t) {
    const double kappa = curvatureFromDerivatives(first.evaluate(t), second.evaluate(t));
    if (kappa > best.value) best = {kappa, t};
  };
  consider(0.0);
  consider(1.0);
  for (double t : numerator.rootsInUnitInterval()) consider(t);
  return best;
}

CurveExtremum minSpeed(const BezierCurve& curve) {
  if (curve.degree() < 1) return {0.0, 0.0};
  const BezierCurve first = curve.hodograph(1);
  std::vector<BernsteinPolynomial> d1;
  for (int c = 0; c < curve.dim(); ++c) d1.push_back(coordinate(first, c));
  const CurveExtremum slowest = minimumOfSpeedSquared(speedSquared(d1));
  // |P'| at that t directly (the square root of a tiny S loses nothing, but S may round below 0).
  return {first.evaluate(slowest.t).norm(), slowest.t};
}

}  // namespace smoothbench
