// Banded Cholesky against Eigen's dense LLT (random SPD banded matrices of several widths), the
// pivot-ratio bound min d_j / A_jj ≥ 1/cond(A) (eigenvalues by Eigen), and singular matrices.
#include "solvers/banded_cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>

namespace smoothbench {
namespace {

/// A random symmetric matrix of half-bandwidth `band` made positive definite by its diagonal.
BandedMatrix randomSpd(int size, int band, std::mt19937& rng, Eigen::MatrixXd& dense) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  BandedMatrix a(size, band);
  dense = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < size; ++i) {
    for (int j = std::max(0, i - band); j < i; ++j) {
      a.lower(i, j) = value(rng);
      dense(i, j) = dense(j, i) = a.lower(i, j);
    }
  }
  for (int i = 0; i < size; ++i) {
    double off = 0.0;
    for (int j = 0; j < size; ++j) off += i == j ? 0.0 : std::abs(dense(i, j));
    a.lower(i, i) = dense(i, i) = off + 0.1 + 0.5 * (value(rng) + 1.0);
  }
  return a;
}

TEST(BandedCholesky, SolvesLikeDenseLltForEveryBandwidth) {
  std::mt19937 rng(7);
  for (int size : {1, 2, 5, 17, 60}) {
    for (int band : {0, 1, 3, 6, 20}) {
      Eigen::MatrixXd dense;
      BandedMatrix a = randomSpd(size, band, rng, dense);
      for (int i = 0; i < size; ++i) {
        for (int j = 0; j < size; ++j) EXPECT_EQ(a.entry(i, j), dense(i, j));
      }
      const int cols = 3;
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> b =
          Eigen::MatrixXd::Random(size, cols);
      const Eigen::MatrixXd expected = dense.llt().solve(Eigen::MatrixXd(b));
      const BandedCholesky cholesky = factorBandedCholesky(a, 1e-14);
      ASSERT_TRUE(cholesky.ok) << size << " " << band;
      solveBandedCholesky(cholesky, b.data(), cols);
      EXPECT_LE((Eigen::MatrixXd(b) - expected).cwiseAbs().maxCoeff(),
                1e-13 * (1.0 + expected.cwiseAbs().maxCoeff()))
          << size << " " << band;
      // The factor reproduces A inside the band.
      const int n = size;
      Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = std::max(0, i - band); j <= i; ++j) l(i, j) = cholesky.factor.lower(i, j);
      }
      EXPECT_LE((l * l.transpose() - dense).cwiseAbs().maxCoeff(), 1e-13 * dense.norm());
      // Pivot ratios bound the condition number from below.
      const Eigen::VectorXd eigenvalues =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
      EXPECT_GE(cholesky.min_pivot_ratio * (1.0 + 1e-12),
                eigenvalues.minCoeff() / eigenvalues.maxCoeff());
      EXPECT_LE(cholesky.min_pivot_ratio, 1.0);
    }
  }
}

TEST(BandedCholesky, ReportsASingularMatrixAtItsRow) {
  // The path-graph Laplacian (tridiagonal 1, 2, ..., 2, 1; −1 off the diagonal) is singular: its
  // null vector is the constant. Elimination is exact in binary, so the last pivot is 0.
  const int size = 8;
  BandedMatrix a(size, 1);
  for (int i = 0; i < size; ++i) {
    a.lower(i, i) = (i == 0 || i == size - 1) ? 1.0 : 2.0;
    if (i > 0) a.lower(i, i - 1) = -1.0;
  }
  const BandedCholesky cholesky = factorBandedCholesky(a, 1e-14);
  EXPECT_FALSE(cholesky.ok);
  EXPECT_EQ(cholesky.failed_row, size - 1);
  EXPECT_LT(cholesky.min_pivot_ratio, 1e-14);

  BandedMatrix indefinite(2, 1);
  indefinite.lower(0, 0) = 1.0;
  indefinite.lower(1, 0) = 2.0;
  indefinite.lower(1, 1) = 1.0;  // eigenvalues 3 and −1
  const BandedCholesky bad = factorBandedCholesky(indefinite, 1e-14);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.failed_row, 1);
}

TEST(BandedCholesky, EmptyMatrixIsTriviallyFactored) {
  const BandedCholesky cholesky = factorBandedCholesky(BandedMatrix(0, 0), 1e-14);
  EXPECT_TRUE(cholesky.ok);
  EXPECT_EQ(cholesky.min_pivot_ratio, 1.0);
}

}  // namespace
}  // namespace smoothbench
