// A degree-4 Bézier family with one free point, evaluated by the tests' own code (not the
// library's): p0 p1 p3 p4 fixed by the poses (0, 0) heading 0° and (4, 3) heading 90°, p2 free.
// Brute-force searches over p2: the unconstrained length minimum, the shortest curve with
// κmax ≤ K (the length–curvature frontier) and the family's least κmax. Used by the
// bounded-curvature solver's tests and by the frontier-distance report tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "solvers/problem.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench::testing {

// (0, 0) heading 0° to (4, 3) heading 90°, end speeds = chord (5): p1 = (1.25, 0),
// p3 = (4, 1.75). Its exact-length optimum is smooth (κmax ≈ 1.87, least speed ≈ 3).
inline Problem quarticProblem() {
  return testing::poseProblem("quartic", 4, point(0, 0), 0, 0, point(4, 3), 90, 0);
}

// The test's own evaluation of the quartic with control points q0..q4 (q2 = the free point).
struct Quartic {
  std::array<std::array<double, 2>, 5> q;

  std::array<double, 2> d1(double t) const {  // P' = 4 Σ Δq_i B_{i,3}
    const double s = 1 - t;
    const double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    std::array<double, 2> v{0, 0};
    for (int i = 0; i < 4; ++i) {
      for (int c = 0; c < 2; ++c) v[c] += 4 * (q[i + 1][c] - q[i][c]) * b[i];
    }
    return v;
  }
  std::array<double, 2> d2(double t) const {  // P'' = 12 Σ Δ²q_i B_{i,2}
    const double s = 1 - t;
    const double b[3] = {s * s, 2 * t * s, t * t};
    std::array<double, 2> v{0, 0};
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 2; ++c) v[c] += 12 * (q[i + 2][c] - 2 * q[i + 1][c] + q[i][c]) * b[i];
    }
    return v;
  }
  double kappa(double t) const {
    const auto a = d1(t);
    const auto c = d2(t);
    const double speed = std::hypot(a[0], a[1]);
    return std::abs(a[0] * c[1] - a[1] * c[0]) / (speed * speed * speed);
  }
  // Dense sampling, then golden-section on the bracket of every sampled local maximum.
  double kappaMax(int samples) const {
    std::vector<double> k(static_cast<size_t>(samples + 1));
    for (int i = 0; i <= samples; ++i) k[static_cast<size_t>(i)] = kappa(double(i) / samples);
    double best = 0.0;
    for (int i = 0; i <= samples; ++i) {
      const bool left = i == 0 || k[i] >= k[i - 1];
      const bool right = i == samples || k[i] >= k[i + 1];
      if (!left || !right) continue;
      double a = std::max(0.0, double(i - 1) / samples);
      double b = std::min(1.0, double(i + 1) / samples);
      const double g = (std::sqrt(5.0) - 1) / 2;
      double c = b - g * (b - a);
      double d = a + g * (b - a);
      for (int it = 0; it < 80; ++it) {
        if (kappa(c) > kappa(d)) {
          b = d;
        } else {
          a = c;
        }
        c = b - g * (b - a);
        d = a + g * (b - a);
      }
      best = std::max({best, k[i], kappa(0.5 * (a + b))});
    }
    return best;
  }
  // Composite Simpson on `intervals` (even) pieces of |P'|.
  double length(int intervals) const {
    double sum = 0.0;
    for (int i = 0; i <= intervals; ++i) {
      const auto v = d1(double(i) / intervals);
      const double w = (i == 0 || i == intervals) ? 1 : (i % 2 ? 4 : 2);
      sum += w * std::hypot(v[0], v[1]);
    }
    return sum / (3.0 * intervals);
  }
};

inline Quartic quarticWith(double x, double y) {
  return Quartic{{{{0, 0}, {1.25, 0}, {x, y}, {4, 1.75}, {4, 3}}}};
}

// Minimizes over p2 by grids: `coarse` on 101 × 101 points of [−2, 8] × [−4, 6], then `fine` on
// `levels` zoomed 21 × 21 grids around the best point, each `shrink` times finer. Returns
// (x, y, fine value).
template <typename Coarse, typename Fine>
std::array<double, 3> gridMinimum(Coarse coarse, Fine fine, int levels, double shrink) {
  std::array<double, 3> best{0.0, 0.0, std::numeric_limits<double>::infinity()};
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; j <= 100; ++j) {
      const double x = -2 + 0.1 * i;
      const double y = -4 + 0.1 * j;
      const double value = coarse(x, y);
      if (value < best[2]) best = {x, y, value};
    }
  }
  best[2] = fine(best[0], best[1]);
  double step = 0.02;
  for (int level = 0; level < levels; ++level, step /= shrink) {
    const std::array<double, 3> centre = best;
    for (int i = -10; i <= 10; ++i) {
      for (int j = -10; j <= 10; ++j) {
        const double value = fine(centre[0] + i * step, centre[1] + j * step);
        if (value < best[2]) best = {centre[0] + i * step, centre[1] + j * step, value};
      }
    }
  }
  return best;
}

// The unconstrained length minimizer p* (L is convex in p2, so the grid zoom converges).
inline std::array<double, 3> shortestOverall() {
  static const std::array<double, 3> best =
      gridMinimum([](double x, double y) { return quarticWith(x, y).length(200); },
                  [](double x, double y) { return quarticWith(x, y).length(4000); }, 14, 4.0);
  return best;
}

struct BoundaryOptimum {
  double length = std::numeric_limits<double>::infinity();
  double x = 0.0;
  double y = 0.0;
};

// Shortest curve with κmax ≤ K over p2. L is convex with its minimum at p*, so along every ray
// from p* it increases, and the shortest feasible point of a ray is its first feasible point:
// the constrained minimum is the minimum over the ray angle θ of L at the first feasible point
// (found by a scan in steps of 0.02 m, then bisection). θ on 180 values, then golden section.
inline BoundaryOptimum shortestWithBound(double kappa) {
  const auto [opt_x, opt_y, overall] = shortestOverall();
  // Plain copies: clang 14 lambdas cannot capture structured bindings (C++20's P1091).
  const double px = opt_x;
  const double py = opt_y;
  if (quarticWith(px, py).kappaMax(1000) <= kappa) return {overall, px, py};
  // First feasible point on the ray at θ; the scan starts at `from` (stepping back first while
  // that is feasible): neighbouring angles reuse the previous radius.
  auto firstFeasible = [&](double theta, double from) {
    const double ux = std::cos(theta);
    const double uy = std::sin(theta);
    auto feasible = [&](double r) {
      return quarticWith(px + r * ux, py + r * uy).kappaMax(200) <= kappa;
    };
    const double step = 0.05;
    double lo = from;
    while (lo > 0.0 && feasible(lo)) lo = std::max(0.0, lo - step);
    double hi = lo + step;
    while (!feasible(hi)) {
      lo = hi;
      hi += step;
      if (hi > 12) return std::pair{BoundaryOptimum{}, 0.0};
    }
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid) ? hi : lo) = mid;
    }
    return std::pair{BoundaryOptimum{quarticWith(px + hi * ux, py + hi * uy).length(4000),
                                     px + hi * ux, py + hi * uy},
                     hi};
  };
  const double pi = std::acos(-1.0);
  const int angles = 90;
  BoundaryOptimum best;
  int best_i = 0;
  double best_r = 0.0;
  for (int i = 0; i < angles; ++i) {
    const auto [candidate, r] = firstFeasible(2 * pi * i / angles, 0.0);
    if (candidate.length < best.length) best = candidate, best_i = i, best_r = r;
  }
  double a = 2 * pi * (best_i - 1) / angles;
  double b = 2 * pi * (best_i + 1) / angles;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 50; ++it) {
    const double c = b - g * (b - a);
    const double d = a + g * (b - a);
    const auto [at_c, r_c] = firstFeasible(c, best_r);
    const auto [at_d, r_d] = firstFeasible(d, best_r);
    if (at_c.length < best.length) best = at_c, best_r = r_c;
    if (at_d.length < best.length) best = at_d, best_r = r_d;
    if (at_c.length < at_d.length) {
      b = d;
    } else {
      a = c;
    }
  }
  return best;
}

// Least κmax over p2 (the grid value is a κmax some curve of the family has: an upper bound of
// the family's least κmax, within the zoom's resolution of it).
inline double leastKappaMax() {
  auto kappa_max = [](double x, double y) { return quarticWith(x, y).kappaMax(200); };
  return gridMinimum(kappa_max, kappa_max, 20, 2.0)[2];
}

}  // namespace smoothbench::testing
