#include "solvers/exact_functionals.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "solvers/bernstein_polynomial.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/precise_derivatives.hpp"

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

// Where |P'×P''| may have a kink in (0, 1), which hides from the Gauss–Kronrod error estimate:
// integrating piecewise between these points keeps every panel smooth. 2D: the roots of
// N = x'y'' − y'x'' (the inflections); 3D: the stationary points of C = |P'×P''|² (C touches zero
// only at some of them).
std::vector<double> crossStationaryPoints(const BezierCurve& curve) {
  if (curve.degree() < 3) return {};
  const BezierCurve first = curve.hodograph(1);
  const BezierCurve second = curve.hodograph(2);
  auto coordinate = [](const BezierCurve& c, int k) {
    std::array<double, kMaxPoints> coefficients;
    for (int i = 0; i <= c.degree(); ++i) coefficients[i] = c.controlPoints()(i, k);
    return BernsteinPolynomial(
        std::span<const double>(coefficients.data(), static_cast<size_t>(c.degree()) + 1));
  };
  std::array<BernsteinPolynomial, 3> a, b;
  for (int k = 0; k < curve.dim(); ++k) {
    a[k] = coordinate(first, k);
    b[k] = coordinate(second, k);
  }
  const BernsteinPolynomial z = a[0] * b[1] - a[1] * b[0];
  std::vector<double> points;
  const auto keep = [&points](const std::vector<double>& roots) {
    for (double t : roots) {
      if (t > 1e-12 && t < 1.0 - 1e-12) points.push_back(t);
    }
  };
  if (curve.dim() == 2) {
    // C = N², C' = 2NN': of its roots only those of N (the inflections) are kinks of
    // |P'×P''| = |N|; at the roots of N' it is smooth, and a panel edge there buys nothing.
    keep(z.rootsInUnitInterval());
    return points;
  }
  const BernsteinPolynomial x = a[1] * b[2] - a[2] * b[1];
  const BernsteinPolynomial y = a[2] * b[0] - a[0] * b[2];
  const BernsteinPolynomial c = z * z + x * x + y * y;
  keep(c.derivative().rootsInUnitInterval());
  return points;
}

template <typename T>
T squaredNorm(const T* a, int dim) {
  T sum = 0;
  for (int c = 0; c < dim; ++c) sum += a[c] * a[c];
  return sum;
}

template <typename T>
T crossSquaredOf(const T* a, const T* b, int dim) {
  const T z = a[0] * b[1] - a[1] * b[0];
  if (dim == 2) return z * z;
  const T x = a[1] * b[2] - a[2] * b[1];
  const T y = a[2] * b[0] - a[0] * b[2];
  return x * x + y * y + z * z;
}

// The integrands over (P', P''), in double for the ordinary pieces and in long double around
// slow points.
struct SpeedIntegrand {
  template <typename T>
  T operator()(const T* a, const T*, int dim) const {
    return std::sqrt(squaredNorm(a, dim));
  }
};
struct BendingIntegrand {  // κ²|P'| = |P'×P''|² / |P'|⁵
  template <typename T>
  T operator()(const T* a, const T* b, int dim) const {
    const T cross = crossSquaredOf(a, b, dim);
    if (cross == 0) return 0;
    const T speed_squared = squaredNorm(a, dim);
    return cross / (speed_squared * speed_squared * std::sqrt(speed_squared));
  }
};
struct TurningIntegrand {  // κ|P'| = |P'×P''| / |P'|²
  template <typename T>
  T operator()(const T* a, const T* b, int dim) const {
    const T cross = crossSquaredOf(a, b, dim);
    if (cross == 0) return 0;
    return std::sqrt(cross) / squaredNorm(a, dim);
  }
};

// Quadrature error estimate, relative to the value, above which the value is marked inaccurate:
// |G7 − K15| bounds the error of the 7-point rule, the 15-point value is far better.
constexpr double kQuadratureFlagRelative = 0.1 * kMetricRelativeAccuracy;
// At a stop (P' = 0 to working precision) P'×P'' vanishes to second order, ~|P''×P'''|τ²/2 at
// τ = |t − t0|, and is rounding noise (~1e−18 of |P'||P''|) for τ below ~1e−8. The panels start
// at this τ, and the bounded integrand (length, total curvature) is taken as linear on [0, τ]
// (through its values at τ and 2τ): an error of O(τ³).
constexpr double kStopNearField = 1e-6;

// Near a speed minimum of r·H the integrands carry a relative rounding noise of ~1e−18/r (the
// long double error of P', ~1e−18·H, against |P'| ≥ r·H), which no subdivision removes: the
// panels there ask for no more than that (within [1e−13, 1e−8]) and stop after a few bisections.
constexpr double kSpikeNoise = 1e-17;
constexpr double kSpikeToleranceMax = 1e-8;

void accumulate(CurveIntegral& total, const QuadratureEstimate& part) {
  total.value += part.value;
  total.error_estimate += part.error_estimate;
  total.evaluations += part.evaluations;
}

// ∫0^1 integrand(P', P'') dt, adaptive Gauss–Kronrod on the pieces between `breaks`. Around each
// slow speed minimum t_m (spike width w) the pieces are geometric panels t_m ± [w·4^(k−1), w·4^k]
// out to the neighbouring break points, integrated in the local coordinate τ = |t − t_m| with
// the integrand evaluated in long double at t_m ± τ: the adaptive rule then sees a smooth function
// on every panel however narrow the spike, and t keeps its digits below a double's ulp.
template <bool kNeedsSecondDerivative, typename Integrand>
CurveIntegral integrateOverCurve(const BezierCurve& curve, Integrand integrand,
                                 const std::vector<double>& breaks,
                                 const std::vector<SpeedMinimum>& slow) {
  CurveIntegral total;
  const Hodographs h(curve.controlPoints());
  if (h.degree < 1) return total;
  const auto f = [&](double t) {
    double a[3], b[3], basis1[kMaxPoints], basis2[kMaxPoints];
    h.evaluate(t, a, b, basis1, kNeedsSecondDerivative ? basis2 : nullptr);
    return integrand(a, b, h.dim);
  };
  if (slow.empty()) {
    double lo = 0.0;
    for (size_t piece = 0; piece <= breaks.size(); ++piece) {
      const double hi = piece < breaks.size() ? breaks[piece] : 1.0;
      accumulate(total, integrateAdaptive(f, lo, hi, 1e-13, 0.0, 400));
      lo = hi;
    }
    return total;
  }

  const PreciseDerivatives precise(curve.controlPoints());
  struct Node {
    Wide t;
    double first_edge;  // τ of the first panel edge at a slow point, 0 for an ordinary break
    bool stop;
    double tolerance;  // relative, per panel
  };
  std::vector<Node> nodes{{0.0L, 0.0, false, 0.0}, {1.0L, 0.0, false, 0.0}};
  for (const SpeedMinimum& m : slow) {
    const double first_edge = m.stop ? kStopNearField : 0.25 * m.width;
    const double tolerance =
        std::min(kSpikeToleranceMax, std::max(1e-13, kSpikeNoise / std::max(m.relative, 1e-300)));
    nodes.push_back({m.t, std::max(first_edge, 1e-300), m.stop, tolerance});
  }
  // An ordinary break (a stationary point of |P'×P''|) inside the slow region of a slow point,
  // where the speed is below ~kSlowSpeedRelative·H, is dropped: there |P'×P''| ≈ |P'||P''| has
  // no kink to split at, and a double-evaluated piece next to the spike would drown in noise.
  const auto inSlowRegion = [&](double t) {
    for (const SpeedMinimum& m : slow) {
      const double reach = kSlowSpeedRelative * static_cast<double>(precise.speedScale()) /
                           std::max(m.acceleration, std::numeric_limits<double>::min());
      if (std::abs(t - static_cast<double>(m.t)) < 2.0 * reach) return true;
    }
    return false;
  };
  for (double t : breaks) {
    if (!inSlowRegion(t)) nodes.push_back({t, 0.0, false, 0.0});
  }
  std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.t < b.t; });
  // Keep a slow point over an ordinary break at the same place.
  std::vector<Node> merged;
  for (const Node& node : nodes) {
    if (!merged.empty() && node.t <= merged.back().t) {
      if (node.first_edge > merged.back().first_edge) merged.back() = node;
      continue;
    }
    merged.push_back(node);
  }

  // ∫ over |t − t_m| ∈ [0, extent] on the side `side` of a slow point, in long double.
  const auto spikeSide = [&](const Node& slow_point, Wide side, double extent) {
    const auto g = [&](double tau) {
      const Wide t = slow_point.t + side * static_cast<Wide>(tau);
      const WideVector a = precise.derivative(t, 1);
      const WideVector b = kNeedsSecondDerivative ? precise.derivative(t, 2) : WideVector{};
      return static_cast<double>(integrand(a.data(), b.data(), h.dim));
    };
    double lo = 0.0;
    double hi = std::min(slow_point.first_edge, extent);
    if (slow_point.stop) {
      total.value += hi * (1.5 * g(hi) - 0.5 * g(2.0 * hi));  // linear through τ, 2τ
      total.evaluations += 2;
      lo = hi;
      hi *= 4.0;
    }
    for (; lo < extent; hi *= 4.0) {
      hi = std::min(hi, extent);
      accumulate(total, integrateAdaptive(g, lo, hi, slow_point.tolerance, 0.0, 60));
      lo = hi;
    }
  };
  for (size_t piece = 0; piece + 1 < merged.size(); ++piece) {
    const Node& left = merged[piece];
    const Node& right = merged[piece + 1];
    const double length = static_cast<double>(right.t - left.t);
    const bool left_slow = left.first_edge > 0.0;
    const bool right_slow = right.first_edge > 0.0;
    if (!left_slow && !right_slow) {
      accumulate(total, integrateAdaptive(f, static_cast<double>(left.t),
                                          static_cast<double>(right.t), 1e-13, 0.0, 400));
    } else if (left_slow && right_slow) {
      spikeSide(left, 1.0L, 0.5 * length);
      spikeSide(right, -1.0L, length - 0.5 * length);
    } else if (left_slow) {
      spikeSide(left, 1.0L, length);
    } else {
      spikeSide(right, -1.0L, length);
    }
  }
  return total;
}

// P' and P'' as scaled Bernstein coefficients C(m, i)·q_i per coordinate, for evaluation in O(m)
// as s^m Σ C(m,i) q_i (t/s)^i for t ≤ ½ (s = 1 − t) and t^m Σ C(m,i) q_i (s/t)^(m−i) above: the
// same rounding bound as de Casteljau (relative to Σ |q_i| B_i(t)), a fraction of the work.
struct ScaledHodographs {
  int m1 = -1;  // degree of P' (−1: none)
  int m2 = -1;  // degree of P'' (−1: none)
  int dim = 2;
  std::array<std::array<double, kMaxPoints>, 3> first{};
  std::array<std::array<double, kMaxPoints>, 3> second{};

  explicit ScaledHodographs(const Hodographs& h) : dim(h.dim) {
    m1 = h.degree - 1;
    m2 = h.degree - 2;
    for (int c = 0; c < dim; ++c) {
      for (int i = 0; i <= m1; ++i) first[c][i] = kBinomial.value[m1][i] * h.first[i][c];
      for (int i = 0; i <= m2; ++i) second[c][i] = kBinomial.value[m2][i] * h.second[i][c];
    }
  }
};

// Which of the three functionals an integration computes (bit k: functional k, in the order of
// allIntegrands).
enum FunctionalMask : unsigned { kLengthBit = 1u, kBendingBit = 2u, kTurningBit = 4u };

struct TriplePanel {
  double a = 0.0;
  double b = 0.0;
  std::array<double, 3> value{};
  std::array<double, 3> error{};
};

// One 7–15 panel of the three integrands |P'|, κ²|P'| = |P'×P''|²/|P'|⁵ and κ|P'| = |P'×P''|/|P'|²
// (0 where P'×P'' = 0). The 15 nodes are evaluated together, loop by loop over the nodes (which
// the compiler vectorizes): P' and P'' from ScaledHodographs, the nodes up to ½ by Horner in t/s
// from the top coefficient, the others in s/t from the bottom one.
template <bool kSecond>
TriplePanel kronrodTriple(const ScaledHodographs& h, double a, double b) {
  constexpr int kNodes = 15;
  const GaussKronrod15& rule = gaussKronrod15();
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double t[kNodes], r[kNodes], power1[kNodes], power2[kNodes];
  int split = 0;  // nodes [0, split) are ≤ ½ (the nodes ascend)
  for (int j = 0; j < kNodes; ++j) {
    t[j] = center + half * rule.nodes[j];
    if (t[j] <= 0.5) split = j + 1;
  }
  double base[kNodes];
  for (int j = 0; j < split; ++j) {
    base[j] = 1.0 - t[j];
    r[j] = t[j] / base[j];
  }
  for (int j = split; j < kNodes; ++j) {
    base[j] = t[j];
    r[j] = (1.0 - t[j]) / t[j];
  }
  for (int j = 0; j < kNodes; ++j) power2[j] = 1.0;
  for (int i = 0; i < h.m2; ++i) {
    for (int j = 0; j < kNodes; ++j) power2[j] *= base[j];
  }
  for (int j = 0; j < kNodes; ++j) power1[j] = h.m2 >= 0 ? power2[j] * base[j] : 1.0;
  // Horner over the nodes: sum_j ← sum_j·r_j + q_i, with q from the top for the low nodes and
  // from the bottom for the others.
  using NodeValues = std::array<double, kNodes>;
  const auto horner = [&](const std::array<double, kMaxPoints>& q, int m) {
    NodeValues out;
    for (int j = 0; j < split; ++j) out[j] = q[m];
    for (int j = split; j < kNodes; ++j) out[j] = q[0];
    for (int i = 1; i <= m; ++i) {
      const double top = q[m - i];
      const double bottom = q[i];
      for (int j = 0; j < split; ++j) out[j] = out[j] * r[j] + top;
      for (int j = split; j < kNodes; ++j) out[j] = out[j] * r[j] + bottom;
    }
    return out;
  };
  NodeValues d1[3], d2[3];
  for (int c = 0; c < 3; ++c) {
    d1[c].fill(0.0);
    d2[c].fill(0.0);
  }
  if (h.m1 >= 0) {
    for (int c = 0; c < h.dim; ++c) {
      d1[c] = horner(h.first[c], h.m1);
      for (int j = 0; j < kNodes; ++j) d1[c][j] *= power1[j];
      if (kSecond && h.m2 >= 0) {
        d2[c] = horner(h.second[c], h.m2);
        for (int j = 0; j < kNodes; ++j) d2[c][j] *= power2[j];
      }
    }
  }
  // The integrands of allIntegrands, node by node in the same arithmetic, as loops over the nodes.
  double speed_squared[kNodes], cross[kNodes], f[3][kNodes];
  for (int j = 0; j < kNodes; ++j) {
    speed_squared[j] = d1[0][j] * d1[0][j] + d1[1][j] * d1[1][j];
    const double z = d1[0][j] * d2[1][j] - d1[1][j] * d2[0][j];
    cross[j] = z * z;
  }
  if (h.dim == 3) {
    for (int j = 0; j < kNodes; ++j) {
      speed_squared[j] += d1[2][j] * d1[2][j];
      const double x = d1[1][j] * d2[2][j] - d1[2][j] * d2[1][j];
      const double y = d1[2][j] * d2[0][j] - d1[0][j] * d2[2][j];
      cross[j] = x * x + y * y + cross[j];
    }
  }
  for (int j = 0; j < kNodes; ++j) {
    const double speed = std::sqrt(speed_squared[j]);
    f[0][j] = speed;
    // P'×P'' = 0 exactly where P' = 0: dividing by 1 there gives the integrands' 0 without a
    // branch (so the loop vectorizes); elsewhere 0/positive is 0 as well.
    const double safe_squared = speed_squared[j] > 0.0 ? speed_squared[j] : 1.0;
    const double safe = speed_squared[j] > 0.0 ? speed : 1.0;
    f[1][j] = cross[j] / (safe_squared * safe_squared * safe);
    f[2][j] = std::sqrt(cross[j]) / safe_squared;
  }
  // Σ_j w_j f_k(t_j) for the Kronrod and the Gauss weights, the three functionals side by side.
  double kronrod[3] = {0.0, 0.0, 0.0}, gauss[3] = {0.0, 0.0, 0.0};
  for (int j = 0; j < kNodes; ++j) {
    for (int k = 0; k < 3; ++k) {
      kronrod[k] += rule.kronrod[j] * f[k][j];
      gauss[k] += rule.gauss[j] * f[k][j];
    }
  }
  TriplePanel panel{a, b, {}, {}};
  for (int k = 0; k < 3; ++k) {
    panel.value[k] = half * kronrod[k];
    panel.error[k] = std::abs(half * (kronrod[k] - gauss[k]));
  }
  return panel;
}

// Relative tolerance of the adaptive integrals, on the summed |G7 − K15| estimates.
constexpr double kAdaptiveRelativeTolerance = 1e-13;
constexpr int kMaxPanels = 400;
// Initial panels per unit of t, n + 2 for degree n: the integrands of a degree-n curve need
// about that many 7–15 panels at 1e−13 in any case (measured: 15 on [0, 1] at degree 6), and
// bisecting down to them from one panel evaluates every parent in vain.
double initialPanelsPerUnit(int degree) {
  return degree + 2.0;
}

// The functionals of `mask` over [0, 1] for a curve without slow points (plain double
// evaluation is accurate there), adaptive Gauss–Kronrod 7–15 from one evaluation of P' and P''
// per node for all of them: the panels start as the pieces between `breaks`, cut into at most
// 1/initialPanelsPerUnit, and the panel with the largest error relative to its functional's
// tolerance is bisected until every functional's summed estimate is within
// kAdaptiveRelativeTolerance of its value (or kMaxPanels, or a panel too narrow to halve).
std::array<CurveIntegral, 3> integrateFunctionals(const BezierCurve& curve,
                                                  const std::vector<double>& breaks,
                                                  unsigned mask) {
  std::array<CurveIntegral, 3> result{};
  const Hodographs h(curve.controlPoints());
  if (h.degree < 1) return result;
  const ScaledHodographs scaled(h);
  const bool second = (mask & (kBendingBit | kTurningBit)) != 0;
  const auto panel = [&](double a, double b) {
    return second ? kronrodTriple<true>(scaled, a, b) : kronrodTriple<false>(scaled, a, b);
  };
  boost::container::small_vector<TriplePanel, 64> panels;
  double lo = 0.0;
  for (size_t piece = 0; piece <= breaks.size(); ++piece) {
    const double hi = piece < breaks.size() ? breaks[piece] : 1.0;
    if (hi > lo) {
      const int count =
          std::max(1, static_cast<int>(std::ceil((hi - lo) * initialPanelsPerUnit(h.degree))));
      for (int j = 0; j < count; ++j) {
        const double a = j == 0 ? lo : lo + (hi - lo) * j / count;
        const double b = j + 1 == count ? hi : lo + (hi - lo) * (j + 1) / count;
        panels.push_back(panel(a, b));
      }
    }
    lo = std::max(lo, hi);
  }
  int evaluations = 15 * static_cast<int>(panels.size());
  std::array<double, 3> value{}, error{};
  while (true) {
    value = {0.0, 0.0, 0.0};
    error = {0.0, 0.0, 0.0};
    for (const TriplePanel& p : panels) {
      for (int k = 0; k < 3; ++k) {
        value[k] += p.value[k];
        error[k] += p.error[k];
      }
    }
    std::array<double, 3> tolerance{};
    bool done = true;
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      if (!(mask & (1u << k))) continue;
      tolerance[k] = kAdaptiveRelativeTolerance * std::abs(value[k]);
      if (!std::isfinite(value[k])) finite = false;
      if (error[k] > tolerance[k]) done = false;
    }
    if (done || !finite || static_cast<int>(panels.size()) >= kMaxPanels) break;
    size_t worst = 0;
    double worst_score = -1.0;
    for (size_t i = 0; i < panels.size(); ++i) {
      double score = 0.0;
      for (int k = 0; k < 3; ++k) {
        if (!(mask & (1u << k)) || panels[i].error[k] == 0.0) continue;
        score = std::max(score, tolerance[k] > 0.0 ? panels[i].error[k] / tolerance[k]
                                                   : std::numeric_limits<double>::infinity());
      }
      if (score > worst_score) {
        worst_score = score;
        worst = i;
      }
    }
    const TriplePanel split = panels[worst];
    const double middle = 0.5 * (split.a + split.b);
    if (!(middle > split.a && middle < split.b)) break;  // cannot be halved any more
    panels[worst] = panel(split.a, middle);
    panels.push_back(panel(middle, split.b));
    evaluations += 30;
  }
  for (int k = 0; k < 3; ++k) {
    result[k].value = value[k];
    result[k].error_estimate = error[k];
    result[k].evaluations = evaluations;
  }
  return result;
}

// Marks an imprecise result: an unresolved near-cusp, or the quadrature's subdivision limit.
void markAccuracy(CurveIntegral& result, std::string near_cusp) {
  if (!near_cusp.empty()) {
    result.inaccuracy = std::move(near_cusp);
  } else if (result.error_estimate > kQuadratureFlagRelative * std::abs(result.value)) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer,
                  "adaptive quadrature stopped with an estimated error of %.3g relative",
                  result.error_estimate / std::abs(result.value));
    result.inaccuracy = buffer;
  }
}

}  // namespace

CurveIntegral arcLength(const BezierCurve& curve) {
  const std::vector<SpeedMinimum> slow = slowSpeedMinima(curve);
  CurveIntegral result = slow.empty()
                             ? integrateFunctionals(curve, {}, kLengthBit)[0]
                             : integrateOverCurve<false>(curve, SpeedIntegrand{}, {}, slow);
  markAccuracy(result, "");
  return result;
}

namespace {

// ∫κ² ds of a curve with slow speed minima (found by the caller).
CurveIntegral bendingEnergyWith(const BezierCurve& curve, const std::vector<SpeedMinimum>& slow) {
  for (const SpeedMinimum& m : slow) {
    // κ ~ 1/|t − t0| at a cusp or stop, so κ²|P'| ~ 1/|t − t0|: the integral diverges.
    if (m.stop) {
      return {std::numeric_limits<double>::infinity(), 0.0, 0, nearCuspInaccuracy(slow)};
    }
  }
  CurveIntegral result = integrateOverCurve<true>(curve, BendingIntegrand{}, {}, slow);
  markAccuracy(result, nearCuspInaccuracy(slow));
  return result;
}

// ∫|κ| ds of a curve with slow speed minima (a copy: its stops are filtered here).
CurveIntegral totalCurvatureWith(const BezierCurve& curve, std::vector<SpeedMinimum> slow) {
  CurveIntegral result =
      integrateOverCurve<true>(curve, TurningIntegrand{}, crossStationaryPoints(curve), slow);
  // The integrand stays bounded at a cusp (a stop where κ is unbounded, P''×P''' ≠ 0).
  std::erase_if(slow, [](const SpeedMinimum& m) { return m.stop && m.curvature_unbounded; });
  markAccuracy(result, nearCuspInaccuracy(slow));
  return result;
}

}  // namespace

CurveIntegral bendingEnergy(const BezierCurve& curve) {
  if (curve.degree() < 2 || isStraight(curve)) return CurveIntegral{};
  const std::vector<SpeedMinimum> slow = slowSpeedMinima(curve);
  if (!slow.empty()) return bendingEnergyWith(curve, slow);
  CurveIntegral result = integrateFunctionals(curve, {}, kBendingBit)[1];
  markAccuracy(result, "");
  return result;
}

CurveIntegral totalCurvature(const BezierCurve& curve) {
  if (curve.degree() < 2 || isStraight(curve)) return CurveIntegral{};
  const std::vector<SpeedMinimum> slow = slowSpeedMinima(curve);
  if (!slow.empty()) return totalCurvatureWith(curve, slow);
  CurveIntegral result = integrateFunctionals(curve, crossStationaryPoints(curve), kTurningBit)[2];
  markAccuracy(result, "");
  return result;
}

CurveFunctionals curveFunctionals(const BezierCurve& curve) {
  CurveFunctionals out;
  const std::vector<SpeedMinimum> slow = slowSpeedMinima(curve);
  const bool straight = curve.degree() < 2 || isStraight(curve);
  if (!slow.empty()) {
    out.length = integrateOverCurve<false>(curve, SpeedIntegrand{}, {}, slow);
    markAccuracy(out.length, "");
    if (!straight) {
      out.bending_energy = bendingEnergyWith(curve, slow);
      out.total_curvature = totalCurvatureWith(curve, slow);
    }
    return out;
  }
  if (straight) {
    out.length = integrateFunctionals(curve, {}, kLengthBit)[0];
    markAccuracy(out.length, "");
    return out;
  }
  // One pass for all three, split at the stationary points of |P'×P''| that ∫|κ| ds needs (the
  // other two integrands are smooth there: extra panel edges cost them nothing in accuracy).
  const std::array<CurveIntegral, 3> all = integrateFunctionals(
      curve, crossStationaryPoints(curve), kLengthBit | kBendingBit | kTurningBit);
  out.length = all[0];
  out.bending_energy = all[1];
  out.total_curvature = all[2];
  markAccuracy(out.length, "");
  markAccuracy(out.bending_energy, "");
  markAccuracy(out.total_curvature, "");
  return out;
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
