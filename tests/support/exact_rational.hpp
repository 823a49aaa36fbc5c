// Exact arithmetic for tests: a small signed big integer (add, subtract, multiply, exact divide,
// shift) and exact rationals as a numerator/denominator pair, enough to solve small linear
// systems exactly by fraction-free (Bareiss) elimination. Test-only: simple, not fast.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace smoothbench::testing {

class BigInt {
 public:
  BigInt() = default;
  BigInt(long long value) {  // NOLINT(google-explicit-constructor)
    negative_ = value < 0;
    // Via unsigned to handle LLONG_MIN.
    unsigned long long magnitude = negative_ ? 0ULL - static_cast<unsigned long long>(value)
                                             : static_cast<unsigned long long>(value);
    while (magnitude != 0) {
      limbs_.push_back(static_cast<std::uint32_t>(magnitude));
      magnitude >>= 32;
    }
  }

  bool isZero() const { return limbs_.empty(); }
  int sign() const { return isZero() ? 0 : (negative_ ? -1 : 1); }
  /// Number of significant bits of |value| (0 for zero).
  int bitLength() const {
    if (limbs_.empty()) return 0;
    int bits = 32 * static_cast<int>(limbs_.size() - 1);
    for (std::uint32_t top = limbs_.back(); top != 0; top >>= 1) ++bits;
    return bits;
  }

  BigInt operator-() const {
    BigInt result = *this;
    if (!result.isZero()) result.negative_ = !result.negative_;
    return result;
  }

  friend BigInt operator+(const BigInt& a, const BigInt& b) {
    if (a.negative_ == b.negative_) return make(a.negative_, addMagnitudes(a.limbs_, b.limbs_));
    // Different signs: subtract the smaller magnitude from the larger.
    if (compareMagnitudes(a.limbs_, b.limbs_) >= 0) {
      return make(a.negative_, subtractMagnitudes(a.limbs_, b.limbs_));
    }
    return make(b.negative_, subtractMagnitudes(b.limbs_, a.limbs_));
  }
  friend BigInt operator-(const BigInt& a, const BigInt& b) { return a + (-b); }

  friend BigInt operator*(const BigInt& a, const BigInt& b) {
    if (a.isZero() || b.isZero()) return BigInt();
    std::vector<std::uint32_t> product(a.limbs_.size() + b.limbs_.size(), 0);
    for (size_t i = 0; i < a.limbs_.size(); ++i) {
      std::uint64_t carry = 0;
      for (size_t j = 0; j < b.limbs_.size(); ++j) {
        const std::uint64_t t =
            static_cast<std::uint64_t>(a.limbs_[i]) * b.limbs_[j] + product[i + j] + carry;
        product[i + j] = static_cast<std::uint32_t>(t);
        carry = t >> 32;
      }
      product[i + b.limbs_.size()] = static_cast<std::uint32_t>(carry);
    }
    return make(a.negative_ != b.negative_, std::move(product));
  }

  friend bool operator==(const BigInt& a, const BigInt& b) {
    return a.negative_ == b.negative_ && a.limbs_ == b.limbs_;
  }

  /// a / b for b ≠ 0 dividing a exactly (checked). Uses exact division from the low end:
  /// with b odd, each quotient limb is the remainder's low limb times b⁻¹ mod 2³².
  friend BigInt exactQuotient(const BigInt& a, const BigInt& b) {
    assert(!b.isZero());
    if (a.isZero()) return BigInt();
    const int shift = b.trailingZeroBits();
    std::vector<std::uint32_t> divisor = shiftRightMagnitude(b.limbs_, shift);
    std::vector<std::uint32_t> remainder = shiftRightMagnitude(a.limbs_, shift);
    const std::uint32_t d0 = divisor[0];
    std::uint32_t inverse = d0;  // Newton iteration for d0⁻¹ mod 2³² (d0 odd)
    for (int i = 0; i < 5; ++i) inverse *= 2u - d0 * inverse;
    if (remainder.size() < divisor.size()) {
      throwInexact();
      return BigInt();
    }
    const size_t quotient_size = remainder.size() - divisor.size() + 1;
    std::vector<std::uint32_t> quotient(quotient_size, 0);
    for (size_t i = 0; i < quotient_size; ++i) {
      const std::uint32_t q = remainder[i] * inverse;
      quotient[i] = q;
      std::uint64_t carry = 0;
      std::uint64_t borrow = 0;
      size_t k = i;
      for (size_t j = 0; j < divisor.size(); ++j, ++k) {
        const std::uint64_t product = static_cast<std::uint64_t>(q) * divisor[j] + carry;
        carry = product >> 32;
        const std::uint64_t difference =
            static_cast<std::uint64_t>(remainder[k]) - (product & 0xffffffffULL) - borrow;
        remainder[k] = static_cast<std::uint32_t>(difference);
        borrow = (difference >> 63) & 1u;
      }
      for (; (carry != 0 || borrow != 0) && k < remainder.size(); ++k) {
        const std::uint64_t difference = static_cast<std::uint64_t>(remainder[k]) - carry - borrow;
        remainder[k] = static_cast<std::uint32_t>(difference);
        borrow = (difference >> 63) & 1u;
        carry = 0;
      }
      if (carry != 0 || borrow != 0) throwInexact();
    }
    for (std::uint32_t limb : remainder) {
      if (limb != 0) throwInexact();
    }
    return make(a.negative_ != b.negative_, std::move(quotient));
  }

  /// value · 2^bits (bits ≥ 0).
  BigInt shiftedLeft(int bits) const {
    if (isZero() || bits == 0) return *this;
    const size_t whole = static_cast<size_t>(bits / 32);
    const int rest = bits % 32;
    std::vector<std::uint32_t> out(whole, 0);
    std::uint32_t carry = 0;
    for (std::uint32_t limb : limbs_) {
      out.push_back(rest == 0 ? limb : (limb << rest) | carry);
      carry = rest == 0 ? 0 : limb >> (32 - rest);
    }
    if (carry != 0) out.push_back(carry);
    return make(negative_, std::move(out));
  }

  /// value ≈ mantissa · 2^exponent with the top 64 bits in mantissa (relative error < 2⁻⁶³).
  void approximate(long double& mantissa, int& exponent) const {
    if (isZero()) {
      mantissa = 0.0L;
      exponent = 0;
      return;
    }
    const int drop = bitLength() > 64 ? bitLength() - 64 : 0;
    const std::vector<std::uint32_t> top = shiftRightMagnitude(limbs_, drop);
    std::uint64_t bits = 0;
    for (size_t i = top.size(); i-- > 0;) bits = (bits << 32) | top[i];
    mantissa = static_cast<long double>(bits) * (negative_ ? -1.0L : 1.0L);
    exponent = drop;
  }

 private:
  static BigInt make(bool negative, std::vector<std::uint32_t> limbs) {
    while (!limbs.empty() && limbs.back() == 0) limbs.pop_back();
    BigInt result;
    result.limbs_ = std::move(limbs);
    result.negative_ = negative && !result.limbs_.empty();
    return result;
  }

  [[noreturn]] static void throwInexact() { throw std::logic_error("exactQuotient: not exact"); }

  int trailingZeroBits() const {
    int bits = 0;
    size_t i = 0;
    while (i < limbs_.size() && limbs_[i] == 0) {
      bits += 32;
      ++i;
    }
    for (std::uint32_t limb = limbs_[i]; (limb & 1u) == 0; limb >>= 1) ++bits;
    return bits;
  }

  static std::vector<std::uint32_t> shiftRightMagnitude(const std::vector<std::uint32_t>& limbs,
                                                        int bits) {
    const size_t whole = static_cast<size_t>(bits / 32);
    const int rest = bits % 32;
    std::vector<std::uint32_t> out;
    for (size_t i = whole; i < limbs.size(); ++i) {
      std::uint32_t limb = limbs[i] >> rest;
      if (rest != 0 && i + 1 < limbs.size()) limb |= limbs[i + 1] << (32 - rest);
      out.push_back(limb);
    }
    while (!out.empty() && out.back() == 0) out.pop_back();
    return out;
  }

  static int compareMagnitudes(const std::vector<std::uint32_t>& a,
                               const std::vector<std::uint32_t>& b) {
    if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
    for (size_t i = a.size(); i-- > 0;) {
      if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
    }
    return 0;
  }

  static std::vector<std::uint32_t> addMagnitudes(const std::vector<std::uint32_t>& a,
                                                  const std::vector<std::uint32_t>& b) {
    std::vector<std::uint32_t> out(std::max(a.size(), b.size()) + 1, 0);
    std::uint64_t carry = 0;
    for (size_t i = 0; i + 1 < out.size(); ++i) {
      const std::uint64_t t =
          static_cast<std::uint64_t>(i < a.size() ? a[i] : 0) + (i < b.size() ? b[i] : 0) + carry;
      out[i] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    out.back() = static_cast<std::uint32_t>(carry);
    return out;
  }

  // |a| − |b| for |a| ≥ |b|.
  static std::vector<std::uint32_t> subtractMagnitudes(const std::vector<std::uint32_t>& a,
                                                       const std::vector<std::uint32_t>& b) {
    std::vector<std::uint32_t> out(a.size(), 0);
    std::uint64_t borrow = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      const std::uint64_t t = static_cast<std::uint64_t>(a[i]) - (i < b.size() ? b[i] : 0) - borrow;
      out[i] = static_cast<std::uint32_t>(t);
      borrow = (t >> 63) & 1u;
    }
    return out;
  }

  bool negative_ = false;
  std::vector<std::uint32_t> limbs_;  // little-endian base 2³², no leading zero limbs
};

/// An exact rational numerator / denominator (not reduced; denominator ≠ 0).
struct Rational {
  BigInt numerator;
  BigInt denominator = BigInt(1);

  /// Nearest long double (relative error ~1e-19).
  long double toLongDouble() const {
    long double mn = 0.0L;
    long double md = 0.0L;
    int en = 0;
    int ed = 0;
    numerator.approximate(mn, en);
    denominator.approximate(md, ed);
    return std::ldexp(mn / md, en - ed);
  }
};

/// The exact value of a finite double as an integer times 2^-shift: returns x · 2^shift, which
/// must be an integer (checked): choose shift ≥ requiredShift(x).
inline BigInt scaledDouble(double x, int shift) {
  if (x == 0.0) return BigInt();
  int exponent = 0;
  const double fraction =
      std::frexp(x, &exponent);  // x = fraction · 2^exponent, |fraction| ∈ [½, 1)
  const auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));  // exact
  const int bits = exponent - 53 + shift;  // x · 2^shift = mantissa · 2^bits
  if (bits >= 0) return BigInt(mantissa).shiftedLeft(bits);
  const long long divisor = 1LL << (-bits);
  if (mantissa % divisor != 0) throw std::logic_error("scaledDouble: shift too small");
  return BigInt(mantissa / divisor);
}

/// Smallest shift that makes x · 2^shift an integer.
inline int requiredShift(double x) {
  if (x == 0.0) return 0;
  int exponent = 0;
  const double fraction = std::frexp(x, &exponent);
  auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));
  int shift = 53 - exponent;
  while (shift > 0 && mantissa % 2 == 0) {
    mantissa /= 2;
    --shift;
  }
  return shift > 0 ? shift : 0;
}

using BigMatrix = std::vector<std::vector<BigInt>>;

/// Solves A X = B exactly for a nonsingular square integer A (rows × rows) and integer B
/// (rows × cols), by fraction-free Gaussian elimination (Bareiss) with row pivoting on zero
/// pivots, then exact back substitution of Y = det(A)·X (integers, by Cramer's rule).
/// Returns X as rationals; throws std::domain_error when A is singular.
inline std::vector<std::vector<Rational>> solveExactly(BigMatrix a, BigMatrix b) {
  const size_t n = a.size();
  const size_t cols = n == 0 ? 0 : b[0].size();
  BigInt previous(1);
  for (size_t k = 0; k < n; ++k) {
    if (a[k][k].isZero()) {
      size_t swap_row = k + 1;
      while (swap_row < n && a[swap_row][k].isZero()) ++swap_row;
      if (swap_row == n) throw std::domain_error("solveExactly: singular matrix");
      std::swap(a[k], a[swap_row]);
      std::swap(b[k], b[swap_row]);
    }
    for (size_t i = k + 1; i < n; ++i) {
      for (size_t j = k + 1; j < n; ++j) {
        a[i][j] = exactQuotient(a[k][k] * a[i][j] - a[i][k] * a[k][j], previous);
      }
      for (size_t j = 0; j < cols; ++j) {
        b[i][j] = exactQuotient(a[k][k] * b[i][j] - a[i][k] * b[k][j], previous);
      }
      a[i][k] = BigInt();
    }
    previous = a[k][k];
  }
  // A row swap flips det's sign but Y = det·X stays integral either way; use the last pivot.
  const BigInt& det = a[n - 1][n - 1];
  std::vector<std::vector<BigInt>> y(n, std::vector<BigInt>(cols));
  for (size_t i = n; i-- > 0;) {
    for (size_t j = 0; j < cols; ++j) {
      BigInt sum = det * b[i][j];
      for (size_t t = i + 1; t < n; ++t) sum = sum - a[i][t] * y[t][j];
      y[i][j] = exactQuotient(sum, a[i][i]);
    }
  }
  std::vector<std::vector<Rational>> x(n, std::vector<Rational>(cols));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < cols; ++j) x[i][j] = Rational{y[i][j], det};
  }
  return x;
}

}  // namespace smoothbench::testing
