// Exact reference for the composite-energy method, independent of solvers/energy_matrices.cpp:
// the energy matrices come from the power-basis expansion of each Bernstein polynomial and the
// exact integral ∫0^1 t^a dt = 1/(a+1) (no Gram formula, no difference matrices), scaled to
// integers; the minimizer is then solved by exact fraction-free elimination.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "solvers/types.hpp"
#include "support/exact_rational.hpp"

namespace smoothbench::testing {

/// lcm(1, 2, ..., 2n−1): every denominator p+q−2k+1 of an entry of Q_k (k ≥ 1) divides it.
inline long long energyScale(int degree) {
  long long scale = 1;
  for (long long d = 2; d <= 2LL * degree - 1; ++d) scale = std::lcm(scale, d);
  return scale;
}

inline long long binomialExact(int n, int k) {
  if (k < 0 || k > n) return 0;
  long long value = 1;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;  // exact at every step
  return value;
}

/// energyScale(n) · Q_k as exact integers, from B_{i,n}(t) = C(n,i) Σ_l C(n−i,l) (−1)^l t^(i+l).
inline BigMatrix scaledEnergyMatrix(int n, int k) {
  const long long scale = energyScale(n);
  // power[i][p]: coefficient of t^p in the k-th derivative of B_{i,n}, times nothing (integer).
  std::vector<std::vector<BigInt>> derivative(n + 1, std::vector<BigInt>(n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int l = 0; l <= n - i; ++l) {
      const int p = i + l;
      if (p < k) continue;
      long long falling = 1;  // p!/(p−k)!
      for (int r = 0; r < k; ++r) falling *= p - r;
      const long long sign = (l % 2 == 0) ? 1 : -1;
      derivative[i][p - k] =
          BigInt(sign * binomialExact(n, i) * binomialExact(n - i, l)) * BigInt(falling);
    }
  }
  BigMatrix q(n + 1, std::vector<BigInt>(n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      BigInt sum;
      for (int a = 0; a <= n; ++a) {
        if (derivative[i][a].isZero()) continue;
        for (int b = 0; b <= n; ++b) {
          if (derivative[j][b].isZero()) continue;
          sum = sum + derivative[i][a] * derivative[j][b] * BigInt(scale / (a + b + 1));
        }
      }
      q[i][j] = sum;
    }
  }
  return q;
}

using WideControlPoints = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

/// max |a − b| over all coordinates, divided by max |b|.
inline double relativeError(const ControlPoints& a, const WideControlPoints& b) {
  long double error = 0.0L;
  long double scale = 0.0L;
  for (int i = 0; i < b.rows(); ++i) {
    for (int c = 0; c < b.cols(); ++c) {
      error = std::max(error, std::fabs(static_cast<long double>(a(i, c)) - b(i, c)));
      scale = std::max(scale, std::fabs(b(i, c)));
    }
  }
  return static_cast<double>(error / scale);
}

/// The exact minimizer of Σ w_k E_k over the movable rows of `points` (fixed rows are read), for
/// weights and coordinates taken as the exact values of the given doubles. Returns all rows,
/// the movable ones rounded from the exact rationals to long double.
inline WideControlPoints exactMinimizer(const ControlPoints& points, MovableMask movable,
                                        const std::array<double, 4>& weights) {
  const int n = static_cast<int>(points.rows()) - 1;
  const int dim = static_cast<int>(points.cols());
  int weight_shift = 0;
  for (double w : weights) weight_shift = std::max(weight_shift, requiredShift(w));
  int point_shift = 0;
  for (int i = 0; i <= n; ++i) {
    for (int c = 0; c < dim; ++c) point_shift = std::max(point_shift, requiredShift(points(i, c)));
  }
  BigMatrix q(n + 1, std::vector<BigInt>(n + 1));
  for (int k = 1; k <= 4 && k <= n; ++k) {
    if (weights[k - 1] == 0.0) continue;
    const BigInt w = scaledDouble(weights[k - 1], weight_shift);
    const BigMatrix qk = scaledEnergyMatrix(n, k);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) q[i][j] = q[i][j] + w * qk[i][j];
    }
  }
  std::vector<int> m_index, f_index;
  for (int i = 0; i <= n; ++i) ((movable >> i) & 1u ? m_index : f_index).push_back(i);
  BigMatrix a(m_index.size(), std::vector<BigInt>(m_index.size()));
  BigMatrix b(m_index.size(), std::vector<BigInt>(static_cast<size_t>(dim)));
  for (size_t r = 0; r < m_index.size(); ++r) {
    for (size_t c = 0; c < m_index.size(); ++c) a[r][c] = q[m_index[r]][m_index[c]];
    for (int c = 0; c < dim; ++c) {
      BigInt sum;
      for (int f : f_index) sum = sum - q[m_index[r]][f] * scaledDouble(points(f, c), point_shift);
      b[r][c] = sum;
    }
  }
  WideControlPoints result = points.cast<long double>();
  if (m_index.empty()) return result;
  const auto x = solveExactly(a, b);
  for (size_t r = 0; r < m_index.size(); ++r) {
    for (int c = 0; c < dim; ++c) {
      result(m_index[r], c) = std::ldexp(x[r][c].toLongDouble(), -point_shift);
    }
  }
  return result;
}

}  // namespace smoothbench::testing
