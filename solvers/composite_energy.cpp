#include "solvers/composite_energy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "solvers/energy_matrices.hpp"
#include "solvers/parameters.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {
namespace {

constexpr int kMaxPoints = kMaxDegree + 1;

// A pivot d_j of the Cholesky factorization of an SPD matrix A satisfies λ_min ≤ d_j ≤ A_jj, so
// d_j / A_jj ≥ 1/cond(A). A ratio below this bound means cond(Q_MM) > 1e14: the answer would
// carry no trustworthy digits, and the system is treated as singular.
constexpr double kMinPivotRatio = kMinCholeskyPivotRatio;

// (Appending instead of "p" + std::to_string(...) avoids a GCC 12 -Wrestrict false positive.)
std::string pointName(int index) {
  std::string name = "p";
  name += std::to_string(index);
  return name;
}

Status checkDegree(int degree) {
  if (degree < 1 || degree > kMaxDegree) {
    return Error{"composite energy: degree n = " + std::to_string(degree) + ": must be in [1, " +
                 std::to_string(kMaxDegree) +
                 "] (beyond it the normal equations lose too many digits)"};
  }
  return okStatus();
}

Status checkMask(int degree, MovableMask movable) {
  if ((movable & ~lowBits(degree + 1)) != 0) {
    return Error{"composite energy: movable mask marks a control point above p" +
                 std::to_string(degree) + ": a degree-" + std::to_string(degree) +
                 " curve has control points p0..p" + std::to_string(degree) + " only"};
  }
  return okStatus();
}

struct IndexSplit {
  std::array<int, kMaxPoints> movable{};
  std::array<int, kMaxPoints> fixed{};
  int movable_count = 0;
  int fixed_count = 0;
};

IndexSplit splitIndices(int degree, MovableMask movable) {
  IndexSplit split;
  for (int i = 0; i <= degree; ++i) {
    if ((movable >> i) & 1u) {
      split.movable[split.movable_count++] = i;
    } else {
      split.fixed[split.fixed_count++] = i;
    }
  }
  return split;
}

// The weighted Q_k that contribute for this degree (k ≤ n, w_k > 0), lowest k first.
struct WeightedOrders {
  std::array<const EnergyMatrix*, kMaxEnergyOrder> matrix{};
  std::array<double, kMaxEnergyOrder> weight{};
  std::array<int, kMaxEnergyOrder> order{};
  int count = 0;

  double entry(int i, int j) const {
    double sum = 0.0;
    for (int t = 0; t < count; ++t) sum += weight[t] * (*matrix[t])(i, j);
    return sum;
  }
};

WeightedOrders weightedOrders(int degree, const CompositeWeights& weights) {
  WeightedOrders orders;
  for (int k = 1; k <= kMaxEnergyOrder && k <= degree; ++k) {
    const double w = weights.w[static_cast<size_t>(k - 1)];
    if (w > 0.0) {
      orders.matrix[orders.count] = &energyMatrix(degree, k);
      orders.weight[orders.count] = w;
      orders.order[orders.count] = k;
      ++orders.count;
    }
  }
  return orders;
}

// Exact uniqueness test. E vanishes exactly on the polynomials of degree < k_min (k_min the lowest
// weighted order), and such a polynomial of degree n has Bernstein coefficients b_i = r(i) with r
// a polynomial of the same degree. So Q_MM is singular iff a nonzero r of degree < k_min vanishes
// at every fixed index, i.e. iff fewer than k_min control points are fixed.
Status checkUnique(int degree, const IndexSplit& split, const WeightedOrders& orders) {
  if (orders.count == 0) {
    return Error{
        "composite energy: singular system: every weighted energy E_k has k > degree n = " +
        std::to_string(degree) + ", so the energy is identically zero on degree-" +
        std::to_string(degree) + " curves and the minimizer is not unique"};
  }
  const int k_min = orders.order[0];
  if (split.fixed_count < k_min) {
    return Error{"composite energy: singular system: " + std::to_string(split.fixed_count) +
                 " fixed control point(s) of " + std::to_string(degree + 1) +
                 ", but the lowest weighted energy E" + std::to_string(k_min) +
                 " is zero on every polynomial curve of degree < " + std::to_string(k_min) +
                 ", so at least " + std::to_string(k_min) +
                 " control points must be fixed for a unique minimizer"};
  }
  return okStatus();
}

Status checkFixedFinite(const ControlPoints& points, const IndexSplit& split) {
  for (int f = 0; f < split.fixed_count; ++f) {
    const int i = split.fixed[f];
    if (!points.row(i).allFinite()) {
      return Error{"composite energy: fixed control point " + pointName(i) +
                   " is not finite: every fixed coordinate must be a finite number"};
    }
  }
  return okStatus();
}

// Q_MM in a plain array; its lower triangle is overwritten by the Cholesky factor L.
struct SquareBlock {
  double a[kMaxPoints][kMaxPoints];
  double inverse_diagonal[kMaxPoints];
  int size = 0;
};

void gatherMovableBlock(const WeightedOrders& orders, const IndexSplit& split, SquareBlock& block) {
  block.size = split.movable_count;
  for (int r = 0; r < split.movable_count; ++r) {
    for (int c = 0; c <= r; ++c) block.a[r][c] = orders.entry(split.movable[r], split.movable[c]);
  }
}

// Cholesky A = L Lᵀ in place (lower triangle). Fails when a pivot ratio d_j / A_jj falls below
// kMinPivotRatio (or is not positive); `failed_at` then holds the block row.
bool factorInPlace(SquareBlock& block, double& min_pivot_ratio, int& failed_at) {
  min_pivot_ratio = 1.0;
  for (int j = 0; j < block.size; ++j) {
    const double diagonal = block.a[j][j];
    double pivot = diagonal;
    for (int t = 0; t < j; ++t) pivot -= block.a[j][t] * block.a[j][t];
    const double ratio = diagonal > 0.0 ? pivot / diagonal : 0.0;
    if (!(ratio >= kMinPivotRatio)) {  // also catches NaN
      min_pivot_ratio = ratio;
      failed_at = j;
      return false;
    }
    if (ratio < min_pivot_ratio) min_pivot_ratio = ratio;
    const double l_jj = std::sqrt(pivot);
    block.a[j][j] = l_jj;
    block.inverse_diagonal[j] = 1.0 / l_jj;
    for (int i = j + 1; i < block.size; ++i) {
      double sum = block.a[i][j];
      for (int t = 0; t < j; ++t) sum -= block.a[i][t] * block.a[j][t];
      block.a[i][j] = sum * block.inverse_diagonal[j];
    }
  }
  return true;
}

// Solves L Lᵀ X = B in place for `cols` right-hand sides stored as rhs[row][col].
template <int MaxCols>
void solveInPlace(const SquareBlock& block, double (*rhs)[MaxCols], int cols) {
  const int size = block.size;
  for (int i = 0; i < size; ++i) {
    for (int c = 0; c < cols; ++c) {
      double sum = rhs[i][c];
      for (int t = 0; t < i; ++t) sum -= block.a[i][t] * rhs[t][c];
      rhs[i][c] = sum * block.inverse_diagonal[i];
    }
  }
  for (int i = size - 1; i >= 0; --i) {
    for (int c = 0; c < cols; ++c) {
      double sum = rhs[i][c];
      for (int t = i + 1; t < size; ++t) sum -= block.a[t][i] * rhs[t][c];
      rhs[i][c] = sum * block.inverse_diagonal[i];
    }
  }
}

Status singularFactorError(const IndexSplit& split, double ratio, int failed_at) {
  return Error{"composite energy: singular system: Q_MM is numerically singular at movable point " +
               pointName(split.movable[failed_at]) + " (Cholesky pivot ratio " +
               formatNumber(ratio) + ", must be >= " + formatNumber(kMinPivotRatio) +
               "); the weights are too unbalanced for this set of fixed points"};
}

// Everything the cold solve and prepare() share: checks, index split, factorized Q_MM.
struct FactorizedSystem {
  IndexSplit split;
  WeightedOrders orders;
  SquareBlock block;
  double min_pivot_ratio = 1.0;
  CompositeSolveInfo::Failure failure = CompositeSolveInfo::Failure::kNone;
};

Status factorize(int degree, MovableMask movable, const CompositeWeights& weights,
                 FactorizedSystem& system) {
  using Failure = CompositeSolveInfo::Failure;
  if (auto status = validateWeights(weights); !status) {
    system.failure = Failure::kInvalidWeights;
    return status;
  }
  Status shape = checkDegree(degree);
  if (shape) shape = checkMask(degree, movable);
  if (!shape) {
    system.failure = Failure::kInvalidDegreeOrMask;
    return shape;
  }
  system.split = splitIndices(degree, movable);
  if (system.split.movable_count == 0) return okStatus();
  system.orders = weightedOrders(degree, weights);
  if (auto status = checkUnique(degree, system.split, system.orders); !status) {
    system.failure = Failure::kSingular;
    return status;
  }
  gatherMovableBlock(system.orders, system.split, system.block);
  int failed_at = 0;
  if (!factorInPlace(system.block, system.min_pivot_ratio, failed_at)) {
    system.failure = Failure::kSingular;
    return singularFactorError(system.split, system.min_pivot_ratio, failed_at);
  }
  return okStatus();
}

}  // namespace

Status validateWeights(const CompositeWeights& weights) {
  bool any_positive = false;
  // The weight's name is built only on failure (this runs inside every timed composite solve).
  const auto name = [](int k) {
    std::string text = "w";
    text += std::to_string(k);
    return text;
  };
  for (int k = 1; k <= kMaxEnergyOrder; ++k) {
    const double w = weights.w[static_cast<size_t>(k - 1)];
    if (!std::isfinite(w)) {
      return Error{"weight " + name(k) + " = " + formatNumber(w) + ": must be a finite number"};
    }
    if (w < 0.0) return Error{"weight " + name(k) + " = " + formatNumber(w) + ": must be >= 0"};
    if (w > 0.0) any_positive = true;
  }
  if (!any_positive) {
    return Error{"weights w1 = w2 = w3 = w4 = 0: at least one weight must be > 0"};
  }
  return okStatus();
}

Status solveCompositeInPlace(ControlPoints& points, MovableMask movable,
                             const CompositeWeights& weights) {
  return solveCompositeInPlace(points, movable, weights, nullptr);
}

Status solveCompositeInPlace(ControlPoints& points, MovableMask movable,
                             const CompositeWeights& weights, CompositeSolveInfo* info) {
  const int degree = static_cast<int>(points.rows()) - 1;
  FactorizedSystem system;
  const Status factored = factorize(degree, movable, weights, system);
  if (info) {
    info->failure = system.failure;
    info->movable_count = system.split.movable_count;
    info->min_pivot_ratio = system.min_pivot_ratio;
  }
  if (!factored) return factored;
  const IndexSplit& split = system.split;
  if (split.movable_count == 0) return okStatus();
  if (auto status = checkFixedFinite(points, split); !status) {
    if (info) info->failure = CompositeSolveInfo::Failure::kNonFiniteInput;
    return status;
  }

  // Right-hand side −Q_MF P_F, one column per coordinate.
  const int dim = static_cast<int>(points.cols());
  double rhs[kMaxPoints][kMaxDim];
  for (int r = 0; r < split.movable_count; ++r) {
    double sum[kMaxDim] = {0.0, 0.0, 0.0};
    for (int f = 0; f < split.fixed_count; ++f) {
      const int i = split.fixed[f];
      const double q = system.orders.entry(split.movable[r], i);
      for (int c = 0; c < dim; ++c) sum[c] -= q * points(i, c);
    }
    for (int c = 0; c < dim; ++c) rhs[r][c] = sum[c];
  }
  solveInPlace<kMaxDim>(system.block, rhs, dim);
  for (int r = 0; r < split.movable_count; ++r) {
    for (int c = 0; c < dim; ++c) points(split.movable[r], c) = rhs[r][c];
  }
  return okStatus();
}

Expected<PreparedComposite> PreparedComposite::prepare(int degree, MovableMask movable,
                                                       const CompositeWeights& weights) {
  FactorizedSystem system;
  if (auto status = factorize(degree, movable, weights, system); !status) {
    return Error{status.error()};
  }
  const IndexSplit& split = system.split;
  PreparedComposite prepared;
  prepared.degree_ = degree;
  prepared.movable_ = movable;
  prepared.movable_index_ = split.movable;
  prepared.fixed_index_ = split.fixed;
  prepared.movable_count_ = split.movable_count;
  prepared.fixed_count_ = split.fixed_count;
  prepared.min_pivot_ratio_ = system.min_pivot_ratio;
  prepared.gain_.resize(split.movable_count, split.fixed_count);
  if (split.movable_count == 0) {
    prepared.rcond_ = 1.0;
    return prepared;
  }

  // K = −Q_MM⁻¹ Q_MF and, for rcond, Q_MM⁻¹ itself: one factorization, |F| + |M| right-hand sides.
  const int m = split.movable_count;
  const int f_count = split.fixed_count;
  double columns[kMaxPoints][2 * kMaxPoints];
  for (int r = 0; r < m; ++r) {
    for (int f = 0; f < f_count; ++f) {
      columns[r][f] = -system.orders.entry(split.movable[r], split.fixed[f]);
    }
    for (int c = 0; c < m; ++c) columns[r][f_count + c] = (r == c) ? 1.0 : 0.0;
  }
  solveInPlace<2 * kMaxPoints>(system.block, columns, f_count + m);
  for (int r = 0; r < m; ++r) {
    for (int f = 0; f < f_count; ++f) prepared.gain_(r, f) = columns[r][f];
  }
  // rcond = 1 / (‖Q_MM‖₁ ‖Q_MM⁻¹‖₁), from the exact inverse (cheap at these sizes).
  double norm = 0.0;
  double inverse_norm = 0.0;
  for (int c = 0; c < m; ++c) {
    double column_sum = 0.0;
    double inverse_column_sum = 0.0;
    for (int r = 0; r < m; ++r) {
      column_sum += std::abs(system.orders.entry(split.movable[r], split.movable[c]));
      inverse_column_sum += std::abs(columns[r][f_count + c]);
    }
    norm = std::max(norm, column_sum);
    inverse_norm = std::max(inverse_norm, inverse_column_sum);
  }
  prepared.rcond_ = 1.0 / (norm * inverse_norm);
  return prepared;
}

void PreparedComposite::apply(ControlPoints& points) const {
  const int dim = static_cast<int>(points.cols());
  if (dim == 2) {
    for (int r = 0; r < movable_count_; ++r) {
      double x = 0.0;
      double y = 0.0;
      for (int f = 0; f < fixed_count_; ++f) {
        const double k = gain_(r, f);
        x += k * points(fixed_index_[f], 0);
        y += k * points(fixed_index_[f], 1);
      }
      points(movable_index_[r], 0) = x;
      points(movable_index_[r], 1) = y;
    }
    return;
  }
  if (dim == 3) {
    for (int r = 0; r < movable_count_; ++r) {
      double x = 0.0;
      double y = 0.0;
      double z = 0.0;
      for (int f = 0; f < fixed_count_; ++f) {
        const double k = gain_(r, f);
        x += k * points(fixed_index_[f], 0);
        y += k * points(fixed_index_[f], 1);
        z += k * points(fixed_index_[f], 2);
      }
      points(movable_index_[r], 0) = x;
      points(movable_index_[r], 1) = y;
      points(movable_index_[r], 2) = z;
    }
    return;
  }
  for (int r = 0; r < movable_count_; ++r) {  // any other dimension (1)
    double sum[kMaxDim] = {0.0, 0.0, 0.0};
    for (int f = 0; f < fixed_count_; ++f) {
      const double k = gain_(r, f);
      for (int c = 0; c < dim; ++c) sum[c] += k * points(fixed_index_[f], c);
    }
    for (int c = 0; c < dim; ++c) points(movable_index_[r], c) = sum[c];
  }
}

}  // namespace smoothbench
