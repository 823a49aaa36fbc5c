// A 34-digit reference for the metrics of one Bézier curve, independent of the code under test:
// Boost.Multiprecision cpp_bin_float_quad (113-bit mantissa, header-only) for the arithmetic, the
// curve's derivatives as Bernstein sums of differences of its (exact, double) control points,
// extrema by dense sampling plus golden section search, integrals by a double-exponential rule
// (curvature and length) and Boost.Math Gauss–Legendre (E_k, whose integrands are polynomials). No
// polynomial root finding, no long double, no Gauss–Kronrod. Test-only: slow (a fraction of a
// second per curve).
#pragma once

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <limits>
#include <vector>

#include "solvers/types.hpp"

namespace smoothbench::testing {

using Real = boost::multiprecision::cpp_bin_float_quad;
using RealVector = std::array<Real, 3>;

class ReferenceCurve {
 public:
  explicit ReferenceCurve(const ControlPoints& points)
      : degree_(static_cast<int>(points.rows()) - 1), dim_(static_cast<int>(points.cols())) {
    // derivative_points_[k][i] = n!/(n−k)! C(n−k, i) Δ^k p_i, k = 0..4.
    std::vector<RealVector> difference(static_cast<size_t>(degree_) + 1, RealVector{0, 0, 0});
    for (int i = 0; i <= degree_; ++i)
      for (int c = 0; c < dim_; ++c) difference[i][c] = Real(points(i, c));
    Real falling = 1;
    for (int k = 0; k <= 4; ++k) {
      if (k > 0) {
        if (k > degree_) break;
        for (int i = 0; i + k <= degree_; ++i)
          for (int c = 0; c < dim_; ++c) difference[i][c] = difference[i + 1][c] - difference[i][c];
        falling *= degree_ - k + 1;
      }
      // Scaled by C(n − k, i), so a derivative is Σ_i q_i t^i (1 − t)^(n−k−i).
      std::vector<RealVector> q(static_cast<size_t>(degree_ - k) + 1);
      Real binomial = 1;
      for (int i = 0; i + k <= degree_; ++i) {
        for (int c = 0; c < 3; ++c) q[i][c] = falling * binomial * difference[i][c];
        binomial = binomial * (degree_ - k - i) / (i + 1);
      }
      derivative_points_.push_back(std::move(q));
    }
    for (int i = 0; i < degree_; ++i) {
      RealVector h{0, 0, 0};
      for (int c = 0; c < dim_; ++c)
        h[c] = Real(degree_) * (Real(points(i + 1, c)) - Real(points(i, c)));
      speed_scale_ = std::max(speed_scale_, norm(h));
    }
  }

  int degree() const { return degree_; }
  int dim() const { return dim_; }
  Real speedScale() const { return speed_scale_; }

  /// P^(order)(t), order 0..4; zero beyond the degree.
  RealVector derivative(const Real& t, int order) const {
    RealVector result{0, 0, 0};
    if (order >= static_cast<int>(derivative_points_.size())) return result;
    const auto& q = derivative_points_[order];
    const int m = static_cast<int>(q.size()) - 1;
    // Σ_i C(m,i) q_i t^i (1−t)^(m−i), powers by repeated products.
    const Real s = 1 - t;
    std::array<Real, kMaxDegree + 1> t_power;
    t_power[0] = 1;
    for (int i = 1; i <= m; ++i) t_power[i] = t_power[i - 1] * t;
    Real s_power = 1;
    for (int i = m; i >= 0; --i) {
      const Real basis = t_power[i] * s_power;
      for (int c = 0; c < dim_; ++c) result[c] += q[i][c] * basis;
      s_power *= s;
    }
    return result;
  }

  static Real dot(const RealVector& a, const RealVector& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  static Real norm(const RealVector& a) { return sqrt(dot(a, a)); }
  Real cross(const RealVector& a, const RealVector& b) const {
    const Real z = a[0] * b[1] - a[1] * b[0];
    if (dim_ == 2) return abs(z);
    const Real x = a[1] * b[2] - a[2] * b[1];
    const Real y = a[2] * b[0] - a[0] * b[2];
    return sqrt(x * x + y * y + z * z);
  }
  Real speed(const Real& t) const { return norm(derivative(t, 1)); }
  Real curvature(const Real& t) const {
    const RealVector a = derivative(t, 1);
    const Real c = cross(a, derivative(t, 2));
    if (c == 0) return 0;
    const Real v = norm(a);
    if (v == 0) return std::numeric_limits<Real>::infinity();
    return c / (v * v * v);
  }

 private:
  int degree_;
  int dim_;
  Real speed_scale_ = 0;
  std::vector<std::vector<RealVector>> derivative_points_;
};

/// Maximum of f on [a, b] (unimodal there) by golden section; returns the argument.
template <typename F>
Real goldenArgMax(F f, Real a, Real b, int iterations = 100) {
  const Real ratio = (3 - sqrt(Real(5))) / 2;
  Real x1 = a + ratio * (b - a), x2 = b - ratio * (b - a);
  Real f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 < f2) {
      a = x1, x1 = x2, f1 = f2, x2 = b - ratio * (b - a), f2 = f(x2);
    } else {
      b = x2, x2 = x1, f2 = f1, x1 = a + ratio * (b - a), f1 = f(x1);
    }
  }
  return f1 >= f2 ? x1 : x2;
}

struct ReferenceMinimum {
  Real t, speed, width;  // width = speed / |P''|
};

struct ReferenceMetrics {
  std::vector<ReferenceMinimum> speed_minima;
  Real min_relative_speed;  // min speed / H
  Real max_curvature, max_curvature_t;
  Real bending_energy, total_curvature, length;
  Real e[3];
};

/// Sampled local extrema of g on `grid` (ascending), each refined by golden section; `sign` +1
/// for maxima, −1 for minima. Ends count when g decreases (increases) away from them. With
/// `only_global`, only the sampled extrema within a factor 5 of the best sample are refined (the
/// global maximum of a positive g is among them).
template <typename G>
std::vector<Real> refinedExtrema(G g, const std::vector<Real>& grid, int sign, bool only_global) {
  std::vector<Real> values(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) values[i] = sign * g(grid[i]);
  const Real best = *std::max_element(values.begin(), values.end());
  const auto wanted = [&](size_t i) { return !only_global || values[i] * 5 >= best; };
  const auto refine = [&](const Real& a, const Real& b) {
    return goldenArgMax([&](const Real& t) { return Real(sign * g(t)); }, a, b);
  };
  std::vector<Real> out;
  const size_t last = grid.size() - 1;
  // At an end: the end itself, and an extremum between it and the first sample that hides there.
  if (values[0] >= values[1] && wanted(0)) {
    out.push_back(grid[0]);
    out.push_back(refine(grid[0], grid[1]));
  }
  for (size_t i = 1; i < last; ++i) {
    if (values[i] >= values[i - 1] && values[i] >= values[i + 1] && wanted(i)) {
      out.push_back(refine(grid[i - 1], grid[i + 1]));
    }
  }
  if (values[last] >= values[last - 1] && wanted(last)) {
    out.push_back(refine(grid[last - 1], grid[last]));
    out.push_back(grid[last]);
  }
  return out;
}

inline std::vector<Real> uniformGrid(int samples) {
  std::vector<Real> grid;
  for (int i = 0; i <= samples; ++i) grid.push_back(Real(i) / samples);
  return grid;
}

/// ∫a^b f by the double-exponential (tanh-sinh) rule, x = a + (b − a)·σ(π sinh u), σ the
/// logistic function, the step in u halved until two estimates agree to 1e−17 relative (every
/// component of the vector-valued f). Nodes stop ~1e−24·(b − a) short of the ends (what lies
/// closer weighs nothing for the integrands here).
using Integrals = std::array<Real, 3>;
inline constexpr double kUMax = 3.6;  // σ(−π sinh 3.6) ≈ 1e−24
inline constexpr int kLevels = 10;

template <typename F>
Integrals doubleExponential(F f, const Real& a, const Real& b) {
  struct Node {
    Real s, complement, weight;  // σ, 1 − σ, dσ/du
  };
  // levels[0]: u = −kUMax + k/2; levels[l ≥ 1]: the midpoints added at step 2^−(l+1).
  static const std::vector<std::vector<Node>> levels = [] {
    const Real pi = boost::math::constants::pi<Real>();
    std::vector<std::vector<Node>> out(kLevels + 1);
    for (int level = 0; level <= kLevels; ++level) {
      const Real h = Real(0.5) / pow(Real(2), level);
      const Real start = level == 0 ? Real(-kUMax) : Real(-kUMax) + h;
      const Real stride = level == 0 ? h : 2 * h;
      for (Real u = start; u <= kUMax; u += stride) {
        const Real z = pi * sinh(u);
        const Real c = cosh(z / 2);
        out[level].push_back({1 / (1 + exp(-z)), 1 / (1 + exp(z)), pi * cosh(u) / (4 * c * c)});
      }
    }
    return out;
  }();
  const Real width = b - a;
  Integrals sum{0, 0, 0};
  Integrals estimate{0, 0, 0};
  for (int level = 0; level <= kLevels; ++level) {
    for (const Node& node : levels[level]) {
      const Real x =
          node.s < Real(0.5) ? Real(a + width * node.s) : Real(b - width * node.complement);
      const Integrals value = f(x);
      for (int k = 0; k < 3; ++k) sum[k] += value[k] * node.weight;
    }
    bool converged = level >= 2;
    Integrals next;
    for (int k = 0; k < 3; ++k) {
      next[k] = sum[k] * width * Real(0.5) / pow(Real(2), level);
      converged = converged && abs(next[k] - estimate[k]) <= Real(1e-17) * abs(next[k]);
    }
    if (converged) return next;
    estimate = next;
  }
  return estimate;
}

/// ∫0^1 f split at `breaks` (inside (0, 1), ascending).
template <typename F>
Integrals integratePieces(F f, std::vector<Real> breaks) {
  breaks.insert(breaks.begin(), Real(0));
  breaks.push_back(Real(1));
  Integrals sum{0, 0, 0};
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    if (!(breaks[i + 1] > breaks[i])) continue;
    const Integrals piece = doubleExponential(f, breaks[i], breaks[i + 1]);
    for (int k = 0; k < 3; ++k) sum[k] += piece[k];
  }
  return sum;
}

/// The reference metrics. `samples` uniform samples locate the speed minima and curvature maxima
/// (plus a geometric grid t_m ± w·10^(j/8) around every speed minimum, w its spike width).
/// Integrals are split at the speed minima, at t_m ± w·10^(2j), and at the minima of |P'×P''|.
/// A stop (speed below 1e−20 of H; golden section puts a cusp's speed at ~1e−33) has no finite
/// κ maximum, and the integrals leave out |t − t_m| < 1e−14, where P'×P'' (second order in
/// t − t_m) drowns in the 34-digit rounding: the integrands that stay bounded there lose
/// ~1e−14 of their value.
inline constexpr double kStopRadius = 1e-14;

inline ReferenceMetrics referenceMetrics(const ControlPoints& points, int samples = 500) {
  const ReferenceCurve curve(points);
  ReferenceMetrics out;
  const std::vector<Real> grid = uniformGrid(samples);
  const Real scale = curve.speedScale();
  out.min_relative_speed = 1;
  std::vector<Real> stops;
  for (const Real& t :
       refinedExtrema([&](const Real& x) { return curve.speed(x); }, grid, -1, false)) {
    const Real v = curve.speed(t);
    const Real a = ReferenceCurve::norm(curve.derivative(t, 2));
    const bool stop = v < Real(1e-20) * scale;
    out.speed_minima.push_back({t, v, stop ? Real(kStopRadius) : (a > 0 ? Real(v / a) : Real(1))});
    out.min_relative_speed = std::min(out.min_relative_speed, Real(v / scale));
    if (stop) stops.push_back(t);
  }

  // Curvature maximum.
  std::vector<Real> kappa_grid = grid;
  std::vector<Real> breaks;
  for (const ReferenceMinimum& m : out.speed_minima) {
    if (m.t > 0 && m.t < 1) breaks.push_back(m.t);
    for (int j = -24; j < 400; ++j) {
      const Real step = m.width * pow(Real(10), Real(j) / 8);
      if (step > 1) break;
      for (int side : {-1, 1}) {
        const Real t = m.t + side * step;
        if (t > 0 && t < 1 && m.width != kStopRadius) kappa_grid.push_back(t);
        if (j % 16 == 0 && t > 0 && t < 1 && step < Real(0.01)) breaks.push_back(t);
      }
    }
  }
  std::sort(kappa_grid.begin(), kappa_grid.end());
  out.max_curvature = -1;
  for (const Real& t :
       refinedExtrema([&](const Real& x) { return curve.curvature(x); }, kappa_grid, 1, true)) {
    const Real k = curve.curvature(t);
    if (k > out.max_curvature) out.max_curvature = k, out.max_curvature_t = t;
  }
  // Near-zero local minima of |P'×P''| (inflections, where |κ| has a kink, and near-inflections
  // in 3D); none on a straight line, where |P'×P''| is rounding noise.
  {
    const auto cross = [&](const Real& x) {
      return curve.cross(curve.derivative(x, 1), curve.derivative(x, 2));
    };
    std::vector<Real> values(grid.size());
    for (size_t i = 0; i < grid.size(); ++i) values[i] = cross(grid[i]);
    const Real largest = *std::max_element(values.begin(), values.end());
    if (largest > Real(1e-25) * scale * scale) {
      for (size_t i = 1; i + 1 < grid.size(); ++i) {
        if (values[i] <= values[i - 1] && values[i] <= values[i + 1] &&
            values[i] < Real(1e-2) * largest) {
          breaks.push_back(goldenArgMax([&](const Real& x) { return Real(-cross(x)); }, grid[i - 1],
                                        grid[i + 1]));
        }
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  const auto away_from_stops = [&](const Real& t) {
    for (const Real& s : stops)
      if (abs(t - s) < Real(kStopRadius)) return false;
    return true;
  };
  // Length, ∫κ² ds, ∫|κ| ds in one pass.
  const Integrals integrals = integratePieces(
      [&](const Real& t) {
        const RealVector d1 = curve.derivative(t, 1);
        const Real speed = ReferenceCurve::norm(d1);
        if (!away_from_stops(t)) return Integrals{speed, 0, 0};
        const Real cross = curve.cross(d1, curve.derivative(t, 2));
        if (cross == 0) return Integrals{speed, 0, 0};
        const Real kappa = cross / (speed * speed * speed);
        return Integrals{speed, kappa * kappa * speed, kappa * speed};
      },
      breaks);
  out.length = integrals[0];
  out.bending_energy = integrals[1];
  out.total_curvature = integrals[2];
  // E_k = ∫0^1 |P^(k)|² dt: a polynomial of degree ≤ 2n − 2 ≤ 38, exact with 24 nodes.
  for (int k = 1; k <= 3; ++k) {
    out.e[k - 1] = boost::math::quadrature::gauss<Real, 24>::integrate(
        [&](const Real& t) {
          const RealVector d = curve.derivative(t, k);
          return ReferenceCurve::dot(d, d);
        },
        Real(0), Real(1));
  }
  return out;
}

}  // namespace smoothbench::testing
