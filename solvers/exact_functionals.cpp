#include "solvers/exact_functionals.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <vector>

#include "solvers/bernstein_polynomial.hpp"

namespace smoothbench {
namespace {

constexpr int kMaxPoints = kMaxDegree + 1;

// Binomial coefficients C(m, i) for m ≤ kMaxDegree, exact in double.
struct BinomialTable {
  std::array<std::array<double, kMaxPoints>, kMaxPoints> value{};
  constexpr BinomialTable() {
    for (int m = 0; m < kMaxPoints; ++m) {
      value[m][0] = 1.0;
      for (int i = 1; i <= m; ++i)
        value[m][i] = value[m - 1][i - 1] + (i < m ? value[m - 1][i] : 0.0);
    }
  }
};
constexpr BinomialTable kBinomial;

// B_{i,m}(t), i = 0..m, into basis[0..m]; every term is a product of non-negative factors.
inline void bernsteinBasis(int m, double t, double* basis) {
  const double s = 1.0 - t;
  std::array<double, kMaxPoints> t_power;
  t_power[0] = 1.0;
  for (int i = 1; i <= m; ++i) t_power[i] = t_power[i - 1] * t;
  double s_power = 1.0;
  for (int i = m; i >= 0; --i) {
    basis[i] = kBinomial.value[m][i] * t_power[i] * s_power;
    s_power *= s;
  }
}

// First and second hodograph control points, on the stack: h_i = n(p_{i+1} − p_i),
// k_j = (n−1)(h_{j+1} − h_j).
struct Hodographs {
  int degree = 0;
  int dim = 2;
  std::array<std::array<double, 3>, kMaxPoints> first{};
  std::array<std::array<double, 3>, kMaxPoints> second{};
  double polygon_length = 0.0;

  explicit Hodographs(const ControlPoints& points)
      : degree(static_cast<int>(points.rows()) - 1), dim(static_cast<int>(points.cols())) {
    for (int i = 0; i < degree; ++i) {
      double leg_squared = 0.0;
      for (int c = 0; c < dim; ++c) {
        const double delta = points(i + 1, c) - points(i, c);
        first[i][c] = degree * delta;
        leg_squared += delta * delta;
      }
      polygon_length += std::sqrt(leg_squared);
    }
    for (int j = 0; j + 1 < degree; ++j) {
      for (int c = 0; c < dim; ++c) second[j][c] = (degree - 1) * (first[j + 1][c] - first[j][c]);
    }
  }

  // P'(t) into a and P''(t) into b (zero where the degree is too low, or basis2 is null: P'
  // only); the basis values of degrees n−1 and n−2 are left in basis1 and basis2.
  void evaluate(double t, double* a, double* b, double* basis1, double* basis2) const {
    for (int c = 0; c < 3; ++c) a[c] = b[c] = 0.0;
    if (degree >= 1) {
      bernsteinBasis(degree - 1, t, basis1);
      for (int i = 0; i < degree; ++i)
        for (int c = 0; c < dim; ++c) a[c] += first[i][c] * basis1[i];
    }
    if (degree >= 2 && basis2 != nullptr) {
      bernsteinBasis(degree - 2, t, basis2);
      for (int j = 0; j + 1 < degree; ++j)
        for (int c = 0; c < dim; ++c) b[c] += second[j][c] * basis2[j];
    }
  }

  // Squared regularization of the speed: (kSpeedFloorRelative × polygon length)², never zero.
  double speedFloorSquared() const {
    const double floor = kSpeedFloorRelative * polygon_length;
    return std::max(floor * floor, DBL_MIN);
  }
};

inline double dot(const double* a, const double* b, int dim) {
  double sum = 0.0;
  for (int c = 0; c < dim; ++c) sum += a[c] * b[c];
  return sum;
}

// |P'×P''|² and, when asked, its gradients with respect to a = P' and b = P''.
inline double crossSquared(const double* a, const double* b, int dim, double* d_a, double* d_b) {
  if (dim == 2) {
    const double cross = a[0] * b[1] - a[1] * b[0];
    if (d_a != nullptr) {
      d_a[0] = 2.0 * cross * b[1];
      d_a[1] = -2.0 * cross * b[0];
      d_b[0] = -2.0 * cross * a[1];
      d_b[1] = 2.0 * cross * a[0];
    }
    return cross * cross;
  }
  const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                       a[0] * b[1] - a[1] * b[0]};
  if (d_a != nullptr) {
    // d(a×b)·c = da·(b×c) and (a×db)·c = db·(c×a).
    d_a[0] = 2.0 * (b[1] * c[2] - b[2] * c[1]);
    d_a[1] = 2.0 * (b[2] * c[0] - b[0] * c[2]);
    d_a[2] = 2.0 * (b[0] * c[1] - b[1] * c[0]);
    d_b[0] = 2.0 * (c[1] * a[2] - c[2] * a[1]);
    d_b[1] = 2.0 * (c[2] * a[0] - c[0] * a[2]);
    d_b[2] = 2.0 * (c[0] * a[1] - c[1] * a[0]);
  }
  return c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
}

// ∂F/∂p from ∂F/∂h (h_i = n(p_{i+1} − p_i)) and ∂F/∂k (k_j = (n−1)(h_{j+1} − h_j)).
void chainToControlPoints(const Hodographs& h,
                          std::array<std::array<double, 3>, kMaxPoints>& d_first,
                          const std::array<std::array<double, 3>, kMaxPoints>* d_second,
                          ControlPoints& gradient) {
  const int n = h.degree;
  if (d_second != nullptr && n >= 2) {
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < h.dim; ++c) {
        const double before = i >= 1 ? (*d_second)[i - 1][c] : 0.0;
        const double after = i <= n - 2 ? (*d_second)[i][c] : 0.0;
        d_first[i][c] += (n - 1) * (before - after);
      }
    }
  }
  gradient.setZero(n + 1, h.dim);
  for (int j = 0; j <= n; ++j) {
    for (int c = 0; c < h.dim; ++c) {
      const double before = j >= 1 ? d_first[j - 1][c] : 0.0;
      const double after = j <= n - 1 ? d_first[j][c] : 0.0;
      gradient(j, c) = n * (before - after);
    }
  }
}

// Stationary points of C = |P'×P''|² in (0, 1). |P'×P''| has a kink where C touches zero (an
// inflection), which hides from the Gauss–Kronrod error estimate; integrating piecewise between
// these points keeps every panel smooth.
std::vector<double> crossStationaryPoints(const BezierCurve& curve) {
  if (curve.degree() < 3) return {};
  const BezierCurve first = curve.hodograph(1);
  const BezierCurve second = curve.hodograph(2);
  auto coordinate = [](const BezierCurve& c, int k) {
    std::vector<double> coefficients(static_cast<size_t>(c.degree()) + 1);
    for (int i = 0; i <= c.degree(); ++i) coefficients[i] = c.controlPoints()(i, k);
    return BernsteinPolynomial(std::move(coefficients));
  };
  std::vector<BernsteinPolynomial> a, b;
  for (int k = 0; k < curve.dim(); ++k) {
    a.push_back(coordinate(first, k));
    b.push_back(coordinate(second, k));
  }
  BernsteinPolynomial c = (a[0] * b[1] - a[1] * b[0]) * (a[0] * b[1] - a[1] * b[0]);
  if (curve.dim() == 3) {
    const BernsteinPolynomial x = a[1] * b[2] - a[2] * b[1];
    const BernsteinPolynomial y = a[2] * b[0] - a[0] * b[2];
    c = c + x * x + y * y;
  }
  std::vector<double> points;
  for (double t : c.derivative().rootsInUnitInterval()) {
    if (t > 1e-12 && t < 1.0 - 1e-12) points.push_back(t);
  }
  return points;
}

template <bool kNeedsSecondDerivative, typename Integrand>
QuadratureEstimate integrateOverCurve(const BezierCurve& curve, Integrand integrand,
                                      const std::vector<double>& breaks = {}) {
  const Hodographs h(curve.controlPoints());
  if (h.degree < 1) return QuadratureEstimate{};
  const auto f = [&](double t) {
    double a[3], b[3], basis1[kMaxPoints], basis2[kMaxPoints];
    h.evaluate(t, a, b, basis1, kNeedsSecondDerivative ? basis2 : nullptr);
    return integrand(a, b, h.dim);
  };
  QuadratureEstimate total;
  double lo = 0.0;
  for (size_t piece = 0; piece <= breaks.size(); ++piece) {
    const double hi = piece < breaks.size() ? breaks[piece] : 1.0;
    const QuadratureEstimate part = integrateAdaptive(f, lo, hi, 1e-13, 0.0, 400);
    total.value += part.value;
    total.error_estimate += part.error_estimate;
    total.evaluations += part.evaluations;
    lo = hi;
  }
  return total;
}

}  // namespace

QuadratureEstimate arcLength(const BezierCurve& curve) {
  return integrateOverCurve<false>(
      curve, [](const double* a, const double*, int dim) { return std::sqrt(dot(a, a, dim)); });
}

QuadratureEstimate bendingEnergy(const BezierCurve& curve) {
  // Where P' = 0 with P'×P'' ≠ 0 (a cusp) the integral diverges; the integrand is +inf there.
  return integrateOverCurve<true>(curve, [](const double* a, const double* b, int dim) {
    const double cross = crossSquared(a, b, dim, nullptr, nullptr);
    if (cross == 0.0) return 0.0;
    const double speed_squared = dot(a, a, dim);
    return cross / (speed_squared * speed_squared * std::sqrt(speed_squared));
  });
}

QuadratureEstimate totalCurvature(const BezierCurve& curve) {
  return integrateOverCurve<true>(
      curve,
      [](const double* a, const double* b, int dim) {
        const double cross = crossSquared(a, b, dim, nullptr, nullptr);
        if (cross == 0.0) return 0.0;
        return std::sqrt(cross) / dot(a, a, dim);
      },
      crossStationaryPoints(curve));
}

// The fixed-rule functionals regularize the speed as √(|P'|² + ε²), ε = kSpeedFloorRelative ×
// control-polygon length: smooth everywhere (no kink for the optimizers), and a relative change
// of ~ε²/|P'|² (≈ 1e−18 for ordinary curves) where the speed is not small.
double arcLengthFixed(const ControlPoints& points, const QuadratureRule& rule,
                      ControlPoints* gradient) {
  const Hodographs h(points);
  const int n = h.degree;
  std::array<std::array<double, 3>, kMaxPoints> d_first{};
  double value = 0.0;
  // A curve collapsed to one point has L = 0 and no direction to move in: zero gradient.
  if (n >= 1 && h.polygon_length > 0.0) {
    const double floor_squared = h.speedFloorSquared();
    double a[3], b[3], basis1[kMaxPoints];
    for (size_t q = 0; q < rule.nodes.size(); ++q) {
      h.evaluate(rule.nodes[q], a, b, basis1, nullptr);
      const double speed = std::sqrt(dot(a, a, h.dim) + floor_squared);
      const double w = rule.weights[q];
      value += w * speed;
      if (gradient != nullptr) {
        const double scale = w / speed;
        for (int i = 0; i < n; ++i)
          for (int c = 0; c < h.dim; ++c) d_first[i][c] += scale * a[c] * basis1[i];
      }
    }
  }
  if (gradient != nullptr) chainToControlPoints(h, d_first, nullptr, *gradient);
  return value;
}

double bendingEnergyFixed(const ControlPoints& points, const QuadratureRule& rule,
                          ControlPoints* gradient) {
  const Hodographs h(points);
  const int n = h.degree;
  std::array<std::array<double, 3>, kMaxPoints> d_first{};
  std::array<std::array<double, 3>, kMaxPoints> d_second{};
  double value = 0.0;
  if (n >= 2 && h.polygon_length > 0.0) {
    const double floor_squared = h.speedFloorSquared();
    double a[3], b[3], basis1[kMaxPoints], basis2[kMaxPoints];
    double d_a[3] = {0, 0, 0};
    double d_b[3] = {0, 0, 0};
    const bool want_gradient = gradient != nullptr;
    for (size_t q = 0; q < rule.nodes.size(); ++q) {
      h.evaluate(rule.nodes[q], a, b, basis1, basis2);
      const double cross = crossSquared(a, b, h.dim, want_gradient ? d_a : nullptr, d_b);
      const double s = dot(a, a, h.dim) + floor_squared;
      const double inv_s = 1.0 / s;
      const double inv_s_52 = inv_s * inv_s * std::sqrt(inv_s);  // s^(−5/2)
      const double w = rule.weights[q];
      value += w * cross * inv_s_52;
      if (want_gradient) {
        // f = C s^(−5/2): ∂f/∂a = C_a s^(−5/2) − 5 C s^(−7/2) a, ∂f/∂b = C_b s^(−5/2).
        const double radial = 5.0 * cross * inv_s_52 * inv_s;
        for (int c = 0; c < h.dim; ++c) {
          const double g_a = w * (d_a[c] * inv_s_52 - radial * a[c]);
          const double g_b = w * d_b[c] * inv_s_52;
          for (int i = 0; i < n; ++i) d_first[i][c] += g_a * basis1[i];
          for (int j = 0; j + 1 < n; ++j) d_second[j][c] += g_b * basis2[j];
        }
      }
    }
  }
  if (gradient != nullptr) chainToControlPoints(h, d_first, &d_second, *gradient);
  return value;
}

}  // namespace smoothbench
