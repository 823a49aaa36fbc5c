#include "solvers/banded_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace smoothbench {

BandedMatrix::BandedMatrix(int size, int bandwidth)
    : size_(size),
      bandwidth_(bandwidth),
      band_(static_cast<size_t>(size) * static_cast<size_t>(bandwidth + 1), 0.0) {}

double BandedMatrix::entry(int i, int j) const {
  if (i < j) std::swap(i, j);
  return i - j > bandwidth_ ? 0.0 : lower(i, j);
}

// Column by column, each entry from the dot product of two rows of L (left-looking), in the same
// order as the dense one-curve factorization (solvers/composite_energy.cpp), so a matrix whose
// band covers it all gives bit-identical results.
BandedCholesky factorBandedCholesky(BandedMatrix a, double min_pivot_ratio) {
  BandedCholesky result;
  const int size = a.size();
  const int band = a.bandwidth();
  result.inverse_diagonal.assign(static_cast<size_t>(size), 0.0);
  for (int j = 0; j < size; ++j) {
    const double diagonal = a.lower(j, j);
    double pivot = diagonal;
    for (int t = std::max(0, j - band); t < j; ++t) pivot -= a.lower(j, t) * a.lower(j, t);
    const double ratio = diagonal > 0.0 ? pivot / diagonal : 0.0;
    if (!(ratio >= min_pivot_ratio)) {  // also catches NaN
      result.min_pivot_ratio = ratio;
      result.ok = false;
      result.failed_row = j;
      result.factor = std::move(a);
      return result;
    }
    result.min_pivot_ratio = std::min(result.min_pivot_ratio, ratio);
    const double l_jj = std::sqrt(pivot);
    const double inverse = 1.0 / l_jj;
    a.lower(j, j) = l_jj;
    result.inverse_diagonal[static_cast<size_t>(j)] = inverse;
    const int last_row = std::min(size - 1, j + band);
    for (int i = j + 1; i <= last_row; ++i) {
      double sum = a.lower(i, j);
      for (int t = std::max(0, i - band); t < j; ++t) sum -= a.lower(i, t) * a.lower(j, t);
      a.lower(i, j) = sum * inverse;
    }
  }
  result.factor = std::move(a);
  return result;
}

void solveBandedCholesky(const BandedCholesky& cholesky, double* rhs, int cols) {
  const BandedMatrix& l = cholesky.factor;
  const int size = l.size();
  const int band = l.bandwidth();
  for (int i = 0; i < size; ++i) {  // L y = b
    const double inverse = cholesky.inverse_diagonal[static_cast<size_t>(i)];
    for (int c = 0; c < cols; ++c) {
      double sum = rhs[i * cols + c];
      for (int t = std::max(0, i - band); t < i; ++t) sum -= l.lower(i, t) * rhs[t * cols + c];
      rhs[i * cols + c] = sum * inverse;
    }
  }
  for (int i = size - 1; i >= 0; --i) {  // Lᵀ x = y
    const double inverse = cholesky.inverse_diagonal[static_cast<size_t>(i)];
    const int last = std::min(size - 1, i + band);
    for (int c = 0; c < cols; ++c) {
      double sum = rhs[i * cols + c];
      for (int t = i + 1; t <= last; ++t) sum -= l.lower(t, i) * rhs[t * cols + c];
      rhs[i * cols + c] = sum * inverse;
    }
  }
}

}  // namespace smoothbench
