#include "solvers/precise_derivatives.hpp"

#include <cmath>

namespace smoothbench {
namespace {

// C(m, i) for m ≤ kMaxDegree, exact in long double.
struct WideBinomials {
  Wide value[kMaxDegree + 1][kMaxDegree + 1] = {};
  WideBinomials() {
    for (int m = 0; m <= kMaxDegree; ++m) {
      value[m][0] = 1.0L;
      for (int i = 1; i <= m; ++i)
        value[m][i] = value[m - 1][i - 1] + (i < m ? value[m - 1][i] : 0.0L);
    }
  }
};
const WideBinomials kBinomials;

}  // namespace

PreciseDerivatives::PreciseDerivatives(const ControlPoints& points)
    : degree_(static_cast<int>(points.rows()) - 1), dim_(static_cast<int>(points.cols())) {
  const int n = degree_;
  // Differences of the double control points in long double: exact whenever the two coordinates
  // are within 2^11 of each other in magnitude, else rounded to ε_ld of the difference.
  std::array<WideVector, kMaxDegree + 1> difference{};
  for (int i = 0; i <= n; ++i)
    for (int c = 0; c < dim_; ++c) difference[i][c] = static_cast<Wide>(points(i, c));
  Wide falling = 1.0L;  // n!/(n−k)!
  for (int k = 1; k <= kMaxPreciseOrder && k <= n; ++k) {
    for (int i = 0; i + k <= n; ++i)
      for (int c = 0; c < dim_; ++c) difference[i][c] = difference[i + 1][c] - difference[i][c];
    falling *= static_cast<Wide>(n - k + 1);
    for (int i = 0; i + k <= n; ++i)
      for (int c = 0; c < dim_; ++c) points_[k - 1][i][c] = falling * difference[i][c];
  }
  for (int i = 0; i < n; ++i) {
    speed_scale_ = std::max(speed_scale_, std::sqrt(dotProduct(points_[0][i], points_[0][i])));
  }
}

WideVector PreciseDerivatives::derivative(Wide t, int order) const {
  WideVector result{0.0L, 0.0L, 0.0L};
  const int m = degree_ - order;  // degree of P^(order)
  if (m < 0) return result;
  // Σ_i q_i C(m,i) t^i s^(m−i): every factor is non-negative, so the rounding error is relative
  // to Σ |q_i| B_i(t) ≤ max |q_i|.
  const Wide s = 1.0L - t;
  Wide t_power[kMaxDegree + 1];
  t_power[0] = 1.0L;
  for (int i = 1; i <= m; ++i) t_power[i] = t_power[i - 1] * t;
  Wide s_power = 1.0L;
  const auto& q = points_[order - 1];
  for (int i = m; i >= 0; --i) {
    const Wide basis = kBinomials.value[m][i] * t_power[i] * s_power;
    for (int c = 0; c < dim_; ++c) result[c] += q[i][c] * basis;
    s_power *= s;
  }
  return result;
}

Wide crossNorm(const WideVector& a, const WideVector& b, int dim) {
  if (dim == 2) return std::fabs(a[0] * b[1] - a[1] * b[0]);
  const Wide x = a[1] * b[2] - a[2] * b[1];
  const Wide y = a[2] * b[0] - a[0] * b[2];
  const Wide z = a[0] * b[1] - a[1] * b[0];
  return std::sqrt(x * x + y * y + z * z);
}

Wide curvatureFrom(const WideVector& d1, const WideVector& d2, int dim) {
  const Wide cross = crossNorm(d1, d2, dim);
  if (cross == 0.0L) return 0.0L;
  const Wide speed = std::sqrt(dotProduct(d1, d1));
  if (speed == 0.0L) return std::numeric_limits<Wide>::infinity();
  return cross / (speed * speed * speed);
}

}  // namespace smoothbench
