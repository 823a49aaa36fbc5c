// The composite-energy minimizer against an independent exact computation (power-basis energy
// matrices, exact rational elimination), plus optimality, invariances, special shapes, the
// prepared operator and every bad input.
#include "solvers/composite_energy.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <limits>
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
using testing::relativeError;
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

/// Q = Σ w_k Q_k for degree n, from the cached matrices.
Eigen::MatrixXd compositeMatrix(int n, const CompositeWeights& weights) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int k = 1; k <= 4; ++k) q += weights.w[k - 1] * Eigen::MatrixXd(energyMatrix(n, k));
  return q;
}

TEST(CompositeEnergyTest, GradientVanishesOnMovableRows) {
  std::mt19937 rng(7);
  for (int n : {4, 6, 9, 12, 16, 20}) {
    for (const auto& weights : {weightsOf(0, 1), weightsOf(0.2, 0.8), weightsOf(0.1, 1, 1, 0.5)}) {
      const MovableMask movable = interiorMask(n);
      ControlPoints points = randomPoints(n, 2, movable, rng);
      ASSERT_TRUE(solveCompositeInPlace(points, movable, weights).ok());
      const Eigen::MatrixXd q = compositeMatrix(n, weights);
      const Eigen::MatrixXd x = points.cast<double>();
      const Eigen::MatrixXd gradient = 2.0 * q * x;  // ∂E/∂p_i = 2 Σ_j Q_ij p_j
      const double scale = 2.0 * q.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff() * (n + 1);
      for (int i = 0; i <= n; ++i) {
        if (!((movable >> i) & 1u)) continue;
        EXPECT_LE(gradient.row(i).cwiseAbs().maxCoeff(), 1e-13 * scale)
            << "n = " << n << " row " << i;
      }
    }
  }
}

// Any perturbation δ of a movable point raises E, by exactly E[δ-curve] (the cross term is the
// vanishing gradient): checks optimality and the quadratic form in one go.
TEST(CompositeEnergyTest, PerturbingAnyMovablePointRaisesTheEnergy) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n : {4, 6, 8, 12}) {
    const MovableMask movable = interiorMask(n);
    const CompositeWeights weights = weightsOf(0.2, 0.8, 0.1);
    ControlPoints best = randomPoints(n, 3, movable, rng);
    ASSERT_TRUE(solveCompositeInPlace(best, movable, weights).ok());
    const double best_energy = compositeEnergy(best, weights);
    for (int i = 0; i <= n; ++i) {
      if (!((movable >> i) & 1u)) continue;
      for (int trial = 0; trial < 5; ++trial) {
        ControlPoints delta = ControlPoints::Zero(n + 1, 3);
        for (int c = 0; c < 3; ++c) delta(i, c) = 0.05 * normal(rng);
        const ControlPoints perturbed = best + delta;
        const double increase = compositeEnergy(perturbed, weights) - best_energy;
        EXPECT_GT(increase, 0.0) << "n = " << n << ", p" << i;
        EXPECT_NEAR(increase, compositeEnergy(delta, weights), 1e-9 * best_energy)
            << "n = " << n << ", p" << i;
      }
    }
  }
}

/// Applies x ↦ scale·R·x + t to every row.
ControlPoints transformed(const ControlPoints& points, const Eigen::MatrixXd& rotation,
                          double scale, const Eigen::VectorXd& translation) {
  ControlPoints out = points;
  for (int i = 0; i < points.rows(); ++i) {
    const Eigen::VectorXd p = points.row(i).transpose();
    out.row(i) = (scale * rotation * p + translation).transpose();
  }
  return out;
}

TEST(CompositeEnergyTest, CommutesWithRigidMotionsAndUniformScaling) {
  std::mt19937 rng(13);
  const double a = 0.7;
  Eigen::MatrixXd rotation2(2, 2);
  rotation2 << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  Eigen::MatrixXd rz = Eigen::MatrixXd::Identity(3, 3);
  Eigen::MatrixXd rx = Eigen::MatrixXd::Identity(3, 3);
  rz.block(0, 0, 2, 2) = rotation2;
  rx(1, 1) = std::cos(1.1);
  rx(1, 2) = -std::sin(1.1);
  rx(2, 1) = std::sin(1.1);
  rx(2, 2) = std::cos(1.1);
  const Eigen::MatrixXd rotation3 = rz * rx;
  for (int dim : {2, 3}) {
    const Eigen::MatrixXd& rotation = dim == 2 ? rotation2 : rotation3;
    Eigen::VectorXd translation(dim);
    translation.setLinSpaced(3.0, -2.0);
    for (int n : {5, 8, 12}) {
      for (double scale : {1.0, 2.5, 1e-3}) {
        const MovableMask movable = interiorMask(n);
        const CompositeWeights weights = weightsOf(0.3, 0.7);
        ControlPoints original = randomPoints(n, dim, movable, rng);
        ControlPoints moved = transformed(original, rotation, scale, translation);
        ASSERT_TRUE(solveCompositeInPlace(original, movable, weights).ok());
        ASSERT_TRUE(solveCompositeInPlace(moved, movable, weights).ok());
        const ControlPoints expected = transformed(original, rotation, scale, translation);
        EXPECT_LE(relativeError(moved, expected.cast<long double>()), 1e-12)
            << "dim " << dim << ", n = " << n << ", scale " << scale;
      }
    }
  }
}

TEST(CompositeEnergyTest, CollinearFixedPointsWithConsistentHeadingsGiveAStraightLine) {
  const double heading = 0.4;
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d normal(-u.y(), u.x());
  const Eigen::Vector2d start(1.0, 1.0);
  const double length = 7.0;
  for (int n : {4, 6, 10, 15, 20}) {
    for (const auto& weights : {weightsOf(1, 0), weightsOf(0, 1), weightsOf(0.2, 0.8, 0.5, 0.1)}) {
      for (MovableMask movable :
           {interiorMask(n), n >= 6 ? zeroCurvatureMask(n) : interiorMask(n)}) {
        ControlPoints points = ControlPoints::Zero(n + 1, 2);
        for (int i = 0; i <= n; ++i) {
          // Fixed points on the line at uneven spacing; movable rows start off the line.
          const double s = length * std::pow(static_cast<double>(i) / n, 1.3);
          points.row(i) = ((movable >> i) & 1u) ? Eigen::RowVector2d(50.0, -20.0)
                                                : Eigen::RowVector2d((start + s * u).transpose());
        }
        ASSERT_TRUE(solveCompositeInPlace(points, movable, weights).ok());
        for (int i = 0; i <= n; ++i) {
          const Eigen::Vector2d p = points.row(i).transpose();
          EXPECT_NEAR((p - start).dot(normal), 0.0, (n <= 12 ? 1e-11 : 1e-8) * length)
              << "n = " << n << ", p" << i;
        }
      }
    }
  }
}

TEST(CompositeEnergyTest, MirrorSymmetricPosesGiveMirrorSymmetricControlPoints) {
  // Poses mirrored in the plane x = 0: p_{n−i} = (−x_i, y_i[, z_i]).
  for (int dim : {2, 3}) {
    for (int n : {5, 6, 9, 14}) {
      ControlPoints points = ControlPoints::Zero(n + 1, dim);
      points.row(0).setZero();
      points(0, 0) = -3.0;
      points.row(1) = points.row(0);
      points(1, 0) += 0.8 * std::cos(0.5);
      points(1, 1) += 0.8 * std::sin(0.5);
      if (dim == 3) points(1, 2) = 0.3;
      for (int i : {0, 1}) {
        points.row(n - i) = points.row(i);
        points(n - i, 0) = -points(i, 0);
      }
      const MovableMask movable = interiorMask(n);
      ASSERT_TRUE(solveCompositeInPlace(points, movable, weightsOf(0.2, 0.8, 0.05)).ok());
      for (int i = 0; i <= n; ++i) {
        EXPECT_NEAR(points(n - i, 0), -points(i, 0), 1e-11) << "n = " << n << ", p" << i;
        for (int c = 1; c < dim; ++c) {
          EXPECT_NEAR(points(n - i, c), points(i, c), 1e-11) << "n = " << n << ", p" << i;
        }
      }
      if (n % 2 == 0) {
        EXPECT_NEAR(points(n / 2, 0), 0.0, 1e-11);
      }
    }
  }
}

TEST(CompositeEnergyTest, PlanarThreeDimensionalCaseEqualsTheTwoDimensionalOne) {
  std::mt19937 rng(17);
  for (int n : {5, 8, 13}) {
    const MovableMask movable = interiorMask(n);
    const CompositeWeights weights = weightsOf(0.5, 0.5);
    ControlPoints planar = randomPoints(n, 2, movable, rng);
    ControlPoints spatial(n + 1, 3);
    spatial.leftCols(2) = planar;
    spatial.col(2).setConstant(4.25);
    ASSERT_TRUE(solveCompositeInPlace(planar, movable, weights).ok());
    ASSERT_TRUE(solveCompositeInPlace(spatial, movable, weights).ok());
    for (int i = 0; i <= n; ++i) {
      EXPECT_NEAR(spatial(i, 0), planar(i, 0), 1e-12 * 10);
      EXPECT_NEAR(spatial(i, 1), planar(i, 1), 1e-12 * 10);
      EXPECT_NEAR(spatial(i, 2), 4.25, 1e-12 * 10);
    }
  }
}

TEST(CompositeEnergyTest, PreparedOperatorEqualsColdSolveAndIsReusable) {
  std::mt19937 rng(19);
  for (int n = 3; n <= kMaxDegree; ++n) {
    const MovableMask movable = interiorMask(n);
    const CompositeWeights weights = weightsOf(0.2, 0.8);
    const auto prepared = PreparedComposite::prepare(n, movable, weights);
    ASSERT_TRUE(prepared.ok()) << prepared.error();
    EXPECT_EQ(prepared->degree(), n);
    EXPECT_EQ(prepared->movable(), movable);
    for (int dim : {2, 3}) {
      for (int trial = 0; trial < 3; ++trial) {  // one operator, several fixed point sets
        ControlPoints cold = randomPoints(n, dim, movable, rng);
        ControlPoints warm = cold;
        ASSERT_TRUE(solveCompositeInPlace(cold, movable, weights).ok());
        prepared->apply(warm);
        EXPECT_LE(relativeError(warm, cold.cast<long double>()), n <= 12 ? 1e-12 : 1e-8)
            << "n = " << n;
      }
    }
    if (n == 3) {
      EXPECT_EQ(prepared->rcond(), 1.0);  // nothing movable
      continue;
    }
    // rcond = 1/(‖A‖₁‖A⁻¹‖₁) for A = Q_MM, against a full-pivoting LU inverse.
    const Eigen::MatrixXd q = compositeMatrix(n, weights);
    std::vector<int> m;
    for (int i = 0; i <= n; ++i) {
      if ((movable >> i) & 1u) m.push_back(i);
    }
    Eigen::MatrixXd a(m.size(), m.size());
    for (size_t r = 0; r < m.size(); ++r) {
      for (size_t c = 0; c < m.size(); ++c) a(r, c) = q(m[r], m[c]);
    }
    const Eigen::MatrixXd inverse = a.fullPivLu().inverse();
    const double rcond = 1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() *
                                inverse.cwiseAbs().colwise().sum().maxCoeff());
    EXPECT_NEAR(prepared->rcond(), rcond, (n <= 12 ? 1e-9 : 1e-5) * rcond) << "n = " << n;
  }
}

// The exact rule: the minimizer is unique iff at least k_min control points are fixed, k_min the
// lowest weighted order. Checked on both sides, against the exact solver (which fails exactly
// when the system is singular).
TEST(CompositeEnergyTest, UniqueIffAtLeastLowestWeightedOrderPointsAreFixed) {
  std::mt19937 rng(23);
  const int n = 7;
  const std::vector<std::vector<int>> fixed_sets = {{}, {3}, {0, 5}, {1, 4, 7}, {0, 2, 5, 6}};
  const std::vector<CompositeWeights> weight_sets = {
      weightsOf(1, 0),       weightsOf(0, 1),         weightsOf(0, 0, 1),
      weightsOf(0, 0, 0, 1), weightsOf(0, 0.5, 0, 2), weightsOf(1, 0, 0, 1)};
  for (const auto& weights : weight_sets) {
    int k_min = 1;
    while (weights.w[k_min - 1] == 0.0) ++k_min;
    for (const auto& fixed : fixed_sets) {
      MovableMask movable = lowBits(n + 1);
      for (int f : fixed) movable &= ~bit(f);
      const ControlPoints original = randomPoints(n, 2, movable, rng);
      ControlPoints points = original;
      CompositeSolveInfo info;
      const Status status = solveCompositeInPlace(points, movable, weights, &info);
      const bool unique = static_cast<int>(fixed.size()) >= k_min;
      EXPECT_EQ(status.ok(), unique) << "k_min " << k_min << ", " << fixed.size() << " fixed";
      if (unique) {
        EXPECT_LE(relativeError(points, exactMinimizer(original, movable, weights.w)), 1e-9);
      } else {
        EXPECT_EQ(info.failure, CompositeSolveInfo::Failure::kSingular);
        EXPECT_NE(status.error().find("singular"), std::string::npos) << status.error();
        EXPECT_NE(status.error().find("at least " + std::to_string(k_min)), std::string::npos)
            << status.error();
        EXPECT_EQ(points, original) << "a failed solve must leave the points unchanged";
        EXPECT_THROW(exactMinimizer(original, movable, weights.w), std::domain_error);
      }
    }
  }
}

TEST(CompositeEnergyTest, EmptyMovableSetIsValidAndChangesNothing) {
  std::mt19937 rng(29);
  ControlPoints points = randomPoints(6, 2, 0, rng);
  const ControlPoints original = points;
  ASSERT_TRUE(solveCompositeInPlace(points, 0, weightsOf(0, 1)).ok());
  EXPECT_EQ(points, original);
  const auto prepared = PreparedComposite::prepare(6, 0, weightsOf(0, 1));
  ASSERT_TRUE(prepared.ok());
  prepared->apply(points);
  EXPECT_EQ(points, original);
}

/// Runs a cold solve expected to fail; checks the message pieces and that nothing changed.
void expectFailure(ControlPoints points, MovableMask movable, const CompositeWeights& weights,
                   CompositeSolveInfo::Failure failure, const std::vector<std::string>& pieces) {
  const ControlPoints original = points;
  CompositeSolveInfo info;
  const Status status = solveCompositeInPlace(points, movable, weights, &info);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(info.failure, failure) << status.error();
  for (const auto& piece : pieces) {
    EXPECT_NE(status.error().find(piece), std::string::npos)
        << "message '" << status.error() << "' lacks '" << piece << "'";
  }
  for (int i = 0; i < points.rows(); ++i) {
    for (int c = 0; c < points.cols(); ++c) {
      const bool same = points(i, c) == original(i, c) ||
                        (std::isnan(points(i, c)) && std::isnan(original(i, c)));
      EXPECT_TRUE(same) << "a failed solve changed p" << i;
    }
  }
}

TEST(CompositeEnergyTest, BadInputsGiveClearErrors) {
  using Failure = CompositeSolveInfo::Failure;
  std::mt19937 rng(31);
  const int n = 6;
  const ControlPoints points = randomPoints(n, 2, interiorMask(n), rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  expectFailure(points, lowBits(n + 1), weightsOf(0, 1), Failure::kSingular,
                {"singular", "0 fixed control point", "at least 2"});
  expectFailure(points, interiorMask(n), weightsOf(0, 0), Failure::kInvalidWeights,
                {"at least one weight must be > 0"});
  expectFailure(points, interiorMask(n), weightsOf(0, -1), Failure::kInvalidWeights,
                {"w2 = -1", "must be >= 0"});
  expectFailure(points, interiorMask(n), weightsOf(nan, 1), Failure::kInvalidWeights,
                {"w1 = nan", "finite"});
  expectFailure(points, interiorMask(n), weightsOf(0, 1, inf), Failure::kInvalidWeights,
                {"w3 = inf", "finite"});
  expectFailure(points, interiorMask(n) | bit(n + 1), weightsOf(0, 1),
                Failure::kInvalidDegreeOrMask, {"above p6"});
  expectFailure(ControlPoints::Zero(1, 2), 0, weightsOf(0, 1), Failure::kInvalidDegreeOrMask,
                {"degree n = 0", "[1, 20]"});
  // Only E4 weighted on a cubic: Q4 = 0, the energy is identically zero.
  expectFailure(randomPoints(3, 2, 0b0110, rng), 0b0110, weightsOf(0, 0, 0, 1), Failure::kSingular,
                {"singular", "identically zero"});
  // Exactly unique (w1 > 0, one fixed point), numerically not: w1 is lost next to w4.
  expectFailure(points, lowBits(n + 1) & ~bit(0), weightsOf(1e-300, 0, 0, 1), Failure::kSingular,
                {"numerically singular", "pivot ratio"});
  ControlPoints with_nan = points;
  with_nan(1, 0) = nan;
  expectFailure(with_nan, interiorMask(n), weightsOf(0, 1), Failure::kNonFiniteInput,
                {"p1", "not finite"});

  for (int degree : {0, kMaxDegree + 1, 100}) {
    const auto prepared = PreparedComposite::prepare(degree, 0b10, weightsOf(0, 1));
    ASSERT_FALSE(prepared.ok());
    EXPECT_NE(prepared.error().find("degree n = " + std::to_string(degree)), std::string::npos)
        << prepared.error();
  }
  const auto singular = PreparedComposite::prepare(n, lowBits(n + 1), weightsOf(0.2, 0.8));
  ASSERT_FALSE(singular.ok());
  EXPECT_NE(singular.error().find("singular"), std::string::npos) << singular.error();
  EXPECT_FALSE(PreparedComposite::prepare(n, interiorMask(n), weightsOf(-1, 1)).ok());
}

TEST(CompositeEnergyTest, ValidateWeightsAcceptsAndRejects) {
  EXPECT_TRUE(validateWeights(weightsOf(0, 1)).ok());
  EXPECT_TRUE(validateWeights(weightsOf(0, 0, 0, 1e6)).ok());
  EXPECT_TRUE(validateWeights(weightsOf(1e-12, 0)).ok());
  const Status negative = validateWeights(weightsOf(1, 1, 1, -0.5));
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().find("w4 = -0.5"), std::string::npos) << negative.error();
  EXPECT_FALSE(validateWeights(weightsOf(0, 0, 0, 0)).ok());
  EXPECT_FALSE(validateWeights(weightsOf(-0.0, 0)).ok());
}

}  // namespace
}  // namespace smoothbench
