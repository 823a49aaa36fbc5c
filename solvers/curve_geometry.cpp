#include "solvers/curve_geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "solvers/bernstein_polynomial.hpp"
#include "solvers/precise_derivatives.hpp"

namespace smoothbench {
namespace {

constexpr Wide kWideEpsilon = std::numeric_limits<Wide>::epsilon();
// Collinearity tolerance of isStraight (relative cross product of hodograph control points).
constexpr double kStraightRelative = 1e-13;
// At a stop, P''×P''' below this fraction of |P''||P'''| leaves κ's boundedness undecided.
constexpr Wide kParallelRelative = 1e-6L;

// One coordinate of a hodograph as a scalar Bernstein polynomial.
BernsteinPolynomial coordinate(const BezierCurve& curve, int c) {
  const ControlPoints& p = curve.controlPoints();
  std::array<double, kMaxDegree + 1> coefficients;
  for (int i = 0; i < p.rows(); ++i) coefficients[i] = p(i, c);
  return BernsteinPolynomial(
      std::span<const double>(coefficients.data(), static_cast<size_t>(p.rows())));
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

// S = |P'|² from the first `dim` coordinates of the first hodograph.
BernsteinPolynomial speedSquared(const std::array<BernsteinPolynomial, kMaxDim>& d1, int dim) {
  BernsteinPolynomial s = d1[0] * d1[0];
  for (int c = 1; c < dim; ++c) s = s + d1[c] * d1[c];
  return s;
}

// The first hodograph's coordinates as scalar polynomials.
std::array<BernsteinPolynomial, kMaxDim> firstHodographCoordinates(const BezierCurve& curve) {
  const BezierCurve first = curve.hodograph(1);
  std::array<BernsteinPolynomial, kMaxDim> d1;
  for (int c = 0; c < curve.dim(); ++c) d1[c] = coordinate(first, c);
  return d1;
}

Wide norm(const WideVector& v) {
  return std::sqrt(dotProduct(v, v));
}

// g(t) = P'(t)·P''(t) = S'(t)/2, evaluated directly.
Wide speedSlope(const PreciseDerivatives& d, Wide t) {
  return dotProduct(d.derivative(t, 1), d.derivative(t, 2));
}

// A root of f in [a, b] with f(a) < 0 < f(b) (either orientation of the signs works): Illinois
// false position with a bisection whenever the bracket has not halved in three steps, to a few
// long double ulps of t.
template <typename F>
Wide refineBracketedRoot(F f, Wide a, Wide b, Wide fa, Wide fb) {
  int side = 0;
  Wide width_before = b - a;
  for (int iteration = 0; iteration < 300; ++iteration) {
    const Wide middle = 0.5L * (a + b);
    if (b - a <= 4.0L * kWideEpsilon * std::max(std::fabs(a), std::fabs(b)) ||
        !(middle > a && middle < b)) {
      break;
    }
    Wide x;
    if (iteration % 3 == 2 && (b - a) > 0.5L * width_before) {
      x = middle;
    } else {
      x = (a * fb - b * fa) / (fb - fa);
      if (!(x > a && x < b)) x = middle;
    }
    if (iteration % 3 == 2) width_before = b - a;
    const Wide fx = f(x);
    if (fx == 0.0L) return x;
    if ((fx < 0.0L) == (fa < 0.0L)) {
      a = x;
      fa = fx;
      if (side == -1) fb *= 0.5L;
      side = -1;
    } else {
      b = x;
      fb = fx;
      if (side == 1) fa *= 0.5L;
      side = 1;
    }
  }
  return std::fabs(fa) < std::fabs(fb) ? a : b;
}

// Maximum of f on [a, b] (unimodal there) by golden section, to 1e−13 of the bracket: f's value
// is then within ~1e−26 relative of the maximum.
template <typename F>
Wide goldenMaximum(F f, Wide a, Wide b) {
  const Wide ratio = 0.5L * (3.0L - std::sqrt(5.0L));
  const Wide stop_width = 1e-13L * (b - a);
  Wide x1 = a + ratio * (b - a);
  Wide x2 = b - ratio * (b - a);
  Wide f1 = f(x1);
  Wide f2 = f(x2);
  for (int iteration = 0; iteration < 200 && b - a > stop_width; ++iteration) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = b - ratio * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = a + ratio * (b - a);
      f1 = f(x1);
    }
    if (!(x1 < x2)) break;
  }
  return f1 >= f2 ? x1 : x2;
}

// Locates the speed minimum whose root of S' the double polynomial placed at `t_root`: widens a
// bracket until g = P'·P'' goes from negative to positive across it, then refines the root.
// Returns false for a maximum of the speed or a root that is not a sign change.
bool refineSpeedMinimum(const PreciseDerivatives& d, double t_root, Wide& t) {
  const auto g = [&](Wide x) { return speedSlope(d, x); };
  for (Wide delta = 1e-15L; delta <= 1e-3L; delta *= 4.0L) {
    const Wide a = std::max(0.0L, static_cast<Wide>(t_root) - delta);
    const Wide b = std::min(1.0L, static_cast<Wide>(t_root) + delta);
    const Wide ga = g(a);
    const Wide gb = g(b);
    if (ga < 0.0L && gb > 0.0L) {
      t = refineBracketedRoot(g, a, b, ga, gb);
      return true;
    }
    if (ga > 0.0L && gb < 0.0L) return false;  // a maximum of the speed
  }
  return false;
}

SpeedMinimum describeMinimum(const PreciseDerivatives& d, Wide t) {
  SpeedMinimum minimum;
  minimum.t = t;
  const WideVector d1 = d.derivative(t, 1);
  const WideVector d2 = d.derivative(t, 2);
  const Wide speed = norm(d1);
  const Wide acceleration = norm(d2);
  const Wide scale = d.speedScale();
  minimum.speed = static_cast<double>(speed);
  minimum.relative = scale > 0.0L ? static_cast<double>(speed / scale) : 0.0;
  minimum.acceleration = static_cast<double>(acceleration);
  minimum.width = acceleration > 0.0L ? static_cast<double>(speed / acceleration)
                                      : std::numeric_limits<double>::infinity();
  minimum.stop = minimum.relative <= kCuspSpeedRelative;
  if (minimum.stop) {
    // P' ≈ P''τ + P'''τ²/2, P'×P'' ≈ (P''×P''')τ²/2: κ ~ |P''×P'''| / (2|P''|³|τ|) → ∞ unless
    // P'' ∥ P''' (then the curve may just reverse along a smooth trace, κ bounded).
    const WideVector d3 = d.derivative(t, 3);
    const Wide cross = crossNorm(d2, d3, d.dim());
    minimum.curvature_unbounded = acceleration > kParallelRelative * scale &&
                                  cross > kParallelRelative * acceleration * norm(d3);
  }
  return minimum;
}

std::vector<SpeedMinimum> findSpeedMinima(const BezierCurve& curve, const PreciseDerivatives& d) {
  std::vector<SpeedMinimum> minima;
  const int n = curve.degree();
  if (n < 1) return minima;
  if (n == 1 || d.speedScale() == 0.0L) {
    minima.push_back(describeMinimum(d, 0.0L));  // constant P' (or a point): one minimum
    return minima;
  }
  std::vector<Wide> at;
  if (speedSlope(d, 0.0L) >= 0.0L) at.push_back(0.0L);
  const auto d1 = firstHodographCoordinates(curve);
  for (double root : speedSquared(d1, curve.dim()).derivative().rootsInUnitInterval()) {
    Wide t;
    if (refineSpeedMinimum(d, root, t)) at.push_back(t);
  }
  if (speedSlope(d, 1.0L) <= 0.0L) at.push_back(1.0L);
  std::sort(at.begin(), at.end());
  for (size_t i = 0; i < at.size(); ++i) {
    if (i > 0 && at[i] - at[i - 1] <= 8.0L * kWideEpsilon) continue;  // one minimum found twice
    minima.push_back(describeMinimum(d, at[i]));
  }
  return minima;
}

// True when no speed minimum can be slow: |P'(t)| ≥ u·P'(t) ≥ min_i u·h_i for any unit u (P' is a
// convex combination of the h_i), here u along the chord, against kSlowSpeedRelative·H. All in
// double; the 1 % margin covers the rounding of h_i and H (long double in PreciseDerivatives).
bool cannotBeSlow(const BezierCurve& curve) {
  const int n = curve.degree();
  if (n < 1) return true;
  const ControlPoints& p = curve.controlPoints();
  const Point chord = p.row(n).transpose() - p.row(0).transpose();
  const double chord_norm = chord.norm();
  if (!(chord_norm > 0.0)) return false;
  double lowest = std::numeric_limits<double>::infinity();
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxDim> leg =
        n * (p.row(i + 1) - p.row(i));
    lowest = std::min(lowest, leg.dot(chord.transpose()) / chord_norm);
    scale = std::max(scale, leg.norm());
  }
  return lowest >= 1.01 * kSlowSpeedRelative * scale;
}

std::vector<SpeedMinimum> findSlowSpeedMinima(const BezierCurve& curve,
                                              const PreciseDerivatives& d) {
  std::vector<SpeedMinimum> slow = findSpeedMinima(curve, d);
  std::erase_if(slow, [](const SpeedMinimum& m) { return !(m.relative < kSlowSpeedRelative); });
  return slow;
}

// Parameters of the local maxima of κ around a slow speed minimum: κ sampled at t_m ± w·2^k
// (w the spike width) out to where the speed is no longer slow, each sampled local maximum then
// refined by golden section between its neighbours.
void addSpikeCandidates(const PreciseDerivatives& d, const SpeedMinimum& minimum,
                        std::vector<Wide>& candidates) {
  const auto kappa = [&](Wide t) {
    return curvatureFrom(d.derivative(t, 1), d.derivative(t, 2), d.dim());
  };
  const Wide fast = 2.0L * kSlowSpeedRelative * d.speedScale();
  const Wide width = std::isfinite(minimum.width) ? std::max<Wide>(minimum.width, 1e-30L) : 1e-3L;
  std::vector<Wide> samples{minimum.t};
  for (const Wide side : {-1.0L, 1.0L}) {
    for (Wide step = 0.25L * width; step < 2.0L; step *= 2.0L) {
      const Wide t = minimum.t + side * step;
      if (t <= 0.0L || t >= 1.0L) {
        samples.push_back(t <= 0.0L ? 0.0L : 1.0L);
        break;
      }
      samples.push_back(t);
      if (norm(d.derivative(t, 1)) > fast) break;
    }
  }
  std::sort(samples.begin(), samples.end());
  std::vector<Wide> values(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) values[i] = kappa(samples[i]);
  for (size_t i = 1; i + 1 < samples.size(); ++i) {
    if (values[i] >= values[i - 1] && values[i] >= values[i + 1]) {
      candidates.push_back(goldenMaximum(kappa, samples[i - 1], samples[i + 1]));
    }
  }
}

std::string formatted(const char* format, double a, double b) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

}  // namespace

double curvatureAt(const BezierCurve& curve, double t) {
  if (curve.degree() < 2) return 0.0;
  return curvatureFromDerivatives(curve.derivative(t, 1), curve.derivative(t, 2));
}

double speedAt(const BezierCurve& curve, double t) {
  return curve.derivative(t, 1).norm();
}

std::vector<SpeedMinimum> speedMinima(const BezierCurve& curve) {
  return findSpeedMinima(curve, PreciseDerivatives(curve.controlPoints()));
}

std::vector<SpeedMinimum> slowSpeedMinima(const BezierCurve& curve) {
  if (curve.degree() < 1 || cannotBeSlow(curve)) return {};
  return findSlowSpeedMinima(curve, PreciseDerivatives(curve.controlPoints()));
}

bool isStraight(const BezierCurve& curve) {
  const int n = curve.degree();
  const ControlPoints& p = curve.controlPoints();
  int longest = -1;
  double longest_norm = 0.0;
  for (int i = 0; i < n; ++i) {
    const double leg = (p.row(i + 1) - p.row(i)).norm();
    if (leg > longest_norm) {
      longest_norm = leg;
      longest = i;
    }
  }
  if (longest < 0) return true;  // a point
  const Point direction = (p.row(longest + 1) - p.row(longest)).transpose() / longest_norm;
  for (int i = 0; i < n; ++i) {
    const Point leg = (p.row(i + 1) - p.row(i)).transpose();
    const double cross = curve.dim() == 2
                             ? std::abs(leg(0) * direction(1) - leg(1) * direction(0))
                             : Eigen::Vector3d(leg).cross(Eigen::Vector3d(direction)).norm();
    if (cross > kStraightRelative * longest_norm) return false;
  }
  return true;
}

std::string nearCuspInaccuracy(const std::vector<SpeedMinimum>& slow) {
  for (const SpeedMinimum& m : slow) {
    if (m.stop && !m.curvature_unbounded) {
      return formatted(
          "P' = 0 at t = %.17g (speed %.3g of the hodograph scale) with P'' parallel to P''': "
          "the curvature there (bounded or not) is not resolvable in floating point",
          static_cast<double>(m.t), m.relative);
    }
  }
  for (const SpeedMinimum& m : slow) {
    if (!m.stop && m.relative < kResolvedSpeedRelative) {
      return formatted(
          "near-cusp at t = %.17g: minimum speed %.3g of the hodograph scale is below 1e-10, "
          "too narrow a curvature spike to resolve to 1e-6 in long double",
          static_cast<double>(m.t), m.relative);
    }
  }
  return "";
}

CurveExtremum maxCurvature(const BezierCurve& curve) {
  const int n = curve.degree();
  const int dim = curve.dim();
  if (n < 2 || isStraight(curve)) return {0.0, 0.0, ""};
  // The long double derivatives only where a slow speed minimum can be (see cannotBeSlow).
  const bool maybe_slow = !cannotBeSlow(curve);
  const std::optional<PreciseDerivatives> precise =
      maybe_slow ? std::optional<PreciseDerivatives>(curve.controlPoints()) : std::nullopt;
  const std::vector<SpeedMinimum> slow =
      maybe_slow ? findSlowSpeedMinima(curve, *precise) : std::vector<SpeedMinimum>{};
  for (const SpeedMinimum& m : slow) {
    if (m.stop) {
      return {std::numeric_limits<double>::infinity(), static_cast<double>(m.t),
              nearCuspInaccuracy(slow)};
    }
  }

  const BezierCurve first = curve.hodograph(1);
  const BezierCurve second = curve.hodograph(2);
  std::array<BernsteinPolynomial, kMaxDim> d1;
  std::array<BernsteinPolynomial, kMaxDim> d2;
  for (int c = 0; c < dim; ++c) {
    d1[c] = coordinate(first, c);
    d2[c] = coordinate(second, c);
  }
  // P'×P'' (one component in 2D, three in 3D).
  std::array<BernsteinPolynomial, kMaxDim> cross;
  if (dim == 2) {
    cross[0] = d1[0] * d2[1] - d1[1] * d2[0];
  } else {
    cross[0] = d1[1] * d2[2] - d1[2] * d2[1];
    cross[1] = d1[2] * d2[0] - d1[0] * d2[2];
    cross[2] = d1[0] * d2[1] - d1[1] * d2[0];
  }
  const BernsteinPolynomial s = speedSquared(d1, dim);
  // Stationary points of κ (2D, N = x'y'' − y'x'') or κ² (3D, C = |P'×P''|²).
  BernsteinPolynomial numerator;
  if (dim == 2) {
    numerator = 2.0 * (cross[0].derivative() * s) - 3.0 * (cross[0] * s.derivative());
  } else {
    const BernsteinPolynomial c = cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2];
    numerator = c.derivative() * s - 3.0 * (c * s.derivative());
  }
  std::vector<Wide> candidates{0.0L, 1.0L};
  for (double t : numerator.rootsInUnitInterval()) candidates.push_back(t);
  for (const SpeedMinimum& m : slow) addSpikeCandidates(*precise, m, candidates);

  // Without slow points double evaluation is accurate to a few ulps (and keeps the values of
  // earlier versions bit for bit); with them every candidate is valued in long double.
  Wide best_value = -1.0L;
  Wide best_t = 0.0L;
  for (Wide t : candidates) {
    const Wide kappa =
        slow.empty() ? curvatureFromDerivatives(first.evaluate(static_cast<double>(t)),
                                                second.evaluate(static_cast<double>(t)))
                     : curvatureFrom(precise->derivative(t, 1), precise->derivative(t, 2), dim);
    if (kappa > best_value) {
      best_value = kappa;
      best_t = t;
    }
  }
  return {static_cast<double>(best_value), static_cast<double>(best_t), nearCuspInaccuracy(slow)};
}

CurveExtremum minSpeed(const BezierCurve& curve) {
  if (curve.degree() < 1) return {0.0, 0.0, ""};
  CurveExtremum slowest{std::numeric_limits<double>::infinity(), 0.0, ""};
  if (curve.degree() >= 2 && cannotBeSlow(curve)) {
    // Every speed minimum is above kSlowSpeedRelative·H: double is accurate to ~1e−13 there
    // (evaluation error ~nεH against a speed ≥ 0.05·H), and the speed is flat at a root of S'
    // (an error δ in t changes it by O(δ²)). So the minimum over the roots of S' in double.
    const BezierCurve first = curve.hodograph(1);
    std::array<BernsteinPolynomial, kMaxDim> d1;
    for (int c = 0; c < curve.dim(); ++c) d1[c] = coordinate(first, c);
    for (double t : speedSquared(d1, curve.dim()).derivative().rootsInUnitInterval()) {
      const double speed = first.evaluate(t).norm();
      if (speed < slowest.value) slowest = {speed, t, ""};
    }
  } else {
    for (const SpeedMinimum& m : speedMinima(curve)) {
      if (m.speed < slowest.value) slowest = {m.speed, static_cast<double>(m.t), ""};
    }
  }
  for (double t : {0.0, 1.0}) {  // the ends, and in case the root isolation left one out
    const double speed = speedAt(curve, t);
    if (speed < slowest.value) slowest = {speed, t, ""};
  }
  return slowest;
}

}  // namespace smoothbench
