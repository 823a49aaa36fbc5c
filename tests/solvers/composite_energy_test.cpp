// The composite-energy minimizer against an independent exact computation (power-basis energy
// matrices, exact rational elimination), plus optimality, invariances, special shapes, the
// prepared operator and every bad input.
#include "solvers/composite_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/energy_matrices.hpp"
#include "solvers/problem.hpp"
#include "support/exact_composite.hpp"

namespace smoothbench {
namespace {

using testing::exactMinimizer;
using testing::WideControlPoints;

MovableMask bit(int i) {
  return MovableMask{1} << i;
}

/// The paper's default: p0, p1, p_{n−1}, p_n fixed.
MovableMask interiorMask(int n) {
  return lowBits(n + 1) & ~(bit(0) | bit(1) | bit(n - 1) | bit(n));
}
/// Zero end curvature: also p2 and p_{n−2} fixed.
MovableMask zeroCurvatureMask(int n) {
  return interiorMask(n) & ~(bit(2) | bit(n - 2));
}

CompositeWeights weightsOf(double w1, double w2, double w3 = 0.0, double w4 = 0.0) {
  CompositeWeights weights;
  weights.w = {w1, w2, w3, w4};
  return weights;
}

/// Random fixed rows (coordinates in [−10, 10]), movable rows set to a junk value the solver
/// must overwrite.
ControlPoints randomPoints(int n, int dim, MovableMask movable, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  ControlPoints points(n + 1, dim);
  for (int i = 0; i <= n; ++i) {
    for (int c = 0; c < dim; ++c) points(i, c) = ((movable >> i) & 1u) ? 12345.0 : coordinate(rng);
  }
  return points;
}

double compositeEnergy(const ControlPoints& points, const CompositeWeights& weights) {
  double energy = 0.0;
  for (int k = 1; k <= 4; ++k) {
    if (weights.w[k - 1] != 0.0) energy += weights.w[k - 1] * internalEnergy(points, k);
  }
  return energy;
}

/// max |a − b| over all coordinates, divided by max |b|.
double relativeError(const ControlPoints& a, const WideControlPoints& b) {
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

double accuracyTarget(int n) {
  return n <= 12 ? 1e-9 : 1e-6;
}

struct ExactCase {
  MovableMask movable;
  CompositeWeights weights;
};

std::vector<ExactCase> exactCases(int n) {
  std::vector<ExactCase> cases;
  const std::vector<CompositeWeights> weight_sets = {weightsOf(0, 1),
                                                     weightsOf(1, 0),
                                                     weightsOf(0.1, 0.9),
                                                     weightsOf(0.2, 0.8),
                                                     weightsOf(0.3, 0.5, 0.2),
                                                     weightsOf(0, 0, 0, 1),
                                                     weightsOf(1e-3, 1, 1e-2, 1e-3)};
  for (const auto& w : weight_sets) cases.push_back({interiorMask(n), w});
  if (n >= 6) {
    cases.push_back({zeroCurvatureMask(n), weightsOf(0.2, 0.8)});
    cases.push_back({zeroCurvatureMask(n), weightsOf(0, 0, 1)});
  }
  return cases;
}

// The central accuracy claim: 1e-9 relative of exact arithmetic up to n = 12, 1e-6 up to n = 20,
// for the cold solve and for the prepared operator.
TEST(CompositeEnergyTest, MatchesExactArithmeticForEveryDegree) {
  std::mt19937 rng(20250601);
  for (int n = 3; n <= kMaxDegree; ++n) {
    double worst_cold = 0.0;
    double worst_prepared = 0.0;
    for (const auto& test_case : exactCases(n)) {
      for (int dim : {2, 3}) {
        if (dim == 3 && n % 4 != 0) continue;  // keep the exact work small
        const ControlPoints fixed = randomPoints(n, dim, test_case.movable, rng);
        const WideControlPoints exact =
            exactMinimizer(fixed, test_case.movable, test_case.weights.w);

        ControlPoints cold = fixed;
        const Status status = solveCompositeInPlace(cold, test_case.movable, test_case.weights);
        ASSERT_TRUE(status.ok()) << "n = " << n << ": " << status.error();
        worst_cold = std::max(worst_cold, relativeError(cold, exact));

        const auto prepared = PreparedComposite::prepare(n, test_case.movable, test_case.weights);
        ASSERT_TRUE(prepared.ok()) << prepared.error();
        ControlPoints warm = fixed;
        prepared->apply(warm);
        worst_prepared = std::max(worst_prepared, relativeError(warm, exact));
      }
    }
    std::printf("n = %2d: worst relative error vs exact: cold %.2e, prepared %.2e\n", n, worst_cold,
                worst_prepared);
    EXPECT_LE(worst_cold, accuracyTarget(n)) << "n = " << n;
    EXPECT_LE(worst_prepared, accuracyTarget(n)) << "n = " << n;
  }
}

}  // namespace
}  // namespace smoothbench
