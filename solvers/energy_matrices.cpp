#include "solvers/energy_matrices.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace smoothbench {
namespace {

// Long double (64-bit mantissa) for the assembly: every binomial up to C(40, 20) is exact, and
// the sums D_kᵀ G D_k lose a few bits to cancellation before the final rounding to double.
using Wide = long double;

Wide binomialWide(int n, int k) {
  if (k < 0 || k > n) return 0.0L;
  Wide value = 1.0L;
  for (int i = 1; i <= k; ++i) value = value * static_cast<Wide>(n - k + i) / static_cast<Wide>(i);
  return value;
}

EnergyMatrix buildEnergyMatrix(int n, int k) {
  EnergyMatrix q = EnergyMatrix::Zero(n + 1, n + 1);
  if (k > n) return q;  // P^(k) ≡ 0
  const int m = n - k;

  // G_m[i][j] = C(m,i) C(m,j) / ((2m+1) C(2m,i+j))
  Wide gram[kMaxDegree + 1][kMaxDegree + 1];
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= m; ++j) {
      gram[i][j] = binomialWide(m, i) * binomialWide(m, j) /
                   (static_cast<Wide>(2 * m + 1) * binomialWide(2 * m, i + j));
    }
  }
  // D_k[i][i+j] = (−1)^(k−j) C(k,j): row i of D_k p is (Δ^k p)_i.
  auto difference = [k](int row, int col) -> Wide {
    const int j = col - row;
    if (j < 0 || j > k) return 0.0L;
    const Wide c = binomialWide(k, j);
    return ((k - j) % 2 == 0) ? c : -c;
  };
  // GD = G_m D_k, (m+1)×(n+1)
  Wide gd[kMaxDegree + 1][kMaxDegree + 1];
  for (int i = 0; i <= m; ++i) {
    for (int b = 0; b <= n; ++b) {
      Wide sum = 0.0L;
      for (int j = (b - k > 0 ? b - k : 0); j <= m && j <= b; ++j)
        sum += gram[i][j] * difference(j, b);
      gd[i][b] = sum;
    }
  }
  Wide scale = 1.0L;  // (n!/(n−k)!)²
  for (int i = 0; i < k; ++i) scale *= static_cast<Wide>(n - i);
  scale *= scale;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      Wide sum = 0.0L;
      for (int i = (a - k > 0 ? a - k : 0); i <= m && i <= a; ++i)
        sum += difference(i, a) * gd[i][b];
      q(a, b) = static_cast<double>(scale * sum);
    }
  }
  // Symmetric by construction; make it exactly so despite rounding.
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b < a; ++b) q(b, a) = q(a, b);
  }
  return q;
}

struct EnergyMatrixCache {
  // matrices[n][k-1] for n = 0..kMaxDegree, k = 1..kMaxEnergyOrder (n = 0 is a 1×1 zero).
  std::array<std::array<EnergyMatrix, kMaxEnergyOrder>, kMaxDegree + 1> matrices;

  EnergyMatrixCache() {
    for (int n = 0; n <= kMaxDegree; ++n) {
      for (int k = 1; k <= kMaxEnergyOrder; ++k) matrices[n][k - 1] = buildEnergyMatrix(n, k);
    }
  }
};

const EnergyMatrixCache& cache() {
  static const EnergyMatrixCache instance;  // thread-safe initialization (C++11 magic statics)
  return instance;
}

}  // namespace

const EnergyMatrix& energyMatrix(int degree, int order) {
  if (degree < 0 || degree > kMaxDegree || order < 1 || order > kMaxEnergyOrder) {
    throw std::out_of_range("energyMatrix(degree = " + std::to_string(degree) +
                            ", order = " + std::to_string(order) + "): degree must be in [0, " +
                            std::to_string(kMaxDegree) + "] and order in [1, " +
                            std::to_string(kMaxEnergyOrder) + "]");
  }
  return cache().matrices[degree][order - 1];
}

double internalEnergy(const ControlPoints& points, int order) {
  const int n = static_cast<int>(points.rows()) - 1;
  const EnergyMatrix& q = energyMatrix(n, order);
  double energy = 0.0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) energy += q(i, j) * points.row(i).dot(points.row(j));
  }
  return energy;
}

}  // namespace smoothbench
