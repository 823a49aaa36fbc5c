#include "solvers/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "solvers/bernstein_polynomial.hpp"
#include "solvers/overloaded.hpp"

namespace smoothbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// A helix arc turning more than this many times is refused (distance NaN) rather than scanned
/// zero by zero: no planner produces one, and a corrupted sweep must not hang the harness.
constexpr double kMaxHelixTurns = 1e5;

// C(m, k) for m ≤ 2·kMaxDegree − 1 (the degree of (P − c)·P'), exact in double (≤ C(39, 19)).
struct BinomialTable {
  static constexpr int kRows = 2 * kMaxDegree;
  std::array<std::array<double, kRows>, kRows> value{};
  constexpr BinomialTable() {
    for (int m = 0; m < kRows; ++m) {
      value[m][0] = value[m][m] = 1.0;
      for (int k = 1; k < m; ++k) value[m][k] = value[m - 1][k - 1] + value[m - 1][k];
    }
  }
};
constexpr BinomialTable kBinomial;

// Keeps the smaller of `best` and the distance from target to point_at(s).
template <class PointAt>
void consider(const PointAt& point_at, double s, const Point& target, SegmentClosestPoint& best) {
  const double distance = (point_at(s) - target).norm();
  if (distance < best.distance) best = {distance, s};
}

template <class PointAt>
SegmentClosestPoint endsOnly(const PointAt& point_at, const Point& target) {
  SegmentClosestPoint best{(point_at(0.0) - target).norm(), 0.0};
  consider(point_at, 1.0, target, best);
  return best;
}

// Stationary points of |P(t) − c|²: roots of (P − c)·P', degree 2n − 1, in Bernstein form. The
// product of a_i = p_i − c (degree n) and b_j = n (p_{j+1} − p_j) (degree n − 1) has the
// coefficients g_k = Σ_{i+j=k} C(n,i) C(n−1,j) / C(2n−1,k) a_i·b_j.
SegmentClosestPoint closestOnBezier(const BezierSegment& bezier, const Point& target) {
  const BezierCurve& curve = bezier.curve;
  const auto segment = [&](double t) { return curve.evaluate(t); };
  SegmentClosestPoint best = endsOnly(segment, target);
  const int n = curve.degree();
  if (n < 1) return best;
  const ControlPoints& p = curve.controlPoints();
  const int dim = curve.dim();
  std::array<std::array<double, kMaxDim>, kMaxDegree + 1> a{};
  std::array<std::array<double, kMaxDim>, kMaxDegree> b{};
  for (int i = 0; i <= n; ++i) {
    for (int c = 0; c < dim; ++c) a[i][c] = kBinomial.value[n][i] * (p(i, c) - target[c]);
  }
  for (int j = 0; j < n; ++j) {
    for (int c = 0; c < dim; ++c) b[j][c] = kBinomial.value[n - 1][j] * n * (p(j + 1, c) - p(j, c));
  }
  const int m = 2 * n - 1;
  std::vector<double> g(static_cast<size_t>(m) + 1, 0.0);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < n; ++j) {
      double dot = 0.0;
      for (int c = 0; c < dim; ++c) dot += a[i][c] * b[j][c];
      g[static_cast<size_t>(i + j)] += dot;
    }
  }
  for (int k = 0; k <= m; ++k) g[static_cast<size_t>(k)] /= kBinomial.value[m][k];
  for (double t : BernsteinPolynomial(std::move(g)).rootsInUnitInterval()) {
    consider(segment, t, target, best);
  }
  return best;
}

SegmentClosestPoint closestOnLine(const LineSegment& line, const Point& target) {
  const Point chord = line.end - line.start;
  const double squared = chord.squaredNorm();
  double s = 0.0;
  if (squared > 0.0) s = std::clamp((target - line.start).dot(chord) / squared, 0.0, 1.0);
  const auto segment = [&](double t) { return Point(line.start + t * chord); };
  SegmentClosestPoint best = endsOnly(segment, target);
  consider(segment, s, target, best);
  return best;
}

// Parameters s ∈ [0, 1] where the arc's angle θ(s) = θ0 + s·w equals `angle` modulo 2π. The
// offset of `angle` from θ0 is reduced to [0, 2π) first, in the sweep's direction: with a start
// angle of any size (a finite yaw of 1e300 degrees is a valid pose) the turns are then counted
// from 0 — counting them from (θ0 − angle)/2π made `k += 1` a no-op at that size, an endless loop
// the fuzzer found. At most kMaxHelixTurns + 2 parameters (a flat arc's later turns revisit the
// same points; a helix beyond that many turns is refused by its caller).
void parametersAtAngle(const ArcSegment& arc, double angle, std::vector<double>& out) {
  const double w = arc.sweep;
  if (w == 0.0 || !std::isfinite(w)) return;
  double offset = std::fmod(std::copysign(1.0, w) * (angle - arc.start_angle), kTwoPi);
  if (offset < 0.0) offset += kTwoPi;
  for (int k = 0; k <= kMaxHelixTurns + 1; ++k) {
    const double s = (offset + k * kTwoPi) / std::abs(w);
    if (!(s <= 1.0)) break;
    out.push_back(s);
  }
}

// Circle of constant height: the nearest point is in the direction of the target from the axis
// (φ, or φ + π when the radius is negative), if the sweep reaches it; else an end.
SegmentClosestPoint closestOnFlatArc(const ArcSegment& arc, const Point& target) {
  const auto segment = [&](double s) { return segmentPoint(Segment(arc), s); };
  SegmentClosestPoint best = endsOnly(segment, target);
  const double dx = target[0] - arc.center[0];
  const double dy = target[1] - arc.center[1];
  if (dx == 0.0 && dy == 0.0) return best;  // every point equidistant: s = 0 (or 1) reported
  const double phi = std::atan2(dy, dx);
  std::vector<double> candidates;
  parametersAtAngle(arc, phi, candidates);
  parametersAtAngle(arc, phi + std::numbers::pi, candidates);
  for (double s : candidates) consider(segment, s, target, best);
  return best;
}

// Helix: f(s) = R² + d² − 2Rd cos(θ − φ) + (z(s) − c_z)², see the header.
SegmentClosestPoint closestOnHelix(const ArcSegment& arc, const Point& target) {
  const auto segment = [&](double s) { return segmentPoint(Segment(arc), s); };
  const double w = arc.sweep;
  if (!(std::abs(w) <= kMaxHelixTurns * kTwoPi)) return {kNaN, 0.0};
  const double R = arc.radius;
  const double dx = target[0] - arc.center[0];
  const double dy = target[1] - arc.center[1];
  const double d = std::hypot(dx, dy);
  const double phi = std::atan2(dy, dx);
  const double climb = arc.climb;
  const double dz0 = arc.center[2] - target[2];
  const auto derivative = [&](double s) {  // f'(s) / 2
    const double theta = arc.start_angle + s * w;
    return R * d * w * std::sin(theta - phi) + climb * (dz0 + s * climb);
  };

  // Zeros of f'': cos(θ − φ) = −climb² / (R d w²); between them f' is monotone.
  std::vector<double> breaks{0.0, 1.0};
  const double curvature_part = R * d * w * w;
  if (curvature_part != 0.0) {
    const double level = -climb * climb / curvature_part;
    if (std::abs(level) < 1.0) {
      const double alpha = std::acos(level);
      parametersAtAngle(arc, phi + alpha, breaks);
      parametersAtAngle(arc, phi - alpha, breaks);
    }
  }
  std::sort(breaks.begin(), breaks.end());

  SegmentClosestPoint best = endsOnly(segment, target);
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    double lo = breaks[i];
    double hi = breaks[i + 1];
    consider(segment, hi, target, best);
    double f_lo = derivative(lo);
    const double f_hi = derivative(hi);
    // A minimum inside needs f' going from negative to positive (f' is monotone here).
    if (!(f_lo < 0.0 && f_hi > 0.0)) continue;
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;
      const double f_mid = derivative(mid);
      if (f_mid == 0.0) {
        lo = hi = mid;
        break;
      }
      if ((f_mid < 0.0) == (f_lo < 0.0)) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
    consider(segment, lo, target, best);
    consider(segment, hi, target, best);
  }
  return best;
}

bool finiteSegment(const Segment& segment) {
  return std::visit(
      Overloaded{[](const BezierSegment& b) { return b.curve.controlPoints().allFinite(); },
                 [](const ArcSegment& a) {
                   return a.center.allFinite() && std::isfinite(a.radius) &&
                          std::isfinite(a.start_angle) && std::isfinite(a.sweep) &&
                          std::isfinite(a.climb);
                 },
                 [](const LineSegment& l) { return l.start.allFinite() && l.end.allFinite(); }},
      segment);
}

// The axis-aligned box spanned by a curve's control points, which contains the curve (convex
// hull property): the distance from a point to it is a lower bound of the distance to the curve.
struct ControlBox {
  std::array<double, kMaxDim> lo{};
  std::array<double, kMaxDim> hi{};
  int dim = 0;

  explicit ControlBox(const ControlPoints& points) : dim(static_cast<int>(points.cols())) {
    for (int c = 0; c < dim; ++c) lo[c] = hi[c] = points(0, c);
    for (int i = 1; i < points.rows(); ++i) {
      for (int c = 0; c < dim; ++c) {
        lo[c] = std::min(lo[c], points(i, c));
        hi[c] = std::max(hi[c], points(i, c));
      }
    }
  }
  double distance(const Point& p) const {
    double squared = 0.0;
    for (int c = 0; c < dim; ++c) {
      const double gap = p[c] < lo[c] ? lo[c] - p[c] : (p[c] > hi[c] ? p[c] - hi[c] : 0.0);
      squared += gap * gap;
    }
    return std::sqrt(squared);
  }
};

double distanceToRow(const ControlPoints& points, int row, const Point& p) {
  double squared = 0.0;
  for (int c = 0; c < points.cols(); ++c) {
    const double d = points(row, c) - p[c];
    squared += d * d;
  }
  return std::sqrt(squared);
}

}  // namespace

SegmentClosestPoint closestPointOnSegment(const Segment& segment, const Point& target) {
  return std::visit(Overloaded{[&](const BezierSegment& b) { return closestOnBezier(b, target); },
                               [&](const ArcSegment& a) {
                                 if (a.center.size() == 3 && a.climb != 0.0)
                                   return closestOnHelix(a, target);
                                 return closestOnFlatArc(a, target);
                               },
                               [&](const LineSegment& l) { return closestOnLine(l, target); }},
                    segment);
}

PathClearance pathClearance(const Path& path, std::span<const Obstacle> obstacles) {
  PathClearance best;
  if (obstacles.empty() || path.segments.empty()) return best;
  const PathClearance undefined{kNaN, -1, 0.0, -1};
  const auto dim = obstacles.front().center.size();
  for (const Obstacle& obstacle : obstacles) {
    if (obstacle.center.size() != dim || !obstacle.center.allFinite() ||
        !std::isfinite(obstacle.radius)) {
      return undefined;
    }
  }
  const auto update = [&](double clearance, int segment, double parameter, int obstacle) {
    if (clearance < best.clearance) best = {clearance, segment, parameter, obstacle};
  };
  // Bézier pairs whose lower bound (the control box) may beat the best value so far wait here;
  // the ends of each curve lie on it and give upper bounds meanwhile.
  struct Pending {
    double bound;
    int segment;
    int obstacle;
  };
  std::vector<Pending> pending;
  for (size_t s = 0; s < path.segments.size(); ++s) {
    const Segment& segment = path.segments[s];
    if (segmentDim(segment) != dim || !finiteSegment(segment)) return undefined;
    const int si = static_cast<int>(s);
    const auto* bezier = std::get_if<BezierSegment>(&segment);
    if (!bezier) {
      for (size_t k = 0; k < obstacles.size(); ++k) {
        const SegmentClosestPoint closest = closestPointOnSegment(segment, obstacles[k].center);
        if (std::isnan(closest.distance)) return undefined;
        update(closest.distance - obstacles[k].radius, si, closest.parameter, static_cast<int>(k));
      }
      continue;
    }
    const ControlPoints& points = bezier->curve.controlPoints();
    const int n = bezier->curve.degree();
    const ControlBox box(points);
    for (size_t k = 0; k < obstacles.size(); ++k) {
      const Obstacle& obstacle = obstacles[k];
      const int ki = static_cast<int>(k);
      update(distanceToRow(points, 0, obstacle.center) - obstacle.radius, si, 0.0, ki);
      update(distanceToRow(points, n, obstacle.center) - obstacle.radius, si, 1.0, ki);
      const double bound = box.distance(obstacle.center) - obstacle.radius;
      if (bound < best.clearance) pending.push_back({bound, si, ki});
    }
  }
  std::sort(pending.begin(), pending.end(),
            [](const Pending& x, const Pending& y) { return x.bound < y.bound; });
  for (const Pending& pair : pending) {
    if (pair.bound >= best.clearance) break;
    const Obstacle& obstacle = obstacles[static_cast<size_t>(pair.obstacle)];
    const SegmentClosestPoint closest =
        closestPointOnSegment(path.segments[static_cast<size_t>(pair.segment)], obstacle.center);
    update(closest.distance - obstacle.radius, pair.segment, closest.parameter, pair.obstacle);
  }
  return best;
}

double pointClearance(const Point& p, std::span<const Obstacle> obstacles, int* obstacle) {
  double best = std::numeric_limits<double>::infinity();
  if (obstacle) *obstacle = -1;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const double clearance = (p - obstacles[k].center).norm() - obstacles[k].radius;
    if (clearance < best) {
      best = clearance;
      if (obstacle) *obstacle = static_cast<int>(k);
    }
  }
  return best;
}

}  // namespace smoothbench
