// Symmetric positive definite banded matrices and their Cholesky factorization A = L Lᵀ.
//
// A has half-bandwidth b: A_ij = 0 for |i − j| > b. Only the lower band is stored (row i holds
// columns i − b .. i), and L has the same band, so factoring costs O(size · b²) and each solve
// O(size · b) per right-hand side: linear in the size for a fixed band. The chain solve
// (solvers/chain_composite.hpp) uses it for the normal equations of a chain of Bézier segments.
#pragma once

#include <vector>

namespace smoothbench {

class BandedMatrix {
 public:
  BandedMatrix() = default;
  /// A size × size zero matrix of half-bandwidth `bandwidth` (≥ 0).
  BandedMatrix(int size, int bandwidth);

  int size() const { return size_; }
  int bandwidth() const { return bandwidth_; }

  /// Entry (i, j) of the lower band: i ≥ j, i − j ≤ bandwidth (not checked).
  double& lower(int i, int j) { return band_[index(i, j)]; }
  double lower(int i, int j) const { return band_[index(i, j)]; }
  /// Entry (i, j) of the symmetric matrix, zero outside the band.
  double entry(int i, int j) const;

 private:
  int index(int i, int j) const { return i * (bandwidth_ + 1) + (j - i + bandwidth_); }

  int size_ = 0;
  int bandwidth_ = 0;
  std::vector<double> band_;
};

/// The factor L of A = L Lᵀ (lower band of the same width) and what the factorization saw.
struct BandedCholesky {
  BandedMatrix factor;
  std::vector<double> inverse_diagonal;  // 1 / L_jj
  /// min over the pivots of d_j / A_jj (d_j = L_jj², the pivot before the square root). It is
  /// ≥ 1/cond(A); 1 for an empty matrix.
  double min_pivot_ratio = 1.0;
  /// false when a pivot ratio fell below the threshold (or was not positive, or NaN); the row is
  /// then `failed_row` and min_pivot_ratio holds its ratio.
  bool ok = true;
  int failed_row = -1;
};

/// Factors `a` in place (its storage becomes L) and returns the factor. Stops at the first pivot
/// whose ratio d_j / A_jj is below `min_pivot_ratio` (then ok is false and L is incomplete).
BandedCholesky factorBandedCholesky(BandedMatrix a, double min_pivot_ratio);

/// Solves L Lᵀ X = B in place for `cols` right-hand sides; rhs is size × cols, row-major
/// (rhs[i · cols + c]). Requires a successful factorization.
void solveBandedCholesky(const BandedCholesky& cholesky, double* rhs, int cols);

}  // namespace smoothbench
