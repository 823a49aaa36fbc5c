#include "solvers/energy_matrices.hpp"

#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace smoothbench {
namespace {

// Long double (64-bit mantissa) for the assembly: every binomial up to C(40, 20) is exact, and
// the sums D_kᵀ G D_k lose a few bits to cancellation before the final rounding to double.
using Wide = long double;

// Pascal's triangle up to 2·kMaxDegree, exact in long double.
struct BinomialTable {
  Wide c[2 * kMaxDegree + 1][2 * kMaxDegree + 1] = {};
  BinomialTable() {
    for (int n = 0; n <= 2 * kMaxDegree; ++n) {
      c[n][0] = 1.0L;
      for (int k = 1; k <= n; ++k) c[n][k] = c[n - 1][k - 1] + (k < n ? c[n - 1][k] : 0.0L);
    }
  }
};

using GramMatrix = Wide[kMaxDegree + 1][kMaxDegree + 1];

// G_m[i][j] = C(m,i) C(m,j) / ((2m+1) C(2m,i+j)), shared by every (n, k) with n − k = m.
void buildGram(const BinomialTable& binomial, int m, GramMatrix& gram) {
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= m; ++j) {
      gram[i][j] = binomial.c[m][i] * binomial.c[m][j] /
                   (static_cast<Wide>(2 * m + 1) * binomial.c[2 * m][i + j]);
    }
  }
}

EnergyMatrix buildEnergyMatrix(const BinomialTable& binomial, const GramMatrix& gram, int n,
                               int k) {
  EnergyMatrix q = EnergyMatrix::Zero(n + 1, n + 1);
  if (k > n) return q;  // P^(k) ≡ 0
  const int m = n - k;
  // D_k[i][i+j] = (−1)^(k−j) C(k,j): row i of D_k p is (Δ^k p)_i.
  Wide coefficient[kMaxEnergyOrder + 1];
  for (int j = 0; j <= k; ++j)
    coefficient[j] = ((k - j) % 2 == 0) ? binomial.c[k][j] : -binomial.c[k][j];
  auto difference = [&](int row, int col) -> Wide {
    const int j = col - row;
    return (j < 0 || j > k) ? 0.0L : coefficient[j];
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

// Built per degree on first use (std::call_once), so a solve of degree n pays only for its own
// four matrices (a few microseconds), not for the whole table.
class EnergyMatrixCache {
 public:
  const EnergyMatrix& get(int n, int k) {
    std::call_once(built_[n], [&] { build(n); });
    return matrices_[n][k - 1];
  }

 private:
  void build(int n) {
    GramMatrix gram_storage[kMaxEnergyOrder];
    for (int k = 1; k <= kMaxEnergyOrder; ++k) {
      GramMatrix& gram = gram_storage[k - 1];
      buildGram(binomial_, k <= n ? n - k : 0, gram);
      matrices_[n][k - 1] = buildEnergyMatrix(binomial_, gram, n, k);
    }
  }

  const BinomialTable binomial_;
  // matrices_[n][k-1] for n = 0..kMaxDegree, k = 1..kMaxEnergyOrder (n = 0 is a 1×1 zero).
  std::array<std::array<EnergyMatrix, kMaxEnergyOrder>, kMaxDegree + 1> matrices_;
  std::array<std::once_flag, kMaxDegree + 1> built_;
};

EnergyMatrixCache& cache() {
  static EnergyMatrixCache instance;  // thread-safe initialization (C++11 magic statics)
  return instance;
}

// Cholesky factors L_m (G_m = L_m L_mᵀ, lower triangular) of the Bernstein Gram matrices,
// m = 0..kMaxDegree, in long double: E_k = (n!/(n−k)!)² Σ_c |L_mᵀ (Δ^k p)_c|² is then a sum of
// squares (never negative) of the k-th differences (translation invariant). G_m is positive
// definite with cond(G_20) ≈ 1e13, far inside long double's 1e19.
class GramCholeskyTable {
 public:
  GramCholeskyTable() {
    const BinomialTable binomial;
    for (int m = 0; m <= kMaxDegree; ++m) {
      GramMatrix gram;
      buildGram(binomial, m, gram);
      GramMatrix& l = factors_[m];
      for (int j = 0; j <= m; ++j) {
        Wide diagonal = gram[j][j];
        for (int r = 0; r < j; ++r) diagonal -= l[j][r] * l[j][r];
        l[j][j] = std::sqrt(diagonal);
        for (int i = j + 1; i <= m; ++i) {
          Wide sum = gram[i][j];
          for (int r = 0; r < j; ++r) sum -= l[i][r] * l[j][r];
          l[i][j] = sum / l[j][j];
        }
      }
    }
  }
  const GramMatrix& factor(int m) const { return factors_[m]; }

 private:
  GramMatrix factors_[kMaxDegree + 1] = {};
};

const GramCholeskyTable& gramCholesky() {
  static const GramCholeskyTable table;  // thread-safe initialization
  return table;
}

void checkArguments(const char* function, int degree, int order) {
  if (degree < 0 || degree > kMaxDegree || order < 1 || order > kMaxEnergyOrder) {
    throw std::out_of_range(std::string(function) + "(degree = " + std::to_string(degree) +
                            ", order = " + std::to_string(order) + "): degree must be in [0, " +
                            std::to_string(kMaxDegree) + "] and order in [1, " +
                            std::to_string(kMaxEnergyOrder) + "]");
  }
}

}  // namespace

const EnergyMatrix& energyMatrix(int degree, int order) {
  checkArguments("energyMatrix", degree, order);
  return cache().get(degree, order);
}

double internalEnergy(const ControlPoints& points, int order) {
  const int n = static_cast<int>(points.rows()) - 1;
  const int dim = static_cast<int>(points.cols());
  checkArguments("internalEnergy", n, order);
  if (order > n) return 0.0;  // P^(k) ≡ 0
  // Δ^k p in long double: the first differences of double coordinates are exact whenever they
  // are within 2^11 of each other in magnitude, and none of it depends on where the curve sits.
  Wide difference[kMaxDegree + 1][kMaxDim];
  for (int i = 0; i <= n; ++i)
    for (int c = 0; c < dim; ++c) difference[i][c] = static_cast<Wide>(points(i, c));
  for (int level = 1; level <= order; ++level) {
    for (int i = 0; i + level <= n; ++i)
      for (int c = 0; c < dim; ++c) difference[i][c] = difference[i + 1][c] - difference[i][c];
  }
  const int m = n - order;
  const GramMatrix& l = gramCholesky().factor(m);
  Wide sum = 0.0L;
  for (int c = 0; c < dim; ++c) {
    for (int j = 0; j <= m; ++j) {
      Wide projection = 0.0L;  // (L_mᵀ d_c)_j
      for (int i = j; i <= m; ++i) projection += l[i][j] * difference[i][c];
      sum += projection * projection;
    }
  }
  Wide scale = 1.0L;  // (n!/(n−k)!)²
  for (int i = 0; i < order; ++i) scale *= static_cast<Wide>(n - i);
  return static_cast<double>(scale * scale * sum);
}

}  // namespace smoothbench
