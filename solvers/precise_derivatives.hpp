// P', P'' and P''' of one Bézier curve in long double, for the places where double loses the
// answer. Near a cusp |P'(t)| is a tiny remainder of hodograph terms of size H = max_i |h_i|
// (h_i = n(p_{i+1} − p_i)): evaluated in double it carries an absolute error of ~nεH ≈ 1e−15·H, so
// at a minimum speed of 1e−9·H the curvature there (∝ 1/|P'|²) is already wrong in the sixth
// digit. Here the derivative control points are k-th differences of the (exact, double) control
// points taken in long double, and the Bernstein sums are evaluated in long double at a long
// double t: the absolute error of P'(t) is below (2n + 2)·ε_ld·H ≈ 2.3e−18·H at n = 20
// (ε_ld = 2^−64), and t resolves spikes far narrower than a double's ulp.
//
// On x86-64 long double is the 80-bit x87 format (64-bit mantissa); the static_assert keeps a
// platform where it is only a double from silently losing those digits.
#pragma once

#include <array>
#include <limits>

#include "solvers/types.hpp"

namespace smoothbench {

static_assert(std::numeric_limits<long double>::digits >= 64,
              "the precise curve derivatives need a long double with a mantissa of at least 64 "
              "bits (x86-64 or a quad-precision long double)");

using Wide = long double;
/// A 2D or 3D vector in long double; unused components are zero.
using WideVector = std::array<Wide, 3>;

/// Highest derivative order evaluated here (what the curvature and its derivative need).
inline constexpr int kMaxPreciseOrder = 3;

class PreciseDerivatives {
 public:
  /// Rows of `points` = degree + 1 (1..kMaxDegree + 1), columns = dimension (2 or 3).
  explicit PreciseDerivatives(const ControlPoints& points);

  int degree() const { return degree_; }
  int dim() const { return dim_; }
  /// H = max_i |h_i|, the speed scale: |P'(t)| ≤ H on [0, 1]. Zero for a curve collapsed to a
  /// point.
  Wide speedScale() const { return speed_scale_; }

  /// P^(order)(t) for 1 ≤ order ≤ kMaxPreciseOrder and t in [0, 1]; zero when order > degree.
  WideVector derivative(Wide t, int order) const;

 private:
  int degree_ = 0;
  int dim_ = 2;
  Wide speed_scale_ = 0.0L;
  // points_[k − 1][i]: control points of P^(k), i = 0..n − k (n!/(n−k)! · Δ^k p_i).
  std::array<std::array<WideVector, kMaxDegree + 1>, kMaxPreciseOrder> points_{};
};

inline Wide dotProduct(const WideVector& a, const WideVector& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// |a × b| (2D: |a_x b_y − a_y b_x|).
Wide crossNorm(const WideVector& a, const WideVector& b, int dim);

/// κ = |P'×P''| / |P'|³ from P' and P''; +inf where P' = 0 and P'' ≠ 0, 0 where P'×P'' = 0.
Wide curvatureFrom(const WideVector& d1, const WideVector& d2, int dim);

}  // namespace smoothbench
