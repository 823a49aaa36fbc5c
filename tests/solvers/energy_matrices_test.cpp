// Q_k against two independent computations: Gauss–Legendre quadrature (nodes computed here by
// Newton's method on the Legendre polynomial, long double) of products of Bernstein-basis
// derivatives obtained by the recurrence B'_{i,n} = n (B_{i−1,n−1} − B_{i,n−1}); and the exact
// integer matrices of tests/support/exact_composite.hpp (power basis, exact integrals).
#include "solvers/energy_matrices.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "support/exact_composite.hpp"

namespace smoothbench {
namespace {

using Wide = long double;

struct QuadratureRule {
  std::vector<Wide> nodes;    // on [0, 1]
  std::vector<Wide> weights;  // sum to 1
};

/// Gauss–Legendre with `count` points on [0, 1]: exact for polynomials of degree ≤ 2·count − 1.
QuadratureRule gaussLegendre(int count) {
  QuadratureRule rule;
  for (int i = 1; i <= count; ++i) {
    Wide x = std::cos(std::numbers::pi_v<Wide> * (i - 0.25L) / (count + 0.5L));
    Wide derivative = 0.0L;
    for (int iteration = 0; iteration < 100; ++iteration) {
      Wide p0 = 1.0L;
      Wide p1 = x;
      for (int k = 2; k <= count; ++k) {
        const Wide p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = count * (x * p1 - p0) / (x * x - 1.0L);
      const Wide step = p1 / derivative;
      x -= step;
      if (std::fabs(step) < 1e-19L) break;
    }
    rule.nodes.push_back((1.0L - x) / 2.0L);
    rule.weights.push_back(1.0L / ((1.0L - x * x) * derivative * derivative));  // 2/(…)·½
  }
  return rule;
}

Wide bernstein(int n, int i, Wide t) {
  if (i < 0 || i > n) return 0.0L;
  Wide c = 1.0L;
  for (int r = 1; r <= i; ++r) c = c * (n - i + r) / r;
  return c * std::pow(t, i) * std::pow(1.0L - t, n - i);
}

/// k-th derivative of B_{i,n} at t by B'_{i,n} = n (B_{i−1,n−1} − B_{i,n−1}).
Wide bernsteinDerivative(int n, int i, int k, Wide t) {
  if (k == 0) return bernstein(n, i, t);
  if (n == 0) return 0.0L;
  return n *
         (bernsteinDerivative(n - 1, i - 1, k - 1, t) - bernsteinDerivative(n - 1, i, k - 1, t));
}

double maxAbs(const EnergyMatrix& q) {
  return q.cwiseAbs().maxCoeff();
}

TEST(EnergyMatricesTest, MatchGaussLegendreQuadratureOfBasisDerivatives) {
  const QuadratureRule rule = gaussLegendre(24);  // integrands have degree ≤ 2(n − k) ≤ 38
  for (int n = 1; n <= kMaxDegree; ++n) {
    for (int k = 1; k <= kMaxEnergyOrder; ++k) {
      const EnergyMatrix& q = energyMatrix(n, k);
      ASSERT_EQ(q.rows(), n + 1);
      ASSERT_EQ(q.cols(), n + 1);
      if (k > n) {
        EXPECT_EQ(maxAbs(q), 0.0) << "n = " << n << ", k = " << k;
        continue;
      }
      std::vector<std::vector<Wide>> basis(rule.nodes.size(), std::vector<Wide>(n + 1));
      for (size_t g = 0; g < rule.nodes.size(); ++g) {
        for (int i = 0; i <= n; ++i) basis[g][i] = bernsteinDerivative(n, i, k, rule.nodes[g]);
      }
      const double scale = maxAbs(q);
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Wide integral = 0.0L;
          for (size_t g = 0; g < rule.nodes.size(); ++g) {
            integral += rule.weights[g] * basis[g][i] * basis[g][j];
          }
          EXPECT_NEAR(q(i, j), static_cast<double>(integral), 1e-13 * scale)
              << "n = " << n << ", k = " << k << ", entry (" << i << ", " << j << ")";
        }
      }
    }
  }
}

TEST(EnergyMatricesTest, MatchExactIntegerMatricesToRounding) {
  for (int n = 1; n <= kMaxDegree; ++n) {
    const long double scale = static_cast<long double>(testing::energyScale(n));
    for (int k = 1; k <= kMaxEnergyOrder && k <= n; ++k) {
      const testing::BigMatrix exact = testing::scaledEnergyMatrix(n, k);
      const EnergyMatrix& q = energyMatrix(n, k);
      const double largest = maxAbs(q);
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          const long double value = testing::Rational{exact[i][j], 1}.toLongDouble() / scale;
          // A few units in the last place of the largest entry (cancellation in D_kᵀ G D_k).
          EXPECT_NEAR(q(i, j), static_cast<double>(value), 4e-16 * largest)
              << "n = " << n << ", k = " << k << ", entry (" << i << ", " << j << ")";
        }
      }
    }
  }
}

TEST(EnergyMatricesTest, AreSymmetricPositiveSemidefiniteWithPolynomialNullSpace) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int n = 1; n <= kMaxDegree; ++n) {
    for (int k = 1; k <= kMaxEnergyOrder && k <= n; ++k) {
      const EnergyMatrix& q = energyMatrix(n, k);
      EXPECT_TRUE(q.isApprox(q.transpose(), 0.0)) << "exactly symmetric";
      const double scale = maxAbs(q);
      // Polynomial curves of degree < k have coefficients b_i = r(i), deg r < k: E_k = 0, and
      // Q_k b = 0 row by row.
      for (int degree = 0; degree < k; ++degree) {
        ControlPoints points(n + 1, 2);
        for (int i = 0; i <= n; ++i) {
          points(i, 0) = std::pow(static_cast<double>(i) / n, degree);
          points(i, 1) = 2.0 - 3.0 * std::pow(static_cast<double>(i) / n, degree);
        }
        const Eigen::MatrixXd residual = q * points;
        EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-11 * scale * (n + 1))
            << "n = " << n << ", k = " << k << ", polynomial degree " << degree;
        EXPECT_NEAR(internalEnergy(points, k), 0.0, 1e-11 * scale * (n + 1) * (n + 1));
      }
      // Random curves: positive energy.
      ControlPoints random(n + 1, 3);
      for (int i = 0; i <= n; ++i) {
        for (int c = 0; c < 3; ++c) random(i, c) = uniform(rng);
      }
      EXPECT_GT(internalEnergy(random, k), 0.0) << "n = " << n << ", k = " << k;
    }
  }
}

/// Control points of a curve given in the power basis, P(t) = Σ_j a_j t^j (one coordinate):
/// t^j = Σ_i C(i,j)/C(n,j) B_{i,n}(t).
ControlPoints powerToBezier(int n, const std::vector<double>& x, const std::vector<double>& y) {
  ControlPoints points = ControlPoints::Zero(n + 1, 2);
  auto basis = [n](int i, size_t j) {
    return static_cast<double>(testing::binomialExact(i, static_cast<int>(j))) /
           static_cast<double>(testing::binomialExact(n, static_cast<int>(j)));
  };
  for (int i = 0; i <= n; ++i) {
    for (size_t j = 0; j < x.size(); ++j) points(i, 0) += x[j] * basis(i, j);
    for (size_t j = 0; j < y.size(); ++j) points(i, 1) += y[j] * basis(i, j);
  }
  return points;
}

/// Rounding-error bound of the quadratic form Σ_ij (p_i·p_j) Q_ij in double: a few ε times the
/// sum of the magnitudes of its terms (at n = 20 these reach ~1e10 while E_k may be ~1).
double roundingBound(const ControlPoints& points, int k) {
  const EnergyMatrix& q = energyMatrix(static_cast<int>(points.rows()) - 1, k);
  double magnitude = 0.0;
  for (int i = 0; i < points.rows(); ++i) {
    for (int j = 0; j < points.rows(); ++j) {
      magnitude += std::fabs(q(i, j) * points.row(i).dot(points.row(j)));
    }
  }
  return 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
}

void expectEnergy(const ControlPoints& points, int k, double expected) {
  const double tolerance = std::max(1e-13 * expected, roundingBound(points, k));
  EXPECT_NEAR(internalEnergy(points, k), expected, tolerance)
      << "n = " << points.rows() - 1 << ", k = " << k;
}

TEST(EnergyMatricesTest, KnownClosedFormEnergies) {
  for (int n : {4, 7, 12, 20}) {
    // Straight segment a → b at constant speed: E1 = |b − a|², higher energies vanish.
    ControlPoints line(n + 1, 3);
    const Eigen::RowVector3d a(1.0, -2.0, 0.5);
    const Eigen::RowVector3d b(4.0, 2.0, -0.5);
    for (int i = 0; i <= n; ++i) line.row(i) = a + (static_cast<double>(i) / n) * (b - a);
    expectEnergy(line, 1, (b - a).squaredNorm());
    expectEnergy(line, 2, 0.0);

    // P(t) = (t², t³): P' = (2t, 3t²), P'' = (2, 6t), P''' = (0, 6), P'''' = 0.
    const ControlPoints curve = powerToBezier(n, {0, 0, 1}, {0, 0, 0, 1});
    expectEnergy(curve, 1, 4.0 / 3.0 + 9.0 / 5.0);  // ∫4t² + ∫9t⁴
    expectEnergy(curve, 2, 4.0 + 12.0);             // ∫4 + ∫36t²
    expectEnergy(curve, 3, 36.0);
    expectEnergy(curve, 4, 0.0);

    // P(t) = (t⁴, 0): E4 = 24² = 576, E3 = ∫(24t)² = 192.
    const ControlPoints quartic = powerToBezier(n, {0, 0, 0, 0, 1}, {0});
    expectEnergy(quartic, 4, 576.0);
    expectEnergy(quartic, 3, 192.0);
    // The bound stays meaningful: at least 7 digits checked up to n = 12.
    if (n <= 12) {
      EXPECT_LT(roundingBound(quartic, 4), 1e-7 * 576.0);
    }
  }
}

TEST(EnergyMatricesTest, CurveEnergiesMatchQuadratureOfTheDerivative) {
  const QuadratureRule rule = gaussLegendre(24);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  for (int n : {3, 6, 10, 15, 20}) {
    ControlPoints points(n + 1, 3);
    for (int i = 0; i <= n; ++i) {
      for (int c = 0; c < 3; ++c) points(i, c) = uniform(rng);
    }
    for (int k = 1; k <= kMaxEnergyOrder; ++k) {
      Wide integral = 0.0L;
      for (size_t g = 0; g < rule.nodes.size(); ++g) {
        Wide squared = 0.0L;
        for (int c = 0; c < 3; ++c) {
          Wide value = 0.0L;
          for (int i = 0; i <= n; ++i) {
            value += points(i, c) * bernsteinDerivative(n, i, k, rule.nodes[g]);
          }
          squared += value * value;
        }
        integral += rule.weights[g] * squared;
      }
      const double energy = internalEnergy(points, k);
      EXPECT_NEAR(energy, static_cast<double>(integral), 1e-11 * static_cast<double>(integral))
          << "n = " << n << ", k = " << k;
    }
  }
}

TEST(EnergyMatricesTest, AreCachedAndRefuseOutOfRangeArguments) {
  EXPECT_EQ(&energyMatrix(6, 2), &energyMatrix(6, 2));
  EXPECT_EQ(energyMatrix(0, 1).rows(), 1);
  EXPECT_THROW((void)energyMatrix(kMaxDegree + 1, 1), std::out_of_range);
  EXPECT_THROW((void)energyMatrix(5, 0), std::out_of_range);
  EXPECT_THROW((void)energyMatrix(5, kMaxEnergyOrder + 1), std::out_of_range);
  EXPECT_THROW((void)energyMatrix(-1, 1), std::out_of_range);
}

}  // namespace
}  // namespace smoothbench
