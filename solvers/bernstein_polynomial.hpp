// Scalar polynomials in Bernstein form on [0, 1], used for exact curvature extrema:
// products (B_{i,m} B_{j,n} = C(m,i) C(n,j) / C(m+n,i+j) · B_{i+j,m+n}), derivatives, and
// root isolation by Bernstein subdivision (variation-diminishing property) with bracketed
// refinement to full precision.
#pragma once

#include <span>
#include <vector>

#include <boost/container/small_vector.hpp>

namespace smoothbench {

class BernsteinPolynomial {
 public:
  BernsteinPolynomial() = default;
  /// coefficients.size() = degree + 1 (at least 1).
  explicit BernsteinPolynomial(const std::vector<double>& coefficients);
  explicit BernsteinPolynomial(std::span<const double> coefficients);

  /// Inline capacity of the coefficients: the products the curvature extrema of planar curves up
  /// to degree 12 build (degree 4n − 6) and spatial ones up to degree 9 (6n − 9) stay off the heap.
  static constexpr std::size_t kInlineCoefficients = 48;
  using Coefficients = boost::container::small_vector<double, kInlineCoefficients>;

  int degree() const { return static_cast<int>(coefficients_.size()) - 1; }
  std::span<const double> coefficients() const {
    return {coefficients_.data(), coefficients_.size()};
  }

  double evaluate(double t) const;  // de Casteljau
  BernsteinPolynomial derivative() const;
  BernsteinPolynomial elevatedTo(int degree) const;  // degree ≥ this->degree()

  friend BernsteinPolynomial operator*(const BernsteinPolynomial& a, const BernsteinPolynomial& b);
  /// Sum/difference; the lower-degree operand is degree-elevated first.
  friend BernsteinPolynomial operator+(const BernsteinPolynomial& a, const BernsteinPolynomial& b);
  friend BernsteinPolynomial operator-(const BernsteinPolynomial& a, const BernsteinPolynomial& b);
  friend BernsteinPolynomial operator*(double s, const BernsteinPolynomial& a);

  /// All roots in [0, 1], ascending, each to ~1e−15 absolute in t. An identically zero polynomial
  /// (all coefficients below `kZeroTolerance` × max |coefficient| of the inputs) has no isolated
  /// roots and returns an empty list. A multiple root is ill-conditioned: rounding may turn it
  /// into a few roots within ~√ε of it (or, for even multiplicity, none); a cluster narrower than
  /// ~1e−13 that subdivision cannot separate is reported once, at its midpoint.
  std::vector<double> rootsInUnitInterval() const;

  /// Relative size below which a result of cancellation counts as zero (see rootsInUnitInterval).
  static constexpr double kZeroTolerance = 1e-13;
  /// Magnitude of the inputs this polynomial was computed from (max |coefficient| for one built
  /// from coefficients; tracked through +, −, * and derivative), to tell cancellation from signal.
  double inputMagnitude() const { return input_magnitude_; }

 private:
  Coefficients coefficients_;
  double input_magnitude_ = 0.0;
};

}  // namespace smoothbench
