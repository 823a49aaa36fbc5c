#include "solvers/bernstein_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace smoothbench {
namespace {

// C(m, i) for m ≤ kTableDegree from Pascal's triangle (exact to m ≈ 56, then rounded to ~1 ulp).
constexpr int kTableDegree = 200;

// Rows 0..kTableDegree of Pascal's triangle, one after the other (row m starts at m(m+1)/2),
// built once at load time: the products and evaluators look up a few per coefficient.
struct BinomialRows {
  std::vector<double> value;
  BinomialRows() : value(static_cast<size_t>((kTableDegree + 1) * (kTableDegree + 2) / 2), 1.0) {
    for (int row = 2; row <= kTableDegree; ++row) {
      for (int k = 1; k < row; ++k) {
        value[start(row) + k] = value[start(row - 1) + k - 1] + value[start(row - 1) + k];
      }
    }
  }
  static size_t start(int row) { return static_cast<size_t>(row) * (row + 1) / 2; }
};
const BinomialRows kBinomialRows;

double binomialCoefficient(int m, int i) {
  if (i < 0 || i > m) return 0.0;
  if (m <= kTableDegree) return kBinomialRows.value[BinomialRows::start(m) + i];
  double result = 1.0;
  const int k = std::min(i, m - i);
  for (int j = 1; j <= k; ++j) result = result * (m - k + j) / j;
  return result;
}

using Coefficients = BernsteinPolynomial::Coefficients;

template <class Values>
double maxAbs(const Values& values) {
  double result = 0.0;
  for (double v : values) result = std::max(result, std::abs(v));
  return result;
}

int signOf(double v) {
  return (v > 0.0) - (v < 0.0);
}

int signVariations(const Coefficients& c) {
  int variations = 0;
  int previous = 0;
  for (double v : c) {
    const int s = signOf(v);
    if (s == 0) continue;
    if (previous != 0 && s != previous) ++variations;
    previous = s;
  }
  return variations;
}

// de Casteljau at ½ in place: `right` starts as the coefficients and ends as those of the right
// half (entry m−k is final after level k), `left` receives the left half's.
void splitInHalf(Coefficients& right, Coefficients& left) {
  const size_t size = right.size();
  left.resize(size);
  left[0] = right[0];
  for (size_t level = 1; level < size; ++level) {
    for (size_t i = 0; i + level < size; ++i) right[i] = 0.5 * (right[i] + right[i + 1]);
    left[level] = right[0];
  }
}

// O(m) evaluation for the root refinement: p(t) = (1−t)^m Σ ã_i (t/(1−t))^i for t ≤ ½ and
// t^m Σ ã_i ((1−t)/t)^(m−i) above, ã_i = C(m,i) a_i. Same condition number as de Casteljau
// (Σ |a_i| B_i(t)), a fraction of its cost.
class FastEvaluator {
 public:
  explicit FastEvaluator(std::span<const double> coefficients) : scaled_(coefficients.size()) {
    const int m = static_cast<int>(coefficients.size()) - 1;
    for (int i = 0; i <= m; ++i) scaled_[i] = binomialCoefficient(m, i) * coefficients[i];
  }
  double operator()(double t) const {
    const size_t size = scaled_.size();
    const double s = 1.0 - t;
    double sum;
    double power = 1.0;
    if (t <= 0.5) {
      const double ratio = t / s;
      sum = scaled_[size - 1];
      for (size_t i = size - 1; i-- > 0;) {
        sum = sum * ratio + scaled_[i];
        power *= s;
      }
    } else {
      const double ratio = s / t;
      sum = scaled_[0];
      for (size_t i = 1; i < size; ++i) {
        sum = sum * ratio + scaled_[i];
        power *= t;
      }
    }
    return sum * power;
  }

 private:
  Coefficients scaled_;
};

// A root of p in (a, b) where p(a), p(b) have opposite signs: Illinois false position, with a
// bisection whenever the bracket has not halved in three steps. Stops at ~1 ulp of t.
double refineBracketedRoot(const FastEvaluator& p, double a, double b, double fa, double fb) {
  int side = 0;  // −1: a moved last, +1: b moved last
  double width_before = b - a;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (b - a <= 2e-16 * std::max(1.0, std::abs(a))) break;
    double x;
    if (iteration % 3 == 2 && (b - a) > 0.5 * width_before) {
      x = 0.5 * (a + b);
    } else {
      x = (a * fb - b * fa) / (fb - fa);
      if (!(x > a && x < b)) x = 0.5 * (a + b);
    }
    if (iteration % 3 == 2) width_before = b - a;
    const double fx = p(x);
    if (fx == 0.0) return x;
    if (signOf(fx) == signOf(fa)) {
      a = x;
      fa = fx;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = x;
      fb = fx;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return std::abs(fa) < std::abs(fb) ? a : b;
}

// `c` holds p's coefficients on [lo, hi] and is consumed.
void isolateRoots(const FastEvaluator& p, Coefficients& c, double lo, double hi, int depth,
                  std::vector<double>& roots) {
  const int variations = signVariations(c);
  if (variations == 0) return;
  const double first = c.front();
  const double last = c.back();
  if (variations == 1 && signOf(first) * signOf(last) < 0) {
    // Exactly one simple root inside (Descartes' rule of signs for the Bernstein basis).
    roots.push_back(refineBracketedRoot(p, lo, hi, first, last));
    return;
  }
  const double mid = 0.5 * (lo + hi);
  if (depth >= 60 || hi - lo < 1e-13 || !(mid > lo && mid < hi)) {
    // A multiple root or an unresolvable cluster: one representative.
    roots.push_back(mid);
    return;
  }
  Coefficients left;
  splitInHalf(c, left);
  isolateRoots(p, left, lo, mid, depth + 1, roots);
  if (c.front() == 0.0) roots.push_back(mid);
  isolateRoots(p, c, mid, hi, depth + 1, roots);
}

}  // namespace

BernsteinPolynomial::BernsteinPolynomial(const std::vector<double>& coefficients)
    : BernsteinPolynomial(std::span<const double>(coefficients)) {}

BernsteinPolynomial::BernsteinPolynomial(std::span<const double> coefficients) {
  if (coefficients.empty()) {
    coefficients_.assign(1, 0.0);
  } else {
    coefficients_.assign(coefficients.begin(), coefficients.end());
  }
  input_magnitude_ = maxAbs(coefficients_);
}

double BernsteinPolynomial::evaluate(double t) const {
  const size_t size = coefficients_.size();
  constexpr size_t kStackSize = 256;
  double stack_work[kStackSize];
  std::vector<double> heap_work;
  double* work = stack_work;
  if (size > kStackSize) {
    heap_work.resize(size);
    work = heap_work.data();
  }
  std::copy(coefficients_.begin(), coefficients_.end(), work);
  const double s = 1.0 - t;
  for (size_t level = 1; level < size; ++level) {
    for (size_t i = 0; i + level < size; ++i) work[i] = s * work[i] + t * work[i + 1];
  }
  return work[0];
}

BernsteinPolynomial BernsteinPolynomial::derivative() const {
  const int m = degree();
  BernsteinPolynomial result;
  if (m == 0) {
    result.coefficients_.assign(1, 0.0);
  } else {
    result.coefficients_.resize(static_cast<size_t>(m));
    for (int i = 0; i < m; ++i)
      result.coefficients_[i] = m * (coefficients_[i + 1] - coefficients_[i]);
  }
  result.input_magnitude_ = std::max(1, m) * input_magnitude_;
  return result;
}

BernsteinPolynomial BernsteinPolynomial::elevatedTo(int target_degree) const {
  const int m = degree();
  if (target_degree <= m) return *this;
  const int r = target_degree - m;
  // Multiplication by 1 = Σ B_{j,r}: c_k = Σ_i C(m,i) C(r,k−i) / C(m+r,k) a_i.
  BernsteinPolynomial result;
  result.coefficients_.assign(static_cast<size_t>(target_degree) + 1, 0.0);
  for (int k = 0; k <= target_degree; ++k) {
    double sum = 0.0;
    for (int i = std::max(0, k - r); i <= std::min(m, k); ++i) {
      sum += binomialCoefficient(m, i) * binomialCoefficient(r, k - i) * coefficients_[i];
    }
    result.coefficients_[k] = sum / binomialCoefficient(target_degree, k);
  }
  result.input_magnitude_ = input_magnitude_;
  return result;
}

BernsteinPolynomial operator*(const BernsteinPolynomial& a, const BernsteinPolynomial& b) {
  const int m = a.degree();
  const int n = b.degree();
  // In the scaled basis C(m,i) t^i (1−t)^(m−i) a product is a plain convolution.
  Coefficients scaled_a(a.coefficients_.size());
  Coefficients scaled_b(b.coefficients_.size());
  for (int i = 0; i <= m; ++i) scaled_a[i] = binomialCoefficient(m, i) * a.coefficients_[i];
  for (int j = 0; j <= n; ++j) scaled_b[j] = binomialCoefficient(n, j) * b.coefficients_[j];
  BernsteinPolynomial result;
  result.coefficients_.assign(static_cast<size_t>(m + n) + 1, 0.0);
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) result.coefficients_[i + j] += scaled_a[i] * scaled_b[j];
  }
  for (int k = 0; k <= m + n; ++k) result.coefficients_[k] /= binomialCoefficient(m + n, k);
  result.input_magnitude_ = a.input_magnitude_ * b.input_magnitude_;
  return result;
}

BernsteinPolynomial operator+(const BernsteinPolynomial& a, const BernsteinPolynomial& b) {
  const int degree = std::max(a.degree(), b.degree());
  BernsteinPolynomial result = a.elevatedTo(degree);
  const BernsteinPolynomial other = b.elevatedTo(degree);
  for (int k = 0; k <= degree; ++k) result.coefficients_[k] += other.coefficients_[k];
  result.input_magnitude_ = std::max(a.input_magnitude_, b.input_magnitude_);
  return result;
}

BernsteinPolynomial operator-(const BernsteinPolynomial& a, const BernsteinPolynomial& b) {
  return a + (-1.0) * b;
}

BernsteinPolynomial operator*(double s, const BernsteinPolynomial& a) {
  BernsteinPolynomial result = a;
  for (double& c : result.coefficients_) c *= s;
  result.input_magnitude_ = std::abs(s) * a.input_magnitude_;
  return result;
}

std::vector<double> BernsteinPolynomial::rootsInUnitInterval() const {
  std::vector<double> roots;
  const double magnitude = maxAbs(coefficients_);
  if (magnitude == 0.0 || magnitude <= kZeroTolerance * input_magnitude_) return roots;
  if (coefficients_.front() == 0.0) roots.push_back(0.0);
  Coefficients work = coefficients_;
  isolateRoots(FastEvaluator(coefficients()), work, 0.0, 1.0, 0, roots);
  if (coefficients_.back() == 0.0) roots.push_back(1.0);
  std::sort(roots.begin(), roots.end());
  // A root found both at a split point and by refinement next to it is one root (kept: the
  // first of a run of roots each within 1e−14 of the last one kept).
  std::size_t kept = 0;
  for (const double r : roots) {
    if (kept == 0 || r - roots[kept - 1] > 1e-14) roots[kept++] = r;
  }
  roots.resize(kept);
  return roots;
}

}  // namespace smoothbench
